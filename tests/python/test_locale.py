"""The FMU reads its files in the C notation whatever the importer's locale.

An importer may set LC_NUMERIC to a locale with a decimal comma (a tool that
calls setlocale(LC_ALL, "") under de_DE): the C library's strtod then reads
"0.22" as 0. The FMU's own configuration, an ASCII STL hull and the results
must be the same as in the C locale, and "0,22" must be refused as it is
there. The de_DE locale is compiled into a scratch folder with localedef
(LOCPATH), from the definitions of Debian's `locales` package
(tools/setup.sh installs it).
"""

import json
import os
import pathlib
import shutil
import struct
import subprocess
import sys
import zipfile

import pytest

SCRIPT = r'''
import json, locale, sys, tempfile
from fmpy import simulate_fmu
fmu, config, want = sys.argv[1], sys.argv[2], sys.argv[3]
if want != "C":
    locale.setlocale(locale.LC_ALL, want)
out = {"atof": locale.atof("0,5") if want != "C" else None, "tmp": tempfile.gettempdir()}
messages = []
def logger(env, instance, status, category, message):
    messages.append(message.decode())
try:
    start = {"config": config} if config else {}
    r = simulate_fmu(fmu, stop_time=1.0, start_values=start, logger=logger,
                     output=["position.x", "position.z", "attitude.pitch"])
    out["result"] = [float(r[k][-1]) for k in ("position.x", "position.z", "attitude.pitch")]
except Exception:
    out["result"] = None
out["messages"] = [m for m in messages if "config" in m]
print(json.dumps(out))
'''


@pytest.fixture(scope="module")
def de_locale(tmp_path_factory):
    if not shutil.which("localedef") or not pathlib.Path("/usr/share/i18n/locales/de_DE").is_file():
        pytest.skip("no localedef or no de_DE definition (Debian's locales package; tools/setup.sh installs it)")
    d = tmp_path_factory.mktemp("locale")
    r = subprocess.run(["localedef", "-i", "de_DE", "-f", "UTF-8", str(d / "de_DE.UTF-8")],
                       capture_output=True, text=True, timeout=120)
    assert (d / "de_DE.UTF-8").is_dir(), f"localedef failed: {r.stdout}{r.stderr}"
    return d


def run(fmu, config, where, locpath, tmpdir):
    """What SCRIPT prints. Its TMPDIR is `tmpdir`: fmpy's simulate_fmu leaves
    its extraction of the FMU behind when the simulation raises (a refused
    configuration), so in the machine's /tmp every refusal would leave one."""
    env = dict(os.environ, LOCPATH=str(locpath), TMPDIR=str(tmpdir))
    r = subprocess.run([sys.executable, "-c", SCRIPT, fmu, config, where], capture_output=True, text=True,
                       timeout=120, env=env)
    assert r.returncode == 0, r.stdout + r.stderr
    return json.loads(r.stdout.strip().splitlines()[-1])


def ascii_copy(fmu_path, folder):
    """The shipped configuration with its hull as an ASCII STL (same floats)."""
    with zipfile.ZipFile(fmu_path) as zf:
        xml = zf.read("resources/yacht.xml").decode()
        stl = zf.read("resources/hull.stl")
    n = struct.unpack_from("<I", stl, 80)[0]
    lines = ["solid hull"]
    for i in range(n):
        v = struct.unpack_from("<12f", stl, 84 + 50 * i)
        lines.append(" facet normal %.9g %.9g %.9g" % v[0:3])
        lines.append("  outer loop")
        for k in range(3):
            lines.append("   vertex %.9g %.9g %.9g" % v[3 + 3 * k:6 + 3 * k])
        lines.append("  endloop")
        lines.append(" endfacet")
    lines.append("endsolid hull")
    (folder / "hull-ascii.stl").write_text("\n".join(lines) + "\n")
    (folder / "ascii.xml").write_text(xml.replace("<file>hull.stl</file>", "<file>hull-ascii.stl</file>", 1))
    comma = xml.replace('<chord unit="m">0.22</chord>', '<chord unit="m">0,22</chord>', 1)
    assert comma != xml
    (folder / "hull.stl").write_bytes(stl)
    (folder / "comma.xml").write_text(comma)
    return folder / "ascii.xml", folder / "comma.xml"


def test_decimal_comma_locale_reads_the_same(fmu_path, de_locale, tmp_path):
    ascii_xml, comma_xml = ascii_copy(fmu_path, tmp_path)
    for config in ("", str(ascii_xml)):  # the FMU's own yacht.xml and hull.stl, then an ASCII STL
        c = run(fmu_path, config, "C", de_locale, tmp_path)
        de = run(fmu_path, config, "de_DE.UTF-8", de_locale, tmp_path)
        assert de["atof"] == 0.5, "the locale is not in effect: the test would prove nothing"
        assert c["result"] is not None, c["messages"]
        assert de["result"] == c["result"], f"config '{config or 'yacht.xml'}' under de_DE: {de['messages']}"
    # a decimal comma is not a number in a configuration, under either locale
    for where in ("C", "de_DE.UTF-8"):
        r = run(fmu_path, str(comma_xml), where, de_locale, tmp_path)
        assert r["result"] is None, f"'0,22' accepted under {where}"
        assert r["tmp"] == str(tmp_path), f"fmpy's extraction would be left in {r['tmp']}"
        assert any("<rudder/chord>: '0,22' is not a number" in m for m in r["messages"]), r["messages"]

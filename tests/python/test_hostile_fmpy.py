"""Hostile files given to the FMU through fmpy's start value `config`
(fmpy.simulate_fmu, as a user would): configurations declaring entities
(amplification: one 100 kB entity referenced 20,000 and 120,000 times in a
value, 2,000 times in a `unit` attribute; nested "billion laughs"), a FIFO
without a writer, /dev/zero, a sparse 2 GB file, and configurations whose
mesh is a FIFO, /dev/zero or the sparse file. Each is refused with the
reason in the FMU's message, in a child process whose address space may grow
by at most 200 MiB past what Python and fmpy take before the call (so that a
file that were expanded or read whole fails at once), and whose peak
resident memory stays under 200 MB; a 30 s alarm ends a child that blocks.

The times are printed, not asserted (the machine is shared); run the file
as a script for the table: `.venv/bin/python tests/python/test_hostile_fmpy.py
[build/FoilingCatamaran.fmu]`."""

import json
import os
import pathlib
import sys
import tempfile
import time
import zipfile

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
LIMIT_MIB = 200

# the child: limits itself after importing fmpy, then simulates with the file
CHILD = r"""
import json, resource, signal, sys, tempfile, time
import fmpy
fmu, config = sys.argv[1], sys.argv[2]
signal.alarm(30)  # a blocking open ends the child instead of the test
def vm(key):
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(key + ":"):
                return int(line.split()[1]) * 1024
base = vm("VmSize")
limit = base + %d * 2**20
resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
messages = []
def logger(env, instance, status, category, message):
    messages.append(message.decode(errors="replace"))
rss0 = vm("VmRSS")
t0 = time.perf_counter()
try:
    fmpy.simulate_fmu(fmu, stop_time=0.1, start_values={"config": config}, logger=logger)
    refused, error = False, ""
except Exception as e:
    refused, error = True, str(e)
elapsed = time.perf_counter() - t0
print(json.dumps({"refused": refused, "error": error, "messages": messages, "seconds": elapsed,
                  "rss_before_mb": rss0 / 2**20, "tmp": tempfile.gettempdir()}))
""" % LIMIT_MIB


def make_files(fmu, d):
    """The hostile files in folder d: {label: (path, expected fragment)}."""
    d = pathlib.Path(d)
    fmu_res = d / "resources-copy"
    fmu_res.mkdir()
    with zipfile.ZipFile(fmu) as zf:
        base = zf.read("resources/yacht.xml").decode()
        (fmu_res / "hull.stl").write_bytes(zf.read("resources/hull.stl"))
    good = base.replace("<file>hull.stl</file>", f"<file>{fmu_res / 'hull.stl'}</file>")
    root = good.index("<yacht")

    def variant(insert="", old=None, new=None):
        text = good[:root] + insert + good[root:]
        return text.replace(old, new, 1) if old else text

    big = "x" * 100000
    decl = f'<!DOCTYPE yacht [<!ENTITY big "{big}">]>\n'
    length = '<length unit="m">13.45</length>'
    laughs = '<!DOCTYPE yacht [\n <!ENTITY l0 "lol">\n' + "".join(
        f' <!ENTITY l{k} "{("&l%d;" % (k - 1)) * 10}">\n' for k in range(1, 10)) + "]>\n"
    doctype = "a document type declaration (<!DOCTYPE ...>) is not accepted"
    files = {}
    for label, name, text in [
        ("entity x 20000 in a value", "amp-value.xml", variant(decl, length, f'<length unit="m">{"&big;" * 20000}</length>')),
        ("entity x 120000 in a value", "amp-value-big.xml",
         variant(decl, length, f'<length unit="m">{"&big;" * 120000}</length>')),
        ("entity x 2000 in a unit", "amp-unit.xml", variant(decl, length, f'<length unit="{"&big;" * 2000}">13.45</length>')),
        ("billion laughs", "laughs.xml", variant(laughs, length, '<length unit="m">&l9;</length>')),
    ]:
        (d / name).write_text(text)
        files[label] = (d / name, doctype)
    fifo, sparse = d / "fifo", d / "sparse-2g"
    os.mkfifo(fifo)
    with open(sparse, "wb") as f:
        f.truncate(2 << 30)
    files["a FIFO"] = (fifo, "a FIFO (named pipe), not a regular file")
    files["/dev/zero"] = (pathlib.Path("/dev/zero"), "a character device, not a regular file")
    files["a sparse 2 GB file"] = (sparse, "over the limit of 1048576 bytes (1 MiB)")
    for label, mesh, why in [("mesh: a FIFO", fifo, "a FIFO (named pipe), not a regular file"),
                             ("mesh: /dev/zero", "/dev/zero", "a character device, not a regular file"),
                             ("mesh: a sparse 2 GB file", sparse, "over the limit of 268435456 bytes (256 MiB)")]:
        path = d / f"mesh-{len(files)}.xml"
        path.write_text(good.replace(f"<file>{fmu_res / 'hull.stl'}</file>", f"<file>{mesh}</file>"))
        files[label] = (path, why)
    return files


def measure(fmu, path, tmpdir):
    """(report dict or None, stderr text, wall seconds, peak RSS MB) of one child.

    The child's TMPDIR is `tmpdir`: fmpy's simulate_fmu extracts the FMU into a
    temporary folder that it removes only when the simulation returns, so every
    refused file would leave one (3-4 MB) in the machine's /tmp."""
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", TMPDIR=str(tmpdir))
    r, w = os.pipe()
    e_r, e_w = os.pipe()
    t0 = time.perf_counter()
    pid = os.fork()
    if pid == 0:
        os.dup2(w, 1)
        os.dup2(e_w, 2)
        os.close(r)
        os.close(e_r)
        try:
            os.execve(sys.executable, [sys.executable, "-c", CHILD, str(fmu), str(path)], env)
        finally:
            os._exit(127)
    os.close(w)
    os.close(e_w)
    with os.fdopen(r) as f_out, os.fdopen(e_r) as f_err:
        out, err = f_out.read(), f_err.read()
    _, status, usage = os.wait4(pid, 0)
    wall = time.perf_counter() - t0
    try:
        report = json.loads(out.strip().splitlines()[-1]) if os.WIFEXITED(status) and out.strip() else None
    except ValueError:
        report = None
    return report, err, wall, usage.ru_maxrss / 1024.0


@pytest.fixture(scope="module")
def hostile(fmu_path, tmp_path_factory):
    return make_files(fmu_path, tmp_path_factory.mktemp("hostile"))


CASES = ["entity x 20000 in a value", "entity x 120000 in a value", "entity x 2000 in a unit", "billion laughs",
         "a FIFO", "/dev/zero", "a sparse 2 GB file", "mesh: a FIFO", "mesh: /dev/zero", "mesh: a sparse 2 GB file"]


@pytest.mark.parametrize("label", CASES)
def test_refused_through_fmpy(fmu_path, hostile, label, tmp_path):
    path, why = hostile[label]
    report, err, wall, rss = measure(fmu_path, path, tmp_path)
    assert report is not None, f"{label}: the child failed (blocked, or out of its {LIMIT_MIB} MiB?): {err}"
    assert report["tmp"] == str(tmp_path), f"{label}: fmpy's extraction would be left in {report['tmp']}"
    print(f"{label}: refused in {report['seconds']:.3f} s (process {wall:.2f} s), peak RSS {rss:.1f} MB")
    assert report["refused"], f"{label}: simulate_fmu accepted {path}"
    assert any(why in m for m in report["messages"]), (label, report["messages"])
    assert rss < 200.0, f"{label}: peak resident memory {rss:.1f} MB"


def main():
    fmu = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ROOT / "build" / "FoilingCatamaran.fmu").resolve()
    with tempfile.TemporaryDirectory() as d:
        files = make_files(fmu, d)
        print("| file | result | simulate_fmu s | process s | peak RSS MB | Python before the call, MB |")
        print("|---|---|---|---|---|---|")
        for label in CASES:
            path, why = files[label]
            report, err, wall, rss = measure(fmu, path, d)
            ok = report is not None and report["refused"] and any(why in m for m in report["messages"])
            seconds = f"{report['seconds']:.3f}" if report else "-"
            before = f"{report['rss_before_mb']:.1f}" if report else "-"
            if ok:
                result = "refused"
            elif report is None:
                result = "no answer (blocked, or out of memory): " + " ".join(err.split())[-120:]
            elif not report["refused"]:
                result = "accepted"
            else:
                result = "refused without the reason: " + " ".join(" ".join(report["messages"]).split())[-120:]
            print(f"| {label} | {result} | {seconds} | {wall:.2f} | "
                  f"{rss:.1f} | {before} |")


if __name__ == "__main__":
    main()

"""The examples of examples/ (examples/README.md), each run by the command the
README documents (with the FMU of the build and output paths in a temporary
folder), and checked against what the example is meant to show, measured
from its output rather than taken from its printed summary; then its output
compared with its expected output beside it, NAME.out
(foilcat_analysis.examples; the sweeps' in test_sweep.py, which runs them).
Every example starts with its problem statement and has its .out.

Run by ctest as python.examples (tests/python/CMakeLists.txt), not as part
of python.fmpy."""

import ast
import csv
import json
import math
import pathlib
import re
import subprocess
import sys

import numpy as np
import pytest

from foilcat_analysis import examples as ex

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
README = (EXAMPLES / "README.md").read_text()


def documented(command):
    """The command as examples/README.md gives it (so the README stays true)."""
    assert command in README, f"examples/README.md does not give the command: {command}"
    return command.split()


def run(cmd, cwd=None, timeout=300):
    r = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=timeout,
                       cwd=cwd)
    assert r.returncode == 0, f"{' '.join(map(str, cmd))}\nstdout: {r.stdout}\nstderr: {r.stderr}"
    return r


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def same_as_out(name, output):
    """The example's output is its .out (numbers within the reference
    results' tolerance, text equal, the machine's fields left out)."""
    diffs = ex.differences(name, output)
    assert not diffs, ex.stale_message(name, diffs)


# ---------------------------------------------------------------------------
# examples/external_autopilot.py

def test_external_autopilot(fmu_path, tmp_path):
    cmd = documented(".venv/bin/python examples/external_autopilot.py")
    out, png = tmp_path / "autopilot.csv", tmp_path / "autopilot.png"
    r = run([sys.executable, ROOT / cmd[1], "--fmu", fmu_path, "--json", "--out", out,
             "--plot", png])
    m = json.loads(r.stdout)
    assert png.read_bytes()[:4] == b"\x89PNG"

    header, rows = read_csv(out)
    col = {n: i for i, n in enumerate(header)}
    runs = {}
    for row in rows:
        runs.setdefault(row[0], []).append([float(x) for x in row[1:]])
    assert set(runs) == {"external", "internal"}
    target = 30.0
    for label, data in runs.items():
        a = np.array(data)
        get = lambda n: a[:, col[n] - 1]  # noqa: E731
        t, psi = get("time"), np.degrees(get("attitude.yaw"))
        assert t[-1] == pytest.approx(60.0)
        # reaches the order and holds it: the last 30 s within 0.5 deg
        hold = t >= 30.0
        assert np.max(np.abs(psi[hold] - target)) < 0.5, label
        # straight before the order (t < 10 s): no heading change
        assert np.max(np.abs(psi[t < 10.0 - 1e-9])) < 1e-3, label
        # the applied rudder within the actuator's limits
        assert np.max(np.abs(np.degrees(get("rudder.angle")))) <= 35.0 + 0.01, label
        # the script's final error is the recorded one
        assert m[label]["final_heading_error"] == pytest.approx(psi[-1] - target, abs=1e-9)
        if label == "external":
            # the PID's order: within +-35 deg and at most 30 deg/s (1.5 deg per step)
            order = np.degrees(get("rudder_order"))
            assert np.max(np.abs(order)) <= 35.0 + 1e-9
            assert np.max(np.abs(np.diff(order))) <= 1.5 + 1e-9
            assert order[t >= 10.0 - 1e-9][1] > 0.0  # to port for a change to port
    ext, itn = m["external"], m["internal"]
    for r_ in (ext, itn):
        assert abs(r_["final_heading_error"]) < 0.1
        assert r_["settling_time"] is not None and 0.0 < r_["settling_time"] < 20.0
    # qualitatively like the internal autopilot: both settle within a few
    # seconds of each other; the PID with its yaw-rate term overshoots less
    # than the internal proportional law with its short derivative time
    assert ext["settling_time"] < 3.0 * itn["settling_time"]
    assert itn["settling_time"] < 3.0 * ext["settling_time"]
    assert 0.0 <= ext["overshoot"] < itn["overshoot"]
    same_as_out("external_autopilot", r.stdout)


def test_external_autopilot_set_refuses_what_is_not_a_real_parameter(fmu_path):
    """--set takes a Real parameter and a finite number; anything else is
    refused with status 2, naming the argument, before any run."""
    for arg in ("solver.maxStp=0.02", "rudder.autopilot=1", "solver.maxStep=fast",
                "solver.maxStep=nan", "attitude.yaw=0"):
        r = subprocess.run([sys.executable, str(EXAMPLES / "external_autopilot.py"), "--fmu",
                            fmu_path, "--set", arg], capture_output=True, text=True, timeout=60)
        assert r.returncode == 2 and f"--set {arg}:" in r.stderr and not r.stdout, (arg, r.stderr)


def test_external_autopilot_bad_options_are_messages(fmu_path, tmp_path):
    """A speed, an FMU file, an output path the script cannot use: a message
    naming the option and the value, no Python traceback. A folder that is
    missing for --out or --plot is found before any run (status 2), a speed
    the FMU refuses (outside the range of initial.speed) once the FMU says
    so (status 1, the FMU's own message above)."""
    notzip = tmp_path / "not.fmu"
    notzip.write_text("not a zip\n")
    cases = [(["--speed", "-5"], 2, "--speed must be a finite number of m/s, not negative, got -5"),
             (["--speed", "nan"], 2, "got nan"),
             (["--speed", "31"], 1, "--speed 31: fmi2SetReal failed"),
             (["--set", "solver.maxStep=-1"], 1, "--set solver.maxStep=-1: fmi2SetReal failed"),
             (["--fmu", str(notzip)], 1, f"--fmu {notzip}: not an FMU"),
             (["--out", str(tmp_path / "no" / "x.csv")], 2, f"no folder {tmp_path / 'no'}"),
             (["--plot", str(tmp_path / "no" / "x.png")], 2, f"no folder {tmp_path / 'no'}"),
             (["--out", str(tmp_path)], 2, "a folder, not a file")]
    for args, status, text in cases:
        cmd = [sys.executable, str(EXAMPLES / "external_autopilot.py")]
        if "--fmu" not in args:
            cmd += ["--fmu", fmu_path]
        r = subprocess.run(cmd + args, capture_output=True, text=True, timeout=60)
        assert r.returncode == status and text in r.stderr, (args, r.returncode, r.stderr)
        assert "Traceback" not in r.stderr and not r.stdout, (args, r.stderr)
    assert "31 is outside [0, 30]" in subprocess.run(
        [sys.executable, str(EXAMPLES / "external_autopilot.py"), "--fmu", fmu_path, "--speed", "31"],
        capture_output=True, text=True, timeout=60).stderr


def test_external_autopilot_summary_in_the_readme():
    """The plain summary examples/README.md quotes is the script's, of the
    metrics of its .out (which the test above compares with a run)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("external_autopilot",
                                                  EXAMPLES / "external_autopilot.py")
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    pinned = json.loads(ex.stored((EXAMPLES / "external_autopilot.out").read_text()))
    text = script.summary(pinned, 30.0, 5.0)
    assert f"```\n{text}```" in README, f"examples/README.md does not quote:\n{text}"


# ---------------------------------------------------------------------------
# examples/input-csv/: a CSV of inputs through the C master

def test_input_csv(master_path, fmu_path, tmp_path):
    cmd = documented("build/bin/foilcat run --inputs examples/input-csv/rudder-steps.csv "
                     "--out rudder-steps.csv")
    cmd = [master_path] + [str(ROOT / c) if c.startswith("examples/") else c for c in cmd[1:]]
    r = run(cmd + ["--fmu", fmu_path, "--json"], cwd=tmp_path)
    m = json.loads(r.stdout)
    assert m["inputs"] == 2 and m["rows"] == 9
    assert m["time_final"] == pytest.approx(70.0)  # the last row's time
    header, rows = read_csv(tmp_path / "rudder-steps.csv")
    a = np.array([[float(x) for x in row] for row in rows])
    assert len(a) == 70 / 0.05 + 1
    col = {n: i for i, n in enumerate(header)}
    t = a[:, 0]

    def at(name, time, scale=1.0):
        return float(a[int(np.argmin(np.abs(t - time))), col[name]]) * scale

    deg = 180.0 / math.pi
    # the rudder steps to +10 deg at 10 s, ramps linearly to -10 deg over
    # 30-34 s (zero at the middle, give or take the actuator's lag), steps to 0
    # at 50 s; each held until the next row
    assert abs(at("rudder.angle", 9.95, deg)) < 1e-9
    assert at("rudder.angle", 29.95, deg) == pytest.approx(10.0, abs=0.05)
    assert abs(at("rudder.angle", 32.0, deg)) < 1.0
    assert at("rudder.angle", 49.95, deg) == pytest.approx(-10.0, abs=0.05)
    assert abs(at("rudder.angle", 70.0, deg)) < 0.05
    # the boat turns to port under +10 deg and back under -10 deg
    assert at("attitude.yaw", 30.0, deg) - at("attitude.yaw", 10.0, deg) > 20.0
    assert at("attitude.yaw", 50.0, deg) < at("attitude.yaw", 34.0, deg) - 10.0
    # the speed order: 5 m/s, ramped to 7 m/s over 40-50 s, held
    assert at("speed", 39.95) == pytest.approx(5.0, abs=0.05)
    assert at("speed", 70.0) == pytest.approx(7.0, abs=0.05)
    assert m["speed_final"] == pytest.approx(7.0, abs=0.05)
    same_as_out("rudder-steps", r.stdout)



# ---------------------------------------------------------------------------
# every example: its problem statement on top, its .out beside it

def example_files():
    out = subprocess.run(["git", "-C", str(ROOT), "ls-files", "examples"], capture_output=True,
                         text=True, check=True).stdout.split()
    return sorted(ROOT / p for p in out if not p.endswith((".md", ".out")))


def statement(path):
    """The problem statement a file starts with: a Python file's docstring,
    a TOML file's leading comment lines."""
    text = path.read_text()
    if path.suffix == ".py":
        return ast.get_docstring(ast.parse(text)) or ""
    lines = []
    for line in text.splitlines():
        if not line.startswith("#"):
            break
        lines.append(line.lstrip("# "))
    return "\n".join(lines)


def documented_commands():
    """{path under examples/ (a file or a folder/): its command} of the
    README's table."""
    return dict(re.findall(r"^\| \[[^\]]+\]\(([^)]+)\) \| `([^`]+)` \|", README, re.M))


def test_every_example_has_its_statement_and_out():
    files = example_files()
    assert files, "no examples"
    table = documented_commands()
    outs = {ROOT / o: name for name, (o, *_rest) in ex.EXAMPLES.items()}
    for path in files:
        rel = path.relative_to(EXAMPLES).as_posix()
        command = next((c for t, c in table.items()
                        if rel == t or (t.endswith("/") and rel.startswith(t))), None)
        assert command, f"examples/{rel}: not in the table of examples/README.md"
        out = path.with_suffix(".out")
        assert out in outs, f"examples/{rel}: no expected output {out.relative_to(ROOT)} in " \
                            f"foilcat_analysis.examples.EXAMPLES"
        name = outs.pop(out)
        text = out.read_text()
        assert text.startswith(f"# {ex.EXAMPLES[name][1]}\n"), f"{out}: not its command's output"
        assert ex.stored(text).strip(), f"{out}: empty"
        if path.suffix == ".csv":
            # the master's reader takes no comment lines: the statement is
            # the README's, in the file's section
            assert path.read_text().startswith("time,"), f"examples/{rel}: a header first"
            section = README.split("## Inputs from a CSV file")[1].split("\n## ")[0]
            text = re.sub(r"\s+", " ", section)
            assert "problem statement" in text and path.name in text, section
        else:
            text = re.sub(r"\s+", " ", statement(path))
        assert command in text, f"examples/{rel}: its problem statement does not give {command}"
        assert "shows" in text, f"examples/{rel}: its problem statement does not say what it shows"
    assert not outs, f"expected outputs of no example: {sorted(map(str, outs))}"

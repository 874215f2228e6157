"""Turning circles and zigzags through the FMU: the fmpy driver of
foilcat_analysis runs them as docs/maneuvers.md says, and agrees with the C
master (`foilcat turning-circle`, `foilcat zigzag`) to 1e-9 relative on every
metric, the /L ones and the IMO markers included, for port and starboard
turns and port- and starboard-first zigzags: both drive the same FMU on the
same communication grid with the same rudder logic, and measure the same
definitions in two implementations."""

import csv
import json
import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
from foilcat_analysis import files
from foilcat_analysis import fmpy_driver as drv
from foilcat_analysis import metrics as mv
from fmuhelp import ANALYSIS


def run_script(args, timeout=300):
    cmd = ANALYSIS + [str(a) for a in args]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    assert r.returncode == 0, f"{' '.join(cmd)}\nstdout: {r.stdout}\nstderr: {r.stderr}"
    return r


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:] if r])


def test_script_turning_circle(fmu_path, model_description, tmp_path):
    out, png = tmp_path / "tc.csv", tmp_path / "tc.png"
    r = run_script(["turning-circle", "--fmu", fmu_path, "--speed", 5, "--rudder", 35,
                    "--foils", "none", "--json", "--out", out, "--plot", png])
    m = json.loads(r.stdout, parse_constant=lambda c: pytest.fail(f"JSON has {c}"))
    for k in mv.TURNING_KEYS + ("rudder_deg", "speed", "execute_time", "imo_advance_max_L",
                                "imo_tactical_diameter_max_L"):
        assert k in m, k
    assert m["rudder_deg"] == 35.0 and m["imo_advance_max_L"] == 4.5
    assert m["speed"] == pytest.approx(5.0, rel=1e-3)
    assert m["execute_time"] == pytest.approx(20.0, abs=1e-9)
    header, data = read_csv(out)
    outputs = [v.name for v in model_description.modelVariables
               if v.causality == "output" and v.type != "String"]
    assert header == ["time"] + outputs
    t = data[:, 0]
    assert t[0] == 0.0 and np.allclose(np.diff(t), 0.05)
    rud = data[:, header.index("rudder.angle")]
    # rudder.command 0 before the execute (the first point at or after 20 s), +35 deg after
    assert np.all(rud[t <= 20.0 + 1e-9] == 0.0)
    # settled to the solver's error control, rtol |a| + atol (the FMU's
    # default tolerance 1e-4 and 1e-2 of it absolute)
    assert rud[-1] == pytest.approx(math.radians(35.0), abs=1e-4 * math.radians(35.0) + 1e-6)
    if math.isfinite(m["heading_change"] or math.nan) and m["heading_change"] >= 720.0:
        assert mv.relative_heading_deg(data[:, header.index("attitude.yaw")], 400)[-1] >= 720
    else:  # no 720 deg: the run went to the default stop time t_e + 300 s
        assert t[-1] == pytest.approx(320.0)
    # the metrics recomputed from the CSV are the same
    again = mv.turning_circle_metrics(files.read_csv(str(out)), 20.0, 35.0)
    for k in ("advance", "tactical_diameter", "steady_diameter", "speed_loss"):
        a, b = m[k], again[k]
        assert (a is None and math.isnan(b)) or a == pytest.approx(b, rel=1e-12), k
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_script_zigzag(fmu_path, tmp_path):
    out = tmp_path / "zz.csv"
    r = run_script(["zigzag", "--fmu", fmu_path, "--speed", 7.717, "--rudder", 20, "--heading",
                    20, "--json", "--out", out, "--plot", tmp_path / "zz.png"])
    m = json.loads(r.stdout, parse_constant=lambda c: pytest.fail(f"JSON has {c}"))
    for k in mv.ZIGZAG_KEYS + ("rudder_deg", "heading_deg", "speed", "execute_time",
                               "imo_first_overshoot_max"):
        assert k in m, k
    assert m["imo_first_overshoot_max"] == 25.0
    header, data = read_csv(out)
    t, rud = data[:, 0], data[:, header.index("rudder.angle")]
    assert np.all(rud[t <= 20.0 + 1e-9] == 0.0)
    if not m["reversal_times"]:
        # never reached +20 deg: +20 deg rudder to the default stop time
        assert t[-1] == pytest.approx(220.0)
        assert rud[-1] == pytest.approx(math.radians(20.0), rel=1e-9)
    assert (tmp_path / "zz.png").stat().st_size > 10000
    # human-readable output without --json
    r = run_script(["metrics", "zigzag", out, "--rudder", 20, "--heading", 20])
    assert "first_overshoot" in r.stdout


def test_script_refuses_bad_input(fmu_path, tmp_path):
    r = subprocess.run(ANALYSIS + ["turning-circle", "--fmu",
                        str(tmp_path / "none.fmu")], capture_output=True, text=True, timeout=60)
    assert r.returncode == 1 and "FMU not found" in r.stderr
    r = subprocess.run(ANALYSIS + ["turning-circle", "--fmu", fmu_path,
                        "--set", "no.such.variable=1"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 1 and "no.such.variable" in r.stderr


@pytest.mark.parametrize("args,message", [
    (["zigzag", "--heading", "0"], "--heading must be above 0 and at most 90 deg, got 0"),
    (["zigzag", "--heading", "120"], "--heading must be above 0 and at most 90 deg, got 120"),
    (["zigzag", "--rudder", "0"], "--rudder for zigzag must be within -90..90 deg and not 0, got 0"),
    (["turning-circle", "--rudder", "100"], "--rudder must be within -90..90 deg, got 100"),
    (["turning-circle", "--speed", "nan"], "--speed must be a finite number, got nan"),
    (["turning-circle", "--stop-time", "0"], "--stop-time must be positive, got 0"),
    (["zigzag", "--approach", "-1"], "--approach must not be negative, got -1"),
])
def test_script_refuses_what_the_master_refuses(fmu_path, args, message):
    """The master's ranges (tools/master/maneuver.c): status 2 and a message
    naming the option and its value, before any run (a zigzag with a checking
    heading of 0 ran through fmpy and printed metrics)."""
    r = subprocess.run(ANALYSIS + args + ["--fmu", fmu_path], capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 2 and message in r.stderr and not r.stdout, (r.returncode, r.stderr)


def test_table_of_a_missing_or_bad_file(tmp_path):
    """`table` names a missing file as missing (it said 'Expecting value: line
    1 column 1'), a file that is no metrics object as such, and exits 1 when
    any file could not be read, after the table of the others."""
    good = tmp_path / "good.json"
    good.write_text(json.dumps({"tactical_diameter": 30.0}))
    (tmp_path / "list.json").write_text("[1, 2]")
    r = subprocess.run(ANALYSIS + ["table", str(good), str(tmp_path / "none.json"),
                                   str(tmp_path / "list.json")],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 1 and "good" in r.stdout, (r.returncode, r.stdout, r.stderr)
    assert f"{tmp_path / 'none.json'}: no such file" in r.stderr, r.stderr
    assert f"{tmp_path / 'list.json'}: not a metrics JSON object" in r.stderr, r.stderr
    assert "Traceback" not in r.stderr


# ---------------------------------------------------------------------------
# the C master and the fmpy script on the same cases

CASES = [  # scenario, arguments of both, the fmpy driver's keywords
    ("turning-circle", ["--speed", "5", "--rudder", "35"], dict(speed=5.0, rudder_deg=35.0)),
    ("turning-circle", ["--froude", "0.3", "--rudder", "-35"], dict(fn=0.3, rudder_deg=-35.0)),
    ("zigzag", ["--speed", "7.717", "--rudder", "20", "--heading", "20"],
     dict(speed=7.717, rudder_deg=20.0, heading_deg=20.0)),
    ("zigzag", ["--speed", "7.717", "--rudder", "-10", "--heading", "10"],
     dict(speed=7.717, rudder_deg=-10.0, heading_deg=10.0)),
]


def _num(v):
    return math.nan if v is None else float(v)


@pytest.mark.parametrize("scenario,args,kw", CASES,
                         ids=["turning-circle-5", "turning-circle-Fn0.3-starboard", "zigzag-20-20",
                              "zigzag-10-10-starboard-first"])
def test_master_and_fmpy_agree(master_path, fmu_path, tmp_path, scenario, args, kw):
    out_csv = tmp_path / "master.csv"
    cmd = [master_path, scenario, "--fmu", fmu_path, "--foils", "none"] + args + \
          ["--out", str(out_csv), "--json"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    if r.returncode != 0 and "unknown scenario" in r.stderr:
        pytest.skip(f"the C master has no '{scenario}' scenario yet: {r.stderr.strip()}")
    assert r.returncode == 0, f"{' '.join(cmd)}\nstdout: {r.stdout}\nstderr: {r.stderr}"
    master = json.loads(r.stdout)
    assert isinstance(master, dict)
    kw = dict(kw)
    if "fn" in kw:  # the speed of a Froude number, with the FMU's own L and g
        c = drv.configuration_constants(fmu_path)
        kw["speed"] = kw.pop("fn") * math.sqrt(c["gravity"] * c["length"])
    run = drv.run_turning_circle if scenario == "turning-circle" else drv.run_zigzag
    series, mine = run(fmu=fmu_path, foils=0, **kw)
    keys = [k for k, v in master.items() if isinstance(v, (int, float)) or v is None]
    keys = [k for k in keys if k not in ("approach_speed",)]

    def diagnostics():
        """Where the two runs differ, for the failure message."""
        lines = [f"master: {json.dumps({k: master.get(k) for k in keys})}",
                 f"fmpy:   {json.dumps(files.to_jsonable({k: mine.get(k) for k in keys}))}"]
        try:
            mc = files.read_csv(str(out_csv))
            n = min(len(mc["time"]), len(series["time"]))
            lines.append(f"rows: master {len(mc['time'])}, fmpy {len(series['time'])}")
            for name in ("rudder.angle", "attitude.yaw", "position.x", "position.y"):
                if name in mc:
                    d = np.max(np.abs(mc[name][:n] - series[name][:n]))
                    lines.append(f"max |{name} master - fmpy| over {n} rows: {d:.3g}")
        except (OSError, ValueError, KeyError) as e:
            lines.append(f"(no series comparison: {e})")
        return "\n".join(lines)

    # the same keys, in the same order, the markers included
    mine_keys = [k for k, v in mine.items() if not isinstance(v, list)]
    assert mine_keys == keys, f"keys: master {keys}, fmpy {mine_keys}"
    for k in keys:
        a, b = _num(master[k]), _num(mine[k])
        if math.isnan(a) or math.isnan(b):
            assert math.isnan(a) and math.isnan(b), \
                f"{k}: only one side is NaN (master {a}, fmpy {b})\n{diagnostics()}"
            continue
        assert abs(a - b) <= 1e-9 * max(abs(a), abs(b)) + 1e-12, \
            f"{k}: master {a!r} and fmpy {b!r} differ by more than 1e-9\n{diagnostics()}"
    # the maneuver happened: the metrics compared are not all NaN
    assert math.isfinite(_num(master["advance" if scenario == "turning-circle"
                                     else "second_overshoot"]))

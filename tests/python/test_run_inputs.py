"""`foilcat run --inputs FILE.csv` against `foilcat turning-circle`: the
turning circle's rudder order (0 until the execute at t_e = 20 s, then
+35 deg, docs/maneuvers.md) written as a CSV with a step at 20 s, and the
scenario's set-up given as options, must reproduce the scenario's run: the
same time series and, measured independently by foilcat_analysis.metrics from the
run's CSV, the same advance, tactical diameter and steady diameter as the
master's own turning-circle metrics."""

import json
import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
from foilcat_analysis import files
from foilcat_analysis import metrics as mv

SPEED, RUDDER, TE = 5.0, 35.0, 20.0


def master(cmd, timeout=300):
    r = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=timeout)
    assert r.returncode == 0, f"{' '.join(map(str, cmd))}\nstdout: {r.stdout}\nstderr: {r.stderr}"
    return json.loads(r.stdout)


def test_rudder_step_csv_reproduces_turning_circle(master_path, fmu_path, tmp_path):
    tc_csv, run_csv, inputs = tmp_path / "tc.csv", tmp_path / "run.csv", tmp_path / "rudder.csv"
    tc = master([master_path, "turning-circle", "--fmu", fmu_path, "--speed", SPEED,
                 "--rudder", RUDDER, "--json", "--out", tc_csv])
    assert tc["heading_change"] >= 720.0  # the scenario stopped at 720 deg
    tc_series = files.read_csv(str(tc_csv))
    t_end = float(tc_series["time"][-1])

    inputs.write_text("time,rudder.command\n"
                      f"0,0\n{TE!r},0\n{TE!r},{math.radians(RUDDER)!r}\n")
    run = master([master_path, "run", "--inputs", inputs, "--fmu", fmu_path,
                  "--speed", SPEED, "--foils", "none", "--set", "propulsion.mode=2",
                  "--set", "rudder.autopilot=false", "--set", "initial.heading=0",
                  "--set", "wing.feather=true",
                  "--stop-time", repr(t_end), "--json", "--out", run_csv])
    s = files.read_csv(str(run_csv))

    # the same communication grid and the same series
    assert np.array_equal(s["time"], tc_series["time"])
    for name in ("position.x", "position.y", "attitude.yaw", "attitude.roll", "speed",
                 "rudder.angle"):
        assert np.array_equal(s[name], tc_series[name]), name  # bit for bit
    rud = np.asarray(s["rudder.angle"])
    t = np.asarray(s["time"])
    assert np.all(rud[t < TE - 1e-9] == 0.0)  # zero before the step
    assert abs(rud[-1] - math.radians(RUDDER)) < 1e-4  # held after the last row

    # the run's own metrics
    assert run["time_final"] == pytest.approx(t_end, abs=1e-12)
    # run's heading change is from t = 0, the turning circle's from the
    # execute: they differ by the heading at the execute (the approach's
    # yaw, of order 1e-8 deg with the wing feathered to the relative wind)
    yaw_e = math.degrees(float(np.interp(TE, t, np.asarray(s["attitude.yaw"]))) - float(s["attitude.yaw"][0]))
    assert run["heading_change"] == pytest.approx(tc["heading_change"] + yaw_e, rel=1e-12)
    assert run["rudder_max"] == pytest.approx(RUDDER, abs=0.01)

    # turning-circle metrics measured from the run's CSV (Python) against the
    # master's turning-circle scenario (C)
    m = mv.turning_circle_metrics(s, TE, RUDDER)
    for k in ("advance", "transfer", "tactical_diameter", "steady_diameter", "speed_loss", "roll_mean"):
        assert math.isfinite(m[k]) and m[k] == pytest.approx(tc[k], rel=1e-12), k


def test_run_drives_any_fmu(master_path, tmp_path):
    """`foilcat run` is a general importer: on the tests' own Lag.fmu (a
    first-order lag dx/dt = (u - x) / tau, none of the yacht's variables,
    tests/fmu/lag) the inputs of a CSV, u = 1 then 0 from t = 1 s, give the
    closed-form response at every communication point, with tau set by --set."""
    import os

    lag = os.environ.get("FOILCAT_LAG_FMU")
    if not lag:
        pytest.skip("FOILCAT_LAG_FMU not set (ctest sets it)")
    out = tmp_path / "lag.csv"
    m = master([master_path, "run", "--fmu", lag, "--inputs",
                str(ROOT / "tests" / "fmu" / "inputs" / "lag-steps.csv"), "--set", "tau=0.25",
                "--out", out, "--json"])
    assert m["outputs"] == 1 and m["time_final"] == 2.0 and "x_final" not in m
    s = files.read_csv(str(out))
    t, x = s["time"], s["x"]
    exact = np.where(t <= 1.0, 1.0 - np.exp(-t / 0.25),
                     (1.0 - math.exp(-1.0 / 0.25)) * np.exp(-(t - 1.0) / 0.25))
    assert len(t) == 41 and np.max(np.abs(x - exact)) < 1e-14

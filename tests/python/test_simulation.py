"""Co-simulation of the FMU with fmpy: the default experiment, a straight run,
and agreement with the C master driving the same FMU."""

import csv
import json
import math
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu

from fmuhelp import Importer

STEP = 0.05  # communication step of the straight runs, s


def test_simulate_default_experiment(fmu_path, model_description):
    """`fmpy simulate FMU` with no options: runs, every output finite."""
    result = simulate_fmu(fmu_path)
    outputs = [v.name for v in model_description.modelVariables if v.causality == "output"]
    assert len(result) >= 2
    missing = [n for n in outputs if n not in result.dtype.names]
    assert missing == [], f"outputs not recorded: {missing}"
    bad = [n for n in outputs if not np.all(np.isfinite(result[n].astype(float)))]
    assert bad == [], f"non-finite outputs: {bad}"
    de = model_description.defaultExperiment
    if de is not None and de.stopTime is not None:
        assert math.isclose(result["time"][-1], float(de.stopTime), rel_tol=1e-9, abs_tol=1e-9)


def vr_of(md, name):
    for v in md.modelVariables:
        if v.name == name:
            return v.valueReference
    raise KeyError(name)


def straight_with_fmpy(importer, md, speed, stop_time, step, solver=2):
    """A straight run as the C master's `straight` scenario sets it up:
    prescribed-speed propulsion, initial surge speed = set point = `speed`.
    Communication points t_n = n * step, the last one stop_time. Returns (time, {output: array})."""
    names = ["position.x", "position.y", "position.z", "speed", "velocity.u",
             "attitude.roll", "attitude.pitch", "attitude.yaw"]
    vr = {n: vr_of(md, n) for n in names}
    n_steps = int(round(stop_time / step))
    times = [0.0]
    rows = []
    # the C master's order: setupExperiment, the settings, initialisation
    with importer.instance("instantiated") as s:
        s.setupExperiment(startTime=0.0, stopTime=stop_time)
        s.setInteger([vr_of(md, "solver")], [solver])
        s.setInteger([vr_of(md, "propulsion.mode")], [1])
        s.setReal([vr_of(md, "initial.speed")], [speed])
        s.setReal([vr_of(md, "autopilot.speed")], [speed])
        s.enterInitializationMode()
        s.exitInitializationMode()
        rows.append(s.getReal([vr[n] for n in names]))
        t = 0.0
        for i in range(n_steps):
            t_next = stop_time if i + 1 == n_steps else (i + 1) * step
            s.doStep(currentCommunicationPoint=t, communicationStepSize=t_next - t)
            t = t_next
            times.append(t)
            rows.append(s.getReal([vr[n] for n in names]))
        s.terminate()
    data = np.array(rows)
    return np.array(times), {n: data[:, i] for i, n in enumerate(names)}


@pytest.fixture(scope="module")
def importer(unzipped, model_description):
    imp = Importer(unzipped, model_description, name="straight")
    yield imp
    imp.close()


def test_straight_run_holds_speed(importer, model_description):
    t, out = straight_with_fmpy(importer, model_description, speed=5.0, stop_time=20.0, step=STEP)
    assert math.isclose(t[-1], 20.0)
    assert np.all(np.isfinite(np.array(list(out.values()))))
    dev = np.max(np.abs(out["speed"] - 5.0))
    assert dev <= 1e-3, f"speed deviates from 5 m/s by {dev:g}"
    x_travel = out["position.x"][-1] - out["position.x"][0]
    assert abs(x_travel - 100.0) <= 0.05, f"x travelled {x_travel:.6f} m in 20 s"
    # straight: no sideways travel, no yaw
    assert np.max(np.abs(out["position.y"])) < 1e-6
    assert np.max(np.abs(out["attitude.yaw"])) < 1e-6


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    body = np.array([[float(x) for x in r] for r in rows[1:] if r])
    return {name: body[:, i] for i, name in enumerate(header)}


def test_master_and_fmpy_agree(importer, model_description, master_path, fmu_path, tmp_path):
    """`foilcat straight --json` and fmpy drive the same FMU with the same
    communication step: the final x agrees within 1e-9 relative."""
    out_csv = tmp_path / "straight.csv"
    cmd = [master_path, "straight", "--fmu", fmu_path, "--speed", "5", "--stop-time", "20",
           "--step", str(STEP), "--set", "solver=2", "--out", str(out_csv), "--json"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, f"{' '.join(cmd)}\nstdout: {r.stdout}\nstderr: {r.stderr}"
    metrics = json.loads(r.stdout)
    assert isinstance(metrics, dict)
    master = read_csv(out_csv)
    assert math.isclose(master["time"][-1], 20.0, rel_tol=1e-12)

    t, out = straight_with_fmpy(importer, model_description, speed=5.0, stop_time=20.0, step=STEP)
    assert len(master["time"]) == len(t)
    # x_final of the JSON metrics (printed with %.17g), the CSV's last row otherwise
    x_master = float(metrics.get("x_final", master["position.x"][-1]))
    assert x_master == master["position.x"][-1]
    x_fmpy = out["position.x"][-1]
    assert math.isclose(x_master, x_fmpy, rel_tol=1e-9), \
        f"final x: master {x_master!r}, fmpy {x_fmpy!r}"


@pytest.mark.parametrize("max_step", [0.05, 1.0])
def test_one_long_step_at_tight_tolerance(importer, model_description, max_step):
    """One 60 s communication step in the paper's wave at a relative
    tolerance of 1e-10: the adaptive solver takes many more internal steps
    than in an ordinary run and must not run out of its step budget (it
    did, at solver.maxStep 1.0, when the budget fell with a larger maxStep)."""
    md = model_description
    names = ["waves.height", "waves.length", "solver.maxStep", "initial.speed", "autopilot.speed"]
    with importer.instance("instantiated") as s:
        s.setupExperiment(tolerance=1e-10, startTime=0.0)
        s.setReal([vr_of(md, n) for n in names], [0.538, 13.45, max_step, 5.0, 5.0])
        s.enterInitializationMode()
        s.exitInitializationMode()
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=60.0)  # raises on fmi2Discard
        x, speed = s.getReal([vr_of(md, "position.x"), vr_of(md, "speed")])
        assert 250.0 < x < 350.0 and abs(speed - 5.0) < 0.1, (x, speed)
        s.terminate()

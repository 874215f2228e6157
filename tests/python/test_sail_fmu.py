"""The wing sail through the FMU (fmpy): wind from starboard heels the boat
to port, the apparent wind is reported, sailing under the wing with its
trim controller moves the boat, and a harsh gust on the beam capsizes it
into fmi2Discard with fmi2Terminated true, the last successful time and
finite outputs, not NaN or a crash."""

import math

import numpy as np
import pytest
from fmpy import read_model_description, extract
from fmpy.fmi2 import FMU2Slave, fmi2Terminated, fmi2LastSuccessfulTime, fmi2Discard


def open_fmu(fmu_path, tmp_path, start):
    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    kind = {v.name: v.type for v in md.modelVariables}
    unzipdir = extract(fmu_path, unzipdir=str(tmp_path / "fmu"))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName="sail")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    for name, value in start.items():
        if kind[name] == "Real":
            fmu.setReal([vr[name]], [value])
        elif kind[name] == "Boolean":
            fmu.setBoolean([vr[name]], [value])
        else:
            fmu.setInteger([vr[name]], [value])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu, vr


def test_sailing_under_the_wing(fmu_path, tmp_path):
    fmu, vr = open_fmu(fmu_path, tmp_path, {
        "propulsion.mode": 3, "wing.controller": True, "initial.speed": 4.0,
        "wind.speed": 8.0, "wind.direction": -math.radians(90.0), "autopilot.speed": 8.0,
        "rudder.autopilot": True})
    t = 0.0
    for _ in range(600):
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=0.05)
        t += 0.05
    out = fmu.getReal([vr["speed"], vr["attitude.roll"], vr["wind.apparentAngle"], vr["force.sail.X"],
                       vr["propulsion.thrust"], vr["wing.angle"]])
    fmu.terminate()
    fmu.freeInstance()
    speed, roll, awa, sail_x, thrust, wing = out
    assert thrust == 0.0, "sail mode: no propulsion thrust"
    assert sail_x > 0.0, f"the wing drives the boat (X {sail_x} N)"
    assert speed > 2.0, f"and it sails ({speed} m/s)"
    assert roll < 0.0, f"wind from starboard heels to port (roll {roll})"
    assert awa < 0.0, "apparent wind from starboard"
    assert abs(wing) <= math.radians(90.0) + 1e-9, "wing within its limits"


def test_capsize_ends_in_discard(fmu_path, tmp_path):
    fmu, vr = open_fmu(fmu_path, tmp_path, {
        "initial.speed": 5.0, "autopilot.speed": 5.0, "wind.speed": 60.0,
        "wind.direction": -math.radians(90.0), "wing.command": -math.radians(10.0)})
    t, discarded = 0.0, False
    for _ in range(400):
        try:
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=0.05)
        except Exception as e:  # fmpy raises on a status above fmi2Warning
            assert "fmi2Discard" in str(e) or str(fmi2Discard) in str(e), str(e)
            discarded = True
            break
        t += 0.05
    assert discarded, "60 m/s on the beam must capsize the yacht"
    assert fmu.getBooleanStatus(fmi2Terminated) == 1
    last = fmu.getRealStatus(fmi2LastSuccessfulTime)
    assert last == pytest.approx(t), "the last successful time is the last completed point"
    values = fmu.getReal(list(vr[n] for n in ("attitude.roll", "position.z", "force.total.K")))
    assert all(np.isfinite(values)), f"outputs finite after the discard: {values}"
    fmu.terminate()
    fmu.freeInstance()

"""Driving the FMU with fmpy, as an importer does: FMU2Slave (instantiate,
setupExperiment, parameters, initialisation, the doStep loop with the rudder
logic of the maneuver at every communication point, terminate, free), every
non-String output recorded. The maneuvers' set-up is the master's
(docs/maneuvers.md), so that the two can be compared; so are a velocity
polar's points (run_polar_point: the set-up and steady-state criterion of
`foilcat polar`, docs/polars.md)."""

import contextlib
import math
import os
import shutil
import sys
import tempfile

import numpy as np

from .metrics import (APPROACH, DEG2RAD, NAN, STEP, TURN_EXTRA, ZIGZAG_EXTRA, RAD2DEG,
                      TurningCircleLogic, ZigzagLogic, time_average, turning_circle_metrics,
                      zigzag_metrics)
from .paths import default_fmu


class ManeuverError(RuntimeError):
    pass


def _scratch_parent():
    """Where a run extracts the FMU: inside the Dask worker's own local
    directory when it runs as a sweep's task (distributed purges the folder
    of a worker that was killed, e.g. restarted by its nanny after
    --case-timeout, when the next worker starts on that machine, and removes
    it when the worker closes), else the system's temporary folder (None)."""
    try:
        from distributed import get_worker
        return get_worker().local_directory
    except (ImportError, ValueError, AttributeError):  # not in a worker
        return None


def _parse_value(type_, text):
    if type_ == "Real":
        return float(text)
    if type_ in ("Integer", "Enumeration"):
        return int(text)
    if type_ == "Boolean":
        low = str(text).strip().lower()
        if low not in ("true", "false", "1", "0"):
            raise ValueError(f"not a Boolean: {text!r}")
        return low in ("true", "1")
    return str(text)


def simulate(logic, fmu=None, speed=5.0, stop_time=None, step=STEP, foils=None, settings=()):
    """Run one maneuver through the FMU with fmpy. `logic` gives the rudder
    command at each communication point (TurningCircleLogic, ZigzagLogic) and
    ends the run when it is done. `settings`: (name, value text) pairs
    applied last, as the master's --set. Returns the series: {"time": array,
    output name: array}, every non-String output at every point."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    fmu = fmu or default_fmu()
    if not os.path.isfile(fmu):
        raise ManeuverError(f"FMU not found: {fmu} (build it with tools/setup.sh)")
    if not (math.isfinite(step) and step > 0):
        raise ManeuverError(f"communication step {step} must be finite and positive")
    if stop_time is None:
        stop_time = logic.execute_time + (TURN_EXTRA if isinstance(logic, TurningCircleLogic)
                                          else ZIGZAG_EXTRA)
    if not stop_time > 0:
        raise ManeuverError(f"stop time {stop_time} must be after the start time 0")
    md = read_model_description(fmu)
    var = {v.name: v for v in md.modelVariables}
    outs = [v for v in md.modelVariables if v.causality == "output" and v.type != "String"]
    by_type = {}
    for i, v in enumerate(outs):
        by_type.setdefault(v.type, ([], []))
        by_type[v.type][0].append(v.valueReference)
        by_type[v.type][1].append(i)

    def vr(name):
        if name not in var:
            raise ManeuverError(f"the FMU has no variable '{name}'")
        return var[name].valueReference

    assign = [("initial.speed", "Real", speed), ("autopilot.speed", "Real", speed),
              ("initial.heading", "Real", 0.0), ("rudder.autopilot", "Boolean", False),
              ("propulsion.mode", "Integer", 2), ("rudder.command", "Real", 0.0),
              ("wing.feather", "Boolean", True)]
    if foils is not None:
        assign.append(("foils", "Integer", int(foils)))
    for name, text in settings:
        if name not in var:
            raise ManeuverError(f"--set: the FMU has no variable '{name}'")
        try:
            assign.append((name, var[name].type, _parse_value(var[name].type, text)))
        except ValueError as e:
            raise ManeuverError(f"--set {name}={text}: {e}") from None

    nsteps = max(1, int(math.ceil(stop_time / step - 1e-9)))
    tmp = tempfile.mkdtemp(prefix="foilcat-maneuver-", dir=_scratch_parent())
    slave = None
    rows, times = [], []
    stack = contextlib.ExitStack()
    try:
        extract(fmu, tmp)
        slave = FMU2Slave(guid=md.guid, unzipDirectory=tmp,
                          modelIdentifier=md.coSimulation.modelIdentifier,
                          instanceName="maneuvers")
        # fmpy's default callbacks (their native proxy formats the FMU's
        # "%s" messages; a second proxy would replace fmpy's one global
        # logger slot); the messages they print go to stderr, so that
        # --json keeps stdout clean
        stack.enter_context(contextlib.redirect_stdout(sys.stderr))
        slave.instantiate()
        slave.setupExperiment(startTime=0.0, stopTime=stop_time)
        for name, type_, value in assign:
            r = vr(name)
            try:
                if type_ == "Real":
                    slave.setReal([r], [float(value)])
                elif type_ in ("Integer", "Enumeration"):
                    slave.setInteger([r], [int(value)])
                elif type_ == "Boolean":
                    slave.setBoolean([r], [bool(value)])
                else:
                    slave.setString([r], [str(value)])
            except Exception as e:  # fmpy raises on a status above fmi2Warning
                raise ManeuverError(f"setting {name}={value}: {e}") from None
        try:
            slave.enterInitializationMode()
            slave.exitInitializationMode()
        except Exception as e:  # the FMU did not accept the configuration
            raise ManeuverError(f"initialisation: {e}") from None
        vr_cmd = vr("rudder.command")
        i_yaw = [v.name for v in outs].index("attitude.yaw")

        def record(t):
            row = [NAN] * len(outs)
            for type_, (vrs, cols) in by_type.items():
                if type_ == "Real":
                    vals = slave.getReal(vrs)
                elif type_ == "Boolean":
                    vals = [1.0 if b else 0.0 for b in slave.getBoolean(vrs)]
                else:
                    vals = slave.getInteger(vrs)
                for c, val in zip(cols, vals):
                    row[c] = float(val)
            times.append(t)
            rows.append(row)
            return row

        def step_to(t0, t1):
            try:
                slave.doStep(currentCommunicationPoint=t0, communicationStepSize=t1 - t0)
            except Exception as e:
                raise ManeuverError(f"fmi2DoStep failed at t={t0:.9g} (h={t1 - t0:.9g}): {e}") \
                    from None

        def retry(t1):  # the watched step again, from its state, to t1: its row replaces the last
            slave.setFMUstate(snap)
            step_to(tk, t1)
            times.pop()
            rows.pop()
            return record(t1)

        row = record(0.0)
        observe = getattr(logic, "observe", None)  # a logic that reads every output
        watch = getattr(logic, "watch", None)  # a logic with events to locate (ZigzagLogic)
        if watch is not None:
            logic.grid_step = step
        cs = md.coSimulation
        locate = watch is not None and cs.canGetAndSetFMUstate and \
            cs.canHandleVariableCommunicationStepSize
        names = [v.name for v in outs]
        tk, k, events, snap = 0.0, 0, 0, None
        try:
            # as tools/master/sim.c's loop, with the same arithmetic and the same FMI
            # calls, but for the FMU state: a new one each time here, there one overwritten
            while k < nsteps:
                if observe is not None:
                    observe(tk, row, names)
                cmd = logic.command_deg(len(rows) - 1, tk, row[i_yaw])
                if logic.done:
                    break
                if cmd is not None:  # None: the rudder order is left as it is
                    slave.setReal([vr_cmd], [cmd * DEG2RAD])
                t_next = stop_time if k + 1 == nsteps else (k + 1) * step
                watched, g0 = False, 0.0
                if locate and events < logic.n_reversals and watch():
                    g0 = logic.event(None)
                    watched = g0 < 0.0
                    if watched:
                        if snap is not None:
                            slave.freeFMUstate(snap)
                            snap = None
                        snap = slave.getFMUstate()
                step_to(tk, t_next)
                row = record(t_next)
                g1 = logic.event(row[i_yaw]) if watched else 0.0
                if not (watched and g1 > logic.EVENT_TOL):
                    tk, k = t_next, k + 1
                    continue
                # the checking heading is in (tk, t_next]: regula falsi (Illinois)
                a, ga, b, gb, fb = tk, g0, t_next, g1, g1  # fb: event(b); ga, gb halved
                eps = 1e-9 * max(1.0, abs(t_next))  # no try closer to an end
                at_b, side = True, 0
                for _ in range(60):
                    if not fb > logic.EVENT_TOL or not b - a > 2.0 * eps:
                        break
                    t = b - gb * (b - a) / (gb - ga)
                    if not (a < t < b):
                        t = 0.5 * (a + b)
                    t = min(max(t, a + eps), b - eps)
                    row = retry(t)
                    g = logic.event(row[i_yaw])
                    if g >= 0.0:
                        b, gb, fb, at_b = t, g, g, True
                        if side == 1:
                            ga *= 0.5
                        side = 1
                    else:
                        a, ga, at_b = t, g, False
                        if side == -1:
                            gb *= 0.5
                        side = -1
                if not at_b:  # the last try fell short: back to the end past the heading
                    row = retry(b)
                events += 1
                tk = b
                if b == t_next:
                    k += 1
            else:
                logic.command_deg(len(rows) - 1, tk, row[i_yaw])  # the last point, for completeness
        finally:
            if snap is not None:
                slave.freeFMUstate(snap)
        for r in getattr(logic, "reversals", ()):
            if r.get("past", 0.0) > logic.LATE:
                why = ("the heading changed faster than the communication step allows for; a "
                       "shorter step") if locate else \
                    "the FMU cannot get and set its state or vary its communication step"
                print(f"foilcat-analysis zigzag: reversal at t={r['applied_time']:.9g} s, "
                      f"{r['past']:.3g} deg past the checking heading: the crossing was not "
                      f"located ({why})", file=sys.stderr)
        slave.terminate()
    finally:
        if slave is not None and getattr(slave, "component", None) is not None:
            try:
                slave.freeInstance()
            except Exception:
                pass
        stack.close()
        shutil.rmtree(tmp, ignore_errors=True)
    data = np.array(rows, dtype=float).reshape(len(rows), len(outs))
    series = {"time": np.array(times)}
    for i, v in enumerate(outs):
        series[v.name] = data[:, i]
    return series


def run_turning_circle(fmu=None, speed=5.0, rudder_deg=35.0, execute_time=APPROACH,
                       stop_time=None, step=STEP, foils=None, settings=()):
    """Simulate and measure a turning circle: (series, metrics)."""
    logic = TurningCircleLogic(rudder_deg, execute_time)
    if stop_time is None:
        stop_time = execute_time + TURN_EXTRA
    s = simulate(logic, fmu, speed, stop_time, step, foils, settings)
    return s, turning_circle_metrics(s, execute_time, rudder_deg)


def run_zigzag(fmu=None, speed=5.0, rudder_deg=20.0, heading_deg=20.0, execute_time=APPROACH,
               stop_time=None, step=STEP, foils=None, settings=()):
    """Simulate and measure a zigzag: (series, metrics)."""
    logic = ZigzagLogic(rudder_deg, heading_deg, execute_time)
    if stop_time is None:
        stop_time = execute_time + ZIGZAG_EXTRA
    s = simulate(logic, fmu, speed, stop_time, step, foils, settings)
    return s, zigzag_metrics(s, execute_time, rudder_deg, heading_deg)


def classify_failure(message):
    """"refused" when the FMU (or the master) did not accept the
    configuration, before the first step; "failed" when the simulation
    stopped on the way (the message names fmi2DoStep)."""
    return "failed" if "fmi2DoStep" in message else "refused"


class StraightLogic:
    """`foilcat straight`: no rudder order (rudder.command keeps its start
    value, 0 or what `settings` gave), never done before the stop time."""

    execute_time = 0.0
    done = False

    def command_deg(self, k, t, yaw):
        return None


def run_straight(fmu, speed, stop_time, step, foils, settings):
    """`foilcat straight` (tools/master/straight.c): the FMU's defaults
    (prescribed surge speed, propulsion.mode 1; the rudder at rudder.command
    = 0) with initial.speed = autopilot.speed = U0, and the time averages of
    the whole run (trapezoidal, as the master's fcm_mean)."""
    # simulate's set-up differs from the FMU's defaults only in
    # propulsion.mode (2 there) and wing.feather (true there): put the
    # defaults back, before the case's --set
    s = simulate(StraightLogic(), fmu, speed, stop_time, step, foils,
                 [("propulsion.mode", "1"), ("wing.feather", "false")] + list(settings))
    t = s["time"]
    return dict(speed_mean=time_average(t, s["speed"]), x_final=float(s["position.x"][-1]),
                y_final=float(s["position.y"][-1]),
                roll_mean=time_average(t, s["attitude.roll"]) * RAD2DEG,
                pitch_mean=time_average(t, s["attitude.pitch"]) * RAD2DEG,
                heave_mean=time_average(t, s["position.z"]),
                thrust_mean=time_average(t, s["propulsion.thrust"]))


CONSTANTS = {"length": "yacht.length", "gravity": "environment.gravity", "draft": "yacht.draft",
             "z_rest": "position.zRest"}


def configuration_constants(fmu=None, settings=()):
    """{length, gravity, draft, z_rest}: the FMU's yacht.length,
    environment.gravity, yacht.draft and position.zRest for these settings
    (a `config` among them names another yacht), read after the
    initialisation; what the speeds of Froude numbers need before a run.
    NaN for what the FMU does not have."""
    s = simulate(StraightLogic(), fmu, 0.0, STEP, STEP, None,
                 [("propulsion.mode", "0")] + list(settings))
    return {k: float(s[v][-1]) if v in s else NAN for k, v in CONSTANTS.items()}


# ---------------------------------------------------------------------------
# the polar (tools/master/polar.c, docs/polars.md): the same set-up, the same
# steady-state criterion, on the same communication grid

POLAR_WINDOW = 10.0          # s, the window of the steady-state criterion
POLAR_SETTLE_WINDOWS = 3     # the criterion is tried from 3 windows on
POLAR_SPEED_RANGE = 0.01     # range of speed over the window / its mean
POLAR_ROLL_RANGE = 0.5       # deg, range of heel
POLAR_Z_RANGE = 0.02         # m, range of ride height (position.z)
POLAR_START = 0.667          # initial.speed = autopilot.speed = 0.667 TWS
POLAR_FOILING = 0.05         # foiling: wettedSurface.ratio below this
POLAR_STOP = 180.0           # s, the time limit of a point
POLAR_OUTPUTS = ("speed", "attitude.roll", "drift", "attitude.pitch", "position.z",
                 "wettedSurface.ratio", "rudder.angle", "foil.rake", "wing.angle",
                 "wind.apparentSpeed", "wind.apparentAngle")
# the keys of a point, as `foilcat polar --json` gives them
POLAR_KEYS = ("tws", "twa", "speed", "vmg", "roll", "leeway", "pitch", "rideHeight",
              "wettedSurface_ratio", "foiling", "rudder", "rake", "wing", "apparentWindSpeed",
              "apparentWindAngle", "speed_range", "roll_range", "rideHeight_range", "time",
              "converged", "tack", "reason")


def _polar_window(cols, i0, i1):
    """(ranges (speed relative, roll deg, z m), means of POLAR_OUTPUTS) over
    the samples i0..i1, summed in order as the master does."""
    means = []
    for c in cols:
        acc = 0.0
        for i in range(i0, i1 + 1):
            acc += c[i]
        means.append(acc / (i1 - i0 + 1))
    sp, ro, z = (cols[0][i0:i1 + 1], cols[1][i0:i1 + 1], cols[4][i0:i1 + 1])
    ranges = ((max(sp) - min(sp)) / abs(means[0]), (max(ro) - min(ro)) / DEG2RAD,
              max(z) - min(z))
    return ranges, means


def _polar_steady(ranges):
    return (ranges[0] < POLAR_SPEED_RANGE and ranges[1] < POLAR_ROLL_RANGE
            and ranges[2] < POLAR_Z_RANGE)


class PolarLogic:
    """No rudder order (the autopilot steers); done once the last window is
    steady (tried from POLAR_SETTLE_WINDOWS windows on)."""

    execute_time = 0.0

    def __init__(self, n_window, settle):
        self.n_window, self.settle = n_window, settle
        self.done = False
        self.cols = None

    def observe(self, t, row, names):
        if self.cols is None:
            self.idx = [names.index(n) for n in POLAR_OUTPUTS]
            self.cols = [[] for _ in POLAR_OUTPUTS]
        for c, i in zip(self.cols, self.idx):
            c.append(row[i])
        last = len(self.cols[0]) - 1
        if last < self.n_window or t < self.settle - 1e-9:
            return
        ranges, _ = _polar_window(self.cols, last - self.n_window, last)
        self.done = _polar_steady(ranges)

    def command_deg(self, k, t, yaw):
        return None


def polar_settings(tws, twa_deg, foils, tack="starboard", heading=0.0):
    """The (name, text) settings of one point beyond simulate's own (the
    master's `polar` prepare and point set-up), and the start speed."""
    port = tack == "port"
    sign = 1.0 if port else -1.0
    frm = math.remainder(heading + sign * twa_deg * DEG2RAD, 2.0 * math.pi)
    s = [("propulsion.mode", "3"), ("wing.controller", "true"), ("rudder.autopilot", "true"),
         ("wing.feather", "false"), ("initial.heading", repr(heading)),
         ("wind.speed", repr(float(tws))), ("wind.direction", repr(frm)),
         ("autopilot.heading", repr(heading)), ("crew.side", "1" if port else "-1")]
    if foils:
        s += [("foil.controller", "true"), ("tfoil.controller", "true")]
    return s, POLAR_START * tws


def run_polar_point(fmu=None, tws=15.43, twa_deg=90.0, foils=0, tack="starboard",
                    stop_time=POLAR_STOP, step=STEP, window=POLAR_WINDOW, settings=()):
    """One point of the polar through fmpy: the dict of `foilcat polar
    --json`'s point (without cpu_time)."""
    n_window = int(round(window / step))
    if n_window < 2:
        raise ManeuverError(f"window {window} s must span at least 2 communication steps")
    logic = PolarLogic(n_window, POLAR_SETTLE_WINDOWS * window)
    own, start = polar_settings(tws, twa_deg, foils, tack)
    s = simulate(logic, fmu, start, stop_time, step, foils, own + list(settings))
    cols = [[float(x) for x in s[n]] for n in POLAR_OUTPUTS]
    last = len(cols[0]) - 1
    t = float(s["time"][-1])
    nan3 = (NAN, NAN, NAN)
    ranges, means, before = nan3, [NAN] * len(POLAR_OUTPUTS), None
    converged = False
    if last >= n_window:
        ranges, means = _polar_window(cols, last - n_window, last)
        converged = bool(t >= logic.settle - 1e-9 and _polar_steady(ranges))
        if last >= 2 * n_window:
            before = _polar_window(cols, last - 2 * n_window, last - n_window)[1]
    if converged:
        reason = "steady"
    else:
        if before is None:
            state = "too short for a window"
        else:
            cycle = (abs(means[0] - before[0]) < POLAR_SPEED_RANGE * abs(means[0])
                     and abs(means[1] - before[1]) / DEG2RAD < POLAR_ROLL_RANGE
                     and abs(means[4] - before[4]) < POLAR_Z_RANGE)
            state = "a limit cycle" if cycle else "still changing"
        reason = (f"time limit {stop_time:g} s, {state}: over the last {window:g} s speed range "
                  f"{100 * ranges[0]:.3g} % (limit {100 * POLAR_SPEED_RANGE:g}), heel range "
                  f"{ranges[1]:.3g} deg (limit {POLAR_ROLL_RANGE:g}), ride height range "
                  f"{ranges[2]:.3g} m (limit {POLAR_Z_RANGE:g})")
    m = dict(zip(POLAR_OUTPUTS, means))
    return dict(tws=float(tws), twa=float(twa_deg), speed=m["speed"],
                vmg=m["speed"] * math.cos(twa_deg * DEG2RAD),
                roll=m["attitude.roll"] * RAD2DEG, leeway=m["drift"] * RAD2DEG,
                pitch=m["attitude.pitch"] * RAD2DEG, rideHeight=m["position.z"],
                wettedSurface_ratio=m["wettedSurface.ratio"],
                foiling=bool(m["wettedSurface.ratio"] < POLAR_FOILING),
                rudder=m["rudder.angle"] * RAD2DEG, rake=m["foil.rake"] * RAD2DEG,
                wing=m["wing.angle"] * RAD2DEG, apparentWindSpeed=m["wind.apparentSpeed"],
                apparentWindAngle=m["wind.apparentAngle"] * RAD2DEG,
                speed_range=100 * ranges[0], roll_range=ranges[1], rideHeight_range=ranges[2],
                time=t, converged=converged, tack=tack, reason=reason)

#!/usr/bin/env python3
"""Turning circles and zigzags of the foilcat FMU with fmpy, and their metrics.

    .venv/bin/python tools/maneuvers.py turning-circle --speed 5 --rudder 35 \\
        [--fmu PATH] [--json] [--out CSV] [--plot PNG]
    .venv/bin/python tools/maneuvers.py zigzag --rudder 20 --heading 20 --speed 7.72
    .venv/bin/python tools/maneuvers.py metrics turning-circle|zigzag CSV [--rudder ...]
    .venv/bin/python tools/maneuvers.py table RESULT.json [...] [--csv FILE] [--json FILE]

The procedure and the metric definitions are those of docs/maneuvers.md, to
the letter: a straight approach with rudder.command = 0 up to the execute (the
first communication point at or after t_e = 20 s), then the rudder logic of
the maneuver at the communication points. The FMU is driven with fmpy's
FMU2Slave (instantiate, setupExperiment, parameters, initialisation, doStep
loop, terminate, free); the metrics are computed here with numpy from the
recorded series, independently of the C master (`foilcat turning-circle`,
`foilcat zigzag`), so that the two can be compared.

`metrics` computes the metrics of a CSV written by `foilcat --out` or by this
script's --out; `table` prints the metrics table of several JSON results (the
master's or this script's).

Everything is NaN-safe: a metric whose event never happens (the boat does not
turn, the run ends first) is NaN, printed "n/a" and written as JSON null.
"""

import argparse
import csv
import json
import math
import os
import pathlib
import shutil
import sys
import tempfile

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]

L = 13.45          # m, length overall LOA, the L of the metrics (data.md)
G = 9.81           # m/s^2, for the Froude number Fn = U / sqrt(g L)
APPROACH = 20.0    # s, default execute time t_e
STEP = 0.05        # s, default communication step
TURN_EXTRA = 300.0    # s, default turning-circle stop time after t_e
ZIGZAG_EXTRA = 200.0  # s, default zigzag stop time after t_e
TURN_END = 720.0   # deg of heading change that ends a turning circle
RAD2DEG = 180.0 / math.pi
DEG2RAD = math.pi / 180.0

# IMO MSC.137(76) markers (data.md): not pass/fail for a yacht
IMO_ADVANCE_MAX_L = 4.5
IMO_TACTICAL_DIAMETER_MAX_L = 5.0

NAN = float("nan")


# ---------------------------------------------------------------------------
# primitives on sampled series


def _f(a):
    return np.asarray(a, dtype=float)


def execute_index(t, execute_time):
    """Index of the execute: the first communication point at or after
    execute_time (a relative tolerance of 1e-9 absorbs the rounding of
    k * step). None if the record ends before."""
    t = _f(t)
    tol = 1e-9 * max(1.0, abs(float(execute_time)))
    idx = np.nonzero(t >= float(execute_time) - tol)[0]
    return int(idx[0]) if idx.size else None


def unwrap_finite(angle):
    """np.unwrap of the finite samples; NaN samples stay NaN and do not
    poison the samples after them."""
    a = _f(angle).copy()
    ok = np.isfinite(a)
    if ok.any():
        a[ok] = np.unwrap(a[ok])
    return a


def relative_heading_deg(yaw, i_e):
    """psi_r = unwrap(psi) - psi0 in degrees, psi0 the heading at sample i_e."""
    psi = unwrap_finite(yaw)
    return (psi - psi[i_e]) * RAD2DEG


def along_cross(x, y, x0, y0, psi0):
    """Along-course a and cross-course c (positive to port) of the positions
    relative to (x0, y0) and the original course psi0 (rad)."""
    dx, dy = _f(x) - x0, _f(y) - y0
    cs, sn = math.cos(psi0), math.sin(psi0)
    return dx * cs + dy * sn, -dx * sn + dy * cs


class Crossing:
    """Where a series first reaches a level: between samples k-1 and k, at
    the fraction `frac` of that interval, time `time`. `at(y)` interpolates
    another series there. An absent crossing has time NaN and k None."""

    def __init__(self, k=None, frac=NAN, time=NAN):
        self.k, self.frac, self.time = k, frac, time

    @property
    def found(self):
        return self.k is not None and math.isfinite(self.time)

    def at(self, y):
        if not self.found:
            return NAN
        y = _f(y)
        if self.frac == 0.0 or self.k == 0:
            return float(y[self.k])
        return float(y[self.k - 1] + self.frac * (y[self.k] - y[self.k - 1]))


def first_crossing(t, y, level, start=0):
    """The first time y reaches `level` from below at or after sample
    `start`: k the first sample with y[k] >= level, the time interpolated
    linearly between samples k-1 and k (so y[k-1] < level <= y[k]). If y
    is already at the level at `start`, the crossing is t[start]."""
    t, y = _f(t), _f(y)
    if start is None or start >= len(y):
        return Crossing()
    hits = np.nonzero(y[start:] >= level)[0]
    if hits.size == 0:
        return Crossing()
    k = start + int(hits[0])
    if k == start:
        return Crossing(k, 0.0, float(t[k]))
    y0, y1 = y[k - 1], y[k]
    if not (np.isfinite(y0) and np.isfinite(y1)) or not y1 > y0:
        return Crossing()
    frac = float((level - y0) / (y1 - y0))
    return Crossing(k, frac, float(t[k - 1] + frac * (t[k] - t[k - 1])))


def parabola_vertex(t3, y3):
    """Vertex (t, y) of the parabola through three points (any spacing).
    Collinear points: the middle sample itself."""
    (ta, tb, tc), (ya, yb, yc) = _f(t3), _f(y3)
    # divided differences: y = yb + d1 (t - tb) + d2 (t - ta)(t - tb)
    d_ab = (yb - ya) / (tb - ta)
    d_bc = (yc - yb) / (tc - tb)
    d2 = (d_bc - d_ab) / (tc - ta)
    if not np.isfinite(d2) or d2 == 0.0:
        return float(tb), float(yb)
    # derivative of yb + d_ab (t - tb) + d2 (t - ta)(t - tb) is zero at
    tv = 0.5 * (ta + tb) - d_ab / (2.0 * d2)
    yv = yb + d_ab * (tv - tb) + d2 * (tv - ta) * (tv - tb)
    return float(tv), float(yv)


def extremum(t, y, i):
    """The extremum around sample i refined by the parabola through samples
    i-1, i, i+1. NaN when i is an end of the record (the extremum may lie
    beyond it)."""
    t, y = _f(t), _f(y)
    if i is None or i <= 0 or i >= len(y) - 1:
        return NAN, NAN
    if not np.all(np.isfinite(y[i - 1:i + 2])):
        return NAN, NAN
    return parabola_vertex(t[i - 1:i + 2], y[i - 1:i + 2])


def kasa_fit(x, y):
    """Algebraic (Kasa) least-squares circle through the points: minimises
    sum (x^2 + y^2 + D x + E y + F)^2. Returns (xc, yc, R); NaN with fewer
    than 3 finite points or collinear ones. The points are centred first
    (the fit is translation invariant; this only helps the conditioning)."""
    x, y = _f(x), _f(y)
    ok = np.isfinite(x) & np.isfinite(y)
    x, y = x[ok], y[ok]
    if x.size < 3:
        return NAN, NAN, NAN
    mx, my = x.mean(), y.mean()
    u, v = x - mx, y - my
    A = np.column_stack([u, v, np.ones_like(u)])
    b = -(u * u + v * v)
    sol, _, rank, _ = np.linalg.lstsq(A, b, rcond=None)
    if rank < 3:
        return NAN, NAN, NAN
    D, E, F = sol
    r2 = 0.25 * (D * D + E * E) - F
    if not r2 > 0.0:
        return NAN, NAN, NAN
    return float(mx - 0.5 * D), float(my - 0.5 * E), float(math.sqrt(r2))


def time_average(t, y):
    """Time average of y over its samples (trapezoidal rule); one sample: its
    value; none, or a non-finite value: NaN."""
    t, y = _f(t), _f(y)
    if y.size == 0 or not np.all(np.isfinite(y)):
        return NAN
    if y.size == 1 or not t[-1] > t[0]:
        return float(y[0])
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(t)) / (t[-1] - t[0]))


def interp_at(t, y, tq):
    """y linearly interpolated at time tq (clamped to the record's ends)."""
    t, y = _f(t), _f(y)
    if tq <= t[0]:
        return float(y[0])
    if tq >= t[-1]:
        return float(y[-1])
    k = int(np.searchsorted(t, tq, side="right"))  # t[k-1] <= tq < t[k]
    f = (tq - t[k - 1]) / (t[k] - t[k - 1])
    return float(y[k - 1] + f * (y[k] - y[k - 1]))


def mean_between(t, y, ta, tb):
    """Time average of y over [ta, tb] (trapezoidal, the end intervals with y
    interpolated at ta and tb, the window clamped to the record): the
    master's fcm_mean_between. NaN for an empty window."""
    t, y = _f(t), _f(y)
    if t.size == 0 or not (math.isfinite(ta) and math.isfinite(tb)):
        return NAN
    ta, tb = max(ta, float(t[0])), min(tb, float(t[-1]))
    if not tb > ta:
        return NAN
    inside = (t > ta) & (t < tb)
    tt = np.concatenate(([ta], t[inside], [tb]))
    yy = np.concatenate(([interp_at(t, y, ta)], y[inside], [interp_at(t, y, tb)]))
    total = 0.0
    for i in range(1, tt.size):  # in order, as the master sums
        total += 0.5 * (yy[i] + yy[i - 1]) * (tt[i] - tt[i - 1])
    return float(total / (tb - ta))


def integral_to(t, y, i0, crossing):
    """Integral of y from sample i0 to the time of `crossing` (trapezoidal,
    the last partial interval with y interpolated). NaN if not found."""
    if not crossing.found:
        return NAN
    t, y = _f(t), _f(y)
    k = crossing.k
    if k <= i0:
        return 0.0
    full = np.sum(0.5 * (y[i0 + 1:k] + y[i0:k - 1]) * np.diff(t[i0:k])) if k - 1 > i0 else 0.0
    tc, yc = crossing.time, crossing.at(y)
    return float(full + 0.5 * (y[k - 1] + yc) * (tc - t[k - 1]))


def half_range(y):
    y = _f(y)
    if y.size == 0 or not np.all(np.isfinite(y)):
        return NAN
    return 0.5 * float(np.max(y) - np.min(y))


def _div(a, b):
    return a / b if math.isfinite(a) else NAN


# ---------------------------------------------------------------------------
# rudder logic at the communication points (the same code drives the FMU and
# replays a recorded series for its metrics)


class _Heading:
    """psi_r from the yaw samples as they come: unwrapped incrementally the
    way np.unwrap does, relative to the yaw at the execute."""

    def __init__(self):
        self.raw = None
        self.unwrapped = None
        self.psi0 = None

    def push(self, yaw):
        if not math.isfinite(yaw):
            return NAN
        if self.raw is None:
            u = yaw
        else:
            d = yaw - self.raw
            dm = (d + math.pi) % (2.0 * math.pi) - math.pi
            if dm == -math.pi and d > 0:
                dm = math.pi
            u = self.unwrapped + d + (dm - d if abs(d) >= math.pi else 0.0)
        self.raw, self.unwrapped = yaw, u
        return u

    def relative_deg(self, yaw):
        u = self.push(yaw)
        if self.psi0 is None and math.isfinite(u):
            self.psi0 = u
        if self.psi0 is None:
            return NAN
        return (u - self.psi0) * RAD2DEG


class TurningCircleLogic:
    """rudder.command = 0 until the execute, then +rudder_deg; done at the
    first communication point with |psi_r| >= 720 deg."""

    def __init__(self, rudder_deg, execute_time):
        self.rudder = float(rudder_deg)
        self.execute_time = float(execute_time)
        self.execute_k = None
        self.heading = _Heading()
        self.done = False

    def command_deg(self, k, t, yaw):
        """Called at every communication point k (time t, the yaw output
        there, rad) with the outputs of that point; returns the rudder
        command (deg) for the step that starts there."""
        if self.execute_k is None:
            tol = 1e-9 * max(1.0, abs(self.execute_time))
            if t < self.execute_time - tol:
                return 0.0
            self.execute_k = k
        psi_r = self.heading.relative_deg(yaw) if k >= self.execute_k else NAN
        if k > self.execute_k and abs(psi_r) >= TURN_END:
            self.done = True
        return self.rudder


class ZigzagLogic:
    """The zigzag of docs/maneuvers.md: +rudder at the execute; when psi_r
    reaches +heading (first point with psi_r >= heading) -rudder, when it
    then reaches -heading +rudder, and so on; done at the first point that
    shows the heading extremum after the 4th reversal (the heading moving
    back). A negative rudder starts to starboard (everything mirrored).

    `reversals`: one dict per reversal with the interpolated crossing time
    (`time`), the communication point where the new command was applied
    (`k`, `applied_time`), the level crossed (`level`, deg) and the rudder
    command from then on (`command`, deg)."""

    def __init__(self, rudder_deg, heading_deg, execute_time, n_reversals=4):
        self.rudder = abs(float(rudder_deg))
        self.first = 1.0 if float(rudder_deg) >= 0.0 else -1.0
        self.heading_deg = abs(float(heading_deg))
        self.execute_time = float(execute_time)
        self.n_reversals = n_reversals
        self.execute_k = None
        self.heading = _Heading()
        self.sign = self.first   # the side whose checking heading is awaited
        self.command = 0.0
        self.reversals = []
        self.prev = None          # (t, psi_r) of the previous point
        self.done = False

    def command_deg(self, k, t, yaw):
        if self.execute_k is None:
            tol = 1e-9 * max(1.0, abs(self.execute_time))
            if t < self.execute_time - tol:
                return 0.0
            self.execute_k = k
            self.command = self.first * self.rudder
            self.prev = (t, self.heading.relative_deg(yaw))
            return self.command
        psi = self.heading.relative_deg(yaw)
        tp, pp = self.prev
        if self.done:
            pass
        elif len(self.reversals) >= self.n_reversals:
            # heading still moving away from the last checking heading?
            away = -self.sign  # the side of the last crossed level
            if away * (psi - pp) < 0.0:
                self.done = True
        elif self.sign * psi >= self.heading_deg:
            level = self.sign * self.heading_deg
            if psi == pp:
                tc = t
            else:
                tc = tp + (level - pp) / (psi - pp) * (t - tp)
            self.sign = -self.sign
            self.command = self.sign * self.rudder
            self.reversals.append(dict(time=float(tc), k=k, applied_time=float(t),
                                       level=level, command=self.command))
        self.prev = (t, psi)
        return self.command


# ---------------------------------------------------------------------------
# metrics of a recorded series (dict of numpy arrays: time and the outputs)


TURNING_KEYS = (
    "advance", "advance_L", "transfer", "transfer_L", "tactical_diameter",
    "tactical_diameter_L", "steady_diameter", "steady_diameter_L", "speed_loss",
    "roll_mean", "roll_amplitude", "heave_mean", "heave_amplitude", "pitch_mean",
    "pitch_amplitude", "initial_turning_time", "initial_turning_distance",
    "initial_turning_distance_L", "heading_change",
)

ZIGZAG_KEYS = (
    "first_overshoot", "second_overshoot", "initial_turning_time", "time_to_check_yaw",
    "period", "heading_change",
)


def _col(series, name):
    if name in series:
        return _f(series[name])
    return np.full(len(series["time"]), NAN)


def turning_circle_geometry(series, execute_time=APPROACH):
    """The pieces the metrics and the plot share: execute index, psi_r (deg),
    a and c (m), and the crossings of |psi_r| = 10, 90, 180 deg."""
    t = _f(series["time"])
    ie = execute_index(t, execute_time)
    g = dict(ie=ie, t=t)
    if ie is None:
        return g
    x, y, yaw = _col(series, "position.x"), _col(series, "position.y"), _col(series, "attitude.yaw")
    psi_r = relative_heading_deg(yaw, ie)
    psi0 = float(unwrap_finite(yaw)[ie])
    a, c = along_cross(x, y, float(x[ie]), float(y[ie]), psi0)
    apsi = np.abs(psi_r)
    g.update(psi_r=psi_r, abs_psi_r=apsi, a=a, c=c, x=x, y=y, psi0=psi0,
             c10=first_crossing(t, apsi, 10.0, ie),
             c90=first_crossing(t, apsi, 90.0, ie),
             c180=first_crossing(t, apsi, 180.0, ie))
    return g


def steady_window(apsi, ie):
    """Sample range [i0, i1] of the steady turn: 360 <= |psi_r| <= 720 deg,
    or, when the record ends before 720 deg, 180 deg to the end of the
    record; None when less than 90 deg of steady turn is available."""
    apsi = _f(apsi)
    n = len(apsi)
    after = apsi[ie:]
    if after.size == 0 or not np.any(np.isfinite(after)):
        return None
    reached = float(np.nanmax(after))
    lo, hi = (360.0, 720.0) if reached >= 720.0 else (180.0, math.inf)
    if reached - lo < 90.0:
        return None
    idx = np.nonzero(after >= lo)[0]
    i0 = ie + int(idx[0])
    i1 = n - 1
    if math.isfinite(hi):
        beyond = np.nonzero(apsi[i0:] > hi)[0]
        if beyond.size:
            i1 = i0 + int(beyond[0]) - 1
    if i1 - i0 < 2:
        return None
    return i0, i1


def turning_circle_metrics(series, execute_time=APPROACH, rudder_deg=35.0, length=L):
    """Metrics of docs/maneuvers.md "Turning circle" from a recorded series
    (dict: `time` and FMU output names, SI units, angles in rad)."""
    m = dict(rudder_deg=float(rudder_deg), speed=NAN, execute_time=NAN)
    m.update({k: NAN for k in TURNING_KEYS})
    m.update(imo_advance_max_L=IMO_ADVANCE_MAX_L,
             imo_tactical_diameter_max_L=IMO_TACTICAL_DIAMETER_MAX_L)
    g = turning_circle_geometry(series, execute_time)
    ie = g["ie"]
    if ie is None:
        return m
    t = g["t"]
    speed = _col(series, "speed")
    m["execute_time"] = float(t[ie])
    m["speed"] = u0 = float(speed[ie])
    apsi = g["abs_psi_r"]
    fin = apsi[ie:][np.isfinite(apsi[ie:])]
    m["heading_change"] = float(fin.max()) if fin.size else NAN
    m["advance"] = g["c90"].at(g["a"])
    m["transfer"] = abs(g["c90"].at(g["c"]))
    m["tactical_diameter"] = abs(g["c180"].at(g["c"]))
    m["initial_turning_time"] = g["c10"].time - float(t[ie]) if g["c10"].found else NAN
    m["initial_turning_distance"] = integral_to(t, speed, ie, g["c10"])
    w = steady_window(apsi, ie)
    if w is not None:
        s = slice(w[0], w[1] + 1)
        _, _, r = kasa_fit(g["x"][s], g["y"][s])
        m["steady_diameter"] = 2.0 * r
        # the means over the window's time span: from the (interpolated)
        # crossing of its lower heading to that of 720 deg, or to the end
        lo = 360.0 if float(np.nanmax(apsi[ie:])) >= TURN_END else 180.0  # as steady_window
        ta = first_crossing(t, apsi, lo, ie).time
        tb = first_crossing(t, apsi, TURN_END, ie).time if lo == 360.0 else float(t[-1])
        us = mean_between(t, speed, ta, tb)
        m["speed_loss"] = 1.0 - us / u0 if u0 != 0.0 else NAN
        for key, col, f in (("roll", "attitude.roll", RAD2DEG), ("heave", "position.z", 1.0),
                            ("pitch", "attitude.pitch", RAD2DEG)):
            full = _col(series, col)
            m[key + "_mean"] = mean_between(t, full, ta, tb) * f
            m[key + "_amplitude"] = half_range(full[s]) * f
    for key in ("advance", "transfer", "tactical_diameter", "steady_diameter",
                "initial_turning_distance"):
        m[key + "_L"] = _div(m[key], length)
    return m


def imo_zigzag_markers(rudder_deg, heading_deg, u0, length=L):
    """IMO overshoot limits (deg) that apply to this zigzag, as a dict."""
    out = {}
    pair = (abs(float(rudder_deg)), abs(float(heading_deg)))
    tl = length / u0 if u0 and math.isfinite(u0) and u0 > 0 else NAN
    if pair == (10.0, 10.0) and math.isfinite(tl):
        out["imo_first_overshoot_max"] = 10.0 if tl < 10 else (5.0 + 0.5 * tl if tl < 30 else 20.0)
        out["imo_second_overshoot_max"] = 25.0 if tl < 10 else (17.5 + 0.75 * tl if tl < 30 else 40.0)
    elif pair == (20.0, 20.0):
        out["imo_first_overshoot_max"] = 25.0
    return out


def zigzag_analysis(series, execute_time, rudder_deg, heading_deg):
    """Replays the zigzag logic on the recorded yaw: execute index, psi_r,
    the reversals, and the heading extremum after each reversal (t, psi_r)."""
    t = _f(series["time"])
    yaw = _col(series, "attitude.yaw")
    logic = ZigzagLogic(rudder_deg, heading_deg, execute_time, n_reversals=10 ** 9)
    for k in range(len(t)):
        logic.command_deg(k, float(t[k]), float(yaw[k]))
    ie = logic.execute_k
    out = dict(ie=ie, t=t, reversals=logic.reversals, extrema=[], psi_r=None)
    if ie is None:
        return out
    psi_r = relative_heading_deg(yaw, ie)
    out["psi_r"] = psi_r
    revs = logic.reversals
    n = len(t)
    for j, rev in enumerate(revs):
        d = 1.0 if rev["level"] > 0 else -1.0
        i_a = rev["k"]
        i_b = revs[j + 1]["k"] if j + 1 < len(revs) else n - 1
        seg = d * psi_r[i_a:i_b + 1]
        if seg.size == 0 or not np.any(np.isfinite(seg)):
            out["extrema"].append((NAN, NAN))
            continue
        i = i_a + int(np.nanargmax(seg))
        out["extrema"].append(extremum(t, psi_r, i))
    return out


def zigzag_metrics(series, execute_time=APPROACH, rudder_deg=20.0, heading_deg=20.0, length=L):
    """Metrics of docs/maneuvers.md "Zigzag" from a recorded series."""
    m = dict(rudder_deg=float(rudder_deg), heading_deg=float(heading_deg), speed=NAN,
             execute_time=NAN)
    m.update({k: NAN for k in ZIGZAG_KEYS})
    m["reversal_times"] = []
    z = zigzag_analysis(series, execute_time, rudder_deg, heading_deg)
    ie, t = z["ie"], z["t"]
    u0 = NAN
    if ie is not None:
        m["execute_time"] = float(t[ie])
        m["speed"] = u0 = float(_col(series, "speed")[ie])
        fin = np.abs(z["psi_r"][ie:])
        fin = fin[np.isfinite(fin)]
        m["heading_change"] = float(fin.max()) if fin.size else NAN
    m.update(imo_zigzag_markers(rudder_deg, heading_deg, u0, length))
    if ie is None:
        return m
    revs, ext = z["reversals"], z["extrema"]
    m["reversal_times"] = [r["time"] for r in revs]
    h = abs(float(heading_deg))
    first = 1.0 if float(rudder_deg) >= 0 else -1.0
    if revs:
        m["initial_turning_time"] = revs[0]["time"] - float(t[ie])
    if len(ext) >= 1:
        m["first_overshoot"] = first * ext[0][1] - h
        m["time_to_check_yaw"] = ext[0][0] - revs[0]["time"]
    if len(ext) >= 2:
        m["second_overshoot"] = abs(ext[1][1]) - h
    if len(revs) >= 3:
        m["period"] = revs[2]["time"] - revs[0]["time"]
    return m


# ---------------------------------------------------------------------------
# driving the FMU with fmpy


class ManeuverError(RuntimeError):
    pass


def default_fmu():
    return os.environ.get("FOILCAT_FMU") or str(ROOT / "build" / "FoilingCatamaran.fmu")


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
    import contextlib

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
    tmp = tempfile.mkdtemp(prefix="foilcat-maneuver-")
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

        t = 0.0
        row = record(t)
        for k in range(nsteps):
            cmd = logic.command_deg(k, t, row[i_yaw])
            if logic.done:
                break
            if cmd is not None:  # None: the rudder order is left as it is
                slave.setReal([vr_cmd], [cmd * DEG2RAD])
            t_next = stop_time if k + 1 == nsteps else (k + 1) * step
            try:
                slave.doStep(currentCommunicationPoint=t, communicationStepSize=t_next - t)
            except Exception as e:
                raise ManeuverError(f"fmi2DoStep failed at t={t:.9g} (h={t_next - t:.9g}): {e}") \
                    from None
            t = t_next
            row = record(t)
        else:
            logic.command_deg(nsteps, t, row[i_yaw])  # the last point, for completeness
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


# ---------------------------------------------------------------------------
# files


def read_csv(path):
    """{column: numpy array} of a CSV with one header row (foilcat --out)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ValueError(f"{path}: empty file")
    header = [h.strip() for h in rows[0]]
    body = [r for r in rows[1:] if r]
    data = np.array([[float(x) for x in r] for r in body], dtype=float).reshape(len(body), len(header))
    cols = {name: data[:, i] for i, name in enumerate(header)}
    if "time" not in cols:
        raise ValueError(f"{path}: no 'time' column")
    return cols


def write_csv(series, path):
    names = ["time"] + [k for k in series if k != "time"]
    cols = [series[n] for n in names]
    with open(path, "w", newline="") as f:
        f.write(",".join(names) + "\n")
        for i in range(len(series["time"])):
            f.write(",".join(repr(float(c[i])) if math.isfinite(c[i]) else "nan" for c in cols)
                    + "\n")


def to_jsonable(v):
    """NaN and infinities become None (JSON null), like the master's JSON."""
    if isinstance(v, dict):
        return {k: to_jsonable(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [to_jsonable(x) for x in v]
    if isinstance(v, (float, np.floating)):
        v = float(v)
        return v if math.isfinite(v) else None
    if isinstance(v, np.integer):
        return int(v)
    return v


def load_metrics(path_or_text):
    """Metrics JSON (the master's or ours) as a dict, null -> NaN."""
    if os.path.exists(str(path_or_text)):
        with open(path_or_text) as f:
            d = json.load(f)
    else:
        d = json.loads(path_or_text)
    return {k: (NAN if v is None else v) for k, v in d.items()}


# ---------------------------------------------------------------------------
# printing


UNITS = {
    "advance": "m", "transfer": "m", "tactical_diameter": "m", "steady_diameter": "m",
    "initial_turning_distance": "m", "speed": "m/s", "speed_loss": "", "roll_mean": "deg",
    "roll_amplitude": "deg", "pitch_mean": "deg", "pitch_amplitude": "deg", "heave_mean": "m",
    "heave_amplitude": "m", "initial_turning_time": "s", "time_to_check_yaw": "s",
    "period": "s", "first_overshoot": "deg", "second_overshoot": "deg", "execute_time": "s",
    "heading_change": "deg", "rudder_deg": "deg", "heading_deg": "deg",
}


def classify_failure(message):
    """"refused" when the FMU (or the master) did not accept the
    configuration, before the first step; "failed" when the simulation
    stopped on the way (the message names fmi2DoStep)."""
    return "failed" if "fmi2DoStep" in message else "refused"


def is_number_cell(s):
    """True for a table cell that holds a number (or "n/a" in its place):
    such cells are right-aligned in the tables of the tools."""
    try:
        float(s)
        return True
    except ValueError:
        return s == "n/a"


def fmt(v, spec=".6g"):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "n/a"
    if isinstance(v, float):
        return format(v, spec)
    return str(v)


def imo_note(key, m):
    """The IMO marker printed beside a metric, or ''."""
    def mark(value, limit):
        if not (isinstance(value, (int, float)) and math.isfinite(value)):
            return f"(IMO <= {limit:g})"
        return f"(IMO <= {limit:g}: {'within' if value <= limit else 'beyond'})"
    if key == "advance_L":
        return mark(m.get(key, NAN), m.get("imo_advance_max_L", IMO_ADVANCE_MAX_L))
    if key == "tactical_diameter_L":
        return mark(m.get(key, NAN), m.get("imo_tactical_diameter_max_L",
                                           IMO_TACTICAL_DIAMETER_MAX_L))
    for which in ("first_overshoot", "second_overshoot"):
        lim = m.get(f"imo_{which}_max")
        if key == which and isinstance(lim, (int, float)) and math.isfinite(lim):
            return mark(m.get(key, NAN), lim)
    return ""


def print_metrics(title, m, out=sys.stdout):
    print(title, file=out)
    for k, v in m.items():
        if k.startswith("imo_"):
            continue
        if isinstance(v, list):
            v = "[" + ", ".join(fmt(x, ".4f") for x in v) + "]"
        print(f"  {k:<28} {fmt(v):>12} {UNITS.get(k.replace('_L', ''), '') if not k.endswith('_L') else 'L'}"
              f"  {imo_note(k, m)}".rstrip(), file=out)


def froude(u, length=L):
    return u / math.sqrt(G * length) if math.isfinite(u) else NAN


TABLE_TURN = [("speed", "U0 m/s", ".3f"), ("fn", "Fn", ".3f"), ("advance_L", "adv/L", ".3f"),
              ("tactical_diameter_L", "TD/L", ".3f"), ("steady_diameter_L", "SD/L", ".3f"),
              ("speed_loss", "dU/U0", ".3f"), ("roll_mean", "roll deg", ".2f")]
TABLE_ZZ = [("speed", "U0 m/s", ".3f"), ("fn", "Fn", ".3f"), ("first_overshoot", "OS1 deg", ".2f"),
            ("second_overshoot", "OS2 deg", ".2f"), ("initial_turning_time", "t_i s", ".2f"),
            ("time_to_check_yaw", "t_cy s", ".2f"), ("period", "T s", ".2f")]


def _table(rows, cols, markers):
    heads = ["run"] + [h for _, h, _ in cols] + ["IMO markers"]
    body = []
    for name, m in rows:
        cells = [name]
        for key, _, spec in cols:
            v = froude(float(m.get("speed", NAN))) if key == "fn" else m.get(key, NAN)
            cells.append(fmt(float(v) if isinstance(v, (int, float)) else NAN, spec))
        cells.append(markers(m))
        body.append(cells)
    w = [max(len(r[i]) for r in [heads] + body) for i in range(len(heads))]
    line = "+-" + "-+-".join("-" * n for n in w) + "-+"
    out = [line, "| " + " | ".join(h.ljust(w[i]) if i in (0, len(w) - 1) else h.rjust(w[i])
                                   for i, h in enumerate(heads)) + " |", line]
    for r in body:
        out.append("| " + " | ".join(c.ljust(w[i]) if i in (0, len(w) - 1) else c.rjust(w[i])
                                     for i, c in enumerate(r)) + " |")
    out.append(line)
    return "\n".join(out)


def metrics_table(results):
    """Text of the metrics table of [(name, metrics dict)], turning circles
    and zigzags in two blocks, IMO markers beside."""
    turns = [(n, m) for n, m in results if "first_overshoot" not in m]
    zz = [(n, m) for n, m in results if "first_overshoot" in m]
    parts = []
    if turns:
        def tm(m):
            a = imo_note("advance_L", m).strip("()")
            d = imo_note("tactical_diameter_L", m).strip("()")
            return f"adv/L {a.replace('IMO ', '')}; TD/L {d.replace('IMO ', '')}"
        parts.append("turning circles (L = 13.45 m, Fn = U0 / sqrt(g L)):\n" + _table(turns, TABLE_TURN, tm))
    if zz:
        def zm(m):
            bits = []
            for w in ("first_overshoot", "second_overshoot"):
                n = imo_note(w, m)
                if n:
                    bits.append(("OS1 " if w == "first_overshoot" else "OS2 ")
                                + n.strip("()").replace("IMO ", ""))
            return "; ".join(bits) or "none for this pair"
        parts.append("zigzags:\n" + _table(zz, TABLE_ZZ, zm))
    return "\n\n".join(parts)


# ---------------------------------------------------------------------------
# command line


def _common(p):
    p.add_argument("--fmu", help="the FMU (default $FOILCAT_FMU or build/FoilingCatamaran.fmu)")
    p.add_argument("--speed", type=float, default=5.0, help="approach speed U0, m/s (default 5)")
    p.add_argument("--foils", choices=("none", "L", "V"), help="appendage set (parameter foils)")
    p.add_argument("--step", type=float, default=STEP, help="communication step, s (default 0.05)")
    p.add_argument("--approach", type=float, default=APPROACH, help="execute time t_e, s (default 20)")
    p.add_argument("--stop-time", type=float, help="end of the run, s")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="any FMU variable by name (repeatable, applied last)")
    p.add_argument("--json", action="store_true", help="metrics as one JSON object on stdout")
    p.add_argument("--out", metavar="CSV", help="time series: time and every output")
    p.add_argument("--plot", metavar="PNG", help="trajectory and time series plot")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    tc = sub.add_parser("turning-circle", help="turning circle")
    _common(tc)
    tc.add_argument("--rudder", type=float, default=35.0, help="rudder, deg (> 0 to port; default 35)")
    zz = sub.add_parser("zigzag", help="zigzag")
    _common(zz)
    zz.add_argument("--rudder", type=float, default=20.0, help="rudder, deg (default 20)")
    zz.add_argument("--heading", type=float, default=20.0, help="checking heading, deg (default 20)")
    me = sub.add_parser("metrics", help="metrics of a recorded CSV")
    me.add_argument("kind", choices=("turning-circle", "zigzag"))
    me.add_argument("csv")
    me.add_argument("--rudder", type=float)
    me.add_argument("--heading", type=float, default=20.0)
    me.add_argument("--approach", type=float, default=APPROACH)
    me.add_argument("--json", action="store_true")
    tb = sub.add_parser("table", help="metrics table of JSON results")
    tb.add_argument("json_files", nargs="+")
    tb.add_argument("--csv", help="also write the table's metrics as CSV")
    tb.add_argument("--json", dest="json_out", help="also write all metrics as one JSON object")
    a = ap.parse_args(argv)

    if a.cmd == "table":
        results = []
        for p in a.json_files:
            try:
                results.append((os.path.splitext(os.path.basename(p))[0], load_metrics(p)))
            except (OSError, ValueError) as e:
                print(f"maneuvers: {p}: {e}", file=sys.stderr)
        if not results:
            return 1
        print(metrics_table(results))
        if a.csv:
            keys = ["run", "fn"] + sorted({k for _, m in results for k in m
                                           if not isinstance(m[k], list)})
            with open(a.csv, "w", newline="") as f:
                wr = csv.writer(f)
                wr.writerow(keys)
                for n, m in results:
                    row = [n, froude(float(m.get("speed", NAN)))] + [m.get(k, "") for k in keys[2:]]
                    wr.writerow(["" if isinstance(x, float) and not math.isfinite(x) else x
                                 for x in row])
        if a.json_out:
            d = {n: dict(m, fn=froude(float(m.get("speed", NAN)))) for n, m in results}
            with open(a.json_out, "w") as f:
                json.dump(to_jsonable(d), f, indent=1)
        return 0

    if a.cmd == "metrics":
        s = read_csv(a.csv)
        if a.kind == "turning-circle":
            m = turning_circle_metrics(s, a.approach, 35.0 if a.rudder is None else a.rudder)
        else:
            m = zigzag_metrics(s, a.approach, 20.0 if a.rudder is None else a.rudder, a.heading)
        if a.json:
            print(json.dumps(to_jsonable(m)))
        else:
            print_metrics(f"maneuvers metrics {a.kind} ({a.csv})", m)
        return 0

    settings = []
    for spec in a.set:
        if "=" not in spec:
            print(f"maneuvers: --set {spec}: expected NAME=VALUE", file=sys.stderr)
            return 2
        settings.append(tuple(spec.split("=", 1)))
    foils = None if a.foils is None else {"none": 0, "L": 1, "V": 2}[a.foils]
    try:
        if a.cmd == "turning-circle":
            s, m = run_turning_circle(a.fmu, a.speed, a.rudder, a.approach, a.stop_time, a.step,
                                      foils, settings)
            title = f"maneuvers turning-circle (rudder {a.rudder:g} deg, U0 {a.speed:g} m/s)"
        else:
            s, m = run_zigzag(a.fmu, a.speed, a.rudder, a.heading, a.approach, a.stop_time,
                              a.step, foils, settings)
            title = f"maneuvers zigzag {a.rudder:g}/{a.heading:g} (U0 {a.speed:g} m/s)"
    except ManeuverError as e:
        print(f"maneuvers: {e}", file=sys.stderr)
        return 1
    if a.out:
        write_csv(s, a.out)
    if a.plot:
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import plot_maneuvers
        plot_maneuvers.plot(s, a.plot, a.cmd, m, title=title)
    if a.json:
        print(json.dumps(to_jsonable(m)))
    else:
        print_metrics(title, m)
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""The maneuver metrics of docs/maneuvers.md from a recorded series, and
the rudder logic of the maneuvers at the communication points (the same code
drives the FMU in fmpy_driver and replays a record for its metrics).

A series is a dict of numpy arrays: `time` and FMU output names, SI units,
angles in rad, as `foilcat --out` writes it. The reference length L of the
/L metrics and the Froude number are the FMU's own, `yacht.length` and
`environment.gravity` in the series (an FMU without them gives NaN there).
The metrics are computed here with numpy, independently of the C master
(tools/master/metrics.c), so that the two can be compared.

Everything is NaN-safe: a metric whose event never happens (the boat does not
turn, the run ends first) is NaN.
"""

import math

import numpy as np

from . import imo

APPROACH = 20.0    # s, default execute time t_e
STEP = 0.05        # s, default communication step
TURN_EXTRA = 300.0    # s, default turning-circle stop time after t_e
ZIGZAG_EXTRA = 200.0  # s, default zigzag stop time after t_e
TURN_END = 720.0   # deg of heading change that ends a turning circle
RAD2DEG = 180.0 / math.pi
DEG2RAD = math.pi / 180.0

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


def series_constant(series, name):
    """The last value of a constant output (yacht.length, environment.gravity)
    of a series, NaN when the series does not have it."""
    if name not in series or len(series[name]) == 0:
        return NAN
    return float(series[name][-1])


def froude(u, length, gravity):
    """Fn = U / sqrt(g L); NaN when any of them is not known."""
    try:
        u, length, gravity = float(u), float(length), float(gravity)
    except (TypeError, ValueError):
        return NAN
    if not (math.isfinite(u) and length > 0 and gravity > 0):
        return NAN
    return u / math.sqrt(gravity * length)


def _div(a, b):
    a, b = float(a), float(b)
    return a / b if math.isfinite(a) and math.isfinite(b) and b != 0.0 else NAN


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

    def peek_deg(self, yaw):
        """psi_r at a yaw sample that would follow the last one pushed,
        without taking it (the arithmetic of push and relative_deg)."""
        raw, unwrapped = self.raw, self.unwrapped
        try:
            u = self.push(yaw)
        finally:
            self.raw, self.unwrapped = raw, unwrapped
        return (u - self.psi0) * RAD2DEG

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
    (`k`, `applied_time`), the level crossed (`level`, deg), the rudder
    command from then on (`command`, deg) and how far past the level the
    heading was there (`past`, deg).

    `watch` and `event` locate the crossings as the C master does
    (tools/master/maneuver.c, sim.h): the driver takes the FMU's state before
    a step that watch says may reach the checking heading, and when the step
    ends past it (event > EVENT_TOL), steps again from that state to the
    point where 0 <= event <= EVENT_TOL; the reversal then happens there, at
    a point of its own off the communication grid."""

    EVENT_TOL = 1e-6  # deg
    LATE = 1e-3       # deg: a reversal further past the checking heading is reported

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
        self.rate = self.rate_prev = 0.0  # psi_r's rate over the last two intervals, deg/s
        self.grid_step = STEP     # s, the communication grid's step (the driver sets it)
        self.done = False

    def event(self, yaw):
        """sign psi_r - heading (deg) at a yaw sample that would follow the
        last point seen, or at that point itself (yaw None)."""
        psi = self.prev[1] if yaw is None else self.heading.peek_deg(yaw)
        return self.sign * psi - self.heading_deg

    def watch(self):
        """The next step may reach the checking heading: the heading is
        within three steps, and 0.1 deg, of it at its last rate, grown as
        much again as it grew over the last interval (early in the turn the
        heading grows as t^3). The first step from the execute is watched: the
        rudder order changes there, so the solver restarts anyway."""
        if self.execute_k is None or len(self.reversals) >= self.n_reversals:
            return False
        r, rp = abs(self.rate), abs(self.rate_prev)
        if r == 0.0 and rp == 0.0:  # at the execute, from rest
            return True
        nxt = (r * (r / rp) if rp > 0.0 else math.inf) if r > rp else r
        return self.event(None) + 3.0 * nxt * self.grid_step + 0.1 >= 0.0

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
            past = self.sign * psi - self.heading_deg
            self.sign = -self.sign
            self.command = self.sign * self.rudder
            self.reversals.append(dict(time=float(tc), k=k, applied_time=float(t),
                                       level=level, command=self.command, past=past))
        self.rate_prev = self.rate
        self.rate = (psi - pp) / (t - tp) if t > tp else self.rate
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


def turning_circle_metrics(series, execute_time=APPROACH, rudder_deg=35.0, length=None):
    """Metrics of docs/maneuvers.md "Turning circle" from a recorded series
    (dict: `time` and FMU output names, SI units, angles in rad); `length`
    (m) defaults to the series' yacht.length. The keys and their order are
    the master's."""
    if length is None:
        length = series_constant(series, "yacht.length")
    gravity = series_constant(series, "environment.gravity")
    m = dict(rudder_deg=float(rudder_deg), speed=NAN, execute_time=NAN, length=float(length),
             froude_number=NAN)
    m.update({k: NAN for k in TURNING_KEYS})
    g = turning_circle_geometry(series, execute_time)
    ie = g["ie"]
    if ie is None:
        m.update(imo.limits("turning-circle", rudder_deg))
        return m
    t = g["t"]
    speed = _col(series, "speed")
    m["execute_time"] = float(t[ie])
    m["speed"] = u0 = float(speed[ie])
    m["froude_number"] = froude(u0, length, gravity)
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
    m.update(imo.limits("turning-circle", rudder_deg, NAN, _div(length, u0)))
    return m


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


def zigzag_metrics(series, execute_time=APPROACH, rudder_deg=20.0, heading_deg=20.0, length=None):
    """Metrics of docs/maneuvers.md "Zigzag" from a recorded series; a
    negative rudder is the starboard-first zigzag, measured as the mirror of
    the port-first one (overshoots positive beyond the checking heading)."""
    if length is None:
        length = series_constant(series, "yacht.length")
    gravity = series_constant(series, "environment.gravity")
    m = dict(rudder_deg=float(rudder_deg), heading_deg=float(heading_deg), speed=NAN,
             execute_time=NAN, length=float(length), froude_number=NAN)
    m.update({k: NAN for k in ZIGZAG_KEYS})
    m["reversal_times"] = []
    z = zigzag_analysis(series, execute_time, rudder_deg, heading_deg)
    ie, t = z["ie"], z["t"]
    u0 = NAN
    if ie is not None:
        m["execute_time"] = float(t[ie])
        m["speed"] = u0 = float(_col(series, "speed")[ie])
        m["froude_number"] = froude(u0, length, gravity)
        fin = np.abs(z["psi_r"][ie:])
        fin = fin[np.isfinite(fin)]
        m["heading_change"] = float(fin.max()) if fin.size else NAN
    if ie is None:
        m.update(imo.limits("zigzag", rudder_deg, heading_deg))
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
    # the markers last, as the master prints them
    rt = m.pop("reversal_times")
    m.update(imo.limits("zigzag", rudder_deg, heading_deg, _div(length, u0)))
    m["reversal_times"] = rt
    return m

#!/usr/bin/env python3
"""The paper's foil studies (issue 5 point 4; docs/foil-studies.md), through
the C master `foilcat`.

    .venv/bin/python tools/studies.py [all|turning|phase|zigzag|trudder|sailing|seaway] \\
        [--out results/studies] [--quick] [--master PATH] [--fmu PATH] [--jobs 2]

Each study drives `build/bin/foilcat` by subprocess (`--json` for the
metrics, `--out` for the time series, kept in OUT/runs/), then writes into
OUT a table as CSV (STUDY.csv, one row per case, NaN as "nan") and as printed
text (STUDY.txt, also on stdout), and PNG plots (matplotlib, Agg):

- turning: 35 deg turning circles at Fn 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7,
  0.85 (U0 = Fn sqrt(g L), L = 13.45 m) for the bare hull, L-foils and
  V-foils (both with the ride-height and T-foil pitch controllers on):
  advance and tactical diameter / L against speed (paper Fig. 6,
  turning-diameters.png); the elevation of the hull, mean position.z in the
  steady turn minus the bare hull's position.z at t = 0 of the same speed,
  against the foiling boundary T = 0.22 m (Fig. 7, turning-elevation.png);
  the mean roll in the steady turn with the 6 deg line (Fig. 8,
  turning-roll.png).
- phase: the roll phase planes (attitude.roll vs rate.p, deg and deg/s) of
  the same turning circles after the execute, classified by
  tools/phaseplane.py over the steady turn (360-720 deg of heading change;
  180 deg to the end when the turn is shorter; the second half of the record
  after the execute when even that is missing) into stable focus, stable
  limit cycle, unstable (a run that failed during the simulation is
  unstable) (paper Table 3, phase.csv, phase-roll.png).
- zigzag: 20/20 at 15 kn (7.717 m/s), bare hull and L-foils with the
  controllers: overshoots, heading and rudder against time
  (zigzag-timeseries.png, Fig. 10), the heave phase plane (Fig. 11,
  zigzag-heave-phase.png): z - z(t_e) against the earth heave rate dz/dt, the
  central finite difference of position.z (not velocity.w, which is the body
  frame's).
- trudder: the T-rudder tow test (Fig. 16): `foilcat straight` at 1-6 m/s,
  L-foils at zero rake with both controllers off, T-foil angle 0, 1.5, 3
  deg, 30 s; the induced pitch is the mean attitude.pitch (deg, > 0 bow down)
  over the last 10 s, with a least-squares fit c0 + c1 U + c2 U^2 per angle
  (trudder-fit.csv, trudder-pitch.png).

- sailing: zigzag 10/10 with L-foils under the wing (Fig. 12): 20 kn target
  (start speed and autopilot.speed 10.29 m/s), TWS 30 kn (15.43 m/s), TWA 60
  deg starboard tack (wind.direction = heading - 60 deg, "from"),
  propulsion.mode 3 with wing.controller, T-foil controller on, rake
  controller on and off: first and second overshoots, the first (to port,
  bearing away) being the downwind one, the second the upwind one
  (sailing.csv, sailing-timeseries.png).
- seaway: `foilcat waves`, course keeping in the paper's quartering waves
  (lambda/L = 1, H/lambda = 0.04, travelling to the course + 45 deg) at 20 kn
  with the same wind and L-foils, rake controller on and off: amplitudes and
  RMS of roll, pitch, yaw, heave; roll, pitch and yaw phase planes (angle vs
  body rate, seaway-phase.png, classified by tools/phaseplane.py); the ratios
  of the amplitudes with / without active rake control (seaway-ratio.csv).

Sailing and seaway also run each case at prescribed surge speed in no wind,
propulsion "speed-no-wind": the reference, and the only results when the FMU
refuses the sail (the refused sail rows stay in the tables, with the reason).

`all` runs the six; the phase study reuses the turning circles of the same
invocation. `--quick` runs a reduced set (Fn 0.2, 0.5, 0.85; tow speeds 2, 4,
6 m/s; 60 s instead of 150 s in waves). Cases run `--jobs` at a time
(default 2).

A configuration the FMU refuses (for instance foils that this FMU release
does not model: fmi2ExitInitializationMode fails; or a variable it does not
have) is skipped with a note on stdout and the status "refused" in the
tables; a run that fails during the simulation (fmi2Discard, a capsize) has
the status "failed" with the master's message. The exit status is 1 when a
bare-hull case is not "ok" (the bare hull must always run) or the master is
missing, else 0.
"""

import argparse
import concurrent.futures as cf
import csv
import json
import math
import os
import pathlib
import subprocess
import sys
import threading

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import maneuvers as mv  # noqa: E402
import phaseplane as pp  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
L = mv.L                # 13.45 m
G = mv.G                # 9.81 m/s^2
T_DRAFT = 0.22          # m, static draft of the bare hull = the foiling boundary (data.md)
ROLL_LIMIT = 6.0        # deg, the paper's bound on the mean roll in the turn
RUDDER_TURN = 35.0      # deg
ZIGZAG = (20.0, 20.0)   # rudder / heading, deg
ZIGZAG_SPEED = 7.717    # m/s, 15 kn
TOW_STOP = 30.0         # s
TOW_AVERAGE = 10.0      # s, the last seconds averaged for the induced pitch
TOW_ANGLES = (0.0, 1.5, 3.0)   # deg
PAPER_OVERSHOOT = {"bare": 0.5, "L": 4.7}  # deg, zigzag 20/20 at 15 kn (data.md)

FN_FULL = (0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.85)
FN_QUICK = (0.2, 0.5, 0.85)
PHASE_PLOT_FN = (0.2, 0.4, 0.6, 0.85)   # the columns of phase-roll.png (full set)
TOW_SPEEDS_FULL = (1.0, 2.0, 3.0, 4.0, 5.0, 6.0)
TOW_SPEEDS_QUICK = (2.0, 4.0, 6.0)

CONTROLLERS = ["--set", "foil.controller=true", "--set", "tfoil.controller=true"]
CONFIGS = {  # key: (label, foilcat arguments)
    "bare": ("bare hull", ["--foils", "none"]),
    "L": ("L-foils", ["--foils", "L"] + CONTROLLERS),
    "V": ("V-foils", ["--foils", "V"] + CONTROLLERS),
}
COLORS = {"bare": "tab:blue", "L": "tab:red", "V": "tab:green"}
# Propulsion in the maneuvers: the paper prescribes the ship velocity ("surge
# and sway are free and ship velocity is prescribed by the test"); the
# standard turning circle of docs/maneuvers.md freezes the thrust at the
# execute. Both are run (the master's --set applies after its own settings).
PROPULSION = {  # key: (label, foilcat arguments)
    "speed": ("prescribed surge speed", ["--set", "propulsion.mode=1"]),
    "thrust": ("constant thrust", []),
}
STYLES = {"speed": "-", "thrust": "--"}
NAN = math.nan
OK, REFUSED, FAILED = "ok", "refused", "failed"
STUDIES = ("turning", "phase", "zigzag", "trudder", "sailing", "seaway")


def froude_speed(fn):
    return fn * math.sqrt(G * L)


def say(*a):
    print(*a, flush=True)


# ---------------------------------------------------------------------------
# running the master

class Case:
    """One run of the master: its name, arguments, and once run its status
    (ok / refused / failed), the reason, the metrics and the CSV path."""

    def __init__(self, name, args, config=None):
        self.name, self.args, self.config = name, list(args), config
        self.status, self.reason, self.metrics, self.csv = None, "", {}, None
        self._series = None

    @property
    def ok(self):
        return self.status == OK

    def series(self):
        if self._series is None and self.ok:
            self._series = mv.read_csv(str(self.csv))
        return self._series


def _last_error(stderr):
    lines = [s.strip() for s in stderr.splitlines() if s.strip()]
    for s in reversed(lines):
        if s.startswith("foilcat:"):
            return s[len("foilcat:"):].strip()
    return lines[-1] if lines else "no message"


class Runner:
    def __init__(self, master, fmu, outdir, jobs=2, timeout=900):
        self.master, self.fmu, self.jobs, self.timeout = master, fmu, jobs, timeout
        self.rundir = pathlib.Path(outdir) / "runs"
        self.rundir.mkdir(parents=True, exist_ok=True)
        self.done = {}
        self.lock = threading.Lock()

    def _run_one(self, case):
        csv_path = self.rundir / f"{case.name}.csv"
        json_path = self.rundir / f"{case.name}.json"
        for p in (csv_path, json_path):
            if p.exists():
                p.unlink()
        cmd = [self.master] + case.args + ["--out", str(csv_path), "--json"]
        if self.fmu:
            cmd += ["--fmu", self.fmu]
        try:
            r = subprocess.run(cmd, capture_output=True, text=True, timeout=self.timeout)
        except subprocess.TimeoutExpired:
            case.status, case.reason = FAILED, f"timed out after {self.timeout} s"
            return case
        if r.returncode == 0:
            try:
                case.metrics = json.loads(r.stdout)
            except ValueError as e:
                case.status, case.reason = FAILED, f"unreadable JSON: {e}"
                return case
            json_path.write_text(r.stdout)
            case.status, case.csv = OK, csv_path
        else:
            msg = _last_error(r.stderr)
            case.status, case.reason = mv.classify_failure(msg), msg
        return case

    def run(self, cases):
        """Run the cases not yet run by this runner (same name and arguments
        reuse the earlier result), `jobs` at a time; print a line per case."""
        todo = []
        for c in cases:
            prev = self.done.get(c.name)
            if prev is not None and prev.args == c.args:
                c.__dict__.update(prev.__dict__)
            else:
                todo.append(c)
        with cf.ThreadPoolExecutor(max_workers=max(1, self.jobs)) as ex:
            for k, c in enumerate(ex.map(self._run_one, todo), 1):
                self.done[c.name] = c
                n = f"[{k}/{len(todo)}]"  # progress within this study's runs
                if c.ok:
                    say(f"studies: {n} {c.name}: ok")
                elif c.status == REFUSED:
                    say(f"studies: {n} note: skipped {c.name}: the FMU refused the "
                        f"configuration ({c.reason})")
                else:
                    say(f"studies: {n} {c.name}: failed during the run ({c.reason})")
        return cases


# ---------------------------------------------------------------------------
# tables

def fmt(v, spec=".4g"):
    if v is None:
        return "n/a"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        return "n/a" if not math.isfinite(v) else format(float(v), spec)
    return str(v)


def csv_value(v):
    if v is None:
        return "nan"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (float, np.floating)):
        return "nan" if not math.isfinite(v) else repr(float(v))
    return str(v)


def write_table(outdir, stem, columns, rows, title, specs=None, notes=(), shown=None):
    """STEM.csv (every column, full precision) and STEM.txt (the printed
    table of the `shown` columns, default all: title, bordered table,
    notes); prints the text. Returns the text."""
    outdir = pathlib.Path(outdir)
    with open(outdir / f"{stem}.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for r in rows:
            w.writerow([csv_value(r.get(c)) for c in columns])
    specs = specs or {}
    columns = list(shown or columns)
    cells = [[fmt(r.get(c), specs.get(c, ".4g")) for c in columns] for r in rows]
    width = [max([len(c)] + [len(x[i]) for x in cells]) for i, c in enumerate(columns)]
    line = "+-" + "-+-".join("-" * n for n in width) + "-+"

    def show(items):
        out = []
        for i, s in enumerate(items):
            out.append(s.ljust(width[i]) if i == 0 or not mv.is_number_cell(s) else s.rjust(width[i]))
        return "| " + " | ".join(out) + " |"

    text = [title, line, show(columns), line] + [show(x) for x in cells] + [line]
    text += list(notes)
    text = "\n".join(text) + "\n"
    (outdir / f"{stem}.txt").write_text(text)
    say()
    say(text)
    return text


def read_table(path):
    """Rows of a STUDY.csv as dicts of str (for tests and the doc)."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _num(m, key):
    v = m.get(key) if m else None
    return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else NAN


def _note_missing(ax, configs_missing):
    if configs_missing:
        ax.text(0.02, 0.02, "not run (refused by the FMU): " + ", ".join(configs_missing),
                transform=ax.transAxes, fontsize=8, color="0.4")


# ---------------------------------------------------------------------------
# turning circles (Figs. 6-8)

def turning_cases(fns):
    cases = []
    for prop, (_, pargs) in PROPULSION.items():
        for key, (_, args) in CONFIGS.items():
            for fn in fns:
                u = froude_speed(fn)
                c = Case(f"turning-{key}-{prop}-Fn{fn:g}", ["turning-circle"] + args +
                         ["--rudder", f"{RUDDER_TURN:g}", "--speed", f"{u:.4f}"] + pargs, key)
                c.fn, c.u, c.prop = fn, u, prop
                cases.append(c)
    return cases


def steady_slice(series, execute_time):
    """The steady turn (docs/maneuvers.md) as a slice, with the rule used."""
    g = mv.turning_circle_geometry(series, execute_time)
    ie = g["ie"]
    if ie is None:
        return None, "no execute"
    w = mv.steady_window(g["abs_psi_r"], ie)
    if w is not None:
        reached = float(np.nanmax(g["abs_psi_r"][ie:]))
        return slice(w[0], w[1] + 1), ("360-720 deg" if reached >= 720.0 else "180 deg-end")
    n = len(g["t"])
    return slice(ie + (n - ie) // 2, n), "second half after the execute"


def study_turning(runner, outdir, quick):
    fns = FN_QUICK if quick else FN_FULL
    cases = runner.run(turning_cases(fns))
    rest = {}
    for c in cases:
        if c.config == "bare" and c.ok:
            rest[c.fn] = float(c.series()["position.z"][0])
    rows = []
    for c in cases:
        m = c.metrics
        r = dict(config=c.config, propulsion=c.prop, Fn=c.fn, U0=c.u, status=c.status,
                 advance_L=_num(m, "advance_L"), tactical_diameter_L=_num(m, "tactical_diameter_L"),
                 steady_diameter_L=_num(m, "steady_diameter_L"), speed_loss=_num(m, "speed_loss"),
                 roll_mean=_num(m, "roll_mean"), roll_amplitude=_num(m, "roll_amplitude"),
                 pitch_mean=_num(m, "pitch_mean"), heave_mean=_num(m, "heave_mean"),
                 z_rest=rest.get(c.fn, NAN), elevation=NAN, foiling=None,
                 wetted_ratio=NAN, heading_change=_num(m, "heading_change"),
                 approach_elevation=NAN, approach_heave_range=NAN, turn_sense="",
                 note=c.reason)
        if c.ok:
            s = c.series()
            te = _num(m, "execute_time")
            te = te if math.isfinite(te) else mv.APPROACH
            t = s["time"]
            ie = int(np.searchsorted(t, te - 1e-9))
            # a steady approach? the half range of position.z over its last 5 s
            r["approach_heave_range"] = pp.half_range(s["position.z"][(t >= te - 5.0) &
                                                                     (t <= te + 1e-9)])
            r["approach_elevation"] = float(s["position.z"][ie]) - r["z_rest"]
            psi_r = mv.relative_heading_deg(s["attitude.yaw"], ie)
            r["turn_sense"] = "port" if psi_r[-1] > 0 else "starboard"
            win, rule = steady_slice(s, te)
            if win is not None:
                r["wetted_ratio"] = mv.time_average(s["time"][win], s["wettedSurface.ratio"][win])
                if not math.isfinite(r["heave_mean"]):
                    r["heave_mean"] = mv.time_average(s["time"][win], s["position.z"][win])
                if not math.isfinite(r["roll_mean"]):
                    r["roll_mean"] = mv.time_average(s["time"][win],
                                                     np.degrees(s["attitude.roll"][win]))
                r["note"] = f"steady window {rule}"
            r["elevation"] = r["heave_mean"] - r["z_rest"]
            if math.isfinite(r["elevation"]):
                r["foiling"] = bool(r["elevation"] > T_DRAFT)
        rows.append(r)
    columns = ["config", "propulsion", "Fn", "U0", "status", "advance_L", "tactical_diameter_L",
               "steady_diameter_L", "speed_loss", "roll_mean", "roll_amplitude", "pitch_mean",
               "heave_mean", "z_rest", "elevation", "foiling", "wetted_ratio", "heading_change",
               "turn_sense", "approach_elevation", "approach_heave_range", "note"]
    specs = dict(Fn=".2f", U0=".3f", advance_L=".3f", tactical_diameter_L=".3f",
                 steady_diameter_L=".3f", speed_loss=".3f", roll_mean=".2f",
                 roll_amplitude=".3f", pitch_mean=".2f", heave_mean=".3f", z_rest=".3f",
                 elevation=".3f", wetted_ratio=".3f", heading_change=".0f",
                 approach_elevation=".3f", approach_heave_range=".3f")
    notes = ["propulsion: speed = prescribed surge speed (the paper's test), thrust = the "
             "thrust of the approach frozen at the execute (docs/maneuvers.md)",
             f"35 deg rudder; L = {L} m, U0 = Fn sqrt(g L); lengths / L; roll and pitch in deg "
             "(means over the steady turn); heave_mean = mean position.z (m) in the steady turn; "
             "z_rest = the bare hull's position.z at t = 0 of the same speed; elevation = "
             f"heave_mean - z_rest; foiling when elevation > T = {T_DRAFT} m; wetted_ratio = "
             "mean wettedSurface.ratio in the steady turn; turn_sense = the side psi_r ends on "
             "(the rudder turns to port); approach_elevation = position.z at the execute minus "
             "z_rest (m: foiling before the turn when > T); approach_heave_range = half the range of position.z "
             "over the last 5 s before the execute (m; not small: the approach was not steady)."]
    shown = ["config", "propulsion", "Fn", "U0", "status", "advance_L", "tactical_diameter_L",
             "steady_diameter_L", "speed_loss", "roll_mean", "roll_amplitude", "elevation",
             "foiling", "wetted_ratio", "turn_sense", "approach_elevation",
             "approach_heave_range", "note"]
    write_table(outdir, "turning", columns, rows, "turning circles (paper Figs. 6-8):", specs,
                notes + ["(turning.csv has every column: pitch_mean, heave_mean, z_rest, "
                         "heading_change too)"], shown)
    plot_turning(rows, outdir)
    return cases, rows


def _series_by_config(rows, key):
    """{(config, propulsion): [(U0, value)]} of the rows that ran."""
    out = {}
    for prop in PROPULSION:
        for cfg in CONFIGS:
            pts = [(r["U0"], r[key]) for r in rows if r["config"] == cfg
                   and r.get("propulsion", prop) == prop and r["status"] == OK
                   and r[key] is not None and math.isfinite(r[key])]
            out[(cfg, prop)] = pts
    return out


def _label(cfg, prop):
    return f"{CONFIGS[cfg][0]}, {PROPULSION[prop][0]}"


def _refused(rows):
    return [CONFIGS[cfg][0] for cfg in CONFIGS
            if not any(r["config"] == cfg and r["status"] == OK for r in rows)
            and any(r["config"] == cfg and r["status"] == REFUSED for r in rows)]


def plot_turning(rows, outdir):
    plt = _plt()
    missing = _refused(rows)
    fig, axes = plt.subplots(1, 2, figsize=(12, 5), sharex=True)
    for ax, key, imo, title in ((axes[0], "advance_L", 4.5, "advance"),
                                (axes[1], "tactical_diameter_L", 5.0, "tactical diameter")):
        for (cfg, prop), pts in _series_by_config(rows, key).items():
            if pts:
                u, v = zip(*pts)
                ax.plot(u, v, marker="o", ls=STYLES[prop], color=COLORS[cfg], ms=4,
                        label=_label(cfg, prop))
        ax.axhline(imo, color="0.5", ls="--", lw=1, label=f"IMO marker {imo:g} L")
        ax.set_xlabel("approach speed U0 (m/s)")
        ax.set_ylabel(f"{title} / L")
        ax.set_title(f"{title}, 35 deg rudder")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, handlelength=3)
        _note_missing(ax, missing)
    fig.tight_layout()
    fig.savefig(pathlib.Path(outdir) / "turning-diameters.png", dpi=110)
    plt.close(fig)

    for key, fname, ylabel, title, lines in (
            ("elevation", "turning-elevation.png", "elevation of the hull (m)",
             "hull elevation in the steady turn (Fig. 7)",
             [(T_DRAFT, f"foiling boundary T = {T_DRAFT} m")]),
            ("roll_mean", "turning-roll.png", "mean roll in the steady turn (deg)",
             "mean roll (Fig. 8; > 0 heel to starboard)",
             [(ROLL_LIMIT, f"{ROLL_LIMIT:g} deg"), (-ROLL_LIMIT, None)])):
        fig, ax = plt.subplots(figsize=(7.5, 5))
        for (cfg, prop), pts in _series_by_config(rows, key).items():
            if pts:
                u, v = zip(*pts)
                ax.plot(u, v, marker="o", ls=STYLES[prop], color=COLORS[cfg], ms=4,
                        label=_label(cfg, prop))
        for y, lab in lines:
            ax.axhline(y, color="k", ls="--", lw=1, label=lab)
        ax.set_xlabel("approach speed U0 (m/s)")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        _note_missing(ax, missing)
        fig.tight_layout()
        fig.savefig(pathlib.Path(outdir) / fname, dpi=110)
        plt.close(fig)


# ---------------------------------------------------------------------------
# roll phase planes (Table 3)

def study_phase(runner, outdir, quick):
    fns = FN_QUICK if quick else FN_FULL
    cases = runner.run(turning_cases(fns))
    rows, planes = [], {}
    for c in cases:
        r = dict(config=c.config, propulsion=c.prop, Fn=c.fn, U0=c.u, status=c.status,
                 classification="",
                 reason=c.reason, window="", amp_first=NAN, amp_last=NAN, ratio=NAN,
                 roll_mean=NAN, amp_roll=NAN, amp_rate=NAN, crossings=NAN)
        if c.status == FAILED:
            res = pp.classify_failed(c.reason)
            r.update(classification=res["classification"], reason=res["reason"])
        elif c.ok:
            s = c.series()
            te = _num(c.metrics, "execute_time")
            te = te if math.isfinite(te) else mv.APPROACH
            win, rule = steady_slice(s, te)
            t = s["time"]
            roll, p = np.degrees(s["attitude.roll"]), np.degrees(s["rate.p"])
            if win is None or (win.stop - win.start) < 6:
                r.update(classification="", reason="no steady part to classify")
            else:
                res = pp.classify(t[win], roll[win], p[win])
                r.update(classification=res["classification"], reason=res["reason"],
                         window=rule, amp_first=res["amp_first"], amp_last=res["amp_last"],
                         ratio=res["ratio"], roll_mean=res["mean_x"], amp_roll=res["amp_x"],
                         amp_rate=res["amp_xdot"], crossings=res["crossings"])
            after = t >= te - 1e-9
            planes[(c.config, c.prop, c.fn)] = (roll[after], p[after], win, np.nonzero(after)[0][0],
                                        r["classification"])
        else:
            r.update(classification="not run", reason=c.reason)
        rows.append(r)
    columns = ["config", "propulsion", "Fn", "U0", "status", "classification", "window",
               "roll_mean",
               "amp_roll", "amp_rate", "amp_first", "amp_last", "ratio", "crossings", "reason"]
    specs = dict(Fn=".2f", U0=".3f", roll_mean=".3f", amp_roll=".3g", amp_rate=".3g",
                 amp_first=".3g", amp_last=".3g", ratio=".3f")
    th = pp.THRESHOLDS
    notes = [f"roll phase planes (attitude.roll deg vs rate.p deg/s) over the steady turn; "
             f"point: half ranges below {th['x_tol']} deg and {th['xdot_tol']} deg/s; "
             f"A3/A1 (last/first third) < {th['decay_ratio']}: stable focus, > "
             f"{th['growth_ratio']}: unstable, else stable limit cycle; a run that failed "
             "during the simulation: unstable."]
    # the matrix of the paper's Table 3: configurations x speeds
    abbrev = {pp.STABLE_FOCUS: "focus", pp.LIMIT_CYCLE: "limit cycle", pp.UNSTABLE: "unstable"}
    matrix = ["", "classification by configuration, propulsion and Fn:"]
    head = "  " + "config".ljust(16) + "".join(f"Fn {fn:<12g}" for fn in fns)
    matrix.append(head)
    for prop in PROPULSION:
        for cfg in CONFIGS:
            cells = []
            for fn in fns:
                rr = next(x for x in rows if x["config"] == cfg and x["propulsion"] == prop
                          and x["Fn"] == fn)
                cells.append(abbrev.get(rr["classification"], "-" if rr["status"] == REFUSED
                                        else "n/a"))
            matrix.append("  " + f"{cfg} {prop}".ljust(16) + "".join(f"{x:<15}" for x in cells))
    matrix.append("  (-: refused by the FMU, not run)")
    shown = ["config", "propulsion", "Fn", "U0", "status", "classification", "roll_mean",
             "amp_roll",
             "amp_rate", "ratio", "crossings", "reason"]
    write_table(outdir, "phase", columns, rows, "roll phase planes (paper Table 3):", specs,
                notes + matrix, shown)
    plot_phase(planes, rows, fns, outdir, quick)
    return cases, rows


def plot_phase(planes, rows, fns, outdir, quick):
    for prop in PROPULSION:
        _plot_phase(planes, rows, fns, outdir, quick, prop)


def _plot_phase(planes, rows, fns, outdir, quick, prop):
    plt = _plt()
    cols = fns if quick else PHASE_PLOT_FN
    fig, axes = plt.subplots(len(CONFIGS), len(cols), figsize=(3.2 * len(cols), 3.0 * len(CONFIGS)),
                             squeeze=False)
    for i, cfg in enumerate(CONFIGS):
        for j, fn in enumerate(cols):
            ax = axes[i][j]
            ax.set_title(f"{CONFIGS[cfg][0]}, Fn {fn:g}", fontsize=9)
            if (cfg, prop, fn) in planes:
                roll, p, win, i0, cls = planes[(cfg, prop, fn)]
                ax.plot(roll, p, color="0.7", lw=0.8, label="after the execute")
                if win is not None:
                    a, b = win.start - i0, win.stop - i0
                    ax.plot(roll[a:b], p[a:b], color=COLORS[cfg], lw=1.0, label="steady turn")
                    ax.plot(roll[-1], p[-1], "ko", ms=3)
                ax.text(0.03, 0.92, cls or "n/a", transform=ax.transAxes, fontsize=8,
                        bbox=dict(fc="w", ec="0.8"))
            else:
                rr = next((x for x in rows if x["config"] == cfg and x["propulsion"] == prop
                           and x["Fn"] == fn), None)
                txt = "not run" if rr is None else (
                    f"{rr['status']}\n{rr['classification']}" if rr["status"] == FAILED
                    else "refused by the FMU")
                ax.text(0.5, 0.5, txt, transform=ax.transAxes, ha="center", va="center",
                        fontsize=8, color="0.4", wrap=True)
            ax.set_xlabel("roll (deg)", fontsize=8)
            ax.set_ylabel("roll rate p (deg/s)", fontsize=8)
            ax.tick_params(labelsize=7)
            ax.grid(alpha=0.3)
    fig.suptitle(f"roll phase planes after the execute, {PROPULSION[prop][0]} "
                 "(grey: all, colour: the steady turn, dot: the end)", fontsize=10)
    fig.tight_layout()
    fig.savefig(pathlib.Path(outdir) / f"phase-roll-{prop}.png", dpi=100)
    plt.close(fig)


# ---------------------------------------------------------------------------
# zigzag 20/20 at 15 kn (Figs. 10-11)

def study_zigzag(runner, outdir, quick):
    rud, head = ZIGZAG
    cases = []
    for prop, (_, pargs) in PROPULSION.items():
        for cfg in ("bare", "L"):
            c = Case(f"zigzag-{cfg}-{prop}-20-20", ["zigzag"] + CONFIGS[cfg][1] +
                     ["--rudder", f"{rud:g}", "--heading", f"{head:g}",
                      "--speed", f"{ZIGZAG_SPEED}"] + pargs, cfg)
            c.prop = prop
            cases.append(c)
    runner.run(cases)
    rows, traces = [], {}
    for c in cases:
        m = c.metrics
        r = dict(config=c.config, propulsion=c.prop, U0=ZIGZAG_SPEED, status=c.status,
                 first_overshoot=_num(m, "first_overshoot"),
                 second_overshoot=_num(m, "second_overshoot"),
                 paper_first_overshoot=PAPER_OVERSHOOT[c.config],
                 initial_turning_time=_num(m, "initial_turning_time"),
                 time_to_check_yaw=_num(m, "time_to_check_yaw"), period=_num(m, "period"),
                 heave_amplitude=NAN, heave_rate_amplitude=NAN, heave_class="",
                 wetted_ratio=NAN, note=c.reason)
        if c.ok:
            s = c.series()
            t = s["time"]
            te = _num(m, "execute_time")
            te = te if math.isfinite(te) else mv.APPROACH
            ie = int(np.searchsorted(t, te - 1e-9))
            z = s["position.z"]
            dz = pp.finite_difference_rate(t, z)
            zr = z - z[ie]
            psi_r = mv.relative_heading_deg(s["attitude.yaw"], ie)
            traces[(c.config, c.prop)] = dict(t=t, psi=psi_r, rudder=np.degrees(s["rudder.angle"]),
                                    zr=zr, dz=dz, ie=ie)
            sl = slice(ie, len(t))
            r["heave_amplitude"] = pp.half_range(zr[sl])
            r["heave_rate_amplitude"] = pp.half_range(dz[sl])
            r["wetted_ratio"] = mv.time_average(t[sl], s["wettedSurface.ratio"][sl])
            if len(t) - ie >= 6:
                r["heave_class"] = pp.classify(t[sl], zr[sl], dz[sl],
                                               **pp.HEAVE_THRESHOLDS)["classification"]
            r["note"] = ""
        rows.append(r)
    columns = ["config", "propulsion", "U0", "status", "first_overshoot", "paper_first_overshoot",
               "second_overshoot", "initial_turning_time", "time_to_check_yaw", "period",
               "heave_amplitude", "heave_rate_amplitude", "heave_class", "wetted_ratio", "note"]
    specs = dict(U0=".3f", first_overshoot=".2f", second_overshoot=".2f",
                 paper_first_overshoot=".1f", initial_turning_time=".2f",
                 time_to_check_yaw=".2f", period=".2f", heave_amplitude=".4f",
                 heave_rate_amplitude=".4f", wetted_ratio=".3f")
    notes = ["propulsion: speed = prescribed surge speed (the paper's), thrust = constant "
             "thrust from the execute (docs/maneuvers.md)",
             "zigzag 20/20 at 15 kn, first execute to port; overshoots in deg, times in s; "
             "heave: z - z(t_e) (m) and the earth heave rate dz/dt by central differences of "
             "position.z (m/s), half ranges after the execute; heave_class by "
             "tools/phaseplane.py (heave tolerances 2 mm, 2 mm/s) over the whole zigzag "
             "(indicative: a zigzag is not steady)."]
    write_table(outdir, "zigzag", columns, rows, "zigzag 20/20 at 15 kn (paper Figs. 10-11):",
                specs, notes)
    plot_zigzag(traces, rows, outdir)
    return cases, rows


def plot_zigzag(traces, rows, outdir):
    plt = _plt()
    refused = sorted({CONFIGS[r["config"]][0] for r in rows if r["status"] == REFUSED})
    fig, axes = plt.subplots(len(PROPULSION), 1, figsize=(9, 7), sharex=True, squeeze=False)
    for ax, prop in zip(axes[:, 0], PROPULSION):
        for (cfg, pr), tr in traces.items():
            if pr != prop:
                continue
            t = tr["t"] - tr["t"][tr["ie"]]
            ax.plot(t, tr["psi"], color=COLORS[cfg], label=f"heading change, {CONFIGS[cfg][0]}")
            ax.plot(t, tr["rudder"], color=COLORS[cfg], ls="--", lw=1,
                    label=f"rudder, {CONFIGS[cfg][0]}")
        for y in (-ZIGZAG[1], ZIGZAG[1]):
            ax.axhline(y, color="0.6", lw=0.8, ls=":")
        ax.set_xlim(left=-5)
        ax.set_ylabel("deg")
        ax.set_title(f"zigzag 20/20 at 15 kn, {PROPULSION[prop][0]} (Fig. 10)", fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, handlelength=3)
        _note_missing(ax, refused)
    axes[-1, 0].set_xlabel("time after the execute (s)")
    fig.tight_layout()
    fig.savefig(pathlib.Path(outdir) / "zigzag-timeseries.png", dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6.5, 5))
    for (cfg, prop), tr in traces.items():
        ie = tr["ie"]
        ax.plot(tr["zr"][ie:], tr["dz"][ie:], color=COLORS[cfg], ls=STYLES[prop], lw=0.9,
                label=_label(cfg, prop))
        ax.plot(tr["zr"][-1], tr["dz"][-1], "o", color=COLORS[cfg], ms=4)
    ax.set_xlabel("z - z(t_e) (m)")
    ax.set_ylabel("earth heave rate dz/dt (m/s, finite differences)")
    ax.set_title("heave phase plane, zigzag 20/20 at 15 kn (Fig. 11)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    _note_missing(ax, refused)
    fig.tight_layout()
    fig.savefig(pathlib.Path(outdir) / "zigzag-heave-phase.png", dpi=110)
    plt.close(fig)


# ---------------------------------------------------------------------------
# T-rudder tow test (Fig. 16)

def study_trudder(runner, outdir, quick):
    speeds = TOW_SPEEDS_QUICK if quick else TOW_SPEEDS_FULL
    cases = []
    for a in TOW_ANGLES:
        for u in speeds:
            c = Case(f"trudder-a{a:g}-U{u:g}",
                     ["straight", "--foils", "L", "--speed", f"{u:g}", "--stop-time",
                      f"{TOW_STOP:g}", "--set", "foil.controller=false",
                      "--set", "foil.rakeCommand=0", "--set", "tfoil.controller=false",
                      "--set", f"tfoil.command={math.radians(a):.12g}"], "L")
            c.angle, c.u = a, u
            cases.append(c)
    runner.run(cases)
    rows = []
    for c in cases:
        r = dict(tfoil_deg=c.angle, U=c.u, status=c.status, pitch_mean=NAN, pitch_range=NAN,
                 heave_mean=NAN, wetted_ratio=NAN, tfoil_applied_deg=NAN,
                 pitch_minus_angle0=NAN, note=c.reason)
        if c.ok:
            s = c.series()
            t = s["time"]
            sl = t >= t[-1] - TOW_AVERAGE - 1e-9
            pitch = np.degrees(s["attitude.pitch"][sl])
            r.update(pitch_mean=mv.time_average(t[sl], pitch), pitch_range=pp.half_range(pitch),
                     heave_mean=mv.time_average(t[sl], s["position.z"][sl]),
                     wetted_ratio=mv.time_average(t[sl], s["wettedSurface.ratio"][sl]),
                     tfoil_applied_deg=float(np.degrees(s["tfoil.angle"][-1])), note="")
        rows.append(r)
    base = {r["U"]: r["pitch_mean"] for r in rows if r["tfoil_deg"] == 0.0}
    for r in rows:
        r["pitch_minus_angle0"] = r["pitch_mean"] - base.get(r["U"], NAN)
    fits = []
    for a in TOW_ANGLES:
        pts = [(r["U"], r["pitch_mean"]) for r in rows
               if r["tfoil_deg"] == a and math.isfinite(r["pitch_mean"])]
        f = dict(tfoil_deg=a, points=len(pts), c0=NAN, c1=NAN, c2=NAN, rms=NAN)
        if len(pts) >= 3:
            u, p = map(np.asarray, zip(*pts))
            c2, c1, c0 = np.polyfit(u, p, 2)
            f.update(c0=float(c0), c1=float(c1), c2=float(c2),
                     rms=float(np.sqrt(np.mean((np.polyval([c2, c1, c0], u) - p) ** 2))))
        fits.append(f)
    columns = ["tfoil_deg", "U", "status", "pitch_mean", "pitch_minus_angle0", "pitch_range",
               "heave_mean", "wetted_ratio", "tfoil_applied_deg", "note"]
    specs = dict(tfoil_deg=".1f", U=".1f", pitch_mean=".3f", pitch_minus_angle0=".3f",
                 pitch_range=".3g", heave_mean=".3f", wetted_ratio=".3f",
                 tfoil_applied_deg=".2f")
    notes = [f"straight runs of {TOW_STOP:g} s, L-foils at zero rake, both controllers off; "
             f"pitch (deg, > 0 bow down) averaged over the last {TOW_AVERAGE:g} s; "
             "pitch_range = half its max-min range there; pitch_minus_angle0 = pitch minus "
             "the 0 deg T-foil pitch at the same speed."]
    write_table(outdir, "trudder", columns, rows, "T-rudder tow test (paper Fig. 16):", specs,
                notes)
    write_table(outdir, "trudder-fit", ["tfoil_deg", "points", "c0", "c1", "c2", "rms"], fits,
                "induced pitch fit: pitch(deg) = c0 + c1 U + c2 U^2 (U in m/s):",
                dict(tfoil_deg=".1f", c0=".4g", c1=".4g", c2=".4g", rms=".3g"))
    plot_trudder(rows, fits, outdir)
    return cases, rows


def plot_trudder(rows, fits, outdir):
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    colors = dict(zip(TOW_ANGLES, ("tab:blue", "tab:orange", "tab:red")))
    any_ok = False
    for f in fits:
        a = f["tfoil_deg"]
        pts = [(r["U"], r["pitch_mean"]) for r in rows
               if r["tfoil_deg"] == a and math.isfinite(r["pitch_mean"])]
        if not pts:
            continue
        any_ok = True
        u, p = zip(*pts)
        ax.plot(u, p, "o", color=colors[a], label=f"T-foil {a:g} deg")
        if math.isfinite(f["c2"]):
            uu = np.linspace(min(u), max(u), 50)
            ax.plot(uu, np.polyval([f["c2"], f["c1"], f["c0"]], uu), "-", color=colors[a], lw=1)
    if not any_ok:
        ax.text(0.5, 0.5, "not run: L-foils refused by the FMU", transform=ax.transAxes,
                ha="center", color="0.4")
    ax.set_xlabel("tow speed U (m/s)")
    ax.set_ylabel("induced pitch (deg, > 0 bow down)")
    ax.set_title("T-rudder tow test (Fig. 16): points and c0 + c1 U + c2 U^2")
    ax.grid(alpha=0.3)
    if any_ok:
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(pathlib.Path(outdir) / "trudder-pitch.png", dpi=110)
    plt.close(fig)


# ---------------------------------------------------------------------------
# sailing under the wing: zigzag 10/10 (Fig. 12) and course keeping in
# quartering waves (Figs. 13-14)

SAIL_SPEED = 10.29          # m/s, 20 kn: the target (autopilot.speed) / the prescribed speed
SAIL_TWS = 15.43            # m/s, 30 kn at 10 m
SAIL_TWA = 60.0             # deg, starboard tack: wind.direction = heading - TWA ("from")
SAIL_HEADING = 0.0          # deg, initial.heading = autopilot.heading
SAIL_ZIGZAG = (10.0, 10.0)  # rudder / heading, deg
SEAWAY_SETTLE = 30.0        # s excluded from the metrics (the master's default)
SEAWAY_STOP = {False: 150.0, True: 60.0}   # s, full / --quick
YAW_KEPT = 10.0             # deg: a yaw amplitude below it is "course kept"
PAPER_DOWNWIND_OVERSHOOT = 2.0  # deg, "downwind overshoot up to about 2 deg" (data.md)


def sail_args():
    wind_from = math.radians(SAIL_HEADING - SAIL_TWA)
    # the crew to windward: the starboard hull on starboard tack (crew.side -1)
    return ["--set", "propulsion.mode=3", "--set", "wing.controller=true",
            "--set", f"wind.speed={SAIL_TWS:g}", "--set", f"wind.direction={wind_from:.12g}",
            "--set", "crew.side=-1"]


# propulsion of the sailing studies: the wing in the wind, and, while the
# FMU refuses the sail, prescribed speed in no wind (labelled so)
SAIL_PROPULSION = {
    "sail": ("wing sail, TWS 30 kn, TWA 60 deg starboard tack", sail_args),
    "speed-no-wind": ("prescribed speed, no wind (reference)",
                      lambda: ["--set", "propulsion.mode=1"]),
}
RAKE = {True: "active rake control", False: "fixed rake"}
RAKE_KEY = {True: "rake-on", False: "rake-off"}


def rake_args(on):
    return ["--foils", "L", "--set", f"foil.controller={'true' if on else 'false'}",
            "--set", "tfoil.controller=true"]


def run_sail_cases(runner, make):
    """make(prop, rake_on) -> Case. The sail cases and, as the reference
    (and the stand-in while the FMU refuses the sail), the prescribed-speed
    no-wind cases, each with and without active rake control."""
    cases = [make(prop, on) for prop in SAIL_PROPULSION for on in (True, False)]
    runner.run(cases)
    if any(c.prop == "sail" and c.status == REFUSED for c in cases):
        say("studies: note: the FMU refused the sail (propulsion.mode 3, wing.controller); "
            "only the 'speed-no-wind' cases (prescribed speed, no wind) have results, the "
            "sail results are pending")
    return cases


def _sail_row(c):
    return dict(propulsion=c.prop, rake_control=bool(c.rake), status=c.status)


def study_sailing(runner, outdir, quick):
    rud, head = SAIL_ZIGZAG

    def make(prop, on):
        c = Case(f"sailing-{prop}-{RAKE_KEY[on]}-10-10",
                 ["zigzag"] + rake_args(on) +
                 ["--rudder", f"{rud:g}", "--heading", f"{head:g}", "--speed", f"{SAIL_SPEED}",
                  "--set", f"initial.heading={math.radians(SAIL_HEADING):.12g}"]
                 + SAIL_PROPULSION[prop][1](), "L")
        c.prop, c.rake = prop, on
        return c

    cases = run_sail_cases(runner, make)
    rows, traces = [], {}
    for c in cases:
        m = c.metrics
        r = _sail_row(c)
        r.update(first_overshoot=_num(m, "first_overshoot"),
                 second_overshoot=_num(m, "second_overshoot"),
                 downwind_overshoot=_num(m, "first_overshoot"),
                 upwind_overshoot=_num(m, "second_overshoot"),
                 paper_downwind_max=PAPER_DOWNWIND_OVERSHOOT,
                 initial_turning_time=_num(m, "initial_turning_time"),
                 time_to_check_yaw=_num(m, "time_to_check_yaw"), period=_num(m, "period"),
                 speed=_num(m, "speed"), speed_ratio=_num(m, "speed") / SAIL_SPEED,
                 speed_mean=NAN, roll_mean=NAN, roll_amplitude=NAN,
                 pitch_amplitude=NAN, note=c.reason)
        if c.ok:
            s = c.series()
            t = s["time"]
            te = _num(m, "execute_time")
            te = te if math.isfinite(te) else mv.APPROACH
            ie = int(np.searchsorted(t, te - 1e-9))
            sl = slice(ie, len(t))
            roll = np.degrees(s["attitude.roll"])
            r.update(speed_mean=mv.time_average(t[sl], s["speed"][sl]),
                     roll_mean=mv.time_average(t[sl], roll[sl]),
                     roll_amplitude=pp.half_range(roll[sl]),
                     pitch_amplitude=pp.half_range(np.degrees(s["attitude.pitch"][sl])),
                     note="")
            traces[(c.prop, c.rake)] = dict(t=t - t[ie], psi=mv.relative_heading_deg(
                s["attitude.yaw"], ie), rudder=np.degrees(s["rudder.angle"]),
                rake=np.degrees(s["foil.rake"]), roll=roll)
        rows.append(r)
    columns = ["propulsion", "rake_control", "status", "first_overshoot", "second_overshoot",
               "downwind_overshoot", "upwind_overshoot", "paper_downwind_max",
               "initial_turning_time", "time_to_check_yaw", "period", "speed", "speed_ratio",
               "speed_mean",
               "roll_mean", "roll_amplitude", "pitch_amplitude", "note"]
    specs = dict(first_overshoot=".2f", second_overshoot=".2f", downwind_overshoot=".2f",
                 upwind_overshoot=".2f", paper_downwind_max=".1f", initial_turning_time=".2f",
                 time_to_check_yaw=".2f", period=".2f", speed=".3f", speed_ratio=".3f",
                 speed_mean=".3f",
                 roll_mean=".2f", roll_amplitude=".2f", pitch_amplitude=".3f")
    notes = [f"zigzag {rud:g}/{head:g}, L-foils, T-foil pitch controller on, rake controller on "
             "(active rake control) or off (fixed rake, foil.rakeCommand 0); start and target "
             f"speed {SAIL_SPEED} m/s (20 kn); sail: TWS {SAIL_TWS} m/s (30 kn) at 10 m, "
             f"wind.direction = heading - {SAIL_TWA:g} deg (from, starboard tack), "
             "propulsion.mode 3, wing.controller on.",
             "The first execute is to port, away from the wind (bearing away): the first "
             "overshoot (past +10 deg) is the downwind one, the second (past -10 deg, towards "
             "the wind, luffing) the upwind one. Overshoots in deg, times in s, roll (> 0 heel "
             "to starboard) and pitch after the execute.",
             "propulsion speed-no-wind: the reference at prescribed surge speed in no wind "
             "(upwind/downwind then only name the sides); speed = speed at the execute, "
             "speed_ratio = speed / the 20 kn target."]
    write_table(outdir, "sailing", columns, rows,
                "sailing: zigzag 10/10 under the wing, 20 kn, TWS 30 kn, TWA 60 deg "
                "(paper Fig. 12):", specs, notes)
    plot_sailing(traces, outdir)
    return cases, rows


def plot_sailing(traces, outdir):
    plt = _plt()
    fig, axes = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    colors = {True: "tab:red", False: "tab:blue"}
    styles = {"sail": "-", "speed-no-wind": "--"}
    for (prop, on), tr in traces.items():
        lab = f"{RAKE[on]}, {prop}"
        axes[0].plot(tr["t"], tr["psi"], color=colors[on], ls=styles[prop], label=f"heading, {lab}")
        axes[0].plot(tr["t"], tr["rudder"], color=colors[on], ls=styles[prop], lw=0.8, alpha=0.6,
                     label=f"rudder, {lab}")
        axes[1].plot(tr["t"], tr["roll"], color=colors[on], ls=styles[prop], label=f"roll, {lab}")
        axes[1].plot(tr["t"], tr["rake"], color=colors[on], ls=styles[prop], lw=0.8, alpha=0.6,
                     label=f"rake, {lab}")
    for y in (-SAIL_ZIGZAG[1], SAIL_ZIGZAG[1]):
        axes[0].axhline(y, color="0.6", lw=0.8, ls=":")
    axes[0].set_ylabel("heading change, rudder (deg)")
    axes[0].set_title("zigzag 10/10 under the wing (Fig. 12): + to port = downwind", fontsize=10)
    axes[1].set_ylabel("roll, applied rake (deg)")
    axes[1].set_xlabel("time after the execute (s)")
    for ax in axes:
        ax.set_xlim(left=-5)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, handlelength=3)
        if not traces:
            ax.text(0.5, 0.5, "no case ran", transform=ax.transAxes, ha="center", color="0.4")
    fig.tight_layout()
    fig.savefig(pathlib.Path(outdir) / "sailing-timeseries.png", dpi=110)
    plt.close(fig)


SEAWAY_DOF = (  # name, angle output (None: the heading error), rate output
    ("roll", "attitude.roll", "rate.p"),
    ("pitch", "attitude.pitch", "rate.q"),
    ("yaw", None, "rate.r"),
)


def study_seaway(runner, outdir, quick):
    stop = SEAWAY_STOP[bool(quick)]

    def make(prop, on):
        c = Case(f"seaway-{prop}-{RAKE_KEY[on]}",
                 ["waves"] + rake_args(on) +
                 ["--speed", f"{SAIL_SPEED}", "--stop-time", f"{stop:g}",
                  "--settle", f"{SEAWAY_SETTLE:g}",
                  "--set", f"initial.heading={math.radians(SAIL_HEADING):.12g}"]
                 + SAIL_PROPULSION[prop][1](), "L")
        c.prop, c.rake = prop, on
        return c

    cases = run_sail_cases(runner, make)
    rows, planes = [], {}
    for c in cases:
        m = c.metrics
        r = _sail_row(c)
        for k in ("wave_length", "wave_height", "wave_direction_relative", "speed_mean"):
            r[k] = _num(m, k)
        for d in ("roll", "pitch", "yaw", "heave", "rake", "rudder"):
            r[f"{d}_mean"] = _num(m, f"{d}_mean")
            r[f"{d}_amplitude"] = _num(m, f"{d}_amplitude")
            r[f"{d}_rms"] = _num(m, f"{d}_rms")
        for d, _, _ in SEAWAY_DOF:
            r[f"{d}_rate_amplitude"] = NAN
            r[f"{d}_class"] = ""
        r["speed_ratio"] = r["speed_mean"] / SAIL_SPEED
        ya = r["yaw_amplitude"]
        r["course_kept"] = bool(ya < YAW_KEPT) if math.isfinite(ya) else None
        r["note"] = c.reason
        if c.ok:
            s = c.series()
            t = s["time"]
            w = t >= SEAWAY_SETTLE - 1e-9
            heading = math.radians(SAIL_HEADING)
            for d, out, rate in SEAWAY_DOF:
                if out is None:
                    x = np.degrees(mv.unwrap_finite(s["attitude.yaw"]) - heading)
                else:
                    x = np.degrees(s[out])
                xd = np.degrees(s[rate])
                planes[(c.prop, c.rake, d)] = (x[w], xd[w])
                r[f"{d}_rate_amplitude"] = pp.half_range(xd[w])
                if np.count_nonzero(w) >= 6:
                    r[f"{d}_class"] = pp.classify(t[w], x[w], xd[w])["classification"]
            r["note"] = ""
        rows.append(r)
    columns = (["propulsion", "rake_control", "status", "wave_length", "wave_height",
                "wave_direction_relative", "speed_mean", "speed_ratio", "course_kept"] +
               [f"{d}_{q}" for d in ("roll", "pitch", "yaw", "heave", "rake", "rudder")
                for q in ("mean", "amplitude", "rms")] +
               [f"{d}_{q}" for d, _, _ in SEAWAY_DOF for q in ("rate_amplitude", "class")] +
               ["note"])
    specs = {k: ".3f" for k in columns if k.endswith(("_mean", "_amplitude", "_rms"))}
    specs.update(wave_length=".2f", wave_height=".3f", wave_direction_relative=".0f")
    shown = ["propulsion", "rake_control", "status", "speed_ratio", "course_kept",
             "roll_amplitude",
             "pitch_amplitude", "yaw_amplitude", "heave_amplitude", "rake_amplitude",
             "pitch_rms", "roll_class", "pitch_class", "yaw_class", "note"]
    notes = [f"`foilcat waves`: regular Stokes waves lambda = 13.45 m (lambda/L = 1), H = 0.538 m "
             "(H/lambda = 0.04), travelling to 45 deg from the course (quartering: from the "
             "starboard quarter); L-foils, T-foil controller on, rake controller on or off; "
             f"{SAIL_SPEED} m/s (20 kn), heading autopilot; metrics over {SEAWAY_SETTLE:g} s to "
             f"{stop:g} s: amplitude = half (max - min), rms about the mean; angles in deg, "
             "heave (position.z) in m; yaw = psi - autopilot.heading.",
             "phase planes: roll vs rate.p, pitch vs rate.q, yaw vs rate.r (body rates, deg/s), "
             "classified by tools/phaseplane.py over the same window (seaway-phase.png).",
             "propulsion speed-no-wind: the reference at prescribed surge speed in no wind. "
             "course_kept: yaw_amplitude below 10 deg (the autopilot held the course); "
             "speed_ratio = speed_mean / the 20 kn target."]
    write_table(outdir, "seaway", columns, rows,
                "seaway: course keeping in quartering waves at 20 kn (paper Figs. 13-14):",
                specs, notes, shown)
    ratios = []
    for prop in SAIL_PROPULSION:
        on = next((r for r in rows if r["propulsion"] == prop and r["rake_control"]), None)
        off = next((r for r in rows if r["propulsion"] == prop and not r["rake_control"]), None)
        if on is None or off is None:
            continue
        q = dict(propulsion=prop, status=OK if on["status"] == off["status"] == OK else
                 (on["status"] if on["status"] != OK else off["status"]))
        for d in ("roll", "pitch", "yaw", "heave"):
            a, b = on[f"{d}_amplitude"], off[f"{d}_amplitude"]
            q[f"{d}_ratio"] = a / b if math.isfinite(a) and math.isfinite(b) and b > 0 else NAN
        ratios.append(q)
    write_table(outdir, "seaway-ratio",
                ["propulsion", "status", "pitch_ratio", "roll_ratio", "yaw_ratio", "heave_ratio"],
                ratios, "amplitude with active rake control / without (paper: pitch about 0.5, "
                "roll and yaw above 1):",
                dict(pitch_ratio=".3f", roll_ratio=".3f", yaw_ratio=".3f", heave_ratio=".3f"))
    plot_seaway(planes, rows, outdir)
    return cases, rows


def plot_seaway(planes, rows, outdir):
    plt = _plt()
    props = [p for p in SAIL_PROPULSION if any(r["propulsion"] == p for r in rows)] or ["sail"]
    fig, axes = plt.subplots(len(props), 3, figsize=(12, 3.8 * len(props)), squeeze=False)
    colors = {True: "tab:red", False: "tab:blue"}
    for i, prop in enumerate(props):
        for j, (d, _, rate) in enumerate(SEAWAY_DOF):
            ax = axes[i][j]
            drawn = False
            for on in (False, True):
                if (prop, on, d) in planes:
                    x, xd = planes[(prop, on, d)]
                    ax.plot(x, xd, color=colors[on], lw=0.8, label=RAKE[on])
                    drawn = True
            if not drawn:
                rr = [r for r in rows if r["propulsion"] == prop]
                ax.text(0.5, 0.5, ", ".join(sorted({r["status"] for r in rr})) or "not run",
                        transform=ax.transAxes, ha="center", va="center", color="0.4")
            else:
                ax.legend(fontsize=7)
            ax.set_xlabel(f"{d} (deg)" + (" = psi - psi_c" if d == "yaw" else ""), fontsize=8)
            ax.set_ylabel(f"{rate} (deg/s)", fontsize=8)
            ax.set_title(f"{d}, {prop}", fontsize=9)
            ax.grid(alpha=0.3)
    fig.suptitle("phase planes in quartering waves at 20 kn, after the settling time "
                 "(Figs. 13-14)", fontsize=10)
    fig.tight_layout()
    fig.savefig(pathlib.Path(outdir) / "seaway-phase.png", dpi=100)
    plt.close(fig)


# ---------------------------------------------------------------------------

def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("study", nargs="?", default="all", choices=("all",) + STUDIES)
    p.add_argument("--out", default=str(ROOT / "results" / "studies"), help="results folder")
    p.add_argument("--quick", action="store_true", help="reduced set (3 speeds)")
    p.add_argument("--master", default=os.environ.get("FOILCAT_MASTER")
                   or str(ROOT / "build" / "bin" / "foilcat"))
    p.add_argument("--fmu", default=os.environ.get("FOILCAT_FMU") or None)
    p.add_argument("--jobs", type=int, default=2, help="cases run at a time (default 2)")
    a = p.parse_args(argv)
    if not os.access(a.master, os.X_OK):
        print(f"studies: the C master {a.master} is missing (build it with tools/setup.sh)",
              file=sys.stderr)
        return 1
    outdir = pathlib.Path(a.out)
    outdir.mkdir(parents=True, exist_ok=True)
    runner = Runner(a.master, a.fmu, outdir, a.jobs)
    todo = STUDIES if a.study == "all" else (a.study,)
    funcs = dict(turning=study_turning, phase=study_phase, zigzag=study_zigzag,
                 trudder=study_trudder, sailing=study_sailing, seaway=study_seaway)
    cases = []
    for s in todo:
        say(f"studies: {s}{' (quick)' if a.quick else ''}")
        c, _ = funcs[s](runner, outdir, a.quick)
        cases += c
    refused = sorted({c.name for c in cases if c.status == REFUSED})
    if refused:
        say(f"studies: note: {len(refused)} case(s) skipped, refused by the FMU: "
            + " ".join(refused))
    bad = sorted({c.name for c in cases if c.config == "bare" and not c.ok})
    say(f"studies: results in {outdir}")
    if bad:
        print(f"studies: bare-hull cases not ok: {' '.join(bad)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

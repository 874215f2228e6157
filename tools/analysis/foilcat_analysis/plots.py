"""Every plot of the tools, in one style: matplotlib with the Agg backend
(files only), saved at DPI dots per inch, axes labelled "quantity [unit]",
the appendage configurations in fixed colours (CONFIG), the propulsion modes
as line styles (PROPULSION), and curves ordered by a parameter (the Froude
number) in a sequential colour map.

    .venv/bin/foilcat-analysis plot-timeseries RUN.csv [...] [--outdir DIR]
    .venv/bin/foilcat-analysis plot-maneuvers turning-circle|zigzag RUN.csv [...] \\
        [--json METRICS.json] [--rudder DEG] [--heading DEG] [--approach S] [--out PNG]

plot-timeseries: for each CSV (`foilcat --out`) DIR/NAME.png with heave (the
offset of G from its height floating at rest, position.z - position.zRest),
roll, pitch and speed against time. plot-maneuvers: one PNG per maneuver:
left the trajectory of G with the execute point and, for a turning circle,
the advance and tactical diameter (for a zigzag, the rudder reversals), right
heading change, rudder, roll, heave and speed against time; the annotated
values from --json, else NAME.json beside NAME.csv, else computed from the
CSV. plot_polar: the velocity polar of `foilcat polar --json` (docs/polars.md).
"""

import argparse
import math
import os
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files only
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import imo  # noqa: E402
from . import metrics as mv  # noqa: E402
from .files import load_metrics, read_csv, replaced  # noqa: E402

# ---------------------------------------------------------------------------
# the style

DPI = 110
SEQUENTIAL = "viridis"   # curves ordered by a parameter
CONFIG = {"bare": ("bare hull", "tab:blue"), "L": ("L-foils", "tab:red"),
          "V": ("V-foils", "tab:green")}
PROPULSION = {"speed": ("prescribed speed", "-"), "thrust": ("constant thrust", "--")}
RAKE = {True: ("active rake control", "tab:red"), False: ("fixed rake", "tab:blue")}
FN_LABEL = "Froude number Fn = U0 / sqrt(g L)"


def save(fig, path):
    """Writes the figure at the one resolution and closes it; returns path.
    Written under a temporary name and renamed (files.replaced): a failure
    leaves an older plot there as it was."""
    try:
        with replaced(path, "wb") as f:
            fig.savefig(f, format=os.path.splitext(str(path))[1][1:] or "png", dpi=DPI,
                        bbox_inches="tight")
    finally:
        plt.close(fig)
    return path


def sequential(n):
    """n colours of the sequential map, light to dark."""
    cmap = plt.get_cmap(SEQUENTIAL)
    return [cmap(0.9 - 0.8 * i / max(1, n - 1)) for i in range(n)]


def flat_limits(ax, y):
    """A (nearly) constant series is drawn as a flat line, not as its
    rounding noise stretched over the axis."""
    y = np.asarray(y, dtype=float)
    ax.ticklabel_format(axis="y", useOffset=False)
    fin = y[np.isfinite(y)]
    if fin.size and np.ptp(fin) < 1e-6 * max(1.0, abs(float(fin.mean()))):
        half = 0.05 * max(1.0, abs(float(fin.mean())))
        ax.set_ylim(float(fin.mean()) - half, float(fin.mean()) + half)


def note_missing(ax, missing):
    if missing:
        ax.text(0.02, 0.02, "not run (refused by the FMU): " + ", ".join(missing),
                transform=ax.transAxes, fontsize=8, color="0.4")


def _heave_offset(s):
    """position.z - position.zRest: G's heave from floating at rest (the
    series' first z when the FMU has no position.zRest)."""
    if "position.z" not in s:
        return None
    z = np.asarray(s["position.z"], dtype=float)
    rest = mv.series_constant(s, "position.zRest")
    return z - (rest if math.isfinite(rest) else z[0])


def _v(m, key):
    v = m.get(key) if m else None
    return float(v) if isinstance(v, (int, float)) and math.isfinite(v) else math.nan


def _num(v, spec=".1f", unit=" m"):
    return f"{v:{spec}}{unit}" if math.isfinite(v) else "n/a"


# ---------------------------------------------------------------------------
# time series of a run

TIMESERIES = [  # (series, label, factor from SI)
    ("heave", "heave z - z_rest [m]", 1.0),
    ("attitude.roll", "roll [deg]", 180.0 / math.pi),
    ("attitude.pitch", "pitch [deg]", 180.0 / math.pi),
    ("speed", "speed [m/s]", 1.0),
]


def plot_timeseries(path, outdir=None):
    """DIR/NAME.png of a CSV: heave offset, roll, pitch, speed against time."""
    s = read_csv(path)
    t = s["time"]
    name = os.path.splitext(os.path.basename(path))[0]
    fig, axes = plt.subplots(len(TIMESERIES), 1, sharex=True, figsize=(8, 9))
    for ax, (col, label, factor) in zip(axes, TIMESERIES):
        y = _heave_offset(s) if col == "heave" else s.get(col)
        if y is not None:
            y = np.asarray(y, dtype=float) * factor
            ax.plot(t, y, lw=1.2)
            flat_limits(ax, y)
        else:
            ax.text(0.5, 0.5, f"{col}: not in the CSV", transform=ax.transAxes, ha="center",
                    va="center")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(f"foilcat: {name}")
    out = os.path.join(outdir or os.path.dirname(os.path.abspath(path)), name + ".png")
    return save(fig, out)


# ---------------------------------------------------------------------------
# one maneuver

def _series_panels(axes, s, t, psi_r, t_e):
    rud = s.get("rudder.angle")
    panels = [
        (psi_r, "heading change psi_r [deg]"),
        (None if rud is None else np.asarray(rud) * mv.RAD2DEG, "rudder angle [deg]"),
        (None if "attitude.roll" not in s else np.asarray(s["attitude.roll"]) * mv.RAD2DEG,
         "roll [deg]"),
        (_heave_offset(s), "heave z - z_rest [m]"),
        (s.get("speed"), "speed [m/s]"),
    ]
    for ax, (y, label) in zip(axes, panels):
        if y is None:
            ax.text(0.5, 0.5, "not in the series", transform=ax.transAxes, ha="center", va="center")
        else:
            y = np.asarray(y, dtype=float)
            ax.plot(t, y, lw=1.1)
            flat_limits(ax, y)
        if math.isfinite(t_e):
            ax.axvline(t_e, color="0.5", lw=0.8, ls=":")
        ax.set_ylabel(label, fontsize=8)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time [s]")


def plot_maneuver(series, out, kind, metrics=None, title=None, execute_time=None, rudder_deg=None,
                  heading_deg=None):
    """One PNG of a maneuver run. `series`: {"time": ..., output: ...};
    `kind`: "turning-circle" or "zigzag"; `metrics`: the run's metrics (for
    the annotations and the execute time); returns `out`."""
    m = metrics or {}
    if execute_time is None:
        execute_time = _v(m, "execute_time")
        if not math.isfinite(execute_time):
            execute_time = mv.APPROACH
    t = np.asarray(series["time"], dtype=float)
    x = np.asarray(series.get("position.x", np.full(t.shape, np.nan)), dtype=float)
    y = np.asarray(series.get("position.y", np.full(t.shape, np.nan)), dtype=float)
    fig = plt.figure(figsize=(14, 8.5))
    gs = fig.add_gridspec(5, 2, width_ratios=(1.15, 1.0), hspace=0.12, wspace=0.22)
    axt = fig.add_subplot(gs[:, 0])
    axes = [fig.add_subplot(gs[i, 1]) for i in range(5)]
    for ax in axes[:-1]:
        ax.sharex(axes[-1])
        ax.tick_params(labelbottom=False)
    axt.plot(x, y, lw=1.3, label="G")
    ie = mv.execute_index(t, execute_time)
    psi_r = np.full(t.shape, np.nan)
    t_e = math.nan
    if ie is not None:
        t_e = float(t[ie])
        axt.plot([x[ie]], [y[ie]], "o", color="k", ms=6, label=f"execute (t = {t_e:g} s)")
    if kind == "turning-circle" and ie is not None:
        g = mv.turning_circle_geometry(series, execute_time)
        psi_r = g["psi_r"]
        x0, y0, psi0 = float(x[ie]), float(y[ie]), g["psi0"]
        ex, ey = math.cos(psi0), math.sin(psi0)      # original course
        nx, ny = -ey, ex                              # to port
        length = _v(m, "length") if "length" in m else mv.series_constant(series, "yacht.length")
        adv = _v(m, "advance") if "advance" in m else g["c90"].at(g["a"])
        td = _v(m, "tactical_diameter") if "tactical_diameter" in m else abs(g["c180"].at(g["c"]))
        # the original course line
        span = max(1.0, float(np.nanmax(np.abs(g["a"][ie:]))) if np.any(np.isfinite(g["a"][ie:])) else 1.0)
        axt.plot([x0 - 0.3 * span * ex, x0 + 1.2 * span * ex],
                 [y0 - 0.3 * span * ey, y0 + 1.2 * span * ey], color="0.6", lw=0.8, ls="--",
                 label="original course")
        if g["c90"].found:
            p90 = (g["c90"].at(x), g["c90"].at(y))
            a90, c90 = g["c90"].at(g["a"]), g["c90"].at(g["c"])
            foot = (x0 + a90 * ex, y0 + a90 * ey)
            axt.plot(*p90, "s", color="tab:red", ms=6, label="|psi_r| = 90 deg")
            axt.annotate("", xy=foot, xytext=(x0, y0),
                         arrowprops=dict(arrowstyle="<->", color="tab:red", lw=1.2))
            axt.plot([foot[0], p90[0]], [foot[1], p90[1]], color="tab:red", lw=0.8, ls=":")
            axt.annotate(f"advance {_num(adv)} ({_num(adv / length, '.2f', ' L')})",
                         xy=(0.5 * (x0 + foot[0]), 0.5 * (y0 + foot[1])), color="tab:red",
                         xytext=(8, -14 if c90 >= 0 else 8), textcoords="offset points",
                         fontsize=9)
        if g["c180"].found:
            p180 = (g["c180"].at(x), g["c180"].at(y))
            a180, c180 = g["c180"].at(g["a"]), g["c180"].at(g["c"])
            base = (x0 + a180 * ex, y0 + a180 * ey)
            axt.plot(*p180, "D", color="tab:green", ms=6, label="|psi_r| = 180 deg")
            axt.annotate("", xy=p180, xytext=base,
                         arrowprops=dict(arrowstyle="<->", color="tab:green", lw=1.2))
            axt.annotate(f"tactical diameter {_num(td)} ({_num(td / length, '.2f', ' L')})",
                         xy=(0.5 * (base[0] + p180[0]), 0.5 * (base[1] + p180[1])),
                         color="tab:green", xytext=(8, 0), textcoords="offset points",
                         fontsize=9)
            _ = (nx, ny, c180)
        sd = _v(m, "steady_diameter")
        txt = (f"advance {_num(adv)}, tactical diameter {_num(td)}, steady diameter {_num(sd)}\n"
               f"speed loss {_num(_v(m, 'speed_loss'), '.3f', '')}, "
               f"mean roll {_num(_v(m, 'roll_mean'), '.2f', ' deg')}")
        if not g["c90"].found:
            txt += "\n(the boat did not turn 90 deg: no advance, no tactical diameter)"
        axt.text(0.02, 0.02, txt, transform=axt.transAxes, fontsize=8.5, va="bottom",
                 bbox=dict(boxstyle="round", fc="white", alpha=0.8))
    elif kind == "zigzag" and ie is not None:
        rud = rudder_deg if rudder_deg is not None else _v(m, "rudder_deg")
        hd = heading_deg if heading_deg is not None else _v(m, "heading_deg")
        rud = 20.0 if not math.isfinite(rud) else rud
        hd = 20.0 if not math.isfinite(hd) else hd
        z = mv.zigzag_analysis(series, execute_time, rud, hd)
        psi_r = z["psi_r"]
        for j, r in enumerate(z["reversals"]):
            axt.plot([x[r["k"]]], [y[r["k"]]], "v", color="tab:orange", ms=6,
                     label="rudder reversals" if j == 0 else None)
            axes[0].axvline(r["time"], color="tab:orange", lw=0.7, ls="--")
        for j, (te, pe) in enumerate(z["extrema"]):
            if math.isfinite(pe):
                axes[0].plot([te], [pe], "o", color="tab:red", ms=4,
                             label="heading extrema" if j == 0 else None)
        for lev in (hd, -hd):
            axes[0].axhline(lev, color="0.5", lw=0.7, ls=":")
        txt = (f"zigzag {rud:g}/{hd:g}: first overshoot {_num(_v(m, 'first_overshoot'), '.2f', ' deg')}, "
               f"second {_num(_v(m, 'second_overshoot'), '.2f', ' deg')}\n"
               f"initial turning time {_num(_v(m, 'initial_turning_time'), '.2f', ' s')}, "
               f"period {_num(_v(m, 'period'), '.2f', ' s')}")
        if not z["reversals"]:
            txt += "\n(psi_r never reached the checking heading: no reversal)"
        axt.text(0.02, 0.02, txt, transform=axt.transAxes, fontsize=8.5, va="bottom",
                 bbox=dict(boxstyle="round", fc="white", alpha=0.8))
    if ie is not None:
        # frame the maneuver: everything after the execute, a stretch of the approach
        px, py = x[ie:], y[ie:]
        ok = np.isfinite(px) & np.isfinite(py)
        if ok.sum() > 1:
            x0b, x1b, y0b, y1b = px[ok].min(), px[ok].max(), py[ok].min(), py[ok].max()
            hx = 0.75 * max(x1b - x0b, y1b - y0b, 1.0)
            hy = max(0.75 * (y1b - y0b), 0.4 * hx)
            hx = max(hx, 0.75 * (x1b - x0b))
            xm, ym = 0.5 * (x0b + x1b), 0.5 * (y0b + y1b)
            axt.set_xlim(xm - hx, xm + hx)
            axt.set_ylim(ym - hy, ym + hy)
    axt.set_aspect("equal", adjustable="box")
    axt.set_xlabel("x_E [m]")
    axt.set_ylabel("y_E [m] (to port)")
    axt.grid(True, alpha=0.3)
    axt.legend(loc="upper left", fontsize=8)
    _series_panels(axes, series, t, psi_r, t_e)
    if axes[0].get_legend_handles_labels()[0]:
        axes[0].legend(loc="best", fontsize=7)
    fig.suptitle(title or f"foilcat {kind}")
    save(fig, out)
    return out


def plot_csv(kind, path, json_path=None, out=None, rudder=None, heading=None, approach=None,
             title=None):
    """Plot one CSV; the metrics from json_path, or from the JSON beside the
    CSV (same name), or computed from the CSV. Returns the PNG path."""
    s = read_csv(path)
    stem = os.path.splitext(path)[0]
    if json_path is None and os.path.isfile(stem + ".json"):
        json_path = stem + ".json"
    m = load_metrics(json_path) if json_path else {}
    execute_time = approach
    if execute_time is None:
        execute_time = _v(m, "execute_time")
        if not math.isfinite(execute_time):
            execute_time = mv.APPROACH
    if not m:
        if kind == "turning-circle":
            m = mv.turning_circle_metrics(s, execute_time, 35.0 if rudder is None else rudder)
        else:
            m = mv.zigzag_metrics(s, execute_time, 20.0 if rudder is None else rudder,
                                  20.0 if heading is None else heading)
    rud = rudder if rudder is not None else _v(m, "rudder_deg")
    hd = heading if heading is not None else _v(m, "heading_deg")
    out = out or stem + ".png"
    title = title or f"foilcat {kind}: {os.path.basename(stem)}"
    return plot_maneuver(s, out, kind, m, title, execute_time,
                rud if math.isfinite(rud) else None, hd if math.isfinite(hd) else None)




# ---------------------------------------------------------------------------
# the turning circles of a sweep, overlaid


def turning_overlay(runs, out):
    """The trajectories of turning circles [(label, series, metrics)] in one
    plot, along- and cross-course distance from the execute in boat lengths,
    coloured by Froude number in the sequential map; the IMO markers of the
    35 deg turn as lines. Returns out, or None when nothing was drawn."""
    drawn = []
    for label, s, m in runs:
        te = _v(m, "execute_time")
        g = mv.turning_circle_geometry(s, te if math.isfinite(te) else mv.APPROACH)
        length = _v(m, "length") if m and "length" in m else mv.series_constant(s, "yacht.length")
        if g["ie"] is None or not length > 0:
            continue
        drawn.append((_v(m, "froude_number"), label, g["a"][g["ie"]:] / length,
                      g["c"][g["ie"]:] / length))
    if not drawn:
        return None
    drawn.sort(key=lambda d: (not math.isfinite(d[0]), d[0]))
    fig, ax = plt.subplots(figsize=(7.5, 6.5))
    for colour, (fn, label, a, c) in zip(sequential(len(drawn)), drawn):
        ax.plot(c, a, lw=1.2, color=colour, label=label)
    ax.plot([0], [0], "ko", ms=5, label="execute")
    lim = imo.limits("turning-circle", 35.0)
    if "imo_advance_max_L" in lim:
        ax.axhline(lim["imo_advance_max_L"], color="0.4", lw=0.8, ls="--",
                   label=f"IMO advance {lim['imo_advance_max_L']:g} L")
    if "imo_tactical_diameter_max_L" in lim:
        ax.axvline(lim["imo_tactical_diameter_max_L"], color="0.4", lw=0.8, ls=":",
                   label=f"IMO tactical diameter {lim['imo_tactical_diameter_max_L']:g} L")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("cross-course distance from the execute / L [-] (to port)")
    ax.set_ylabel("along-course distance from the execute / L [-]")
    ax.set_title("turning circles across speeds (trajectories of G)")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7, loc="lower right")
    return save(fig, out)


# ---------------------------------------------------------------------------
# the foil studies (foilcat_analysis.studies): sweeps against Fn, time series,
# phase planes


def _series_by_config(rows, key, x="Fn"):
    """{(config, propulsion): [(x, value)]} of the rows that ran."""
    out = {}
    for prop in PROPULSION:
        for cfg in CONFIG:
            out[(cfg, prop)] = [(r[x], r[key]) for r in rows if r["config"] == cfg
                                and r.get("propulsion", prop) == prop and r["status"] == "ok"
                                and r[key] is not None and math.isfinite(r[key])]
    return out


def _label(cfg, prop):
    return f"{CONFIG[cfg][0]}, {PROPULSION[prop][0]}"


def _refused(rows):
    return [CONFIG[cfg][0] for cfg in CONFIG
            if not any(r["config"] == cfg and r["status"] == "ok" for r in rows)
            and any(r["config"] == cfg and r["status"] == "refused" for r in rows)]


def _sweep(ax, rows, key):
    for (cfg, prop), pts in _series_by_config(rows, key).items():
        if pts:
            x, v = zip(*pts)
            ax.plot(x, v, marker="o", ls=PROPULSION[prop][1], color=CONFIG[cfg][1], ms=4,
                    label=_label(cfg, prop))
    ax.set_xlabel(FN_LABEL)
    ax.grid(alpha=0.3)


def plot_turning(rows, outdir, draft, roll_limit):
    """turning-diameters.png (advance and tactical diameter / L), turning-
    elevation.png (the hull's elevation against the foiling boundary, the
    draft T) and turning-roll.png (mean roll), all against Fn."""
    outdir = pathlib.Path(outdir)
    missing = _refused(rows)
    lim = imo.limits("turning-circle", 35.0)
    fig, axes = plt.subplots(1, 2, figsize=(12, 5), sharex=True)
    for ax, key, title in ((axes[0], "advance_L", "advance"),
                           (axes[1], "tactical_diameter_L", "tactical diameter")):
        _sweep(ax, rows, key)
        imo_key = f"imo_{key[:-2]}_max_L"
        if imo_key in lim:
            ax.axhline(lim[imo_key], color="0.5", ls="--", lw=1,
                       label=f"IMO marker {lim[imo_key]:g} L")
        ax.set_ylabel(f"{title} / L [-]")
        ax.set_title(f"{title}, 35 deg rudder (Fig. 6)")
        ax.legend(fontsize=7, handlelength=3)
        note_missing(ax, missing)
    save(fig, outdir / "turning-diameters.png")
    for key, fname, ylabel, title, lines in (
            ("elevation", "turning-elevation.png", "elevation of the hull in the steady turn [m]",
             "hull elevation in the steady turn (Fig. 7)",
             [(draft, f"foiling boundary T = {draft:g} m")]),
            ("roll_mean", "turning-roll.png", "mean roll in the steady turn [deg]",
             "mean roll (Fig. 8; > 0 heel to starboard, outwards)",
             [(roll_limit, f"{roll_limit:g} deg"), (-roll_limit, None)])):
        fig, ax = plt.subplots(figsize=(7.5, 5))
        _sweep(ax, rows, key)
        for y, lab in lines:
            if math.isfinite(y):
                ax.axhline(y, color="k", ls="--", lw=1, label=lab)
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.legend(fontsize=8)
        note_missing(ax, missing)
        save(fig, outdir / fname)


def plot_phase(planes, rows, fns, outdir, prop):
    """phase-roll-PROP.png: roll against roll rate after the execute, one
    panel per configuration and Froude number (grey: all, colour: the steady
    turn, dot: the end), with the classification."""
    fig, axes = plt.subplots(len(CONFIG), len(fns), figsize=(3.2 * len(fns), 3.0 * len(CONFIG)),
                             squeeze=False)
    for i, cfg in enumerate(CONFIG):
        for j, fn in enumerate(fns):
            ax = axes[i][j]
            ax.set_title(f"{CONFIG[cfg][0]}, Fn {fn:g}", fontsize=9)
            if (cfg, prop, fn) in planes:
                roll, p, win, i0, cls = planes[(cfg, prop, fn)]
                ax.plot(roll, p, color="0.7", lw=0.8, label="after the execute")
                if win is not None:
                    a, b = win.start - i0, win.stop - i0
                    ax.plot(roll[a:b], p[a:b], color=CONFIG[cfg][1], lw=1.0, label="steady turn")
                    ax.plot(roll[-1], p[-1], "ko", ms=3)
                ax.text(0.03, 0.92, cls or "n/a", transform=ax.transAxes, fontsize=8,
                        bbox=dict(fc="w", ec="0.8"))
            else:
                rr = next((x for x in rows if x["config"] == cfg and x["propulsion"] == prop
                           and x["Fn"] == fn), None)
                txt = "not run" if rr is None else (
                    f"{rr['status']}\n{rr['classification']}" if rr["status"] == "failed"
                    else "refused by the FMU")
                ax.text(0.5, 0.5, txt, transform=ax.transAxes, ha="center", va="center",
                        fontsize=8, color="0.4", wrap=True)
            ax.set_xlabel("roll [deg]", fontsize=8)
            ax.set_ylabel("roll rate p [deg/s]", fontsize=8)
            ax.tick_params(labelsize=7)
            ax.grid(alpha=0.3)
    fig.suptitle(f"roll phase planes after the execute, {PROPULSION[prop][0]} "
                 "(grey: all, colour: the steady turn, dot: the end; Table 3)", fontsize=10)
    fig.tight_layout()
    save(fig, pathlib.Path(outdir) / f"phase-roll-{prop}.png")


def plot_zigzag(traces, rows, outdir, heading_deg, title):
    """zigzag-timeseries.png (heading change and rudder, per propulsion) and
    zigzag-heave-phase.png (heave offset against the earth heave rate)."""
    outdir = pathlib.Path(outdir)
    refused = sorted({CONFIG[r["config"]][0] for r in rows if r["status"] == "refused"})
    fig, axes = plt.subplots(len(PROPULSION), 1, figsize=(9, 7), sharex=True, squeeze=False)
    for ax, prop in zip(axes[:, 0], PROPULSION):
        for (cfg, pr), tr in traces.items():
            if pr != prop:
                continue
            t = tr["t"] - tr["t"][tr["ie"]]
            ax.plot(t, tr["psi"], color=CONFIG[cfg][1], label=f"heading change, {CONFIG[cfg][0]}")
            ax.plot(t, tr["rudder"], color=CONFIG[cfg][1], ls="--", lw=1,
                    label=f"rudder, {CONFIG[cfg][0]}")
        for y in (-heading_deg, heading_deg):
            ax.axhline(y, color="0.6", lw=0.8, ls=":")
        ax.set_xlim(left=-5)
        ax.set_ylabel("heading change, rudder [deg]")
        ax.set_title(f"{title}, {PROPULSION[prop][0]} (Fig. 10)", fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, handlelength=3)
        note_missing(ax, refused)
    axes[-1, 0].set_xlabel("time after the execute [s]")
    save(fig, outdir / "zigzag-timeseries.png")
    fig, ax = plt.subplots(figsize=(6.5, 5))
    for (cfg, prop), tr in traces.items():
        ie = tr["ie"]
        ax.plot(tr["zr"][ie:], tr["dz"][ie:], color=CONFIG[cfg][1], ls=PROPULSION[prop][1],
                lw=0.9, label=_label(cfg, prop))
        ax.plot(tr["zr"][-1], tr["dz"][-1], "o", color=CONFIG[cfg][1], ms=4)
    ax.set_xlabel("heave from the execute z - z(t_e) [m]")
    ax.set_ylabel("earth heave rate dz/dt [m/s]")
    ax.set_title(f"heave phase plane, {title} (Fig. 11)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    note_missing(ax, refused)
    save(fig, outdir / "zigzag-heave-phase.png")


def plot_trudder(rows, fits, angles, outdir):
    """trudder-pitch.png: the induced pitch against the tow speed per T-foil
    angle, points and the quadratic fit."""
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    colours = dict(zip(angles, sequential(len(angles))))
    any_ok = False
    for f in fits:
        a = f["tfoil_deg"]
        pts = [(r["U"], r["pitch_mean"]) for r in rows
               if r["tfoil_deg"] == a and math.isfinite(r["pitch_mean"])]
        if not pts:
            continue
        any_ok = True
        u, p = zip(*pts)
        ax.plot(u, p, "o", color=colours[a], label=f"T-foil {a:g} deg")
        if math.isfinite(f["c2"]):
            uu = np.linspace(min(u), max(u), 50)
            ax.plot(uu, np.polyval([f["c2"], f["c1"], f["c0"]], uu), "-", color=colours[a], lw=1)
    if not any_ok:
        ax.text(0.5, 0.5, "not run: L-foils refused by the FMU", transform=ax.transAxes,
                ha="center", color="0.4")
    ax.set_xlabel("tow speed U [m/s]")
    ax.set_ylabel("induced pitch [deg] (> 0 bow down)")
    ax.set_title("T-rudder tow test (Fig. 16): points and c0 + c1 U + c2 U^2")
    ax.grid(alpha=0.3)
    if any_ok:
        ax.legend(fontsize=8)
    save(fig, pathlib.Path(outdir) / "trudder-pitch.png")


def plot_sailing(traces, outdir, heading_deg, styles):
    """sailing-timeseries.png: heading change, rudder, roll and rake of the
    zigzag under the wing; `styles` {propulsion: line style}."""
    fig, axes = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    for (prop, on), tr in traces.items():
        lab = f"{RAKE[on][0]}, {prop}"
        c, ls = RAKE[on][1], styles[prop]
        axes[0].plot(tr["t"], tr["psi"], color=c, ls=ls, label=f"heading, {lab}")
        axes[0].plot(tr["t"], tr["rudder"], color=c, ls=ls, lw=0.8, alpha=0.6, label=f"rudder, {lab}")
        axes[1].plot(tr["t"], tr["roll"], color=c, ls=ls, label=f"roll, {lab}")
        axes[1].plot(tr["t"], tr["rake"], color=c, ls=ls, lw=0.8, alpha=0.6, label=f"rake, {lab}")
    for y in (-heading_deg, heading_deg):
        axes[0].axhline(y, color="0.6", lw=0.8, ls=":")
    axes[0].set_ylabel("heading change, rudder [deg]")
    axes[0].set_title(f"zigzag {heading_deg:g}/{heading_deg:g} under the wing (Fig. 12): + to port "
                      "= downwind", fontsize=10)
    axes[1].set_ylabel("roll, applied rake [deg]")
    axes[1].set_xlabel("time after the execute [s]")
    for ax in axes:
        ax.set_xlim(left=-5)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, handlelength=3)
        if not traces:
            ax.text(0.5, 0.5, "no case ran", transform=ax.transAxes, ha="center", color="0.4")
    save(fig, pathlib.Path(outdir) / "sailing-timeseries.png")


def plot_seaway(planes, rows, dofs, props, outdir):
    """seaway-phase.png: roll, pitch and yaw against their body rates in the
    waves, with and without active rake control; `dofs` [(name, output,
    rate)], `props` the propulsion keys."""
    props = [p for p in props if any(r["propulsion"] == p for r in rows)] or list(props)[:1]
    fig, axes = plt.subplots(len(props), len(dofs), figsize=(12, 3.8 * len(props)), squeeze=False)
    for i, prop in enumerate(props):
        for j, (d, _, rate) in enumerate(dofs):
            ax = axes[i][j]
            drawn = False
            for on in (False, True):
                if (prop, on, d) in planes:
                    x, xd = planes[(prop, on, d)]
                    ax.plot(x, xd, color=RAKE[on][1], lw=0.8, label=RAKE[on][0])
                    drawn = True
            if not drawn:
                rr = [r for r in rows if r["propulsion"] == prop]
                ax.text(0.5, 0.5, ", ".join(sorted({r["status"] for r in rr})) or "not run",
                        transform=ax.transAxes, ha="center", va="center", color="0.4")
            else:
                ax.legend(fontsize=7)
            ax.set_xlabel(f"{d} [deg]" + (" (psi - psi_c)" if d == "yaw" else ""), fontsize=8)
            ax.set_ylabel(f"{rate} [deg/s]", fontsize=8)
            ax.set_title(f"{d}, {prop}", fontsize=9)
            ax.grid(alpha=0.3)
    fig.suptitle("phase planes in quartering waves at 20 kn, after the settling time "
                 "(Figs. 13-14)", fontsize=10)
    fig.tight_layout()
    save(fig, pathlib.Path(outdir) / "seaway-phase.png")


def best_vmg(points):
    """{"upwind": point, "downwind": point} of the converged points with the
    largest VMG towards (TWA < 90 deg) and away from (TWA > 90 deg) the
    wind, the keys left out where there is none."""
    ok = [p for p in points if p.get("converged") and p.get("vmg") is not None
          and math.isfinite(float(p["vmg"]))]
    out = {}
    up = [p for p in ok if float(p["twa"]) < 90.0]
    down = [p for p in ok if float(p["twa"]) > 90.0]
    if up:
        out["upwind"] = max(up, key=lambda p: float(p["vmg"]))
    if down:
        out["downwind"] = min(down, key=lambda p: float(p["vmg"]))
    return out


def plot_polar(points, out, title=None):
    """The velocity polar (`foilcat polar --json` points): boat speed
    against the true wind angle in polar axes (0 deg up: the wind from the
    top), one curve per true wind speed in the sequential colour map,
    foiling points filled, points that did not converge as crosses, the best
    upwind and downwind VMG of each TWS ringed. Returns out."""
    by_tws = {}
    for p in points:
        by_tws.setdefault(float(p["tws"]), []).append(p)
    fig = plt.figure(figsize=(6.5, 6.5))
    ax = fig.add_subplot(projection="polar")
    ax.set_theta_zero_location("N")
    ax.set_theta_direction(-1)   # TWA clockwise from the wind, starboard tack drawn to the right
    ax.set_thetamin(0)
    ax.set_thetamax(180)
    # one TWS: a dark colour of the map, not its lightest
    colours = sequential(len(by_tws)) if len(by_tws) > 1 else [plt.get_cmap(SEQUENTIAL)(0.3)]
    for c, (tws, pts) in zip(colours, sorted(by_tws.items())):
        pts = sorted(pts, key=lambda p: float(p["twa"]))
        ok = [p for p in pts if p.get("converged") and p.get("speed") is not None]
        th = [math.radians(float(p["twa"])) for p in ok]
        sp = [float(p["speed"]) for p in ok]
        ax.plot(th, sp, color=c, lw=1.5, label=f"TWS {tws:g} m/s ({tws / 0.514444:.0f} kn)")
        for p, t_, v in zip(ok, th, sp):
            ax.plot([t_], [v], "o", ms=7, color=c, mfc=c if p.get("foiling") else "white")
        for p in pts:
            if not p.get("converged") and p.get("speed") is not None \
                    and math.isfinite(float(p["speed"])):
                ax.plot([math.radians(float(p["twa"]))], [float(p["speed"])], "x", ms=8, color=c)
        for which, p in best_vmg(pts).items():
            ax.plot([math.radians(float(p["twa"]))], [float(p["speed"])], "o", ms=15, mfc="none",
                    mec="k", mew=1.2)
            ax.annotate(f"best {which} VMG {abs(float(p['vmg'])):.2f} m/s",
                        (math.radians(float(p["twa"])), float(p["speed"])),
                        textcoords="offset points", xytext=(10, -12 if which == "upwind" else 8),
                        fontsize=7)
    ax.plot([], [], "o", color="0.3", label="foiling (S/S0 < 0.05)")
    ax.plot([], [], "o", color="0.3", mfc="white", label="hull in the water")
    ax.plot([], [], "x", color="0.3", label="not converged")
    ax.plot([], [], "o", ms=12, mfc="none", mec="k", label="best VMG up/downwind")
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.07), ncol=2)
    ax.grid(alpha=0.4)
    if not points:
        ax.text(0.5, 0.5, "no point", transform=ax.transAxes, ha="center", color="0.4")
    ax.set_title(f"{title or 'velocity polar'}\nboat speed [m/s] against the true wind angle "
                 "[deg]", fontsize=10)
    return save(fig, pathlib.Path(out))


# ---------------------------------------------------------------------------
# command line


def main_timeseries(argv=None):
    ap = argparse.ArgumentParser(prog="foilcat-analysis plot-timeseries",
                                 description="heave offset, roll, pitch and speed of foilcat CSVs")
    ap.add_argument("csv", nargs="+", help="time series written by foilcat --out")
    ap.add_argument("--outdir", help="folder for the PNG files (default: beside each CSV)")
    args = ap.parse_args(argv)
    if args.outdir:
        os.makedirs(args.outdir, exist_ok=True)
    failed = 0
    for path in args.csv:
        try:
            print(f"plot: {plot_timeseries(path, args.outdir)}")
        except (OSError, ValueError) as e:
            print(f"plot: {path}: {e}", file=sys.stderr)
            failed += 1
    return 1 if failed else 0


def main_maneuvers(argv=None):
    ap = argparse.ArgumentParser(prog="foilcat-analysis plot-maneuvers", description="one PNG per maneuver CSV")
    ap.add_argument("kind", choices=("turning-circle", "zigzag"))
    ap.add_argument("csv", nargs="+", help="time series (foilcat --out, foilcat-analysis turning-circle --out)")
    ap.add_argument("--json", help="metrics of the run (foilcat --json, foilcat-analysis --json); "
                    "default: NAME.json beside NAME.csv if there is one")
    ap.add_argument("--rudder", type=float)
    ap.add_argument("--heading", type=float)
    ap.add_argument("--approach", type=float, help="execute time (default: the JSON's, or 20 s)")
    ap.add_argument("--title")
    ap.add_argument("--out", help="PNG (default: the CSV's name with .png; one CSV only)")
    a = ap.parse_args(argv)
    if len(a.csv) > 1 and (a.out or a.json):
        ap.error("--out and --json take one CSV")
    failed = 0
    for path in a.csv:
        try:
            out = plot_csv(a.kind, path, a.json, a.out, a.rudder, a.heading, a.approach, a.title)
            print(f"plot: {out}")
        except (OSError, ValueError, KeyError) as e:
            print(f"plot: {path}: {e}", file=sys.stderr)
            failed += 1
    return 1 if failed else 0



def main_polar(argv=None):
    import json

    ap = argparse.ArgumentParser(prog="foilcat-analysis plot-polar",
                                 description="the velocity polar of `foilcat polar --json`")
    ap.add_argument("json", help="the points, as `foilcat polar --json` prints them")
    ap.add_argument("--out", help="the PNG (default: beside the JSON, NAME.png)")
    a = ap.parse_args(argv)
    try:
        with open(a.json) as f:
            points = json.load(f)["points"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        print(f"plot-polar: {a.json}: not the output of foilcat polar --json ({e})",
              file=sys.stderr)
        return 2
    out = a.out or str(pathlib.Path(a.json).with_suffix(".png"))
    plot_polar(points, out)
    for which, p in best_vmg(points).items():
        print(f"plot-polar: best {which} VMG {abs(float(p['vmg'])):.3f} m/s at TWA "
              f"{float(p['twa']):g} deg, TWS {float(p['tws']):g} m/s")
    print(f"plot-polar: {out}")
    return 0

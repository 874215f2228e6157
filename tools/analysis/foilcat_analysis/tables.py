"""Tables of the tools: the one number format (fmt), the names of the
metrics in words with their units and rounding (what the report's headers
say), bordered text tables, the studies' tables as CSV and text, and the
maneuvers' metrics table with the IMO markers."""

import csv
import json
import math
import pathlib
import sys

import numpy as np

from . import imo

NAN = float("nan")

# metric: (words, unit, decimals). The unit is what the master prints (its
# JSON); "L" for lengths in boat lengths, "" for a ratio. The decimals are
# what the value means at the model's accuracy (a tenth of a degree of
# overshoot, a centimetre of advance, three digits of a ratio).
METRICS = {
    "length": ("reference length L", "m", 2),
    "froude_number": ("Froude number", "", 3),
    "rudder_deg": ("rudder", "deg", 1),
    "heading_deg": ("checking heading", "deg", 1),
    "speed": ("approach speed U0", "m/s", 2),
    "approach_speed": ("set speed", "m/s", 2),
    "execute_time": ("execute time", "s", 2),
    "advance": ("advance", "m", 2),
    "advance_L": ("advance / L", "L", 2),
    "transfer": ("transfer", "m", 2),
    "transfer_L": ("transfer / L", "L", 2),
    "tactical_diameter": ("tactical diameter", "m", 2),
    "tactical_diameter_L": ("tactical diameter / L", "L", 2),
    "steady_diameter": ("steady turning diameter", "m", 2),
    "steady_diameter_L": ("steady turning diameter / L", "L", 2),
    "speed_loss": ("speed loss in the steady turn", "", 3),
    "roll_mean": ("mean roll", "deg", 2),
    "roll_amplitude": ("roll half range", "deg", 2),
    "heave_mean": ("mean heave", "m", 3),
    "heave_amplitude": ("heave half range", "m", 3),
    "pitch_mean": ("mean pitch", "deg", 2),
    "pitch_amplitude": ("pitch half range", "deg", 2),
    "initial_turning_time": ("initial turning time", "s", 2),
    "initial_turning_distance": ("initial turning distance", "m", 2),
    "initial_turning_distance_L": ("initial turning distance / L", "L", 2),
    "heading_change": ("largest heading change", "deg", 0),
    "first_overshoot": ("first overshoot", "deg", 2),
    "second_overshoot": ("second overshoot", "deg", 2),
    "time_to_check_yaw": ("time to check yaw", "s", 2),
    "period": ("period", "s", 2),
    "speed_mean": ("mean speed", "m/s", 3),
    "x_final": ("distance run x", "m", 2),
    "y_final": ("lateral offset y", "m", 3),
    "thrust_mean": ("mean thrust", "N", 1),
    "natural_frequency": ("damped natural frequency", "rad/s", 3),
    "damping_ratio": ("damping ratio", "", 3),
    "amplitude": ("initial amplitude (m in heave, deg in roll and pitch)", "", 3),
    "wall_time": ("wall time", "s", 3),
    "real_time_factor": ("faster than real time", "", 0),
    "imo_advance_max_L": ("IMO advance limit", "L", 1),
    "imo_tactical_diameter_max_L": ("IMO tactical diameter limit", "L", 1),
    "imo_initial_turning_distance_max_L": ("IMO initial turning limit", "L", 1),
    "imo_first_overshoot_max": ("IMO first overshoot limit", "deg", 1),
    "imo_second_overshoot_max": ("IMO second overshoot limit", "deg", 1),
}


def counted(n, noun):
    """A count and its noun in words: "1 case", "0 cases", "48 cases"."""
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


def fmt(v, spec=".4g"):
    """A value as a table cell: NaN and None "n/a", booleans yes/no, integers
    as they are, floats by `spec`, lists and dicts as JSON."""
    if v is None:
        return "n/a"
    if isinstance(v, (bool, np.bool_)):
        return "yes" if v else "no"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        v = float(v)
        if not math.isfinite(v):
            return "n/a"
        text = format(v, spec)
        # no "-0.00": a value that rounds to zero is zero
        if text.lstrip("-").strip("0.") == "" and text.startswith("-"):
            text = text[1:]
        return text
    if isinstance(v, (list, tuple, dict)):
        return json.dumps(v)
    return str(v)


def header(key, unit=None):
    """The words of a metric with its unit, "advance [m]"; the key itself when
    it is not in METRICS."""
    words, u, _ = METRICS.get(key, (key, unit or "", None))
    u = unit if unit is not None else u
    return f"{words} [{u}]" if u and u != "L" else words


def cell(key, value):
    """A metric's value rounded to what it means (METRICS' decimals)."""
    d = METRICS.get(key, (None, None, None))[2]
    return fmt(value, f".{d}f" if d is not None else ".4g")


def is_number_cell(s):
    """True for a table cell that holds a number (or "n/a" in its place):
    such cells are right-aligned in the tables of the tools."""
    try:
        float(s)
        return True
    except ValueError:
        return s == "n/a"


def text_table(columns, rows):
    """A bordered text table; numbers right-aligned."""
    cells = [[str(c) for c in r] for r in rows]
    width = [max([len(str(c))] + [len(x[i]) for x in cells]) for i, c in enumerate(columns)]
    line = "+-" + "-+-".join("-" * n for n in width) + "-+"

    def show(items, head=False):
        out = []
        for i, s in enumerate(items):
            right = not head and i > 0 and is_number_cell(s)
            out.append(s.rjust(width[i]) if right else s.ljust(width[i]))
        return "| " + " | ".join(out) + " |"

    return "\n".join([line, show([str(c) for c in columns], True), line]
                     + [show(x) for x in cells] + [line])


def csv_value(v):
    if v is None:
        return "nan"
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    if isinstance(v, (float, np.floating)):
        return "nan" if not math.isfinite(v) else repr(float(v))
    return str(v)


def write_table(outdir, stem, columns, rows, title, specs=None, notes=(), shown=None, say=print):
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
    shown = list(shown or columns)
    cells = [[fmt(r.get(c), specs.get(c, ".4g")) for c in shown] for r in rows]
    text = "\n".join([title, text_table(shown, cells)] + list(notes)) + "\n"
    (outdir / f"{stem}.txt").write_text(text)
    say()
    say(text)
    return text


# ---------------------------------------------------------------------------
# the maneuvers' metrics, printed


def imo_note(key, m):
    """The IMO marker printed beside a metric, or ''."""
    for lim_key, lim in m.items():
        if not lim_key.startswith("imo_") or imo.metric_of(lim_key) != key:
            continue
        if not (isinstance(lim, (int, float)) and math.isfinite(lim)):
            continue
        value = m.get(key, NAN)
        if not (isinstance(value, (int, float)) and math.isfinite(value)):
            return f"(IMO <= {lim:g})"
        return f"(IMO <= {lim:g}: {'within' if value <= lim else 'beyond'})"
    return ""


def print_metrics(title, m, out=sys.stdout):
    print(title, file=out)
    for k, v in m.items():
        if k.startswith("imo_"):
            continue
        if isinstance(v, list):
            v = "[" + ", ".join(fmt(x, ".4f") for x in v) + "]"
        unit = METRICS.get(k, ("", "", None))[1]
        print(f"  {k:<28} {fmt(v, '.6g'):>12} {unit}  {imo_note(k, m)}".rstrip(), file=out)


TABLE_TURN = [("speed", "U0 m/s", ".3f"), ("froude_number", "Fn", ".3f"),
              ("advance_L", "adv/L", ".3f"), ("tactical_diameter_L", "TD/L", ".3f"),
              ("steady_diameter_L", "SD/L", ".3f"), ("speed_loss", "dU/U0", ".3f"),
              ("roll_mean", "roll deg", ".2f")]
TABLE_ZZ = [("speed", "U0 m/s", ".3f"), ("froude_number", "Fn", ".3f"),
            ("first_overshoot", "OS1 deg", ".2f"), ("second_overshoot", "OS2 deg", ".2f"),
            ("initial_turning_time", "t_i s", ".2f"), ("time_to_check_yaw", "t_cy s", ".2f"),
            ("period", "T s", ".2f")]


def _markers(m, keys):
    bits = []
    for key, label in keys:
        n = imo_note(key, m)
        if n:
            bits.append(f"{label} " + n.strip("()").replace("IMO ", ""))
    return "; ".join(bits) or "none apply"


def basic_table(results):
    """Text of the metrics table of runs that are not maneuvers (straight,
    decay, waves): one block per run, a row per metric in words with its
    unit."""
    rows = []
    for name, m in results:
        first = True
        for key, value in m.items():
            if isinstance(value, (list, dict)) or key in ("wall_time", "real_time_factor"):
                continue  # the machine's speed, not a result
            words, unit, _ = METRICS.get(key, (key, "", None))
            rows.append([name if first else "", words, cell(key, value) if key in METRICS
                         else fmt(value, ".6g"), unit])
            first = False
    return text_table(["run", "quantity", "value", "unit"], rows) if rows else ""


def metrics_table(results):
    """Text of the metrics table of [(name, metrics dict)]: the runs that are
    not maneuvers (basic_table), then the turning circles and the zigzags in
    two blocks with the IMO markers beside."""
    basic = [(n, m) for n, m in results if "rudder_deg" not in m]
    turns = [(n, m) for n, m in results if "rudder_deg" in m and "first_overshoot" not in m]
    zz = [(n, m) for n, m in results if "first_overshoot" in m]
    parts = [basic_table(basic)] if basic else []
    for title, rows, cols, keys in (
            ("turning circles", turns, TABLE_TURN, [("advance_L", "adv/L"),
                                                    ("tactical_diameter_L", "TD/L")]),
            ("zigzags", zz, TABLE_ZZ, [("first_overshoot", "OS1"), ("second_overshoot", "OS2")])):
        if not rows:
            continue
        lengths = sorted({fmt(m.get("length"), "g") for _, m in rows})
        where = f"L = {', '.join(lengths)} m, " if lengths != ["n/a"] else ""
        body = [[name] + [fmt(m.get(k, NAN) if isinstance(m.get(k), (int, float)) else NAN, spec)
                          for k, _, spec in cols] + [_markers(m, keys)] for name, m in rows]
        parts.append(f"{title} ({where}Fn = U0 / sqrt(g L)):\n"
                     + text_table(["run"] + [h for _, h, _ in cols] + ["IMO markers"], body))
    return "\n\n".join(parts)

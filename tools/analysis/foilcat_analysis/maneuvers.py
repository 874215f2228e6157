"""Turning circles and zigzags of the FMU with fmpy, and their metrics:

    .venv/bin/foilcat-analysis turning-circle --speed 5 --rudder 35 \\
        [--fmu PATH] [--json] [--out CSV] [--plot PNG]
    .venv/bin/foilcat-analysis zigzag --rudder 20 --heading 20 --speed 7.72
    .venv/bin/foilcat-analysis metrics turning-circle|zigzag CSV [--rudder ...]
    .venv/bin/foilcat-analysis table RESULT.json [...] [--csv FILE] [--json FILE]

The procedure and the metric definitions are those of docs/maneuvers.md, to
the letter, as the C master's (`foilcat turning-circle`, `foilcat zigzag`):
the FMU driven by fmpy_driver, the metrics computed by metrics from the
recorded series. A negative --rudder turns to starboard (a zigzag starts to
starboard). `metrics` computes the metrics of a CSV written by `foilcat
--out` or by --out here; `table` prints the metrics table of several JSON
results (the master's or these). A metric whose event never happens is NaN,
printed "n/a" and written as JSON null.
"""

import argparse
import csv
import json
import math
import os
import sys

from . import plots
from .files import load_metrics, read_csv, to_jsonable, write_csv
from .fmpy_driver import ManeuverError, run_turning_circle, run_zigzag
from .metrics import APPROACH, NAN, STEP, turning_circle_metrics, zigzag_metrics
from .tables import metrics_table, print_metrics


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
        results, bad = [], 0
        for p in a.json_files:
            try:
                if not os.path.isfile(p):  # (load_metrics reads JSON text too)
                    raise OSError("no such file")
                results.append((os.path.splitext(os.path.basename(p))[0], load_metrics(p)))
            except (OSError, ValueError, AttributeError) as e:
                print(f"maneuvers: {p}: {e if isinstance(e, OSError) else f'not a metrics JSON object ({e})'}",
                      file=sys.stderr)
                bad += 1
        if not results:
            return 1
        print(metrics_table(results))
        if a.csv:
            keys = sorted({k for _, m in results for k in m if not isinstance(m[k], list)})
            with open(a.csv, "w", newline="") as f:
                wr = csv.writer(f)
                wr.writerow(["run"] + keys)
                for n, m in results:
                    row = [n] + [m.get(k, "") for k in keys]
                    wr.writerow(["" if isinstance(x, float) and not math.isfinite(x) else x
                                 for x in row])
        if a.json_out:
            with open(a.json_out, "w") as f:
                json.dump(to_jsonable(dict(results)), f, indent=1)
        return 1 if bad else 0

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

    # the master's ranges (tools/master/maneuver.c), so that a run here is one
    # `foilcat turning-circle` / `foilcat zigzag` runs too
    checks = [("--speed", a.speed, lambda v: v >= 0.0, "must not be negative"),
              ("--step", a.step, lambda v: v > 0.0, "must be positive"),
              ("--approach", a.approach, lambda v: v >= 0.0, "must not be negative"),
              ("--stop-time", a.stop_time, lambda v: v is None or v > 0.0, "must be positive")]
    if a.cmd == "zigzag":
        checks += [("--rudder", a.rudder, lambda v: v != 0.0 and abs(v) <= 90.0,
                    "for zigzag must be within -90..90 deg and not 0"),
                   ("--heading", a.heading, lambda v: 0.0 < v <= 90.0,
                    "must be above 0 and at most 90 deg")]
    else:
        checks += [("--rudder", a.rudder, lambda v: abs(v) <= 90.0, "must be within -90..90 deg")]
    for option, value, ok, rule in checks:
        if value is not None and not (math.isfinite(value) and ok(value)):
            why = rule if math.isfinite(value) else "must be a finite number"
            print(f"maneuvers: {option} {why}, got {value:g}", file=sys.stderr)
            return 2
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
        plots.plot_maneuver(s, a.plot, a.cmd, m, title=title)
    if a.json:
        print(json.dumps(to_jsonable(m)))
    else:
        print_metrics(title, m)
    return 0

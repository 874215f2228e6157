#!/usr/bin/env python3
"""Checks of the model's physics behind docs/model.md and docs/foil-studies.md,
through the C master `foilcat`.

    .venv/bin/python tools/physics.py resistance|strong-wind|zigzag|feather|all \\
        [--out results/physics] [--master PATH] [--fmu PATH]

- resistance: the Delft 372 tank table and its full-scale correction
  (src/resistance.c) from resources/yacht.xml: C_T of the model and of the
  yacht, R/W of the bare hull against Fn with the equal-Fn scaling (the
  model before the correction) and with the ITTC-1978 friction correction,
  and the hull resistance the FMU applies (-force.hull.X of a straight run at
  prescribed speed, per run the last sample) beside it; the Prohaska plot of
  the table's lowest points; the thrust at Fn 0.5 for 1 + k = 1.0, 1.2, 1.5.
- strong-wind: the paper's strong-wind case (L-foils, TWS 30 kn from 60 deg
  on the starboard bow, 20 kn, every controller on): the run itself with the
  crew on the centreline and to windward, the drag of the yacht flying in no
  wind at 20 kn, and the wing's drive and heeling moment at fixed wing angles
  at a prescribed 20 kn in that wind: the moment and lift budget of
  docs/foil-studies.md.
- zigzag: what sets the overshoot of the 20/20 zigzag at 15 kn (prescribed
  speed; bare hull and L-foils with their controllers): the rudder rate, the
  yaw damping derivatives with and without their slenderness scale, all the
  derivatives unscaled, added mass in sway and in yaw, each alone.
- feather: 35 deg turning circles of the bare hull at Fn 0.3-0.85 with the
  wing held at zero angle and feathered (wing.feather): tactical diameter and
  mean roll.

Variants of the configuration are copies of resources/yacht.xml with one
value changed (and the mesh path made absolute), written to OUT/configs/ and
given to the FMU as `--set config=PATH`. Each subcommand prints its table
(markdown) and writes it to OUT/NAME.md; the runs' series go to OUT/runs/.
"""

import argparse
import csv
import json
import math
import os
import pathlib
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
CONFIG = ROOT / "resources" / "yacht.xml"
G = 9.81
L = 13.45
DEG = math.pi / 180.0


class Runner:
    def __init__(self, master, fmu, outdir):
        self.master, self.fmu, self.outdir = master, fmu, pathlib.Path(outdir)
        (self.outdir / "runs").mkdir(parents=True, exist_ok=True)
        (self.outdir / "configs").mkdir(parents=True, exist_ok=True)

    def run(self, name, args):
        """foilcat ARGS --json --out OUT/runs/NAME.csv: (metrics, series)."""
        csv_path = self.outdir / "runs" / f"{name}.csv"
        cmd = [self.master] + args + ["--json", "--out", str(csv_path)]
        if self.fmu:
            cmd += ["--fmu", self.fmu]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            raise SystemExit(f"physics: {' '.join(cmd)} failed: {p.stderr.strip()}")
        return json.loads(p.stdout), read_series(csv_path)

    def variant(self, name, changes):
        """A copy of yacht.xml with (regex, replacement) changes, each of which
        must match exactly once; the mesh path made absolute."""
        text = CONFIG.read_text()
        text = text.replace("<file>hull.stl</file>", f"<file>{ROOT / 'resources' / 'hull.stl'}</file>")
        for pattern, repl in changes:
            text, n = re.subn(pattern, repl, text, flags=re.S)
            if n != 1:
                raise SystemExit(f"physics: variant {name}: '{pattern}' matched {n} times")
        path = self.outdir / "configs" / f"{name}.xml"
        path.write_text(text)
        return str(path)


def read_series(path):
    with open(path) as f:
        r = csv.reader(f)
        head = next(r)
        data = np.array([[float(x) for x in row] for row in r])
    return {k: data[:, i] for i, k in enumerate(head)}


def mean_after(s, key, t0):
    m = s["time"] >= t0
    return float(np.mean(s[key][m]))


def table(rows, columns, fmt):
    out = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    for r in rows:
        out.append("| " + " | ".join(f.format(v) if isinstance(v, (int, float)) else str(v)
                                     for f, v in zip(fmt, r)) + " |")
    return "\n".join(out)


def emit(outdir, name, text):
    print(text)
    (pathlib.Path(outdir) / f"{name}.md").write_text(text + "\n")


# --------------------------------------------------------------- resistance

def ittc57(re_):
    return 0.075 / (math.log10(re_) - 2.0) ** 2


def config_values():
    y = ET.parse(CONFIG).getroot()
    v = lambda p: float(y.find(p).text)
    res = y.find("hullForces/resistance")
    table_ = [(float(p.get("fn")), float(p.text)) for p in res.findall("point")]
    mass = sum(v(f"{c}/mass") for c in ("hull", "wing", "crew"))
    return dict(table=table_, Sm=v("hullForces/resistance/modelWettedSurface"),
                rho_m=v("hullForces/resistance/modelWaterDensity"),
                nu_m=v("hullForces/resistance/modelViscosity"),
                k1=v("hullForces/resistance/formFactor"),
                Lwl=v("hullForces/resistance/waterlineLength"),
                Lm=v("hullForces/modelLength"), nu_s=v("environment/waterViscosity"),
                rho=v("environment/waterDensity"), mass=mass)


def study_resistance(runner, outdir):
    c = config_values()
    W = c["mass"] * G
    rows, fits = [], []
    for fn, rt in c["table"]:
        Um, Us = fn * math.sqrt(G * c["Lm"]), fn * math.sqrt(G * L)
        ctm = rt / (0.5 * c["rho_m"] * c["Sm"] * Um * Um)
        cfm, cfs = ittc57(Um * c["Lm"] / c["nu_m"]), ittc57(Us * c["Lwl"] / c["nu_s"])
        cts = ctm - c["k1"] * (cfm - cfs)
        m, s = runner.run(f"resistance-Fn{fn:.2f}", ["straight", "--speed", f"{Us:.6g}", "--stop-time", "20"])
        S0 = s["wettedSurface"][0] / s["wettedSurface.ratio"][0]  # S_w0 of the mesh
        q = 0.5 * c["rho"] * S0 * Us * Us
        rows.append((fn, Us, ctm * 1e3, cts * 1e3, cts / ctm, ctm * q / W, cts * q / W,
                     -s["force.hull.X"][-1] / W, m["thrust_mean"]))
        fits.append((fn, ctm / cfm, fn ** 4 / cfm))
    text = ["Resistance of the bare hull (both demihulls, S_w0 = %.3f m2 of the mesh, W = %.0f N), "
            "1 + k = %.2f:" % (S0, W, c["k1"]), "",
            table(rows, ["Fn", "U m/s", "C_T,m x1e3", "C_T,s x1e3", "ratio", "R/W equal Fn (before)",
                         "R/W ITTC-1978 (after)", "R/W in the FMU", "thrust N"],
                  ["{:.2f}", "{:.3f}", "{:.3f}", "{:.3f}", "{:.3f}", "{:.4f}", "{:.4f}", "{:.4f}", "{:.1f}"])]
    # Prohaska: C_T/C_F = (1 + k) + c Fn^4 / C_F, a line through the lowest points
    x = np.array([f[2] for f in fits[:3]])
    y = np.array([f[1] for f in fits[:3]])
    slope, icpt = np.polyfit(x, y, 1)
    text += ["", "Prohaska plot of the three lowest points (Fn %s): C_T/C_F = %s; least-squares "
             "intercept 1 + k = %.3f (slope %.3f)" % (
                 ", ".join(f"{f[0]:.2f}" for f in fits[:3]), ", ".join(f"{f[1]:.3f}" for f in fits[:3]),
                 icpt, slope)]
    # the thrust at Fn 0.5 for three form factors
    us = 0.5 * math.sqrt(G * L)
    line = []
    for k1 in (1.0, 1.2, 1.5):
        path = runner.variant(f"formfactor-{k1:g}", [(r'<formFactor unit="1">[^<]*</formFactor>',
                                                    f'<formFactor unit="1">{k1:g}</formFactor>')])
        m, _ = runner.run(f"resistance-k{k1:g}", ["straight", "--speed", f"{us:.6g}", "--stop-time", "20",
                                                  "--set", f"config={path}"])
        line.append(f"1 + k = {k1:g}: {m['thrust_mean']:.1f} N")
    text += ["", "Thrust at Fn 0.5 (%.3f m/s, prescribed speed, `foilcat straight`): " % us + "; ".join(line)]
    emit(outdir, "resistance", "\n".join(text))


# --------------------------------------------------------------- strong wind

WIND = ["--set", "wind.speed=15.43", "--set", f"wind.direction={-60 * DEG:.6g}"]
SAIL_SPEED = 10.29
CONTROLLERS = ["--set", "foil.controller=true", "--set", "tfoil.controller=true", "--set", "rudder.autopilot=true"]


def study_strong_wind(runner, outdir):
    text = []
    rows = []
    for side in (0, -1):
        args = (["straight", "--foils", "L", "--speed", f"{SAIL_SPEED}", "--stop-time", "90",
                 "--set", "propulsion.mode=3", "--set", "wing.controller=true"] + WIND + CONTROLLERS
                + ["--set", f"crew.side={side}"])
        _, s = runner.run(f"strong-wind-crew{side}", args)
        g = lambda k: mean_after(s, k, 60.0)
        rows.append((side, g("speed"), g("attitude.roll") / DEG, g("wettedSurface.ratio"), g("position.z"),
                     g("force.sail.X"), g("force.sail.Y"), g("force.sail.K") / 1e3, g("force.foils.K") / 1e3,
                     g("force.hydrostatic.K") / 1e3, g("force.hull.X"), g("wing.angle") / DEG))
    text += ["The paper's strong-wind case under sail, means over the last 30 s (t 60-90 s):", "",
             table(rows, ["crew.side", "speed m/s", "roll deg", "S/S0", "z of G m", "sail X N", "sail Y N",
                          "sail K kN m", "foils K kN m", "buoyancy K kN m", "hull X N", "wing deg"],
                   ["{:d}", "{:.2f}", "{:.2f}", "{:.3f}", "{:.3f}", "{:.0f}", "{:.0f}", "{:.1f}", "{:.1f}",
                    "{:.1f}", "{:.0f}", "{:.1f}"])]
    # flying in no wind at 20 kn: the drag the wing must overcome
    m, s = runner.run("strong-wind-flying-no-wind", ["straight", "--foils", "L", "--speed", f"{SAIL_SPEED}",
                                                     "--stop-time", "60"] + CONTROLLERS[:4])
    g = lambda k: mean_after(s, k, 40.0)
    drag = g("propulsion.thrust")
    text += ["", "Flying in no wind at %.2f m/s (prescribed speed, crew on the centreline): S/S0 %.3f, "
             "z of G %.3f m, thrust %.0f N = foils %.0f + rudders and T-foils %.0f + wing windage %.0f N; "
             "foils' lift %.0f N, T-foils' %.0f N" % (
                 SAIL_SPEED, g("wettedSurface.ratio"), g("position.z"), drag, -g("force.foils.X"),
                 -g("force.rudders.X"), -g("force.sail.X"), g("force.foils.Z"), g("force.rudders.Z"))]
    # the wing at fixed angles at 20 kn in the wind: drive against heel
    rows = []
    for wing in (-36.0, -35.6, -35.2, -34.8, -34.4, -34.0, -33.0, -32.0):
        args = (["straight", "--foils", "L", "--speed", f"{SAIL_SPEED}", "--stop-time", "60",
                 "--set", "propulsion.mode=1", "--set", f"wing.command={wing * DEG:.8g}"] + WIND + CONTROLLERS
                + ["--set", "crew.side=-1"])
        _, s = runner.run(f"strong-wind-wing{wing:g}", args)
        g = lambda k: mean_after(s, k, 40.0)
        awa = -g("wind.apparentAngle") / DEG
        rows.append((wing, awa + wing, g("force.sail.X"), g("force.sail.Y"), g("force.sail.K") / 1e3,
                     g("force.foils.Y"), g("propulsion.thrust"), g("attitude.roll") / DEG,
                     g("wettedSurface.ratio")))
    text += ["", "The wing held at fixed angles, %.2f m/s prescribed, the same wind, crew to windward "
             "(means over 40-60 s):" % SAIL_SPEED, "",
             table(rows, ["wing deg", "angle of attack deg", "sail X N", "sail Y N", "sail K kN m",
                          "foils Y N", "thrust N", "roll deg", "S/S0"],
                   ["{:.1f}", "{:.2f}", "{:.0f}", "{:.0f}", "{:.1f}", "{:.0f}", "{:.0f}", "{:.2f}", "{:.3f}"])]
    # the wing angle whose drive is the flying drag: linear between the rows
    xs = [r[2] for r in rows]
    for i in range(len(rows) - 1):
        if (xs[i] - drag) * (xs[i + 1] - drag) <= 0 and xs[i] != xs[i + 1]:
            f = (drag - xs[i]) / (xs[i + 1] - xs[i])
            lerp = lambda j: rows[i][j] + f * (rows[i + 1][j] - rows[i][j])
            text += ["", "Drive = the flying drag (%.0f N) at a wing angle of %.2f deg (angle of attack %.2f deg): "
                     "sail Y %.0f N, sail K %.1f kN m" % (drag, lerp(0), lerp(1), lerp(3), lerp(4))]
            break
    # more righting alone: the crew unphysically far out (9 m, 46 kN m)
    path = runner.variant("crew-9m", [(r'<hikingY unit="m">[^<]*</hikingY>', '<hikingY unit="m">9.0</hikingY>')])
    args = (["straight", "--foils", "L", "--speed", f"{SAIL_SPEED}", "--stop-time", "90",
             "--set", "propulsion.mode=3", "--set", "wing.controller=true"] + WIND + CONTROLLERS
            + ["--set", "crew.side=-1", "--set", f"config={path}"])
    _, s = runner.run("strong-wind-crew-9m", args)
    g = lambda k: mean_after(s, k, 60.0)
    text += ["", "With the crew 9 m out (crew/hikingY, not a physical value): speed %.2f m/s, roll %.2f deg, "
             "S/S0 %.3f, sail X %.0f N, wing angle %.1f deg (means over the last 30 s)" % (
                 g("speed"), g("attitude.roll") / DEG, g("wettedSurface.ratio"), g("force.sail.X"),
                 g("wing.angle") / DEG)]
    # the same run off the wind: the true wind angle widened
    rows = []
    for twa in (60, 75, 90, 105, 120):
        args = (["straight", "--foils", "L", "--speed", f"{SAIL_SPEED}", "--stop-time", "90",
                 "--set", "propulsion.mode=3", "--set", "wing.controller=true", "--set", "wind.speed=15.43",
                 "--set", f"wind.direction={-twa * DEG:.6g}"] + CONTROLLERS + ["--set", "crew.side=-1"])
        _, s = runner.run(f"strong-wind-twa{twa}", args)
        g = lambda k: mean_after(s, k, 60.0)
        w = s["time"] >= 60.0
        rows.append((twa, g("speed"), g("attitude.roll") / DEG, g("wettedSurface.ratio"),
                     float(np.max(s["wettedSurface.ratio"][w])), -g("wind.apparentAngle") / DEG,
                     g("force.sail.X"), g("force.sail.K") / 1e3))
    text += ["", "The strong-wind run (crew to windward) at wider true wind angles, means over the last 30 s:", "",
             table(rows, ["TWA deg", "speed m/s", "roll deg", "S/S0", "S/S0 max", "AWA deg", "sail X N",
                          "sail K kN m"],
                   ["{:d}", "{:.2f}", "{:.2f}", "{:.3f}", "{:.3f}", "{:.1f}", "{:.0f}", "{:.1f}"])]
    emit(outdir, "strong-wind", "\n".join(text))


# --------------------------------------------------------------- zigzag

def zigzag_variants():
    am_off = [(r'<surge unit="kg">[^<]*</surge>', '<surge unit="kg">0</surge>'),
              (r'<heave unit="kg">[^<]*</heave>', '<heave unit="kg">0</heave>'),
              (r'<roll unit="kg.m2">[^<]*</roll>', '<roll unit="kg.m2">0</roll>'),
              (r'<pitch unit="kg.m2">[^<]*</pitch>', '<pitch unit="kg.m2">0</pitch>')]
    on = [(r'<enabled>false</enabled>', '<enabled>true</enabled>')]
    rudder = lambda r: [(r'(<rudder>\s*<min unit="deg">-35</min>\s*<max unit="deg">35</max>\s*)<rate unit="deg/s">30</rate>',
                         rf'\g<1><rate unit="deg/s">{r}</rate>')]
    s = 3.0 / 0.15 * 0.22 / 13.45  # the slenderness scale, (T/L)_yacht / (T/L)_Delft 372
    return [
        ("as configured", "rudder 30 deg/s, scaled N_r, Y_r, no added mass", []),
        ("rudder 60 deg/s", "", rudder(60)),
        ("rudder 120 deg/s", "", rudder(120)),
        ("rudder 1000 deg/s", "a near-instant rudder", rudder(1000)),
        ("N_r x 2", "", [(r'<Nr unit="1">-0.0143</Nr>', '<Nr unit="1">-0.0286</Nr>')]),
        ("N_r, Y_r unscaled", "the Delft 372 pure-yaw values without the 0.327", [
            (r'<Nr unit="1">-0.0143</Nr>', f'<Nr unit="1">{-0.0143 / s:.5g}</Nr>'),
            (r'<Yr unit="1">-0.0877</Yr>', f'<Yr unit="1">{-0.0877 / s:.5g}</Yr>')]),
        ("no slenderness scale", "every derivative unscaled", [
            (r'<modelDraft unit="m">0.15</modelDraft>', f'<modelDraft unit="m">{0.22 / 13.45 * 3.0:.6g}</modelDraft>')]),
        ("added mass in sway", "3555 kg", on + am_off + [(r'<yaw unit="kg.m2">[^<]*</yaw>', '<yaw unit="kg.m2">0</yaw>')]),
        ("added mass in yaw", "116.9e3 kg m2", on + am_off + [(r'<sway unit="kg">[^<]*</sway>', '<sway unit="kg">0</sway>')]),
        ("added mass in sway and yaw", "", on + am_off),
        ("rudder 1000 deg/s, added mass in sway and yaw", "", rudder(1000) + on + am_off),
    ]


def study_zigzag(runner, outdir):
    configs = {"bare": ["--foils", "none"],
               "L": ["--foils", "L", "--set", "foil.controller=true", "--set", "tfoil.controller=true"]}
    rows = []
    for i, (name, note, changes) in enumerate(zigzag_variants()):
        path = runner.variant(f"zigzag-{i}", changes) if changes else None
        cells = [name + (f" ({note})" if note else "")]
        for cfg, cargs in configs.items():
            args = (["zigzag", "--rudder", "20", "--heading", "20", "--speed", "7.717",
                     "--set", "propulsion.mode=1"] + cargs + (["--set", f"config={path}"] if path else []))
            m, s = runner.run(f"zigzag-{i}-{cfg}", args)
            # the yaw rate at the first reversal (the first time the heading passes 20 deg)
            te = m.get("execute_time", 20.0)
            psi = (s["attitude.yaw"] - np.interp(te, s["time"], s["attitude.yaw"])) / DEG
            k = int(np.argmax((s["time"] > te) & (psi >= 20.0)))
            cells += [m["first_overshoot"], m["second_overshoot"], s["rate.r"][k] / DEG]
        rows.append(cells)
    text = ["Zigzag 20/20 at 15 kn (7.717 m/s), prescribed surge speed; overshoots (deg) and the yaw rate at "
            "the first reversal (deg/s), one change at a time:", "",
            table(rows, ["variant", "bare OS1", "bare OS2", "bare r at reversal", "L OS1", "L OS2",
                         "L r at reversal"],
                  ["{}", "{:.2f}", "{:.2f}", "{:.1f}", "{:.2f}", "{:.2f}", "{:.1f}"])]
    emit(outdir, "zigzag-sensitivity", "\n".join(text))


# --------------------------------------------------------------- feather

def steady_wetted(m, s):
    """The mean S/S0 over the steady turn: 360-720 deg of heading change after the execute."""
    te = m.get("execute_time", 20.0)
    psi = np.abs(s["attitude.yaw"] - np.interp(te, s["time"], s["attitude.yaw"])) / DEG
    w = (s["time"] >= te) & (psi >= 360.0) & (psi <= 720.0)
    return float(np.mean(s["wettedSurface.ratio"][w])) if np.any(w) else math.nan


def study_feather(runner, outdir):
    rows = []
    foilers = ["--set", "propulsion.mode=1", "--set", "foil.controller=true", "--set", "tfoil.controller=true"]
    cases = [("bare, thrust", fn, ["--foils", "none"]) for fn in (0.3, 0.5, 0.7, 0.85)]
    cases += [(f"{f}-foils, speed", fn, ["--foils", f] + foilers) for f in ("L", "V") for fn in (0.7, 0.85)]
    for label, fn, args in cases:
        u = fn * math.sqrt(G * L)
        cells = [label, fn, u]
        for feather in ("false", "true"):
            m, s = runner.run(f"feather-{label.split(',')[0]}-{feather}-Fn{fn}",
                              ["turning-circle", "--speed", f"{u:.6g}"] + args + ["--set", f"wing.feather={feather}"])
            cells += [m["tactical_diameter_L"], m["roll_mean"], steady_wetted(m, s)]
        rows.append(cells)
    text = ["35 deg turning circles, the wing held at zero angle (wing.feather=false) or feathered (true); "
            "the bare hull at constant thrust (the maneuvers' default), the foilers at prescribed speed with "
            "their controllers (as the studies); S/S0 the mean wetted-surface ratio over the steady turn:", "",
            table(rows, ["case", "Fn", "U0 m/s", "TD/L held", "roll deg held", "S/S0 held", "TD/L feathered",
                         "roll deg feathered", "S/S0 feathered"],
                  ["{}", "{:.2f}", "{:.3f}", "{:.3f}", "{:.2f}", "{:.2f}", "{:.3f}", "{:.2f}", "{:.2f}"])]
    emit(outdir, "feather", "\n".join(text))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("check", choices=("resistance", "strong-wind", "zigzag", "feather", "all"))
    p.add_argument("--out", default=str(ROOT / "results" / "physics"))
    p.add_argument("--master", default=os.environ.get("FOILCAT_MASTER") or str(ROOT / "build" / "bin" / "foilcat"))
    p.add_argument("--fmu", default=os.environ.get("FOILCAT_FMU") or None)
    a = p.parse_args(argv)
    if not os.access(a.master, os.X_OK):
        print(f"physics: the C master {a.master} is missing (build it with tools/setup.sh)", file=sys.stderr)
        return 1
    runner = Runner(a.master, a.fmu, a.out)
    funcs = {"resistance": study_resistance, "strong-wind": study_strong_wind, "zigzag": study_zigzag,
             "feather": study_feather}
    for name in (funcs if a.check == "all" else (a.check,)):
        funcs[name](runner, a.out)
        print()
    return 0


if __name__ == "__main__":
    sys.exit(main())

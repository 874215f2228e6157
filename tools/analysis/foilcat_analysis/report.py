"""The results report: one page, as HTML and as Markdown, for a naval
architect, of what the main job (tools/main.sh) leaves in a results folder.

    .venv/bin/foilcat-analysis report [RESULTS] [--fmu FMU]   (default results/)

Writes RESULTS/report.html (self-contained: the style inline, the images and
data files by their paths relative to RESULTS) and RESULTS/report.md:

- provenance: the commit of the tree, the FMU (file, GUID, model version),
  the solver and tolerance of its default experiment, the communication
  step, the date;
- principal particulars of the yacht, from the configuration inside the FMU
  (resources/yacht.xml): length, beam, draft, displacement, appendages, wing;
- the straight run and the free decays (NAME.json, NAME.png);
- the turning circles across Froude numbers and the zigzags
  (turning-circle-*.json, zigzag-*.json) with the IMO MSC.137(76) markers
  beside each row (criteria for ships, docs/imo-criteria.csv: within or
  beyond, not pass/fail for a yacht), the overlay of the turning circles
  (turning-circles.png, drawn here in the sequential colour map of
  foilcat_analysis.plots) and each run's plot;
- the velocity polar (polar.json of `foilcat polar --json`): its plot
  (polar.png, drawn here by foilcat_analysis.plots.plot_polar) and its
  table, the best VMG upwind and downwind;
- the foil studies (studies/STUDY.csv of foilcat_analysis.studies): their
  tables in words with units, their plots against the Froude number, and the
  paper's findings beside the results, each with what these results say;
- every other plot, and the data files as links.

Headers are words with units, values rounded to what they mean
(foilcat_analysis.tables.METRICS). Missing files leave their section out
with a note; a file that is there but cannot be used (unreadable, a
truncated or invalid JSON, a CSV with rows cut short) is left out and named
with the reason, on stderr and on the page ("Inputs left out"). Both pages
(and the overlay plot) are written under temporary names in RESULTS and
renamed when both are complete, so that a failure leaves the previous
pages as they were. Exit status 0; 1 when RESULTS does not exist; 3 when
the pages cannot be written (the message names the file and the reason).
"""

import argparse
import csv
import datetime
import html
import json
import math
import os
import pathlib
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile

from . import imo, plots
from .files import num, read_csv, replaced_together
from .paths import ROOT, default_fmu
from .tables import METRICS, cell, fmt, header, is_number_cell

NAN = math.nan
OVERLAY = "turning-circles.png"
SOLVERS = {0: "explicit Euler", 1: "RK4 (fixed step)", 2: "CVODE BDF", 3: "CVODE Adams",
           4: "ARKODE explicit RK"}

BASIC = [
    ("straight", "Straight run", "5 m/s prescribed surge speed, 60 s: means over the run"),
    ("decay-heave", "Free decay in heave", "from a 0.05 m offset, no propulsion, at rest, 20 s"),
    ("decay-roll", "Free decay in roll", "from a 3 deg offset, no propulsion, at rest, 20 s"),
    ("decay-pitch", "Free decay in pitch", "from a 1 deg offset, no propulsion, at rest, 20 s"),
]
DECAY_UNITS = {"decay-heave": "m", "decay-roll": "deg", "decay-pitch": "deg"}


# ---------------------------------------------------------------------------
# IMO markers

WITHIN, BEYOND, NONE = "within", "beyond", "n/a"


class Mark:
    """A table cell with an IMO marker: the value against the limit, `status`
    within / beyond / n/a (not determined), `text` what the cell shows."""

    def __init__(self, value, limit):
        self.value, self.limit = num(value), num(limit)
        if not math.isfinite(self.limit) or not math.isfinite(self.value):
            self.status = NONE
        else:
            self.status = WITHIN if self.value <= self.limit else BEYOND
        self.text = (f"{self.status} (<= {self.limit:g})" if math.isfinite(self.limit)
                     else "no criterion")

    def __str__(self):
        return self.text


def imo_marks(maneuver, m, rudder_deg, heading_deg, u0, length):
    """[(metric, Mark)] of the criteria that apply to a run (its metrics m),
    limits from the one table docs/imo-criteria.csv."""
    lu = length / u0 if u0 > 0 and length > 0 else NAN
    out = []
    for key, limit in imo.limits(maneuver, rudder_deg, heading_deg, lu).items():
        metric = imo.metric_of(key)
        out.append((metric, Mark(m.get(metric), limit)))
    return out


# ---------------------------------------------------------------------------
# the page as blocks, rendered twice


class Table:
    def __init__(self, columns, rows, caption=""):
        self.columns, self.rows, self.caption = list(columns), [list(r) for r in rows], caption


def h(level, text, anchor=None):
    return ("h", level, text, anchor or re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-"))


def para(text):
    return ("p", text)


def image(path, caption):
    return ("img", path, caption)


def links(paths, text):
    return ("links", list(paths), text)


def render_md(blocks, title):
    out = [f"# {title}", ""]
    for b in blocks:
        kind = "table" if isinstance(b, Table) else b[0]
        if kind == "h":
            out += ["#" * b[1] + " " + b[2], ""]
        elif kind == "p":
            out += [b[1], ""]
        elif kind == "img":
            out += [f"![{b[2]}]({b[1]})", "", f"*{b[2]}*", ""]
        elif kind == "links":
            out += [b[2] + " " + ", ".join(f"[{p}]({p})" for p in b[1]), ""]
        elif kind == "table":
            if b.caption:
                out += [f"**{b.caption}**", ""]
            cells = lambda r: [str(c).replace("|", "\\|") for c in r]  # noqa: E731
            out.append("| " + " | ".join(cells(b.columns)) + " |")
            out.append("|" + "|".join("---:" if i and all(is_number_cell(str(r[i])) for r in b.rows)
                                      else "---" for i in range(len(b.columns))) + "|")
            for r in b.rows:
                out.append("| " + " | ".join(cells(r)) + " |")
            out.append("")
    return "\n".join(out)


STYLE = """
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1300px; color: #222; line-height: 1.4; }
h1 { border-bottom: 2px solid #444; }
h2 { border-bottom: 1px solid #aaa; margin-top: 2em; }
table { border-collapse: collapse; margin: 0.5em 0 1.2em 0; font-size: 0.88em; }
caption { text-align: left; font-weight: bold; padding: 0.3em 0; }
th, td { border: 1px solid #bbb; padding: 0.2em 0.55em; vertical-align: top; }
th { background: #eee; text-align: left; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
td.within { background: #e3f1e3; }
td.beyond { background: #f6dede; }
td.na { color: #888; }
figure { display: inline-block; margin: 0.5em 1em 1em 0; vertical-align: top; max-width: 48%; }
figure.wide { max-width: 100%; }
figure img { max-width: 100%; border: 1px solid #ccc; }
figcaption { font-size: 0.85em; color: #444; }
nav li { margin: 0.1em 0; }
div.scroll { overflow-x: auto; max-width: 100%; }
"""


def render_html(blocks, title):
    e = html.escape
    heads = [b for b in blocks if not isinstance(b, Table) and b[0] == "h" and b[1] == 2]
    out = ["<!DOCTYPE html>", '<html lang="en">', "<head>", '<meta charset="utf-8">',
           f"<title>{e(title)}</title>", f"<style>{STYLE}</style>", "</head>", "<body>",
           f"<h1>{e(title)}</h1>", "<nav><ul>"]
    out += [f'<li><a href="#{e(b[3])}">{e(b[2])}</a></li>' for b in heads]
    out.append("</ul></nav>")
    section_open = False
    for b in blocks:
        if isinstance(b, Table):
            out.append('<div class="scroll"><table>')
            if b.caption:
                out.append(f"<caption>{e(b.caption)}</caption>")
            out.append("<tr>" + "".join(f"<th>{e(str(c))}</th>" for c in b.columns) + "</tr>")
            for r in b.rows:
                tds = []
                for c in r:
                    if isinstance(c, Mark):
                        cls = {WITHIN: "within", BEYOND: "beyond"}.get(c.status, "na")
                    else:
                        cls = "num" if is_number_cell(str(c)) else ""
                    attr = f' class="{cls}"' if cls else ""
                    tds.append(f"<td{attr}>{e(str(c))}</td>")
                out.append("<tr>" + "".join(tds) + "</tr>")
            out.append("</table></div>")
            continue
        kind = b[0]
        if kind == "h":
            if b[1] == 2:
                if section_open:
                    out.append("</section>")
                out.append(f'<section id="{e(b[3])}">')
                section_open = True
            out.append(f'<h{b[1]} id="{e(b[3])}-title">{e(b[2])}</h{b[1]}>' if b[1] == 2
                       else f'<h{b[1]} id="{e(b[3])}">{e(b[2])}</h{b[1]}>')
        elif kind == "p":
            out.append(f"<p>{e(b[1])}</p>")
        elif kind == "links":
            out.append(f"<p>{e(b[2])} " + ", ".join(f'<a href="{e(p)}">{e(p)}</a>' for p in b[1])
                       + "</p>")
        elif kind == "img":
            wide = ' class="wide"' if b[1] == OVERLAY else ""
            out.append(f'<figure{wide}><a href="{e(b[1])}"><img src="{e(b[1])}" alt="{e(b[2])}">'
                       f"</a><figcaption>{e(b[2])}</figcaption></figure>")
    if section_open:
        out.append("</section>")
    out += ["</body>", "</html>", ""]
    return "\n".join(out)


# ---------------------------------------------------------------------------
# provenance and principal particulars


def _git(*args):
    try:
        r = subprocess.run(["git", "-C", str(ROOT), *args], capture_output=True, text=True,
                           timeout=20)
    except (OSError, subprocess.SubprocessError):
        return None
    return r.stdout.strip() if r.returncode == 0 else None


def model_description(fmu):
    """The root element of the FMU's modelDescription.xml, or None."""
    try:
        with zipfile.ZipFile(fmu) as z:
            return ET.fromstring(z.read("modelDescription.xml"))
    except (OSError, KeyError, zipfile.BadZipFile, ET.ParseError):
        return None


def section_provenance(res, fmu):
    md = model_description(fmu)
    commit = _git("rev-parse", "--short=12", "HEAD")
    if commit and _git("status", "--porcelain", "--untracked-files=no"):
        commit += " (with uncommitted changes)"
    rows = [["commit", commit or "n/a (not a git checkout)"], ["FMU", str(fmu)]]
    if md is not None:
        de = md.find("DefaultExperiment")
        solver = next((v for v in md.iter("ScalarVariable") if v.get("name") == "solver"), None)
        start = solver.find("Integer").get("start") if solver is not None else None
        rows += [["FMU GUID", md.get("guid", "n/a")],
                 ["model", f"{md.get('modelName', 'n/a')} {md.get('version', '')}".strip()],
                 ["FMI version", md.get("fmiVersion", "n/a")],
                 ["solver (the runs' default)",
                  SOLVERS.get(int(start), start) if start is not None else "n/a"],
                 ["relative tolerance",
                  fmt(num(de.get("tolerance")), "f").rstrip("0") if de is not None else "n/a"],
                 ["communication step", "0.05 s (the master's default)"]]
    else:
        rows.append(["FMU GUID", "n/a (the FMU cannot be read)"])
    stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    rows += [["report written", stamp], ["results folder", str(res)]]
    return [h(2, "Provenance"),
            para("What made these results: the tree, the FMU and its default experiment. "
                 "Every figure below can be rerun with tools/main.sh on this commit."),
            Table(["item", "value"], rows)]


def configuration(fmu):
    """The root element of the default configuration inside the FMU
    (resources/yacht.xml), or None."""
    try:
        with zipfile.ZipFile(fmu) as z:
            return ET.fromstring(z.read("resources/yacht.xml"))
    except (OSError, KeyError, zipfile.BadZipFile, ET.ParseError):
        return None


def _value(cfg, path):
    el = cfg.find(path)
    if el is None or el.text is None:
        return NAN, ""
    return num(el.text.strip()), el.get("unit", "")


def section_particulars(fmu):
    cfg = configuration(fmu)
    blocks = [h(2, "Principal particulars")]
    if cfg is None:
        return blocks + [para("(the FMU's configuration resources/yacht.xml cannot be read)")]

    def row(label, path, note="", decimals=2):
        v, unit = _value(cfg, path)
        return [label, fmt(v, f".{decimals}f"), unit, note]

    mass = sum(_value(cfg, f"{c}/mass")[0] for c in ("hull", "wing", "crew"))
    rows = [row("length overall LOA, the reference length L", "dimensions/length"),
            row("overall beam", "dimensions/width"),
            row("draft of the bare hull T (the foiling boundary)", "dimensions/draft"),
            ["displacement (hull, wing and crew)", fmt(mass, ".0f"), "kg",
             "hull " + fmt(_value(cfg, "hull/mass")[0], ".0f") + ", wing "
             + fmt(_value(cfg, "wing/mass")[0], ".0f") + ", crew "
             + fmt(_value(cfg, "crew/mass")[0], ".0f") + " kg"],
            row("demihull spacing", "hullForces/spacing"),
            row("rudders (two): span", "rudder/span", "NACA 0012, under each stern"),
            row("rudders: chord", "rudder/chord"),
            row("T-foils on the rudders: span", "foils/tfoil/span"),
            row("T-foils: chord", "foils/tfoil/chord"),
            row("L-foils (two): shaft length", "foils/L/shaftLength"),
            row("L-foils: tip span", "foils/L/tipSpan"),
            row("L-foils: tip chord", "foils/L/tipChord"),
            row("V-foils (two): span", "foils/V/span"),
            row("V-foils: chord", "foils/V/chord"),
            row("V-foils: dihedral", "foils/V/dihedral", decimals=0),
            row("wing sail: area", "sail/area", decimals=1),
            row("wing sail: span", "sail/span", decimals=1),
            row("wing sail: centre of effort above the waterline", "sail/z", decimals=1)]
    return blocks + [para("The yacht the FMU models by default: the configuration inside the "
                          "FMU (resources/yacht.xml; docs/data.md gives the source of each value)."),
                     Table(["quantity", "value", "unit", "note"], rows)]


# ---------------------------------------------------------------------------
# the inputs: what cannot be used is left out, and the page says why


class Skipped(dict):
    """{file, relative to the results folder: why it was left out}."""

    def add(self, res, path, why):
        self.setdefault(str(pathlib.Path(path).relative_to(res)), why)


def json_input(res, path, skipped):
    """The JSON object of a file; None when it is missing (its section says
    so), or when it cannot be used: then `skipped` says why."""
    try:
        with open(path, encoding="utf-8") as f:
            d = json.load(f)
    except FileNotFoundError:
        return None
    except OSError as e:
        skipped.add(res, path, f"cannot be read: {e.strerror or e}")
        return None
    except UnicodeDecodeError:
        skipped.add(res, path, "not text (UTF-8)")
        return None
    except ValueError as e:
        skipped.add(res, path, f"not valid JSON, truncated? ({e})")
        return None
    if not isinstance(d, dict):
        skipped.add(res, path, f"not a JSON object (a {type(d).__name__})")
        return None
    return d


def table_input(res, path, skipped):
    """The rows of a CSV table as dicts of text; None when it cannot be read
    (`skipped` says why). Rows cut short (fewer fields than the header, as
    in a truncated file) are left out, and `skipped` says so."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        skipped.add(res, path, f"cannot be read: {e.strerror or e}")
        return None
    except (csv.Error, UnicodeDecodeError) as e:
        skipped.add(res, path, f"not a CSV table ({e})")
        return None
    whole = [r for r in rows if None not in r.values() and None not in r]
    if len(whole) < len(rows):
        cut = [i + 2 for i, r in enumerate(rows) if r not in whole]
        skipped.add(res, path, f"{len(rows) - len(whole)} of its {len(rows)} rows left out "
                               f"(line {', '.join(map(str, cut[:5]))}"
                               f"{' ...' if len(cut) > 5 else ''}: not as many fields as the "
                               f"header, truncated?)")
    return whole


def section_skipped(skipped):
    if not skipped:
        return []
    return [h(2, "Inputs left out", "inputs-left-out"),
            para("Files of the results folder that are there but could not be used: the "
                 "sections below go without them."),
            Table(["file", "why"], [[f, why] for f, why in sorted(skipped.items())])]


# ---------------------------------------------------------------------------
# the runs of the main job


def _metric_rows(m, units=None):
    rows = []
    for key, value in m.items():
        if isinstance(value, (dict, list)) or key in ("wall_time", "real_time_factor"):
            continue
        words, unit, _ = METRICS.get(key, (key, "", None))
        if units and key in units:
            unit = units[key]
        rows.append([words, cell(key, num(value)) if key in METRICS else fmt(num(value), ".4g"),
                     unit])
    return rows


def _rest_height(csv_path):
    """position.zRest of a run's CSV (G floating at rest), NaN without it."""
    try:
        with open(csv_path, newline="") as f:
            head = f.readline().strip().split(",")
            first = f.readline().strip().split(",")
        return num(first[head.index("position.zRest")])
    except (OSError, ValueError, IndexError):
        return NAN


def section_basic(res, placed, skipped):
    blocks = [h(2, "Straight run and free decays")]
    found = 0
    for name, title, what in BASIC:
        m = json_input(res, res / f"{name}.json", skipped)
        if m is None:
            continue
        found += 1
        units = {"amplitude": DECAY_UNITS[name]} if name in DECAY_UNITS else None
        rows = _metric_rows(m, units)
        rest = _rest_height(res / f"{name}.csv")
        if "heave_mean" in m and math.isfinite(rest):
            # heave as G's offset from its height floating at rest
            rows = [["mean heave from rest", fmt(num(m["heave_mean"]) - rest, ".4f"), "m"]
                    if r[0] == METRICS["heave_mean"][0] else r for r in rows]
        blocks += [h(3, title, name), para(what), Table(["quantity", "value", "unit"], rows)]
        if (res / f"{name}.png").is_file():
            blocks.append(image(f"{name}.png", f"{title}: heave from floating at rest, roll, "
                                               f"pitch and speed against time"))
            placed.add(f"{name}.png")
    if not found:
        blocks.append(para("(no results of the straight run or the decays in this folder)"))
    return blocks


def _maneuver_runs(res, skipped):
    turns, zigzags = [], []
    for path in sorted(res.glob("*.json")):
        m = json_input(res, path, skipped)
        if m is None or "rudder_deg" not in m:
            continue
        item = (path.stem, m, path.with_suffix(".csv"))
        (zigzags if "first_overshoot" in m else turns).append(item)
    key = lambda it: num(it[1].get("speed"))  # noqa: E731
    return sorted(turns, key=key), sorted(zigzags, key=key)


TURN_COLUMNS = ["froude_number", "speed", "advance_L", "tactical_diameter_L", "steady_diameter_L",
                "speed_loss", "roll_mean", "initial_turning_time"]
ZIGZAG_COLUMNS = ["froude_number", "speed", "first_overshoot", "second_overshoot",
                  "initial_turning_time", "time_to_check_yaw", "period"]


def section_maneuvers(res, placed, skipped, overlay=True):
    turns, zigzags = _maneuver_runs(res, skipped)
    blocks = [h(2, "Maneuvers"),
              para("Turning circles and zigzags through the C master, bare hull, the thrust of "
                   "the approach held from the execute (docs/maneuvers.md). The IMO MSC.137(76) "
                   "criteria are set beside each row as markers, within or beyond: they are "
                   "written for ships, not for a 13 m yacht.")]
    if not turns and not zigzags:
        return blocks + [para("(no maneuver results in this folder)")]
    if turns:
        rows = []
        for name, m, _ in turns:
            marks = imo_marks("turning-circle", m, num(m.get("rudder_deg")), NAN,
                              num(m.get("speed")), num(m.get("length")))
            rows.append([name, fmt(num(m.get("rudder_deg")), "g")]
                        + [cell(k, num(m.get(k))) for k in TURN_COLUMNS] + [mk for _, mk in marks])
        marks_head = [f"IMO {METRICS[k][0].replace(' / L', '')}" for k, _ in imo_marks(
            "turning-circle", {}, num(turns[0][1].get("rudder_deg")), NAN, 1.0, 1.0)]
        blocks += [h(3, "Turning circles across Froude numbers", "turning-circles"),
                   Table(["run", "rudder [deg]"] + [header(k) for k in TURN_COLUMNS] + marks_head,
                         rows, "lengths in boat lengths L; speed loss, roll and heave in the "
                               "steady turn (360-720 deg of heading change); initial turning "
                               "time to 10 deg")]
        if overlay:
            runs = []
            for name, m, path in turns:
                try:
                    runs.append((f"Fn {num(m.get('froude_number')):.2f}", read_csv(str(path)), m))
                except FileNotFoundError:
                    continue
                except (OSError, ValueError, csv.Error, UnicodeDecodeError) as e:
                    why = e.strerror if isinstance(e, OSError) else e
                    skipped.add(res, path, f"left out of the overlay of the turning circles: "
                                           f"cannot be read as a time series ({why})")
            plots.turning_overlay(runs, res / OVERLAY)
        if (res / OVERLAY).is_file():
            blocks.append(image(OVERLAY, "trajectories of G from the execute, in boat lengths, "
                                         "light to dark with the Froude number"))
            placed.add(OVERLAY)
    if zigzags:
        rows = []
        for name, m, _ in zigzags:
            rd, hd = num(m.get("rudder_deg")), num(m.get("heading_deg"))
            marks = dict(imo_marks("zigzag", m, rd, hd, num(m.get("speed")), num(m.get("length"))))
            rows.append([name, f"{fmt(rd, 'g')}/{fmt(hd, 'g')}"]
                        + [cell(k, num(m.get(k))) for k in ZIGZAG_COLUMNS]
                        + [marks.get("first_overshoot", "no criterion"),
                           marks.get("second_overshoot", "no criterion")])
        blocks += [h(3, "Zigzags"),
                   Table(["run", "rudder / heading [deg]"] + [header(k) for k in ZIGZAG_COLUMNS]
                         + ["IMO first overshoot", "IMO second overshoot"], rows,
                         "overshoots beyond the checking heading; times from the execute")]
    blocks.append(h(3, "Each run: trajectory and time series", "maneuver-runs"))
    for name, _, _ in turns + zigzags:
        if (res / f"{name}.png").is_file():
            blocks.append(image(f"{name}.png", f"{name}: trajectory with the execute, advance "
                                               f"and tactical diameter or the reversals; heading, "
                                               f"rudder, roll, heave, speed"))
            placed.add(f"{name}.png")
    return blocks


# ---------------------------------------------------------------------------
# the foil studies: tables in words, plots, the paper's findings beside

CONFIG_WORDS = {"bare": "bare hull", "L": "L-foils", "V": "V-foils"}
PROP_WORDS = {"speed": "prescribed speed", "thrust": "constant thrust",
              "sail": "wing sail", "speed-no-wind": "prescribed speed, no wind"}

# study: (title, [(CSV column, header, decimals or None for text)], [(plot, caption)])
STUDIES = [
    ("turning", "Turning circles of the bare hull, L- and V-foils (paper Figs. 6-8)", [
        ("config", "configuration", None), ("propulsion", "propulsion", None),
        ("Fn", "Froude number", 2), ("U0", "approach speed [m/s]", 2),
        ("advance_L", "advance / L", 2), ("tactical_diameter_L", "tactical diameter / L", 2),
        ("speed_loss", "speed loss", 3), ("roll_mean", "mean roll [deg]", 2),
        ("elevation", "hull elevation [m]", 3), ("wetted_ratio", "wetted surface / at rest", 2),
        ("foiling", "foiling", None), ("status", "status", None)], [
        ("turning-diameters.png", "advance and tactical diameter / L against Fn (Fig. 6)"),
        ("turning-elevation.png", "elevation of the hull in the steady turn (Fig. 7)"),
        ("turning-roll.png", "mean roll in the steady turn (Fig. 8)")]),
    ("phase", "Roll phase planes of the turning circles (paper Table 3)", [
        ("config", "configuration", None), ("propulsion", "propulsion", None),
        ("Fn", "Froude number", 2), ("classification", "classification", None),
        ("amp_roll", "roll half range [deg]", 3), ("ratio", "last / first third amplitude", 2),
        ("status", "status", None)], [
        ("phase-roll-speed.png", "roll against roll rate, prescribed speed"),
        ("phase-roll-thrust.png", "roll against roll rate, constant thrust")]),
    ("zigzag", "Zigzag 20/20 at 15 kn, bare hull and L-foils (paper Figs. 10-11)", [
        ("config", "configuration", None), ("propulsion", "propulsion", None),
        ("first_overshoot", "first overshoot [deg]", 2),
        ("paper_first_overshoot", "paper's first overshoot [deg]", 1),
        ("second_overshoot", "second overshoot [deg]", 2), ("period", "period [s]", 2),
        ("heave_amplitude", "heave half range [m]", 3), ("heave_class", "heave phase plane", None),
        ("status", "status", None)], [
        ("zigzag-timeseries.png", "heading change and rudder against time (Fig. 10)"),
        ("zigzag-heave-phase.png", "heave against heave rate (Fig. 11)")]),
    ("trudder", "T-rudder tow test (paper Fig. 16)", [
        ("tfoil_deg", "T-foil angle [deg]", 1), ("U", "tow speed [m/s]", 1),
        ("pitch_mean", "induced pitch [deg]", 3), ("pitch_minus_angle0", "pitch over 0 deg [deg]", 3),
        ("status", "status", None)], [
        ("trudder-pitch.png", "induced pitch against tow speed, with the fits")]),
    ("sailing", "Zigzag 10/10 under the wing (paper Fig. 12)", [
        ("propulsion", "propulsion", None), ("rake_control", "active rake control", None),
        ("downwind_overshoot", "downwind overshoot [deg]", 2),
        ("upwind_overshoot", "upwind overshoot [deg]", 2), ("speed_mean", "mean speed [m/s]", 2),
        ("roll_mean", "mean roll [deg]", 2), ("status", "status", None)], [
        ("sailing-timeseries.png", "heading, rudder, roll and rake against time (Fig. 12)")]),
    ("seaway", "Course keeping in quartering waves (paper Figs. 13-14)", [
        ("propulsion", "propulsion", None), ("rake_control", "active rake control", None),
        ("pitch_amplitude", "pitch half range [deg]", 3), ("roll_amplitude", "roll half range [deg]", 3),
        ("yaw_amplitude", "yaw half range [deg]", 3), ("heave_amplitude", "heave half range [m]", 3),
        ("course_kept", "course kept", None), ("status", "status", None)], [
        ("seaway-phase.png", "roll, pitch and yaw against their rates (Figs. 13-14)")]),
]
STUDY_ZIGZAG = {"zigzag": (20.0, 20.0)}


def _text(col, v):
    if col == "config":
        return CONFIG_WORDS.get(v, v)
    if col == "propulsion":
        return PROP_WORDS.get(v, v)
    if v in ("true", "false"):
        return "yes" if v == "true" else "no"
    return v or "n/a"


def _rows_where(rows, **kw):
    return [r for r in rows if all(r.get(k) == v for k, v in kw.items()) and r.get("status") == "ok"]


def _extreme(rows, key, f=max):
    vals = [abs(num(r.get(key))) for r in rows if math.isfinite(num(r.get(key)))]
    return f(vals) if vals else NAN


def findings(study, rows, data):
    """[(the paper's finding, these results, agrees?)] of one study, worked
    out from its CSV rows (and, for the tow test, its fit table)."""
    out = []
    if study == "turning":
        sp = [r for r in rows if r.get("propulsion") == "speed" and r.get("status") == "ok"]
        ad, td = _extreme(sp, "advance_L"), _extreme(sp, "tactical_diameter_L")
        lim = imo.limits("turning-circle", 35.0)
        out.append(("all turns within the IMO markers (advance <= 4.5 L, tactical diameter <= 5 L)",
                    f"largest advance {fmt(ad, '.2f')} L, tactical diameter {fmt(td, '.2f')} L",
                    ad <= lim.get("imo_advance_max_L", NAN) and td <= lim.get("imo_tactical_diameter_max_L", NAN)))

        def td_of(cfg, low):
            return {num(r["Fn"]): num(r["tactical_diameter_L"]) for r in sp
                    if r["config"] == cfg and (num(r["U0"]) <= 5.0) == low}
        bare_lo, l_lo = td_of("bare", True), td_of("L", True)
        common = sorted(set(bare_lo) & set(l_lo))
        if common:
            ok = all(l_lo[f] < bare_lo[f] for f in common)
            out.append(("L-foils turn tighter than the bare hull up to 5 m/s",
                        f"tactical diameter L-foils {fmt(min(l_lo[f] for f in common), '.2f')}-"
                        f"{fmt(max(l_lo[f] for f in common), '.2f')} L against bare "
                        f"{fmt(min(bare_lo[f] for f in common), '.2f')}-"
                        f"{fmt(max(bare_lo[f] for f in common), '.2f')} L", ok))
        bare_hi, v_hi = td_of("bare", False), td_of("V", False)
        common = sorted(set(bare_hi) & set(v_hi))
        if common:
            better = [f for f in common if v_hi[f] < bare_hi[f]]
            out.append(("V-foils turn tighter than the bare hull beyond 5 m/s",
                        f"tighter at Fn {', '.join(fmt(f, 'g') for f in better) or 'none'} of "
                        f"{', '.join(fmt(f, 'g') for f in common)}", len(better) == len(common)))
        roll = _extreme([r for r in rows if r.get("status") == "ok"], "roll_mean")
        out.append(("mean roll in the turn below 6 deg in every configuration",
                    f"largest mean roll {fmt(roll, '.2f')} deg", roll < 6.0))
    elif study == "phase":
        bare = [r for r in rows if r.get("config") == "bare" and r.get("status") == "ok"]
        foci = sum(r.get("classification") == "stable focus" for r in bare)
        out.append(("the bare hull's roll settles to a stable focus", f"{foci} of {len(bare)} bare-hull "
                    "turns a stable focus", bool(bare) and foci == len(bare)))
        cycles = [r for r in rows if r.get("config") in ("L", "V")
                  and r.get("classification") == "stable limit cycle"]
        out.append(("the foils bring stable limit cycles at speed",
                    f"{len(cycles)} foiled turns in a limit cycle", bool(cycles)))
    elif study == "zigzag":
        for cfg, paper in (("bare", 0.5), ("L", 4.7)):
            r = next(iter(_rows_where(rows, config=cfg, propulsion="speed")), None)
            if r is not None:
                out.append((f"first overshoot about {paper:g} deg ({CONFIG_WORDS[cfg]}, 20/20 at 15 kn)",
                            f"{fmt(num(r['first_overshoot']), '.2f')} deg", None))
        b = next(iter(_rows_where(rows, config="bare", propulsion="speed")), None)
        lf = next(iter(_rows_where(rows, config="L", propulsion="speed")), None)
        if b is not None and lf is not None:
            out.append(("the L-foils overshoot more than the bare hull",
                        f"{fmt(num(lf['first_overshoot']), '.2f')} against "
                        f"{fmt(num(b['first_overshoot']), '.2f')} deg",
                        num(lf["first_overshoot"]) > num(b["first_overshoot"])))
    elif study == "trudder":
        fits = data.get("trudder-fit") or []
        c2 = [(num(f["tfoil_deg"]), num(f["c2"])) for f in fits if math.isfinite(num(f["c2"]))]
        if c2:
            grows = all(b[1] > a[1] for a, b in zip(c2, c2[1:])) and all(c > 0 for _, c in c2)
            out.append(("induced pitch grows linear + quadratic with speed, more with the T-foil angle",
                        "quadratic terms " + ", ".join(f"{c:.4f}" for _, c in c2)
                        + " deg/(m/s)^2 for " + ", ".join(f"{a:g}" for a, _ in c2) + " deg", grows))
    elif study == "sailing":
        on = next(iter(_rows_where(rows, propulsion="sail", rake_control="true")), None)
        off = next(iter(_rows_where(rows, propulsion="sail", rake_control="false")), None)
        if on is not None and off is not None:
            a, b = num(on["downwind_overshoot"]), num(off["downwind_overshoot"])
            out.append(("overshoots larger with active rake control",
                        f"downwind {fmt(a, '.2f')} against {fmt(b, '.2f')} deg", a > b))
            out.append(("downwind overshoot up to about 2 deg",
                        f"{fmt(a, '.2f')} deg with rake control", a <= 2.5))
    elif study == "seaway":
        ratio = data.get("seaway-ratio") or []
        r = next((x for x in ratio if x.get("propulsion") == "speed-no-wind"), None)
        if r is not None:
            p = num(r["pitch_ratio"])
            out.append(("active rake control about halves the pitch amplitude",
                        f"pitch amplitude ratio {fmt(p, '.2f')} (prescribed speed, no wind)",
                        0.35 <= p <= 0.65))
        r = next((x for x in ratio if x.get("propulsion") == "sail"), None)
        if r is not None:
            out.append(("roll and yaw amplitudes grow with it",
                        f"roll {fmt(num(r['roll_ratio']), '.2f')}, yaw {fmt(num(r['yaw_ratio']), '.2f')} "
                        "(under the wing)", num(r["roll_ratio"]) > 1 and num(r["yaw_ratio"]) > 1))
    return out


def section_studies(res, placed, skipped):
    sdir = res / "studies"
    blocks = [h(2, "Foil studies"),
              para("The paper's studies through the C master (foilcat_analysis.studies; "
                   "docs/foil-studies.md discusses them point by point). Each table shows the "
                   "main columns of studies/STUDY.csv, which has them all; the paper's findings "
                   "are set beside these results below each study.")]
    if not sdir.is_dir():
        return blocks + [para("(no studies/ folder)")]
    data = {p.stem: table_input(res, p, skipped) for p in sorted(sdir.glob("*.csv"))}
    for study, title, columns, pngs in STUDIES:
        rows = data.get(study)
        if rows is None:
            continue
        blocks.append(h(3, title, f"study-{study}"))
        shown = [(c, t, d) for c, t, d in columns if rows and c in rows[0]]
        body = []
        for r in rows:
            line = [fmt(num(r[c]), f".{d}f") if d is not None else _text(c, r[c])
                    for c, _, d in shown]
            if study == "turning":
                line += [mk for _, mk in imo_marks("turning-circle", r, 35.0, NAN, num(r.get("U0")),
                                                   NAN)]
            body.append(line)
        heads = [t for _, t, _ in shown]
        if study == "turning" and rows:
            heads += ["IMO advance", "IMO tactical diameter"]
        blocks.append(Table(heads, body, f"studies/{study}.csv"))
        found = findings(study, rows, data)
        if found:
            blocks.append(Table(["the paper's finding", "these results", "agrees"],
                                [[f, res_, "yes" if ok else ("no" if ok is not None else "compare")]
                                 for f, res_, ok in found], "beside the paper"))
        for fname, caption in pngs:
            if (sdir / fname).is_file():
                blocks.append(image(f"studies/{fname}", caption))
                placed.add(f"studies/{fname}")
    return blocks


POLAR = "polar.png"
POLAR_COLUMNS = [("tws", "TWS [m/s]", ".2f"), ("twa", "TWA [deg]", ".0f"),
                 ("speed", "speed [m/s]", ".2f"), ("vmg", "VMG [m/s]", ".2f"),
                 ("roll", "heel [deg]", ".2f"), ("leeway", "leeway [deg]", ".2f"),
                 ("pitch", "pitch [deg]", ".2f"), ("rideHeight", "ride height [m]", ".3f"),
                 ("wettedSurface_ratio", "S/S0", ".3f"), ("foiling", "foiling", None),
                 ("rudder", "rudder [deg]", ".2f"), ("rake", "rake [deg]", ".2f"),
                 ("wing", "wing [deg]", ".1f"), ("apparentWindSpeed", "AWS [m/s]", ".2f"),
                 ("apparentWindAngle", "AWA [deg]", ".1f"), ("time", "time to steady [s]", ".1f"),
                 ("converged", "converged", None)]


def section_polar(res, placed, skipped):
    """The velocity polar of polar.json (`foilcat polar --json`), if any."""
    doc = json_input(res, res / "polar.json", skipped)
    if doc is None:
        return []
    if not isinstance(doc.get("points"), list):
        skipped.add(res, res / "polar.json", "no list of points")
        return []
    pts = doc["points"]
    blocks = [h(2, "Velocity polar"),
              para("`foilcat polar` (docs/polars.md): each point a fresh run on starboard tack "
                   "under the wing, heading, ride-height and pitch controllers, the crew on the "
                   "windward hull, from 0.667 TWS until steady (over the last 10 s the ranges of "
                   "speed below 1 %, heel below 0.5 deg, ride height below 0.02 m) or 180 s; "
                   "the values are the means over that window. Heel and leeway are signed as "
                   "roll and drift: negative heel and positive leeway are to leeward (port) on "
                   "starboard tack.")]
    plots.plot_polar(pts, res / POLAR, "velocity polar (foilcat polar)")
    blocks.append(image(POLAR, "boat speed against the true wind angle, one curve per true wind "
                               "speed; filled: foiling (S/S0 < 0.05); ringed: the best VMG upwind "
                               "and downwind"))
    placed.add(POLAR)
    rows = [[fmt(p.get(k)) if d is None else fmt(num(p.get(k)), d) for k, _, d in POLAR_COLUMNS]
            for p in pts]
    blocks.append(Table([t for _, t, _ in POLAR_COLUMNS], rows, "polar.json, polar.csv"))
    notes = []
    for tws in sorted({num(p["tws"]) for p in pts}):
        best = plots.best_vmg([p for p in pts if num(p["tws"]) == tws])
        notes += [f"TWS {tws:.2f} m/s: best {w} VMG {abs(num(p['vmg'])):.2f} m/s at TWA "
                  f"{num(p['twa']):.0f} deg" for w, p in best.items()]
    bad = [f"TWA {num(p['twa']):.0f} deg in TWS {num(p['tws']):.2f} m/s: {p.get('reason', '')}"
           for p in pts if not p.get("converged")]
    if notes:
        blocks.append(para("; ".join(notes) + "."))
    if bad:
        blocks.append(para("Not converged: " + "; ".join(bad) + "."))
    return blocks


def section_other(res, placed):
    others = sorted(str(p.relative_to(res)) for d in (res, res / "studies") if d.is_dir()
                    for p in d.glob("*.png"))
    others = [p for p in others if p not in placed]
    if not others:
        return []
    blocks = [h(2, "Other plots"), para("Plots of this folder that no section above places.")]
    for p in others:
        blocks.append(image(p, p))
        placed.add(p)
    return blocks


def section_files(res):
    files = sorted(str(p.relative_to(res)) for d in (res, res / "studies") if d.is_dir()
                   for p in list(d.glob("*.csv")) + list(d.glob("*.json")))
    if not files:
        return []
    return [h(2, "Data files"),
            para("Time series (time and every FMU output, SI units, angles in rad) and tables "
                 "as CSV, metrics as JSON; each run of the studies in studies/runs/."),
            links(files, "Files:")]


def build(res, fmu, overlay=True, skipped=None):
    """The page's blocks and the plots placed; the inputs left out go to
    `skipped` (a Skipped) and to a section after the provenance."""
    placed = set()
    skipped = Skipped() if skipped is None else skipped
    body = (section_particulars(fmu) + section_basic(res, placed, skipped)
            + section_maneuvers(res, placed, skipped, overlay)
            + section_polar(res, placed, skipped)
            + section_studies(res, placed, skipped))
    body += section_other(res, placed) + section_files(res)
    return section_provenance(res, fmu) + section_skipped(skipped) + body, placed


def write_pages(res, pages):
    """Writes {name: text} into `res`, all renamed only once every one is
    complete (files.replaced_together); raises OSError with the file's name
    in `filename`, leaving the older pages as they were."""
    for name in pages:
        if os.path.isdir(res / name):
            raise IsADirectoryError(21, "it is a folder", str(res / name))
    with replaced_together([res / n for n in pages], "w", encoding="utf-8") as files:
        for f, (name, text) in zip(files, pages.items()):
            try:
                f.write(text)
                f.flush()
            except OSError as e:
                e.filename = str(res / name)
                raise


def main(argv=None):
    p = argparse.ArgumentParser(prog="foilcat-analysis report", description=__doc__.split("\n\n")[0])
    p.add_argument("results", nargs="?", default=str(ROOT / "results"),
                   help="the results folder (default results/)")
    p.add_argument("--fmu", default=None, help="the FMU of the results (default: the build's)")
    p.add_argument("--no-overlay", action="store_true",
                   help="do not draw turning-circles.png (use the one there, if any)")
    a = p.parse_args(argv)
    res = pathlib.Path(a.results)
    if not res.is_dir():
        print(f"report: no results folder {res} (run tools/main.sh)", file=sys.stderr)
        return 1
    skipped = Skipped()
    try:
        blocks, placed = build(res, a.fmu or default_fmu(), overlay=not a.no_overlay,
                               skipped=skipped)
    except OSError as e:  # the overlay plot
        print(f"report: cannot write '{e.filename}': {e.strerror or e} (the previous pages "
              f"left as they were)", file=sys.stderr)
        return 3
    for f, why in sorted(skipped.items()):
        print(f"report: skipped {res / f}: {why}", file=sys.stderr)
    title = "foilcat results"
    try:
        write_pages(res, {"report.md": render_md(blocks, title) + "\n",
                          "report.html": render_html(blocks, title)})
    except OSError as e:
        print(f"report: cannot write '{e.filename}': {e.strerror or e} (report.html and "
              f"report.md left as they were)", file=sys.stderr)
        return 3
    print(f"report: {res / 'report.html'} and report.md: {len(placed)} plots"
          + (f", {len(skipped)} inputs left out" if skipped else ""))
    return 0

"""The report page (foilcat_analysis.report) on a small synthetic results
folder and the FMU under test: provenance and principal particulars, tables
in words with units and values rounded (no code identifiers, no "-0.00", no
5.13e-14), the IMO markers of docs/imo-criteria.csv worked out by hand, every
PNG placed, the data files as links; and the page as headless Chromium draws
it: every image loads and no section is empty, and the check fails on a
broken image and on an empty section."""

import html
import html.parser
import json
import math
import re
import resource
import shutil
import subprocess

import numpy as np
import pytest

from foilcat_analysis import plots
from foilcat_analysis import report as rp
from fmuhelp import ANALYSIS

L = 7.3  # the synthetic runs' reference length (not the yacht's)
CHROMIUM = shutil.which("chromium-headless-shell")


def circle_csv(path, radius, u=5.0, te=20.0, step=0.5, stop=60.0):
    """A straight approach along x, then a circle to port of `radius`; heave
    1 cm above the height at rest."""
    lines = ["time,position.x,position.y,position.z,position.zRest,attitude.roll,"
             "attitude.pitch,attitude.yaw,speed,yacht.length"]
    for k in range(int(stop / step) + 1):
        t = k * step
        if t <= te:
            x, y, psi = u * t, 0.0, 0.0
        else:
            psi = u * (t - te) / radius
            x = u * te + radius * math.sin(psi)
            y = radius * (1.0 - math.cos(psi))
        lines.append(f"{t!r},{x!r},{y!r},1.91,1.9,0.0,0.001,{psi!r},{u!r},{L!r}")
    path.write_text("\n".join(lines) + "\n")


def turning(advance_L, td_L, speed):
    return {"rudder_deg": 35, "speed": speed, "execute_time": 20.0, "length": L,
            "froude_number": speed / math.sqrt(9.81 * L), "advance_L": advance_L,
            "tactical_diameter_L": td_L, "steady_diameter_L": td_L, "speed_loss": -1.3e-14,
            "roll_mean": -0.0001, "initial_turning_time": 1.0, "imo_advance_max_L": 4.5,
            "imo_tactical_diameter_max_L": 5}


STUDY_TURNING = ("config,propulsion,Fn,U0,status,advance_L,tactical_diameter_L,speed_loss,"
                 "roll_mean,elevation,wetted_ratio,foiling\n"
                 "bare,speed,0.5,5.74,ok,1.7,2.2,-5.13e-14,-0.2,0.001,1.0,false\n"
                 "L,speed,0.5,5.74,ok,4.6,5.1,0.01,0.2,0.3,0.1,true\n")
STUDY_ZIGZAG = ("config,propulsion,U0,status,first_overshoot,paper_first_overshoot,"
                "second_overshoot,period,heave_amplitude,heave_class\n"
                "bare,speed,7.717,ok,7.47,0.5,7.40,8.1,0.002,stable limit cycle\n"
                "L,speed,7.717,ok,26.0,4.7,10.38,7.7,0.19,stable limit cycle\n")


@pytest.fixture
def results(tmp_path):
    res = tmp_path / "results"
    res.mkdir()
    (res / "straight.json").write_text(json.dumps(
        {"speed_mean": 5.000012, "x_final": 300.0, "roll_mean": -2.1e-15, "wall_time": 0.6}))
    circle_csv(res / "straight.csv", 1e9)
    plots.plot_timeseries(str(res / "straight.csv"))
    (res / "decay-roll.json").write_text(json.dumps({"period": 1.16, "damping_ratio": 0.2}))
    # two turning circles: A within both markers, B beyond both
    for name, m, radius in (("turning-circle-A", turning(1.7, 2.2, 5.0), 15.0),
                            ("turning-circle-B", turning(4.8, 5.3, 8.0), 36.0)):
        (res / f"{name}.json").write_text(json.dumps(m))
        circle_csv(res / f"{name}.csv", radius, m["speed"])
    plots.main_maneuvers(["turning-circle", str(res / "turning-circle-A.csv")])
    # zigzags: 10/10 at U0 = L/20 (L/U0 = 20 s: limits 5 + 0.5*20 = 15 and
    # 17.5 + 0.75*20 = 32.5 deg, from the table, not in the JSON); 20/20
    (res / "zigzag-10-10.json").write_text(json.dumps(
        {"rudder_deg": 10, "heading_deg": 10, "speed": L / 20.0, "length": L,
         "first_overshoot": 16.0, "second_overshoot": 30.0, "initial_turning_time": 3.0,
         "time_to_check_yaw": 1.0, "period": 20.0}))
    (res / "zigzag-20-20.json").write_text(json.dumps(
        {"rudder_deg": -20, "heading_deg": 20, "speed": 7.717, "length": L,
         "first_overshoot": 7.6, "second_overshoot": 7.6, "imo_first_overshoot_max": 25}))
    shutil.copy(res / "straight.png", res / "something-else.png")
    st = res / "studies"
    st.mkdir()
    (st / "turning.csv").write_text(STUDY_TURNING)
    (st / "zigzag.csv").write_text(STUDY_ZIGZAG)
    shutil.copy(res / "straight.png", st / "turning-diameters.png")
    (st / "runs").mkdir()
    shutil.copy(res / "straight.png", st / "runs" / "not-this-one.png")
    return res


class Page(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.images, self.links, self.heads, self.cells, self.row, self.stack = [], [], [], [], None, []
        self.cell = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag not in ("img", "meta"):
            self.stack.append(tag)
        if tag == "img":
            self.images.append(a["src"])
        elif tag == "a":
            self.links.append(a["href"])
        elif tag == "tr":
            self.row = []
            self.cells.append(self.row)
        elif tag in ("td", "th"):
            self.cell = [tag, a.get("class", ""), ""]
            self.row.append(self.cell)

    def handle_endtag(self, tag):
        assert self.stack and self.stack[-1] == tag, f"unbalanced </{tag}> in {self.stack}"
        self.stack.pop()
        if tag in ("td", "th"):
            self.cell = None

    def handle_data(self, data):
        if self.cell is not None:
            self.cell[2] += data


def build(results, fmu_path):
    r = subprocess.run(ANALYSIS + ["report", str(results), "--fmu", fmu_path],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    p = Page()
    p.feed((results / "report.html").read_text())
    assert p.stack == []  # every element closed
    return p


def test_report_page(results, fmu_path, model_description):
    p = build(results, fmu_path)
    page = (results / "report.html").read_text()
    md = (results / "report.md").read_text()
    # provenance and particulars
    assert model_description.guid in page
    for text in ("commit", "FMU GUID", "solver", "relative tolerance", "report written",
                 "length overall LOA", "displacement (hull, wing and crew)", "2370",
                 "rudders: chord", "0.22", "wing sail: area"):
        assert text in page and text in md, text
    # every PNG of the folder and of studies/ (not runs/), and the overlay it drew
    pngs = sorted(str(q.relative_to(results)) for d in (results, results / "studies")
                  for q in d.glob("*.png"))
    assert rp.OVERLAY in pngs and sorted(p.images) == pngs
    assert "not-this-one" not in page
    # the data files as links
    for f in ("straight.csv", "turning-circle-A.json", "studies/turning.csv"):
        assert f in p.links, f
    # headers in words with units, no code identifiers; values rounded
    heads = [c[2] for row in p.cells for c in row if c[0] == "th"]
    assert heads and not [h for h in heads if "_" in h], heads
    assert "advance / L" in heads and "approach speed U0 [m/s]" in heads
    values = [c[2] for row in p.cells for c in row if c[0] == "td"]
    assert not [v for v in values if re.fullmatch(r"-0(\.0*)?", v)], "a -0"
    # (a number in e-notation; the FMU's GUID, hexadecimal, is no number)
    assert not [v for v in values if re.search(r"\de-\d", v) and not re.fullmatch(r"\{[0-9a-f-]+\}", v)], \
        "an e-notation"
    # the IMO markers per row
    def row(first):
        return next(r for r in p.cells if r and r[0][2] == first)

    def marks(cells):
        return [(cls, text) for _, cls, text in cells if cls in ("within", "beyond")]

    assert marks(row("turning-circle-A")) == [("within", "within (<= 4.5)"), ("within", "within (<= 5)")]
    assert marks(row("turning-circle-B")) == [("beyond", "beyond (<= 4.5)"), ("beyond", "beyond (<= 5)")]
    assert marks(row("zigzag-10-10")) == [("beyond", "beyond (<= 15)"), ("within", "within (<= 32.5)")]
    assert marks(row("zigzag-20-20")) == [("within", "within (<= 25)")]  # starboard first
    study = [r for r in p.cells if r and r[0][2] in ("bare hull", "L-foils")]
    assert [marks(c) for c in study][:2] == [
        [("within", "within (<= 4.5)"), ("within", "within (<= 5)")],
        [("beyond", "beyond (<= 4.5)"), ("beyond", "beyond (<= 5)")]]
    # the paper's findings beside the results
    assert "the paper's finding" in heads
    assert "first overshoot about 4.7 deg (L-foils, 20/20 at 15 kn)" in page
    # no headline count of IMO passes
    assert "IMO markers:" not in page


def test_imo_marks():
    """The limits of docs/imo-criteria.csv worked out by hand."""
    t = dict(rp.imo_marks("turning-circle", {"advance_L": 4.5, "tactical_diameter_L": 5.01},
                          35, math.nan, 5.0, 13.45))
    assert t["advance_L"].status == rp.WITHIN  # at the limit: within
    assert t["tactical_diameter_L"].status == rp.BEYOND
    # 10/10, L/U0 < 10 s: 10 and 25 deg
    z = dict(rp.imo_marks("zigzag", {"first_overshoot": 10.5, "second_overshoot": 24.0},
                          10, 10, 5.0, 13.45))
    assert (z["first_overshoot"].limit, z["first_overshoot"].status) == (10.0, rp.BEYOND)
    assert (z["second_overshoot"].limit, z["second_overshoot"].status) == (25.0, rp.WITHIN)
    # 10/10, L/U0 = 40 s: 20 and 40 deg
    z = dict(rp.imo_marks("zigzag", {"first_overshoot": 19.0, "second_overshoot": 41.0},
                          -10, 10, 13.45 / 40, 13.45))
    assert (z["first_overshoot"].limit, z["first_overshoot"].status) == (20.0, rp.WITHIN)
    assert (z["second_overshoot"].limit, z["second_overshoot"].status) == (40.0, rp.BEYOND)
    # 20/20: the first only, 25 deg; no L: still (no L/U0 bound)
    z = dict(rp.imo_marks("zigzag", {"first_overshoot": 26.0}, 20, 20, 7.7, math.nan))
    assert list(z) == ["first_overshoot"] and z["first_overshoot"].status == rp.BEYOND
    assert rp.Mark(None, 25.0).status == rp.NONE and rp.Mark(math.nan, 25.0).status == rp.NONE


# ---------------------------------------------------------------------------
# the page as a browser draws it

CHECK = """<script>window.addEventListener('load', () => {
  for (const i of document.images)
    i.setAttribute('data-loaded', i.complete && i.naturalWidth > 0 ? 'yes' : 'no');
  for (const s of document.querySelectorAll('section')) {
    const body = [...s.children].filter(e => !/^H[1-6]$/.test(e.tagName));
    const filled = body.filter(e => e.innerText.trim() !== '' || e.querySelector('img'));
    s.setAttribute('data-content', String(filled.length));
  }
  document.body.setAttribute('data-height', String(document.documentElement.scrollHeight));
});</script>"""


def browser_check(page):
    """Loads `page` (report.html, with the check script added to a copy
    beside it) in headless Chromium: (broken images, empty sections, the
    full-page screenshot as an array). Raises AssertionError on neither."""
    probe = page.with_name("report-check.html")
    probe.write_text(page.read_text().replace("</body>", CHECK + "</body>"))
    base = [CHROMIUM, "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
            "--allow-file-access-from-files", "--virtual-time-budget=10000"]
    dom = subprocess.run(base + ["--dump-dom", probe.as_uri()], capture_output=True, text=True,
                         timeout=120).stdout
    assert 'data-height="' in dom, "the page did not load"
    broken = re.findall(r'<img src="([^"]*)"[^>]*data-loaded="no"', dom)
    empty = re.findall(r'<section id="([^"]*)"[^>]*data-content="0"', dom)
    height = int(re.search(r'data-height="(\d+)"', dom).group(1))
    shot = page.with_name("report-screenshot.png")
    subprocess.run(base + [f"--screenshot={shot}", f"--window-size=1300,{min(height, 30000)}",
                           probe.as_uri()], capture_output=True, timeout=120, check=True)
    from PIL import Image

    image = np.asarray(Image.open(shot).convert("L"))
    probe.unlink()
    return broken, empty, image


@pytest.mark.skipif(CHROMIUM is None, reason="chromium-headless-shell (tools/setup.sh installs it)")
def test_report_in_a_browser(results, fmu_path):
    build(results, fmu_path)
    page = results / "report.html"
    broken, empty, image = browser_check(page)
    assert not broken, f"images that do not load: {broken}"
    assert not empty, f"empty sections: {empty}"
    # the screenshot is the page: tall, and drawn (text, tables, plots), not blank
    assert image.shape[0] > 2000 and image.shape[1] == 1300
    rows_drawn = np.mean(image.min(axis=1) < 128)
    assert rows_drawn > 0.3, f"only {rows_drawn:.0%} of the screenshot's rows hold anything"
    # and the check can fail: a broken image, an empty section
    (results / "straight.png").unlink()
    text = page.read_text()
    page.write_text(text.replace('<section id="provenance">',
                                 '<section id="provenance"><h2>x</h2></section>'
                                 '<section id="nothing"><h2>nothing</h2></section>'
                                 '<section id="provenance">'))
    broken, empty, _ = browser_check(page)
    assert broken == ["straight.png"] and empty == ["provenance", "nothing"]


def test_inputs_left_out_are_named(results, fmu_path):
    """A truncated JSON, a JSON that is no object, a time series and a study
    table cut short: each left out, named with the reason on stderr and in
    the section "Inputs left out" of both pages; the rest of the page is
    there."""
    (results / "turning-circle-C.json").write_text('{"rudder_deg": 35, "speed": 5.')
    (results / "decay-heave.json").write_text("[1, 2]")
    csv_b = results / "turning-circle-B.csv"
    csv_b.write_text(csv_b.read_text()[:300])  # a row cut in the middle
    zz = results / "studies" / "zigzag.csv"
    zz.write_text(zz.read_text().rstrip("\n").rsplit(",", 4)[0] + "\n")
    r = subprocess.run(ANALYSIS + ["report", str(results), "--fmu", fmu_path],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "1 of its 2 rows left out (line 3" in r.stderr, r.stderr
    expect = {"turning-circle-C.json": "not valid JSON, truncated?",
              "decay-heave.json": "not a JSON object (a list)",
              "turning-circle-B.csv": "left out of the overlay of the turning circles",
              "studies/zigzag.csv": "1 of its 2 rows left out"}
    page = (results / "report.html").read_text()
    md = (results / "report.md").read_text()
    for f, why in expect.items():
        assert f"report: skipped {results / f}: {why}" in r.stderr, r.stderr
        assert why in html.unescape(page) and why in md, why
    assert "Inputs left out" in page and "Inputs left out" in md
    assert "4 inputs left out" in r.stdout
    # the rest is there: the other runs, the study's whole row
    assert "turning-circle-A" in page and "first overshoot about 0.5 deg" in page


def test_pages_written_together_or_not_at_all(results, fmu_path):
    """The second report of a folder fails to write (a file size limit that
    report.md fits in and report.html does not): status 3, a message naming
    the file and the reason, no traceback, both older pages as they were
    and no temporary file left; a folder where a page goes is refused the
    same way."""
    cmd = ANALYSIS + ["report", str(results), "--fmu", fmu_path]
    assert subprocess.run(cmd, capture_output=True, timeout=300).returncode == 0
    old = {n: (results / n).read_bytes() for n in ("report.md", "report.html")}
    assert len(old["report.md"]) + 4096 < len(old["report.html"])
    (results / "zigzag-10-10.json").unlink()  # the new pages would differ
    limit = len(old["report.md"]) + 2048

    def small_files():
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    r = subprocess.run(cmd + ["--no-overlay"], capture_output=True, text=True, timeout=300,
                       preexec_fn=small_files)
    assert r.returncode == 3, r.stderr
    assert f"report: cannot write '{results / 'report.html'}': File too large" in r.stderr
    assert "Traceback" not in r.stderr, r.stderr
    assert {n: (results / n).read_bytes() for n in old} == old
    assert not [p.name for p in results.iterdir() if p.name.endswith(".tmp")]
    (results / "report.md").unlink()
    (results / "report.md").mkdir()
    r = subprocess.run(cmd + ["--no-overlay"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 3 and "report.md': it is a folder" in r.stderr, r.stderr
    assert (results / "report.html").read_bytes() == old["report.html"]

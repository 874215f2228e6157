"""The velocity polar (docs/polars.md): `foilcat polar` of the C master and
the same points through the sweep runner on Dask (foilcat_analysis.sweep,
maneuver "polar", the fmpy driver's own implementation of the procedure).

- the L-foils in 30 kn at TWA 60, 90, 120, 150 deg: one converged point per
  angle, VMG = speed cos(TWA), `foiling` exactly where S/S0 < 0.05, the
  --out CSV one row per point with the same values;
- starboard and port tack mirror each other (the yacht and its set-up are
  symmetric about the centre plane): the same speed, ride height and pitch,
  heel, leeway, rudder, wing and apparent wind angle of opposite sign;
- a point that cannot meet the criterion in the time limit says so;
- the bare hull through the sweep runner equals `foilcat polar --json`;
- the polar plot and the report's section of a polar.json.

Run as its own ctest test (python.polar), beside python.fmpy."""

import csv
import json
import math
import subprocess

import pytest

from foilcat_analysis import fmpy_driver as drv
from foilcat_analysis import plots, report
from foilcat_analysis import sweep as sw
from fmuhelp import ANALYSIS

TWS = 15.43
TWAS = (60.0, 90.0, 120.0, 150.0)
EXACT_REL = 1e-9


def master(master_path, fmu_path, *args, check=True):
    cmd = [master_path, "polar", *map(str, args), "--fmu", fmu_path]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    if check:
        assert r.returncode == 0, f"{' '.join(cmd)}\n{r.stderr}"
    return r


@pytest.fixture(scope="module")
def acceptance(master_path, fmu_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("polar") / "polar.csv"
    r = master(master_path, fmu_path, "--foils", "L", "--tws", TWS, "--twa",
               ",".join(f"{a:g}" for a in TWAS), "--json", "--out", out)
    return json.loads(r.stdout)["points"], out


def test_one_converged_point_per_angle(acceptance):
    points, _ = acceptance
    assert [(p["tws"], p["twa"]) for p in points] == [(TWS, a) for a in TWAS]
    for p in points:
        assert p["converged"] is True and p["reason"] == "steady", p
        assert p["speed_range"] < 1.0 and p["roll_range"] < 0.5 and p["rideHeight_range"] < 0.02
        assert 30.0 - 1e-9 <= p["time"] <= 180.0
        assert p["tack"] == "starboard"
        # wind from starboard: the apparent wind from starboard (angle < 0);
        # reaching, heeled to port (roll < 0) and drifting to port (leeway > 0)
        assert p["apparentWindAngle"] < 0.0, p
        if p["twa"] <= 90.0:
            assert p["roll"] < 0.0 and p["leeway"] > 0.0, p


def test_vmg_and_foiling_flags(acceptance):
    points, _ = acceptance
    for p in points:
        assert abs(p["vmg"] - p["speed"] * math.cos(math.radians(p["twa"]))) <= 1e-6, p
        assert p["foiling"] is (p["wettedSurface_ratio"] < 0.05), p
    # the strong-wind case close-hauled does not fly (docs/foil-studies.md)
    assert points[0]["foiling"] is False


def test_out_csv_is_one_row_per_point(acceptance):
    points, out = acceptance
    with open(out, newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(points)
    for r, p in zip(rows, points):
        for k, v in p.items():
            if isinstance(v, bool):
                assert r[k] == ("true" if v else "false")
            elif isinstance(v, float):
                assert float(r[k]) == v, k
            else:  # tack and reason too: the CSV has every key of --json
                assert r[k] == str(v), k
    assert list(rows[0]) == list(points[0]), "the CSV's columns are the keys of --json, in order"


# The mirrored run is the same physics, not the same arithmetic: the
# solver's adaptive steps and the sums over the mesh go another way, and the
# windows (stopped at 30 s) still hold the last of the transient, so that
# the two agree to about 1e-6 relative (measured: 1.3e-6 at most, the rake).
MIRROR_REL = 1e-5


def test_port_and_starboard_mirror(acceptance, master_path, fmu_path):
    stb = acceptance[0][1]  # TWA 90
    r = master(master_path, fmu_path, "--foils", "L", "--tws", TWS, "--twa", "90", "--tack",
               "port", "--json")
    port = json.loads(r.stdout)["points"][0]
    assert port["tack"] == "port" and port["converged"] is True
    for k in ("speed", "vmg", "rideHeight", "pitch", "wettedSurface_ratio", "rake",
              "apparentWindSpeed"):
        assert port[k] == pytest.approx(stb[k], rel=MIRROR_REL), k
    for k in ("roll", "leeway", "rudder", "wing", "apparentWindAngle"):
        assert port[k] == pytest.approx(-stb[k], rel=MIRROR_REL), k
    assert port["foiling"] is stb["foiling"]


def test_not_converged_says_why(master_path, fmu_path):
    # 20 s: shorter than the three windows the criterion waits for
    r = master(master_path, fmu_path, "--tws", "10.29", "--twa", "90", "--stop-time", "20",
               "--json")
    p = json.loads(r.stdout)["points"][0]
    assert p["converged"] is False
    assert p["reason"].startswith("time limit 20 s, ") and "speed range" in p["reason"], p
    assert p["time"] == pytest.approx(20.0)


@pytest.mark.parametrize("args, message", [
    (["--twa", "90"], "polar needs --tws LIST"),
    (["--tws", "10"], "polar needs --twa LIST"),
    (["--tws", "10", "--twa", "200"], "--twa values must be within 0 to 180, got '200'"),
    (["--tws", "10,", "--twa", "90"], "--tws expects comma-separated numbers, got '10,'"),
    (["--tws", "10", "--twa", "9x"], "--twa expects a finite number in decimal notation: '9x' is not a number"),
    (["--tws", "10", "--twa", "90", "--tack", "north"], "--tack expects starboard or port"),
    (["--tws", "10", "--twa", "90", "--window", "0.05"], "--window 0.05 s must span"),
])
def test_bad_arguments(master_path, fmu_path, args, message):
    r = master(master_path, fmu_path, *args, check=False)
    assert r.returncode != 0 and message in r.stderr, r.stderr


def test_unknown_scenario_suggests(master_path, fmu_path):
    r = subprocess.run([master_path, "polr"], capture_output=True, text=True, timeout=30)
    assert r.returncode == 2 and "did you mean 'polar'?" in r.stderr, r.stderr


GRID = """
title = "polar comparison"
[grid]
maneuver = "polar"
foils = "none"
tws = 10.29
twa = [90.0, 135.0]
"""


def test_sweep_equals_the_master(master_path, fmu_path, tmp_path):
    """The bare hull (no foil controllers) through the sweep runner on a
    LocalCluster against `foilcat polar --foils none --json`."""
    f = tmp_path / "polar.toml"
    f.write_text(GRID)
    out = tmp_path / "polar.csv"
    cmd = ANALYSIS + ["sweep", str(f), "--fmu", fmu_path, "--workers", "2", "--out", str(out),
                      "--no-progress"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    rows = sorted(sw.read_table(out), key=lambda x: float(x["twa"]))
    m = master(master_path, fmu_path, "--foils", "none", "--tws", "10.29", "--twa", "90,135",
               "--json")
    points = json.loads(m.stdout)["points"]
    assert len(rows) == len(points) == 2
    compared = 0
    for row, p in zip(rows, points):
        assert row["status"] == "ok", row
        for k in drv.POLAR_KEYS:
            a, b = p[k], row[k]
            if isinstance(a, bool):
                assert b == ("true" if a else "false"), k
            elif isinstance(a, str):
                assert b == a, k
            else:
                assert abs(float(b) - a) <= EXACT_REL * max(abs(a), 1.0), (k, a, b)
                compared += 1
    assert compared == 2 * (len(drv.POLAR_KEYS) - 4)


def test_polar_plot_and_report_section(acceptance, tmp_path):
    points, _ = acceptance
    (tmp_path / "polar.json").write_text(json.dumps({"points": points}))
    placed, skipped = set(), report.Skipped()
    blocks = report.section_polar(tmp_path, placed, skipped)
    assert not skipped and placed == {"polar.png"} and (tmp_path / "polar.png").stat().st_size > 10000
    tables = [b for b in blocks if isinstance(b, report.Table)]
    assert len(tables) == 1 and len(tables[0].rows) == len(TWAS)
    best = plots.best_vmg(points)
    assert best["upwind"]["twa"] == 60.0  # the one angle below 90 deg
    assert best["downwind"]["vmg"] == min(p["vmg"] for p in points if p["twa"] > 90)

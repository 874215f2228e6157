"""Bare-hull maneuvering through the C master, against what issue 4 asks of
the physics: 35 deg turning circles at Fn 0.1 to 0.85 (8 speeds) complete
with finite metrics; the tactical diameter at Fn 0.3 lies between 1.5 L and
8 L; port and starboard turns mirror each other within 1 %; a 20/20 zigzag at
15 kn overshoots both times by a finite, positive angle."""

import json
import math
import subprocess

import pytest

L = 13.45
G = 9.81
FROUDE = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.85]


def run(master, fmu, *args):
    out = subprocess.run([master, *args, "--fmu", fmu, "--json"], capture_output=True, text=True, check=False)
    assert out.returncode == 0, f"foilcat {' '.join(args)}: {out.stderr.strip()}"
    return json.loads(out.stdout)


@pytest.fixture(scope="module")
def circles(master_path, fmu_path):
    return {
        fn: run(master_path, fmu_path, "turning-circle", "--speed", repr(fn * math.sqrt(G * L)))
        for fn in FROUDE
    }


def test_sweep_completes_with_finite_metrics(circles):
    for fn, m in circles.items():
        for key in ("advance", "transfer", "tactical_diameter", "steady_diameter", "speed_loss", "roll_mean"):
            assert m[key] is not None and math.isfinite(m[key]), f"Fn {fn}: {key} = {m[key]}"
        assert m["heading_change"] >= 700.0, f"Fn {fn}: turned only {m['heading_change']} deg"


def test_tactical_diameter_at_fn_0_3(circles):
    td = circles[0.3]["tactical_diameter_L"]
    assert 1.5 <= td <= 8.0, f"tactical diameter {td} L at Fn 0.3"


def test_mean_roll_in_the_turn_is_small(circles):
    # the paper's finding: below 6 deg in every configuration
    for fn, m in circles.items():
        assert abs(m["roll_mean"]) < 6.0, f"Fn {fn}: mean roll {m['roll_mean']} deg"


def test_port_and_starboard_turns_mirror(master_path, fmu_path, circles):
    u = repr(0.3 * math.sqrt(G * L))
    stbd = run(master_path, fmu_path, "turning-circle", "--speed", u, "--rudder", "-35")
    port = circles[0.3]
    for key in ("advance", "transfer", "tactical_diameter", "steady_diameter", "speed_loss"):
        assert stbd[key] == pytest.approx(port[key], rel=0.01), key
    assert stbd["roll_mean"] == pytest.approx(-port["roll_mean"], rel=0.01, abs=1e-6)


def test_zigzag_20_20_at_15_knots(master_path, fmu_path):
    m = run(master_path, fmu_path, "zigzag", "--rudder", "20", "--heading", "20", "--speed", "7.717")
    for key in ("first_overshoot", "second_overshoot", "initial_turning_time", "period"):
        assert m[key] is not None and math.isfinite(m[key]), key
    assert m["first_overshoot"] > 0 and m["second_overshoot"] > 0

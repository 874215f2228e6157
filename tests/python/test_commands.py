"""Every command of the README and of the docs runs, verbatim, from a fresh
clone: the tracked files copied into a scratch folder (what a clone holds,
with the working tree's content), the project's .venv linked in (what
tools/setup.sh makes), nothing else of this tree.

- test_readme: the README's commands in its order, in one copy: the plain
  CMake build (a new build/ there), the maneuver and the run from a file,
  then tools/main.sh (its report included); tools/test.sh is this suite.
- test_docs_command: each command of docs/*.md and examples/README.md, in a
  copy where build/ is this tree's build (a clone after tools/setup.sh),
  except the few named in NOT_HERE with the test that runs them instead.

Run as their own ctest tests (python.readme, python.docs_commands)."""

import os
import pathlib
import re
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DOCS = sorted((ROOT / "docs").glob("*.md")) + [ROOT / "examples" / "README.md"]

# command (as written) -> where it runs instead, and why not here
NOT_HERE = {
    "tools/test.sh": "the suite itself (.ci/run runs it)",
    "benchmark/bench.sh": "its --quick form, the same script with fewer meshes and repetitions, "
                          "runs here (the figures are the benchmark's, not a test's)",
    "build/bin/foilcat bench": "the cli.bench_json test (the same runs, printed as JSON)",
    "ctest --test-dir build -L reference": "the reference.* tests of this suite",
    ".venv/bin/foilcat-analysis reference update":
        "rewrites the pinned results; its runs are reference check's (reference.*)",
    ".venv/bin/foilcat-analysis reference mutations": "the reference.mutations test",
    ".venv/bin/foilcat-analysis examples update":
        "rewrites the examples' .out files; its runs are examples check's (here)",
    ".venv/bin/foilcat-analysis reference check --config /tmp/chord/yacht.xml":
        "every group on the changed rudder; reference.mutations changes the chord (and every "
        "other dimension) on a copy and requires a pinned result to move",
    ".venv/bin/foilcat-analysis studies all": "tools/main.sh runs it (test_readme)",
    ".venv/bin/foilcat-analysis studies all --quick --out /tmp/studies":
        "test_studies.py runs every study --quick",
    ".venv/bin/foilcat-analysis sweep examples/turning-sweep.toml --out results/turning-sweep.csv":
        "test_sweep.py::test_examples_run, reduced to a few cases",
    ".venv/bin/foilcat-analysis sweep examples/ride-height-study.toml --out "
    "results/ride-height-study.csv": "test_sweep.py::test_examples_run, reduced to a few cases",
    ".venv/bin/dask scheduler --host 127.0.0.1 --port 8786 --no-dashboard":
        "a server: test_sweep.py starts a scheduler and a worker by hand",
    ".venv/bin/dask worker tcp://127.0.0.1:8786 --nworkers 2 --nthreads 1 --no-dashboard":
        "a server: test_sweep.py starts a scheduler and a worker by hand",
    ".venv/bin/foilcat-analysis sweep examples/turning-sweep.toml --scheduler "
    "tcp://127.0.0.1:8786 --out results/turning-sweep.csv":
        "needs the scheduler above: test_sweep.py runs a sweep through one",
    "OMSimulator build/FoilingCatamaran.fmu --stopTime=60 --resultFile=foilcat_res.mat":
        "OMSimulator is not installed here (docs/usage.md says so)",
}


def commands(md):
    """The commands of the sh blocks of a Markdown file: continuation lines
    joined, comments dropped."""
    out = []
    for m in re.finditer(r"```(?:sh|bash)\n(.*?)```", md.read_text(), re.S):
        text = re.sub(r"\\\n\s*", "", m.group(1))
        for line in text.splitlines():
            line = re.sub(r"\s+#.*$", "", line).strip()
            if line and not line.startswith("#"):
                out.append(re.sub(r"\s+", " ", line))
    return out


def fresh_clone(dest, link_build):
    """The tracked files of this tree in `dest`, the .venv linked in, and
    this tree's build/ when `link_build`."""
    files = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z"], capture_output=True,
                           check=True).stdout.decode().split("\0")
    for f in filter(None, files):
        src = ROOT / f
        if not src.is_file():
            continue
        (dest / f).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(src, dest / f)
    os.symlink(ROOT / ".venv", dest / ".venv")
    if link_build:
        os.symlink(ROOT / "build", dest / "build")
    return dest


def run(cmd, cwd, timeout):
    env = {k: v for k, v in os.environ.items() if not k.startswith("FOILCAT_")}
    r = subprocess.run(["bash", "-c", cmd], cwd=cwd, capture_output=True, text=True,
                       timeout=timeout, env=env)
    assert r.returncode == 0, f"`{cmd}` in a fresh clone: exit {r.returncode}\n" \
                              f"stdout: {r.stdout[-3000:]}\nstderr: {r.stderr[-3000:]}"
    return r


def test_the_readme_is_short():
    assert len((ROOT / "README.md").read_text().splitlines()) <= 120


def test_readme(tmp_path):
    clone = fresh_clone(tmp_path / "clone", link_build=False)
    cmds = commands(ROOT / "README.md")
    assert cmds[:2] == ["tools/main.sh", "tools/test.sh"], cmds  # the quick start
    build = [c for c in cmds if c.startswith("cmake")]
    rest = [c for c in cmds[2:] if not c.startswith("cmake")]
    for c in build + rest + ["tools/main.sh"]:
        r = run(c, clone, 1800)
    # the main job left the report and its results
    assert "main: results in" in r.stdout
    for f in ("report.html", "report.md", "turning-circles.png", "studies/turning.csv"):
        assert (clone / "results" / f).is_file(), f
    assert (clone / "rudder-steps.csv").is_file()


DOC_COMMANDS = sorted({(md.relative_to(ROOT).as_posix(), c) for md in DOCS for c in commands(md)})


def test_not_here_is_current():
    """Every command NOT_HERE names is one of the docs' (none left behind)."""
    assert set(NOT_HERE) - {"tools/test.sh"} <= {c for _, c in DOC_COMMANDS}


@pytest.fixture(scope="module")
def docs_clone(tmp_path_factory):
    return fresh_clone(tmp_path_factory.mktemp("docs") / "clone", link_build=True)


@pytest.mark.parametrize("doc,cmd", DOC_COMMANDS, ids=[f"{d}:{c[:50]}" for d, c in DOC_COMMANDS])
def test_docs_command(doc, cmd, docs_clone):
    if cmd in NOT_HERE:
        pytest.skip(f"run by {NOT_HERE[cmd]}")
    run(cmd, docs_clone, 900)

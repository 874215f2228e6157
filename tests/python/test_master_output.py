"""The C master's output files (docs/usage.md#output-files): `--out` is written
under a temporary name NAME.tmp-PID in its folder and renamed to NAME when
complete, so that a failure or a signal never leaves a part of a time series
at NAME, and an older file there stays as it was.

Each case starts from an older file at NAME ("old\\n") and checks afterwards
what is at NAME and what else is in the folder:
- a complete run replaces it (all rows, the permissions of a plain open);
- SIGINT and SIGTERM while the CSV is being written (three tries each, at
  increasing depths into the file) and during the run: a message, status 130
  or 143, NAME untouched, no temporary file, the FMU's temporary folder gone;
- SIGKILL while writing (three tries): NAME untouched, the temporary file
  stays (it cannot be helped), shorter than the complete one;
- a write failure: a file size limit (`ulimit -f`, RLIMIT_FSIZE in the
  child), a full device (a 256 KiB tmpfs in a private mount namespace, when
  `unshare` may make one), /dev/full: status 1, a message naming the file and
  the reason, NAME untouched, no temporary file;
- an --out that cannot be written is found before the run, not after it;
- a symbolic link is written through (the link stays), the master's own
  standard output in place.

The writes are timed by what is on disk, not by sleeps: a signal "while
writing" goes once the temporary file has grown past a given size, which
the test waits for. The time series is the tests' Lag FMU (one output) over
5000 s in 0.01 s steps: 500,001 rows, about 20 MB, written in about a second
while the run takes a tenth of that.

Run as its own ctest test (python.master_output)."""

import os
import pathlib
import resource
import shutil
import signal
import stat
import subprocess
import time

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
LAG_INPUTS = ROOT / "tests" / "fmu" / "inputs" / "lag-steps.csv"
OLD = b"old\n"
ROWS = 500_001  # 5000 s in 0.01 s steps, and the row at 0
DEPTHS = (64 << 10, 1 << 20, 6 << 20)  # bytes of the temporary file when the signal goes


@pytest.fixture(scope="module")
def lag_fmu():
    lag = os.environ.get("FOILCAT_LAG_FMU")
    if not lag or not os.path.isfile(lag):
        pytest.skip("FOILCAT_LAG_FMU not set (ctest sets it)")
    return lag


@pytest.fixture
def work(tmp_path):
    """(folder of NAME, the master's TMPDIR, its environment)."""
    out, tmp = tmp_path / "out", tmp_path / "tmp"
    out.mkdir()
    tmp.mkdir()
    return out, tmp, dict(os.environ, TMPDIR=str(tmp))


def lag_run(master, lag, out, stop=5000.0):
    return [master, "run", "--fmu", lag, "--inputs", str(LAG_INPUTS), "--step", "0.01",
            "--stop-time", repr(stop), "--out", str(out)]


def others(folder, name):
    """The files of `folder` other than `name`."""
    return sorted(p.name for p in folder.iterdir() if p.name != name)


def wait_for_temporary(proc, folder, name, size, timeout=120):
    """The temporary file of `name` once it holds at least `size` bytes
    (the up-front check's empty one does not count)."""
    t0 = time.monotonic()
    while True:
        for p in folder.glob(name + ".tmp-*"):
            try:
                if p.stat().st_size >= size:
                    return p
            except FileNotFoundError:
                pass
        assert proc.poll() is None, f"the master ended ({proc.returncode}) before writing " \
                                    f"{size} bytes: {proc.stderr.read()}"
        assert time.monotonic() - t0 < timeout, f"no temporary file of {size} bytes in {timeout} s"
        time.sleep(0.002)


def test_complete_run_replaces_the_file(master_path, lag_fmu, work):
    out, tmp, env = work
    final = out / "series.csv"
    final.write_bytes(OLD)
    r = subprocess.run(lag_run(master_path, lag_fmu, final, stop=100.0), capture_output=True,
                       text=True, env=env, timeout=120)
    assert r.returncode == 0, r.stderr
    lines = final.read_text().splitlines()
    assert lines[0] == "time,x" and len(lines) == 1 + 10_001
    assert lines[-1].split(",")[0] == "100"
    assert others(out, final.name) == [] and list(tmp.iterdir()) == []
    umask = os.umask(0)
    os.umask(umask)
    assert stat.S_IMODE(final.stat().st_mode) == 0o666 & ~umask


def stop_while_writing(master_path, lag_fmu, work, depth, stop):
    """The Lag run to NAME (an older file there), stop(process) once its
    temporary file has `depth` bytes; returns (process, its stderr, the
    temporary file, NAME)."""
    out, tmp, env = work
    final = out / "series.csv"
    final.write_bytes(OLD)
    p = subprocess.Popen(lag_run(master_path, lag_fmu, final), stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True, env=env)
    try:
        partial = wait_for_temporary(p, out, final.name, depth)
        stop(p)
        _, err = p.communicate(timeout=60)
    finally:
        p.kill()
    return p, err, partial, final


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
@pytest.mark.parametrize("depth", DEPTHS)
def test_signal_while_writing(sig, depth, master_path, lag_fmu, work):
    out, tmp, env = work
    p, err, partial, final = stop_while_writing(master_path, lag_fmu, work, depth,
                                                lambda p: p.send_signal(sig))
    name = signal.Signals(sig).name
    assert p.returncode == 128 + sig, err
    assert f"foilcat: stopped by {name}: interrupted while writing '{final}'" in err, err
    assert f"its temporary file removed, '{final}' left as it was" in err, err
    assert final.read_bytes() == OLD
    assert not partial.exists() and others(out, final.name) == []
    assert list(tmp.iterdir()) == [], "the FMU's temporary folder is left"


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_signal_during_the_run(sig, master_path, fmu_path, work):
    """The yacht's straight run over 600 s (about 1.5 s here): the signal
    goes once the FMU is unpacked (its library is in the temporary folder),
    so during the run's steps."""
    out, tmp, env = work
    final = out / "series.csv"
    final.write_bytes(OLD)
    p = subprocess.Popen([master_path, "straight", "--fmu", fmu_path, "--stop-time", "600",
                          "--out", str(final)], stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True, env=env)
    try:
        t0 = time.monotonic()
        while not list(tmp.glob("*/binaries/linux64/*.so")):
            assert p.poll() is None, p.stderr.read()
            assert time.monotonic() - t0 < 60
            time.sleep(0.002)
        p.send_signal(sig)
        _, err = p.communicate(timeout=60)
    finally:
        p.kill()
    assert p.returncode == 128 + sig, err
    assert f"foilcat: stopped by {signal.Signals(sig).name}: interrupted at t=" in err, err
    assert final.read_bytes() == OLD and others(out, final.name) == []
    assert list(tmp.iterdir()) == []


@pytest.mark.parametrize("depth", DEPTHS)
def test_sigkill_while_writing(depth, master_path, lag_fmu, work):
    """SIGKILL cannot be caught: the temporary file stays, NAME does not
    change."""
    out, tmp, env = work
    p, _, partial, final = stop_while_writing(master_path, lag_fmu, work, depth,
                                              lambda p: p.kill())
    assert p.returncode == -signal.SIGKILL
    assert final.read_bytes() == OLD
    assert others(out, final.name) == [partial.name]
    assert partial.name == f"{final.name}.tmp-{p.pid}"
    text = partial.read_text()
    assert text.startswith("time,x\n") and depth <= len(text) and text.count("\n") < ROWS + 1
    shutil.rmtree(tmp)  # the FMU's temporary folder is left too


def check_write_failure(r, final, reason):
    assert r.returncode == 1, r.stderr
    assert f"foilcat: cannot write '{final}': {reason} (its temporary file removed, " \
           f"'{final}' left as it was)" in r.stderr, r.stderr
    assert final.read_bytes() == OLD and others(final.parent, final.name) == []


def test_file_size_limit(master_path, lag_fmu, work):
    """`ulimit -f` of 1 MiB in the child: the write fails with EFBIG (the
    master ignores SIGXFSZ, which would otherwise kill it)."""
    out, tmp, env = work
    final = out / "series.csv"
    final.write_bytes(OLD)

    def limit():
        resource.setrlimit(resource.RLIMIT_FSIZE, (1 << 20, 1 << 20))

    r = subprocess.run(lag_run(master_path, lag_fmu, final, stop=1000.0), capture_output=True,
                       text=True, env=env, preexec_fn=limit, timeout=120)
    check_write_failure(r, final, "File too large")
    assert list(tmp.iterdir()) == []


def test_full_device(master_path, lag_fmu, work):
    """A 256 KiB tmpfs, mounted in a private mount namespace, fills up."""
    out, tmp, env = work
    if shutil.which("unshare") is None:
        pytest.skip("no unshare command (util-linux)")
    probe = subprocess.run(["unshare", "-rm", "true"], capture_output=True, text=True)
    if probe.returncode != 0:
        pytest.skip(f"cannot make a private mount namespace: {probe.stderr.strip()}")
    final = out / "series.csv"
    script = ('dir=$1; shift; mount -t tmpfs -o size=256k foilcat-test "$dir" && '
              'printf "old\\n" > "$dir/series.csv" && "$@"; status=$?; '
              'cat "$dir/series.csv" > "$dir.after"; ls -A "$dir" > "$dir.list"; exit $status')
    r = subprocess.run(["unshare", "-rm", "sh", "-c", script, "sh", str(out)]
                       + lag_run(master_path, lag_fmu, final, stop=100.0),
                       capture_output=True, text=True, env=env, timeout=120)
    assert r.returncode == 1, r.stderr
    assert f"foilcat: cannot write '{final}': No space left on device (its temporary file " \
           f"removed, '{final}' left as it was)" in r.stderr, r.stderr
    # what the tmpfs held at the end, read inside the namespace
    assert pathlib.Path(f"{out}.after").read_bytes() == OLD
    assert pathlib.Path(f"{out}.list").read_text().split() == ["series.csv"]


def test_dev_full(master_path, lag_fmu, work):
    out, tmp, env = work
    r = subprocess.run(lag_run(master_path, lag_fmu, "/dev/full", stop=10.0), capture_output=True,
                       text=True, env=env, timeout=60)
    assert r.returncode == 1
    assert "foilcat: cannot write '/dev/full': No space left on device" in r.stderr, r.stderr


def test_unwritable_out_is_found_before_the_run(master_path, fmu_path, work):
    """A run that would fail at its first step (over its work budget) with an
    --out in a folder that does not exist: the error is the --out's."""
    out, tmp, env = work
    final = out / "missing" / "series.csv"
    r = subprocess.run([master_path, "straight", "--fmu", fmu_path, "--step", "1", "--set",
                        "solver=1", "--set", "solver.maxStep=1e-5", "--out", str(final)],
                       capture_output=True, text=True, env=env, timeout=60)
    assert r.returncode == 1
    assert f"foilcat: cannot write '{final}': cannot make the temporary file " in r.stderr
    assert "No such file or directory" in r.stderr and "fmi2DoStep" not in r.stderr, r.stderr
    r = subprocess.run([master_path, "straight", "--fmu", fmu_path, "--out", str(out)],
                       capture_output=True, text=True, env=env, timeout=60)
    assert r.returncode == 1 and f"foilcat: cannot write '{out}': it is a folder" in r.stderr
    assert list(out.iterdir()) == []


def test_links_and_standard_output(master_path, lag_fmu, work):
    """A link to a file: the file replaced, the link kept. A link to the
    process's standard output (as /dev/stdout is): written in place,
    never renamed over."""
    out, tmp, env = work
    real, link = out / "real.csv", out / "link.csv"
    real.write_bytes(OLD)
    link.symlink_to("real.csv")
    r = subprocess.run(lag_run(master_path, lag_fmu, link, stop=1.0), capture_output=True,
                       text=True, env=env, timeout=60)
    assert r.returncode == 0, r.stderr
    assert link.is_symlink() and os.readlink(link) == "real.csv"
    assert real.read_text().startswith("time,x\n") and others(out, "") == ["link.csv", "real.csv"]
    fake = out / "stdout"
    fake.symlink_to("/proc/self/fd/1")
    r = subprocess.run(lag_run(master_path, lag_fmu, fake, stop=1.0), capture_output=True,
                       text=True, env=env, timeout=60)
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("time,x\n") and len(r.stdout.splitlines()) >= 101
    assert fake.is_symlink() and others(out, "") == ["link.csv", "real.csv", "stdout"]

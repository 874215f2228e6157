"""foilcat.exe's --out under wine (docs/usage.md#output-files): the Windows
branch of the output files, MoveFileExW with MOVEFILE_REPLACE_EXISTING.

    out_files.py --windows FOILCAT.EXE --wine WINE --wine-fmu Z:FMU --folder DIR

In DIR (a Linux folder, Z:DIR to the program), each case with an older file
"old" at the name:
1. a complete run replaces it (the CSV's rows), no temporary file left;
2. Ctrl-C (SIGINT to the wine process, a console control event to the
   program) once the temporary file holds 256 KiB: status 130, "stopped by
   SIGINT", the older file as it was, no temporary file left;
3. an --out that is a folder: refused before the run, nothing changed.
"""
import argparse
import pathlib
import shutil
import signal
import subprocess
import sys
import time

OLD = b"old\n"


def fail(msg):
    sys.exit(f"out_files: {msg}")


def others(folder, name):
    return sorted(p.name for p in folder.iterdir() if p.name != name)


def main():
    ap = argparse.ArgumentParser()
    for opt in ("--windows", "--wine", "--wine-fmu", "--folder"):
        ap.add_argument(opt, required=True)
    a = ap.parse_args()
    folder = pathlib.Path(a.folder)
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    final = folder / "series.csv"
    z = lambda p: "Z:" + str(p)  # noqa: E731
    cmd = [a.wine, a.windows, "straight", "--fmu", a.wine_fmu, "--out", z(final)]

    # 1. a complete run replaces the older file
    final.write_bytes(OLD)
    r = subprocess.run(cmd + ["--stop-time", "2"], capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        fail(f"the complete run exited {r.returncode}: {r.stderr[-2000:]}")
    lines = final.read_text().splitlines()
    if not lines[0].startswith("time,") or len(lines) != 1 + 41:
        fail(f"the complete run wrote {len(lines)} lines, not the header and 41 rows")
    if others(folder, final.name):
        fail(f"left beside it: {others(folder, final.name)}")
    print("replaced: 41 rows, nothing left beside it")

    # 2. Ctrl-C while the CSV is written (600 s: 12,001 rows, about 15 MB)
    final.write_bytes(OLD)
    p = subprocess.Popen(cmd + ["--stop-time", "600"], stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True)
    t0 = time.monotonic()
    try:
        while not any(q.stat().st_size >= 256 << 10 for q in folder.glob("series.csv.tmp-*")):
            if p.poll() is not None:
                fail(f"the run ended ({p.returncode}) before writing 256 KiB: {p.stderr.read()}")
            if time.monotonic() - t0 > 300:
                fail("no temporary file of 256 KiB in 300 s")
            time.sleep(0.005)
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=120)
    finally:
        p.kill()
    if p.returncode != 130 or "foilcat: stopped by SIGINT: interrupted while writing" not in err:
        fail(f"Ctrl-C: status {p.returncode}, stderr {err[-2000:]}")
    if final.read_bytes() != OLD or others(folder, final.name):
        fail(f"Ctrl-C: the older file changed or files left: {others(folder, final.name)}")
    print(f"Ctrl-C while writing: status 130, older file kept; {err.strip()}")

    # 3. a folder as --out
    r = subprocess.run([a.wine, a.windows, "straight", "--fmu", a.wine_fmu, "--out", z(folder)],
                       capture_output=True, text=True, timeout=300)
    if r.returncode != 1 or "it is a folder" not in r.stderr:
        fail(f"--out FOLDER: status {r.returncode}, stderr {r.stderr[-2000:]}")
    if final.read_bytes() != OLD or others(folder, final.name):
        fail("--out FOLDER changed the folder")
    print(f"--out FOLDER refused: {r.stderr.strip()}")
    shutil.rmtree(folder)


if __name__ == "__main__":
    main()

"""The files of the tools: time series CSV (`foilcat --out`: a header row,
`time` and the outputs, SI units), metrics JSON (NaN as null, like the
master's --json) and tables as CSV."""

import contextlib
import csv
import json
import math
import os
import tempfile

import numpy as np

NAN = float("nan")


def read_csv(path):
    """{column: numpy array} of a CSV with one header row (foilcat --out)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ValueError(f"{path}: empty file")
    header = [h.strip() for h in rows[0]]
    body = [r for r in rows[1:] if r]
    data = np.array([[float(x) for x in r] for r in body], dtype=float).reshape(len(body), len(header))
    cols = {name: data[:, i] for i, name in enumerate(header)}
    if "time" not in cols:
        raise ValueError(f"{path}: no 'time' column")
    return cols


def write_csv(series, path):
    names = ["time"] + [k for k in series if k != "time"]
    cols = [series[n] for n in names]
    with open(path, "w", newline="") as f:
        f.write(",".join(names) + "\n")
        for i in range(len(series["time"])):
            f.write(",".join(repr(float(c[i])) if math.isfinite(c[i]) else "nan" for c in cols)
                    + "\n")


def sync_folder(path):
    """fsync of the folder holding `path`, so that a rename there is on disk
    (a no-op where folders cannot be opened, as on Windows)."""
    try:
        fd = os.open(os.path.dirname(os.path.abspath(path)) or ".", os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def _close_quietly(f):
    with contextlib.suppress(OSError):
        f.close()


@contextlib.contextmanager
def replaced(path, mode="w", **kw):
    """A file to write `path` through: a temporary file in the same folder
    (.NAME.XXXX.tmp), flushed, synced and renamed over `path` (os.replace)
    when the block ends without an exception, removed otherwise; so that
    `path` holds either its older content or the complete new one. A link
    is written through (the link stays); the file gets the permissions of a
    plain open (mkstemp's are 0600). Raises OSError."""
    with replaced_together([path], mode, **kw) as (f,):
        yield f


@contextlib.contextmanager
def replaced_together(paths, mode="w", **kw):
    """The files to write several `paths` through, as `replaced` does one:
    all renamed only once every one is written and synced, none when the
    block raises. Raises OSError, its `filename` the file's."""
    umask = os.umask(0o22)
    os.umask(umask)
    with contextlib.ExitStack() as stack:
        temps = []

        def remove():
            for tmp in temps:
                with contextlib.suppress(OSError):
                    os.unlink(tmp)
        stack.callback(remove)
        files = []
        for path in paths:
            path = os.path.realpath(path)
            folder, name = os.path.split(path)
            try:
                fd, tmp = tempfile.mkstemp(prefix=f".{name}.", suffix=".tmp", dir=folder)
            except OSError as e:
                e.filename = path
                raise
            temps.append(tmp)
            os.chmod(tmp, 0o666 & ~umask)
            f = open(fd, mode, **kw)
            stack.callback(_close_quietly, f)  # after a failure: its error is the one raised
            files.append((path, f))
        yield [f for _, f in files]
        for path, f in files:
            try:
                f.flush()
                os.fsync(f.fileno())
            except OSError as e:
                e.filename = path
                raise
        for (path, f), tmp in zip(files, temps):
            f.close()
            os.replace(tmp, path)
        temps.clear()
        for path, _ in files:
            sync_folder(path)


def to_jsonable(v):
    """NaN and infinities become None (JSON null), like the master's JSON."""
    if isinstance(v, dict):
        return {k: to_jsonable(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [to_jsonable(x) for x in v]
    if isinstance(v, (float, np.floating)):
        v = float(v)
        return v if math.isfinite(v) else None
    if isinstance(v, np.integer):
        return int(v)
    return v


def load_metrics(path_or_text):
    """Metrics JSON (the master's or ours) as a dict, null -> NaN."""
    if os.path.exists(str(path_or_text)):
        with open(path_or_text) as f:
            d = json.load(f)
    else:
        d = json.loads(path_or_text)
    return {k: (NAN if v is None else v) for k, v in d.items()}


def read_rows(path):
    """The rows of a CSV table as dicts of text, or None when it is missing."""
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError:
        return None


def num(v):
    """float of a JSON or CSV value; NaN for None, '', 'nan', text, booleans."""
    if isinstance(v, bool) or v is None:
        return NAN
    try:
        return float(v)
    except (TypeError, ValueError):
        return NAN

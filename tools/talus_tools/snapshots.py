"""The snapshots of a run, OUTDIR/parts/part_NNNN.h5 (docs/case-format.md, "Output"): their list
in number order and the datasets of one group of one snapshot.

  from talus_tools import snapshots
  for number, path in snapshots.numbered(outdir): ...
  soil = snapshots.read_group(path, "soil", ("pos", "vel"))   # plus soil["time"], soil["step"]
"""
import math
import os
import re

import h5py

from talus_tools.errors import ReadError

_NAME = re.compile(r"part_([0-9]+)\.h5")


def numbered(outdir, required=True):
    """[(number, path)] of OUTDIR/parts/part_NNNN.h5 in number order. With required (the
    default), a missing directory or no snapshot raises ReadError; else an empty list."""
    if not os.path.isdir(outdir):
        if required:
            raise ReadError(f"{outdir}: no such directory")
        return []
    parts = os.path.join(outdir, "parts")
    names = os.listdir(parts) if os.path.isdir(parts) else []
    snaps = sorted((int(m.group(1)), os.path.join(parts, n)) for n in names if (m := _NAME.fullmatch(n)))
    if not snaps and required:
        raise ReadError(f"{outdir}: no snapshots (parts/part_NNNN.h5)")
    return snaps


def paths(outdir, required=True):
    """The snapshot files of OUTDIR in number order (numbered() without the numbers)."""
    return [p for _, p in numbered(outdir, required)]


def time_of(path):
    """The simulated time [s] of one snapshot (its root attribute `time`)."""
    with _open(path) as f:
        return float(f.attrs["time"])


def read_group(path, group, columns):
    """{column: array} of /GROUP in one snapshot, plus "time" [s] and "step" from its root
    attributes (NaN and -1 where absent). A missing file, group or dataset raises ReadError."""
    with _open(path) as f:
        if group not in f:
            raise ReadError(f"{path}: no /{group} group (groups: {', '.join(f.keys()) or 'none'})")
        g = f[group]
        missing = [c for c in columns if c not in g]
        if missing:
            raise ReadError(f"{path}: /{group} has no dataset {', '.join(missing)}")
        out = {c: g[c][()] for c in columns}
        out["time"] = float(f.attrs.get("time", math.nan))
        out["step"] = int(f.attrs.get("step", -1))
    return out


def _open(path):
    try:
        return h5py.File(path, "r")
    except OSError as e:
        raise ReadError(f"{path}: cannot open as HDF5 ({e})") from None

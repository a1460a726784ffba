"""bodies.csv, the rigid bodies' time series of a run (docs/case-format.md, "bodies.csv"): a
header `time,body,name,...`, one row per body per sample.

  from talus_tools import bodies
  rocks = bodies.read(os.path.join(outdir, "bodies.csv"))   # {name: {column: array}}
  x = rocks["R1"]["x"]
"""
import csv

import numpy as np

from talus_tools.errors import ReadError


def read(path):
    """{body name: {column: 1-D array}} in the order the bodies first appear; the name column is
    the key. A missing or empty file raises ReadError."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise ReadError(f"{path}: {e.strerror} (a run with rigid bodies writes it)") from None
    if not rows:
        raise ReadError(f"{path}: no rows")
    if "name" not in rows[0]:
        raise ReadError(f"{path}: not a bodies CSV (no 'name' column)")
    out = {}
    try:
        for r in rows:
            d = out.setdefault(r.pop("name"), {})
            for k, v in r.items():
                d.setdefault(k, []).append(float(v))
    except (TypeError, ValueError) as e:
        raise ReadError(f"{path}: {e}") from None
    return {n: {k: np.array(v) for k, v in d.items()} for n, d in out.items()}


def body(bodies_read, name, path="bodies.csv"):
    """One body's columns, or ReadError naming the bodies there are."""
    if name not in bodies_read:
        raise ReadError(f"{path}: no body named {name} (bodies: {', '.join(bodies_read)})")
    return bodies_read[name]

"""probes.csv of a run, or the CSV of `talus measure` (docs/case-format.md, "probes.csv"): a
header whose first column is `time`, then one row of numbers per sample.

  from talus_tools import probes
  cols = probes.read(os.path.join(outdir, "probes.csv"))   # {column: array}, in header order
  t, ke = cols["time"], cols["soil.ke"]
"""
import csv

import numpy as np

from talus_tools.errors import ReadError


def read(path):
    """{column: 1-D array} in the header's order. Rows whose width differs from the header's
    (the last row of a run killed while writing it) are left out. Not a probe CSV, a field that
    is not a number or no sample raise ReadError."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise ReadError(f"{path}: {e.strerror}") from None
    header = rows[0] if rows else []
    if not header or header[0] != "time":
        raise ReadError(f"{path}: not a probe CSV (first column must be 'time')")
    try:
        data = np.array([[float(v) for v in r] for r in rows[1:] if len(r) == len(header)], dtype=float)
    except ValueError as e:
        raise ReadError(f"{path}: {e}") from None
    if data.size == 0:
        raise ReadError(f"{path}: no samples")
    return {name: data[:, k] for k, name in enumerate(header)}


def column(cols, name, path="probes.csv"):
    """cols[name], or ReadError naming the columns there are."""
    if name not in cols:
        raise ReadError(f"{path}: no column {name} (columns: {', '.join(cols)})")
    return cols[name]

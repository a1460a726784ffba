"""The slope study's measures tables (tools/study_measures.py: docs/study_measures_dp01.csv, ...),
one row per run, read as dicts; the study's scripts that compare resolutions or placements read
them through read().

  from talus_tools import measures_table
  rows = measures_table.read(["docs/study_measures_dp01.csv"], {"P1w_R"})
"""
import csv

from talus_tools.errors import ReadError


def read(paths, measures):
    """The rows of every table in paths, in order. Each table must have the columns scheme,
    angle_deg, dp and every name in measures, and those (but scheme) must be numbers; otherwise
    ReadError, one line naming file, line and column."""
    rows = []
    for p in paths:
        try:
            with open(p, newline="") as f:
                rd = csv.DictReader(f)
                need = {"scheme", "angle_deg", "dp"} | set(measures)
                missing = need - set(rd.fieldnames or [])
                if missing:
                    raise ReadError(f"{p}: line 1: header: expected the columns {', '.join(sorted(missing))}")
                for line, r in enumerate(rd, start=2):
                    for m in sorted(need - {"scheme"}):
                        try:
                            float(r[m])
                        except (TypeError, ValueError):
                            raise ReadError(f"{p}: line {line}: {m}: expected a number, got {r[m]!r}") from None
                    rows.append(r)
        except OSError as e:
            raise ReadError(f"{p}: {e.strerror}") from None
    return rows

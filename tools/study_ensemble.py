#!/usr/bin/env python3
"""The slope study's ensemble table again from measures tables (tools/study_measures.py), so
that runs measured in several sweeps, whose outputs need not all be on disk, reduce to one table:

  PYTHONPATH=tools tools/study_ensemble.py CSV [CSV ...] --out study_ensemble.csv

Every row of the tables (one per run) is grouped by scheme, angle, dp, placement and coupling,
and each group's measures (talus_tools.ensemble.STUDY_MEASURES) are reduced to their mean,
sample standard deviation, min and max, as study_measures.py writes them beside its table. A
case that appears twice (the same run measured again) is an error. Errors print one line to
stderr and exit 1.
"""
import argparse
import sys

from talus_tools import ReadError, ensemble, measures_table


def fail(msg):
    print(f"study_ensemble.py: error: {msg}", file=sys.stderr)
    sys.exit(1)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("csv", nargs="+")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    try:
        rows = measures_table.read(a.csv, set(ensemble.STUDY_MEASURES))
    except ReadError as e:
        fail(str(e))
    seen = set()
    for r in rows:
        key = (r.get("case", ""), r["dp"], r.get("rock_stress", ""))
        if key in seen:
            fail(f"{r.get('case', '')} at dp {r['dp']} ({r.get('rock_stress', '')}) is in the tables twice")
        seen.add(key)
    try:
        groups = ensemble.write_study_table(rows, a.out)
    except OSError as e:
        fail(f"{a.out}: {e.strerror}")
    for g in groups:
        print("%-3s %6s %6s %-7s %-6s n=%d  P1w_R %.4f +- %.4f" % (g["scheme"], g["angle_deg"], g["dp"], g["placement"],
                                                                g["rock_stress"], g["n"], g["P1w_R_mean"],
                                                                g["P1w_R_sd"]))
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The slope study's observed convergence, from the measures tables of several resolutions:

  PYTHONPATH=tools tools/study_convergence.py CSV [CSV ...] [--measures P1w_R,...] [--effect P1w_R]
                                              [--n-fallback] [--out FILE]

CSV: tables of tools/study_measures.py (docs/study_measures_dp01.csv, ..._dp005.csv, ...), one
row per run. Runs of one scheme, angle, seed and coupling at several dp are one series
(talus_tools.convergence: a seeded placement is the same rocks at every dp; the grid is not, and
its series says "grid"). Prints two markdown tables:

1. each measure of --measures for every series with two or more resolutions: its value at each
   dp, the finest value's error estimate (Richardson with the observed order where three
   resolutions converge monotonically, otherwise the last change) and that error against the
   value;
2. the rock effect X - N of --effect (default P1w_R, m) per scheme, angle, coupling and dp: the
   mean over placements, its spread (sample sd), its error estimate and whether |X - N|
   exceeds error + spread there ("resolved"); where one placement ran at a dp, the spread is
   that of the nearest coarser dp with two or more, named beside it. N is the run without
   rocks of that angle and dp;
   with --n-fallback, where none ran, the finest coarser one (say so: it assumes that the
   rock-free answer has converged there), and the table names the dp of the N it used.

--out FILE also writes table 2 as CSV. Errors print one line to stderr and exit 1.
"""
import argparse
import csv
import math
import sys

from talus_tools import ReadError, convergence, measures_table

MEASURES = ("P1w_R", "P2w_R", "front_advance_m", "displaced_area_m2", "slip_depth_m")


def fail(msg):
    print(f"study_convergence.py: error: {msg}", file=sys.stderr)
    sys.exit(1)


def name(key):
    scheme, angle, seed, coupling = key
    s = f"{scheme}{angle}" + (f"_r{seed}" if seed else (" grid" if scheme != "N" else ""))
    return s + (f" ({coupling})" if coupling not in ("", "none") else "")


def fmt(v, spec=".3f"):
    return "–" if v is None or (isinstance(v, float) and math.isnan(v)) else format(v, spec)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("csv", nargs="+")
    ap.add_argument("--measures", default=",".join(MEASURES))
    ap.add_argument("--effect", default="P1w_R")
    ap.add_argument("--n-fallback", action="store_true")
    ap.add_argument("--out")
    a = ap.parse_args()
    measures = [m for m in a.measures.split(",") if m]
    try:
        rows = measures_table.read(a.csv, set(measures) | {a.effect})
    except ReadError as e:
        fail(str(e))

    for m in measures:
        s = {k: v for k, v in convergence.series(rows, m).items() if len(v) >= 2}
        if not s:
            continue
        dps = sorted({d for v in s.values() for d in v}, reverse=True)
        print(f"\n{m}\n")
        print("| run | " + " | ".join(f"dp {d:g}" for d in dps) + " | error of the finest | method |")
        print("|---|" + "---|" * len(dps) + "---|---|")
        for k in sorted(s, key=lambda k: (k[0], float(k[1]), k[2], k[3])):
            try:
                _, f, err, how = convergence.estimate(s[k])
            except ValueError as e:
                fail(f"{name(k)}: {e}")
            rel = f" ({100 * err / abs(f):.0f} %)" if err is not None and f != 0 else ""
            print(f"| {name(k)} | " + " | ".join(fmt(s[k].get(d)) for d in dps) + f" | {fmt(err)}{rel} | {how} |")

    v = convergence.verdicts(rows, a.effect, a.n_fallback)
    print(f"\nrock effect on {a.effect}: X - N\n")
    print("| scheme | angle | coupling | dp | placements | X - N (mean) | against N | spread | error | verdict |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for g in v:
        n_at = "" if g["n_dp"] == g["dp"] else f" (N at dp {g['n_dp']:g})"
        sd_at = "" if g["spread_dp"] in (None, g["dp"]) else f" (dp {g['spread_dp']:g})"
        # Against N in per cent; where N's value is 0 (nothing slid on a standing slope) there is
        # no ratio to give.
        against = f"{100 * g['effect'] / g['n_value']:+.0f} %" if g["n_value"] != 0 else "–"
        print(f"| {g['scheme']} | {g['angle_deg']} | {g['rock_stress']} | {g['dp']:g} | {g['n']} | "
              f"{g['effect']:+.3f} | {against}{n_at} | {fmt(g['spread'])}{sd_at} | "
              f"{fmt(g['error'])} | {g['verdict']} |")
    if a.out:
        cols = ["scheme", "angle_deg", "rock_stress", "dp", "n", "effect", "n_value", "n_dp", "spread", "spread_dp",
                "error", "verdict"]
        try:
            with open(a.out, "w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=cols)
                w.writeheader()
                for g in v:
                    w.writerow({c: ("" if g[c] is None else g[c]) for c in cols})
        except OSError as e:
            fail(f"{a.out}: {e.strerror}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The slope study's soil measures (tools/talus_tools/slope_measures.py) of every finished case
of a `talus sweep`, beside the material probes P1 and P2:

  PYTHONPATH=tools tools/study_measures.py CASES_DIR SWEEP_OUT [--time 5] [--out FILE]
                                           [--series FILE2] [--series-every 0.05]

CASES_DIR is the directory of tools/study_cases.py (its study_cases.csv and NAME.xml), SWEEP_OUT
the sweep's output (SWEEP_OUT/NAME/parts/part_NNNN.h5, probes.csv). A case is finished when
SWEEP_OUT/NAME/sweep.done exists; the others are listed and left out. For each finished case
it reads the snapshot whose time is nearest --time (and says which time it used) and writes
one row of FILE (default SWEEP_OUT/study_measures.csv):

  case, scheme, angle_deg, dp, seed, placement, rock_stress,   seed: empty on the grid;
  time_s                                                       placement: grid or random;
                                                               rock_stress: the coupling (<soil
                                                               rock_stress>), none without rocks
  P1w_ux, P1w_uy, P1w_R, P1w_n, P2w_ux, P2w_uy, P2w_R, P2w_n   window probes (m; particles)
  runout_m, front_advance_m                                    toe run-out, its advance since t = 0
  displaced_area_m2, slip_depth_m                              area slid, slip depth below P1
  P1_R, P2_R                                                   the material probes (probes.csv)
                                                               at the sample nearest time_s
  particles, steps, threads, wall_s                            the run's cost (run.json; a run
                                                               resumed in segments sums them)

and one row per ensemble, the runs of one scheme, angle, dp and placement (the seeds of
tools/study_cases.py --seeds; a grid run is an ensemble of one) and coupling, to FILE's
study_ensemble.csv:

  scheme, angle_deg, dp, placement, rock_stress, n, members, then per measure of
  talus_tools.ensemble.STUDY_MEASURES its
  _mean, _sd (sample standard deviation, 0 for one run), _min and _max (talus_tools.ensemble)

With --series, FILE2 gets the material probes' time series of every finished case, one row per
sample every --series-every seconds up to the measures' time (the samples of probes.csv nearest
each multiple), so that Fig. 7 can be drawn with its bands from what docs/ keeps
(tools/study_bands.py --series):

  case, scheme, angle_deg, dp, seed, placement, rock_stress, time_s,
  P1_ux, P1_uy, P1_R, P2_ux, P2_uy, P2_R

The geometry (P1, P2, toe, H, dp) is read from each case file. Prints the tables. Errors print
one line to stderr and exit 1. numpy and h5py only.
"""
import argparse
import csv
import os
import sys

import numpy as np

from talus_tools import ReadError, ensemble
from talus_tools import probes as probes_csv
from talus_tools import run_summary
from talus_tools import slope_measures as sm
from talus_tools import study_list

COST = ["particles", "steps", "threads", "wall_s"]
HEADER = ["case", "scheme", "angle_deg", "dp", "seed", "placement", "rock_stress", "time_s"] + list(sm.COLUMNS) + \
         ["P1_R", "P2_R"] + COST


def fail(msg):
    print(f"study_measures.py: error: {msg}", file=sys.stderr)
    sys.exit(1)


def fmt(v):
    if isinstance(v, (int, np.integer)):
        return "%d" % v
    return "%.6g" % v


def material_probes(run_dir, t):
    """(P1_R, P2_R, sample time) of run_dir/probes.csv at the sample nearest t."""
    path = os.path.join(run_dir, "probes.csv")
    cols = probes_csv.read(path)
    k = int(np.argmin(np.abs(cols["time"] - t)))
    return (float(probes_csv.column(cols, "P1.R", path)[k]), float(probes_csv.column(cols, "P2.R", path)[k]),
            float(cols["time"][k]))


SERIES_HEADER = ["case", "scheme", "angle_deg", "dp", "seed", "placement", "rock_stress", "time_s",
                 "P1_ux", "P1_uy", "P1_R", "P2_ux", "P2_uy", "P2_R"]


def probe_series(run_dir, every, t_end):
    """[(t, P1_ux, P1_uy, P1_R, P2_ux, P2_uy, P2_R)] of run_dir/probes.csv at the samples nearest
    0, every, 2 every, ... up to t_end, each sample once."""
    path = os.path.join(run_dir, "probes.csv")
    cols = probes_csv.read(path)
    names = [f"{p}.{c}" for p in ("P1", "P2") for c in ("ux", "uy", "R")]
    vals = [probes_csv.column(cols, n, path) for n in names]
    t = cols["time"]
    out, seen = [], set()
    for k in range(int(round(t_end / every)) + 1):
        i = int(np.argmin(np.abs(t - k * every)))
        if i not in seen and abs(t[i] - k * every) <= 0.5 * every:
            seen.add(i)
            out.append((float(t[i]),) + tuple(float(v[i]) for v in vals))
    return out


def run_cost(run_dir):
    """[particles, steps, threads, wall_s] of run_dir/run.json as strings ("" where absent)."""
    try:
        s = run_summary.read(run_dir)
        return [str(s["particles"]["total"]), str(s["steps"]), str(s["threads"]), "%.1f" % s["wall_s"]]
    except (ReadError, KeyError, TypeError):
        return ["", "", "", ""]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("cases")
    ap.add_argument("sweep")
    ap.add_argument("--time", type=float, default=5.0)
    ap.add_argument("--out")
    ap.add_argument("--series", help="also the material probes' time series of every finished case (CSV)")
    ap.add_argument("--series-every", type=float, default=0.05, help="the series' sample interval (s)")
    args = ap.parse_args()
    if args.series_every <= 0:
        fail(f"--series-every: expected a positive interval, got {args.series_every:g}")
    for d in (args.cases, args.sweep):
        if not os.path.isdir(d):
            fail(f"{d}: no such directory")
    try:
        meta = study_list.read(args.cases)
    except ReadError as e:
        fail(str(e))
    out = args.out or os.path.join(args.sweep, "study_measures.csv")

    rows, table, unfinished, series = [], [], [], []
    for m in meta:
        c = m["case"]
        run_dir = os.path.join(args.sweep, c)
        if not os.path.exists(os.path.join(run_dir, "sweep.done")):
            unfinished.append(c)
            continue
        try:
            geo = sm.geometry_from_xml(os.path.join(args.cases, c + ".xml"))
            v = sm.read_run(run_dir, geo, args.time)
            p1r, p2r, tp = material_probes(run_dir, v["time_s"])
            coupling = sm.rock_coupling_from_xml(os.path.join(args.cases, c + ".xml"))
            cost = run_cost(run_dir)
            ser = probe_series(run_dir, args.series_every, v["time_s"]) if args.series else []
        except ReadError as e:
            fail(str(e))
        if abs(tp - v["time_s"]) > 0.02:
            print(f"study_measures.py: warning: {c}: probes.csv's nearest sample is at t = {tp:g} s, "
                  f"the snapshot at {v['time_s']:g} s", file=sys.stderr)
        print(f"{c}: t = {v['time_s']:g} s ({os.path.basename(v['snapshot'])}, nearest to --time {args.time:g})")
        seed = m.get("seed") or ""
        vals = [c, m["scheme"], m["angle_deg"], fmt(geo.dp), seed, ensemble.placement(seed), coupling,
                fmt(v["time_s"])] + [fmt(v[k]) for k in sm.COLUMNS] + [fmt(p1r), fmt(p2r)] + cost
        rows.append(vals)
        table.append((c, v, p1r, p2r))
        series += [vals[:7] + [fmt(x) for x in r] for r in ser]
    if not rows:
        fail(f"{args.sweep}: no finished case (no NAME/sweep.done)")
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    with open(out, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(HEADER)
        w.writerows(rows)

    if args.series:
        os.makedirs(os.path.dirname(os.path.abspath(args.series)), exist_ok=True)
        with open(args.series, "w", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(SERIES_HEADER)
            w.writerows(series)

    print("%-7s %6s %8s %8s %5s %8s %8s %5s %8s %8s %9s %7s" % (
        "case", "t", "P1w_R", "P1_R", "P1w_n", "P2w_R", "P2_R", "P2w_n", "runout", "advance", "area_m2", "slip"))
    for c, v, p1r, p2r in table:
        print("%-7s %6g %8.4f %8.4f %5d %8.4f %8.4f %5d %8.3f %8.3f %9.2f %7.3f" % (
            c, v["time_s"], v["P1w_R"], p1r, v["P1w_n"], v["P2w_R"], p2r, v["P2w_n"], v["runout_m"],
            v["front_advance_m"], v["displaced_area_m2"], v["slip_depth_m"]))
    out_e = os.path.join(os.path.dirname(os.path.abspath(out)), "study_ensemble.csv")
    groups = ensemble.write_study_table([dict(zip(HEADER, r)) for r in rows], out_e)
    print("%-3s %6s %6s %-7s %3s %18s %18s %16s" % ("", "angle", "dp", "layout", "n", "P1w_R mean +- sd",
                                                    "P2w_R mean +- sd", "area mean +- sd"))
    for g in groups:
        print("%-3s %6s %6s %-7s %3d %10.4f +- %.4f %10.4f +- %.4f %9.2f +- %.2f" % (
            g["scheme"], g["angle_deg"], g["dp"], g["placement"], g["n"], g["P1w_R_mean"], g["P1w_R_sd"],
            g["P2w_R_mean"], g["P2w_R_sd"], g["displaced_area_m2_mean"], g["displaced_area_m2_sd"]))
    if unfinished:
        print("not finished (no sweep.done), left out: " + ", ".join(unfinished))
    print(f"wrote {out} and {out_e}" + (f", and the series to {args.series}" if args.series else ""))


if __name__ == "__main__":
    main()

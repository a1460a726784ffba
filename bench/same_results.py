#!/usr/bin/env python3
"""Do two talus binaries give the same results? The check a change that must not move results
makes (docs/performance.md): the dam break to 0.2 s, T-Case 1 to 0.3 s, T-Case 2 to 1 s and the
45 deg slope with rocks to 0.5 s, each run by OLD and by NEW on the same thread count; then every
dataset of every group of every snapshot, and probes.csv and bodies.csv, compared.

  bench/same_results.py OLD_TALUS NEW_TALUS [--out out/same_results] [--threads 1]
                        [--only dambreak,tcase1,tcase2,slope] [--tmax-scale 1]

Prints one line per case: "bitwise equal", or the largest difference relative to the largest
magnitude of its dataset, and in which dataset and snapshot. Exit 0 when every case is bitwise
equal or within --tol (default 1e-10) relative; 1 otherwise.
"""
import argparse
import os
import subprocess
import sys

import h5py
import numpy as np

from talus_tools import bodies, probes, snapshots

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# (name, case file under xml_cases/, simulated time in s)
CASES = [("dambreak", "dambreak2d.xml", 0.2),
         ("tcase1", "tcase1_granular_collapse_E084.xml", 0.3),
         ("tcase2", "tcase2_cohesive_slope.xml", 1.0),
         ("slope", "slope45_earth_rock.xml", 0.5)]


def run(talus, case, out, tmax, threads):
    subprocess.run([talus, "gencase", case, out, "--force"], check=True, stdout=subprocess.DEVNULL)
    rc = subprocess.run([talus, "run", out, "--quiet", "--threads", str(threads), "--tmax", repr(tmax)],
                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
    if rc != 0:
        sys.exit(f"same_results: {talus} run {out}: exit {rc} (see {out}/run.log)")


def datasets(h5):
    """{path: array} of every numeric dataset in an open HDF5 file."""
    out = {}

    def visit(name, obj):
        if isinstance(obj, h5py.Dataset) and obj.dtype.kind in "fiu":
            out[name] = obj[()]
    h5.visititems(visit)
    return out


def series(outdir):
    """The probe and body series of a run as (label, {column: array}) pairs, read with the
    package's readers; absent files are skipped."""
    out = []
    path = os.path.join(outdir, "probes.csv")
    if os.path.exists(path):
        out.append(("probes.csv", probes.read(path)))
    path = os.path.join(outdir, "bodies.csv")
    if os.path.exists(path):
        for name, cols in bodies.read(path).items():
            out.append((f"bodies.csv {name}", cols))
    return out


def compare(label, da, db, worst):
    """Folds the datasets of one file (dicts {key: array}) into worst = [difference, where]:
    the largest difference relative to the largest |value| of its dataset; a dataset missing on
    one side or of another shape counts as infinite."""
    for key in sorted(set(da) | set(db)):
        x, y = da.get(key), db.get(key)
        if x is None or y is None or np.shape(x) != np.shape(y):
            worst[:] = [float("inf"), f"{label} {key}: missing or another shape"]
            return
        x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
        if np.array_equal(x, y, equal_nan=True):
            continue
        scale = np.nanmax(np.abs(x)) if x.size else 0.0
        rel = float(np.nanmax(np.abs(x - y)) / scale) if scale > 0 else float("inf")
        if rel > worst[0]:
            worst[:] = [rel, f"{label} {key}"]


def worst_difference(old, new):
    """(largest relative difference, where) over every snapshot, one pair of files at a time,
    and the probe and body series."""
    worst = [0.0, ""]
    a_snaps = snapshots.numbered(old)
    b_snaps = snapshots.numbered(new)
    if [n for n, _ in a_snaps] != [n for n, _ in b_snaps]:
        return float("inf"), f"snapshots {len(a_snaps)} against {len(b_snaps)}"
    for (_, a), (_, b) in zip(a_snaps, b_snaps):
        with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
            compare(os.path.basename(a), datasets(fa), datasets(fb), worst)
    sa, sb = dict(series(old)), dict(series(new))
    if set(sa) != set(sb):
        return float("inf"), f"series {sorted(sa)} against {sorted(sb)}"
    for label in sa:
        compare(label, sa[label], sb[label], worst)
    return worst[0], worst[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "same_results"))
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--only", default=",".join(c[0] for c in CASES))
    ap.add_argument("--tmax-scale", type=float, default=1.0, help="run each case to this fraction of its time")
    ap.add_argument("--tol", type=float, default=1e-10)
    args = ap.parse_args()
    wanted = args.only.split(",")
    unknown = [w for w in wanted if w not in [c[0] for c in CASES]]
    if unknown:
        sys.exit(f"same_results: unknown case {', '.join(unknown)} (cases: {', '.join(c[0] for c in CASES)})")
    ok = True
    for name, xml, tmax in CASES:
        if name not in wanted:
            continue
        t = tmax * args.tmax_scale
        dirs = {}
        for label, exe in (("old", args.old), ("new", args.new)):
            dirs[label] = os.path.join(args.out, f"{name}_{label}")
            run(exe, os.path.join(ROOT, "xml_cases", xml), dirs[label], t, args.threads)
        worst, where = worst_difference(dirs["old"], dirs["new"])
        if worst == 0:
            print(f"same_results: {name} to {t:g} s, {args.threads} thread(s): bitwise equal", flush=True)
        else:
            print(f"same_results: {name} to {t:g} s, {args.threads} thread(s): largest relative difference "
                  f"{worst:.3e} ({where})", flush=True)
        ok = ok and worst <= args.tol
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()

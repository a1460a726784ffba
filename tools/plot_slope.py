#!/usr/bin/env python3
"""One slope run at a glance (README's main job, the 45 deg earth-rock slope): the soil's
velocity magnitude at three times with the rocks drawn over it, and the displacement of the
material probes (P1 on the slope top, P2 at the toe, or whatever probes.csv holds) against time.

  tools/plot_slope.py OUTDIR [--png OUTDIR/slope.png] [--times 1,2.5,5]

Reads OUTDIR/parts/part_NNNN.h5 (groups soil, rock) and OUTDIR/probes.csv (columns NAME.ux,
NAME.uy, NAME.R of <material> probes). --times default: a fifth, half and all of the last
snapshot's time. Errors print one line and exit 1. As a module: velocity_panel(ax, snapshot)
draws one snapshot (tools/study_figures.py uses it for the study's Fig. 6).
"""
import argparse
import os
import sys

import numpy as np

from talus_tools import ReadError, snapshots
from talus_tools import probes as probes_csv


def fail(msg):
    print(f"plot_slope.py: error: {msg}", file=sys.stderr)
    sys.exit(1)


def snapshot_times(outdir):
    snaps = snapshots.paths(outdir, required=False)
    return snaps, np.array([snapshots.time_of(s) for s in snaps])


def velocity_panel(ax, snapshot, title_prefix=""):
    """|v| of the soil particles of one snapshot file, rocks in dark grey; returns the scatter
    (for a colour bar)."""
    import h5py
    with h5py.File(snapshot, "r") as h:
        x, v = h["soil/pos"][()], h["soil/vel"][()]
        speed = np.linalg.norm(v, axis=1)
        sc = ax.scatter(x[:, 0], x[:, 1], c=speed, s=1, cmap="jet", vmin=0,
                        vmax=max(0.5, float(np.percentile(speed, 99.5))), lw=0)
        if "rock" in h:
            xr = h["rock/pos"][()]
            ax.scatter(xr[:, 0], xr[:, 1], c="0.25", s=1, lw=0)
        ax.set_title(f"{title_prefix}t = {float(h.attrs['time']):g} s")
    ax.set_aspect("equal")
    return sc


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--png")
    ap.add_argument("--times")
    args = ap.parse_args()
    snaps, stimes = snapshot_times(args.outdir)
    if not snaps:
        fail(f"{args.outdir}/parts: no snapshots (run talus run first)")
    times = [float(t) for t in args.times.split(",")] if args.times else [stimes[-1] / 5, stimes[-1] / 2, stimes[-1]]
    ppath = os.path.join(args.outdir, "probes.csv")
    if not os.path.exists(ppath):
        fail(f"{ppath}: missing")
    try:
        col = probes_csv.read(ppath)
    except ReadError as e:
        fail(str(e))
    probes = [c[:-2] for c in col if c.endswith(".R")]
    if not probes:
        fail(f"{ppath}: no material probe (no column NAME.R)")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig = plt.figure(figsize=(15, 7.5))
    grid = fig.add_gridspec(2, 3, height_ratios=[1, 1.1])
    for k, t in enumerate(times):
        ax = fig.add_subplot(grid[0, k])
        sc = velocity_panel(ax, snaps[int(np.argmin(np.abs(stimes - t)))])
        fig.colorbar(sc, ax=ax, shrink=0.8, label="|v| (m/s)")
    ax = fig.add_subplot(grid[1, :])
    for k, p in enumerate(probes):
        ax.plot(col["time"], col[f"{p}.R"], "-", c=f"C{k}", label=f"{p}: R")
        ax.plot(col["time"], col[f"{p}.ux"], "--", c=f"C{k}", lw=0.9, label=f"{p}: ux")
        ax.plot(col["time"], col[f"{p}.uy"], ":", c=f"C{k}", lw=0.9, label=f"{p}: uy")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("displacement (m)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    fig.tight_layout()
    png = args.png or os.path.join(args.outdir, "slope.png")
    fig.savefig(png, dpi=100)
    print(f"plot_slope.py: wrote {png}; at t = {col['time'][-1]:g} s: " +
          ", ".join(f"{p} R = {col[p + '.R'][-1]:.3f} m" for p in probes))


if __name__ == "__main__":
    main()

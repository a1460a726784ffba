#!/usr/bin/env python3
"""Plot the rigid bodies of a Talus run from OUTDIR/bodies.csv (docs/case-format.md, "bodies.csv
columns"): the path of each body's centre over a snapshot of the particles, and against time
the displacement, the rotation, the speed and the force from the continuum. Optionally the
bodies' state at each snapshot (/bodies/ in parts/part_NNNN.h5, full precision) as a CSV.

  tools/plot_bodies.py OUTDIR [--png FILE] [--snapshot N] [--csv FILE] [--bodies a,b]

--png defaults to OUTDIR/bodies.png; --snapshot picks the snapshot drawn under the paths (the
last by default); --bodies limits the plot to the named bodies. 2D runs only (a 3D run's
bodies.csv is read, but only its x and z coordinates are drawn). Prints one line per body:
final displacement, rotation and speed. Errors print one line and exit with status 1.
numpy, matplotlib and h5py only.
"""
import argparse
import os
import sys

import numpy as np

from talus_tools import ReadError, snapshots
from talus_tools import bodies as bodies_csv


def fail(msg):
    print(f"plot_bodies.py: error: {msg}", file=sys.stderr)
    sys.exit(1)


def read_bodies(path):
    """{name: {column: array}} from bodies.csv, in body order."""
    try:
        return bodies_csv.read(path)
    except ReadError as e:
        fail(str(e))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--png")
    ap.add_argument("--snapshot", type=int, default=-1)
    ap.add_argument("--csv", help="write the bodies' state at every snapshot (full precision)")
    ap.add_argument("--bodies", help="comma-separated body names (default: all)")
    args = ap.parse_args()
    bodies = read_bodies(os.path.join(args.outdir, "bodies.csv"))
    if args.bodies:
        want = args.bodies.split(",")
        missing = [b for b in want if b not in bodies]
        if missing:
            fail(f"no body named {', '.join(missing)} (bodies: {', '.join(bodies)})")
        bodies = {b: bodies[b] for b in want}
    three_d = "z" in next(iter(bodies.values()))
    up = "z" if three_d else "y"
    ang = "angle" if not three_d else None

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import h5py

    snaps = snapshots.paths(args.outdir, required=False)
    if args.csv:
        if not snaps:
            fail(f"{args.outdir}/parts: no snapshots")
        with open(args.csv, "w") as f:
            names = list(read_bodies(os.path.join(args.outdir, "bodies.csv")))
            f.write("time,body,name,x,y,z,vx,vy,vz\n")
            for s in snaps:
                with h5py.File(s) as h:
                    if "bodies" not in h:
                        fail(f"{s}: no /bodies state")
                    x, v = h["bodies/x"][()], h["bodies/v"][()]
                    for b in range(x.shape[0]):
                        f.write("%.17g,%d,%s,%s,%s\n" % (h.attrs["time"], b, names[b],
                                                         ",".join("%.17g" % c for c in x[b]),
                                                         ",".join("%.17g" % c for c in v[b])))

    fig = plt.figure(figsize=(12, 8))
    ax0 = fig.add_subplot(2, 1, 1)
    if snaps:
        path = snaps[args.snapshot] if -len(snaps) <= args.snapshot < len(snaps) else None
        if path is None:
            fail(f"--snapshot {args.snapshot}: the run has {len(snaps)} snapshots")
        with h5py.File(path) as h:
            k = 2 if three_d else 1
            for g, colour in (("soil", "#a08850"), ("fluid", "#4a7fc0")):
                if g in h:
                    p = h[g + "/pos"][()]
                    ax0.scatter(p[:, 0], p[:, k], s=3, c=colour, lw=0)
            if "rock" in h:
                p, b = h["rock/pos"][()], h["rock/body"][()]
                ax0.scatter(p[:, 0], p[:, k], s=4, c=[f"C{i % 10}" for i in b], lw=0)
            t_snap = h.attrs["time"]
        sol = os.path.join(args.outdir, "parts", "solid.h5")
        if os.path.exists(sol):
            with h5py.File(sol) as h:
                p = h["solid/pos"][()]
                ax0.scatter(p[:, 0], p[:, 2 if three_d else 1], s=1, c="0.6", lw=0)
        ax0.set_title(f"particles at t = {t_snap:g} s; paths of the body centres")
    def colour(d):  # the body's colour, as its particles above
        return f"C{int(d['body'][0]) % 10}"

    for name, d in bodies.items():
        ax0.plot(d["x"], d[up], "-", lw=1.2, c="k")
        ax0.plot(d["x"][0], d[up][0], "o", ms=4, c=colour(d), label=name)
    ax0.set_aspect("equal")
    ax0.set_xlabel("x (m)")
    ax0.set_ylabel(f"{up} (m)")
    if len(bodies) <= 12:  # a legend of more names would cover the figure (the study: 188 rocks)
        ax0.legend(fontsize=8, loc="upper right")
    else:
        ax0.set_title(ax0.get_title() + f" ({len(bodies)} bodies)")

    axes = [fig.add_subplot(2, 4, 5 + i) for i in range(4)]
    for name, d in bodies.items():
        t = d["time"]
        disp = np.sqrt(sum(d["u" + c] ** 2 for c in (("x", "y", "z") if three_d else ("x", "y"))))
        speed = np.sqrt(sum(d["v" + c] ** 2 for c in (("x", "y", "z") if three_d else ("x", "y"))))
        force = np.sqrt(sum(d["f" + c] ** 2 for c in (("x", "y", "z") if three_d else ("x", "y"))))
        c = colour(d)
        axes[0].plot(t, disp, c=c, label=name)
        if ang:
            axes[1].plot(t, np.degrees(d[ang]), c=c, label=name)
        else:
            axes[1].plot(t, np.degrees(2 * np.arccos(np.clip(np.abs(d["qw"]), 0, 1))), c=c, label=name)
        axes[2].plot(t, speed, c=c, label=name)
        axes[3].plot(t, force, c=c, label=name)
        if len(bodies) <= 12:
            print(f"{name}: final displacement {disp[-1]:.4g} m, rotation "
                  f"{np.degrees(d[ang][-1]) if ang else np.degrees(2 * np.arccos(min(1.0, abs(d['qw'][-1])))):.4g} deg, "
                  f"speed {speed[-1]:.3g} m/s at t = {t[-1]:g} s")
    for a, lab in zip(axes, ("|displacement| (m)", "rotation (deg)" if ang else "rotation angle (deg)",
                             "speed (m/s)", "|force from continuum| (N/m)" if not three_d else "|force| (N)")):
        a.set_xlabel("t (s)")
        a.set_ylabel(lab)
        a.grid(alpha=0.3)
    fig.tight_layout()
    png = args.png or os.path.join(args.outdir, "bodies.png")
    fig.savefig(png, dpi=110)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The soil's velocity profile over height in a vertical strip of one snapshot: the mean
velocity of the soil particles with |x - X| < HALF_WIDTH, in bins of DY from the base up. It
shows the shear layer of a slide over its base, and whether a probe sits inside it.

  python3 -m talus_tools.velocity_profile SNAPSHOT.h5 --x 21.3 [--half-width 0.3] [--dy 0.05]
                                          [--ymax 1.0] [--group soil]

Prints one line per bin: the bin's middle height (m), the particle count, mean vx and vy (m/s),
then the height where vx first reaches 90 % of the strip's top bin (the layer's thickness).
docs/notes/study-history.md ("Why the toe does not converge") uses it on N45 at t = 0.5-2 s.
Errors print one line and exit with status 1.
"""
import argparse
import sys

import numpy as np

from talus_tools import snapshots
from talus_tools.errors import ReadError


def profile(pos, vel, x, half_width, dy, ymax):
    """[(y_mid, count, mean vx, mean vy)] of the particles in the strip, bins from y = 0."""
    strip = np.abs(pos[:, 0] - x) < half_width
    y, v = pos[strip, 1], vel[strip]
    rows = []
    for lo in np.arange(0.0, ymax, dy):
        m = (y >= lo) & (y < lo + dy)
        if m.any():
            rows.append((lo + 0.5 * dy, int(m.sum()), float(v[m, 0].mean()), float(v[m, 1].mean())))
    return rows


def layer_top(rows, share=0.9):
    """The first bin height where vx reaches `share` of the top bin's vx."""
    target = share * rows[-1][2]
    return next(r[0] for r in rows if r[2] >= target)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("snapshot")
    ap.add_argument("--x", type=float, required=True)
    ap.add_argument("--half-width", type=float, default=0.3)
    ap.add_argument("--dy", type=float, default=0.05)
    ap.add_argument("--ymax", type=float, default=1.0)
    ap.add_argument("--group", default="soil")
    a = ap.parse_args()
    try:
        g = snapshots.read_group(a.snapshot, a.group, ("pos", "vel"))
    except ReadError as e:
        sys.exit("velocity_profile: %s" % e)
    rows = profile(np.asarray(g["pos"]), np.asarray(g["vel"]), a.x, a.half_width, a.dy, a.ymax)
    if not rows:
        sys.exit("velocity_profile: no %s particle within %g m of x = %g below y = %g"
                 % (a.group, a.half_width, a.x, a.ymax))
    print("t = %g s, strip x = %g +- %g m" % (g["time"], a.x, a.half_width))
    print("  y (m)   n    vx (m/s)  vy (m/s)")
    for y, n, vx, vy in rows:
        print("  %.3f  %4d  %8.3f  %8.3f" % (y, n, vx, vy))
    print("vx reaches 90 %% of the top bin's %.3f m/s at y = %.3f m" % (rows[-1][2], layer_top(rows)))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Flowing soil converges with resolution: the phi = 30 deg column (xml_cases/column_phi30.xml,
bench/column_phi30.py) collapsed to rest at 1 s.

  column_phi30_check.py TALUS_EXE                          CI: dp 4 mm against the dp 1 mm figures
  column_phi30_check.py TALUS_EXE --dps 0.004,0.002,0.001  long: the convergence itself

Checks at every dp: the deposit has come to rest (kinetic energy below 1e-3 of its peak at 1 s)
and the height at the wall is the column's 0.1 m within 2 mm (the back of the column does not
move).

At one dp (CI, 4 mm; 17-29 s alone on 2 cores), against the dp 1 mm run (docs/validation.md, "A
phi = 30 deg column", the figures in FINE below): the surface angle within 1 deg of it (dp 4 mm
gave 19.83 against 19.70 deg), and the run-out within 3 % of it (dp 4 mm gave 0.326 against
0.3325 m, -2.0 %). These bands are what the coarse run supports, not a convergence proof.

At three dps, coarse to fine (long, about 30 min on 2 cores): each figure converges, the change
from the middle to the finest dp smaller than the change from the coarsest to the middle, for
the surface angle and for the run-out. Measured: the angle 19.83 / 19.74 / 19.70 deg converges
(observed order 1.1); the run-out 0.326 / 0.327 / 0.3325 m stays within 2 % but its change grows
from 1 to 5.5 mm, so this test fails on the run-out, which docs/validation.md reports as an
open finding.
"""
import argparse
import sys
import tempfile

from talus_tools import column_phi30

FINE = {"runout_m": 0.3325, "surface_angle_deg": 19.70}   # dp 1 mm, bench/column_phi30.py
TOL_ANGLE_DEG = 1.0
TOL_RUNOUT_REL = 0.03
KE_REST = 1e-3
WALL_HEIGHT, TOL_WALL = 0.1, 0.002


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("talus")
    ap.add_argument("--dps", default="0.004", help="one dp, or three coarse to fine")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--keep", help="run in this directory and keep it")
    args = ap.parse_args()
    dps = [float(s) for s in args.dps.split(",")]
    if len(dps) not in (1, 3):
        sys.exit("column_phi30_check.py: --dps takes one dp or three")
    out = args.keep or tempfile.mkdtemp(prefix="talus_column_phi30_")
    rows, _ = column_phi30.run_all(args.talus, dps, out, args.threads, [])
    if len(rows) != len(dps):
        print("FAIL: not every run finished (see %s)" % out)
        sys.exit(1)
    ok = True

    def check(cond, text):
        nonlocal ok
        ok = ok and cond
        print("%s: %s" % (text, "ok" if cond else "FAIL"))

    for r in rows:
        print("dp %g mm: run-out %.4f m, tip %.4f m, wall height %.4f m, surface angle %.2f deg, KE/peak %.1e"
              % (r["dp"] * 1000, r["runout_m"], r["tip_m"], r["wall_height_m"], r["surface_angle_deg"],
                 r["ke_last_over_peak"]))
        check(r["ke_last_over_peak"] < KE_REST, "  at rest (KE/peak < %g)" % KE_REST)
        check(abs(r["wall_height_m"] - WALL_HEIGHT) <= TOL_WALL,
              "  height at the wall within %g mm of %g m" % (TOL_WALL * 1000, WALL_HEIGHT))
    if len(rows) == 1:
        r = rows[0]
        d_ang = r["surface_angle_deg"] - FINE["surface_angle_deg"]
        d_run = r["runout_m"] / FINE["runout_m"] - 1
        check(abs(d_ang) <= TOL_ANGLE_DEG, "surface angle %+.2f deg from dp 1 mm's %.2f (within %g)"
              % (d_ang, FINE["surface_angle_deg"], TOL_ANGLE_DEG))
        check(abs(d_run) <= TOL_RUNOUT_REL, "run-out %+.1f %% from dp 1 mm's %.4f m (within %g %%)"
              % (100 * d_run, FINE["runout_m"], 100 * TOL_RUNOUT_REL))
    else:
        for key, unit in (("surface_angle_deg", "deg"), ("runout_m", "m")):
            v = [r[key] for r in rows]
            d1, d2 = v[1] - v[0], v[2] - v[1]
            p = column_phi30.observed_order(v)
            check(abs(d2) < abs(d1), "%s converges: changes %+.4g then %+.4g %s (observed order %s)"
                  % (key, d1, d2, unit, "none" if p is None else "%.2f" % p))
    print("column_phi30: %s" % ("ok" if ok else "FAIL"))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Convergence of flowing soil: a phi = 30 deg column (xml_cases/column_phi30.xml) at several dp.

The column is T-Case 1's (0.2 m x 0.1 m against a no-slip back wall, on a no-slip floor,
E 0.84 MPa, the validated soil configuration) with the friction angle of a sand, 30 deg. It has
no experiment; what it checks is that the deposit converges with resolution. For each dp the
case is written to OUT/cases/column_phi30_dpNmm.xml, and all of them run through one
`talus sweep` (so a killed campaign resumes where it stopped: start the same command again).
Each finished run is then measured on its last snapshot:

- run-out: where the deposit thins below 2 mm, as T-Case 1 measures it
  (talus_tools.tcases.tcase1, `runout`), and the tip, the farthest particle;
- the height at the wall;
- the surface angle: the least-squares line through the deposit's top h(x) (columns of width
  dp) where h lies between 20 % and 80 % of the height at the wall, as an angle below the
  horizontal;
- the kinetic energy against its peak (the deposit has come to rest when it is below 1e-3).

Prints one Markdown row per dp and, for three or more, the observed order of convergence of
each figure, p = ln(|f1 - f2| / |f2 - f3|) / ln 2 for dp halving (no order where the changes do
not shrink). Writes OUT/column_phi30.json.

  bench/column_phi30.py                                  (dp 4, 2, 1 mm; about 30 min on 2 cores)
  bench/column_phi30.py --dps 0.004,0.002 --out out/c30
  bench/column_phi30.py --dps 0.004 --set hourglass=0.1 --out out/c30_hg01   (a <soil> attribute)
"""
import argparse
import json
import os
import sys

from talus_tools.column_phi30 import observed_order, run_all
from talus_tools.paths import DEFAULT_TALUS, REPO


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--talus", default=DEFAULT_TALUS)
    ap.add_argument("--dps", default="0.004,0.002,0.001", help="comma-separated, coarse to fine")
    ap.add_argument("--out", default=os.path.join(REPO, "out", "column_phi30"))
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--set", action="append", default=[], metavar="ATTR=VALUE",
                    help="an attribute of <soil> (repeatable)")
    args = ap.parse_args()
    dps = [float(s) for s in args.dps.split(",")]
    rows, rc = run_all(args.talus, dps, args.out, args.threads, args.set)
    print("| dp [mm] | t [s] | run-out [m] | tip [m] | wall height [m] | surface angle [deg] (points) "
          "| KE / peak | wall time [s] |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        ang = "–" if r["surface_angle_deg"] is None else f"{r['surface_angle_deg']:.1f} ({r['surface_points']})"
        print(f"| {r['dp'] * 1000:g} | {r['time']:.2f} | {r['runout_m']:.3f} | {r['tip_m']:.3f} "
              f"| {r['wall_height_m']:.4f} | {ang} | {r['ke_last_over_peak']:.1e} | {r.get('wall_s', float('nan')):.0f} |")
    orders = {}
    if len(rows) >= 3:
        for key in ("runout_m", "tip_m", "wall_height_m", "surface_angle_deg"):
            vals = [r[key] for r in rows[-3:]]
            if None not in vals:
                p = observed_order(vals)
                orders[key] = p
                print(f"{key}: {' / '.join(f'{v:.4g}' for v in vals)}, observed order "
                      + ("none (the changes do not shrink)" if p is None else f"{p:.2f}"))
    with open(os.path.join(args.out, "column_phi30.json"), "w") as f:
        json.dump({"rows": rows, "orders": orders}, f, indent=1)
    sys.exit(rc)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Convergence of flowing soil: a phi = 30 deg column (xml_cases/column_phi30.xml) at several dp.

The column is T-Case 1's (0.2 m x 0.1 m against a no-slip back wall, on a no-slip floor,
E 0.84 MPa, the validated soil configuration) with the friction angle of a sand, 30 deg. It has
no experiment; what it checks is that the deposit converges with resolution. For each dp the
case is written to OUT/cases/column_phi30_dpNmm.xml, and all of them run through one
`talus sweep` (so a killed campaign resumes where it stopped: start the same command again).
Each finished run is then measured on its last snapshot:

- run-out: where the deposit thins below 2 mm, as T-Case 1 measures it
  (tools/tcase1_analysis.py, `runout`), and the tip, the farthest particle;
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
import math
import os
import subprocess
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))
from case_xml import set_attr  # noqa: E402
import tcase1_analysis as ta  # noqa: E402

CASE = os.path.join(ROOT, "xml_cases", "column_phi30.xml")
SURFACE_BAND = (0.2, 0.8)   # fraction of the height at the wall where the surface angle is fitted


def surface_angle(centres, h, wall_height, band=SURFACE_BAND):
    """Angle [deg] below the horizontal of the least-squares line through (centres, h) where
    band[0] * wall_height <= h <= band[1] * wall_height, and the number of points; None when
    fewer than 3 columns lie in the band."""
    sel = (h >= band[0] * wall_height) & (h <= band[1] * wall_height)
    if sel.sum() < 3:
        return None, int(sel.sum())
    a, _ = np.polyfit(centres[sel], h[sel], 1)
    return float(math.degrees(math.atan(-a))), int(sel.sum())


def measure(outdir):
    """The deposit's figures from the last snapshot of a finished run."""
    snaps = ta.list_snapshots(outdir)
    dp = ta.read_dp(outdir)
    last = ta.read_soil(snaps[-1][1], columns=("pos", "vel", "mass"))
    pos = last["pos"]
    centres, h = ta.deposit_surface(pos[:, 0], pos[:, 1], dp, pos[:, 0].max() + dp)
    angle, npts = surface_angle(centres, h, h[0])
    ke = [ta.kinetic_energy(s["vel"], s["mass"])
          for s in (ta.read_soil(p, columns=("vel", "mass")) for _, p in snaps)]
    return {"dp": dp, "time": last["time"], "runout_m": ta.runout(pos[:, 0], dp),
            "tip_m": float(pos[:, 0].max() + dp / 2), "wall_height_m": float(h[0]),
            "surface_angle_deg": angle, "surface_points": npts,
            "ke_last_over_peak": float(ke[-1] / max(ke)) if max(ke) > 0 else None}


def observed_order(values):
    """p for three successive values at dp halving, or None where the changes do not shrink."""
    d1, d2 = values[0] - values[1], values[1] - values[2]
    if d2 == 0 or abs(d2) >= abs(d1):
        return None
    return math.log(abs(d1) / abs(d2)) / math.log(2.0)


def run_all(talus, dps, out, threads, sets):
    """Writes the cases (dp and the --set attributes of <soil>), runs them through one
    `talus sweep` in OUT/runs, and measures each finished one. Returns (rows, sweep exit code):
    a row per finished run, coarse to fine, with its wall time."""
    cases = os.path.join(out, "cases")
    runs = os.path.join(out, "runs")
    os.makedirs(cases, exist_ok=True)
    xml = open(CASE).read()
    names = []
    for dp in dps:
        name = f"column_phi30_dp{dp * 1000:g}mm"
        names.append(name)
        path = os.path.join(cases, name + ".xml")
        text = set_attr(xml, "constants", "dp", f"{dp:g}")
        for kv in sets:
            attr, _, value = kv.partition("=")
            text = set_attr(text, "soil", attr, value)
        if not os.path.isfile(path) or open(path).read() != text:
            open(path, "w").write(text)
    rc = subprocess.run([talus, "sweep", *[os.path.join(cases, n + ".xml") for n in names],
                         "--out", runs, "--workers", "1", "--threads", str(threads), "--quiet"]).returncode
    rows = []
    for name in names:
        run = os.path.join(runs, name)
        if not os.path.isfile(os.path.join(run, "sweep.done")):
            print(f"{name}: not finished (see {run}/sweep.log)", file=sys.stderr)
            continue
        r = measure(run)
        for line in open(os.path.join(run, "run.log")):
            if line.startswith("wall time ="):
                r["wall_s"] = float(line.split()[3])
        rows.append(r)
    return rows, rc


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--talus", default=os.path.join(ROOT, "build", "release", "talus"))
    ap.add_argument("--dps", default="0.004,0.002,0.001", help="comma-separated, coarse to fine")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "column_phi30"))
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

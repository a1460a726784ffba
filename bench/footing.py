#!/usr/bin/env python3
"""Strip footing on weightless phi = 0 soil against Prandtl's q_u = (2 + pi) c, with its cost.

Runs xml_cases/footing_prandtl.xml (B = 0.2 m, c = 10 kPa) at each dp and footing speed,
pushed down by its prescribed motion to a given settlement, and prints one Markdown row per
run: B/dp, the speed, the pressure q/c = fy / (B c) from bodies.csv as the mean over each mm of
settlement, the last of those against 5.14, the wall time and the particle-steps per second.
--set changes attributes of <soil> (for example visco=1.0 or gradient_correction=bonet-lok).

  bench/footing.py                               (B/dp = 5, 10, 20 to 4 mm; ~5 min on 2 cores)
  bench/footing.py --dps 0.02 --speeds 0.01,0.002
  bench/footing.py --dps 0.02 --set visco=0.3
"""
import argparse
import os
import subprocess
import tempfile
import time

from talus_tools import run_summary
from talus_tools.footing import B, PRANDTL, add_run_args, make_case, pressure_per_mm, soil_settings


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dps", default="0.04,0.02,0.01")
    ap.add_argument("--speeds", default="0.01", help="footing speeds (m/s)")
    ap.add_argument("--settle", type=int, default=4, help="settlement to reach (mm)")
    add_run_args(ap)
    args = ap.parse_args()
    soil_set = soil_settings(args)
    out = args.outdir or tempfile.mkdtemp(prefix="talus_footing_")
    mm = " / ".join("%d–%d mm" % (k, k + 1) for k in range(args.settle))
    print("| B/dp | speed (m/s) | q/c at %s | last against 5.14 | wall (s) | particle-steps/s |" % mm)
    print("|---|---|---|---|---|---|")
    for dp in [float(d) for d in args.dps.split(",")]:
        for speed in [float(s) for s in args.speeds.split(",")]:
            d = os.path.join(out, "dp%g_v%g" % (dp, speed))
            os.makedirs(d, exist_ok=True)
            case = os.path.join(d, "case.xml")
            open(case, "w").write(make_case(dp, speed, args.settle, soil_set))
            run = os.path.join(d, "run")
            subprocess.run([args.talus, "gencase", case, run], check=True, stdout=subprocess.DEVNULL)
            t0 = time.time()
            subprocess.run([args.talus, "run", run, "--quiet", "--threads", str(args.threads)], check=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            wall = time.time() - t0
            q = pressure_per_mm(os.path.join(run, "bodies.csv"), args.settle)
            pss = run_summary.read(run)["particle_steps_per_s"]
            print("| %.0f | %g | %s | %+.1f %% | %.0f | %s M |" % (
                B / dp, speed, " / ".join("%.2f" % v for v in q), 100 * (q[-1] / PRANDTL - 1), wall,
                "%.2f" % (pss / 1e6)))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Time per particle-step against problem size (the limit: within 20 % of the smallest case's
from 10 thousand to 1 million particles; docs/performance.md, "Time per particle-step").

Generates the dam break (xml_cases/dambreak2d.xml) at several dp, from about 6,000 to about
1,000,000 particles (walls included), and runs each for about --particle-steps particle-steps
(at least 40 steps; tmax scaled with dp, since dt is proportional to dp) with --threads threads,
--repeat times, keeping the median wall time. Prints, from run.json:
particles, steps, wall time, ns per particle-step, particle-steps per second, bytes per
particle of the particle columns and of the whole process, and the ratio of ns per
particle-step to the smallest case's. The first steps of a dam break are its most regular
(particles still on the lattice), the same at every size.

  bench/scaling.py [--dps 0.02,0.01,0.005,0.0025,0.0015] [--particle-steps 4e7] [--repeat 3]

Another case: --case XML with --dt-per-dp, its time step per metre of dp (run.json gives dt_mean).
The soil (T-Case 1, E = 0.84 MPa: dt = 2.9e-5 s at dp = 2 mm), 10 thousand to 1 million soil
particles:

  bench/scaling.py --case xml_cases/tcase1_granular_collapse_E084_constphi.xml --dt-per-dp 0.0145 \
      --dps 0.0014,0.00045,0.00014
"""
import argparse
import os
import re
import subprocess
import tempfile

from talus_tools import run_summary
from talus_tools.case_xml import set_attr

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DT_PER_DP = 3.2e-5 / 0.01  # s per m of dp: the dam break's dt at dp = 0.01 m is about 3.2e-5 s


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--case", default=os.path.join(ROOT, "xml_cases", "dambreak2d.xml"))
    ap.add_argument("--dt-per-dp", type=float, default=DT_PER_DP,
                    help="the case's time step per metre of dp (default: the dam break's)")
    ap.add_argument("--dps", default="0.02,0.01,0.005,0.0025,0.0015")
    ap.add_argument("--particle-steps", type=float, default=4e7)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--talus", default=os.path.join(ROOT, "build", "release", "talus"))
    args = ap.parse_args()
    xml = open(args.case).read()
    work = tempfile.mkdtemp(prefix="talus_scaling_")
    rows = []
    for dp in args.dps.split(","):
        d = os.path.join(work, "dp" + dp)
        case = d + ".xml"
        open(case, "w").write(set_attr(xml, "constants", "dp", dp))
        n = int(re.search(r"continuum (\d+), solid (\d+)", subprocess.run(
            [args.talus, "gencase", case, d, "--force"], check=True, capture_output=True, text=True).stdout).group(1))
        steps = max(40, int(args.particle_steps / n))
        tmax = steps * args.dt_per_dp * float(dp)
        summaries = []
        for _ in range(args.repeat):
            subprocess.run([args.talus, "run", d, "--quiet", "--tmax", "%.6g" % tmax, "--threads", str(args.threads)],
                           check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            summaries.append(run_summary.read(d))
        s = sorted(summaries, key=lambda s: s["wall_s"])[len(summaries) // 2]
        store, rss = run_summary.bytes_per_particle(s)
        rows.append({"dp": dp, "n": s["particles"]["total"], "steps": s["steps"], "wall": s["wall_s"],
                     "ns": s["ns_per_particle_step"], "pss": s["particle_steps_per_s"], "store": store, "rss": rss})
        r = rows[-1]
        print("dp %s: %d particles, %d steps, %.2f s, %.0f ns/particle-step" % (dp, r["n"], r["steps"], r["wall"], r["ns"]), flush=True)
    base = rows[0]["ns"]
    print("| dp (m) | particles | steps | wall (s) | ns / particle-step | M particle-steps/s | B/particle (columns) | B/particle (process) | ns ratio |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print("| %s | %d | %d | %.2f | %.0f | %.2f | %d | %d | %.2f |" % (r["dp"], r["n"], r["steps"], r["wall"], r["ns"],
              r["pss"] * 1e-6, r["store"], r["rss"], r["ns"] / base))
    print("runs in %s" % work)


if __name__ == "__main__":
    main()

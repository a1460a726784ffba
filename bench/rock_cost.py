#!/usr/bin/env python3
"""What rigid bodies and their contacts cost, since a case should pay only for the physics it
uses (docs/performance.md, "What rocks cost"): two comparisons, alternately, --repeat times
each, over the first --tmax s:
  1. the rock drop (xml_cases/rock_drop.xml: a sand bed with three rocks, dp 0.02 m) against
     the same case with the three rock fills removed. The rocks add 275 solid particles to
     2,678; what they cost beyond that is the moving-solid grid (0.2 h skin, re-sorts), the
     reaction sums and the body update;
  2. the rockfall (xml_cases/rockfall_dem.xml: four rocks that hit each other and the walls)
     with its DEM contacts against the same case with contact="none": the cost of the contacts
     and their sub-steps.
Prints the median wall time, ns per particle-step and steps of each, and their ratio.

  bench/rock_cost.py [--repeat 3] [--tmax 0.5] [--threads 2]
"""
import argparse
import os
import re
import statistics
import subprocess
import tempfile

from talus_tools import run_summary

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(talus, case, out, tmax, threads):
    subprocess.run([talus, "gencase", case, out, "--force"], check=True, stdout=subprocess.DEVNULL)
    subprocess.run([talus, "run", out, "--quiet", "--tmax", str(tmax), "--threads", str(threads)],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    s = run_summary.read(out)
    return s["wall_s"], s["ns_per_particle_step"], s["steps"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--tmax", type=float, default=0.5)
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    talus = os.path.join(ROOT, "build", "release", "talus")
    src = open(os.path.join(ROOT, "xml_cases", "rock_drop.xml")).read()
    body = src.split("<geometry>", 1)[1]
    fills = re.findall(r'\n\s*<(?:box|circle|polygon)\s+material="granite"[^>]*/>', body)
    if len(fills) != 3:
        raise SystemExit("rock_cost.py: expected three granite fills in xml_cases/rock_drop.xml")
    bare = src
    for f in fills:
        bare = bare.replace(f, "")
    work = tempfile.mkdtemp(prefix="talus_rockcost_")
    cases = {"with rocks": os.path.join(work, "rocks.xml"), "no rocks": os.path.join(work, "bare.xml")}
    open(cases["with rocks"], "w").write(src)
    open(cases["no rocks"], "w").write(bare)
    compare(talus, cases, "with rocks", "no rocks", args, work)
    dem = open(os.path.join(ROOT, "xml_cases", "rockfall_dem.xml")).read()
    if dem.count('friction="0.65"/>') != 1:
        raise SystemExit("rock_cost.py: expected one <rock ... friction=\"0.65\"/> in rockfall_dem.xml")
    # Without contacts the rocks pass through the walls: a domain large enough that none leaves
    # it by --tmax 0.5 s, for both variants.
    dem = dem.replace('<domain min="-0.2 -0.2" max="2.2 2.0"/>', '<domain min="-3 -3" max="5 5"/>')
    cases2 = {"DEM contacts": os.path.join(work, "dem.xml"), "no contacts": os.path.join(work, "nodem.xml")}
    open(cases2["DEM contacts"], "w").write(dem)
    open(cases2["no contacts"], "w").write(dem.replace('friction="0.65"/>', 'friction="0.65" contact="none"/>'))
    compare(talus, cases2, "DEM contacts", "no contacts", args, work)


def compare(talus, cases, a, b, args, work):
    res = {k: [] for k in cases}
    for k in range(args.repeat):
        for name, case in cases.items():
            res[name].append(run(talus, case, os.path.join(work, "out"), args.tmax, args.threads))
            print("run %d %-12s %.2f s, %.1f ns/particle-step, %d steps" % ((k + 1, name) + res[name][-1]), flush=True)
    print("| case | median wall (s) | ns per particle-step | steps |")
    print("|---|---|---|---|")
    med = {}
    for name, r in res.items():
        med[name] = (statistics.median(x[0] for x in r), statistics.median(x[1] for x in r), r[0][2])
        print("| %s | %.2f | %.1f | %d |" % ((name,) + med[name]))
    print("ratio of ns per particle-step, %s / %s: %.3f" % (a, b, med[a][1] / med[b][1]))


if __name__ == "__main__":
    main()

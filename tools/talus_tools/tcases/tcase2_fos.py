#!/usr/bin/env python3
"""T-Case 2 factor of safety: Bishop (talus fos) against SPH strength reduction, with its cost.

For each slope (10 m: xml_cases/tcase2_cohesive_slope.xml, 5 m: ..._H5.xml) and each dp, runs
`talus fos` on the case at that dp and talus_tools.srf_sweep --bisect between 0.85 and 1.15 times
the Bishop value (settling to 1 s, reduction ramped over 1 s, failed when the crest moves
faster than 1 cm/s over 4 s to 5 s; docs/validation.md). Prints one Markdown row per run:
Bishop FoS, SPH FoS and its bracket, the error, the number of runs and their total wall time.

  python3 -m talus_tools.tcases.tcase2_fos                               (dp = 0.25 m, both slopes; ~3 min)
  python3 -m talus_tools.tcases.tcase2_fos --dps 0.25,0.125 --slopes 10  (the finer run costs ~8x per SRF)
  python3 -m talus_tools.tcases.tcase2_fos --cone plane-strain           (the seed paper's Eq. 8 cone)
  python3 -m talus_tools.tcases.tcase2_fos --set hourglass=0.2           (any attribute of <soil>, repeatable)
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

from talus_tools.case_xml import get_attr, set_attr
from talus_tools.paths import DEFAULT_TALUS, XML_CASES

CASES = {"10": "tcase2_cohesive_slope.xml", "5": "tcase2_cohesive_slope_H5.xml"}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dps", default="0.25")
    ap.add_argument("--slopes", default="10,5")
    ap.add_argument("--cone", help="override the cone of <soil> (plane-strain, plane-strain-flow, ...)")
    ap.add_argument("--set", action="append", default=[], metavar="ATTR=VALUE",
                    help="an attribute of <soil> (repeatable)")
    ap.add_argument("--tol", type=float, default=0.02)
    ap.add_argument("--outdir")
    ap.add_argument("--talus", default=DEFAULT_TALUS)
    args = ap.parse_args()
    out = args.outdir or tempfile.mkdtemp(prefix="talus_tcase2_fos_")
    print("| H (m) | dp (m) | cone | Bishop FoS | SPH FoS | bracket | error | runs | wall (s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for h in args.slopes.split(","):
        for dp in args.dps.split(","):
            xml = open(os.path.join(XML_CASES, CASES[h])).read()
            xml = set_attr(xml, "constants", "dp", dp)
            if args.cone:
                xml = set_attr(xml, "soil", "cone", args.cone)
            for attr, value in (kv.split("=", 1) for kv in args.set):
                xml = set_attr(xml, "soil", attr, value)
            cone = get_attr(xml, "soil", "cone") or "plane-strain"
            d = os.path.join(out, "H%s_dp%s_%s%s" % (h, dp, cone, "".join("_" + kv for kv in args.set)))
            os.makedirs(d, exist_ok=True)
            case = os.path.join(d, "case.xml")
            open(case, "w").write(xml)
            js = os.path.join(d, "fos.json")
            subprocess.run([args.talus, "fos", case, "--json", js], check=True, stdout=subprocess.DEVNULL)
            fb = json.load(open(js))["fos"]
            r = subprocess.run([sys.executable, "-m", "talus_tools.srf_sweep", case, "--bisect", "%.4f" % (0.85 * fb), "%.4f" % (1.15 * fb),
                                "--tol", str(args.tol), "--ramp", "1", "--window", "4", "--outdir", d,
                                "--talus", args.talus], capture_output=True, text=True)
            if r.returncode != 0:
                print("| %s | %s | %s | %.4f | sweep failed: %s |" % (h, dp, cone, fb, r.stderr.strip()))
                continue
            sw = json.load(open(os.path.join(d, "sweep.json")))
            wall = sum(x["wall_s"] for x in sw["runs"])
            print("| %s | %s | %s | %.4f | %.4f | [%.4f, %.4f] | %+.1f %% | %d | %.0f |"
                  % (h, dp, cone, fb, sw["fos"], sw["largest_standing"], sw["smallest_failed"],
                     100 * (sw["fos"] / fb - 1), len(sw["runs"]), wall), flush=True)
    print("runs in %s" % out)


if __name__ == "__main__":
    main()

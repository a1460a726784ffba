#!/usr/bin/env python3
"""T-Case 2's stable slope with strain softening (xml_cases/tcase2_cohesive_slope_H5_softening.xml):
its SPH factor of safety must lie between Bishop's with the residual and with the peak strength.

  python3 -m talus_tools.tcases.tcase2_softening_check TALUS_EXE [--keep DIR]

Bishop (`talus fos`) on the case as written gives the peak FoS (c, phi); the same with c = c_res
and phi = phi_res gives the residual one. The SPH FoS comes from talus_tools.srf_sweep's bisection
(settling to 1 s, the reduction ramped over 1 s, failed when the crest still moves faster than
1 cm/s over 4 to 5 s) from 0.9 x the residual FoS, which must stand, to 1.1 x the peak FoS,
which must fail, down to a bracket narrower than 0.02. The check: the whole bracket lies
strictly between the residual and the peak Bishop FoS. Measured (docs/validation.md): Bishop
0.782 / 1.297, SPH 1.218 +- 0.006 (without softening 1.279); about 7 min on 2 cores.
Exits 1 if the check fails.
"""
import json
import os
import subprocess
import sys

from talus_tools.case_xml import get_attr, set_attr
from talus_tools.paths import XML_CASES
from talus_tools.tcases.slope_checks import check_cli, talus_fos

CASE = os.path.join(XML_CASES, "tcase2_cohesive_slope_H5_softening.xml")


def main():
    args, work = check_cli(__doc__, "talus_tcase2_soft_")
    text = open(CASE).read()
    residual = set_attr(set_attr(text, "soil", "c", get_attr(text, "soil", "c_res")),
                        "soil", "phi", get_attr(text, "soil", "phi_res"))
    res_xml = os.path.join(work, "residual.xml")
    open(res_xml, "w").write(residual)
    f_peak = talus_fos(args.talus, CASE, os.path.join(work, "peak"))[1]["fos"]
    f_res = talus_fos(args.talus, res_xml, os.path.join(work, "residual"))[1]["fos"]
    print("Bishop FoS: peak %.4f, residual %.4f" % (f_peak, f_res))
    sweep = os.path.join(work, "sweep")
    r = subprocess.run([sys.executable, "-m", "talus_tools.srf_sweep", CASE, "--talus", args.talus,
                        "--bisect", "%.4f" % (0.9 * f_res), "%.4f" % (1.1 * f_peak), "--outdir", sweep])
    if r.returncode != 0:
        print("tcase2_softening: FAIL (the sweep did not finish, see %s)" % sweep)
        sys.exit(1)
    js = json.load(open(os.path.join(sweep, "sweep.json")))
    lo, hi = js["largest_standing"], js["smallest_failed"]
    ok = f_res < lo and hi < f_peak
    print("SPH FoS %.4f, bracket [%.4f, %.4f], between the residual %.4f and the peak %.4f: %s"
          % (js["fos"], lo, hi, f_res, f_peak, "ok" if ok else "FAIL"))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()

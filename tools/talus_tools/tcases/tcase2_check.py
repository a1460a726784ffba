#!/usr/bin/env python3
"""T-Case 2 validation (docs/validation.md): the 10 m and 5 m, 45 deg cohesive slopes of
xml_cases/ at their own resolution (dp = 0.25 m), against `talus fos` (Bishop).

  python3 -m talus_tools.tcases.tcase2_check TALUS_EXE [--keep DIR]

Checks, each with its tolerance:
  1. stable twin (H = 5 m, full strength): the largest particle displacement between the end
     of the damped settling (1 s) and 4 s is under 2 cm (the criterion of docs/validation.md);
     no particle is lost; no two particles closer than 0.5 dp (no clumping) at the end.
  2. hard case (H = 10 m, full strength) to 6 s: the run completes (no NaN guard), no particle
     lost, all positions finite, it fails (the largest particle displacement over 1 m), the
     kinetic energy never exceeds the potential energy released plus the settling stage's peak, and it is
     below 1 % of its peak at 6 s (the slide has come to rest). With hourglass control the
     slide stops at about 5.1 s (KE/peak 1.1 % at 5 s, 5e-5 at 5.5 s), later than the 5 s this
     check allowed before the control.
  3. SPH factor of safety within 10 % of Bishop (docs/validation.md), as a bracket: with the
     sweep protocol of talus_tools.srf_sweep (settling to 1 s, the reduction ramped over 1 s,
     failed when the crest still moves faster than 1 cm/s over 4 s to 5 s), SRF = 0.9 FoS_Bishop
     stands and SRF = 1.1 FoS_Bishop fails, for both slopes. The sweep's response is monotonic
     in SRF (docs/validation.md), so the SPH FoS lies in [0.9, 1.1] FoS_Bishop.
Prints every figure; exits 1 if a check fails.
"""
import argparse
import math
import os
import subprocess
import sys

from talus_tools import srf_sweep
from talus_tools.paths import XML_CASES
from talus_tools.tcases import tcase2
from talus_tools.tcases.slope_checks import Checks, check_cli, talus_fos

TOL_FOS = 0.10       # SPH FoS within 10 % of Bishop
TOL_STAND = 0.02     # m, displacement after settling of the stable twin over 3 s
MIN_GAP = 0.5        # x dp, closest particle pair at the end of the stable twin
FAIL_CREST = 1.0     # m, the failing slope's crest moves more than this by 5 s
KE_REST = 0.01       # x peak, kinetic energy at the end (6 s)
T_FAIL = 6.0         # s, the failing slope's run


def run(talus, xml, out, tmax=None):
    os.makedirs(out, exist_ok=True)
    subprocess.run([talus, "gencase", xml, out], check=True, stdout=subprocess.DEVNULL)
    cmd = [talus, "run", out, "--quiet"] + (["--tmax", str(tmax)] if tmax else [])
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)


def min_gap(pos):
    best = math.inf
    for i in range(len(pos) - 1):
        d = ((pos[i + 1:] - pos[i]) ** 2).sum(axis=1).min()
        best = min(best, d)
    return math.sqrt(best)


def main():
    args, work = check_cli(__doc__, "talus_tcase2_")
    check = Checks()

    cases = {h: os.path.join(XML_CASES, n) for h, n in
             ((10, "tcase2_cohesive_slope.xml"), (5, "tcase2_cohesive_slope_H5.xml"))}
    dp = 0.25
    fos = {}
    for h, xml in cases.items():
        js, fj = talus_fos(args.talus, xml, os.path.join(work, "H%d" % h))
        f = fj["fos"]
        fos[h] = (js, f)
        print("Bishop FoS H = %d m: %.4f" % (h, f))

    # 1. The stable twin.
    out5 = os.path.join(work, "H5")
    run(args.talus, cases[5], out5, tmax=4.0)
    res5, snaps5, _ = tcase2.analyse(out5, fos[5][0])
    check(res5["max_disp_after_settling"] < TOL_STAND,
          "H = 5 m stands: max displacement from 1 s to 4 s %.4f m < %.3f m"
          % (res5["max_disp_after_settling"], TOL_STAND))
    check(res5["particles_removed"] == 0, "H = 5 m: particles removed %s == 0" % res5["particles_removed"])
    gap = min_gap(snaps5[-1]["pos"]) / dp
    check(gap > MIN_GAP, "H = 5 m: closest particle pair at 4 s %.3f dp > %.2f dp (no clumping)" % (gap, MIN_GAP))

    # 2. The failing slope to T_FAIL.
    out10 = os.path.join(work, "H10")
    run(args.talus, cases[10], out10, tmax=T_FAIL)
    res10, _, _ = tcase2.analyse(out10, fos[10][0])
    en = res10["energy"]
    check(abs(res10["t_end"] - T_FAIL) < 1e-9 and res10["all_finite"],
          "H = 10 m runs to %.3f s with finite positions" % res10["t_end"])
    check(res10["particles_removed"] == 0, "H = 10 m: particles removed %s == 0" % res10["particles_removed"])
    check(res10["max_disp_end"] > FAIL_CREST, "H = 10 m fails: max displacement %.3f m > %.1f m"
          % (res10["max_disp_end"], FAIL_CREST))
    check(en["bounded"], "H = 10 m: kinetic energy <= released potential energy + settling peak "
          "(worst excess %.4g J/m)" % en["worst_excess"])
    check(en["ke_end"] < KE_REST * en["ke_peak"], "H = 10 m at rest by %g s: KE %.4g < %.2f x peak %.4g J/m"
          % (T_FAIL, en["ke_end"], KE_REST, en["ke_peak"]))
    print("H = 10 m slide: IoU with the Bishop slide mass %.3f; %d particles at the tension apex at most"
          % (res10["slide"]["iou"], max(r[1] for r in res10.get("apex_particles_by_time", [(0, 0)]))))

    # 3. SPH FoS within 10 % of Bishop.
    for h, xml in cases.items():
        text = open(xml).read()
        for factor, want_fail in ((1 - TOL_FOS, False), (1 + TOL_FOS, True)):
            srf = factor * fos[h][1]
            sweep = argparse.Namespace(outdir=os.path.join(work, "sweep_H%d" % h), t0=1.0, ramp=1.0, window=4.0,
                                       tout=0.5, last=1.0, v_fail=0.01, probe="crest", energy="soil",
                                       dp=None, threads=None, talus=args.talus)
            r = srf_sweep.run_one(sweep, text, srf)
            check(r["failed"] == want_fail, "H = %d m at SRF %.4f (%.2f x Bishop) %s (crest speed over 4-5 s "
                  "%.2e m/s, threshold 1e-2)" % (h, srf, factor, "fails" if r["failed"] else "stands",
                                                 r["end_speed"]))
    print("work directory: %s" % work)
    sys.exit(0 if check.ok else 1)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Strip footing on weightless soil against plasticity theory (xml_cases/footing_prandtl.xml,
B = 0.2 m, c = 10 kPa, pushed at 10 mm/s).

  footing_check.py TALUS_EXE [--dp 0.02] [--tol 0.15] [--phi 0|20] [--set ATTR=VALUE ...]

--phi 0 (the case as written, to 6 mm of settlement, 3 % of B): Prandtl's (2 + pi) c = 5.14 c.
  1. the limit pressure, q/c averaged over the last mm of settlement (5-6 mm), lies within
     --tol of (2 + pi) = 5.14: 15 % at B/dp = 10 (CI; measured -9.2 %), 10 % at B/dp = 20
     (the long test; measured docs/validation.md);
  2. the load has levelled off without collapsing: the last mm carries at least 95 % of the
     largest 1-mm mean (a stress field ruined by particle-scale modes loses its load: 0.9 c
     without artificial viscosity or hourglass control);
  3. it never collapsed on the way: every 1-mm mean is at least 90 % of the largest before it
     (a wall stress that leaves the yield cone at the footing's corners once gave 4.63 c and
     then 2.45 c, before it recovered to 4.74 c by 6 mm, which checks 1 and 2 do not see).
--phi 20 (phi = psi = 20 deg, associated flow, on the case's plane-strain-flow cone, which for
  psi = phi matches Mohr-Coulomb in plane strain; to 14 mm of settlement, 7 % of B):
  Prandtl-Reissner q_u = c N_c (reissner_nc below), N_c = 14.83.
  1. the limit pressure, the largest 1-mm mean of q/c (the load peaks at 7-10 mm and then
     falls, docs/validation.md), lies within --tol of 14.83 (the long tests: 15 %);
  2. the peak is a peak of the curve and not its last point: at least one later 1-mm mean
     (the load has stopped rising before the run ends).
--set changes attributes of <soil>, as bench/footing.py's (e.g. wall_shear=equilibrium).
Prints every figure; exits 1 if a check fails.
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile

from talus_tools import footing

SETTLE_MM = {0: 6, 20: 14}
SPEED = 0.01        # m/s
PLATEAU = 0.95      # last mm against the largest 1-mm mean (phi = 0)
NO_COLLAPSE = 0.90  # each 1-mm mean against the largest before it (phi = 0)
# phi = 20 deg with associated flow; the case's plane-strain-flow cone is then Mohr-Coulomb in
# plane strain for psi = phi (the seed's Eq. 8 cone).
PHI20_SET = [("phi", "20"), ("psi", "20")]


def reissner_nc(phi_deg):
    """N_c = (N_q - 1) cot(phi), N_q = exp(pi tan phi) tan^2(45 deg + phi/2) (Prandtl-Reissner)."""
    t = math.tan(math.radians(phi_deg))
    nq = math.exp(math.pi * t) * math.tan(math.radians(45 + phi_deg / 2)) ** 2
    return (nq - 1) / t


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("talus")
    ap.add_argument("--dp", type=float, default=0.02)
    ap.add_argument("--tol", type=float, default=0.15)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--phi", type=int, choices=[0, 20], default=0,
                    help="0: Prandtl (the case as written); 20: associated flow against N_c = 14.83")
    ap.add_argument("--set", action="append", default=[], metavar="ATTR=VALUE",
                    help="an attribute of <soil>, as bench/footing.py --set")
    args = ap.parse_args()
    soil_set = footing.soil_settings(args)
    if any(len(kv) != 2 for kv in soil_set):
        sys.exit("footing_check.py: --set expects ATTR=VALUE")
    settle = SETTLE_MM[args.phi]
    with tempfile.TemporaryDirectory(prefix="talus_footing_check_") as tmp:
        case = os.path.join(tmp, "case.xml")
        open(case, "w").write(footing.make_case(args.dp, SPEED, settle, (PHI20_SET if args.phi else []) + soil_set))
        run = os.path.join(tmp, "run")
        subprocess.run([args.talus, "gencase", case, run], check=True, stdout=subprocess.DEVNULL)
        subprocess.run([args.talus, "run", run, "--quiet", "--threads", str(args.threads)],
                       check=True, stdout=subprocess.DEVNULL)
        q = footing.pressure_per_mm(os.path.join(run, "bodies.csv"), settle)
    print("B/dp = %.0f, phi = %d deg%s: q/c per mm of settlement %s" % (
        footing.B / args.dp, args.phi, "".join(", %s=%s" % kv for kv in soil_set),
        " / ".join("%.2f" % v for v in q)))
    if args.phi == 0:
        err = q[-1] / footing.PRANDTL - 1
        c1 = abs(err) <= args.tol and math.isfinite(err)
        print("1. q/c at %d-%d mm = %.3f against %.3f: %+.1f %% (tolerance %.0f %%): %s" % (
            settle - 1, settle, q[-1], footing.PRANDTL, 100 * err, 100 * args.tol,
            "ok" if c1 else "FAIL"))
        c2 = q[-1] >= PLATEAU * max(q)
        print("2. last mm %.3f against the largest 1-mm mean %.3f (at least %.0f %%): %s" % (
            q[-1], max(q), 100 * PLATEAU, "ok" if c2 else "FAIL"))
        drops = [q[k] / max(q[:k]) for k in range(1, len(q)) if max(q[:k]) > 0]
        worst = min(drops) if drops else 1.0
        c3 = worst >= NO_COLLAPSE
        print("3. the smallest 1-mm mean against the largest before it: %.1f %% (at least %.0f %%): %s" % (
            100 * worst, 100 * NO_COLLAPSE, "ok" if c3 else "FAIL"))
        c2 = c2 and c3
    else:
        nc = reissner_nc(args.phi)
        k = max(range(len(q)), key=lambda i: q[i])
        err = q[k] / nc - 1
        c1 = abs(err) <= args.tol and math.isfinite(err)
        print("1. peak q/c = %.3f at %d-%d mm against N_c = %.3f: %+.1f %% (tolerance %.0f %%): %s" % (
            q[k], k, k + 1, nc, 100 * err, 100 * args.tol, "ok" if c1 else "FAIL"))
        c2 = k < len(q) - 1
        print("2. the peak lies before the last mm (%d of %d): %s" % (k + 1, len(q), "ok" if c2 else "FAIL"))
    ok = c1 and c2
    sys.exit(0 if ok else 1)

if __name__ == "__main__":
    main()

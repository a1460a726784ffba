#!/usr/bin/env python3
"""The upper-bound check of the soil-rock coupling on T-Case 2's slope.

Theorem (limit analysis): in a perfectly plastic soil with associated flow, rigid inclusions
bonded to it shrink the set of kinematically admissible mechanisms, so they cannot lower the
collapse load. With rocks as heavy as the soil (no load added) the factor of safety by strength
reduction with rocks is at least the one without. The check: xml_cases/tcase2_cohesive_slope.xml
with psi = phi = 20 deg (associated; strength reduction reduces tan(psi) with tan(phi), so the
flow stays associated), once without rocks (N) and once with ROCKS: 1 m squares (4 x 4
particles at dp 0.25 m), rho 2100 kg/m^3 as the soil, no-slip, on a 2 m grid kept 0.75 m
inside the slope's surface, base and back wall (38 rocks, 19 % of the slope body). A control,
W, puts fixed no-slip walls where the rocks are: they can neither move nor weigh, so the
theorem puts W above R (and N).

  python3 -m talus_tools.tcases.upper_bound cases OUTDIR [--dp 0.25] [--srf 0.88,0.9,...]
      writes OUTDIR/N.xml and OUTDIR/R.xml, and with --srf one case per scheme and factor,
      OUTDIR/{N,R,W}_srf_F.xml, set up as talus_tools.srf_sweep sets its runs up (reduction from
      1 s over 1 s, to 5 s): a set that `talus sweep` runs and resumes
  python3 -m talus_tools.tcases.upper_bound judge SWEEP_OUT
      judges each finished {N,R,W}_srf_F run as srf_sweep does (the crest still moving at
      1 cm/s over the last second: failed) and prints each scheme's bracket

The bisections themselves: python3 -m talus_tools.srf_sweep OUTDIR/N.xml --bisect 0.8 1.2 ...
Measured (dp 0.25 m, docs/validation.md): N 0.919 +- 0.006, R 0.903 +- 0.009: the rocks lower
the factor of safety by 1.7 %, which the theorem forbids.
"""
import argparse
import glob
import math
import os
import sys

from talus_tools import srf_sweep
from talus_tools.case_xml import set_attr, set_attr_all
from talus_tools.paths import XML_CASES

CASE = os.path.join(XML_CASES, "tcase2_cohesive_slope.xml")
ROCK = '<rock name="rock" rho="2100" E="50e9" nu="0.25" slip="noslip"/>'
SIZE, PITCH, CLEAR = 1.0, 2.0, 0.75
SLOPE = '<polygon material="clay" points="0 0  25 0  15 10  0 10"/>'
# N: no rocks; R: the rocks; W: the control, the same squares as fixed walls.
SCHEMES = ("N", "R", "W")


def inside(cx, cy):
    """Whether the rock centred at (cx, cy) lies CLEAR inside T-Case 2's slope body: above the
    base, below the top (y = 10), off the back wall, and behind the face x + y = 25."""
    a, c = SIZE, CLEAR
    if cx - a / 2 < c or cy - a / 2 < c or cy + a / 2 > 10 - c:
        return False
    return all((x + y - 25) / math.sqrt(2) <= -c for x in (cx - a / 2, cx + a / 2) for y in (cy - a / 2, cy + a / 2))


def rocks():
    return [(1.25 + PITCH * i, 1.25 + PITCH * j) for i in range(13) for j in range(5)
            if inside(1.25 + PITCH * i, 1.25 + PITCH * j)]


def boxes_xml(material, named):
    """One <box> per rock square; a rock's box names its body (r0, r1, ...), a wall's none."""
    return "".join('\n    <box material="%s"%s min="%g %g" max="%g %g"/>'
                   % (material, ' name="r%d"' % k if named else "", x - SIZE / 2, y - SIZE / 2, x + SIZE / 2,
                      y + SIZE / 2) for k, (x, y) in enumerate(rocks()))


def scheme_xml(scheme, dp):
    xml = open(CASE).read()
    if 'psi="0"' not in xml or SLOPE not in xml:
        sys.exit("upper_bound: %s no longer has psi=\"0\" and the slope polygon this check edits" % CASE)
    xml = set_attr(xml.replace('psi="0"', 'psi="20"'), "constants", "dp", "%g" % dp)
    if scheme == "R":
        xml = xml.replace('    <wall name="base" slip="noslip"/>', '    <wall name="base" slip="noslip"/>\n    ' + ROCK)
        xml = xml.replace(SLOPE, SLOPE + boxes_xml("rock", True))
    elif scheme == "W":
        # The control: the same squares as fixed no-slip walls. They cannot move and carry no
        # weight, so the theorem puts W's factor of safety above R's.
        xml = xml.replace('    <wall name="base" slip="noslip"/>',
                          '    <wall name="base" slip="noslip"/>\n    <wall name="inclusion" slip="noslip"/>')
        xml = xml.replace(SLOPE, SLOPE + boxes_xml("inclusion", False))
    return xml


def srf_xml(xml, srf, t0=1.0, ramp=1.0, window=4.0, tout=0.5):
    text = set_attr_all(xml, "soil", "srf", "%.6g" % srf)
    text = set_attr_all(text, "soil", "srf_from", "%.6g" % t0)
    text = set_attr_all(text, "soil", "srf_ramp", "%.6g" % ramp)
    text = set_attr(text, "execution", "tmax", "%.6g" % (t0 + window))
    return set_attr(text, "execution", "tout", "%.6g" % tout)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("cases")
    c.add_argument("outdir")
    c.add_argument("--dp", type=float, default=0.25)
    c.add_argument("--srf", default="")
    j = sub.add_parser("judge")
    j.add_argument("sweep_out")
    args = ap.parse_args()
    if args.cmd == "cases":
        os.makedirs(args.outdir, exist_ok=True)
        for s in SCHEMES:
            xml = scheme_xml(s, args.dp)
            open(os.path.join(args.outdir, s + ".xml"), "w").write(xml)
            for f in (float(v) for v in args.srf.split(",") if v):
                open(os.path.join(args.outdir, "%s_srf_%.4f.xml" % (s, f)), "w").write(srf_xml(xml, f))
        print("upper_bound: %d rocks of %g m; cases in %s" % (len(rocks()), SIZE, args.outdir))
        return
    judge = argparse.Namespace(probe="crest", energy="soil", t0=1.0, window=4.0, last=1.0, v_fail=0.01)
    for s in SCHEMES:
        runs = []
        for d in sorted(glob.glob(os.path.join(args.sweep_out, s + "_srf_*"))):
            if os.path.exists(os.path.join(d, "sweep.done")):
                runs.append(srf_sweep.evaluate(judge, d, float(os.path.basename(d).split("_")[-1])))
        stand = [r["srf"] for r in runs if not r["failed"]]
        fail = [r["srf"] for r in runs if r["failed"]]
        print("%s: %s; largest standing %s, smallest failed %s" % (
            s, ", ".join("%.4f %s" % (r["srf"], "failed" if r["failed"] else "stands") for r in runs),
            max(stand) if stand else "-", min(fail) if fail else "-"))


if __name__ == "__main__":
    main()

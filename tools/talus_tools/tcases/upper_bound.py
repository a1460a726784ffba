#!/usr/bin/env python3
"""The upper-bound check of the soil-rock coupling on T-Case 2's slope.

Theorem (limit analysis): in a perfectly plastic soil with associated flow, rigid inclusions
bonded to it shrink the set of kinematically admissible mechanisms, so they cannot lower the
collapse load. With rocks as heavy as the soil (no load added) the factor of safety by strength
reduction with rocks is at least the one without. The check: xml_cases/tcase2_cohesive_slope.xml
with psi = phi = 20 deg (associated; strength reduction reduces tan(psi) with tan(phi), so the
flow stays associated), once without rocks (N) and once with ROCKS: 1 m squares (4 x 4
particles at dp 0.25 m), rho 2100 kg/m^3 as the soil, no-slip, on a 2 m grid kept 0.75 m
inside the slope's surface, base and back wall (38 rocks, 19 % of the slope body). Controls,
each the same squares:
  W  fixed no-slip walls: they can neither move nor weigh, so the theorem puts W above R (and N);
  H  the rocks of R held where they are by a zero <motion>: the rock coupling's terms on fixed
     bodies, which should give W;
  S  soil that does not yield (the clay with c = 1e8 Pa, its weight and stiffness): the same
     limit problem as R, a region that can only move rigidly in a mechanism, discretised with
     soil-soil pairs instead of the rock coupling. In limit analysis S and R have one collapse
     load, so S is the coupling-free reference for R.

  python3 -m talus_tools.tcases.upper_bound cases OUTDIR [--dp 0.25] [--srf 0.88,0.9,...]
                                                     [--rock-stress adami|skin]
      writes OUTDIR/N.xml and OUTDIR/R.xml, and with --srf one case per scheme and factor,
      OUTDIR/{N,R,W,H,S}_srf_F.xml, set up as talus_tools.srf_sweep sets its runs up (reduction from
      1 s over 1 s, to 5 s): a set that `talus sweep` runs and resumes
  python3 -m talus_tools.tcases.upper_bound judge SWEEP_OUT
      judges each finished {N,R,W,H,S}_srf_F run as srf_sweep does (the crest still moving at
      1 cm/s over the last second: failed) and prints each scheme's bracket

  python3 -m talus_tools.tcases.upper_bound inclusions RUN_N RUN_X [--time 1]
      how the inclusions of run RUN_X (an R, H or S run) move against the rock-free soil of
      RUN_N at the same place: per inclusion whose square's soil moved 1 cm or more in RUN_N,
      the inclusion's displacement over that soil's (1: the inclusion goes with the soil as if
      it were not there), and the first soil layer's velocity relative to the inclusion's
      rigid motion over the inclusion's speed (0: bonded)

The bisections themselves: python3 -m talus_tools.srf_sweep OUTDIR/N.xml --bisect 0.8 1.2 ...
Measured (docs/validation.md, "The upper-bound check"): dp 0.25 m, N 0.919 +- 0.006, R 0.903
+- 0.009 (the rocks lower the factor of safety by 1.7 %, which the theorem forbids), S 1.065
+- 0.009, W 1.084 +- 0.009, H as W; dp 0.125 m, N and R 0.92-0.94, S 1.00-1.04.
"""
import argparse
import glob
import math
import os
import sys

import numpy as np

from talus_tools import snapshots

from talus_tools import srf_sweep
from talus_tools.case_xml import set_attr, set_attr_all
from talus_tools.paths import XML_CASES

CASE = os.path.join(XML_CASES, "tcase2_cohesive_slope.xml")
ROCK = '<rock name="rock" rho="2100" E="50e9" nu="0.25" slip="noslip"/>'
SIZE, PITCH, CLEAR = 1.0, 2.0, 0.75
SLOPE = '<polygon material="clay" points="0 0  25 0  15 10  0 10"/>'
# N: no rocks; R: the rocks; W, H, S: the controls (module docstring).
SCHEMES = ("N", "R", "W", "H", "S")
# The strong soil of S: cohesion far above any stress in a 10 m slope (about 2e5 Pa).
STRONG_C = "1e8"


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


def strong_soil(xml):
    """The clay's <soil> element again as "strong", with cohesion STRONG_C: the inclusions of S."""
    start = xml.index('<soil name="clay"')
    elem = xml[start:xml.index("/>", start) + 2]
    if ' c="' not in elem:
        sys.exit("upper_bound: the clay of %s has no c attribute to raise" % CASE)
    strong = set_attr(elem.replace('name="clay"', 'name="strong"'), "soil", "c", STRONG_C)
    return xml.replace(elem, elem + "\n    " + strong)


def held_motion():
    """A <motion> for every rock of R whose one segment starts after any run ends: before it
    each body is held where the case put it."""
    return "  <motion>\n%s  </motion>\n" % "".join(
        '    <body name="r%d" start="1e9"><rect duration="1" vel="0 0"/></body>\n' % k for k in range(len(rocks())))


def scheme_xml(scheme, dp):
    xml = open(CASE).read()
    if 'psi="0"' not in xml or SLOPE not in xml:
        sys.exit("upper_bound: %s no longer has psi=\"0\" and the slope polygon this check edits" % CASE)
    xml = set_attr(xml.replace('psi="0"', 'psi="20"'), "constants", "dp", "%g" % dp)
    if scheme in ("R", "H"):
        xml = xml.replace('    <wall name="base" slip="noslip"/>', '    <wall name="base" slip="noslip"/>\n    ' + ROCK)
        xml = xml.replace(SLOPE, SLOPE + boxes_xml("rock", True))
        if scheme == "H":
            xml = xml.replace("</talus>", held_motion() + "</talus>")
    elif scheme == "S":
        xml = strong_soil(xml).replace(SLOPE, SLOPE + boxes_xml("strong", False))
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


def snapshot_at(run, t):
    """The path of RUN's snapshot nearest to time t."""
    return min(snapshots.paths(run), key=lambda p: abs(snapshots.time_of(p) - t))


def inclusion_parts(path):
    """[(positions, velocities, displacement)] of each inclusion of one snapshot, in the order
    of rocks(): a rock body's particles (R, H) or the strong soil's particles whose initial
    position lies in each square (S)."""
    soil = snapshots.read_group(path, "soil", ("pos", "vel", "disp", "mat"))
    x0 = soil["pos"][:, :2] - soil["disp"][:, :2]
    out = []
    try:
        rock = snapshots.read_group(path, "rock", ("pos", "vel", "body"))
        body = snapshots.read_group(path, "bodies", ("x", "x0"))
    except Exception:
        rock = None
    for k, c in enumerate(rocks()):
        if rock is not None and len(rock["body"]):
            sel = rock["body"] == k
            disp = (body["x"][k] - body["x0"][k])[:2]
            out.append((rock["pos"][sel, :2], rock["vel"][sel, :2], disp))
        else:
            sel = (np.abs(x0 - np.array(c)) < SIZE / 2).all(1) & (soil["mat"] == soil["mat"].max())
            out.append((soil["pos"][sel, :2], soil["vel"][sel, :2], soil["disp"][sel, :2].mean(0)))
    return soil, out


def inclusions(run_n, run_x, t, dp):
    """Prints, per inclusion that moves, the displacement ratio and the first layer's relative
    velocity (module docstring); returns their medians."""
    sn = snapshots.read_group(snapshot_at(run_n, t), "soil", ("pos", "disp"))
    x0n = sn["pos"][:, :2] - sn["disp"][:, :2]
    soil, parts = inclusion_parts(snapshot_at(run_x, t))
    clay = soil["mat"] == 0
    ratios, slips, num, den = [], [], 0.0, 0.0
    for k, (c, (P, V, disp)) in enumerate(zip(rocks(), parts)):
        here = (np.abs(x0n - np.array(c)) < SIZE / 2).all(1)
        un = sn["disp"][here, :2].mean(0)
        if np.hypot(*un) < 0.01 or len(P) == 0:
            continue
        ratio = float(np.dot(disp, un) / np.dot(un, un))
        num, den = num + float(np.dot(disp, un)), den + float(np.dot(un, un))
        vc = V.mean(0)
        r = P - P.mean(0)
        omega = float(np.sum(r[:, 0] * (V[:, 1] - vc[1]) - r[:, 1] * (V[:, 0] - vc[0])) / np.sum(r * r))
        near = np.sqrt(((soil["pos"][clay, None, :2] - P[None, :, :]) ** 2).sum(-1)).min(1) < 1.05 * dp
        q = soil["pos"][clay][near, :2] - P.mean(0)
        rel = soil["vel"][clay][near, :2] - (vc + omega * np.c_[-q[:, 1], q[:, 0]])
        speed = float(np.hypot(*vc))
        slip = float(np.sqrt((rel ** 2).sum(1)).mean() / speed) if speed > 1e-3 else math.nan
        ratios.append(ratio)
        slips.append(slip)
        print("inclusion %2d at (%5.2f, %5.2f): soil without it moved %.4f m; it moved %.3f of that; "
              "first soil layer's relative speed %.2f of its own" % (k, c[0], c[1], np.hypot(*un), ratio, slip))
    # Weighted by the soil's displacement: the inclusions where the slope moves count most.
    moved = num / den if den > 0 else math.nan
    s = [v for v in slips if not math.isnan(v)]
    print("%d inclusions: displacement ratio %.3f (weighted by the soil's displacement), median %.3f; "
          "first layer's relative speed, median over those moving 1 mm/s or more: %s"
          % (len(ratios), moved, np.median(ratios), "%.2f" % np.median(s) if s else "-"))
    return moved, float(np.median(s)) if s else math.nan


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("cases")
    c.add_argument("outdir")
    c.add_argument("--dp", type=float, default=0.25)
    c.add_argument("--srf", default="")
    c.add_argument("--rock-stress", choices=["adami", "skin"], default="adami",
                   help="the clay's rock_stress: what the rocks of R and H show the soil")
    j = sub.add_parser("judge")
    j.add_argument("sweep_out")
    i = sub.add_parser("inclusions")
    i.add_argument("run_n")
    i.add_argument("run_x")
    i.add_argument("--time", type=float, default=1.0)
    i.add_argument("--dp", type=float, default=0.25)
    args = ap.parse_args()
    if args.cmd == "inclusions":
        inclusions(args.run_n, args.run_x, args.time, args.dp)
        return
    if args.cmd == "cases":
        os.makedirs(args.outdir, exist_ok=True)
        for s in SCHEMES:
            xml = scheme_xml(s, args.dp)
            if args.rock_stress != "adami" and s in ("R", "H"):
                xml = set_attr(xml, "soil", "rock_stress", args.rock_stress)  # the clay, R's one soil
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

#!/usr/bin/env python3
"""The earth-rock aggregate slope study: one
parameterised slope case, expanded into the 27 cases (3 rock schemes x 9 slope angles) as case
files that `talus sweep` runs. docs/study.md draws the geometry and gives the reasons.

  tools/study_cases.py OUTDIR [--dp 0.05] [--tmax 5] [--height 12] [--quick]
                              [--angles 25,27.5,...] [--schemes N,S,H] [--seeds 1,2,3 | --ensemble]
                              [--integrator dkd] [--cfl 0.4] [--rock-stress skin|adami]

The case (SI units, 2D plane strain, y up):
  - soil (Table 7 of the seed): rho 1800, E 15 MPa, nu 0.25, c 11 kPa, phi 19.8 deg, psi 0, in
    the validated configuration (the plane-strain-flow cone, hourglass control 0.05);
    K0 = 1 - sin phi initial stress, then gravity alone to tmax (no damping);
  - time integration: integrator="dkd" at CFL 0.4 (INTEGRATOR, CFL below; --integrator and
    --cfl change them);
  - a slope of height H and angle theta: the crest runs CREST m back from its edge to a roller
    (free-slip) wall at x = 0, the toe is at x = CREST + H / tan(theta), and a rigid no-slip base
    at toe level extends RUNOUT m in front of it;
  - the soil-rock coupling (ROCK_STRESS): rock_stress="skin" on <soil> in the cases with
    rocks, the coupling that bonded rocks pass the upper-bound check with (docs/validation.md,
    "The upper-bound check"; Adami's ghost particles, rock_stress="adami", let 38 bonded rocks
    lower a slope's factor of safety). --rock-stress adami writes the other;
  - rocks: none (N), 0.2 m squares (S) or 0.4 m squares (H), rho 1800, E 50 GPa, nu 0.25,
    kinetic friction 0.65, restitution 0.5, on a regular square grid inside the slope body at
    a clearance of one rock size from the surface, the back wall and the base. The grid pitch
    is chosen so that the rocks cover 15.6 % of the slope body's area (the blending ratio of
    the study) as closely as the lattice allows (study_cases.csv gives the ratio reached);
  - probes (sampled every 0.01 s): P1 on the slope top 0.5 m behind the crest edge, 0.5 m
    deep (horizontal displacement); P2 at the toe, 1 m inside the slope, 0.25 m above the base
    (vertical displacement); both material probes, so ux, uy and R = |u| follow the soil. A
    grid rock nearer than PROBE_GAP = 0.1 m to a probe is left out, so that no probe sits in a
    rock (before, P1 of S45 and P2 of S35, S37.5 and S42.5 did at dp 0.05 m).
  - with --seeds, the rocks of the S and H cases are placed instead by random sequential
    addition, once per seed (NAME_rSEED.xml): squares drawn uniformly over the slope body, kept
    when they fit with the same clearances and keep MIN_GAP = 0.5 rock sizes of soil from every
    rock already placed, until they cover 15.6 % of the body exactly to the rock; centres on
    multiples of PLACEMENT_LATTICE = 0.1 m, so a seed's layout is the same at every dp.
  - with --ensemble, both: the grid cases, and the S and H cases once per seed, seeds 1 to
    SEEDS_FAILING = 5 at the angles from FAILING_FROM = 37.5 deg (those that slide) and 1 to
    SEEDS_STABLE = 3 at the others: 97 cases. tools/study_measures.py reduces each scheme,
    angle and dp at random to a mean and a spread (study_ensemble.csv).
--quick: dp 0.1 m, tmax 0.1 s, snapshots every 0.05 s: the whole sweep in minutes (CI).
Rock size (docs/validation.md, "How small a rock the coupling resolves", a disc dragged
through soil in a periodic channel): a rock fewer than MIN_ROCK_PARTICLES = 4 particles across
is refused, since there no coupling is within 5 % of the finest (Adami's ghost particles are
25-32 % low at 2 across). From 4 across rock_stress="adami" is within 5 %; the skin, the
study's coupling, is 6.7 % above 8 across at 4 across and 4.7 % at 6 across, so it resolves a
rock from RESOLVED_ROCK_PARTICLES["skin"] = 6 across: the 0.4 m rocks at dp <= 0.05 m and the
0.2 m rocks at dp <= 0.025 m of the study's halving series. A case whose rocks lie between the
two sizes is written with a warning: it is a level of the convergence series (the study runs
dp 0.1, 0.05 and 0.025 m), not a figure of the study's answer. --quick (a check of the
pipeline, not of the figures) and --allow-small-rocks lift the refusal.
Writes OUTDIR/<scheme><angle>.xml (e.g. S45.xml, N27.5.xml) and OUTDIR/study_cases.csv (case,
scheme, angle, rocks, blending ratio, pitch). Python standard library only.
"""
import argparse
import math
import os
import random
import sys

# The validated soil configuration (docs/validation.md, "The soil configuration").
SOIL = ('<soil name="soil" rho="1800" E="15e6" nu="0.25" c="11e3" phi="19.8" psi="0" '
        'cone="plane-strain-flow" plasticity="bui-rate" visco="0.1" hourglass="0.05" k0="jaky"/>')
ROCK = '<rock name="rock" rho="1800" E="50e9" nu="0.25" restitution="0.5" friction="0.65"/>'
ROCK_STRESS = "skin"
SCHEMES = {"N": 0.0, "S": 0.2, "H": 0.4}
ANGLES = [25 + 2.5 * k for k in range(9)]
RATIO = 0.156
# The least distance (m) from a rock's surface to a probe position (clear_of_probes): the
# probe's particles (within 1.2 dp) are soil at both resolutions of the study, dp 0.1 and
# 0.05 m. How near a rock a probe sits is otherwise left to the grid, as in a rock field.
PROBE_GAP = 0.1
# The ensemble (--ensemble): seeds per rock scheme at the angles that fail (from FAILING_FROM,
# where the slopes of the study slide metres) and at those that stand.
FAILING_FROM, SEEDS_FAILING, SEEDS_STABLE = 37.5, 5, 3
# Random placement (--seeds): the least soil between two rocks, as a fraction of the rock size
# (0.1 m for the 0.2 m rocks, 2 particles at dp 0.05 m; 0.2 m for the 0.4 m rocks), so that the
# soil between any two rocks is resolved; at 15.6 % cover random sequential addition still
# reaches the ratio easily with it (the squares grown by the gap cover about 35 %).
MIN_GAP = 0.5
# Centres of randomly placed rocks lie on multiples of this (m): every rock edge then lies on
# the particle lattice at dp 0.1, 0.05 and 0.025 m, and one seed's layout is the same at all.
PLACEMENT_LATTICE = 0.1
MAX_TRIES = 200000
MIN_ROCK_PARTICLES = 4   # particles across a rock below which a case is refused (docstring)
RESOLVED_ROCK_PARTICLES = {"adami": 4, "skin": 6}  # from which each coupling is within 5 % (docstring)
CREST, RUNOUT = 10.0, 25.0
# The time integration: drift-kick-drift at CFL 0.4, half the steps of the symplectic scheme at
# CFL 0.2 and one force pass per step. On N45, H45 and S45 at dp 0.1 m it moves P1 and P2 at
# 5 s by at most 0.33 % from the symplectic scheme at CFL 0.2 (docs/validation.md, "The time
# integrator"), where the symplectic scheme at CFL 0.4 moves P2 by up to 1.13 %.
INTEGRATOR, CFL = "dkd", 0.4


def slope_polygon(H, theta_deg):
    x_edge = CREST
    x_toe = CREST + H / math.tan(math.radians(theta_deg))
    return [(0.0, 0.0), (x_toe, 0.0), (x_edge, H), (0.0, H)]


def inside_clear(x, y, a, H, theta_deg):
    """Whether the square of side a centred at (x, y) lies in the slope body with a clearance
    of one side from the surface, the back wall and the base."""
    c = a  # clearance
    if x - a / 2 < c or y - a / 2 < c or y + a / 2 > H - c:
        return False
    # Distance of the square's corners from the slope face, which passes through the toe and
    # the crest edge: every corner at least c inside.
    t = math.radians(theta_deg)
    x_toe = CREST + H / math.tan(t)
    nx, ny = math.sin(t), math.cos(t)  # outward normal of the face
    for cx in (x - a / 2, x + a / 2):
        for cy in (y - a / 2, y + a / 2):
            if (cx - x_toe) * nx + cy * ny > -c:
                return False
    return True


def clear_of_probes(x, y, a, probes):
    """Whether the square of side a centred at (x, y) keeps PROBE_GAP from every probe position
    (along x or y): a probe must follow soil, not sit in a rock."""
    c = a / 2 + PROBE_GAP - 1e-9  # a gap of exactly PROBE_GAP (to round-off) is kept
    return all(abs(px - x) >= c or abs(py - y) >= c for px, py in probes)


def rock_grid(a, H, theta_deg, dp, probes=()):
    """Rock centres on a square grid whose pitch gives the blending ratio; each rock is put on
    the lattice (its edges on multiples of dp), so a pitch that is not a multiple of dp makes
    spacings that alternate by dp. A rock too near a probe is left out (clear_of_probes).
    Pitches from 0.85 to 1.15 times the ideal a / sqrt(ratio) are tried; the one whose rocks
    cover the slope body closest to the ratio wins. Returns (centres, ratio, pitch)."""
    area = 0.5 * (CREST + CREST + H / math.tan(math.radians(theta_deg))) * H
    x_toe = CREST + H / math.tan(math.radians(theta_deg))
    p0 = a / math.sqrt(RATIO)
    best = None
    for k in range(121):
        p = p0 * (0.85 + 0.3 * k / 120)
        centres = []
        for j in range(int(H / p) + 1):
            for i in range(int(x_toe / p) + 1):
                x = round((1.5 * a + i * p) / dp) * dp
                y = round((1.5 * a + j * p) / dp) * dp
                if inside_clear(x, y, a, H, theta_deg) and clear_of_probes(x, y, a, probes):
                    centres.append((x, y))
        r = len(centres) * a * a / area
        if best is None or abs(r - RATIO) < abs(best[1] - RATIO):
            best = (centres, r, p)
    return best


def rock_random(a, H, theta_deg, seed, probes=()):
    """Rock centres by random sequential addition: squares of side a drawn uniformly over the
    slope body and kept when they fit (inside_clear, clear_of_probes) and keep MIN_GAP * a of
    soil from every rock already placed (along x or y), until they cover RATIO of the body.
    Centres lie on multiples of PLACEMENT_LATTICE, so a seed gives the same rocks at every dp
    that divides it (0.1, 0.05, 0.025 m). seed: any int; the draws also depend on the scheme's
    size and the angle, so each case of a seed has its own layout. Returns (centres, ratio)
    or raises ValueError when MAX_TRIES draws do not reach the ratio."""
    area = 0.5 * (CREST + CREST + H / math.tan(math.radians(theta_deg))) * H
    x_toe = CREST + H / math.tan(math.radians(theta_deg))
    n = round(RATIO * area / (a * a))
    rng = random.Random("%d-%g-%g" % (seed, a, theta_deg))
    q = PLACEMENT_LATTICE
    reach = a + MIN_GAP * a - 1e-9  # centre distance (along x or y) below which two rocks are too close
    centres = []
    for _ in range(MAX_TRIES):
        if len(centres) == n:
            break
        x = round(rng.uniform(0.0, x_toe) / q) * q
        y = round(rng.uniform(0.0, H) / q) * q
        if not inside_clear(x, y, a, H, theta_deg) or not clear_of_probes(x, y, a, probes):
            continue
        if all(abs(x - cx) >= reach or abs(y - cy) >= reach for cx, cy in centres):
            centres.append((x, y))
    if len(centres) < n:
        raise ValueError("random placement: %d of %d rocks of %g m after %d draws (seed %d, %g deg)"
                         % (len(centres), n, a, MAX_TRIES, seed, theta_deg))
    return centres, len(centres) * a * a / area


def fmt(v):
    return ("%.6f" % v).rstrip("0").rstrip(".")


def case_xml(scheme, theta, H, dp, tmax, tout, every, integrator=INTEGRATOR, cfl=CFL, seed=None,
             rock_stress=ROCK_STRESS):
    """(name, XML text, rocks, blending ratio, grid pitch) of one case: rocks on the grid, or
    with seed an int, by random sequential addition (rock_random; the name gets _r<seed>, the
    pitch is 0). rock_stress: the soil's rock coupling, written where there are rocks (a case
    without rocks is the same either way)."""
    poly = slope_polygon(H, theta)
    x_toe = poly[1][0]
    base_end = x_toe + RUNOUT
    a = SCHEMES[scheme]
    name = "%s%s" % (scheme, fmt(theta)) + ("_r%d" % seed if seed is not None and a else "")
    p1 = (CREST - 0.5, H - 0.5)
    p2 = (x_toe - 1.0, 0.25)
    if a == 0:
        rocks, ratio, pitch = [], 0.0, 0.0
    elif seed is None:
        rocks, ratio, pitch = rock_grid(a, H, theta, dp, (p1, p2))
    else:
        rocks, ratio = rock_random(a, H, theta, seed, (p1, p2))
        pitch = 0.0
    top = H + 2.0
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        '<!-- Earth-rock aggregate slope study, case %s: scheme %s (%s), slope angle %s deg, height %s m.'
        % (name, scheme, {"N": "no rocks", "S": "0.2 m rocks", "H": "0.4 m rocks"}[scheme], fmt(theta), fmt(H)),
        '     Generated by tools/study_cases.py (docs/study.md); %d rocks%s, blending ratio %.2f %%. -->'
        % (len(rocks), "" if seed is None or not a else " placed at random (seed %d)" % seed, 100 * ratio),
        '<talus version="1" name="%s" dim="2">' % name,
        '  <constants dp="%s" hdp="1.5" kernel="wendland" cfl="%s" gravity="0 -9.81"/>' % (fmt(dp), fmt(cfl)),
        "  <materials>",
        "    " + (SOIL.replace("/>", ' rock_stress="%s"/>' % rock_stress) if rocks and rock_stress != "adami" else SOIL),
        '    <wall name="base" slip="noslip"/>',
        '    <wall name="roller" slip="freeslip"/>',
    ]
    if rocks:
        lines.append("    " + ROCK)
    lines += [
        "  </materials>",
        "  <geometry>",
        '    <box material="base" min="0 0" max="%s %s" fill="shell" layers="3" open="top,right"/>' % (fmt(base_end), fmt(top)),
        '    <box material="roller" min="0 0" max="%s %s" fill="shell" layers="3" open="top,right,bottom"/>' % (fmt(base_end), fmt(top)),
        '    <polygon material="soil" points="%s"/>' % "  ".join("%s %s" % (fmt(x), fmt(y)) for x, y in poly),
    ]
    for k, (x, y) in enumerate(rocks):
        lines.append('    <box material="rock" name="r%d" min="%s %s" max="%s %s"/>'
                     % (k, fmt(x - a / 2), fmt(y - a / 2), fmt(x + a / 2), fmt(y + a / 2)))
    lines += [
        "  </geometry>",
        '  <domain min="-1 -1" max="%s %s"/>' % (fmt(base_end + 1), fmt(top + 4)),
        '  <execution tmax="%s" tout="%s" integrator="%s"/>' % (fmt(tmax), fmt(tout), integrator),
        '  <probes every="%s">' % fmt(every),
        '    <material name="P1" pos="%s %s" radius="%s"/>' % (fmt(p1[0]), fmt(p1[1]), fmt(1.2 * dp)),
        '    <material name="P2" pos="%s %s" radius="%s"/>' % (fmt(p2[0]), fmt(p2[1]), fmt(1.2 * dp)),
        '    <energy name="soil" material="soil"/>',
        "  </probes>",
    ]
    if rocks:
        lines.append('  <output bodies_every="%s"/>' % fmt(max(every, 0.05)))
    lines += ["</talus>", ""]
    return name, "\n".join(lines), len(rocks), ratio, pitch


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--dp", type=float, default=0.05)
    ap.add_argument("--tmax", type=float, default=5.0)
    ap.add_argument("--tout", type=float, default=0.25)
    ap.add_argument("--every", type=float, default=0.01)
    ap.add_argument("--height", type=float, default=12.0)
    ap.add_argument("--quick", action="store_true", help="dp 0.1, tmax 0.1 s (CI)")
    ap.add_argument("--angles", default=",".join(fmt(a) for a in ANGLES))
    ap.add_argument("--schemes", default="N,S,H")
    ap.add_argument("--integrator", default=INTEGRATOR, choices=["dkd", "symplectic"])
    ap.add_argument("--cfl", type=float, default=CFL)
    ap.add_argument("--rock-stress", default=ROCK_STRESS, choices=["skin", "adami"],
                    help="the soil-rock coupling of the cases with rocks (<soil rock_stress>)")
    ap.add_argument("--seeds", default="",
                    help="comma-separated ints: the S and H cases once per seed with rocks placed at random "
                         "(NAME_rSEED.xml) instead of on the grid; the N cases once")
    ap.add_argument("--ensemble", action="store_true",
                    help="besides the grid, the S and H cases at random once per seed: seeds 1-%d at the "
                         "failing angles (%g deg and steeper), 1-%d at the others" % (SEEDS_FAILING, FAILING_FROM,
                                                                                     SEEDS_STABLE))
    ap.add_argument("--allow-small-rocks", action="store_true",
                    help="accept rocks fewer than %d particles across" % MIN_ROCK_PARTICLES)
    args = ap.parse_args()
    if args.quick:
        args.dp, args.tmax, args.tout = 0.1, 0.1, 0.05
    try:
        angles = [float(a) for a in args.angles.split(",")]
    except ValueError:
        sys.exit("study_cases.py: error: --angles takes comma-separated numbers")
    schemes = args.schemes.split(",")
    for s in schemes:
        if s not in SCHEMES:
            sys.exit("study_cases.py: error: unknown scheme %r (N, S, H)" % s)
    sizes_used = {SCHEMES[s] for s in schemes}
    for a in SCHEMES.values():
        if a and abs(a / args.dp - round(a / args.dp)) > 1e-9:
            sys.exit("study_cases.py: error: dp %g does not divide the rock sizes 0.2 and 0.4 m" % args.dp)
        if a and a in sizes_used and a / args.dp < MIN_ROCK_PARTICLES - 1e-9:
            if not (args.quick or args.allow_small_rocks):
                sys.exit("study_cases.py: error: dp %g makes the %g m rocks %g particles across; the coupling "
                         "needs at least %d (dp <= %g m; --allow-small-rocks to accept)"
                         % (args.dp, a, round(a / args.dp), MIN_ROCK_PARTICLES, a / MIN_ROCK_PARTICLES))
            print("study_cases.py: warning: the %g m rocks are %g particles across, fewer than the %d the "
                  "coupling resolves" % (a, round(a / args.dp), MIN_ROCK_PARTICLES), file=sys.stderr)
        elif a and a in sizes_used and a / args.dp < RESOLVED_ROCK_PARTICLES[args.rock_stress] - 1e-9:
            print("study_cases.py: warning: the %g m rocks are %g particles across; rock_stress=\"%s\" resolves a "
                  "rock from %d (dp <= %.3g m): these cases are a level of the convergence series, not the study's "
                  "answer" % (a, round(a / args.dp), args.rock_stress, RESOLVED_ROCK_PARTICLES[args.rock_stress],
                              a / RESOLVED_ROCK_PARTICLES[args.rock_stress]), file=sys.stderr)
    try:
        seeds = [int(v) for v in args.seeds.split(",")] if args.seeds else [None]
    except ValueError:
        sys.exit("study_cases.py: error: --seeds takes comma-separated integers")
    if args.ensemble and args.seeds:
        sys.exit("study_cases.py: error: --ensemble chooses the seeds itself; give it or --seeds, not both")

    def seeds_at(theta):
        """The grid, then the ensemble's seeds (--ensemble), or the seeds given (--seeds)."""
        if not args.ensemble:
            return seeds
        return [None] + list(range(1, (SEEDS_FAILING if theta >= FAILING_FROM - 1e-9 else SEEDS_STABLE) + 1))
    os.makedirs(args.outdir, exist_ok=True)
    rows = ["case,scheme,angle_deg,height_m,rocks,blending_ratio,pitch_m,seed"]
    for s in schemes:
        for t in angles:
            for seed in seeds_at(t) if SCHEMES[s] else [None]:
                try:
                    name, xml, n, ratio, pitch = case_xml(s, t, args.height, args.dp, args.tmax, args.tout,
                                                          args.every, args.integrator, args.cfl, seed,
                                                          args.rock_stress)
                except ValueError as e:
                    sys.exit("study_cases.py: error: %s" % e)
                with open(os.path.join(args.outdir, name + ".xml"), "w") as f:
                    f.write(xml)
                rows.append("%s,%s,%s,%s,%d,%.4f,%.4f,%s" % (name, s, fmt(t), fmt(args.height), n, ratio, pitch,
                                                             "" if seed is None else seed))
                print("%-10s %4d rocks, blending ratio %5.2f %%%s" % (
                    name, n, 100 * ratio, ", pitch %.3f m" % pitch if pitch else (", seed %d" % seed if n else "")))
    with open(os.path.join(args.outdir, "study_cases.csv"), "w") as f:
        f.write("\n".join(rows) + "\n")
    print("wrote %d cases to %s" % (len(rows) - 1, args.outdir))


if __name__ == "__main__":
    main()

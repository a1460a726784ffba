#!/usr/bin/env python3
"""A two-layer slope (xml_cases/tcase2_two_layer_slope.xml): T-Case 2's 45 deg, 10 m slope with
a crust (c 20 kPa, phi 25 deg, rho 2000) over its clay (c 11 kPa, phi 20 deg, rho 2100) below
y = 4 m. Bishop's layered FoS, checked by hand, and the SPH strength-reduction FoS against it.

  python3 -m talus_tools.tcases.two_layer_check TALUS_EXE [--keep DIR]

Checks, each with its tolerance:
  1. `talus fos` on the case (layered slices) against a hand check written here from the
     textbook method, independent of talus's code: Bishop's simplified method (no pore
     pressure) on the circle talus reports, with the ground profile talus reports and the
     interface at y = 4 m, as many slices of equal width as talus used (100), evaluated at
     their middles; each slice weighs gamma_crust x (its crust thickness) + gamma_clay x (its
     clay thickness), and its base has the strength of the layer it lies in. The two FoS agree
     within TOL_HAND (relative): the same arithmetic, so only round-off may differ.
  2. Slices: the search with 1000 slices (`--nslices 1000`) is within TOL_SLICES of the one with
     100. A slice whose base straddles the interface takes the strength at its middle, so the
     layered FoS converges in the slice count more slowly than a homogeneous one.
  3. The layered FoS lies strictly between the FoS of the slope all of clay and all of crust
     (talus fos on the case with the other polygon's material swapped).
  4. The SPH FoS by strength reduction, both materials reduced by the same factor, with
     talus_tools.srf_sweep's protocol (settling to 1 s, the reduction ramped over 1 s, failed
     when the crest still moves faster than 1 cm/s over 4 to 5 s): SRF = (1 - TOL_SPH) x
     FoS_Bishop stands and SRF = (1 + TOL_SPH) x FoS_Bishop fails, so the SPH FoS is within
     TOL_SPH of Bishop, the band T-Case 2 is asserted with.
Measured (docs/validation.md, "A two-layer slope"): Bishop 1.0809 (hand check 2.9e-7 from it,
1000 slices 1.0828), all clay 0.9289, all crust 1.4333; SRF 0.9728 stands, 1.1890 fails (the
SPH FoS by bisection 1.007 +- 0.007, -6.9 %); about 2 min.
Prints every figure; exits 1 if a check fails.
"""
import argparse
import os
import sys

import numpy as np

from talus_tools import srf_sweep
from talus_tools.paths import XML_CASES
from talus_tools.tcases.slope_checks import Checks, check_cli, talus_fos

CASE = os.path.join(XML_CASES, "tcase2_two_layer_slope.xml")
Y_INTERFACE = 4.0     # m, clay below, crust above (the case's polygons)
TOL_HAND = 1e-6       # relative, talus fos against the hand check on its circle
TOL_SLICES = 5e-3     # relative, 1000 slices against 100
TOL_SPH = 0.10        # SPH FoS within 10 % of Bishop


def hand_bishop(fos_json, y_interface=Y_INTERFACE):
    """Bishop's simplified method on the reported circle: the FoS that solves
    F = sum[(c b + W tan phi) / m_a] / sum[W sin a], m_a = cos a + sin a tan phi / F."""
    mats = {m["name"]: m for m in fos_json["inputs"]["materials"]}
    clay, crust = mats["clay"], mats["crust"]
    srf = fos_json["inputs"]["srf"]
    n = fos_json["inputs"]["nslices"]
    xc, yc, r = (fos_json["circle"][k] for k in ("xc", "yc", "r"))
    direction = fos_json["direction"]
    px, py = np.array(fos_json["profile"]["x"]), np.array(fos_json["profile"]["y"])
    x0, x1 = sorted((fos_json["entry"][0], fos_json["exit"][0]))
    b = (x1 - x0) / n
    x = x0 + b * (np.arange(n) + 0.5)
    y_top = np.interp(x, px, py)
    y_base = yc - np.sqrt(np.maximum(r * r - (x - xc) ** 2, 0.0))
    h = np.maximum(y_top - y_base, 0.0)
    crust_h = np.clip(y_top - np.maximum(y_base, y_interface), 0.0, None)
    weight = b * (crust["gamma"] * crust_h + clay["gamma"] * (h - crust_h))
    in_crust = y_base >= y_interface
    c = np.where(in_crust, crust["c"], clay["c"]) / srf
    tan_phi = np.tan(np.radians(np.where(in_crust, crust["phi_deg"], clay["phi_deg"]))) / srf
    sin_a = direction * (xc - x) / r
    cos_a = np.sqrt(1.0 - sin_a ** 2)
    drive = np.sum(weight * sin_a)
    f = 1.0
    for _ in range(200):
        f_new = np.sum((c * b + weight * tan_phi) / (cos_a + sin_a * tan_phi / f)) / drive
        if abs(f_new - f) < 1e-12:
            return f_new
        f = f_new
    raise RuntimeError("the hand check's Bishop iteration did not converge")


def with_polygon_material(text, old, new):
    tag = '<polygon material="%s"' % old
    if tag not in text:
        raise RuntimeError("%s: no %s" % (CASE, tag))
    return text.replace(tag, '<polygon material="%s"' % new)


def main():
    args, work = check_cli(__doc__, "talus_two_layer_")
    check = Checks()

    # 1. Bishop, layered, against the hand check.
    _, js = talus_fos(args.talus, CASE, os.path.join(work, "layered"))
    f_layer = js["fos"]
    f_hand = hand_bishop(js)
    check(abs(f_layer - f_hand) <= TOL_HAND * f_hand,
          "talus fos %.6f against the hand check %.6f on circle (%.3f, %.3f, r %.3f), %d slices: "
          "%.1e <= %.0e" % (f_layer, f_hand, js["circle"]["xc"], js["circle"]["yc"], js["circle"]["r"],
                            js["inputs"]["nslices"], abs(f_layer - f_hand) / f_hand, TOL_HAND))

    # 2. Converged in the slice count.
    f_fine = talus_fos(args.talus, CASE, os.path.join(work, "layered_1000"), nslices=1000)[1]["fos"]
    check(abs(f_fine - f_layer) <= TOL_SLICES * f_fine,
          "1000 slices %.4f against 100 slices %.4f: %.2f %% <= %.1f %%"
          % (f_fine, f_layer, 100 * abs(f_fine - f_layer) / f_fine, 100 * TOL_SLICES))

    # 3. Between the slope all of clay and all of crust.
    text = open(CASE).read()
    bounds = {}
    for name, other in (("clay", "crust"), ("crust", "clay")):
        xml = os.path.join(work, "all_%s.xml" % name)
        open(xml, "w").write(with_polygon_material(text, other, name))
        bounds[name] = talus_fos(args.talus, xml, os.path.join(work, "all_" + name))[1]["fos"]
    check(bounds["clay"] < f_layer < bounds["crust"],
          "layered FoS %.4f between all clay %.4f and all crust %.4f" % (f_layer, bounds["clay"], bounds["crust"]))

    # 4. SPH strength reduction within TOL_SPH of Bishop.
    for factor, want_fail in ((1 - TOL_SPH, False), (1 + TOL_SPH, True)):
        srf = factor * f_layer
        sweep = argparse.Namespace(outdir=os.path.join(work, "sweep"), t0=1.0, ramp=1.0, window=4.0,
                                   tout=0.5, last=1.0, v_fail=0.01, probe="crest", energy="soil",
                                   dp=None, threads=None, talus=args.talus)
        r = srf_sweep.run_one(sweep, text, srf)
        check(r["failed"] == want_fail, "SRF %.4f (%.2f x Bishop) %s (crest speed over 4-5 s %.2e m/s, "
              "threshold 1e-2)" % (srf, factor, "fails" if r["failed"] else "stands", r["end_speed"]))
    print("work directory: %s" % work)
    sys.exit(0 if check.ok else 1)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The infinite slope: a layer of cohesionless soil, H = 80 mm thick, periodic along x (period
0.2 m), on a no-slip floor of wall particles, under gravity tilted by beta.

  infinite_slope_check.py TALUS_EXE [--dp 0.005] [--delta 2] [--hourglass 0.05]
                          [--damping 0.02] [--settle 0.1] [--tmax 1.0] [--only below|above]
                          [--height 0.08] [--floor wall|rock|strong]
                          [--rock-stress adami|skin] [--keep DIR]

Theory. Soil rho 2650, E 1 MPa, nu 0.3, c = 0, phi = 30 deg, psi = 0, cone plane-strain-flow
(for psi = 0: alpha_phi = sin(phi)/3, k_c = c cos(phi)). The layer's equilibrium is exact:
sigma_n = rho g cos(beta) d, tau = rho g sin(beta) d at the depth d. In steady plane-strain
simple shear with psi = 0 the plastic strain rate has no normal components, so s_xx = s_yy =
s_zz = 0 and sqrt(J2) = tau; the cone then reads tau = 3 alpha_phi sigma_n + k_c, i.e.
tau / sigma_n = sin(phi) on slope-parallel planes (Davis 1968). The layer stands for
tan(beta) < sin(phi) (beta_c = atan(sin 30 deg) = 26.57 deg) and flows above, where the excess
accelerates it at a = g (sin(beta) - cos(beta) sin(phi)) over a shear zone at the no-slip floor.
The run starts in that state (k0 = 1: equal normal stresses, the layer's shear), damped
(xi = --damping) to t = --settle.

Checks (tolerances stated here and in docs/validation.md):
  below, beta_c - delta:
    1. the mean downslope speed of the layer, averaged over the last 0.2 s, is below 1 mm/s;
    2. the top layer moves less than 0.5 mm (0.1 dp at dp 5 mm) downslope from t = settle to
       tmax (elastic theory: the whole elastic shear displacement of the top is
       rho g sin(beta) H^2 / (2 G) = 0.09 mm);
  above, beta_c + delta:
    3. the mean downslope speed at tmax is at least half of a (tmax - settle);
    4. it still accelerates: the mean speed over the last 0.1 s exceeds that over the 0.1 s
       before by at least a quarter of what a gives;
    5. the shear is at the floor: the soil at a quarter of the depth above the floor (y = H/4)
       moves at least half as fast as the surface.
Reported, not asserted: tau/sigma_n at the base (the soil within 10 mm of the floor) from the
particles' stress, against tan(beta) (below) and sin(phi) (above); the acceleration measured
against a. Exits 1 if a check fails.
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np

from talus_tools import snapshots

H = 0.08
PERIOD = 0.2
RHO = 2650.0
PHI = 30.0
G = 9.81
BETA_C = math.degrees(math.atan(math.sin(math.radians(PHI))))


def make_case(beta, dp, hourglass, damping, settle, tmax, floor="wall", wall_shear="adami", rock_stress="adami"):
    b = math.radians(beta)
    damp = ('damping="%g" damping_until="%g"' % (damping, settle)) if damping > 0 else ""
    # The floor: fixed wall particles, or one rigid rock body across the whole period held in
    # place by a prescribed motion (zero velocity), to check rocks carry the walls' shear.
    sand = (f'<soil name="sand" rho="{RHO}" E="1e6" nu="0.3" c="0" phi="{PHI}" psi="0" cone="plane-strain-flow"\n'
            f'          plasticity="bui-rate" visco="0.1" k0="1" hourglass="{hourglass}" wall_shear="{wall_shear}"'
            f' rock_stress="{rock_stress}" {damp}/>')
    bottom = -6 * dp
    if floor == "wall":
        floor_mat = '<wall name="floor" slip="noslip"/>'
        floor_fill = f'<box material="floor" min="0 {-3 * dp}" max="{PERIOD} 0"/>'
        motion = ""
    elif floor == "strong":
        # Soil that does not yield (the sand with a cohesion far above any stress in the
        # layer) 3 dp thick on the wall: the floor meets the sand through soil-soil pairs, as
        # the strong inclusions of the upper-bound check meet the clay.
        strong = sand.replace('name="sand"', 'name="strong"').replace('c="0"', 'c="1e7"')
        floor_mat = strong + '\n    <wall name="floor" slip="noslip"/>'
        floor_fill = (f'<box material="floor" min="0 {-6 * dp}" max="{PERIOD} {-3 * dp}"/>\n'
                      f'    <box material="strong" min="0 {-3 * dp}" max="{PERIOD} 0"/>')
        motion = ""
        bottom = -9 * dp
    else:
        floor_mat = '<rock name="floor" rho="2650" slip="noslip" contact="none"/>'
        floor_fill = f'<box material="floor" name="bed" min="0 {-3 * dp}" max="{PERIOD} 0"/>'
        motion = f'<motion><body name="bed"><rect duration="{tmax}" vel="0 0"/></body></motion>'
    return f"""<?xml version="1.0"?>
<talus version="1" name="infinite_slope" dim="2">
  <constants dp="{dp}" hdp="1.5" kernel="wendland" cfl="0.2" gravity="{G * math.sin(b):.10g} {-G * math.cos(b):.10g}"/>
  <materials>
    {sand}
    {floor_mat}
  </materials>
  <geometry>
    {floor_fill}
    <box material="sand" min="0 0" max="{PERIOD} {H}"/>
  </geometry>
  <domain min="0 {bottom}" max="{PERIOD} {4 * H}" periodic="x"/>
  <execution tmax="{tmax}" tout="0.05" integrator="symplectic"/>
  {motion}
</talus>
"""


def read_snapshots(run):
    out = []
    for p in snapshots.paths(run):
        with h5py.File(p, "r") as f:
            g = f["soil"]
            sand = g["mat"][:] == 0  # the layer; a strong floor is the second soil
            out.append(dict(t=float(f.attrs["time"]), removed=int(f.attrs["removed"]),
                            pos=g["pos"][sand, :2], vel=g["vel"][sand, :2], disp=g["disp"][sand, :2],
                            stress=g["stress"][sand], id=g["id"][sand]))
    return out


def run_case(exe, tmp, name, beta, a):
    case = os.path.join(tmp, name + ".xml")
    open(case, "w").write(make_case(beta, a.dp, a.hourglass, a.damping, a.settle, a.tmax, a.floor, a.wall_shear,
                                    a.rock_stress))
    out = os.path.join(tmp, name)
    subprocess.run([exe, "gencase", case, out, "--force"], check=True, stdout=subprocess.DEVNULL)
    env = dict(os.environ, OMP_NUM_THREADS=str(a.threads))
    subprocess.run([exe, "run", out, "--quiet", "--threads", str(a.threads)], check=True,
                   stdout=subprocess.DEVNULL, env=env)
    return read_snapshots(out)


def figures(snaps, beta, dp):
    t = np.array([s["t"] for s in snaps])
    v = np.array([s["vel"][:, 0].mean() for s in snaps])  # equal masses: the mean is the mass mean
    last = snaps[-1]
    y = last["pos"][:, 1]
    top = y > H - dp
    base = y < 0.01
    # tau / sigma_n on slope-parallel planes at the base: sigma_xy / sigma_yy (tension positive).
    s = last["stress"]
    ratio_base = s[base, 3].mean() / s[base, 1].mean()
    ratio_all = s[:, 3].mean() / s[:, 1].mean()
    # Velocity profile at the end: mean v_x per band of y.
    def v_at(y0, half=dp):
        m = np.abs(y - y0) <= half
        return last["vel"][m, 0].mean()
    return dict(t=t, v=v, top=top, base=base, ratio_base=ratio_base, ratio_all=ratio_all,
                v_surface=v_at(H - dp / 2), v_quarter=v_at(H / 4), v_half=v_at(H / 2),
                v_base=v_at(dp / 2, 0.6 * dp), removed=last["removed"], n=len(y))


def top_disp(snaps, t0, dp):
    """Mean downslope displacement of the top layer between the snapshot at t0 and the last."""
    s0 = min(snaps, key=lambda s: abs(s["t"] - t0))
    s1 = snaps[-1]
    top = s0["pos"][:, 1] > H - dp
    ids = set(s0["id"][top].tolist())
    d0 = {i: d for i, d in zip(s0["id"], s0["disp"][:, 0]) if i in ids}
    d1 = {i: d for i, d in zip(s1["id"], s1["disp"][:, 0]) if i in ids}
    return float(np.mean([d1[i] - d0[i] for i in ids]))


def window_mean(f, t_lo, t_hi):
    m = (f["t"] >= t_lo - 1e-9) & (f["t"] <= t_hi + 1e-9)
    return float(f["v"][m].mean())


def main():
    global H
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("talus")
    ap.add_argument("--dp", type=float, default=0.005)
    ap.add_argument("--delta", type=float, default=2.0, help="degrees either side of beta_c")
    ap.add_argument("--hourglass", type=float, default=0.05)
    ap.add_argument("--wall-shear", choices=["adami", "equilibrium"], default="adami",
                    help="the soil's wall_shear: the stress it sees in the floor")
    ap.add_argument("--rock-stress", choices=["adami", "skin"], default="adami",
                    help="the soil's rock_stress: what a rock floor (--floor rock) shows the sand")
    ap.add_argument("--damping", type=float, default=0.02)
    ap.add_argument("--settle", type=float, default=0.1)
    ap.add_argument("--tmax", type=float, default=1.0)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--only", choices=["below", "above"], default=None)
    ap.add_argument("--height", type=float, default=H, help="layer thickness (m), for controlled runs")
    ap.add_argument("--floor", choices=["wall", "rock", "strong"], default="wall",
                    help="the floor: wall particles, one fixed rigid rock body, or a layer of soil "
                         "that does not yield on wall particles")
    ap.add_argument("--keep", default=None, help="keep the runs in this directory")
    a = ap.parse_args()
    H = a.height
    tmp = a.keep or tempfile.mkdtemp(prefix="talus_infinite_slope_")
    os.makedirs(tmp, exist_ok=True)
    sphi = math.sin(math.radians(PHI))
    ok = True
    print("beta_c = atan(sin %g deg) = %.2f deg; dp %g m, H %g m, %s floor, hourglass %g, damping %g "
          "to %g s, tmax %g s" % (PHI, BETA_C, a.dp, H, a.floor, a.hourglass, a.damping, a.settle, a.tmax))
    try:
        if a.only in (None, "below"):
            beta = BETA_C - a.delta
            snaps = run_case(a.talus, tmp, "below", beta, a)
            f = figures(snaps, beta, a.dp)
            vend = window_mean(f, a.tmax - 0.2, a.tmax)
            print("below, beta = %.2f deg (tan beta = %.4f < sin phi = %.4f): %d soil particles, %d removed"
                  % (beta, math.tan(math.radians(beta)), sphi, f["n"], f["removed"]))
            print("  mean downslope speed per snapshot (mm/s): " +
                  " ".join("%.2f" % (1e3 * x) for x in f["v"]))
            ok1 = abs(vend) < 1e-3
            print("  1. mean downslope speed over the last 0.2 s = %.3f mm/s (< 1 mm/s): %s"
                  % (1e3 * vend, "ok" if ok1 else "FAIL"))
            d = top_disp(snaps, a.settle, a.dp)
            ok2 = abs(d) < 0.5e-3
            print("  2. top layer moved %.4f mm downslope from t = %g s to %g s (< 0.5 mm; elastic "
                  "theory of the whole settling 0.09 mm): %s" % (1e3 * d, a.settle, a.tmax,
                                                                 "ok" if ok2 else "FAIL"))
            print("  tau/sigma_n at the base (y < 10 mm) = %.4f, whole layer %.4f; equilibrium "
                  "tan beta = %.4f (sin phi = %.4f)" % (f["ratio_base"], f["ratio_all"],
                                                         math.tan(math.radians(beta)), sphi))
            ok = ok and ok1 and ok2
        if a.only in (None, "above"):
            beta = BETA_C + a.delta
            b = math.radians(beta)
            acc = G * (math.sin(b) - math.cos(b) * sphi)
            snaps = run_case(a.talus, tmp, "above", beta, a)
            f = figures(snaps, beta, a.dp)
            print("above, beta = %.2f deg (tan beta = %.4f > sin phi): %d soil particles, %d removed"
                  % (beta, math.tan(b), f["n"], f["removed"]))
            print("  mean downslope speed per snapshot (mm/s): " +
                  " ".join("%.1f" % (1e3 * x) for x in f["v"]))
            vend = f["v"][-1]
            ok3 = vend >= 0.5 * acc * (a.tmax - a.settle)
            print("  3. mean downslope speed at %g s = %.4f m/s; a (tmax - settle) = %.4f m/s with "
                  "a = g (sin beta - cos beta sin phi) = %.4f m/s^2 (at least half): %s"
                  % (a.tmax, vend, acc * (a.tmax - a.settle), acc, "ok" if ok3 else "FAIL"))
            w1 = window_mean(f, a.tmax - 0.1, a.tmax)
            w0 = window_mean(f, a.tmax - 0.2, a.tmax - 0.1)
            ok4 = w1 - w0 >= 0.25 * acc * 0.1
            print("  4. mean speed over the last 0.1 s %.4f m/s, the 0.1 s before %.4f m/s: gain "
                  "%.4f m/s against a * 0.1 s = %.4f (at least a quarter): %s"
                  % (w1, w0, w1 - w0, acc * 0.1, "ok" if ok4 else "FAIL"))
            ok5 = f["v_quarter"] >= 0.5 * f["v_surface"]
            print("  5. speed at y = H/4 %.4f m/s, H/2 %.4f, surface %.4f, lowest soil row %.4f "
                  "(H/4 at least half the surface): %s" % (f["v_quarter"], f["v_half"],
                                                           f["v_surface"], f["v_base"],
                                                           "ok" if ok5 else "FAIL"))
            m = f["t"] >= a.settle + 0.1
            slope = np.polyfit(f["t"][m], f["v"][m], 1)[0]
            # The soil above the shear zone, wherever it sits, accelerates at a: the top quarter's
            # mean speed, fitted over the same times.
            vtop = np.array([s["vel"][s["pos"][:, 1] > 0.75 * H, 0].mean() for s in snaps])
            slope_top = np.polyfit(f["t"][m], vtop[m], 1)[0]
            print("  measured acceleration (fit from settle + 0.1 s) = %.4f m/s^2, of the top quarter %.4f, "
                  "against a = %.4f" % (slope, slope_top, acc))
            print("  tau/sigma_n at the base (y < 10 mm) = %.4f, whole layer %.4f; sin phi = %.4f"
                  % (f["ratio_base"], f["ratio_all"], sphi))
            ok = ok and ok3 and ok4 and ok5
    finally:
        if not a.keep:
            shutil.rmtree(tmp, ignore_errors=True)
    print("infinite slope:", "ok" if ok else "FAIL")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()

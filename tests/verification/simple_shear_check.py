#!/usr/bin/env python3
"""Simple shear: a weightless layer of cohesionless soil between two rough rigid plates that
slide past each other, periodic along x, at constant volume after a one-dimensional compression.

  simple_shear_check.py TALUS_EXE [--dp 0.005] [--plates wall|rock] [--rate 0.5]
                        [--hourglass 0.05] [--threads 2] [--keep DIR]

Set-up. Period L = 0.1 m, layer H = 0.1 m. Soil rho 2650, E 1 MPa, nu 0.3, c = 0, phi = 30 deg,
psi = 0, cone plane-strain-flow, bui-rate, visco 0.1, the configuration's hourglass control, no
gravity, no initial stress (k0 = none). The top plate is a rigid rock body three particles
thick across the whole period, driven by a prescribed motion: first down by 0.5 mm (a
one-dimensional compression to eps_yy = -0.005), damped, then along +x at V = rate * H, a shear
rate of --rate per second, to a shear strain of 0.6. The bottom plate is fixed: wall particles
(--plates wall, its load from a <force> probe) or a second rock body held by a zero motion
(--plates rock, its load in bodies.csv).

Theory. Once the plates only slide, the gap and the period are fixed, so the layer's volume is
constant. With psi = 0 the plastic strain rate is deviatoric, so the elastic volume strain, and
the mean stress p, stay as the compression left them. In steady plane-strain simple shear the
elastic strain rates vanish, so the plastic strain rate is the whole strain rate: a pure shear
with no normal components. Bui's flow rule (the plastic rate along s / (2 sqrt(J2))) then needs
s_xx = s_yy = s_zz = 0 (up to the Jaumann spin's O(tau/G), here 1e-3), hence sqrt(J2) = |tau|,
sigma_n = p on horizontal planes, and the cone sqrt(J2) = 3 alpha_phi p + k_c with the
plane-strain-flow fit (alpha_phi = sin(phi)/3, k_c = c cos(phi)) gives

    tau / sigma_n = sin(phi) = 0.5 on the planes parallel to the plates (Davis 1968),

not tan(phi) = 0.577, which holds only with associated flow (psi = phi). The plates are the
planes where it is measured: their loads are the layer's tractions.

Checks (tolerances stated here and in docs/validation.md):
  1. the top plate's |fx| / |fy|, the mean over the shear strain 0.4 to 0.6, within 3 % of
     sin(phi);
  2. the same for the bottom plate (wall force probe or rock body);
  3. the two plates carry the same shear force within 3 % (the layer is in equilibrium);
  4. the soil's sigma_yy over the middle half of the layer within 3 % of the plates' sigma_n
     (equilibrium across the layer: with nothing varying along x, d sigma_yy / dy = 0), so the
     plates see the soil's own normal stress.
Reported, not asserted: the soil's sigma_xy / sigma_yy, p, s_xx and s_yy over the middle half
of the layer, and the velocity profile. Where the whole layer flows, s_xx and s_yy are near 0
and sigma_n = p, as the theory's steady state has it. The shear may also localise next to the
plates, with the middle carried along unyielded (perfect plasticity does not choose between
the two): then the middle keeps a deviatoric normal stress and sigma_n differs from its p,
while the plates' ratio, set by the flowing band beside them, stays sin(phi). Exits 1 if a
check fails.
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

from talus_tools import bodies, probes, snapshots

L = 0.1
H = 0.1
PHI = 30.0
COMPRESS = 0.5e-3    # the top plate's descent (m): eps_yy = -0.005
T_COMPRESS = 0.05    # descent time (s), a triangular velocity pulse
T_SHEAR0 = 0.15      # shearing starts (s); the damping acts before
T_RAMP = 0.02        # the shear velocity ramps up over this time (s)
GAMMA_END = 0.6
WINDOW = (0.4, 0.6)  # shear strains over which the steady figures are averaged


def make_case(dp, plates, rate, hourglass):
    V = rate * H
    t_end = T_SHEAR0 + T_RAMP / 2 + GAMMA_END / rate  # the ramp loses half its duration
    vpk = 2 * COMPRESS / T_COMPRESS
    rows = [(0, 0, 0), (T_COMPRESS / 2, 0, -vpk), (T_COMPRESS, 0, 0), (T_SHEAR0, 0, 0),
            (T_SHEAR0 + T_RAMP, V, 0), (t_end, V, 0)]
    table = "  ".join("%.10g %.10g %.10g" % r for r in rows)
    t = 3 * dp
    if plates == "wall":
        bottom_mat = '<wall name="base" slip="noslip"/>'
        bottom_fill = f'<box material="base" min="0 {-t}" max="{L} 0"/>'
        bottom_motion = ""
        probes = '<probes><force name="base" material="base"/></probes>'
    else:
        bottom_mat = '<rock name="base" rho="2650" slip="noslip" contact="none"/>'
        bottom_fill = f'<box material="base" name="bottom" min="0 {-t}" max="{L} 0"/>'
        bottom_motion = f'<body name="bottom"><rect duration="{t_end}" vel="0 0"/></body>'
        probes = ""
    return t_end, f"""<?xml version="1.0"?>
<talus version="1" name="simple_shear" dim="2">
  <constants dp="{dp}" hdp="1.5" kernel="wendland" cfl="0.2" gravity="0 0"/>
  <materials>
    <soil name="sand" rho="2650" E="1e6" nu="0.3" c="0" phi="{PHI}" psi="0" cone="plane-strain-flow"
          plasticity="bui-rate" visco="0.1" k0="none" hourglass="{hourglass}"
          damping="0.02" damping_until="{T_SHEAR0}"/>
    {bottom_mat}
    <rock name="plate" rho="2650" slip="noslip" contact="none"/>
  </materials>
  <geometry>
    {bottom_fill}
    <box material="plate" name="top" min="0 {H}" max="{L} {H + t}"/>
    <box material="sand" min="0 0" max="{L} {H}"/>
  </geometry>
  <domain min="0 {-2 * t}" max="{L} {H + 2 * t}" periodic="x"/>
  <execution tmax="{t_end}" tout="0.05" integrator="symplectic"/>
  <output bodies_every="0.005"/>
  {probes}
  <motion>
    <body name="top"><table columns="t,vx,vy" data="{table}"/></body>
    {bottom_motion}
  </motion>
</talus>
"""


def body_loads(run, name):
    path = os.path.join(run, "bodies.csv")
    b = bodies.body(bodies.read(path), name, path)
    return b["time"], b["fx"], b["fy"]


def wall_loads(run, probe):
    path = os.path.join(run, "probes.csv")
    cols = probes.read(path)
    return cols["time"], probes.column(cols, probe + ".fx", path), probes.column(cols, probe + ".fy", path)


def window(t, x, lo, hi):
    m = (t >= lo) & (t <= hi) & np.isfinite(x)
    return float(x[m].mean())


def soil_state(run):
    """The last snapshot's soil over the middle half of the layer."""
    p = snapshots.paths(run)[-1]
    with h5py.File(p, "r") as f:
        g = f["soil"]
        y = g["pos"][:, 1]
        vx = g["vel"][:, 0]
        s = g["stress"][:]  # xx, yy, zz, xy (tension positive)
    mid = (y > 0.25 * H) & (y < 0.75 * H)
    sm = s[mid].mean(axis=0)
    pm = -(sm[0] + sm[1] + sm[2]) / 3
    prof = [float(vx[np.abs(y - yc) < 0.1 * H].mean()) for yc in (0.1 * H, 0.3 * H, 0.5 * H, 0.7 * H, 0.9 * H)]
    return dict(p=pm, ratio=abs(sm[3] / sm[1]), sxx=sm[0] + pm, syy=sm[1] + pm, sigma_yy=sm[1],
                profile=prof)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("talus")
    ap.add_argument("--dp", type=float, default=0.005)
    ap.add_argument("--plates", choices=["wall", "rock"], default="wall",
                    help="the bottom plate: wall particles or a fixed rock body (the top is a rock)")
    ap.add_argument("--rate", type=float, default=0.5, help="shear rate V/H (1/s)")
    ap.add_argument("--hourglass", type=float, default=0.05)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--keep", default=None, help="keep the run in this directory")
    a = ap.parse_args()
    tmp = a.keep or tempfile.mkdtemp(prefix="talus_simple_shear_")
    os.makedirs(tmp, exist_ok=True)
    sphi = math.sin(math.radians(PHI))
    try:
        t_end, xml = make_case(a.dp, a.plates, a.rate, a.hourglass)
        case = os.path.join(tmp, "simple_shear.xml")
        open(case, "w").write(xml)
        out = os.path.join(tmp, "run")
        subprocess.run([a.talus, "gencase", case, out, "--force"], check=True, stdout=subprocess.DEVNULL)
        env = dict(os.environ, OMP_NUM_THREADS=str(a.threads))
        subprocess.run([a.talus, "run", out, "--quiet", "--threads", str(a.threads)], check=True,
                       stdout=subprocess.DEVNULL, env=env)
        # Shear strain gamma(t) = rate (t - T_SHEAR0 - T_RAMP/2) after the ramp.
        lo = T_SHEAR0 + T_RAMP / 2 + WINDOW[0] / a.rate
        hi = T_SHEAR0 + T_RAMP / 2 + WINDOW[1] / a.rate
        tt, fxt, fyt = body_loads(out, "top")
        if a.plates == "wall":
            tb, fxb, fyb = wall_loads(out, "base")
        else:
            tb, fxb, fyb = body_loads(out, "bottom")
        top = (window(tt, fxt, lo, hi), window(tt, fyt, lo, hi))
        bot = (window(tb, fxb, lo, hi), window(tb, fyb, lo, hi))
        soil = soil_state(out)
        r_top = abs(top[0] / top[1])
        r_bot = abs(bot[0] / bot[1])
        print("simple shear: dp %g m (%d x %d particles), bottom plate %s, shear rate %g 1/s, "
              "hourglass %g; averages over gamma %.1f-%.1f (t %.3f-%.3f s)"
              % (a.dp, round(L / a.dp), round(H / a.dp), a.plates, a.rate, a.hourglass, WINDOW[0],
                 WINDOW[1], lo, hi))
        print("  top plate:    fx %.2f N/m, fy %.2f N/m -> tau %.1f Pa, sigma_n %.1f Pa"
              % (top[0], top[1], top[0] / L, top[1] / L))
        print("  bottom plate: fx %.2f N/m, fy %.2f N/m -> tau %.1f Pa, sigma_n %.1f Pa"
              % (bot[0], bot[1], bot[0] / L, bot[1] / L))
        print("  soil, middle half: sigma_yy %.1f Pa, p %.1f Pa, sigma_xy/sigma_yy %.4f, s_xx %.1f Pa, "
              "s_yy %.1f Pa" % (soil["sigma_yy"], soil["p"], soil["ratio"], soil["sxx"], soil["syy"]))
        print("  v_x at y/H = 0.1 0.3 0.5 0.7 0.9 (m/s): " + " ".join("%.4f" % v for v in soil["profile"])
              + "; plate V = %.4f" % (a.rate * H))
        checks = []
        e1 = r_top / sphi - 1
        checks.append(abs(e1) <= 0.03)
        print("  1. top plate tau/sigma_n = %.4f, sin phi = %.4f (%+.2f %%, within 3 %%): %s"
              % (r_top, sphi, 100 * e1, "ok" if checks[-1] else "FAIL"))
        e2 = r_bot / sphi - 1
        checks.append(abs(e2) <= 0.03)
        print("  2. bottom plate tau/sigma_n = %.4f (%+.2f %%, within 3 %%): %s"
              % (r_bot, 100 * e2, "ok" if checks[-1] else "FAIL"))
        e3 = abs(top[0]) / abs(bot[0]) - 1
        checks.append(abs(e3) <= 0.03)
        print("  3. shear forces top/bottom - 1 = %+.2f %% (within 3 %%): %s"
              % (100 * e3, "ok" if checks[-1] else "FAIL"))
        sn = 0.5 * (abs(top[1]) + abs(bot[1])) / L
        e4 = -soil["sigma_yy"] / sn - 1
        checks.append(abs(e4) <= 0.03)
        print("  4. the soil's sigma_yy %.1f Pa against the plates' sigma_n %.1f Pa (%+.2f %%, within 3 %%): %s"
              % (soil["sigma_yy"], sn, 100 * e4, "ok" if checks[-1] else "FAIL"))
        ok = all(checks)
    finally:
        if not a.keep:
            shutil.rmtree(tmp, ignore_errors=True)
    print("simple shear:", "ok" if ok else "FAIL")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()

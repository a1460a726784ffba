#!/usr/bin/env python3
"""A periodic strip (<domain periodic="x">, period 0.2 m) on a floor of wall particles.

  periodic_strip_check.py TALUS_EXE [--keep DIR]

1. Soil at rest (phi = 30 deg, Jaky K0 start, no-slip floor, dp 10 mm, 80 mm deep) to 0.2 s:
   the vertical stress in the soil next to the seam (x within dp of x = 0 or x = L) equals that
   in the middle (|x - L/2| < dp), row by row, within 0.1 % of rho g H; and every particle stays
   within 0.01 dp of where it started. Without the wrap the seam is two free ends: the stress
   there falls to the K0-free edge and the soil spreads by centimetres.
2. Water (rho0 1000, free-slip floor, hydrostatic start, dp 10 mm, 100 mm deep) given a uniform
   velocity U = 0.75 m/s along x, to 0.4 s (1.5 periods): no particle is removed, every particle
   has crossed the seam, each one's displacement (unwrapped snapshot to snapshot by the minimum
   image) is U t within 0.05 dp, and the pressure next to the seam equals that in the middle,
   row by row, within 0.1 % of rho g H (the strip is invariant under a shift along x, so only
   round-off may differ: measured 1.2e-13; a seam that cut the pairs would leave a free end
   there, a pressure difference of order rho g H).
Exits 1 if a check fails.
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np

from talus_tools import snapshots

L = 0.2
G = 9.81


def soil_case(dp, H):
    return f"""<?xml version="1.0"?>
<talus version="1" name="periodic_soil" dim="2">
  <constants dp="{dp}" hdp="1.5" kernel="wendland" cfl="0.2" gravity="0 {-G}"/>
  <materials>
    <soil name="sand" rho="2650" E="1e6" nu="0.3" c="0" phi="30" psi="0" visco="0.1" k0="jaky"/>
    <wall name="floor" slip="noslip"/>
  </materials>
  <geometry>
    <box material="floor" min="0 {-3 * dp}" max="{L} 0"/>
    <box material="sand" min="0 0" max="{L} {H}"/>
  </geometry>
  <domain min="0 {-6 * dp}" max="{L} {4 * H}" periodic="x"/>
  <execution tmax="0.2" tout="0.05"/>
</talus>
"""


def water_case(dp, H, U):
    return f"""<?xml version="1.0"?>
<talus version="1" name="periodic_water" dim="2">
  <constants dp="{dp}" hdp="1.5" kernel="wendland" cfl="0.2" gravity="0 {-G}"/>
  <materials>
    <fluid name="water" rho0="1000" coefsound="20" gamma="7" ddt="fourtakas"/>
    <wall name="floor" slip="freeslip"/>
  </materials>
  <geometry>
    <box material="floor" min="0 {-3 * dp}" max="{L} 0"/>
    <box material="water" min="0 0" max="{L} {H}" vel="{U} 0"/>
  </geometry>
  <domain min="0 {-6 * dp}" max="{L} {4 * H}" periodic="x"/>
  <execution tmax="0.4" tout="0.02"/>
</talus>
"""


def run(exe, tmp, name, group, xml):
    case = os.path.join(tmp, name + ".xml")
    open(case, "w").write(xml)
    out = os.path.join(tmp, name)
    subprocess.run([exe, "gencase", case, out, "--force"], check=True, stdout=subprocess.DEVNULL)
    subprocess.run([exe, "run", out, "--quiet", "--threads", "2"], check=True,
                   stdout=subprocess.DEVNULL, env=dict(os.environ, OMP_NUM_THREADS="2"))
    snaps = []
    for p in snapshots.paths(out):
        with h5py.File(p, "r") as f:
            grp = f[group]
            s = dict(t=float(f.attrs["time"]), removed=int(f.attrs["removed"]))
            for k in ("id", "pos", "vel", "stress", "p"):
                if k in grp:
                    s[k] = grp[k][:]
            order = np.argsort(s["id"])
            snaps.append({k: (v[order] if isinstance(v, np.ndarray) else v) for k, v in s.items()})
    return snaps


def seam_vs_middle(x, y, q, dp):
    """Largest row-by-row difference of the mean of q next to the seam and in the middle."""
    seam = (x < dp) | (x > L - dp)
    mid = np.abs(x - 0.5 * L) < dp
    worst = 0.0
    for row in np.unique(np.round(y / dp)):
        r = np.abs(y / dp - row) < 0.5
        if (r & seam).any() and (r & mid).any():
            worst = max(worst, abs(q[r & seam].mean() - q[r & mid].mean()))
    return worst


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("talus")
    ap.add_argument("--keep", default=None)
    a = ap.parse_args()
    tmp = a.keep or tempfile.mkdtemp(prefix="talus_periodic_strip_")
    os.makedirs(tmp, exist_ok=True)
    ok = True
    try:
        dp, H = 0.01, 0.08
        s = run(a.talus, tmp, "soil_rest", "soil", soil_case(dp, H))
        first, last = s[0], s[-1]
        x, y = last["pos"][:, 0], last["pos"][:, 1]
        scale = 2650 * G * H
        d = seam_vs_middle(x, y, last["stress"][:, 1], dp) / scale
        c1 = d < 1e-3 and last["removed"] == 0
        print("1a. soil at rest, t = %g s: sigma_yy next to the seam against the middle, largest row "
              "difference %.2e of rho g H (< 1e-3), %d removed: %s"
              % (last["t"], d, last["removed"], "ok" if c1 else "FAIL"))
        move = np.abs(last["pos"][:, :2] - first["pos"][:, :2])
        move[:, 0] = np.minimum(move[:, 0], L - move[:, 0])
        m = move.max()
        c2 = m < 0.01 * dp
        print("1b. largest displacement %.2e m (< 0.01 dp = %.0e m): %s" % (m, 0.01 * dp, "ok" if c2 else "FAIL"))

        dp, H, U = 0.01, 0.1, 0.75
        w = run(a.talus, tmp, "water_move", "fluid", water_case(dp, H, U))
        disp = np.zeros(len(w[0]["id"]))
        crossed = np.zeros(len(w[0]["id"]), dtype=bool)
        for s0, s1 in zip(w[:-1], w[1:]):
            assert len(s1["id"]) == len(s0["id"]) and (s1["id"] == s0["id"]).all()
            dx = s1["pos"][:, 0] - s0["pos"][:, 0]
            crossed |= np.abs(dx) > 0.5 * L
            disp += dx - L * np.round(dx / L)
        last = w[-1]
        t = last["t"]
        x, y = last["pos"][:, 0], last["pos"][:, 1]
        err = np.abs(disp - U * t).max()
        inside = ((x >= 0) & (x < L)).all()
        c3 = last["removed"] == 0 and crossed.all() and inside and err < 0.05 * dp
        print("2a. water at U = %g m/s to t = %g s: %d removed, %d of %d particles crossed the seam, "
              "all inside [0, L): %s; displacement U t = %.4f m, largest error %.2e m (< 0.05 dp): %s"
              % (U, t, last["removed"], crossed.sum(), len(crossed), inside, U * t, err,
                 "ok" if c3 else "FAIL"))
        dpr = seam_vs_middle(x, y, last["p"], dp) / (1000 * G * H)
        c4 = dpr < 1e-3
        print("2b. pressure next to the seam against the middle, largest row difference %.2e of "
              "rho g H (< 1e-3): %s" % (dpr, "ok" if c4 else "FAIL"))
        ok = c1 and c2 and c3 and c4
    finally:
        if not a.keep:
            shutil.rmtree(tmp, ignore_errors=True)
    print("periodic strip:", "ok" if ok else "FAIL")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()

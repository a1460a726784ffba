#!/usr/bin/env python3
"""The checks of the hard-case suite on one finished run directory:
no NaN, no lost particle, bounded total energy, no interpenetration beyond 5 % of dp.

Reads OUTDIR/case.h5, OUTDIR/parts/part_NNNN.h5 (every snapshot) and OUTDIR/run.json.
Figures, SI units, 2D per metre of depth:

  finished      run.json's status is "finished" (the run reached tmax)
  finite        every position, velocity and stress of every snapshot is finite
  removed       particles that left the domain (run.json); the check wants 0
  energy        E(t) = sum over continuum and rock particles of m (|v|^2 / 2 - g . x) plus the
                elastic energy of the soil, sum V [(1 + nu) s:s - nu (tr s)^2] / (2 E) (the
                complementary energy of linear elasticity; one soil material only), plus the fluid's work of compression
                under the Tait law of run.json (module fluid/wcsph; rocks store none). The
                losses (plasticity, viscosity, contact damping) can only take energy out, so
                E(t) - E(0) must stay below 1 % of the energy in play: the largest drop of the
                gravity potential over the run, plus E_el(0), plus the kinetic energy at t = 0,
                plus the work of lifting all the mass by one dp (a floor for cases at rest).
                Sampled at the snapshots.
  soil in rock  the deepest soil (or fluid) particle centre inside a rock: minus the signed
                distance to the body's exact shape (box, disc, polygon) at its snapshot
                position and angle, over every rock and snapshot; negative when every centre
                stayed outside (then it is the closest approach); the check wants it under 5 % dp
  rock contact  the deepest mean overlap of any DEM contact over the run (run.json, module
                rigid/bodies, dem_deepest_mean_overlap_m); the check wants it under 5 % dp

  python3 -m talus_tools.hard_case_checks OUTDIR [--groups rock,...] [--json FILE]

--groups: the snapshot groups whose energy counts (default all), e.g. rock for a DEM case
whose idle water tank (a case needs a continuum) would otherwise add its sloshing.

Exit status 0 when every check passes, 1 when one fails or the run cannot be read. As a
module: analyse(outdir) returns the figures; checks(figures) the list of (name, ok, text).
"""
import argparse
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

from talus_tools import run_summary, snapshots
from talus_tools.errors import ReadError

TOL_ENERGY = 0.01       # share of the energy in play that E(t) may rise above E(0)
TOL_PENETRATION = 0.05  # share of dp


class CheckError(Exception):
    pass


def _floats(text):
    return [float(v) for v in text.split()]


def read_case(outdir):
    path = os.path.join(outdir, "case.h5")
    if not os.path.exists(path):
        raise CheckError("%s: missing (run talus gencase first)" % path)
    with h5py.File(path, "r") as f:
        root = ET.fromstring(bytes(f["case_xml"][()].astype(np.uint8)).decode())
        bodies = []
        if "bodies" in f:
            b = f["bodies"]
            off = b["shape_offset"][()]
            data = b["shape_data"][()]
            for k in range(int(b.attrs["count"])):
                bodies.append({"shape": int(b["shape"][k]), "data": data[off[k]:off[k + 1]],
                               "com0": b["com"][k]})
    const = root.find("constants")
    if const is None or "dp" not in const.attrib:
        raise CheckError("%s: the case has no <constants dp>" % path)
    dim = int(root.get("dim", "2"))
    g = np.array(_floats(const.get("gravity", "0 -9.81" if dim == 2 else "0 0 -9.81")))
    soils = {}
    mats = root.find("materials")
    for m in (mats if mats is not None else []):
        if m.tag == "soil":
            soils[m.get("name")] = (float(m.get("E")), float(m.get("nu")))
    return {"dp": float(const.get("dp")), "dim": dim, "g": g, "bodies": bodies, "soils": soils}


def _body_frame_distance(body, x, angle, pts):
    """Signed distance (negative inside) from points pts (n x 2, world) to the body's shape at
    centre x and angle (2D)."""
    c, s = math.cos(angle), math.sin(angle)
    d = pts - x[:2]
    # Into the body frame at t = 0 (centre of mass at the origin): rotate by -angle.
    p = np.stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]], axis=1)
    com0 = np.asarray(body["com0"][:2])
    data = body["data"]
    if body["shape"] == 0:  # box: lo xyz, hi xyz (world, t = 0)
        lo, hi = np.array(data[0:2]) - com0, np.array(data[3:5]) - com0
        half, mid = (hi - lo) / 2, (hi + lo) / 2
        q = np.abs(p - mid) - half
        outside = np.linalg.norm(np.maximum(q, 0), axis=1)
        return outside + np.minimum(np.max(q, axis=1), 0)
    if body["shape"] == 1:  # disc: centre xyz, radius
        return np.linalg.norm(p - (np.array(data[0:2]) - com0), axis=1) - data[3]
    if body["shape"] == 2:  # polygon: x y of each vertex
        v = np.array(data).reshape(-1, 2) - com0
        dist = np.full(len(p), np.inf)
        inside = np.zeros(len(p), dtype=bool)
        for a, b in zip(v, np.roll(v, -1, axis=0)):
            e = b - a
            t = np.clip(((p - a) @ e) / (e @ e), 0, 1)
            dist = np.minimum(dist, np.linalg.norm(p - (a + t[:, None] * e), axis=1))
            crosses = (a[1] > p[:, 1]) != (b[1] > p[:, 1])
            xint = a[0] + (p[:, 1] - a[1]) * e[0] / np.where(e[1] == 0, 1, e[1])
            inside ^= crosses & (p[:, 0] < xint)
        return np.where(inside, -dist, dist)
    raise CheckError("unknown body shape kind %d" % body["shape"])


def _bounding_radius(body):
    """The largest distance of a point of the shape from its centre of mass (m)."""
    data, com0 = np.asarray(body["data"]), np.asarray(body["com0"][:2])
    if body["shape"] == 0:
        return float(np.max(np.linalg.norm(np.array([[data[i], data[j]] for i in (0, 3) for j in (1, 4)]) - com0,
                                           axis=1)))
    if body["shape"] == 1:
        return float(np.linalg.norm(data[0:2] - com0) + data[3])
    return float(np.max(np.linalg.norm(data.reshape(-1, 2) - com0, axis=1)))


def read_summary(outdir):
    """What the checks take from run.json: the Tait law (rho0, gamma, B) of the fluid if any,
    whether the run finished, the particles removed, the deepest DEM overlap, the wall time."""
    s = run_summary.read(outdir)
    fluid, rigid = run_summary.module(s, "fluid/wcsph"), run_summary.module(s, "rigid/bodies")
    tait = [(fluid["config"]["rho0_kg_m3"], fluid["config"]["gamma"], fluid["config"]["B_Pa"])] if fluid else []
    return {"tait": tait, "finished": run_summary.finished(s), "removed": s["particles"]["removed"],
            "dem_depth": rigid["summary"].get("dem_deepest_mean_overlap_m") if rigid else None,
            "wall_s": s["wall_s"]}


def analyse(outdir, groups=None):
    """The figures of run directory outdir; groups: the snapshot groups (fluid, soil, rock)
    whose energy is summed, all when None."""
    case = read_case(outdir)
    log = read_summary(outdir)
    dim, g, dp = case["dim"], case["g"], case["dp"]
    if dim != 2 and case["bodies"]:
        raise CheckError("%s: the rock checks are 2D only" % outdir)
    files = snapshots.paths(outdir)
    times, ke, pe, el = [], [], [], []
    finite = True
    depth = -math.inf  # deepest continuum centre inside a rock; negative: the closest one outside
    if len(case["soils"]) > 1:
        raise CheckError("%s: %d soil materials; the elastic energy needs one E and nu (one soil only)"
                         % (outdir, len(case["soils"])))
    E, nu = next(iter(case["soils"].values())) if case["soils"] else (None, None)
    mass = 0.0  # the mass whose energy counts, from the first snapshot
    for fname in files:
        with h5py.File(fname, "r") as f:
            times.append(float(f.attrs["time"]))
            k = p = e = 0.0
            moving = []
            for grp in f.attrs["groups"].decode().split(","):
                if not grp:
                    continue
                G = f[grp]
                if groups is not None and grp not in groups:
                    if grp != "rock":
                        moving.append(G["pos"][()][:, :dim])
                    continue
                x, v, m = G["pos"][()][:, :dim], G["vel"][()][:, :dim], G["mass"][()]
                if len(times) == 1:
                    mass += float(np.sum(m))
                finite &= bool(np.isfinite(x).all() and np.isfinite(v).all())
                k += 0.5 * float(np.sum(m * np.sum(v * v, axis=1)))
                p -= float(np.sum(m * (x @ g[:dim])))
                if grp == "fluid" and log["tait"]:
                    # Tait: the work of compression per unit mass, int p / rho^2 drho from rho0,
                    # (B / rho0) [(r^(gamma-1) - 1) / (gamma - 1) + 1 / r - 1], r = rho / rho0.
                    rho0, gam, B = log["tait"][0]
                    r = G["rho"][()] / rho0
                    e += float(np.sum(m * (B / rho0) * ((r ** (gam - 1) - 1) / (gam - 1) + 1 / r - 1)))
                if "stress" in G:
                    s = G["stress"][()]
                    finite &= bool(np.isfinite(s).all())
                    if E is None:
                        raise CheckError("%s: stress in group %s but no <soil> in the case" % (fname, grp))
                    vol = m / G["rho"][()]
                    ss = np.sum(s[:, :3] ** 2, axis=1) + 2 * np.sum(s[:, 3:] ** 2, axis=1)
                    tr = np.sum(s[:, :3], axis=1)
                    e += float(np.sum(vol * ((1 + nu) * ss - nu * tr * tr) / (2 * E)))
                if grp != "rock":
                    moving.append(x)
            ke.append(k)
            pe.append(p)
            el.append(e)
            if case["bodies"] and moving and "bodies" in f:
                bx, ba = f["bodies"]["x"][()], f["bodies"]["orientation"][()]
                pts = np.concatenate(moving)
                for b, body in enumerate(case["bodies"]):
                    r = _bounding_radius(body)
                    near = pts[np.sum((pts - bx[b][:2]) ** 2, axis=1) < (r + dp) ** 2]
                    if len(near):
                        depth = max(depth, float(-np.min(_body_frame_distance(body, bx[b], ba[b], near))))
    ke, pe, el = np.array(ke), np.array(pe), np.array(el)
    etot = ke + pe + el
    in_play = float(np.max(pe[0] - pe)) + el[0] + ke[0] + mass * float(np.linalg.norm(g)) * dp
    rise = float(np.max(etot - etot[0]))
    return {"outdir": outdir, "dp": dp, "snapshots": len(files), "t_end": times[-1], "finished": log["finished"],
            "finite": finite, "removed": log["removed"], "wall_s": log["wall_s"],
            "energy_groups": groups, "energy_start": float(etot[0]), "energy_end": float(etot[-1]), "energy_rise": rise,
            "energy_in_play": in_play, "energy_rise_share": rise / in_play,
            "elastic_start": float(el[0]), "pe_drop_max": float(np.max(pe[0] - pe)),
            "ke_peak": float(np.max(ke)),
            "soil_in_rock_depth": depth if case["bodies"] and depth > -math.inf else None,
            "rock_contact_depth": log["dem_depth"]}


def checks(r):
    dp = r["dp"]
    out = [("finished", r["finished"], "run reached t = %.3g s" % r["t_end"]),
           ("finite", r["finite"], "positions, velocities, stresses finite in %d snapshots" % r["snapshots"]),
           ("no lost particle", r["removed"] == 0, "removed %s" % r["removed"]),
           ("bounded energy", r["energy_rise_share"] <= TOL_ENERGY,
            "E(t) - E(0) at most %+.3g J/m = %+.3f %% of the %.4g J/m in play (limit %g %%); at the end %+.4g J/m"
            % (r["energy_rise"], 100 * r["energy_rise_share"], r["energy_in_play"], 100 * TOL_ENERGY,
               r["energy_end"] - r["energy_start"]))]
    if r["soil_in_rock_depth"] is not None:
        d = r["soil_in_rock_depth"]
        out.append(("soil in rock", d <= TOL_PENETRATION * dp,
                    ("deepest continuum particle inside a rock %.3g m = %.2f %% dp (limit %g %%)" if d > 0 else
                     "no continuum particle inside a rock; the closest %.3g m = %.2f %% dp outside (limit %g %% inside)")
                    % (abs(d), 100 * abs(d) / dp, 100 * TOL_PENETRATION)))
    if r["rock_contact_depth"] is not None:
        d = r["rock_contact_depth"]
        out.append(("rock contact", d <= TOL_PENETRATION * dp,
                    "deepest DEM contact %.3g m = %.2f %% dp (limit %g %%)" % (d, 100 * d / dp, 100 * TOL_PENETRATION)))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--json")
    ap.add_argument("--groups", default="")
    a = ap.parse_args()
    try:
        r = analyse(a.outdir, [g for g in a.groups.split(",") if g] or None)
    except (CheckError, ReadError, OSError, KeyError) as e:
        print("hard_case_checks: %s" % e, file=sys.stderr)
        sys.exit(1)
    ok = True
    for name, good, text in checks(r):
        print("%-16s %s  %s" % (name, "ok  " if good else "FAIL", text))
        ok &= good
    if a.json:
        with open(a.json, "w") as f:
            json.dump(r, f, indent=1)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""T-Case 2 (cohesive slope, Bui et al. 2008): the figures of a Talus slope run next to the
Bishop critical circle of `talus fos`.

Reads OUTDIR/parts/part_NNNN.h5 (group /soil: pos, disp, eps_p, mass, id, stress),
OUTDIR/run.json and OUTDIR/probes.csv (an <energy> probe, default "soil"), and the JSON of
`talus fos CASE --json FOS.json`. Prints, SI units:

  settling      the largest displacement of any particle between the snapshot at --settle
                (the end of the damped geostatic stage, default 1 s) and each later one, by
                particle id; the largest over the run is "max displacement after settling"
                (the stable twin must keep it under 2 cm over 3 s)
  slide mass    the particles that moved more than --moved (default 0.1 m) by the last
                snapshot, on their initial positions, against the Bishop slide mass (between
                the critical circle and the ground): the share of the SPH slide inside the
                circle, the share of the Bishop mass that moved, and their intersection over
                union (IoU), all by particle count (equal particle areas)
  energy        kinetic energy from probes.csv: its peak, its value at the end, and the check
                that it never exceeds the potential energy released up to then (sum m g (-u_y)
                from the snapshots, interpolated) plus the peak kinetic energy of the settling
                stage (released elastic energy of the K0 start)
  tension       particles at the apex of the cone (tension cut off: the mean stress within 1 % of
                k_c / (3 alpha_phi) of run.json), per snapshot: where tension cracks open
  health        particles removed (run.json), and whether any position is not finite

With --png the figure has one row per --times snapshot: |disp| and eps_p on the current
positions, with the Bishop circle and ground line at their initial place.

  python3 -m talus_tools.tcases.tcase2 out/tcase2 --fos out/tcase2/fos.json --png out/tcase2/tcase2.png
  python3 -m talus_tools.tcases.tcase2 out/tcase2_H5 --fos out/tcase2_H5/fos.json --json out/tcase2_H5/a.json

As a module: analyse(outdir, fos_json, ...) returns the figures as a dict. Errors raise
AnalysisError; the CLI prints one line and exits with status 1.
"""
import argparse
import json
import math
import os
import sys

import numpy as np

from talus_tools import probes, run_summary, snapshots
from talus_tools.errors import ReadError


class AnalysisError(ReadError):
    pass


def read_snapshots(outdir):
    """The /soil columns of every snapshot in order, positions and displacements in the plane."""
    out = []
    for f in snapshots.paths(outdir):
        s = snapshots.read_group(f, "soil", ("id", "pos", "disp", "eps_p", "mass", "stress"))
        s["pos"], s["disp"] = s["pos"][:, :2], s["disp"][:, :2]
        s["file"] = f
        out.append(s)
    return out


def by_id(s):
    order = np.argsort(s["id"])
    return {k: (v[order] if isinstance(v, np.ndarray) else v) for k, v in s.items()}


def nearest(snaps, t):
    return min(snaps, key=lambda s: abs(s["time"] - t))


def inside_polygon(pts, poly):
    """Even-odd rule, vectorised over pts (n x 2)."""
    x, y = pts[:, 0], pts[:, 1]
    inside = np.zeros(len(pts), bool)
    px, py = poly[:, 0], poly[:, 1]
    j = len(poly) - 1
    for i in range(len(poly)):
        cond = (py[i] > y) != (py[j] > y)
        with np.errstate(divide="ignore", invalid="ignore"):
            xint = (px[j] - px[i]) * (y - py[i]) / (py[j] - py[i]) + px[i]
        inside ^= cond & (x < xint)
        j = i
    return inside


def read_energy(outdir, probe):
    path = os.path.join(outdir, "probes.csv")
    cols = probes.read(path)
    if probe + ".ke" not in cols:
        raise AnalysisError("%s: no column %s.ke (an <energy name=\"%s\"> probe)" % (path, probe, probe))
    return cols["time"], cols[probe + ".ke"]


def analyse(outdir, fos_json, settle=1.0, moved=0.1, energy_probe="soil"):
    with open(fos_json) as f:
        fos = json.load(f)
    snaps = [by_id(s) for s in read_snapshots(outdir)]
    res = {"outdir": outdir, "bishop_fos": fos["fos"], "circle": fos["circle"]}
    # Health.
    summary = run_summary.read(outdir)
    res["particles_removed"] = summary["particles"]["removed"]
    soil = run_summary.module(summary, "soil/drucker-prager")
    cone = (soil["config"]["alpha_phi"], soil["config"]["k_c_Pa"]) if soil else None
    if cone and cone[0] > 0:
        apex_mean = cone[1] / (3 * cone[0])  # tension positive: the largest mean stress
        res["apex_mean_stress"] = apex_mean
        res["apex_particles_by_time"] = []
        for s in snaps:
            mean = s["stress"][:, :3].sum(axis=1) / 3
            at = mean >= 0.99 * apex_mean
            x0 = s["pos"][at] - s["disp"][at]
            res["apex_particles_by_time"].append(
                (s["time"], int(at.sum()), [float(x0[:, 0].min()), float(x0[:, 0].max())] if at.any() else None))
    res["all_finite"] = bool(all(np.isfinite(s["pos"]).all() for s in snaps))
    res["t_end"] = snaps[-1]["time"]
    # Settling: largest displacement after the end of the geostatic stage.
    s0 = nearest(snaps, settle)
    after = []
    for s in snaps:
        if s["time"] <= s0["time"] + 1e-9:
            continue
        if not np.array_equal(s["id"], s0["id"]):
            raise AnalysisError("particles were removed between t = %g and %g s" % (s0["time"], s["time"]))
        after.append((s["time"], float(np.linalg.norm(s["disp"] - s0["disp"], axis=1).max())))
    res["settle_time"] = s0["time"]
    res["max_disp_after_settling"] = max((u for _, u in after), default=0.0)
    res["disp_after_settling_by_time"] = after
    # Slide mass against the Bishop slide mass, on initial positions.
    last = snaps[-1]
    x0 = last["pos"] - last["disp"]
    u = np.linalg.norm(last["disp"], axis=1)
    sph = u > moved
    bishop = inside_polygon(x0, np.array(fos["slide_mass"], float))
    n_sph, n_b, n_both = int(sph.sum()), int(bishop.sum()), int((sph & bishop).sum())
    union = int((sph | bishop).sum())
    res["slide"] = {"moved_threshold_m": moved, "sph_particles": n_sph, "bishop_particles": n_b,
                    "sph_inside_circle": n_both / n_sph if n_sph else float("nan"),
                    "bishop_moved": n_both / n_b if n_b else float("nan"),
                    "iou": n_both / union if union else float("nan")}
    res["max_disp_end"] = float(u.max())
    res["max_eps_p_end"] = float(last["eps_p"].max())
    # Energy bound.
    t, ke = read_energy(outdir, energy_probe)
    g = 9.81
    st = np.array([s["time"] for s in snaps])
    pe = np.array([float(np.sum(s["mass"] * g * (-s["disp"][:, 1]))) for s in snaps])
    pe_t = np.interp(t, st, pe)
    ke_settle = float(ke[t <= settle].max()) if np.any(t <= settle) else 0.0
    excess = ke - (np.maximum(pe_t, 0) + ke_settle)
    res["energy"] = {"ke_peak": float(ke.max()), "t_ke_peak": float(t[np.argmax(ke)]),
                     "ke_end": float(ke[-1]), "ke_settling_peak": ke_settle,
                     "pe_released_end": float(pe[-1]),
                     "bounded": bool(np.all(excess <= 1e-9 * max(1.0, ke.max()))),
                     "worst_excess": float(excess.max())}
    return res, snaps, fos


def plot(res, snaps, fos, times, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    prof = np.column_stack([fos["profile"]["x"], fos["profile"]["y"]]).astype(float)
    arc = np.array(fos["arc"], float)
    chosen = [nearest(snaps, t) for t in times]
    fig, axes = plt.subplots(len(chosen), 2, figsize=(13, 2.6 * len(chosen) + 0.6), squeeze=False)
    umax = max(res["max_disp_end"], 1e-3)
    for row, s in zip(axes, chosen):
        u = np.linalg.norm(s["disp"], axis=1)
        for ax, val, lab, kw in ((row[0], u, "|disp| (m)", dict(cmap="jet", vmin=0, vmax=umax)),
                                 (row[1], np.log10(s["eps_p"] + 1e-6), "log10 eps_p",
                                  dict(cmap="viridis", vmin=-4, vmax=0))):
            sc = ax.scatter(s["pos"][:, 0], s["pos"][:, 1], c=val, s=2, **kw)
            ax.plot(prof[:, 0], prof[:, 1], "k-", lw=0.6)
            ax.plot(arc[:, 0], arc[:, 1], "r--", lw=1.0)
            ax.set_aspect("equal")
            ax.set_xlim(prof[:, 0].min() - 0.5, prof[:, 0].max() + 0.4 * (prof[:, 0].max() - prof[:, 0].min()))
            ax.set_ylim(-0.5, prof[:, 1].max() + 1)
            ax.set_title("t = %.2f s: %s" % (s["time"], lab), fontsize=9)
            fig.colorbar(sc, ax=ax, shrink=0.8)
    fig.suptitle("%s: Bishop FoS %.3f (red: critical circle and ground at t = 0); slide IoU %.2f"
                 % (os.path.basename(os.path.normpath(res["outdir"])), res["bishop_fos"], res["slide"]["iou"]))
    fig.tight_layout()
    fig.savefig(png, dpi=100)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--fos", required=True, help="JSON of talus fos for the same case")
    ap.add_argument("--settle", type=float, default=1.0)
    ap.add_argument("--moved", type=float, default=0.1)
    ap.add_argument("--energy", default="soil")
    ap.add_argument("--times", default="1,2,3,5", help="snapshot times of the figure (s)")
    ap.add_argument("--png")
    ap.add_argument("--json")
    args = ap.parse_args()
    try:
        res, snaps, fos = analyse(args.outdir, args.fos, args.settle, args.moved, args.energy)
        sl, en = res["slide"], res["energy"]
        print("run %s to t = %.3f s: particles removed %s, all positions finite: %s"
              % (args.outdir, res["t_end"], res["particles_removed"], res["all_finite"]))
        print("max displacement after settling (t > %.3f s): %.4f m" % (res["settle_time"], res["max_disp_after_settling"]))
        print("max displacement at the end %.3f m, max eps_p %.3f" % (res["max_disp_end"], res["max_eps_p_end"]))
        print("slide (|u| > %.3g m): %d particles, %.0f %% inside the Bishop circle; Bishop mass %d particles, "
              "%.0f %% moved; IoU %.3f" % (sl["moved_threshold_m"], sl["sph_particles"], 100 * sl["sph_inside_circle"],
                                           sl["bishop_particles"], 100 * sl["bishop_moved"], sl["iou"]))
        if "apex_particles_by_time" in res:
            worst = max(res["apex_particles_by_time"], key=lambda r: r[1])
            print("tension apex (mean stress >= 0.99 x %.4g Pa): at most %d particles (t = %.2f s)%s"
                  % (res["apex_mean_stress"], worst[1], worst[0],
                     "" if worst[2] is None else ", initial x from %.2f to %.2f m" % tuple(worst[2])))
        print("kinetic energy: peak %.4g J/m at t = %.2f s, end %.4g J/m; bounded by released energy: %s"
              % (en["ke_peak"], en["t_ke_peak"], en["ke_end"], en["bounded"]))
        if args.json:
            with open(args.json, "w") as f:
                json.dump(res, f, indent=1)
        if args.png:
            plot(res, snaps, fos, [float(t) for t in args.times.split(",")], args.png)
            print("wrote %s" % args.png)
    except (ReadError, OSError, KeyError, ValueError) as e:
        sys.exit("tcase2: error: %s" % e)


if __name__ == "__main__":
    main()

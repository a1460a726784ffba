#!/usr/bin/env python3
"""Results of the earth-rock aggregate slope study (docs/study.md) from a
`talus sweep` output directory and the case directory of tools/study_cases.py:

  tools/study_figures.py CASES_DIR SWEEP_OUT [--time 5] [--outdir D] [--fig6 N45,H45]

writes to D (default SWEEP_OUT):
  study_results.csv  every case: scheme, angle, rocks, blending ratio, and at t = --time (or
                     the last time every case reached, if earlier) the displacement of P1 and P2
                     (ux, uy, R = |u|, m), whether the case ran to its end, and its cost
                     from run.json: particles, steps, threads, wall time (s, all its
                     segments when resumed) and particle-steps per second (empty while
                     the case has not ended);
  fig7_p1_time.png   displacement against time at P1 for 25 and 45 deg, the three schemes (the
                     paper's Fig. 7): R solid, the horizontal ux dashed, for the grid layout;
                     where random placements of a scheme ran (cases with a seed), the band
                     from their least to their largest R at each time, and their mean dotted;
  fig8_r_angle.png   R at P1 and at P2 against the slope angle, the three schemes (Fig. 8): the
                     grid layout as points, and where random placements ran, their mean with
                     error bars from the least to the largest;
  fig6_velocity.png  |v| of the 45 deg slope at three times, one row per case of --fig6 that ran
                     (default N45 and H45: no rocks and huge rocks on the grid; Fig. 6);
  geometry.png       the drawing of the 45 deg case with small rocks: slope, walls, rocks, probes.
Prints the table. Missing cases are listed and left out of the figures. Errors print one line
and exit 1. numpy, matplotlib and h5py only.
"""
import argparse
import os
import sys

import numpy as np

import plot_slope
from talus_tools import ReadError
from talus_tools import probes as probes_csv
from talus_tools import run_summary
from talus_tools import study_list
from talus_tools.study_list import COLOUR, SCHEME_NAME


def fail(msg):
    print(f"study_figures.py: error: {msg}", file=sys.stderr)
    sys.exit(1)


def read_probes(path):
    try:
        return probes_csv.read(path)
    except ReadError as e:
        fail(str(e))


def cost(run_dir):
    """particles, steps, threads, wall_s, particle_steps_per_s of a finished run, as CSV fields
    ("" each while run.json is missing: the run has not ended)."""
    try:
        s = run_summary.read(run_dir)
    except ReadError:
        return ",,,,"
    if not run_summary.finished(s):  # still running, or killed (its cost so far is partial)
        return ",,,,"
    return "%d,%d,%d,%.1f,%.4g" % (s["particles"]["total"], s["steps"], s["threads"], s["wall_s"],
                                   s["particle_steps_per_s"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("cases")
    ap.add_argument("sweep")
    ap.add_argument("--time", type=float, default=5.0)
    ap.add_argument("--outdir")
    ap.add_argument("--fig6", default="N45,H45", help="the cases of Fig. 6, one row each (default N45,H45)")
    args = ap.parse_args()
    out = args.outdir or args.sweep
    os.makedirs(out, exist_ok=True)
    try:
        meta = study_list.read(args.cases)
    except ReadError as e:
        fail(str(e))
    probes, missing = {}, []
    for m in meta:
        p = os.path.join(args.sweep, m["case"], "probes.csv")
        if os.path.exists(p):
            probes[m["case"]] = read_probes(p)
        else:
            missing.append(m["case"])
    if not probes:
        fail(f"{args.sweep}: no case has a probes.csv yet")
    t_end = min(args.time, min(p["time"][-1] for p in probes.values()))
    if t_end < args.time - 1e-9:
        print(f"study_figures.py: the cases reach only t = {t_end:g} s; results are at that time")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = ["case,scheme,angle_deg,rocks,blending_ratio,time_s,P1_ux,P1_uy,P1_R,P2_ux,P2_uy,P2_R,finished,"
            "particles,steps,threads,wall_s,particle_steps_per_s"]
    table = {}
    for m in meta:
        c = m["case"]
        if c not in probes:
            continue
        p = probes[c]
        k = int(np.argmin(np.abs(p["time"] - t_end)))
        vals = [p[f"{q}.{v}"][k] for q in ("P1", "P2") for v in ("ux", "uy", "R")]
        done = os.path.exists(os.path.join(args.sweep, c, "sweep.done"))
        table[c] = (m["scheme"], float(m["angle_deg"]), vals)
        rows.append("%s,%s,%s,%s,%s,%.4g,%s,%d,%s" % (c, m["scheme"], m["angle_deg"], m["rocks"], m["blending_ratio"],
                                                      p["time"][k], ",".join("%.6g" % v for v in vals), done,
                                                      cost(os.path.join(args.sweep, c))))
    with open(os.path.join(out, "study_results.csv"), "w") as f:
        f.write("\n".join(rows) + "\n")
    print("%-7s %-3s %6s %10s %10s %10s %10s" % ("case", "", "angle", "P1 ux", "P1 R", "P2 uy", "P2 R"))
    for c, (s, a, v) in sorted(table.items(), key=lambda kv: (kv[1][0], kv[1][1])):
        print("%-7s %-3s %6g %10.4g %10.4g %10.4g %10.4g" % (c, s, a, v[0], v[2], v[4], v[5]))
    if missing:
        print("missing cases: " + ", ".join(missing))

    # The random placements of each scheme and angle (cases with a seed), for the bands.
    seeds = {}
    for m in meta:
        if m.get("seed") and m["case"] in table:
            seeds.setdefault((m["scheme"], float(m["angle_deg"])), []).append(m["case"])
    seeded = {c for cs in seeds.values() for c in cs}
    grid = {c: v for c, v in table.items() if c not in seeded}

    # Fig. 7: P1 against time, 25 and 45 deg.
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    for ax, angle in zip(axes, (25.0, 45.0)):
        for c, (s, a, _) in grid.items():
            if abs(a - angle) > 1e-9:
                continue
            p = probes[c]
            ax.plot(p["time"], p["P1.R"], "-", c=COLOUR[s], label=f"{SCHEME_NAME[s]}: R")
            ax.plot(p["time"], np.abs(p["P1.ux"]), "--", c=COLOUR[s], lw=0.9, label=f"{SCHEME_NAME[s]}: |ux|")
        for (s, a), cs in seeds.items():
            if abs(a - angle) > 1e-9:
                continue
            n = min(len(probes[c]["time"]) for c in cs)
            t = probes[cs[0]]["time"][:n]
            r = np.array([probes[c]["P1.R"][:n] for c in cs])
            ax.fill_between(t, r.min(0), r.max(0), color=COLOUR[s], alpha=0.2, lw=0,
                            label=f"{SCHEME_NAME[s]}: {len(cs)} random placements")
            ax.plot(t, r.mean(0), ":", c=COLOUR[s], lw=1.2)
        ax.set_title(f"P1 (slope top), {angle:g} deg")
        ax.set_xlabel("t (s)")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("displacement (m)")
    if axes[1].get_legend_handles_labels()[0]:
        axes[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig7_p1_time.png"), dpi=110)
    plt.close(fig)

    # Fig. 8: R against angle at P1 and P2.
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, q, idx in ((axes[0], "P1 (slope top)", 2), (axes[1], "P2 (slope toe)", 5)):
        for s in ("N", "S", "H"):
            pts = sorted((a, v[idx]) for c, (ss, a, v) in grid.items() if ss == s)
            if pts:
                ax.plot([x for x, _ in pts], [y for _, y in pts], "o-", c=COLOUR[s], label=SCHEME_NAME[s])
            ens = sorted((a, [table[c][2][idx] for c in cs]) for (ss, a), cs in seeds.items() if ss == s)
            if ens:
                xs = np.array([a for a, _ in ens]) + 0.3  # beside the grid's point
                mean = np.array([np.mean(v) for _, v in ens])
                lo = mean - np.array([np.min(v) for _, v in ens])
                hi = np.array([np.max(v) for _, v in ens]) - mean
                ax.errorbar(xs, mean, yerr=[lo, hi], fmt="s", ms=4, mfc="none", c=COLOUR[s], capsize=3,
                            label=f"{SCHEME_NAME[s]}: random placements, mean and range")
        ax.set_title(f"R at {q}, t = {t_end:g} s")
        ax.set_xlabel("slope angle (deg)")
        ax.set_ylabel("R (m)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig8_r_angle.png"), dpi=110)
    plt.close(fig)

    import h5py

    # Fig. 6: |v| of the 45 deg slope, the cases of --fig6 that ran.
    panels = [c for c in args.fig6.split(",") if c in probes]
    if panels:
        times = [t_end / 5, t_end / 2, t_end]
        fig, axes = plt.subplots(len(panels), 3, figsize=(15, 3.2 * len(panels)), squeeze=False)
        for r, c in enumerate(panels):
            snaps, stimes = plot_slope.snapshot_times(os.path.join(args.sweep, c))
            for col, t in enumerate(times):
                ax = axes[r][col]
                if not snaps:
                    continue
                sc = plot_slope.velocity_panel(ax, snaps[int(np.argmin(np.abs(stimes - t)))], f"{c}: ")
                fig.colorbar(sc, ax=ax, shrink=0.8, label="|v| (m/s)")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "fig6_velocity.png"), dpi=100)
        plt.close(fig)

    # The drawing of the geometry (S45, else any case).
    c = "S45" if "S45" in probes else next(iter(probes))
    with h5py.File(os.path.join(args.sweep, c, "case.h5")) as h:
        x, mat, body = h["particles/pos"][()], h["particles/mat"][()], h["particles/body"][()]
        names = h["particles"].attrs["materials"]
        names = names.decode() if isinstance(names, bytes) else names
        names = names.split(",")
    fig, ax = plt.subplots(figsize=(13, 4.5))
    for m, colour in ((names.index("soil"), "#c8b48c"),):
        sel = mat == m
        ax.scatter(x[sel, 0], x[sel, 1], s=0.5, c=colour, lw=0)
    sel = body >= 0
    ax.scatter(x[sel, 0], x[sel, 1], s=0.5, c="0.2", lw=0, label="rocks")
    for w, colour in (("base", "C3"), ("roller", "C0")):
        if w in names:
            s = mat == names.index(w)
            ax.scatter(x[s, 0], x[s, 1], s=0.5, c=colour, lw=0, label=f"{w} wall")
    p = probes[c]
    for q, mk in (("P1", "^"), ("P2", "v")):
        ax.plot(p[f"{q}.x"][0], p[f"{q}.y"][0], mk, c="m", ms=8, label=q)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"case {c}: soil, rocks, walls and probes at t = 0")
    ax.legend(fontsize=8, markerscale=4, loc="upper right")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "geometry.png"), dpi=120)
    plt.close(fig)
    print(f"wrote {out}/study_results.csv, fig6_velocity.png, fig7_p1_time.png, fig8_r_angle.png, geometry.png")


if __name__ == "__main__":
    main()

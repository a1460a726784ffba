#!/usr/bin/env python3
"""The slope study's Fig. 8 with its ensemble bands, from the measures tables of one or more
resolutions (tools/study_measures.py), so that it can be drawn again from what docs/ keeps:

  PYTHONPATH=tools tools/study_bands.py CSV [CSV ...] [--measures P1w_R,P2w_R] [--coupling skin]
                                        [--out fig8_bands.png] [--title T]
                                        [--series SERIES [SERIES ...] --angles 25,45 --out7 fig7_bands.png]

One panel per measure (default the window probes P1w and P2w, R in m), the measure at the
table's time against the slope angle:
- each scheme in its colour, each dp in its marker and line (dp 0.1 m dashed, finer solid);
- the grid layout (no seed) as points joined by a line;
- where random placements ran, their mean (open marker, dotted line, 0.3 deg to the right of
  the grid's point) with a band from the least to the largest of them, and the number of
  placements above it.
With --series (tables of tools/study_measures.py --series), also Fig. 7: the material P1's R
against time, one panel per angle of --angles, each scheme and dp, the grid runs as lines and
the random placements as their mean (dotted, with the dp's marker) in a band from the least to
the largest at each sample time. Rows of another coupling than --coupling are left out (the rock-free runs, coupling "none",
are always kept), so that one figure holds one coupling. Prints the plotted values as a
markdown table: scheme, angle, dp, placement, n, mean, sd, min, max. Errors print one line to
stderr and exit 1. numpy and matplotlib.
"""
import argparse
import os
import sys

from talus_tools import ReadError, ensemble, measures_table
from talus_tools.study_list import COLOUR, SCHEME_NAME

MARKER = {0.1: "o", 0.05: "s", 0.025: "D"}
LABEL = {"P1w_R": "P1w (slope top), R (m)", "P2w_R": "P2w (slope toe), R (m)", "P1_R": "P1, R (m)",
         "P2_R": "P2, R (m)", "front_advance_m": "front advance (m)", "displaced_area_m2": "area slid (m²)",
         "slip_depth_m": "slip depth below P1 (m)"}


def fail(msg):
    print(f"study_bands.py: error: {msg}", file=sys.stderr)
    sys.exit(1)


def groups(rows, measure):
    """{(scheme, dp, placement): [(angle, n, mean, sd, min, max)]} sorted by angle; the
    placement is "grid" or "random" (talus_tools.ensemble.placement of the row's seed)."""
    for r in rows:
        r["_placement"] = ensemble.placement(r.get("seed", ""))
        r["_dp"] = float(r["dp"])
        r["_angle"] = float(r["angle_deg"])
    out = {}
    for g in ensemble.reduce(rows, ("scheme", "_dp", "_placement", "_angle"), (measure,)):
        out.setdefault((g["scheme"], g["_dp"], g["_placement"]), []).append(
            (g["_angle"], g["n"]) + tuple(g[f"{measure}_{s}"] for s in ensemble.STATS))
    return {k: sorted(v) for k, v in out.items()}


def save(plt, fig, path, title):
    """Writes fig to path (its folder made), with title above it if one is given."""
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    try:
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        fig.savefig(path, dpi=110)
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    plt.close(fig)


def fig7(plt, rows, angles, out, title):
    """Fig. 7 of the series rows: P1's R against time per angle; prints nothing."""
    fig, axes = plt.subplots(1, len(angles), figsize=(5.6 * len(angles), 4.4), sharey=False, squeeze=False)
    for ax, angle in zip(axes[0], angles):
        runs = {}
        for r in rows:
            if abs(float(r["angle_deg"]) - angle) > 1e-9:
                continue
            key = (r["scheme"], float(r["dp"]), ensemble.placement(r.get("seed", "")))
            runs.setdefault(key, {}).setdefault(r["case"] + "/" + r["dp"], {})[round(float(r["time_s"]), 6)] = \
                float(r["P1_R"])
        for (scheme, dp, placement), by_run in sorted(runs.items(), key=lambda kv: ("NSH".find(kv[0][0]), -kv[0][1],
                                                                                     kv[0][2])):
            c = COLOUR.get(scheme, "k")
            ls = "--" if dp >= 0.1 - 1e-9 else "-"
            times = sorted(set.intersection(*[set(v) for v in by_run.values()]))
            if not times:
                continue
            vals = [[v[t] for t in times] for v in by_run.values()]
            name = f"{SCHEME_NAME.get(scheme, scheme)}, dp {dp:g} m"
            if placement == "grid" and len(vals) == 1:
                ax.plot(times, vals[0], ls, c=c, lw=1.2, label=name + (", grid" if scheme != "N" else ""))
                continue
            lo = [min(col) for col in zip(*vals)]
            hi = [max(col) for col in zip(*vals)]
            mean = [sum(col) / len(col) for col in zip(*vals)]
            ax.fill_between(times, lo, hi, color=c, alpha=0.18, lw=0)
            # The random means share the dotted line; the dp's marker on it tells them apart.
            n = len(vals)
            ax.plot(times, mean, ":", c=c, lw=1.4, marker=MARKER.get(round(dp, 6), "^"), markevery=10, mfc="none",
                    ms=4, label=f"{name}, {n} random placement{'s' if n > 1 else ''}: mean and range")
        ax.set_title(f"P1 (slope top), {angle:g} deg")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("R (m)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6.5)
    save(plt, fig, out, title)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("csv", nargs="+")
    ap.add_argument("--measures", default="P1w_R,P2w_R")
    ap.add_argument("--coupling", default="skin", help="the rock coupling to draw (rock_stress column)")
    ap.add_argument("--out", default="fig8_bands.png")
    ap.add_argument("--title", default="")
    ap.add_argument("--series", nargs="+", help="tables of tools/study_measures.py --series: also Fig. 7")
    ap.add_argument("--angles", default="25,45", help="Fig. 7's panels (deg)")
    ap.add_argument("--out7", default="fig7_bands.png")
    a = ap.parse_args()
    measures = [m for m in a.measures.split(",") if m]
    if not measures:
        fail("--measures: expected one or more column names")
    try:
        rows = measures_table.read(a.csv, set(measures))
    except ReadError as e:
        fail(str(e))
    rows = [r for r in rows if r.get("rock_stress", "none") in ("none", "", a.coupling)]
    if not rows:
        fail(f"no run of coupling {a.coupling!r} (or without rocks) in {', '.join(a.csv)}")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(measures), figsize=(5.6 * len(measures), 4.4), squeeze=False)
    print("| measure | scheme | angle | dp | placement | n | mean | sd | min | max |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for ax, m in zip(axes[0], measures):
        gs = groups([dict(r) for r in rows], m)
        for (scheme, dp, placement), pts in sorted(gs.items(), key=lambda kv: ("NSH".find(kv[0][0]), -kv[0][1], kv[0][2])):
            c = COLOUR.get(scheme, "k")
            mk = MARKER.get(round(dp, 6), "^")
            ls = "--" if dp >= 0.1 - 1e-9 else "-"
            x = [p[0] for p in pts]
            mean = [p[2] for p in pts]
            for p in pts:
                print(f"| {m} | {scheme} | {p[0]:g} | {dp:g} | {placement} | {p[1]} | {p[2]:.3f} | {p[3]:.3f} | "
                      f"{p[4]:.3f} | {p[5]:.3f} |")
            if placement == "grid":
                ax.plot(x, mean, ls, marker=mk, c=c, ms=5, lw=1.2,
                        label=f"{SCHEME_NAME.get(scheme, scheme)}, dp {dp:g} m" + (", grid" if scheme != "N" else ""))
                continue
            x = [v + 0.3 for v in x]  # beside the grid's point at the same angle
            lo, hi = [p[4] for p in pts], [p[5] for p in pts]
            ax.fill_between(x, lo, hi, color=c, alpha=0.18, lw=0)
            ax.errorbar(x, mean, yerr=[[u - v for u, v in zip(mean, lo)], [v - u for u, v in zip(mean, hi)]],
                        fmt=mk, ls=":", mfc="none", c=c, ms=6, capsize=3, lw=1.0,
                        label=f"{SCHEME_NAME.get(scheme, scheme)}, dp {dp:g} m, random: mean and range")
            for p in pts:
                ax.annotate(f"n={p[1]}", (p[0], p[5]), textcoords="offset points", xytext=(0, 4), fontsize=6,
                            ha="center", color=c)
        ax.set_xlabel("slope angle (deg)")
        ax.set_ylabel(LABEL.get(m, m))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6.5)
    save(plt, fig, a.out, a.title)
    if a.series:
        try:
            angles = [float(v) for v in a.angles.split(",") if v]
            srows = measures_table.read(a.series, {"time_s", "P1_R"})
        except ValueError:
            fail(f"--angles: expected comma-separated numbers, got {a.angles!r}")
        except ReadError as e:
            fail(str(e))
        srows = [r for r in srows if r.get("rock_stress", "none") in ("none", "", a.coupling)]
        fig7(plt, srows, angles, a.out7, a.title)


if __name__ == "__main__":
    main()

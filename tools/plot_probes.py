#!/usr/bin/env python3
"""Plot the probe time series of a Talus run (probes.csv, or a `talus measure` CSV) to PNG.

One panel per probe: columns are named PROBE.VAR (P1.p, P1.vx, top.ux, ...); a column without a
dot (a front probe) is its own panel. Units are SI (s, m, m/s, Pa, kg/m^3).

  tools/plot_probes.py out/dambreak2d/probes.csv -o out/dambreak2d/probes.png
  tools/plot_probes.py probes.csv --probes Pwall,front
"""
import argparse
import sys

from talus_tools import ReadError, probes

UNITS = {"p": "Pa", "rho": "kg/m³", "vx": "m/s", "vy": "m/s", "vz": "m/s", "x": "m", "y": "m",
         "z": "m", "ux": "m", "uy": "m", "uz": "m", "R": "m"}


def group(header):
    groups = {}
    for name in header[1:]:
        probe, _, var = name.partition(".")
        groups.setdefault(probe, []).append((var or "position", name))
    return groups


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv", help="probes.csv of a run, or a CSV from talus measure")
    ap.add_argument("-o", "--out", help="PNG to write (default: next to the CSV, .png)")
    ap.add_argument("--probes", help="comma-separated probe names to plot (default: all)")
    args = ap.parse_args()

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    try:
        data = probes.read(args.csv)
    except ReadError as e:
        sys.exit(f"plot_probes.py: error: {e}")
    groups = group(list(data))
    if args.probes:
        wanted = args.probes.split(",")
        missing = [p for p in wanted if p not in groups]
        if missing:
            sys.exit(f"{args.csv}: no probe named {', '.join(missing)}; have {', '.join(groups)}")
        groups = {p: groups[p] for p in wanted}
    t = data["time"]
    fig, axes = plt.subplots(len(groups), 1, figsize=(8, 2.6 * len(groups)), sharex=True, squeeze=False)
    for ax, (probe, cols) in zip(axes[:, 0], groups.items()):
        for var, name in cols:
            unit = UNITS.get(var, "m")
            ax.plot(t, data[name], label=f"{var} [{unit}]")
        ax.set_title(probe, loc="left", fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    axes[-1, 0].set_xlabel("time [s]")
    fig.tight_layout()
    out = args.out or args.csv.rsplit(".", 1)[0] + ".png"
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()

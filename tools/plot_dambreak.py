#!/usr/bin/env python3
"""Dam-break figure: the surge front of a Talus run against Martin & Moyce (1952), and the
pressure on the downstream wall.

Z = (front + dp/2) / a and T = t sqrt(2 g / a), with a the initial column width: the front probe
gives the centre of the leading particle, whose volume reaches dp/2 further. The figure also
draws the run shifted by the fixed gate-release correction T + 0.175 of Lethe's own Martin & Moyce
comparison (--release, docs/validation.md), and prints the errors with and without it.

  tools/plot_dambreak.py out/dambreak2d           (writes out/dambreak2d/dambreak.png)
"""
import argparse
import os
import sys

import numpy as np

from talus_tools import ReadError, run_summary
from talus_tools import probes as probes_csv
from talus_tools.paths import REFERENCE

DEFAULT_REF = os.path.join(REFERENCE, "martin_moyce_1952_dambreak.csv")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir", help="output directory of `talus run` (probes.csv, run.json)")
    ap.add_argument("--width", type=float, default=1.0, help="initial column width a [m] (default 1)")
    ap.add_argument("--tank", type=float, default=4.0,
                    help="tank length [m]: experimental points beyond it are not shown (default 4)")
    ap.add_argument("--reference", default=DEFAULT_REF, help="Martin & Moyce CSV (T,Z)")
    ap.add_argument("--release", type=float, default=0.175,
                    help="gate-release correction added to the simulated T (default 0.175, Lethe's; 0: none)")
    ap.add_argument("-o", "--out", help="PNG (default OUTDIR/dambreak.png)")
    args = ap.parse_args()

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    csv = os.path.join(args.outdir, "probes.csv")
    try:
        d = probes_csv.read(csv)
        dp = run_summary.read(args.outdir)["case"]["dp"]
    except ReadError as e:
        sys.exit(f"plot_dambreak.py: error: {e}")
    if "front" not in d:
        sys.exit(f"{csv}: no 'front' probe column (the case needs <front name=\"front\" .../>)")
    g, a = 9.81, args.width
    T = d["time"] * np.sqrt(2 * g / a)
    Z = (d["front"] + dp / 2) / a

    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    ax = axes[0]
    ax.plot(T, Z, label=f"Talus, dp = {dp:g} m")
    if args.release > 0:
        ax.plot(T + args.release, Z, "--", label=f"Talus, T + {args.release:g} (gate release)")
    if not os.path.exists(args.reference):
        sys.exit(f"{args.reference}: reference data not found (the repository keeps it in reference/)")
    with open(args.reference) as f:
        rows = [l for l in f if l.strip() and not l.startswith("#") and not l.startswith("T")]
    ref = np.loadtxt(rows, delimiter=",", ndmin=2)
    ref = ref[(ref[:, 0] <= T.max() + 1e-9) & (ref[:, 1] * args.width <= args.tank)]
    ax.plot(ref[:, 0], ref[:, 1], "ko", mfc="none", label="Martin & Moyce 1952")
    for Te, Ze in ref:
        if 1.0 <= Te <= 3.0:
            Zs = np.interp(Te, T, Z)
            line = f"T = {Te:.3f}: Z_exp = {Ze:.3f}, Z_sph = {Zs:.3f}, error {100 * (Zs - Ze) / Ze:+.1f} %"
            if args.release > 0:
                Zr = np.interp(Te - args.release, T, Z)
                line += f"; at T - {args.release:g}: {Zr:.3f}, error {100 * (Zr - Ze) / Ze:+.1f} %"
            print(line)
    ax.set_xlabel("T = t (2g/a)^0.5")
    ax.set_ylabel("Z = z / a")
    ax.set_title("surge front", loc="left")
    ax.grid(alpha=0.3)
    ax.legend()

    ax = axes[1]
    pcols = [c for c in d if c.endswith(".p")]
    for c in pcols:
        ax.plot(d["time"], d[c] / 1e3, label=c)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("pressure [kPa]")
    ax.set_title("point probes", loc="left")
    ax.grid(alpha=0.3)
    if pcols:
        ax.legend()
    fig.tight_layout()
    out = args.out or os.path.join(args.outdir, "dambreak.png")
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()

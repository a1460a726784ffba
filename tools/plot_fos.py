#!/usr/bin/env python3
"""Draw the result of `talus fos --json` to PNG: the slope profile on its rigid base, the critical
slip circle (arc, centre, radii to the entry and exit points) and the slide mass, with the
factor of safety. Optionally a field of a Talus snapshot is scattered underneath, so that the
slip band of an SPH run (eps_p, |disp|) can be compared with the limit-equilibrium circle.

  talus fos tests/verification/griffiths_lane_ex1.xml --json out/gl_fos.json
  tools/plot_fos.py out/gl_fos.json --png out/gl_fos.png
  tools/plot_fos.py out/t2/fos.json --snapshot out/t2/parts/part_0020.h5 --field eps_p --png t2.png
  tools/plot_fos.py out/t2/fos.json --snapshot out/t2/parts/part_0020.h5 --field disp --initial

Snapshot fields (docs/case-format.md, snapshot columns): a scalar column (eps_p, p, rho) is
drawn as it is; a vector column (disp, vel) as its magnitude or one --component (x, y, z); the
stress (n x 6) needs --component xx, yy, zz, xy, yz or zx. --initial draws each particle at its
position at t = 0 (pos - disp, soil only), where the circle was computed. Units are SI.
Errors print one line and exit with status 1. numpy, matplotlib and h5py only.
"""
import argparse
import json
import sys

import numpy as np

STRESS = ["xx", "yy", "zz", "xy", "yz", "zx"]


def fail(msg):
    print(f"plot_fos.py: error: {msg}", file=sys.stderr)
    sys.exit(1)


def read_fos(path):
    try:
        with open(path) as f:
            d = json.load(f)
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    except json.JSONDecodeError as e:
        fail(f"{path}: not valid JSON ({e.msg}, line {e.lineno})")
    if d.get("format") != "talus-fos":
        fail(f"{path}: not a talus fos result (format is {d.get('format')!r}, expected 'talus-fos')")
    for key in ("fos", "circle", "entry", "exit", "profile", "arc", "slide_mass"):
        if key not in d:
            fail(f"{path}: no '{key}' in the result")
    return d


def read_field(path, field, group, component, initial):
    """Returns (x, y, values, label) of one column of a Talus snapshot."""
    import h5py

    try:
        f = h5py.File(path, "r")
    except OSError as e:
        fail(f"{path}: cannot open as HDF5 ({e})")
    with f:
        ga = f.attrs.get("groups", "")
        if isinstance(ga, bytes):
            ga = ga.decode()
        groups = [g for g in str(ga).split(",") if g]
        if not groups:
            groups = [k for k in f.keys() if isinstance(f[k], h5py.Group)]
        if group:
            if group not in f:
                fail(f"{path}: no group '{group}'; it has {', '.join(groups) or 'none'}")
            gname = group
        else:
            have = [g for g in groups if g in f and field in f[g]]
            if not have:
                fail(f"{path}: no group has a field '{field}' (groups: {', '.join(groups) or 'none'})")
            gname = have[0]
        g = f[gname]
        if field not in g:
            fail(f"{path}: group '{gname}' has no field '{field}'; it has {', '.join(sorted(g.keys()))}")
        pos = np.asarray(g["pos"][()], dtype=float)
        v = np.asarray(g[field][()], dtype=float)
        if initial:
            if "disp" not in g:
                fail(f"{path}: --initial needs the 'disp' column (group '{gname}' has none)")
            pos = pos - np.asarray(g["disp"][()], dtype=float)
        time = float(f.attrs["time"]) if "time" in f.attrs else None
    label = field
    if v.ndim == 2 and v.shape[1] == 3:
        if component in (None, "mag"):
            v = np.linalg.norm(v, axis=1)
            label = f"|{field}|"
        elif component in ("x", "y", "z"):
            v = v[:, "xyz".index(component)]
            label = f"{field}_{component}"
        else:
            fail(f"--component {component}: a vector field takes x, y, z or mag")
    elif v.ndim == 2 and v.shape[1] == 6:
        if component not in STRESS:
            fail(f"field '{field}' has 6 components: give --component {', '.join(STRESS)}")
        v = v[:, STRESS.index(component)]
        label = f"{field}_{component}"
    elif v.ndim != 1:
        fail(f"field '{field}' has shape {v.shape}, expected n, n x 3 or n x 6")
    if time is not None:
        label += f" at t = {time:g} s"
    return pos[:, 0], pos[:, 1], v, label


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("json", help="result of talus fos --json")
    ap.add_argument("--png", help="PNG to write (default: the JSON's name with .png)")
    ap.add_argument("--snapshot", help="a Talus snapshot parts/part_NNNN.h5 to draw underneath")
    ap.add_argument("--field", default="eps_p", help="snapshot column to colour by (default eps_p)")
    ap.add_argument("--group", help="snapshot group (default: the first that has the field)")
    ap.add_argument("--component", help="x, y, z or mag for a vector; xx ... zx for the stress")
    ap.add_argument("--initial", action="store_true",
                    help="draw particles at their t = 0 positions (pos - disp)")
    ap.add_argument("--vmin", type=float, help="colour scale minimum (default: the field's 1st percentile)")
    ap.add_argument("--vmax", type=float, help="colour scale maximum (default: its 99th percentile)")
    ap.add_argument("--no-centre", action="store_true", help="do not draw the centre and the radii")
    args = ap.parse_args()

    d = read_fos(args.json)
    snap = None
    if args.snapshot:
        snap = read_field(args.snapshot, args.field, args.group, args.component, args.initial)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    prof = d["profile"]
    px, py = np.asarray(prof["x"], float), np.asarray(prof["y"], float)
    yb = float(prof["y_base"])
    c = d["circle"]
    xc, yc, r = float(c["xc"]), float(c["yc"]), float(c["r"])
    arc = np.asarray(d["arc"], float)
    mass = np.asarray(d["slide_mass"], float)
    entry, exit_ = np.asarray(d["entry"], float), np.asarray(d["exit"], float)
    height = max(float(py.max() - yb), 1e-9)

    fig, ax = plt.subplots(figsize=(10, 5.5))
    # The soil body, its surface and the rigid base.
    body = np.vstack([np.column_stack([px, py]), [[px[-1], yb], [px[0], yb]]])
    ax.add_patch(Polygon(body, closed=True, facecolor="#e8dcc0" if snap is None else "none",
                         edgecolor="none", zorder=0))
    ax.plot(px, py, color="#6b4f1d", lw=1.5, label="ground surface", zorder=3)
    xs = [px.min(), px.max()]
    if snap is not None:
        xs = [min(xs[0], float(snap[0].min())), max(xs[1], float(snap[0].max()))]
    span = xs[1] - xs[0]
    xlo, xhi = xs[0] - 0.05 * span, xs[1] + 0.05 * span

    if snap is not None:
        x, y, v, label = snap
        vmin = args.vmin if args.vmin is not None else float(np.nanpercentile(v, 1))
        vmax = args.vmax if args.vmax is not None else float(np.nanpercentile(v, 99))
        if not vmax > vmin:
            vmax = vmin + 1e-12
        ms = max(0.5, min(20.0, 4e4 / max(len(x), 1)))
        sc = ax.scatter(x, y, c=v, s=ms, cmap="viridis", vmin=vmin, vmax=vmax, lw=0, zorder=2,
                        rasterized=True)
        fig.colorbar(sc, ax=ax, shrink=0.8, pad=0.02, label=label)

    ax.add_patch(Polygon(mass, closed=True, facecolor="tab:red", alpha=0.18 if snap is None else 0.0,
                         edgecolor="none", zorder=2, label="slide mass" if snap is None else None))
    ax.plot(arc[:, 0], arc[:, 1], color="tab:red", lw=2, label="critical slip circle", zorder=4)
    ax.plot(*entry, "o", color="tab:red", ms=5, zorder=5)
    ax.plot(*exit_, "o", color="tab:red", ms=5, zorder=5)
    ylo, yhi = yb - 0.1 * height, float(py.max()) + 0.15 * height
    if not args.no_centre:
        ax.plot([entry[0], xc, exit_[0]], [entry[1], yc, exit_[1]], "--", color="tab:red", lw=0.8,
                zorder=4)
        ax.plot(xc, yc, "+", color="tab:red", ms=10, mew=2, zorder=5)
        yhi = max(yhi, yc + 0.05 * height)
        xlo, xhi = min(xlo, xc - 0.05 * span), max(xhi, xc + 0.05 * span)
    ax.fill_between([xlo, xhi], yb - 0.06 * height, yb, color="0.55", hatch="///", edgecolor="0.3",
                    lw=0, zorder=1)
    ax.plot([xlo, xhi], [yb, yb], color="0.2", lw=1, label="rigid base", zorder=3)
    inp = d.get("inputs", {})
    srf = inp.get("srf", 1)
    title = (f"{d.get('name', '')}: FoS = {d['fos']:.3f} (Bishop simplified"
             + (f", srf {srf:g}" if srf not in (None, 1) else "") + ")")
    ax.set_title(title, loc="left", fontsize=11)
    mats = inp.get("materials", [])
    if len(mats) > 1:
        # Layers: each material's reduced strength (talus fos divides c and tan(phi) by srf).
        info = "".join(f"{m['name']}: c = {m['c'] / srf / 1e3:.4g} kPa, "
                       f"φ = {np.degrees(np.arctan(np.tan(np.radians(m['phi_deg'])) / srf)):.4g}°, "
                       f"γ = {m['gamma'] / 1e3:.4g} kN/m³\n" for m in mats)
    else:
        info = (f"c = {inp.get('c_used', float('nan')) / 1e3:g} kPa, φ = {inp.get('phi_used_deg', float('nan')):.4g}°, "
                f"γ = {inp.get('gamma', float('nan')) / 1e3:.4g} kN/m³\n")
    info += (f"centre ({xc:.2f}, {yc:.2f}) m, r = {r:.2f} m\n"
             f"entry x = {entry[0]:.2f} m, exit x = {exit_[0]:.2f} m")
    ax.text(0.01, 0.97, info, transform=ax.transAxes, va="top", ha="left", fontsize=9,
            bbox=dict(boxstyle="round", facecolor="white", alpha=0.85, edgecolor="0.7"), zorder=6)
    ax.set_xlim(xlo, xhi)
    ax.set_ylim(ylo, yhi)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(alpha=0.25)
    ax.legend(loc="lower left", fontsize=8, framealpha=0.9)
    fig.tight_layout()
    out = args.png or args.json.rsplit(".", 1)[0] + ".png"
    try:
        fig.savefig(out, dpi=130)
    except OSError as e:
        fail(f"{out}: {e.strerror}")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()

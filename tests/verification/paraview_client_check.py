#!/usr/bin/env python3
"""ParaView as a client of Talus' output (CTest `paraview_client`, label product).

Runs the default case, xml_cases/slope45_earth_rock.xml, to 0.5 s (three snapshots), writes
its VTU series (talus vtk), and then, with Debian's ParaView (pvbatch on a virtual display, tools/xvfb.sh):

1. opens parts.xmf and vtk/parts.pvd by absolute path, by a path relative to the folder above
   the run, by ./NAME and by the bare name from the file's own folder, and checks every time:
   the time steps equal the snapshots' times, the point count at the last step equals the
   particles of the case (21,099), and the point arrays hold every field the snapshots have.
   The bare name parts.xmf is opened with the XDMF reader: ParaView 5.11's Xdmf3 readers join
   a bare name to the relative paths inside without a separator (they look for
   "parts.xmfparts/part_0002.h5"), which no content of the file can avoid; docs/case-format.md
   says so;
2. renders the last frame with tools/render_paraview.py, from parts.xmf and from
   vtk/parts.pvd, and checks each PNG by its pixels (colours within RGB distance 0.06 of the
   ones the renderer reports in its --legend):
   - at least 15 % of the pixels are not background;
   - at least 10 % have a colour of the soil's map;
   - at least 1 % have a rock colour and at least 0.5 % the walls' grey;
   - the soil's pixels span at least 16 of the map's 64 colours, and the colour range is the
     soil's own range of speed at that time, read from the snapshot (to 1e-6 of its maximum).
   Measured on the default case at 0.5 s (1200 x 415 pixels): 25.2 % not background, 18.5 %
   soil, 3.0 % rock, 2.1 % wall, 64 of 64 map colours, from either file (docs/validation.md,
   "ParaView as a client").

  tests/verification/paraview_client_check.py build/release/talus [--out DIR]

Needs pvbatch and Xvfb (tools/setup.sh --tests installs paraview and xvfb); it fails if they
are missing. The frames stay in DIR (default: a temporary folder, printed).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

import h5py
import matplotlib.image
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CASE = "slope45_earth_rock"
XVFB = [os.path.join(ROOT, "tools", "xvfb.sh")]
TOL = 0.06
MIN_FOREGROUND, MIN_SOIL, MIN_ROCK, MIN_WALL, MIN_MAP_COLOURS = 0.15, 0.10, 0.01, 0.005, 16


def run(cmd, **kw):
    print("+", " ".join(cmd), flush=True)
    return subprocess.run(cmd, check=True, text=True, **kw)


def expected(outdir):
    """Times, particle count and field names of the snapshots, read with h5py."""
    parts = sorted(f for f in os.listdir(os.path.join(outdir, "parts")) if f.startswith("part_"))
    times, fields = [], set()
    for name in parts:
        with h5py.File(os.path.join(outdir, "parts", name)) as f:
            times.append(float(f.attrs["time"]))
            n = 0
            for g in f.attrs["groups"].decode().split(","):
                n += int(f[g].attrs["count"])
                fields |= set(f[g].attrs["fields"].decode().split(","))
    with h5py.File(os.path.join(outdir, "parts", "solid.h5")) as f:
        n += int(f["solid"].attrs["count"])
        fields |= set(f["solid"].attrs["fields"].decode().split(","))
    with h5py.File(os.path.join(outdir, "case.h5")) as f:
        n_case = int(f.attrs["num_particles"])
    return times, n, n_case, fields


def soil_speed_range(outdir, t):
    """[min, max] of the soil's speed in the snapshot at time t, read with h5py."""
    for name in sorted(os.listdir(os.path.join(outdir, "parts"))):
        if name.startswith("part_"):
            with h5py.File(os.path.join(outdir, "parts", name)) as f:
                if abs(float(f.attrs["time"]) - t) < 1e-9:
                    speed = np.linalg.norm(f["soil/vel"][:], axis=1)
                    return float(speed.min()), float(speed.max())
    raise RuntimeError(f"no snapshot at t = {t}")


def check_opens(outdir, failures):
    run_dir, parent = outdir, os.path.dirname(outdir)
    vtk = os.path.join(outdir, "vtk")
    jobs = [
        {"cwd": parent, "path": os.path.join(outdir, "parts.xmf"), "reader": "auto"},
        {"cwd": parent, "path": os.path.join(outdir, "parts.xmf"), "reader": "XDMFReader"},
        {"cwd": parent, "path": os.path.join(CASE, "parts.xmf"), "reader": "auto"},
        {"cwd": parent, "path": os.path.join(CASE, "parts.xmf"), "reader": "Xdmf3ReaderT"},
        {"cwd": run_dir, "path": "./parts.xmf", "reader": "auto"},
        {"cwd": run_dir, "path": "parts.xmf", "reader": "XDMFReader"},
        {"cwd": parent, "path": os.path.join(vtk, "parts.pvd"), "reader": "auto"},
        {"cwd": parent, "path": os.path.join(CASE, "vtk", "parts.pvd"), "reader": "auto"},
        {"cwd": vtk, "path": "parts.pvd", "reader": "auto"},
    ]
    proc = subprocess.run(XVFB + ["pvbatch", os.path.join(ROOT, "tests", "verification", "paraview_open.py"),
                                  json.dumps(jobs)], text=True, capture_output=True)
    seen = [json.loads(line[5:]) for line in proc.stdout.splitlines() if line.startswith("OPEN ")]
    times, n, n_case, fields = expected(outdir)
    if n != n_case:
        failures.append(f"snapshots hold {n} particles, the case {n_case}")
    print(f"expected: {len(times)} time steps {times}, {n} points, fields {sorted(fields)}")
    for job in jobs:
        got = next((s for s in seen if s["cwd"] == job["cwd"] and s["path"] == job["path"]
                    and s["reader"] == job["reader"]), None)
        how = f"{job['path']} from {job['cwd']} ({job['reader']})"
        if got is None:
            failures.append(f"{how}: pvbatch ended before it (exit {proc.returncode}): "
                            f"{proc.stderr.strip().splitlines()[-1:] if proc.stderr.strip() else ''}")
            continue
        if "error" in got:
            failures.append(f"{how}: {got['error']}")
            continue
        problems = []
        if len(got["times"]) != len(times) or any(abs(a - b) > 1e-12 for a, b in zip(got["times"], times)):
            problems.append(f"time steps {got['times']}")
        if got["points"] != n:
            problems.append(f"{got['points']} points")
        missing = fields - set(got["arrays"])
        if missing:
            problems.append(f"arrays missing: {sorted(missing)}")
        print(f"{'FAIL' if problems else 'ok  '} {how}: {got['reader_used']}, {len(got['times'])} steps, "
              f"{got['points']} points, {len(got['arrays'])} arrays" + (f": {'; '.join(problems)}" if problems else ""))
        if problems:
            failures.append(f"{how}: {'; '.join(problems)}")


def near(img, colours):
    """Mask of the pixels within TOL of any of the colours, and the index of the nearest."""
    best = np.full(img.shape[:2], np.inf)
    which = np.zeros(img.shape[:2], int)
    for k, c in enumerate(colours):
        d = np.linalg.norm(img - np.asarray(c, float), axis=2)
        closer = d < best
        best[closer], which[closer] = d[closer], k
    return best <= TOL, which


def check_frame(png, legend, failures, label):
    img = matplotlib.image.imread(png)[:, :, :3].astype(float)
    total = img.shape[0] * img.shape[1]
    bg, _ = near(img, [legend["background"]])
    soil, which = near(img, legend["map_colours"])
    rock, _ = near(img, legend["rock_palette"]) if legend["rock_palette"] else (np.zeros_like(bg), None)
    wall, _ = near(img, [legend["wall_colour"]]) if legend["wall_colour"] else (np.zeros_like(bg), None)
    fg = 1 - bg.sum() / total
    shares = {"foreground": fg, "soil": soil.sum() / total, "rock": rock.sum() / total, "wall": wall.sum() / total}
    n_map = len(np.unique(which[soil]))
    print(f"{label}: {png}: {img.shape[1]}x{img.shape[0]} px; not background {100 * fg:.1f} %, soil "
          f"{100 * shares['soil']:.1f} %, rock {100 * shares['rock']:.2f} %, wall {100 * shares['wall']:.2f} %, "
          f"{n_map} of {len(legend['map_colours'])} map colours; {legend['field']} range {legend['range']}")
    for key, least in (("foreground", MIN_FOREGROUND), ("soil", MIN_SOIL), ("rock", MIN_ROCK), ("wall", MIN_WALL)):
        if shares[key] < least:
            failures.append(f"{label}: {key} pixels {100 * shares[key]:.2f} % < {100 * least:g} %")
    if n_map < MIN_MAP_COLOURS:
        failures.append(f"{label}: the soil shows {n_map} map colours (< {MIN_MAP_COLOURS}): colour range off")
    # The classes must not overlap, or a pixel check could pass on the wrong colour.
    for a, b in (("soil", soil), ("rock", rock), ("wall", wall)):
        if (b & bg).any():
            failures.append(f"{label}: {a} colours overlap the background")
    if (soil & rock).any() or (soil & wall).any():
        failures.append(f"{label}: soil colours overlap the rock or wall colours")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("talus")
    ap.add_argument("--out", help="folder for the run and the frames (default: a temporary one)")
    args = ap.parse_args()
    for tool in ("pvbatch", "Xvfb"):
        if not shutil.which(tool):
            sys.exit(f"paraview_client_check: {tool} not found (tools/setup.sh --tests installs paraview and xvfb)")
    work = os.path.abspath(args.out or tempfile.mkdtemp(prefix="talus_paraview_"))
    os.makedirs(work, exist_ok=True)
    outdir = os.path.join(work, CASE)
    talus = os.path.abspath(args.talus)
    run([talus, "gencase", os.path.join(ROOT, "xml_cases", CASE + ".xml"), outdir, "--force"],
        stdout=subprocess.DEVNULL)
    run([talus, "run", outdir, "--tmax", "0.5", "--quiet"], stdout=subprocess.DEVNULL)
    run([talus, "vtk", outdir], stdout=subprocess.DEVNULL)

    failures = []
    check_opens(outdir, failures)
    render = os.path.join(ROOT, "tools", "render_paraview.py")
    for label, cwd, src in (("xmf", outdir, "parts.xmf"), ("pvd", os.path.join(outdir, "vtk"), "parts.pvd")):
        png = os.path.join(work, f"frame_{label}_%.2f.png")
        leg = os.path.join(work, f"frame_{label}.json")
        proc = subprocess.run(XVFB + ["pvbatch", render, src, png, "last", "vel", "--legend", leg],
                              cwd=cwd, text=True, capture_output=True)
        print(proc.stdout.strip())
        if proc.returncode != 0 or not os.path.exists(leg):
            failures.append(f"render from {src}: exit {proc.returncode}: {proc.stderr.strip()[-500:]}")
            continue
        for frame in json.load(open(leg)):
            check_frame(frame["file"], frame, failures, label)
            lo, hi = soil_speed_range(outdir, frame["time"])
            got = frame["range"]
            if abs(got[0] - lo) > 1e-6 * hi or abs(got[1] - hi) > 1e-6 * hi:
                failures.append(f"{label}: colour range {got}, the soil's speed at t = {frame['time']} "
                                f"spans [{lo}, {hi}]")

    if failures:
        print("FAILED:\n  " + "\n  ".join(failures))
        sys.exit(1)
    print(f"paraview client check passed; frames in {work}")


if __name__ == "__main__":
    main()

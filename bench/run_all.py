#!/usr/bin/env python3
"""The benchmark suite in one command (docs/performance.md): the 2D dam break (fluid), T-Case
1 (soil) and the 45 deg slope with huge rocks (soil + rigid bodies + DEM), each with 1 and 2
threads, alternated, --repeat times. One Markdown table, printed and written to
OUT/bench_table.md:

  case, threads, particles, steps, wall time (median), particle-steps/s, ns per particle-step,
  bytes per particle (the particle columns, and the peak resident memory of the process), and
  the share of the run in each phase (neighbour search, wall extrapolation, interactions,
  integration, output) and in the rigid bodies (their loads, stepping and DEM sub-steps),
  all from run.json.

  bench/run_all.py [--out out/bench] [--repeat 3] [--full] [--talus build/release/talus]
                   [--old OLD_TALUS] [--threads 1,2]

--old OLD_TALUS alternates every run with the same run of another binary (a build of an earlier
commit) and adds a table of the ratio of their median wall times, new / old, per case and
thread count: the speed check of a change. A binary built before the fluid took part in
integrator="dkd" cannot run the dam break as it ships (dkd at CFL 0.8); bench/integrator_speed.py
--cases dambreak compares across that change. --threads picks the thread counts (default 1,2).

Default lengths (about 6 minutes per repeat on 2 cores): the dam break (dp 0.01 m) to 0.05 s,
T-Case 1 at E = 0.84 MPa and dp 2 mm to 0.3 s, the slope (dp 0.1 m) to 0.5 s. --full runs
the full lengths: T-Case 1 to 1 s (its 60 s target, docs/performance.md), the slope to 5 s,
the dam break to 0.2 s. Compare ratios within one run: the machine is shared and noisy.
"""
import argparse
import os
import statistics
import subprocess
import sys

from talus_tools import run_summary

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def case_files(full):
    """(label, case file, simulated time) of the three benchmark cases."""
    xc = os.path.join(ROOT, "xml_cases")
    return [("dam break (fluid)", os.path.join(xc, "dambreak2d.xml"), 0.2 if full else 0.05),
            # T-Case 1's constant-friction twin: the soil solver's speed, as measured before the
            # mu(I) friction (+5 %, docs/performance.md) became the case's.
            ("T-Case 1, E 0.84 MPa, dp 2 mm (soil)",
             os.path.join(xc, "tcase1_granular_collapse_E084_constphi.xml"),
             1.0 if full else 0.3),
            ("45 deg slope, huge rocks, dp 0.1 (soil + rigid + DEM)", os.path.join(xc, "slope45_earth_rock.xml"),
             5.0 if full else 0.5)]


def run_figures(out):
    s = run_summary.read(out)
    col_b, rss_b = run_summary.bytes_per_particle(s)
    rigid = sum(share for name, share in run_summary.module_shares(s).items() if name.startswith("rigid/"))
    return {"particles": s["particles"]["total"], "steps": s["steps"], "wall": s["wall_s"],
            "ps": s["particle_steps_per_s"], "ns": s["ns_per_particle_step"], "col_b": col_b, "rss_b": rss_b,
            "phases": list(run_summary.phase_shares(s).values()), "rigid": rigid}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "bench"))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--full", action="store_true")
    ap.add_argument("--talus", default=os.path.join(ROOT, "build", "release", "talus"))
    ap.add_argument("--old", help="a second talus binary, alternated with --talus run by run")
    ap.add_argument("--threads", default="1,2", help="thread counts, comma-separated (default 1,2)")
    args = ap.parse_args()
    thread_counts = [int(t) for t in args.threads.split(",")]
    os.makedirs(args.out, exist_ok=True)
    binaries = [("new", args.talus)] + ([("old", args.old)] if args.old else [])
    runs = {}
    old_runs = {}
    cases = case_files(args.full)
    for name, exe in binaries:
        for k, (_, xml, _) in enumerate(cases):
            d = os.path.join(args.out, f"{name}_case{k}")
            subprocess.run([exe, "gencase", xml, d, "--force"], check=True, stdout=subprocess.DEVNULL)
    for rep in range(args.repeat):
        for k, (label, _, tmax) in enumerate(cases):
            for threads in thread_counts:
                # Alternate which binary goes first, so that neither always runs in the other's wake.
                order = binaries if rep % 2 == 0 else binaries[::-1]
                for name, exe in order:
                    d = os.path.join(args.out, f"{name}_case{k}")
                    rc = subprocess.run([exe, "run", d, "--quiet", "--threads", str(threads), "--tmax", str(tmax)],
                                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
                    if rc != 0:
                        sys.exit(f"run_all: {label}, {threads} threads, {exe}: talus run exit {rc} ({d}/run.log)")
                    r = run_figures(d)
                    (runs if name == "new" else old_runs).setdefault((k, threads), []).append(r)
                    print(f"run_all: repeat {rep + 1}: {label}, {threads} thread(s), {name}: {r['wall']:.2f} s, "
                          f"{r['ns']:.0f} ns per particle-step", flush=True)
    rows = ["| case | sim. time (s) | threads | particles | steps | wall (s), median | M particle-steps/s | "
            "ns / particle-step | B/particle columns | B/particle peak RSS | neighbours | wall extrapolation | "
            "interactions | integration | output | of which rigid bodies + DEM | speed-up 1 -> 2 |",
            "|" + "---|" * 17]
    for k, (label, _, tmax) in enumerate(cases):
        walls = {}
        for threads in thread_counts:
            rs = runs[(k, threads)]
            med = sorted(rs, key=lambda r: r["wall"])[len(rs) // 2]
            walls[threads] = statistics.median(r["wall"] for r in rs)
            ph = med["phases"] or [float("nan")] * 5
            speed = f"{walls[1] / walls[2]:.2f}x" if threads == 2 and 1 in walls else ""
            rows.append(f"| {label} | {tmax:g} | {threads} | {med['particles']:,} | {med['steps']:,} | "
                        f"{walls[threads]:.2f} | {med['ps'] / 1e6:.2f} | {med['ns']:.0f} | {med['col_b']} | "
                        f"{med['rss_b']} | " + " | ".join(f"{v:.1f} %" for v in ph) +
                        f" | {med['rigid']:.1f} % | {speed} |")
    if args.old:
        rows += ["", f"new ({args.talus}) against old ({args.old}), alternated, medians of {args.repeat}:", "",
                 "| case | threads | new wall (s) | old wall (s) | new / old |", "|---|---|---|---|---|"]
        for k, (label, _, _) in enumerate(cases):
            for threads in thread_counts:
                wn = statistics.median(r["wall"] for r in runs[(k, threads)])
                wo = statistics.median(r["wall"] for r in old_runs[(k, threads)])
                rows.append(f"| {label} | {threads} | {wn:.2f} | {wo:.2f} | {wn / wo:.3f} |")
    table = "\n".join(rows)
    print("\n" + table)
    with open(os.path.join(args.out, "bench_table.md"), "w") as f:
        f.write(table + "\n")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Dam-break benchmark (xml_cases/dambreak2d.xml, dp = 0.01 m, 23,018 particles with walls).

Runs the first 0.05 s and 0.2 s of simulated time with 1 and 2 threads, each --repeat times, and
prints the median wall time, steps, particle-steps per second, ns per particle-step, particle
storage and peak memory per particle, and the share of each phase, as a Markdown table.
Peer figure (DualSPHysics 5.4 CPU, measured on this machine kind): first 0.05 s, 1,571 steps:
37.9 s with 1 thread, 20.6 s with 2 threads.

  bench/dambreak.py [--repeat 3] [--talus build/release/talus] [--dp 0.01]
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile

from talus_tools import run_summary

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run_figures(out):
    s = run_summary.read(out)
    storage, rss = run_summary.bytes_per_particle(s)
    return {"wall": s["wall_s"], "steps": s["steps"], "pss": s["particle_steps_per_s"],
            "ns": s["ns_per_particle_step"], "storage": storage, "rss": rss,
            "particles": s["particles"]["total"], "phases": run_summary.phase_shares(s)}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--talus", default=os.path.join(ROOT, "build", "release", "talus"))
    ap.add_argument("--dp", default="0.01")
    ap.add_argument("--times", default="0.05,0.2")
    ap.add_argument("--threads", default="1,2")
    args = ap.parse_args()

    xml = open(os.path.join(ROOT, "xml_cases", "dambreak2d.xml")).read()
    xml = xml.replace('dp="0.01"', f'dp="{args.dp}"')
    work = tempfile.mkdtemp(prefix="talus_bench_")
    case = os.path.join(work, "dambreak2d.xml")
    open(case, "w").write(xml)
    out = os.path.join(work, "out")
    subprocess.run([args.talus, "gencase", case, out], check=True, stdout=subprocess.DEVNULL)

    rows = []
    for tmax in args.times.split(","):
        for th in args.threads.split(","):
            runs = []
            for _ in range(args.repeat):
                subprocess.run([args.talus, "run", out, "--threads", th, "--tmax", tmax, "--quiet"],
                               check=True, stderr=subprocess.DEVNULL)
                runs.append(run_figures(out))
            med = {k: statistics.median(r[k] for r in runs) for k in ("wall", "steps", "pss", "ns", "storage", "rss", "particles")}
            ph = {k: statistics.median(r["phases"].get(k, 0) for r in runs) for k in runs[0]["phases"]}
            rows.append((tmax, th, med, ph, [r["wall"] for r in runs]))
            print(f"  tmax {tmax} s, {th} thread(s): walls {', '.join(f'{w:.2f}' for w in rows[-1][4])} s", file=sys.stderr)

    print(f"Dam break dp = {args.dp} m, {int(rows[0][2]['particles'])} particles, median of {args.repeat}\n")
    print("| sim. time | threads | wall [s] | steps | particle-steps/s | ns/particle-step | storage B/particle | peak RSS B/particle | neighbours | rates | integrate | output |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for tmax, th, m, ph, _ in rows:
        print(f"| {tmax} s | {th} | {m['wall']:.2f} | {int(m['steps'])} | {m['pss'] / 1e6:.2f} M | {m['ns']:.0f} | "
              f"{int(m['storage'])} | {int(m['rss'])} | {ph.get('neighbours', 0):.1f} % | "
              f"{ph.get('rates', 0) + ph.get('prepare', 0):.1f} % | {ph.get('integrate', 0):.1f} % | {ph.get('output', 0):.1f} % |")
    by = {(t, th): m for t, th, m, _, _ in rows}
    for tmax in args.times.split(","):
        ths = args.threads.split(",")
        if len(ths) == 2:
            m1, m2 = by[(tmax, ths[0])], by[(tmax, ths[1])]
            print(f"\n{tmax} s: speed-up {ths[0]} -> {ths[1]} threads = {m1['wall'] / m2['wall']:.2f}x")
    if "0.05" in args.times.split(",") and args.dp == "0.01":
        w2 = by.get(("0.05", "2"))
        if w2:
            print(f"first 0.05 s with 2 threads: {w2['wall']:.2f} s vs DualSPHysics 20.6 s "
                  f"({20.6 / w2['wall']:.1f}x faster; target <= 10 s)")


if __name__ == "__main__":
    main()

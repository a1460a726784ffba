#!/usr/bin/env python3
"""What a shared machine does to a run: each case on 2 threads, quiet and beside one busy
process (the load generator is `yes > /dev/null`, one core at 100 %), with OpenMP's waiting
threads spinning as libgomp does when nothing is set (GOMP_SPINCOUNT=300000, its default) and
sleeping (OMP_WAIT_POLICY=passive, what `talus` sets where the user sets neither variable,
src/app/wait_policy.hpp); and on 1 thread beside the same load, for reference.
Prints one Markdown table of medians with the loaded time as a multiple of the quiet one
(the target: at most 2.5x with one competing process) and writes it to OUT/shared_load.md.

  bench/shared_load.py [--talus build/release/talus] [--repeat 3] [--out out/shared_load]

Cases: T-Case 1 (xml_cases/tcase1_granular_collapse_E084.xml) at dp 4 mm to 0.2 s, the rock
drop (xml_cases/rock_drop.xml) at dp 0.04 m to 0.3 s, and the rock fall with DEM contacts
(xml_cases/rockfall_dem.xml) at dp 0.04 m to 0.3 s, whose DEM sub-steps have a parallel
region each. Wall times come from run.json.
"""
import argparse
import os
import statistics
import subprocess
import sys

from talus_tools import run_summary

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASES = [  # label, case file, substitutions, simulated time (s)
    ("T-Case 1, dp 4 mm", "tcase1_granular_collapse_E084.xml", {'dp="0.002"': 'dp="0.004"'}, 0.2),
    ("rock drop, dp 0.04 m", "rock_drop.xml", {'dp="0.02"': 'dp="0.04"'}, 0.3),
    ("rock fall with DEM, dp 0.04 m", "rockfall_dem.xml", {'dp="0.02"': 'dp="0.04"'}, 0.3),
]
# label, threads, waiting threads (spin or passive), with the load generator
MODES = [("quiet, spin", 2, "spin", False), ("loaded, spin", 2, "spin", True),
         ("quiet, passive", 2, "passive", False), ("loaded, passive", 2, "passive", True),
         ("loaded, 1 thread", 1, "passive", True)]
WAIT_ENV = {"spin": {"GOMP_SPINCOUNT": "300000"}, "passive": {"OMP_WAIT_POLICY": "passive"}}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--talus", default=os.path.join(ROOT, "build", "release", "talus"))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "shared_load"))
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    dirs = []
    for k, (label, name, subs, _) in enumerate(CASES):
        xml = open(os.path.join(ROOT, "xml_cases", name)).read()
        for a, b in subs.items():
            if a not in xml:
                sys.exit(f"shared_load: {name} no longer holds {a}")
            xml = xml.replace(a, b)
        case = os.path.join(args.out, f"case{k}.xml")
        open(case, "w").write(xml)
        d = os.path.join(args.out, f"case{k}")
        subprocess.run([args.talus, "gencase", case, d, "--force"], check=True, stdout=subprocess.DEVNULL)
        dirs.append(d)
    walls = {}
    for rep in range(args.repeat):
        for k, (label, _, _, tmax) in enumerate(CASES):
            for m, (mlabel, threads, policy, loaded) in enumerate(MODES):
                env = {k: v for k, v in os.environ.items() if k not in ("OMP_WAIT_POLICY", "GOMP_SPINCOUNT")}
                env.update(WAIT_ENV[policy])
                load = subprocess.Popen(["yes"], stdout=subprocess.DEVNULL) if loaded else None
                try:
                    rc = subprocess.run([args.talus, "run", dirs[k], "--quiet", "--threads", str(threads),
                                         "--tmax", str(tmax)], env=env, stdout=subprocess.DEVNULL,
                                        stderr=subprocess.DEVNULL).returncode
                finally:
                    if load:
                        load.kill()
                        load.wait()
                if rc != 0:
                    sys.exit(f"shared_load: {label}, {mlabel}: talus run exit {rc}")
                w = run_summary.read(dirs[k])["wall_s"]
                walls.setdefault((k, m), []).append(w)
                print(f"shared_load: repeat {rep + 1}: {label}, {mlabel}: {w:.2f} s", flush=True)
    rows = ["| case | mode | threads | wall (s), median | single runs (s) | against quiet, same policy |",
            "|---|---|---|---|---|---|"]
    for k, (label, _, _, tmax) in enumerate(CASES):
        for m, (mlabel, threads, policy, loaded) in enumerate(MODES):
            w = statistics.median(walls[k, m])
            quiet = statistics.median(walls[k, MODES.index(next(x for x in MODES if x[2] == policy and not x[3]))])
            rows.append(f"| {label}, {tmax:g} s | {mlabel} | {threads} | {w:.2f} | "
                        + " / ".join(f"{x:.2f}" for x in walls[k, m]) + f" | {w / quiet:.2f}x |")
    table = "\n".join(rows)
    print(table)
    open(os.path.join(args.out, "shared_load.md"), "w").write(table + "\n")


if __name__ == "__main__":
    main()

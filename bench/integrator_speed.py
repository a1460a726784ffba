#!/usr/bin/env python3
"""The time integrators' speed, old binary against new, alternated run by run, on the cases that
docs/performance.md measures: the 45 deg slope with 188 rocks (xml_cases/slope45_earth_rock.xml,
dp 0.1 m) to 0.5 s and T-Case 1 (xml_cases/tcase1_granular_collapse_E084.xml, E 0.84 MPa,
dp 2 mm) to 0.2 s ("Fast soil"), and the dam break (xml_cases/dambreak2d.xml, dp 0.01 m) to
0.05 s ("Dam break"), on 2 threads. Each repeat runs every variant once, in turn: the old
binary with the cases as they were, and the new binary with each integrator asked for (the
case's execution attribute replaced). Prints one Markdown table of medians, with the speed-up
of each variant against the old binary, and writes it to OUT/integrator_speed.md.

  bench/integrator_speed.py --old OLD_TALUS [--new build/release/talus] [--repeat 3]
                            [--cases slope,tcase1] [--integrators symplectic,dkd,dkd@0.4]
                            [--threads 2] [--out out/integrator_speed]

--cases picks among slope, tcase1 and dambreak (default slope,tcase1). A variant
INTEGRATOR@CFL also sets <constants cfl> (dkd@0.4: "dkd" at CFL 0.4); without @ the case keeps
its own CFL. The old binary runs each case as it was before the work it is compared with
(CASES: the slope symplectic at CFL 0.2, the dam break symplectic at CFL 0.4).

OLD_TALUS: a binary built from the commit to compare with (git worktree add, then
cmake --preset release there). Every run gets OMP_WAIT_POLICY=passive, so that both binaries
wait alike (talus sets it itself where nothing is set, src/app/wait_policy.hpp; an older
binary does not). Wall times come from run.json. The machine is shared and
noisy: compare the ratios of one invocation, not figures across invocations.
"""
import argparse
import os
import statistics
import subprocess
import sys

from talus_tools import run_summary

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# name: label, case file in xml_cases/, simulated time (s), and the variant the old binary
# runs: the case as it was before the integrator work (the slope ran symplectic at CFL 0.2
# then, the dam break symplectic at CFL 0.4; an old binary knows no "dkd" for them).
CASES = {
    "slope": ("45 deg slope, 188 rocks, dp 0.1 m", "slope45_earth_rock.xml", 0.5, "symplectic@0.2"),
    "tcase1": ("T-Case 1, E 0.84 MPa, dp 2 mm", "tcase1_granular_collapse_E084.xml", 0.2, "symplectic"),
    "dambreak": ("dam break, dp 0.01 m", "dambreak2d.xml", 0.05, "symplectic@0.4"),
}


def with_attribute(xml, element, name, value):
    """The case text with attribute `name` of the first <element> set to `value` (added where
    the element leaves it out)."""
    start = xml.index("<" + element)
    end = xml.index(">", start)
    tag = xml[start:end]
    key = f'{name}="'
    if key in tag:
        i = tag.index(key)
        j = tag.index('"', i + len(key))
        tag = tag[:i] + f'{name}="{value}"' + tag[j + 1:]
    else:
        tag = tag.rstrip("/").rstrip() + f' {name}="{value}"' + ("/" if tag.endswith("/") else "")
    return xml[:start] + tag + xml[end:]


def variant_case(xml, variant):
    """The case text for a variant "INTEGRATOR" or "INTEGRATOR@CFL" (None: as it is)."""
    if variant is None:
        return xml
    integrator, _, cfl = variant.partition("@")
    xml = with_attribute(xml, "execution", "integrator", integrator)
    return with_attribute(xml, "constants", "cfl", cfl) if cfl else xml


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--old", required=True, help="the binary to compare with")
    ap.add_argument("--new", default=os.path.join(ROOT, "build", "release", "talus"))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--cases", default="slope,tcase1", help="comma-separated names of CASES")
    ap.add_argument("--integrators", default="symplectic,dkd")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "integrator_speed"))
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    unknown = [c for c in args.cases.split(",") if c not in CASES]
    if unknown:
        sys.exit(f"integrator_speed: unknown case {unknown[0]!r} (known: {', '.join(CASES)})")
    cases = [CASES[c] for c in args.cases.split(",")]
    variants = [("old", args.old, None)] + [(f"new, {ig}", args.new, ig) for ig in args.integrators.split(",")]
    dirs = {}
    for c, (label, name, _, before) in enumerate(cases):
        xml = open(os.path.join(ROOT, "xml_cases", name)).read()
        for v, (vlabel, exe, ig) in enumerate(variants):
            case = os.path.join(args.out, f"case{c}_v{v}.xml")
            open(case, "w").write(variant_case(xml, before if v == 0 else ig))
            d = os.path.join(args.out, f"case{c}_v{v}")
            subprocess.run([exe, "gencase", case, d, "--force"], check=True, stdout=subprocess.DEVNULL)
            dirs[c, v] = d
    env = {k: v for k, v in os.environ.items() if k != "GOMP_SPINCOUNT"}
    env["OMP_WAIT_POLICY"] = "passive"
    walls = {}
    steps = {}
    for rep in range(args.repeat):
        for c, (label, _, tmax, _) in enumerate(cases):
            for v, (vlabel, exe, _) in enumerate(variants):
                d = dirs[c, v]
                rc = subprocess.run([exe, "run", d, "--quiet", "--threads", str(args.threads), "--tmax", str(tmax)],
                                    env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
                if rc != 0:
                    sys.exit(f"integrator_speed: {label}, {vlabel}: talus run exit {rc} ({d}/run.log)")
                s = run_summary.read(d)
                walls.setdefault((c, v), []).append(s["wall_s"])
                steps[c, v] = (s["steps"], s["particles"]["total"])
                print(f"integrator_speed: repeat {rep + 1}: {label}, {vlabel}: {s['wall_s']:.2f} s", flush=True)
    rows = ["| case | variant | particles | steps | wall (s), median | single runs (s) | "
            "ns / particle-step | speed-up against old |", "|---|---|---|---|---|---|---|---|"]
    for c, (label, _, tmax, _) in enumerate(cases):
        base = statistics.median(walls[c, 0])
        for v, (vlabel, _, _) in enumerate(variants):
            w = statistics.median(walls[c, v])
            n_steps, n_part = steps[c, v]
            rows.append(f"| {label}, {tmax:g} s | {vlabel} | {n_part:,} | {n_steps:,} | {w:.2f} | "
                        + " / ".join(f"{x:.2f}" for x in walls[c, v])
                        + f" | {1e9 * w / (n_steps * n_part):.0f} | {base / w:.2f}x |")
    table = "\n".join(rows)
    print(table)
    open(os.path.join(args.out, "integrator_speed.md"), "w").write(table + "\n")


if __name__ == "__main__":
    main()

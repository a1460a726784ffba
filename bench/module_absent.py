#!/usr/bin/env python3
""""Model only what a scene needs" (issue "Fast", item 3): a fluid-only case must run as fast
with the soil module built in as in a build without it.

Builds build/fluidonly (TALUS_MODULES=fluid) or brings it up to date, then runs the dam break
(xml_cases/dambreak2d.xml, dp = 0.01 m, first 0.05 s, 2 threads) alternately with the
default build (fluid + soil) and the fluid-only build, --repeat times each, and prints the
median wall time of each and their ratio. Alternating runs share the machine's noise.

  bench/module_absent.py [--repeat 5] [--tmax 0.05] [--threads 2]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def build_fluid_only():
    d = os.path.join(ROOT, "build", "fluidonly")
    if not os.path.exists(os.path.join(d, "CMakeCache.txt")):
        subprocess.run(["cmake", "-S", ROOT, "-B", d, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                        "-DTALUS_MODULES=fluid", "-DTALUS_BUILD_TESTS=OFF"], check=True, stdout=subprocess.DEVNULL)
    # Always brought up to date with the sources (incremental), so both builds run the same code.
    subprocess.run(["cmake", "--build", d, "--target", "talus"], check=True, stdout=subprocess.DEVNULL)
    return os.path.join(d, "talus")


def wall(talus, case, out, tmax, threads):
    subprocess.run([talus, "gencase", case, out, "--force"], check=True, stdout=subprocess.DEVNULL)
    subprocess.run([talus, "run", out, "--quiet", "--tmax", str(tmax), "--threads", str(threads)],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    m = re.search(r"wall time = ([0-9.eE+-]+) s", open(os.path.join(out, "run.log")).read())
    return float(m.group(1))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--tmax", type=float, default=0.05)
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    full = os.path.join(ROOT, "build", "release", "talus")
    fluid = build_fluid_only()
    mods = {}
    for name, exe in (("fluid+soil", full), ("fluid only", fluid)):
        text = subprocess.run([exe, "modules"], capture_output=True, text=True).stdout
        mods[name] = text.splitlines()[0].replace("modules:", "").split()
    case = os.path.join(ROOT, "xml_cases", "dambreak2d.xml")
    out = tempfile.mkdtemp(prefix="talus_modabs_")
    t = {"fluid+soil": [], "fluid only": []}
    for k in range(args.repeat):
        for name, exe in (("fluid+soil", full), ("fluid only", fluid)):
            t[name].append(wall(exe, case, out, args.tmax, args.threads))
            print("run %d %-10s %.2f s" % (k + 1, name, t[name][-1]), flush=True)
    a, b = statistics.median(t["fluid+soil"]), statistics.median(t["fluid only"])
    print("| build | modules | median wall (s), dam break first %g s, %d threads | runs |" % (args.tmax, args.threads))
    print("|---|---|---|---|")
    print("| default | %s | %.2f | %s |" % (" ".join(mods["fluid+soil"]), a, ", ".join("%.2f" % x for x in t["fluid+soil"])))
    print("| fluid only | %s | %.2f | %s |" % (" ".join(mods["fluid only"]), b, ", ".join("%.2f" % x for x in t["fluid only"])))
    print("ratio default / fluid-only: %.3f" % (a / b))


if __name__ == "__main__":
    main()

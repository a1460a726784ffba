#!/usr/bin/env python3
"""A case pays only for the modules it uses (docs/performance.md): it must run as fast with the
modules it does not use built in as in a build without them.

Two comparisons, each against a build that lacks the unused modules (built or brought up to
date here, incrementally, so both run the same code):
  - the dam break (xml_cases/dambreak2d.xml, dp 0.01 m, first 0.05 s): the default build
    (fluid, soil, rigid) against build/fluidonly (TALUS_MODULES=fluid);
  - the granular collapse (xml_cases/tcase1_granular_collapse_E084_constphi.xml, dp 0.004 m, first
    0.3 s): the default build against build/norigid (TALUS_MODULES=fluid;soil), i.e. a soil case
    with and without the rigid-body module.
Runs alternate between the two builds, --repeat times each, so that they share the machine's
noise; prints the median wall time of each and their ratio.

  bench/module_absent.py [--repeat 5] [--threads 2] [--only dambreak|tcase1]
"""
import argparse
import os
import statistics
import subprocess
import tempfile

from talus_tools import run_summary
from talus_tools.case_xml import set_attr

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def build(name, modules):
    d = os.path.join(ROOT, "build", name)
    if not os.path.exists(os.path.join(d, "CMakeCache.txt")):
        subprocess.run(["cmake", "-S", ROOT, "-B", d, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                        "-DTALUS_MODULES=" + modules, "-DTALUS_BUILD_TESTS=OFF"], check=True,
                       stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", d, "--target", "talus"], check=True, stdout=subprocess.DEVNULL)
    return os.path.join(d, "talus")


def wall(talus, case, out, tmax, threads):
    subprocess.run([talus, "gencase", case, out, "--force"], check=True, stdout=subprocess.DEVNULL)
    subprocess.run([talus, "run", out, "--quiet", "--tmax", str(tmax), "--threads", str(threads)],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return run_summary.read(out)["wall_s"]


def modules_of(exe):
    text = subprocess.run([exe, "modules"], capture_output=True, text=True).stdout
    return " ".join(text.splitlines()[0].replace("modules:", "").split())


def compare(label, case, tmax, lean_name, lean_modules, args):
    full = os.path.join(ROOT, "build", "release", "talus")
    lean = build(lean_name, lean_modules)
    out = tempfile.mkdtemp(prefix="talus_modabs_")
    t = {"default": [], lean_name: []}
    for k in range(args.repeat):
        for name, exe in (("default", full), (lean_name, lean)):
            t[name].append(wall(exe, case, out, tmax, args.threads))
            print("%s run %d %-10s %.2f s" % (label, k + 1, name, t[name][-1]), flush=True)
    a, b = statistics.median(t["default"]), statistics.median(t[lean_name])
    print("| case | build | modules | median wall (s), first %g s, %d threads | runs |" % (tmax, args.threads))
    print("|---|---|---|---|---|")
    for name, exe, med in (("default", full, a), (lean_name, lean, b)):
        print("| %s | %s | %s | %.2f | %s |" % (label, name, modules_of(exe), med,
                                                ", ".join("%.2f" % x for x in t[name])))
    print("ratio default / %s: %.3f" % (lean_name, a / b))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--only", choices=["dambreak", "tcase1"])
    args = ap.parse_args()
    if args.only in (None, "dambreak"):
        compare("dam break", os.path.join(ROOT, "xml_cases", "dambreak2d.xml"), 0.05, "fluidonly", "fluid", args)
    if args.only in (None, "tcase1"):
        src = open(os.path.join(ROOT, "xml_cases", "tcase1_granular_collapse_E084_constphi.xml")).read()
        src = set_attr(src, "constants", "dp", "0.004")
        case = os.path.join(tempfile.mkdtemp(prefix="talus_modabs_"), "tcase1.xml")
        open(case, "w").write(src)
        compare("granular collapse", case, 0.3, "norigid", "fluid;soil", args)


if __name__ == "__main__":
    main()

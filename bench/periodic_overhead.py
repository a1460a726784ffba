#!/usr/bin/env python3
"""What the periodic-x support costs a case that is not periodic: T-Case 1
(xml_cases/tcase1_granular_collapse_E084.xml) at dp 4 mm to --tmax, run by two binaries
alternated (old, new, old, new, ...), --runs each; prints each run's ns per particle-step from
run.json (wall; both builds must write it) and its CPU seconds (user + system, from wait4), and the ratios of the medians
(new / old). On a shared machine the CPU time of a one-thread run (--threads 1) is the steadier
figure: another job's load stretches wall time far more than it does CPU time.

  periodic_overhead.py --old OLD_TALUS --new NEW_TALUS [--runs 3] [--tmax 0.3] [--threads 2]
"""
import argparse
import os
import re
import statistics
import subprocess
import tempfile

from talus_tools import run_summary

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
CASE = os.path.join(ROOT, "xml_cases", "tcase1_granular_collapse_E084.xml")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--old", required=True)
    ap.add_argument("--new", required=True)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--tmax", type=float, default=0.3)
    ap.add_argument("--dp", type=float, default=0.004)
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    text = open(CASE).read()
    text, n = re.subn(r'dp="[0-9.eE+-]+"', 'dp="%g"' % a.dp, text, count=1)
    assert n == 1
    times = {"old": [], "new": []}
    cpus = {"old": [], "new": []}
    with tempfile.TemporaryDirectory(prefix="talus_periodic_overhead_") as tmp:
        case = os.path.join(tmp, "case.xml")
        open(case, "w").write(text)
        for k in range(a.runs):
            for which in ("old", "new"):
                exe = getattr(a, which)
                out = os.path.join(tmp, "%s_%d" % (which, k))
                subprocess.run([exe, "gencase", case, out], check=True, stdout=subprocess.DEVNULL)
                p = subprocess.Popen([exe, "run", out, "--quiet", "--threads", str(a.threads),
                                      "--tmax", str(a.tmax)], stdout=subprocess.DEVNULL,
                                     stderr=subprocess.DEVNULL,
                                     env=dict(os.environ, OMP_NUM_THREADS=str(a.threads)))
                _, status, ru = os.wait4(p.pid, 0)
                assert status == 0, "run failed"
                cpu = ru.ru_utime + ru.ru_stime
                ns = run_summary.read(out)["ns_per_particle_step"]
                times[which].append(ns)
                cpus[which].append(cpu)
                print("%s run %d: %.1f ns per particle-step (wall), %.2f s CPU" % (which, k + 1, ns, cpu),
                      flush=True)
    mo, mn = statistics.median(times["old"]), statistics.median(times["new"])
    co, cn = statistics.median(cpus["old"]), statistics.median(cpus["new"])
    print("median wall: old %.1f, new %.1f ns per particle-step: new / old = %.4f" % (mo, mn, mn / mo))
    print("median CPU: old %.3f s, new %.3f s: new / old = %.4f" % (co, cn, cn / co))


if __name__ == "__main__":
    main()

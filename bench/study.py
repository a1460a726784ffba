#!/usr/bin/env python3
"""The full slope study (docs/study.md): the 27 cases of
tools/study_cases.py at dp 0.05 m to t = 5 s, run by `talus sweep` (resumable: start it again
after an interruption and it goes on), then tools/study_figures.py. Records the wall time of
every case (sweep.csv) and of the whole study.

  bench/study.py [--out out/study] [--workers 1] [--threads 2] [--dp 0.05] [--ensemble] [--slurm]

--dp sets the resolution (0.1 and 0.05 m: the study's two; 0.025 m: the finest, where the
0.2 m rocks are 8 particles across). --ensemble adds the random placements (tools/study_cases.py
--ensemble: 5 seeds per rock scheme at 37.5-45 deg, 3 at 25-35 deg; 97 cases in all), and the
figures are followed by tools/study_measures.py, whose study_ensemble.csv gives each scheme,
angle and dp as mean and spread over its seeds.

With --slurm the sweep is submitted as a job array instead (talus sweep --slurm --submit);
run bench/study.py again without --slurm once the jobs are done to draw the figures (the sweep
then finds every case finished). Measured on the 2-core development machine at --dp 0.1
--workers 2 --threads 1: 2 h 0 min for the 27 cases (324-460 s per case on its own core;
docs/study.md). At the default dp 0.05 (4x the particles, 2x the steps) expect about 8x that,
some 16 hours; not run yet.
"""
import argparse
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "study"))
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--dp", type=float, default=0.05)
    ap.add_argument("--ensemble", action="store_true", help="the random placements too (5 or 3 seeds per case)")
    ap.add_argument("--slurm", action="store_true")
    ap.add_argument("--allow-small-rocks", action="store_true",
                    help="passed to tools/study_cases.py (a dp above 0.05 m with the 0.2 m rocks)")
    args = ap.parse_args()
    talus = os.path.join(ROOT, "build", "release", "talus")
    cases = os.path.join(args.out, "cases")
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "study_cases.py"), cases, "--dp", str(args.dp)]
                   + (["--allow-small-rocks"] if args.allow_small_rocks else [])
                   + (["--ensemble"] if args.ensemble else []),
                   check=True)
    cmd = [talus, "sweep", cases, "--out", os.path.join(args.out, "runs"), "--workers", str(args.workers),
           "--threads", str(args.threads)]
    if args.slurm:
        sys.exit(subprocess.run(cmd + ["--slurm", "--submit"]).returncode)
    t0 = time.time()
    rc = subprocess.run(cmd).returncode
    wall = time.time() - t0
    print("study: sweep wall time %.0f s (%.2f h), exit %d" % (wall, wall / 3600, rc))
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "study_figures.py"), cases,
                    os.path.join(args.out, "runs"), "--time", "5", "--outdir", args.out], check=True)
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "study_measures.py"), cases,
                    os.path.join(args.out, "runs"), "--time", "5", "--out", os.path.join(args.out, "study_measures.csv")],
                   check=True, env=dict(os.environ, PYTHONPATH=os.path.join(ROOT, "tools")))
    sys.exit(rc)


if __name__ == "__main__":
    main()

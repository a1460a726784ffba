#!/usr/bin/env python3
"""The full slope study (docs/study.md): the 27 cases of
tools/study_cases.py at dp 0.05 m to t = 5 s, run by `talus sweep` (resumable: start it again
after an interruption and it goes on), then tools/study_figures.py. Records the wall time of
every case (sweep.csv) and of the whole study.

  bench/study.py [--out out/study] [--workers 1] [--threads 2] [--dp 0.05] [--ensemble | --fine] [--slurm]

One flag per resolution: --dp 0.1 (the 0.2 m rocks are refused there, 2 particles across: add
--schemes N,H), --dp 0.05 (the default: the whole study), and --fine, the finest: dp 0.025 m
at 45 deg only, N45 and S45 and H45 at three random placements each (seeds 1-3; the 0.2 m
rocks 8 particles across, the 0.4 m rocks 16), 7 cases. --ensemble adds the random placements (tools/study_cases.py
--ensemble: 5 seeds per rock scheme at 37.5-45 deg, 3 at 25-35 deg; 97 cases in all), and the
figures are followed by tools/study_measures.py, whose study_ensemble.csv gives each scheme,
angle and dp as mean and spread over its seeds.

With --slurm the sweep is submitted as a job array instead (talus sweep --slurm --submit);
run bench/study.py again without --slurm once the jobs are done to draw the figures (the sweep
then finds every case finished). Wall times per case on one thread of the 2-core development
machine, beside another campaign (docs/study.md, "Cost"): dp 0.1, 184-360 s; dp 0.05,
650-3,250 s. The whole study at dp 0.05 is about 16 core-hours. --fine: H45_r1 (314,769
particles, 33,353 steps) took 6,819 s on 2 threads with the machine to itself, so the 7 cases
are about 13 h here.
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
    ap.add_argument("--fine", action="store_true",
                    help="dp 0.025 m, 45 deg: N45, and S45 and H45 at seeds 1-3 (7 cases)")
    ap.add_argument("--schemes", default="N,S,H", help="passed to tools/study_cases.py")
    ap.add_argument("--slurm", action="store_true")
    ap.add_argument("--allow-small-rocks", action="store_true",
                    help="passed to tools/study_cases.py (a dp above 0.05 m with the 0.2 m rocks)")
    args = ap.parse_args()
    talus = os.path.join(ROOT, "build", "release", "talus")
    cases = os.path.join(args.out, "cases")
    if args.fine and args.ensemble:
        sys.exit("study.py: error: --fine chooses its placements itself; give it or --ensemble, not both")
    gen = ["--dp", str(args.dp), "--schemes", args.schemes]
    if args.fine:
        gen = ["--dp", "0.025", "--angles", "45", "--seeds", "1,2,3", "--schemes", args.schemes]
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "study_cases.py"), cases] + gen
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

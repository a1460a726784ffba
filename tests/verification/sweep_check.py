#!/usr/bin/env python3
"""talus sweep, the runner of the slope study (docs/study.md), on three small cases:

  local: the sweep with 2 workers; a second sweep killed (SIGKILL to its whole process group)
         part way and started again must skip the cases that finished, resume the others, and
         end with snapshots bitwise identical to the uninterrupted sweep's.
  slurm: the same cases as a Slurm job array (talus sweep --slurm --submit) on a real Slurm
         controller; the results must be identical to the local sweep's. Skipped (exit 77, with
         the reason) when no controller answers: tools/slurm_local.sh starts a single-node one
         (.ci/run does).

  sweep_check.py TALUS_EXE [local|slurm]
"""
import glob
import os
import signal
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

from talus_tools import snapshots

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))

CASE = """<?xml version="1.0"?>
<talus version="1" name="{name}" dim="2">
  <constants dp="0.04" hdp="1.5"/>
  <materials>
    <fluid name="water" coefsound="20"/>
    <wall name="tank"/>
  </materials>
  <geometry>
    <box material="tank" min="0 0" max="2 1.5" fill="shell" layers="3" open="top"/>
    <box material="water" min="0 0" max="{width} 1"/>
  </geometry>
  <domain min="-0.2 -0.2" max="2.2 2"/>
  <execution tmax="0.6" tout="0.1"/>
  <probes every="0.01"><front name="F" material="water" dir="+x"/></probes>
</talus>
"""


def make_cases(work):
    d = os.path.join(work, "cases")
    os.makedirs(d)
    for name, w in (("a", 0.4), ("b", 0.48), ("c", 0.56)):
        open(os.path.join(d, name + ".xml"), "w").write(CASE.format(name=name, width=w))
    return d


def sweep(talus, cases, out, extra=(), new_session=False):
    return subprocess.Popen([talus, "sweep", cases, "--out", out, "--threads", "1", "--quiet"] + list(extra),
                            start_new_session=new_session)


def same_results(ref, got):
    problems = []
    for name in ("a", "b", "c"):
        ra = snapshots.paths(f"{ref}/{name}", required=False)
        ga = snapshots.paths(f"{got}/{name}", required=False)
        if [os.path.basename(f) for f in ra] != [os.path.basename(f) for f in ga] or not ra:
            problems.append(f"{name}: snapshots differ ({len(ra)} against {len(ga)})")
            continue
        for a, b in zip(ra, ga):
            with h5py.File(a) as ha, h5py.File(b) as hb:
                for f in ("fluid/pos", "fluid/vel", "fluid/rho"):
                    if not np.array_equal(ha[f][()], hb[f][()]):
                        problems.append(f"{name}/{os.path.basename(a)}: {f} differs")
        if not os.path.exists(f"{got}/{name}/sweep.done"):
            problems.append(f"{name}: no sweep.done")
    return problems


def main():
    talus = sys.argv[1]
    mode = sys.argv[2] if len(sys.argv) > 2 else "local"
    work = tempfile.mkdtemp(prefix="talus_sweep_")
    cases = make_cases(work)
    ref = os.path.join(work, "ref")
    t0 = time.time()
    if sweep(talus, cases, ref, ["--workers", "2"]).wait() != 0:
        sys.exit("sweep_check: the reference sweep failed")
    wall = time.time() - t0
    if mode == "local":
        got = os.path.join(work, "killed")
        p = sweep(talus, cases, got, ["--workers", "2"], new_session=True)
        time.sleep(0.6 * wall)
        killed = p.poll() is None
        if killed:
            os.killpg(p.pid, signal.SIGKILL)
        p.wait()
        finished = sorted(n for n in "abc" if os.path.exists(f"{got}/{n}/sweep.done"))
        r = subprocess.run([talus, "sweep", cases, "--out", got, "--workers", "2", "--threads", "1"],
                           capture_output=True, text=True)
        problems = [] if r.returncode == 0 else [f"the restarted sweep exited {r.returncode}: {r.stdout}{r.stderr}"]
        rows = open(f"{got}/sweep.csv").read() if os.path.exists(f"{got}/sweep.csv") else ""
        for n in finished:
            if f"{n},{cases}/{n}.xml,done (skipped)" not in rows:
                problems.append(f"{n} finished before the kill but was not skipped")
        problems += same_results(ref, got)
        print(f"sweep local: killed {'at' if killed else 'after the end,'} {0.6 * wall:.1f} s of {wall:.1f} s "
              f"with {finished or 'none'} finished; restarted: " + ("identical to the uninterrupted sweep"
                                                                     if not problems else "; ".join(problems)))
        sys.exit(1 if problems else 0)
    # Slurm
    if subprocess.run([os.path.join(ROOT, "tools", "slurm_local.sh"), "--check"]).returncode != 0:
        print("sweep slurm: SKIPPED: no Slurm controller answers (tools/slurm_local.sh starts one)")
        sys.exit(77)
    got = os.path.join(work, "slurm")
    r = subprocess.run([talus, "sweep", cases, "--out", got, "--threads", "1", "--slurm", "--submit"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"sweep slurm: submitting failed: {r.stdout}{r.stderr}")
    job = open(f"{got}/slurm_job_id").read().strip()
    deadline = time.time() + 300
    while time.time() < deadline:
        q = subprocess.run(["squeue", "-h", "-j", job], capture_output=True, text=True)
        if q.returncode == 0 and not q.stdout.strip():
            break
        time.sleep(2)
    else:
        subprocess.run(["scancel", job])
        sys.exit(f"sweep slurm: job {job} did not finish in 300 s")
    problems = same_results(ref, got)
    outs = sorted(glob.glob(f"{got}/slurm-*.out"))
    print(f"sweep slurm: job array {job}, {len(outs)} task logs: " +
          ("identical to the local sweep" if not problems else "; ".join(problems)))
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()

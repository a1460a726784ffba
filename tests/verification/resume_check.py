#!/usr/bin/env python3
"""Checkpoint and resume: a run killed with SIGKILL at a random
moment and continued with `talus run --resume` ends bitwise identical to an uninterrupted run
with the same thread count: every snapshot array (fluid: pos, vel, rho, p; soil: also stress
and eps_p, and grad_v with hourglass control; rocks: the bodies' state and the rock particles,
and with rock_stress="skin" the rock particles' skin stress;
DEM: the contacts' springs; with integrator="dkd" also the rates the next step starts from;
with two soil materials, each particle's material), the probe, body and contact series and parts.xmf. Leftover temporaries are cleaned up. The
"dkd" case is also resumed from its first snapshot, written before any step. The killed run
leaves run.json with its segment "running" up to a snapshot on disk, which the resumed run
keeps as "interrupted" beside its own.

  resume_check.py TALUS_EXE [--seed N] [--cases dem,dem_dkd]
"""
import argparse
import glob
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

from talus_tools import run_summary, snapshots

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))

CASES = {
    # A small dam break: 2D fluid with walls, probes of every kind, the symplectic scheme.
    "fluid": ("dambreak2d.xml", {'dp="0.01"': 'dp="0.04"', 'tmax="1.5"': 'tmax="0.4"',
                                 'tout="0.02"': 'tout="0.05"', 'radius="0.02"': 'radius="0.05"',
                                 'integrator="dkd"': 'integrator="symplectic"'}),
    # The same with the case's integrator="dkd": the fluid's rates of the last velocity pass
    # (fluid/acc, drho, dt_stable), which the next step starts from, must resume too.
    "fluid_dkd": ("dambreak2d.xml", {'dp="0.01"': 'dp="0.04"', 'tmax="1.5"': 'tmax="0.4"',
                                     'tout="0.02"': 'tout="0.05"', 'radius="0.02"': 'radius="0.05"'}),
    # The granular collapse at a coarse dp, constant friction: soil state (stress, plastic strain)
    # must resume too.
    "soil": ("tcase1_granular_collapse_E084_constphi.xml",
             {'dp="0.002"': 'dp="0.008"', 'tmax="1.0"': 'tmax="0.3"', 'radius="0.003"': 'radius="0.01"'}),
    # T-Case 1 with model="mu-i": each particle's cone comes from the state at the start of
    # the step, so it must resume as well.
    "soil_mu_i": ("tcase1_granular_collapse_E084_mu_i.xml",
                  {'dp="0.002"': 'dp="0.008"', 'tmax="1.0"': 'tmax="0.3"', 'radius="0.003"': 'radius="0.01"'}),
    # Rocks in sand: the bodies' state (/bodies) and the moving solids (group rock) must resume.
    "rock": ("rock_drop.xml", {'dp="0.02"': 'dp="0.04"', 'tmax="1.5"': 'tmax="0.4"'}),
    # Rocks with rock_stress="skin": each rock particle's skin stress (/soil_skin) must resume.
    "rock_skin": ("rock_drop.xml", {'dp="0.02"': 'dp="0.04"', 'tmax="1.5"': 'tmax="0.4"',
                                    'k0="jaky"/>': 'k0="jaky" rock_stress="skin"/>'}),
    # The same with integrator="dkd": also the skin's rate of the last velocity pass.
    "rock_skin_dkd": ("rock_drop.xml", {'dp="0.02"': 'dp="0.04"', 'tmax="1.5"': 'tmax="0.4"',
                                        'k0="jaky"/>': 'k0="jaky" rock_stress="skin"/>',
                                        'tout="0.05"/>': 'tout="0.05" integrator="dkd"/>'}),
    # A footing driven into soil with hourglass control: the velocity gradient the control reads
    # from the last evaluation (soil/grad_v) must resume too.
    "soil_hourglass": ("footing_prandtl.xml", {'dp="0.02"': 'dp="0.04"', 'tmax="2"': 'tmax="0.3"'}),
    # Rocks with DEM contacts (walls and each other): the contacts' tangential springs must resume.
    "dem": ("rockfall_dem.xml", {'dp="0.02"': 'dp="0.04"', 'tmax="1.5"': 'tmax="0.5"'}),
    # The same with integrator="dkd": the rates of the last velocity pass, which the next step
    # starts from (soil/acc, drho, dstress, lambda_dot, dt_stable), must resume too.
    "dem_dkd": ("rockfall_dem.xml", {'dp="0.02"': 'dp="0.04"', 'tmax="1.5"': 'tmax="0.5"',
                                     'tout="0.05"/>': 'tout="0.05" integrator="dkd"/>'}),
    # Two soil materials (a crust over clay): each particle's material, and so its parameters
    # and model, must come back from the snapshot.
    "soil_layers": ("tcase2_two_layer_slope.xml", {'tmax="5.0" tout="0.25"': 'tmax="0.4" tout="0.05"'}),
}
# Cases also resumed from their first snapshot, which precedes any step: with "dkd" the rates
# stored there were never computed, and the step must compute them first.
FROM_FIRST = ("dem_dkd", "rock_skin_dkd", "fluid_dkd")
# Datasets compared in every snapshot, by case: group/field.
FIELDS = {
    "fluid": [f"fluid/{f}" for f in ("pos", "vel", "rho", "p", "id")],
    "fluid_dkd": [f"fluid/{f}" for f in ("pos", "vel", "rho", "p", "acc", "drho", "id")],
    "soil": [f"soil/{f}" for f in ("pos", "vel", "rho", "stress", "eps_p", "id")],
    "soil_mu_i": [f"soil/{f}" for f in ("pos", "vel", "rho", "stress", "eps_p", "id")],
    "soil_layers": [f"soil/{f}" for f in ("pos", "vel", "rho", "stress", "eps_p", "mat", "id")],
    "soil_hourglass": [f"soil/{f}" for f in ("pos", "vel", "rho", "stress", "eps_p", "grad_v", "id")]
    + [f"rock/{f}" for f in ("pos", "vel", "force")],
    "rock": [f"soil/{f}" for f in ("pos", "vel", "stress", "eps_p", "id")]
    + [f"rock/{f}" for f in ("pos", "vel", "force", "body", "id")]
    + [f"bodies/{f}" for f in ("x", "v", "orientation", "omega", "force", "torque")],
    "rock_skin": [f"soil/{f}" for f in ("pos", "vel", "stress", "eps_p", "id")]
    + [f"rock/{f}" for f in ("pos", "vel", "force", "body", "id")]
    + [f"bodies/{f}" for f in ("x", "v", "orientation", "omega", "force", "torque")]
    + [f"soil_skin/{f}" for f in ("skin", "skin_n", "dskin", "ready")],
    "rock_skin_dkd": [f"soil/{f}" for f in ("pos", "vel", "stress", "eps_p", "dstress", "id")]
    + [f"rock/{f}" for f in ("pos", "vel", "force", "body", "id")]
    + [f"bodies/{f}" for f in ("x", "v", "orientation", "omega", "force", "torque")]
    + [f"soil_skin/{f}" for f in ("skin", "skin_n", "dskin", "ready")],
    "dem": [f"soil/{f}" for f in ("pos", "vel", "stress", "id")]
    + [f"rock/{f}" for f in ("pos", "vel", "force", "body")]
    + [f"bodies/{f}" for f in ("x", "v", "orientation", "omega", "contact_force", "contact_pair",
                               "contact_xi")],
    "dem_dkd": [f"soil/{f}" for f in ("pos", "vel", "stress", "eps_p", "dstress", "id")]
    + [f"rock/{f}" for f in ("pos", "vel", "force", "body")]
    + [f"bodies/{f}" for f in ("x", "v", "orientation", "omega", "contact_force", "contact_pair",
                               "contact_xi")],
}


def make_case(work, name):
    src, subs = CASES[name]
    xml = open(os.path.join(ROOT, "xml_cases", src)).read()
    for a, b in subs.items():
        if a not in xml:
            sys.exit(f"{src}: expected {a} in the case file")
        xml = xml.replace(a, b)
    path = os.path.join(work, name + ".xml")
    open(path, "w").write(xml)
    return path


def gencase(talus, case, out):
    subprocess.run([talus, "gencase", case, out, "--force"], check=True, stdout=subprocess.DEVNULL)


def compare(name, ref, got):
    problems = []
    rf, gf = snapshots.paths(ref, required=False), snapshots.paths(got, required=False)
    if [os.path.basename(f) for f in rf] != [os.path.basename(f) for f in gf]:
        problems.append(f"snapshot files differ: {len(rf)} against {len(gf)}")
        return problems
    for a, b in zip(rf, gf):
        with h5py.File(a) as ha, h5py.File(b) as hb:
            if ha.attrs["time"] != hb.attrs["time"] or ha.attrs["step"] != hb.attrs["step"]:
                problems.append(f"{os.path.basename(a)}: time/step differ")
            for f in FIELDS[name]:
                x, y = ha[f][()], hb[f][()]
                if x.shape != y.shape or not np.array_equal(x, y):
                    diff = np.max(np.abs(x - y)) if x.shape == y.shape else "shape"
                    problems.append(f"{os.path.basename(a)}: {f} differs (max |diff| {diff})")
    for f in ("probes.csv", "bodies.csv", "contacts.csv", "parts.xmf"):
        pa, pb = os.path.join(ref, f), os.path.join(got, f)
        if os.path.exists(pa) and open(pa).read() != open(pb).read():
            problems.append(f"{f} differs")
    left = glob.glob(got + "/parts/*.tmp")
    if left:
        problems.append(f"temporaries left: {left}")
    # run.json: the resumed run ends where the uninterrupted one did, its last segment resumed.
    sr, sg = run_summary.read(ref), run_summary.read(got)
    if not run_summary.finished(sg) or not sg["segments"][-1]["resumed_from"] or sg["steps"] != sr["steps"]:
        problems.append("run.json: status %s, last segment resumed from %r, steps %d against %d"
                        % (sg["status"], sg["segments"][-1]["resumed_from"], sg["steps"], sr["steps"]))
    return problems


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("talus")
    ap.add_argument("--seed", type=int, default=None)
    ap.add_argument("--threads", default="2")
    ap.add_argument("--cases", help="comma-separated names of CASES (default: all)")
    args = ap.parse_args()
    seed = args.seed if args.seed is not None else int(time.time())
    rng = random.Random(seed)
    work = tempfile.mkdtemp(prefix="talus_resume_")
    failed = 0
    for name in args.cases.split(",") if args.cases else CASES:
        case = make_case(work, name)
        ref, got = os.path.join(work, name + "_ref"), os.path.join(work, name + "_killed")
        gencase(args.talus, case, ref)
        t0 = time.time()
        subprocess.run([args.talus, "run", ref, "--threads", args.threads, "--quiet"], check=True)
        wall = time.time() - t0
        gencase(args.talus, case, got)
        delay = rng.uniform(0.2, 0.8) * wall
        p = subprocess.Popen([args.talus, "run", got, "--threads", args.threads, "--quiet"])
        time.sleep(delay)
        killed = p.poll() is None
        if killed:
            p.send_signal(signal.SIGKILL)
        p.wait()
        snaps_at_kill = len(snapshots.paths(got, required=False))
        problems = killed_summary(got) if killed else []
        r = subprocess.run([args.talus, "run", got, "--resume", "--threads", args.threads, "--quiet"])
        problems += [] if r.returncode == 0 else [f"--resume exited with {r.returncode}"]
        problems += compare(name, ref, got)
        if killed and os.path.exists(os.path.join(got, "run.json")) and not problems:
            segs = run_summary.read(got)["segments"]
            if len(segs) >= 2 and segs[-2]["status"] != "interrupted":
                problems.append("run.json: the killed invocation's segment is %r, not 'interrupted'" % segs[-2]["status"])
        print(f"{name}: killed {'at' if killed else 'after the end,'} {delay:.2f} s of a {wall:.2f} s run "
              f"(seed {seed}), {snaps_at_kill} snapshot(s) on disk, resumed: "
              + ("identical" if not problems else "; ".join(problems)))
        failed += bool(problems)
        if name in FROM_FIRST:
            failed += resume_from_first(args, name, ref, work)
    sys.exit(1 if failed else 0)


def killed_summary(got):
    """A run killed after a snapshot beyond the first has left run.json with its segment
    "running", up to a snapshot on disk (written after each one); killed before, none."""
    snaps = snapshots.paths(got, required=False)
    path = os.path.join(got, "run.json")
    if not os.path.exists(path):
        return [] if len(snaps) <= 2 else ["run.json: missing after a kill with %d snapshots on disk" % len(snaps)]
    s = run_summary.read(got)
    times = [float(h5py.File(f).attrs["time"]) for f in snaps]
    if s["status"] != "running" or s["sim_time_s"] not in times:
        return ["run.json after the kill: status %r at t = %g s, snapshots at %s"
                % (s["status"], s["sim_time_s"], times)]
    return []


def resume_from_first(args, name, ref, work):
    """A kill between the first snapshot (t = 0, written before any step) and the second: the
    finished run's directory with only parts/part_0000.h5 left must resume to the same end."""
    got = os.path.join(work, name + "_first")
    shutil.copytree(ref, got)
    for f in snapshots.paths(got)[1:]:
        os.remove(f)
    r = subprocess.run([args.talus, "run", got, "--resume", "--threads", args.threads, "--quiet"])
    problems = [] if r.returncode == 0 else [f"--resume exited with {r.returncode}"]
    problems += compare(name, ref, got)
    print(f"{name}: resumed from the first snapshot (t = 0): "
          + ("identical" if not problems else "; ".join(problems)))
    return bool(problems)


if __name__ == "__main__":
    main()

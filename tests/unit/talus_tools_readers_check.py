#!/usr/bin/env python3
"""The readers of talus_tools on real output: a small dam break with probes and the rock drop
(xml_cases/rock_drop.xml, bodies.csv), each run briefly, then

  snapshots    numbered 0..N-1 in order, each group's datasets of the size the case generated,
               times at the multiples of tout
  probes       the header's columns in order, the values of the CSV, a torn last row left out
  bodies       every body of bodies.csv with as many rows as samples
  run_summary  steps, simulated time and particles as the last snapshot and case.h5 have them
  profiles     velocity_profile's strip means and layer top on a made-up shear layer
  errors       a missing folder, a malformed run.json or a CSV that is not a probe file raise
               ReadError with one line naming the file

  tests/unit/talus_tools_readers_check.py TALUS_EXE
"""
import csv
import os
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np

from talus_tools import ReadError, bodies, probes, run_summary, snapshots, velocity_profile
from talus_tools.paths import XML_CASES

DAMBREAK = """<?xml version="1.0"?>
<talus version="1" name="small" dim="2">
  <constants dp="0.04" hdp="1.5"/>
  <materials>
    <fluid name="water" coefsound="20"/>
    <wall name="tank"/>
  </materials>
  <geometry>
    <box material="tank" min="0 0" max="2 1.5" fill="shell" layers="3" open="top"/>
    <box material="water" min="0 0" max="0.48 1"/>
  </geometry>
  <domain min="-0.2 -0.2" max="2.2 2"/>
  <execution tmax="0.06" tout="0.02"/>
  <probes every="0">
    <point name="P" pos="0.3 0.3" vars="vel,rho,p"/>
    <front name="F" material="water" dir="+x"/>
  </probes>
</talus>
"""


def main():
    talus = sys.argv[1]
    failed = []

    def check(cond, text):
        print(("PASS " if cond else "FAIL ") + text, flush=True)
        if not cond:
            failed.append(text)

    # velocity_profile on a made-up strip: vx = y / 0.4 below y = 0.4, 1 above (a shear layer
    # under a plug); particles outside the strip are left out.
    ys = np.arange(0.0125, 1.0, 0.025)
    pos = np.array([[x, y] for x in (20.9, 21.0, 21.1, 25.0) for y in ys])
    vel = np.array([[min(y / 0.4, 1.0) if x < 24 else 9.0, 0.0] for x, y in pos])
    rows = velocity_profile.profile(pos, vel, 21.0, 0.3, 0.05, 1.0)
    check(len(rows) == 20 and all(n == 6 for _, n, _, _ in rows),
          "velocity_profile: 20 bins of 6 particles in the strip")
    check(abs(rows[2][2] - 0.3125) < 1e-12 and rows[-1][2] == 1.0,
          "velocity_profile: bin means (%.4f at y 0.125, %.1f at the top)" % (rows[2][2], rows[-1][2]))
    check(abs(velocity_profile.layer_top(rows) - 0.375) < 1e-12,
          "velocity_profile: 90 %% of the plug at y = %.3f m (0.375)" % velocity_profile.layer_top(rows))

    work = tempfile.mkdtemp(prefix="talus_readers_")
    try:
        case = os.path.join(work, "small.xml")
        open(case, "w").write(DAMBREAK)
        db, rd = os.path.join(work, "db"), os.path.join(work, "rd")
        for xml, out, tmax in ((case, db, "0.06"), (os.path.join(XML_CASES, "rock_drop.xml"), rd, "0.05")):
            subprocess.run([talus, "gencase", xml, out], check=True, stdout=subprocess.DEVNULL)
            subprocess.run([talus, "run", out, "--quiet", "--tmax", tmax], check=True, stdout=subprocess.DEVNULL)

        snaps = snapshots.numbered(db)
        check([n for n, _ in snaps] == list(range(4)), "snapshots numbered 0..3: %s" % [n for n, _ in snaps])
        check(snapshots.paths(db) == [p for _, p in snaps], "paths() in the same order")
        with h5py.File(os.path.join(db, "case.h5"), "r") as f:
            n_case = int(f.attrs["num_particles"])
        g = snapshots.read_group(snaps[-1][1], "fluid", ("pos", "vel", "rho"))
        check(g["pos"].shape == (300, 3) and g["rho"].shape == (300,), "read_group: /fluid of 300 particles")
        check([round(snapshots.time_of(p), 12) for p in snapshots.paths(db)] == [0.0, 0.02, 0.04, 0.06],
              "snapshot times at the multiples of tout")

        path = os.path.join(db, "probes.csv")
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
        cols = probes.read(path)
        check(list(cols) == rows[0], "probes: the header's columns in order")
        check(all(cols[name][k] == float(r[j]) for j, name in enumerate(rows[0]) for k, r in enumerate(rows[1:])),
              "probes: the CSV's values")
        torn = os.path.join(work, "torn.csv")
        shutil.copy(path, torn)
        with open(torn, "a") as f:
            f.write("0.07,1.5")
        check(len(probes.read(torn)["time"]) == len(rows) - 1, "probes: a torn last row is left out")

        rocks = bodies.read(os.path.join(rd, "bodies.csv"))
        with open(os.path.join(rd, "bodies.csv"), newline="") as f:
            brows = list(csv.DictReader(f))
        names = list(dict.fromkeys(r["name"] for r in brows))
        check(list(rocks) == names and all(len(rocks[n]["x"]) == len(brows) // len(names) for n in names),
              "bodies: %d bodies, each with its rows" % len(names))

        s = run_summary.read(db)
        with h5py.File(snaps[-1][1], "r") as f:
            last_step, last_time = int(f.attrs["step"]), float(f.attrs["time"])
        check(run_summary.finished(s) and s["steps"] == last_step and s["sim_time_s"] == last_time,
              "run.json: finished at step %s, t = %s s, as the last snapshot" % (s["steps"], s["sim_time_s"]))
        check(s["particles"]["total"] == n_case and s["case"]["name"] == "small" and s["case"]["dp"] == 0.04,
              "run.json: the case's name, dp and particles")
        check(run_summary.module(s, "fluid/wcsph")["config"]["B_Pa"] > 0, "run.json: the fluid's Tait B")
        check(abs(sum(run_summary.phase_shares(s).values()) - 100) < 1e-9, "run.json: phase shares add up to 100 %")

        bad = os.path.join(work, "bad")
        os.makedirs(bad)
        open(os.path.join(bad, "run.json"), "w").write("{\"format\": 1,")
        open(os.path.join(bad, "p.csv"), "w").write("x,y\n1,2\n")
        for what, call, name in (("missing folder", lambda: snapshots.numbered(os.path.join(work, "none")), "none"),
                                 ("malformed run.json", lambda: run_summary.read(bad), "run.json"),
                                 ("not a probe CSV", lambda: probes.read(os.path.join(bad, "p.csv")), "p.csv")):
            try:
                call()
                check(False, "%s: no ReadError" % what)
            except ReadError as e:
                check(name in str(e) and "\n" not in str(e), "%s: %s" % (what, e))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print("talus_tools readers: %s" % ("ok" if not failed else "%d failed" % len(failed)))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""The readers of talus_tools on real output: a small dam break with probes and the rock drop
(xml_cases/rock_drop.xml, bodies.csv), each run briefly, then

  snapshots    numbered 0..N-1 in order, each group's datasets of the size the case generated,
               times at the multiples of tout
  probes       the header's columns in order, the values of the CSV, a torn last row left out
  bodies       every body of bodies.csv with as many rows as samples
  run_summary  steps, simulated time and particles as the last snapshot and case.h5 have them
  profiles     velocity_profile's strip means and layer top on a made-up shear layer
  slope_measures  the slope study's soil measures on a made-up snapshot with known answers (a
               rigid block sliding 1 m over a plane, the soil below still, a stray particle and
               two rocks): window means and counts, run-out, displaced area, slip depth; rocks
               left out, windows on the initial positions; the geometry of the study's cases and
               their list (study_cases.csv) read back
  convergence  the observed order and error estimate of made-up series with known limits, the rock
               effect's verdict, and tools/study_convergence.py's tables and its one-line error
  bands        tools/study_bands.py on made-up rows: the grid run and the random placements'
               mean, sd and range per angle, another coupling's rows left out, the figure
               written, Fig. 7 from a made-up series, and a missing column as one line naming
               the file; tools/study_ensemble.py reducing three seeds, and refusing a run twice
  errors       a missing folder, a malformed run.json, a CSV that is not a probe file, or a missing
               or malformed study_cases.csv raise ReadError with one line naming the file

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

from talus_tools import (ReadError, bodies, probes, run_summary, slope_measures, snapshots, study_list,
                         velocity_profile)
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


def write_snapshot(path, time, groups):
    """A snapshot in the layout of parts/part_NNNN.h5 (docs/case-format.md, "Output"): root
    attributes, one group per name with the core columns, `count` and `fields`; GROUPS maps a
    name to {column: array} (pos and disp n x 2, written n x 3 with z = 0)."""
    with h5py.File(path, "w") as f:
        f.attrs.update({"format": np.bytes_(b"talus-snapshot"), "format_version": 1, "time": time,
                        "step": int(round(time * 1000)), "dt": 1e-3, "dim": 2, "removed": 0,
                        "groups": np.bytes_(",".join(groups).encode())})
        for name, cols in groups.items():
            n = len(cols["pos"])
            full = {"vel": np.zeros((n, 3)), "rho": np.full(n, 1800.0), "mass": np.full(n, 18.0),
                    "mat": np.zeros(n, np.uint32), "cell": np.arange(n, dtype=np.uint32)}
            for c, a in cols.items():
                a = np.asarray(a)
                full[c] = np.hstack([a, np.zeros((n, 1))]) if a.ndim == 2 and a.shape[1] == 2 else a
            g = f.create_group(name)
            g.attrs.update({"count": n, "fields": np.bytes_(",".join(c for c in full if c != "pos").encode())})
            for c, a in full.items():
                g.create_dataset(c, data=a)


def slope_measures_checks(check, work):
    """slope_measures on a made-up run in WORK with answers by hand. dp 0.1 m; a 45 deg slope of
    height H = 2 m, crest edge at x = 1, toe at x_toe = 3; soil particles at the cell centres
    ((i + 1/2) dp, (j + 1/2) dp) strictly inside it (i + j <= 28: the lattice leaves out the
    half cells on the face). At t = 1 s every particle above the plane y = 0.5 m (rows j >= 5)
    has moved by u = (1, 0) m, the rest is still, and one particle of the block, (0.05, 1.95),
    was thrown to (20, 0.05). Rock A (2 x 2 particles, still) replaces four soil particles
    below the plane at x 1.45-1.55, y 0.25-0.35; rock B (2 x 2, moved by 1 m) lies on the base
    in front of the soil at x 3.55-3.65. The rock group also gets a `disp` (real snapshots have
    none) so that a reader that took every group's disp would count the rocks and fail.
    Probe points: P1 = (0.5, 1.5), 0.5 m behind the crest edge and deep, in the block; a P2 at
    (1.5, 0.5), on the plane."""
    tol = 1e-9
    dp, H, x_toe, y_s = 0.1, 2.0, 3.0, 0.5
    rock_a = {(14, 2), (15, 2), (14, 3), (15, 3)}
    ij = [(i, j) for j in range(20) for i in range(30) if i + j <= 28 and (i, j) not in rock_a]
    pos0 = np.array([((i + 0.5) * dp, (j + 0.5) * dp) for i, j in ij])
    disp = np.where(pos0[:, 1:2] > y_s, [[1.0, 0.0]], [[0.0, 0.0]])
    stray = ij.index((0, 19))
    disp[stray] = (20.0 - 0.05, 0.05 - 1.95)
    pos = pos0 + disp
    ra = np.array([((i + 0.5) * dp, (j + 0.5) * dp) for i, j in sorted(rock_a)])
    rb = np.array([(x, y) for x in (3.55, 3.65) for y in (0.05, 0.15)])
    rocks = {"pos": np.vstack([ra, rb]), "disp": np.vstack([np.zeros((4, 2)), np.tile([1.0, 0.0], (4, 1))]),
             "id": np.arange(len(ij), len(ij) + 8, dtype=np.uint32), "body": np.repeat([0, 1], 4).astype(np.int32)}
    run = os.path.join(work, "slope_measures_run")
    os.makedirs(os.path.join(run, "parts"))
    ids = np.arange(len(ij), dtype=np.uint32)
    write_snapshot(os.path.join(run, "parts", "part_0000.h5"), 0.0,
                   {"soil": {"pos": pos0, "disp": np.zeros_like(pos0), "id": ids},
                    "rock": dict(rocks, pos=np.vstack([ra, rb - (1.0, 0.0)]), disp=np.zeros((8, 2)))})
    write_snapshot(os.path.join(run, "parts", "part_0001.h5"), 1.0,
                   {"soil": {"pos": pos, "disp": disp, "id": ids}, "rock": rocks})
    with h5py.File(os.path.join(run, "case.h5"), "w") as f:
        f.attrs.update({"format": np.bytes_(b"talus-case"), "dp": dp, "dim": 2})
    geo = slope_measures.Geometry((0.5, 1.5), (1.5, 0.5), x_toe, H, dp)

    m = slope_measures.read_run(run, geo, time=0.8)
    check(m["time_s"] == 1.0 and m["snapshot"].endswith("part_0001.h5"),
          "slope_measures: the snapshot nearest t = 0.8 s is part_0001 (t = %g s)" % m["time_s"])
    # P1's window: the 80 cell centres within 5 dp of a cell corner (20 per quadrant), all in the
    # block, so u = (1, 0) exactly. On the final positions it would hold none (the block has
    # moved 1 m away from x < 1), and its count would be 0.
    check(m["P1w_n"] == 80 and abs(m["P1w_ux"] - 1) < tol and abs(m["P1w_uy"]) < tol and abs(m["P1w_R"] - 1) < tol,
          "slope_measures: P1 window n = %d (80), u = (%.6f, %.6f), R = %.6f (1, 0; 1) +- %g"
          % (m["P1w_n"], m["P1w_ux"], m["P1w_uy"], m["P1w_R"], tol))
    # P2's window: 80 cells, 40 above the plane (moved) and 40 below less rock A's 4, so n = 76
    # and ux = 40/76; with the rocks it would be n = 80 and ux = 0.5.
    check(m["P2w_n"] == 76 and abs(m["P2w_ux"] - 40 / 76) < tol and abs(m["P2w_uy"]) < tol
          and abs(m["P2w_R"] - 40 / 76) < tol,
          "slope_measures: P2 window n = %d (76, rock A left out), ux = %.6f (40/76 = %.6f) +- %g"
          % (m["P2w_n"], m["P2w_ux"], 40 / 76, tol))
    # Run-out: the block's front rows end at x = 3.35, 3.25, 3.15 (rows 5, 6, 7: 1, 2, 3 cells
    # at or beyond those x); with the stray particle at x = 20 the sixth farthest particle
    # (k = 0.05 / dp^2 = 5 ahead of it) is at 3.15: run-out 0.15 m, as it is without the stray.
    # Rock B counted would give 3.35 (0.35 m); the farthest particle alone would give 17 m.
    check(abs(m["runout_m"] - 0.15) < tol,
          "slope_measures: run-out %.6f m (0.15) +- %g, the stray particle at x = 20 and rock B left out"
          % (m["runout_m"], tol))
    # The front advanced from 2.65 (t = 0, below) to 3.15: 0.5 m.
    check(abs(m["front_advance_m"] - 0.5) < tol,
          "slope_measures: front advance %.6f m (0.5) +- %g" % (m["front_advance_m"], tol))
    check(abs(slope_measures.runout(np.delete(pos, stray, axis=0), x_toe, dp) - 0.15) < tol,
          "slope_measures: run-out without the stray particle the same, 0.15 m")
    # Displaced area: the soil above the plane, 1 x 1.5 m of crest and the face's triangle of
    # 1.5 x 1.5 / 2 m, less the 15 half cells the lattice leaves on the face: 2.625 - 0.075 =
    # 2.55 m^2 (255 particles); rock B counted would give 2.59.
    check(abs(m["displaced_area_m2"] - 2.55) < tol,
          "slope_measures: displaced area %.6f m^2 (2.55) +- %g" % (m["displaced_area_m2"], tol))
    # Slip depth below P1: the lowest moved cell centre within 0.25 m of x = 0.5 is at y = 0.55,
    # so H - 0.55 + dp/2 = 1.5 m = H - y_s. On final positions the column would hold no moved
    # particle (0).
    check(abs(m["slip_depth_m"] - 1.5) < tol,
          "slope_measures: slip depth below P1 %.6f m (1.5) +- %g" % (m["slip_depth_m"], tol))
    # The checks above can fail: with the rocks taken as soil, or the windows and the column on
    # the final positions, the same measures miss the hand values.
    w = slope_measures.measures(np.vstack([pos, rocks["pos"]]), np.vstack([disp, rocks["disp"]]), geo)
    fin = (slope_measures.window_mean(pos, disp, geo.p1)[3], slope_measures.slip_depth(pos, disp, 0.5, H, dp))
    check(w["P2w_n"] == 80 and abs(w["P2w_ux"] - 0.5) < tol and abs(w["runout_m"] - 0.35) < tol
          and abs(w["displaced_area_m2"] - 2.59) < tol and fin == (0, 0.0),
          "slope_measures: controls: rocks as soil give P2 n = %d, ux = %.4f, run-out %.4f m, area %.4f m^2 "
          "(80, 0.5, 0.35, 2.59); final positions give P1 n = %d and slip depth %g (0, 0)"
          % (w["P2w_n"], w["P2w_ux"], w["runout_m"], w["displaced_area_m2"], fin[0], fin[1]))
    m0 = slope_measures.read_run(run, geo, time=0.2)
    # At t = 0 the toe's wedge of the lattice: 2.85 (row 0), 2.75 (rows 0, 1), 2.65 (rows 0-2):
    # the sixth farthest at 2.65, run-out -0.35 m; nothing moved.
    check(m0["time_s"] == 0.0 and m0["P1w_R"] == 0 and m0["displaced_area_m2"] == 0 and m0["slip_depth_m"] == 0
          and abs(m0["runout_m"] + 0.35) < tol,
          "slope_measures: at t = 0 nothing moved and the run-out is %.6f m (-0.35)" % m0["runout_m"])
    # The pure functions: R is |mean u|, not the mean |u|; the threshold counts |u| >= U_MOVED.
    r = slope_measures.window_mean(np.zeros((2, 2)), np.array([[1.0, 0.0], [-1.0, 0.0]]), (0.0, 0.0))
    check(r == (0.0, 0.0, 0.0, 2), "slope_measures: R of two opposite displacements is 0: %s" % (r,))
    a = slope_measures.displaced_area(np.array([[0.4999, 0.0], [0.0, 0.5], [0.3, -0.4]]), 1.0)
    check(slope_measures.U_MOVED == 0.5 and a == 2.0,
          "slope_measures: |u| of 0.4999, 0.5 and 0.5 m: %g counted (2, U_MOVED 0.5 m)" % a)
    try:
        slope_measures.read_run(run, geo._replace(dp=0.05), time=1.0)
        check(False, "slope_measures: a case file of another dp: no ReadError")
    except ReadError as e:
        check("case.h5" in str(e), "slope_measures: a case file of another dp: %s" % e)

    # The study's case list as study_cases.py writes it, read back.
    lst = os.path.join(work, "study_list")
    subprocess.run([sys.executable, os.path.join(os.path.dirname(os.path.abspath(study_list.__file__)), "..",
                                                 "study_cases.py"), lst, "--quick", "--angles", "45"],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    rows = study_list.read(lst)
    check([r["case"] for r in rows] == ["N45", "S45", "H45"] and rows[2]["scheme"] == "H",
          "study_list: study_cases.py's list read back: %s" % [r["case"] for r in rows])

    # The geometry of the study's cases, from the case file and from study_cases.py alike.
    import study_cases
    for scheme, angle, dp_case in (("N", 45.0, 0.05), ("H", 27.5, 0.1)):
        name, xml = study_cases.case_xml(scheme, angle, 12.0, dp_case, 5.0, 0.25, 0.01)[:2]
        path = os.path.join(work, name + ".xml")
        open(path, "w").write(xml)
        g, s = slope_measures.geometry_from_xml(path), slope_measures.study_geometry(angle, 12.0, dp_case)
        x_toe_case = study_cases.CREST + 12.0 / np.tan(np.radians(angle))
        same = all(abs(a - b) < 1e-6 for a, b in zip(np.hstack([g.p1, g.p2, g[2:]]), np.hstack([s.p1, s.p2, s[2:]])))
        check(same and abs(g.x_toe - x_toe_case) < 1e-6 and abs(g.p2[0] - (x_toe_case - 1)) < 1e-6
              and g.p2[1] == 0.25 and g.p1 == (study_cases.CREST - 0.5, 11.5) and g.H == 12.0 and g.dp == dp_case,
              "slope_measures: geometry of %s: P1 %s, P2 %s, toe %.6f, H %g, dp %g" % (name, g.p1, g.p2, g.x_toe, g.H, g.dp))

    # The coupling of the study's cases: the skin where there are rocks (study_cases.py's
    # default), Adami's when asked for (no attribute: the solver's default), none without rocks.
    got = []
    for scheme, rs in (("H", "skin"), ("H", "adami"), ("N", "skin")):
        name, xml = study_cases.case_xml(scheme, 45.0, 12.0, 0.1, 5.0, 0.25, 0.01, rock_stress=rs)[:2]
        path = os.path.join(work, "coupling_%s_%s.xml" % (scheme, rs))
        open(path, "w").write(xml)
        got.append((slope_measures.rock_coupling_from_xml(path), 'rock_stress="' in xml))
    check(got == [("skin", True), ("adami", False), ("none", False)],
          "slope_measures: coupling of H (skin), H (adami), N: %s, against (skin, attribute), (adami, none), "
          "(none, none)" % got)


def ensemble_checks(check):
    """talus_tools.ensemble on made-up rows with known statistics."""
    from talus_tools import ensemble
    rows = [dict(case="H45_r1", scheme="H", angle="45", P="1.0"), dict(case="N45", scheme="N", angle="45", P="2.0"),
            dict(case="H45_r2", scheme="H", angle="45", P="2.0"), dict(case="H45_r3", scheme="H", angle="45", P="6.0"),
            dict(case="H45_r4", scheme="H", angle="45", P="nan")]
    g = ensemble.reduce(rows, ("scheme", "angle"), ("P",))
    check([x["scheme"] for x in g] == ["H", "N"] and g[0]["n"] == 4 and g[0]["members"] == "H45_r1 H45_r2 H45_r3 H45_r4",
          "ensemble: groups in order of first appearance, n and members: %s" % [(x["scheme"], x["n"]) for x in g])
    # 1, 2, 6 (the NaN left out): mean 3, sample sd sqrt(((-2)^2 + 1 + 9) / 2) = sqrt(7).
    check(abs(g[0]["P_mean"] - 3) < 1e-12 and abs(g[0]["P_sd"] - 7 ** 0.5) < 1e-12 and g[0]["P_min"] == 1
          and g[0]["P_max"] == 6, "ensemble: mean 3, sd sqrt 7, min 1, max 6: %s" % g[0])
    check(g[1]["n"] == 1 and g[1]["P_mean"] == 2 and g[1]["P_sd"] == 0, "ensemble: one run has sd 0")
    check(ensemble.placement("") == "grid" and ensemble.placement("3") == "random", "ensemble: placement of a seed")
    check(ensemble.columns(("scheme",), ("P",)) == ["scheme", "n", "members", "P_mean", "P_sd", "P_min", "P_max"],
          "ensemble: the table's columns")


def convergence_checks(check, work):
    """talus_tools.convergence and tools/study_convergence.py on made-up series with known limits."""
    from talus_tools import convergence as cv
    one = {0.1: 1.1, 0.05: 1.05, 0.025: 1.025}           # 1 + h: order 1, error 0.025
    two = {0.1: 1.01, 0.05: 1.0025, 0.025: 1.000625}     # 1 + h^2: order 2, error 0.000625
    e1, e2 = cv.estimate(one), cv.estimate(two)
    check(abs(e1[2] - 0.025) < 1e-12 and e1[3] == "Richardson, p = 1.00",
          "convergence: 1 + h has order 1 and error 0.025: %s" % (e1,))
    check(abs(e2[2] - 0.000625) < 1e-12 and e2[3] == "Richardson, p = 2.00",
          "convergence: 1 + h^2 has order 2 and error 0.000625: %s" % (e2,))
    e3 = cv.estimate({0.1: 1.0, 0.05: 1.2, 0.025: 1.1})
    check(abs(e3[2] - 0.1) < 1e-12 and e3[3] == "last change", "convergence: not monotone: the last change: %s" % (e3,))
    check(cv.estimate({0.05: 2.0})[2] is None, "convergence: one resolution has no error estimate")
    try:
        cv.estimate({0.1: 1.0, 0.025: 1.0})
        check(False, "convergence: resolutions that do not halve: no error")
    except ValueError:
        check(True, "convergence: resolutions that do not halve are refused")
    # N45 at three dp; H45_r1 the same rocks at three (effect -1.2, -0.6, -0.4: order 1.585,
    # error 0.2 / (3 - 1) = 0.1); H45_r2 at the finest only (-0.5); H45 on the grid at two.
    rows = []
    for dp, n, r1 in ((0.1, 3.0, 1.8), (0.05, 3.0, 2.4), (0.025, 3.0, 2.6)):
        rows.append(dict(scheme="N", angle_deg="45", dp=dp, seed="", rock_stress="none", P1w_R=n))
        rows.append(dict(scheme="H", angle_deg="45", dp=dp, seed="1", rock_stress="skin", P1w_R=r1))
    rows.append(dict(scheme="H", angle_deg="45.0", dp=0.025, seed="2", rock_stress="skin", P1w_R=2.5))
    for dp, g in ((0.1, 1.0), (0.05, 2.9)):
        rows.append(dict(scheme="H", angle_deg="45", dp=dp, seed="", rock_stress="skin", P1w_R=g))
    v = {g["dp"]: g for g in cv.verdicts(rows, "P1w_R")}
    f = v[0.025]
    check(f["n"] == 2 and abs(f["effect"] + 0.45) < 1e-12 and abs(f["spread"] - 0.1 / 2 ** 0.5) < 1e-12
          and abs(f["error"] - 0.1) < 1e-12 and f["verdict"] == "resolved",
          "convergence: at dp 0.025 two placements, -0.45 +- 0.071, error 0.1 (r1 only): resolved: %s" % f)
    m = v[0.05]
    check(m["n"] == 2 and abs(m["error"] - 0.6) < 1e-12 and m["verdict"] == "not resolved",
          "convergence: at dp 0.05 the error is r1's last change, 0.6, not the grid's: %s" % m)
    check(v[0.1]["verdict"] == "unknown", "convergence: the coarsest dp has no error estimate")
    # One placement at the finest dp: its spread is the one of dp 0.05 (r1 -0.6 and the grid
    # -0.1: sd 0.354), so -0.4 against 0.1 + 0.354 is not resolved.
    one = {g["dp"]: g for g in cv.verdicts([r for r in rows if r["seed"] != "2"], "P1w_R")}[0.025]
    check(one["n"] == 1 and one["spread_dp"] == 0.05 and abs(one["spread"] - 0.5 / 2 ** 0.5) < 1e-12
          and one["verdict"] == "not resolved",
          "convergence: one placement takes the spread of the nearest coarser dp with two: %s" % one)
    lone = [r for r in rows if r["seed"] == "1" or r["scheme"] == "N"]
    check({g["dp"]: g for g in cv.verdicts(lone, "P1w_R")}[0.025]["verdict"] == "unknown (no spread)",
          "convergence: one placement at every dp: no spread, no verdict")
    # Without N at the finest dp: no effect there, unless the coarser N stands in for it.
    no_fine_n = [r for r in rows if not (r["scheme"] == "N" and r["dp"] == 0.025)]
    check(0.025 not in {g["dp"] for g in cv.verdicts(no_fine_n, "P1w_R")},
          "convergence: no N at a dp, no effect there")
    fb = {g["dp"]: g for g in cv.verdicts(no_fine_n, "P1w_R", fallback=True)}
    check(fb[0.025]["n_dp"] == 0.05 and abs(fb[0.025]["effect"] + 0.45) < 1e-12 and fb[0.05]["n_dp"] == 0.05,
          "convergence: with fallback the finest coarser N stands in, and says its dp: %s" % fb[0.025])
    csv_path = os.path.join(work, "conv.csv")
    with open(csv_path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=["scheme", "angle_deg", "dp", "seed", "rock_stress", "P1w_R"])
        w.writeheader()
        w.writerows(rows)
    tool = os.path.join(os.path.dirname(XML_CASES), "tools", "study_convergence.py")
    env = dict(os.environ, PYTHONPATH=os.path.join(os.path.dirname(XML_CASES), "tools"))
    out = subprocess.run([sys.executable, tool, csv_path, "--measures", "P1w_R"], capture_output=True, text=True,
                         env=env)
    check(out.returncode == 0 and "| H45_r1 (skin) | 1.800 | 2.400 | 2.600 | 0.100 (4 %) | Richardson, p = 1.58 |"
          in out.stdout and "| H | 45 | skin | 0.025 | 2 | -0.450 | -15 % | 0.071 | 0.100 | resolved |" in out.stdout,
          "study_convergence.py: the tables of the made-up rows")
    # A standing slope: N slides no area, so the effect has no ratio against N ("–").
    zero = os.path.join(work, "conv_zero.csv")
    with open(zero, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=["scheme", "angle_deg", "dp", "seed", "rock_stress", "displaced_area_m2"])
        w.writeheader()
        for dp in (0.1, 0.05):
            w.writerow(dict(scheme="N", angle_deg="25", dp=dp, seed="", rock_stress="none", displaced_area_m2=0))
            w.writerow(dict(scheme="H", angle_deg="25", dp=dp, seed="", rock_stress="skin", displaced_area_m2=0.5))
    out = subprocess.run([sys.executable, tool, zero, "--measures", "displaced_area_m2", "--effect",
                          "displaced_area_m2"], capture_output=True, text=True, env=env)
    check(out.returncode == 0 and "| H | 25 | skin | 0.05 | 1 | +0.500 | – |" in out.stdout,
          "study_convergence.py: an N value of 0 gives no ratio, not a crash: %s" % (out.stderr.strip()[-200:]))
    bad = os.path.join(work, "conv_bad.csv")
    open(bad, "w").write("scheme,angle_deg,dp,P1w_R\nN,45,0.1,x\n")
    out = subprocess.run([sys.executable, tool, bad, "--measures", "P1w_R"], capture_output=True, text=True, env=env)
    check(out.returncode == 1 and out.stderr.strip().count("\n") == 0 and "conv_bad.csv: line 2: P1w_R" in out.stderr,
          "study_convergence.py: a bad number is one line naming file, line and column: %s" % out.stderr.strip())


def upper_bound_checks(check, talus, work):
    """The upper-bound check's schemes: each case generates, and each control is what it says
    (S: the squares filled with a second, strong soil; H: every rock held by a motion)."""
    import xml.etree.ElementTree as ET
    from talus_tools.tcases import upper_bound
    out = os.path.join(work, "ub")
    os.makedirs(out)
    n = len(upper_bound.rocks())
    for scheme in upper_bound.SCHEMES:
        open(os.path.join(out, scheme + ".xml"), "w").write(upper_bound.scheme_xml(scheme, 0.25))
        r = subprocess.run([talus, "gencase", os.path.join(out, scheme + ".xml"), os.path.join(out, scheme), "--force"],
                           capture_output=True, text=True)
        check(r.returncode == 0, "upper_bound: scheme %s generates (%s)" % (scheme, r.stderr.strip()[-200:]))
    s = ET.parse(os.path.join(out, "S.xml")).getroot()
    strong = [e for e in s.iter("soil") if e.get("name") == "strong"]
    check(len(strong) == 1 and strong[0].get("c") == upper_bound.STRONG_C
          and len([b for b in s.iter("box") if b.get("material") == "strong"]) == n,
          "upper_bound: S fills the %d squares with soil of c = %s Pa" % (n, upper_bound.STRONG_C))
    h = ET.parse(os.path.join(out, "H.xml")).getroot()
    held = [b for b in h.iter("body") if b.get("start") == "1e9"]
    check(len(held) == n and {b.get("name") for b in held} == {"r%d" % k for k in range(n)},
          "upper_bound: H holds each of the %d rocks by a motion that never starts" % n)


def bands_checks(check, work):
    """tools/study_bands.py on made-up rows with known ensemble statistics."""
    path = os.path.join(work, "bands.csv")
    rows = [dict(scheme="N", angle_deg="45", dp="0.05", seed="", rock_stress="none", P1w_R="3.0"),
            dict(scheme="H", angle_deg="45", dp="0.05", seed="", rock_stress="skin", P1w_R="2.4"),
            dict(scheme="H", angle_deg="45", dp="0.05", seed="", rock_stress="adami", P1w_R="3.1")]
    rows += [dict(scheme="H", angle_deg="45", dp="0.05", seed=str(k + 1), rock_stress="skin", P1w_R=v)
             for k, v in enumerate(("2.0", "2.2", "2.6"))]
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    tool = os.path.join(os.path.dirname(XML_CASES), "tools", "study_bands.py")
    env = dict(os.environ, PYTHONPATH=os.path.join(os.path.dirname(XML_CASES), "tools"))
    png = os.path.join(work, "bands.png")
    out = subprocess.run([sys.executable, tool, path, "--measures", "P1w_R", "--out", png], capture_output=True,
                         text=True, env=env)
    # The three seeds: mean 2.2667, sample sd 0.3055, range 2.0-2.6; the adami grid run left out.
    check(out.returncode == 0 and "| P1w_R | H | 45 | 0.05 | random | 3 | 2.267 | 0.306 | 2.000 | 2.600 |" in out.stdout
          and "| P1w_R | H | 45 | 0.05 | grid | 1 | 2.400 |" in out.stdout and "3.100" not in out.stdout
          and os.path.getsize(png) > 0,
          "study_bands.py: the grid run, the seeds' mean, sd and range, adami left out, the figure: %s%s"
          % (out.stdout[-300:], out.stderr))
    # Fig. 7 from a made-up series: N on the grid and two seeds of H, at 0 and 0.05 s.
    series = os.path.join(work, "series.csv")
    with open(series, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["case", "scheme", "angle_deg", "dp", "seed", "rock_stress", "time_s", "P1_R"])
        for case, scheme, seed, rs, r in (("N45", "N", "", "none", 1.0), ("H45_r1", "H", "1", "skin", 0.6),
                                          ("H45_r2", "H", "2", "skin", 0.8)):
            w.writerows([[case, scheme, "45", "0.05", seed, rs, t, r * t] for t in (0, 0.05)])
    png7 = os.path.join(work, "bands7.png")
    out = subprocess.run([sys.executable, tool, path, "--measures", "P1w_R", "--out", png, "--series", series,
                          "--angles", "45", "--out7", png7], capture_output=True, text=True, env=env)
    check(out.returncode == 0 and os.path.getsize(png7) > 0, "study_bands.py --series: Fig. 7 written: %s" % out.stderr)
    # tools/study_ensemble.py: the same rows reduced again, every measure of the study's list.
    full = os.path.join(work, "measures_full.csv")
    from talus_tools import ensemble as ens
    with open(full, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=["case", "scheme", "angle_deg", "dp", "seed", "placement", "rock_stress"]
                           + list(ens.STUDY_MEASURES))
        w.writeheader()
        for k, v in enumerate((2.0, 2.2, 2.6)):
            w.writerow(dict(case="H45_r%d" % (k + 1), scheme="H", angle_deg="45", dp="0.05", seed=str(k + 1),
                            placement="random", rock_stress="skin", **{m: v for m in ens.STUDY_MEASURES}))
    etool = os.path.join(os.path.dirname(XML_CASES), "tools", "study_ensemble.py")
    ens_out = os.path.join(work, "ens.csv")
    out = subprocess.run([sys.executable, etool, full, "--out", ens_out], capture_output=True, text=True, env=env)
    g = list(csv.DictReader(open(ens_out))) if out.returncode == 0 else []
    check(len(g) == 1 and g[0]["n"] == "3" and g[0]["members"] == "H45_r1 H45_r2 H45_r3"
          and abs(float(g[0]["slip_depth_m_mean"]) - 6.8 / 3) < 1e-5 and abs(float(g[0]["P1w_R_sd"]) - 0.305505) < 1e-6,
          "study_ensemble.py: three seeds reduced to n, members, mean and sd: %s %s" % (g, out.stderr))
    out = subprocess.run([sys.executable, etool, full, full, "--out", ens_out], capture_output=True, text=True, env=env)
    check(out.returncode == 1 and "twice" in out.stderr and out.stderr.strip().count("\n") == 0,
          "study_ensemble.py: a run in the tables twice is one line: %s" % out.stderr.strip())
    out = subprocess.run([sys.executable, tool, path, "--measures", "P9_R", "--out", png], capture_output=True,
                         text=True, env=env)
    check(out.returncode == 1 and out.stderr.strip().count("\n") == 0 and "bands.csv: line 1" in out.stderr
          and "P9_R" in out.stderr, "study_bands.py: a missing column is one line: %s" % out.stderr.strip())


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
        slope_measures_checks(check, work)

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
        open(os.path.join(bad, "study_cases.csv"), "w").write("name,angle\nN45,45\n")
        for what, call, name in (("missing folder", lambda: snapshots.numbered(os.path.join(work, "none")), "none"),
                                 ("malformed run.json", lambda: run_summary.read(bad), "run.json"),
                                 ("not a probe CSV", lambda: probes.read(os.path.join(bad, "p.csv")), "p.csv"),
                                 ("no study case list", lambda: study_list.read(work), "study_cases.csv"),
                                 ("not a study case list", lambda: study_list.read(bad), "study_cases.csv")):
            try:
                call()
                check(False, "%s: no ReadError" % what)
            except ReadError as e:
                check(name in str(e) and "\n" not in str(e), "%s: %s" % (what, e))
        upper_bound_checks(check, talus, work)
        ensemble_checks(check)
        convergence_checks(check, work)
        bands_checks(check, work)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print("talus_tools readers: %s" % ("ok" if not failed else "%d failed" % len(failed)))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

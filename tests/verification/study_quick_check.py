#!/usr/bin/env python3
"""The slope study's quick mode: the whole pipeline at dp 0.1 m to t = 0.1 s:
tools/study_cases.py --quick, `talus sweep` with 2 workers, tools/study_figures.py. Checks that
every case finished, that the results table has a row per case and every figure was written,
and one physical property that holds already at 0.1 s: in each scheme the slope top (P1) moves
more the steeper the slope (the elastic response to gravity; the failure itself needs the full
study). Also, from the case files alone: in all 27 cases at dp 0.1 and 0.05 m, no probe lies
within 0.1 m of a rock (tools/study_cases.py, PROBE_GAP), so every probe follows soil; and the
random placement (--seeds) on S and H at 40 and 45 deg: the same rocks at dp 0.1 and 0.05 m for
one seed, other rocks for another, the clearance between rocks, the cover, the probe gaps; and
the ensemble path: two seeds of H45 run, measured and reduced to a mean and a spread
(tools/study_measures.py's study_ensemble.csv).

--angles A,B,...: only those slope angles, each with the three schemes (3 x the number of angles
cases); without it all 27 cases. CTest runs 25 and 45 deg in the release build (6 cases, every
figure drawn); the sanitizer preset leaves it out. The other angles take the same code paths:
all 27 took 247 s of the release run.

  study_quick_check.py TALUS_EXE [--keep DIR] [--angles 25,45]
"""
import csv
import glob
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))


def probe_gaps(case_file):
    """(probe, gap in m) for each probe of a study case: the least distance from its position to
    a rock's square along x or y (negative inside a rock); no rocks: none."""
    text = open(case_file).read()
    boxes = [tuple(map(float, m)) for m in
             re.findall(r'material="rock" name="r\d+" min="([-\d.]+) ([-\d.]+)" max="([-\d.]+) ([-\d.]+)"', text)]
    out = []
    for name, px, py in re.findall(r'<material name="(P\d)" pos="([-\d.]+) ([-\d.]+)"', text):
        px, py = float(px), float(py)

        def gap(b):
            x0, y0, x1, y1 = b
            dx, dy = max(x0 - px, 0, px - x1), max(y0 - py, 0, py - y1)
            return max(dx, dy) if dx or dy else -min(px - x0, x1 - px, py - y0, y1 - py)
        if boxes:
            out.append((name, min(gap(b) for b in boxes)))
    return out


def probes_in_soil(work):
    """The 27 cases at both resolutions of the study (dp 0.1 and 0.05 m): no probe within
    PROBE_GAP (0.1 m) of a rock, so that each follows soil."""
    problems = []
    for dp in ("0.1", "0.05"):
        d = os.path.join(work, "gaps_dp" + dp)
        subprocess.run([sys.executable, os.path.join(ROOT, "tools", "study_cases.py"), d, "--dp", dp,
                        "--allow-small-rocks"], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for f in sorted(glob.glob(os.path.join(d, "*.xml"))):
            for name, g in probe_gaps(f):
                if g < 0.1 - 1e-9:
                    problems.append(f"dp {dp}, {os.path.basename(f)}: {name} {g:.3f} m from a rock (< 0.1 m)")
    return problems


def rock_boxes(case_file):
    return [tuple(map(float, m)) for m in re.findall(
        r'material="rock" name="r\d+" min="([-\d.]+) ([-\d.]+)" max="([-\d.]+) ([-\d.]+)"', open(case_file).read())]


def random_placement(work):
    """Rocks placed at random (--seeds): a seed gives the same rocks at dp 0.1 and 0.05 m, two
    seeds give different ones; every two rocks keep MIN_GAP = 0.5 rock sizes of soil between
    them (along x or y); the rocks cover 15.6 % of the slope body to within one rock; no probe
    lies within 0.1 m of a rock. S and H at 40 and 45 deg, seeds 1 and 2."""
    problems = []
    layouts = {}
    for dp in ("0.1", "0.05"):
        d = os.path.join(work, "random_dp" + dp)
        subprocess.run([sys.executable, os.path.join(ROOT, "tools", "study_cases.py"), d, "--dp", dp, "--schemes",
                        "S,H", "--angles", "40,45", "--seeds", "1,2", "--allow-small-rocks"], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for row in csv.DictReader(open(os.path.join(d, "study_cases.csv"))):
            f = os.path.join(d, row["case"] + ".xml")
            boxes = rock_boxes(f)
            layouts.setdefault(row["case"], []).append(boxes)
            a = boxes[0][2] - boxes[0][0]
            theta = float(row["angle_deg"])
            area = 0.5 * (20 + 12 / np.tan(np.radians(theta))) * 12
            if abs(len(boxes) * a * a / area - 0.156) > a * a / area + 1e-9:
                problems.append(f"dp {dp}, {row['case']}: cover {len(boxes) * a * a / area:.4f}, not 0.156")
            c = np.array([((b[0] + b[2]) / 2, (b[1] + b[3]) / 2) for b in boxes])
            d_inf = np.maximum(np.abs(c[:, None, 0] - c[None, :, 0]), np.abs(c[:, None, 1] - c[None, :, 1]))
            np.fill_diagonal(d_inf, np.inf)
            if d_inf.min() < 1.5 * a - 1e-9:
                problems.append(f"dp {dp}, {row['case']}: two rocks {d_inf.min() - a:.3f} m apart (< {0.5 * a:g} m)")
            for name, g in probe_gaps(f):
                if g < 0.1 - 1e-9:
                    problems.append(f"dp {dp}, {row['case']}: {name} {g:.3f} m from a rock (< 0.1 m)")
    for case, (l1, l2) in layouts.items():
        if l1 != l2:
            problems.append(f"{case}: the rocks differ between dp 0.1 and 0.05 m")
    for base in ("S40", "S45", "H40", "H45"):
        if layouts[base + "_r1"][0] == layouts[base + "_r2"][0]:
            problems.append(f"{base}: seeds 1 and 2 give the same rocks")
    return problems


def ensemble_path(talus, work):
    """Two seeds of one scheme at one angle (H45_r1, H45_r2, quick mode) through the ensemble
    path: talus sweep, tools/study_measures.py, its study_ensemble.csv. The ensemble's row has
    n = 2, both members, and the mean, sample standard deviation (|a - b| / sqrt 2), min and max
    of the two runs' P1w_R to 1e-5 m (the CSV's 6 digits); the two runs differ (other rocks).
    Its --series table has each run at t = 0, 0.05 and 0.1 s, its last P1_R that of the
    measures table, and tools/study_bands.py draws Figs. 7 and 8 from the two tables."""
    cases, out = os.path.join(work, "ens_cases"), os.path.join(work, "ens_out")
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "study_cases.py"), cases, "--quick", "--schemes", "H",
                    "--angles", "45", "--seeds", "1,2"], check=True, stdout=subprocess.DEVNULL)
    r = subprocess.run([talus, "sweep", cases, "--out", out, "--workers", "2", "--threads", "1", "--quiet"])
    if r.returncode:
        return [f"ensemble: talus sweep exited {r.returncode}"]
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "tools"))
    series = os.path.join(out, "study_series.csv")
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "study_measures.py"), cases, out, "--time", "0.1",
                    "--series", series], check=True, stdout=subprocess.DEVNULL, env=env)
    runs = {x["case"]: x for x in csv.DictReader(open(os.path.join(out, "study_measures.csv")))}
    groups = list(csv.DictReader(open(os.path.join(out, "study_ensemble.csv"))))
    problems = []
    if sorted(runs) != ["H45_r1", "H45_r2"] or any(x["placement"] != "random" for x in runs.values()):
        return [f"ensemble: study_measures.csv has {sorted(runs)}, not H45_r1 and H45_r2 placed at random"]
    if len(groups) != 1 or groups[0]["n"] != "2" or groups[0]["members"] != "H45_r1 H45_r2":
        return [f"ensemble: study_ensemble.csv has {[(g['scheme'], g['n'], g['members']) for g in groups]}"]
    a, b = (float(runs[c]["P1w_R"]) for c in ("H45_r1", "H45_r2"))
    g = groups[0]
    want = {"mean": (a + b) / 2, "sd": abs(a - b) / np.sqrt(2), "min": min(a, b), "max": max(a, b)}
    for k, v in want.items():
        if abs(float(g["P1w_R_" + k]) - v) > 1e-5:
            problems.append(f"ensemble: P1w_R_{k} {g['P1w_R_' + k]}, the two runs give {v:.6g}")
    if a == b:
        problems.append("ensemble: seeds 1 and 2 give the same P1w_R")
    ser = list(csv.DictReader(open(series)))
    for c in ("H45_r1", "H45_r2"):
        mine = [x for x in ser if x["case"] == c]
        if [round(float(x["time_s"]), 6) for x in mine] != [0.0, 0.05, 0.1]:
            problems.append(f"series: {c} at {[x['time_s'] for x in mine]}, not 0, 0.05 and 0.1 s")
        elif abs(float(mine[-1]["P1_R"]) - float(runs[c]["P1_R"])) > 1e-9:
            problems.append(f"series: {c}'s P1_R at 0.1 s {mine[-1]['P1_R']}, the measures {runs[c]['P1_R']}")
    figs = [os.path.join(out, "fig8b.png"), os.path.join(out, "fig7b.png")]
    r = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "study_bands.py"),
                        os.path.join(out, "study_measures.csv"), "--out", figs[0], "--series", series, "--angles", "45",
                        "--out7", figs[1]], stdout=subprocess.DEVNULL, env=env)
    if r.returncode or not all(os.path.getsize(f) > 0 for f in figs if os.path.exists(f)) or \
            not all(os.path.exists(f) for f in figs):
        problems.append(f"study_bands.py exited {r.returncode} or wrote no figure")
    return problems


def main():
    talus = sys.argv[1]
    work = sys.argv[sys.argv.index("--keep") + 1] if "--keep" in sys.argv else tempfile.mkdtemp(prefix="talus_study_")
    cases, out = os.path.join(work, "cases"), os.path.join(work, "out")
    angles = sys.argv[sys.argv.index("--angles") + 1] if "--angles" in sys.argv else None
    ncases = 3 * len(angles.split(",")) if angles else 27
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "study_cases.py"), cases, "--quick"]
                   + (["--angles", angles] if angles else []), check=True, stdout=subprocess.DEVNULL)
    r = subprocess.run([talus, "sweep", cases, "--out", out, "--workers", "2", "--threads", "1", "--quiet"])
    problems = [] if r.returncode == 0 else [f"talus sweep exited {r.returncode}"]
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "study_figures.py"), cases, out, "--time", "5"],
                   check=True, stdout=subprocess.DEVNULL)
    rows = list(csv.DictReader(open(os.path.join(out, "study_results.csv"))))
    if len(rows) != ncases:
        problems.append(f"study_results.csv has {len(rows)} rows, not {ncases}")
    unfinished = [x["case"] for x in rows if x["finished"] != "1"]
    if unfinished:
        problems.append("not finished: " + ", ".join(unfinished))
    # Every finished case carries its cost from run.json.
    no_cost = [x["case"] for x in rows
               if not (x["wall_s"] and float(x["wall_s"]) > 0 and float(x["particle_steps_per_s"]) > 0
                       and int(x["steps"]) > 0 and int(x["particles"]) > 0)]
    if no_cost:
        problems.append("no cost (wall_s, particle_steps_per_s) for: " + ", ".join(no_cost))
    for f in ("fig6_velocity.png", "fig7_p1_time.png", "fig8_r_angle.png", "geometry.png"):
        if not os.path.getsize(os.path.join(out, f)) > 10000:
            problems.append(f"{f} missing or empty")
    problems += probes_in_soil(work)
    problems += random_placement(work)
    problems += ensemble_path(talus, work)
    for s in "NSH":
        r1 = [float(x["P1_R"]) for x in sorted((x for x in rows if x["scheme"] == s), key=lambda x: float(x["angle_deg"]))]
        if any(b < a for a, b in zip(r1, r1[1:])):
            problems.append(f"scheme {s}: P1 displacement does not grow with the angle: {r1}")
    print(f"study quick mode: {ncases} cases, " + ("all finished, table and figures written, P1 grows with the angle, "
                                                   "the ensemble of two seeds reduced"
                                           if not problems else "; ".join(problems)))
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()

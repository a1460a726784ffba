"""Ensemble statistics of the slope study: the runs of one scheme, angle and resolution that
differ only in where the rocks are (seeds of tools/study_cases.py --seeds), reduced to a mean
and a spread per measure.

  from talus_tools import ensemble
  groups = ensemble.reduce(rows, ("scheme", "angle_deg", "dp", "placement"), ("P1w_R", "P2w_R"))

The spread is the sample standard deviation (n - 1 in the denominator): with the 5 seeds per
failing angle and 3 per stable one that the study runs it estimates the scatter of one
placement about the ensemble's mean; the range (min, max) is given beside it. A group of one
run has spread 0 and says so by its n. numpy and csv only.
"""
import csv
import math

import numpy as np

# The statistics written per measure, in this order: NAME_mean, NAME_sd, NAME_min, NAME_max.
STATS = ("mean", "sd", "min", "max")
# The slope study's ensembles (study_ensemble.csv): the runs of one scheme, angle, dp,
# placement and coupling, and the measures each is reduced to.
STUDY_KEYS = ("scheme", "angle_deg", "dp", "placement", "rock_stress")
STUDY_MEASURES = ("P1w_R", "P2w_R", "runout_m", "front_advance_m", "displaced_area_m2", "slip_depth_m",
                  "P1_R", "P2_R")


def placement(seed):
    """The placement a study case list gives a run: "grid" without a seed, "random" with one."""
    return "grid" if seed in (None, "") else "random"


def stats(values):
    """(mean, sample standard deviation, min, max) of a list of numbers; sd 0 for one value.
    NaN values are left out; none left gives NaN for all four."""
    v = np.array([x for x in values if not math.isnan(x)], dtype=float)
    if v.size == 0:
        return (math.nan,) * 4
    sd = float(v.std(ddof=1)) if v.size > 1 else 0.0
    return float(v.mean()), sd, float(v.min()), float(v.max())


def reduce(rows, keys, measures):
    """Groups rows (dicts) by the values of keys, in the order each group first appears, and
    returns one dict per group: the keys' values, "n" (the runs), "members" (their "case"
    values joined by spaces) and, per measure m, m_mean, m_sd, m_min and m_max of float(row[m])."""
    groups, order = {}, []
    for r in rows:
        k = tuple(r[key] for key in keys)
        if k not in groups:
            groups[k] = []
            order.append(k)
        groups[k].append(r)
    out = []
    for k in order:
        members = groups[k]
        g = dict(zip(keys, k))
        g["n"] = len(members)
        g["members"] = " ".join(str(r.get("case", "")) for r in members)
        for m in measures:
            for name, value in zip(STATS, stats([float(r[m]) for r in members])):
                g["%s_%s" % (m, name)] = value
        out.append(g)
    return out


def columns(keys, measures):
    """The header of a table of reduce()'s groups."""
    return list(keys) + ["n", "members"] + ["%s_%s" % (m, s) for m in measures for s in STATS]


def write_study_table(rows, path):
    """Writes the study's ensembles of rows (dicts of a measures table) to path as CSV (counts
    as integers, the statistics to 6 significant digits, as the measures table has them);
    returns the groups."""
    def fmt(v):
        return "%d" % v if isinstance(v, int) else "%.6g" % v
    groups = reduce(rows, STUDY_KEYS, STUDY_MEASURES)
    cols = columns(STUDY_KEYS, STUDY_MEASURES)
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(cols)
        for g in groups:
            w.writerow([g[k] if isinstance(g[k], str) else fmt(g[k]) for k in cols])
    return groups

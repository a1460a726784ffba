#!/usr/bin/env python3
"""T-Case 1 (granular column collapse, Bui et al. 2008): compare a Talus run with the experiment.

Reads OUTDIR/run.json (dp) and the snapshots OUTDIR/parts/part_NNNN.h5 (group /soil), by default
the last one, and the experiment's final free surface and failure line (reference/).
Prints, with units:

  deposit surface  h(x) in columns [k dp, (k+1) dp): the highest particle centre + dp/2 (0 where
                   a column is empty)
  run-out          the first x, scanning from the wall at x = 0, where the deposit is thinner
                   than 2 mm; reference 0.43 m. The thickness is the particles' area per unit
                   length over a window 10 mm wide centred on x (n dp^2 / 10 mm): the top of
                   single columns, h(x), would stop at the first gap between particles in the
                   thin tail, and a 2 mm threshold on h means a different number of particle
                   layers at each dp. Also the tip: the largest x of any particle + dp/2
  wall height      h(dp/2), the first column; reference 0.099 m
  surface RMS      RMS of h(x) - y_ref at the reference points, h linearly interpolated between
                   column centres
  failure line     a particle has moved if |disp| > 1 mm. In each column of width dp over the
                   initial column (0 <= x0 < 0.2 m, x0 = pos - disp) the static region reaches the
                   highest initial position of an unmoved particle + dp/2. A least-squares line
                   y = a x + b through those tops with 0.01 < y < 0.09 m gives the angle to the
                   floor and where it meets it. The same fit to the experimental points gives
                   34.8 deg, so the two angles compare like for like
  deposit area     area under the surface h(x) at the reference x (trapezoids, 0 to 0.442 m),
                   against the initial 0.02 m^2 and the same area under the measured surface
                   (+1.5 %): a non-dilatant flow (psi = 0) keeps the volume, like the experiment
  kinetic energy   0.5 sum m |v|^2 (J per metre of depth) at the snapshot; over all snapshots, the
                   first snapshot time from which it stays below 1e-3 of its maximum
  still check      the largest particle displacement between the snapshot at 1 s and the one
                   analysed (particles matched by id), for runs that go on past 1 s
  history          (--history) run-out, tip, wall height, RMS, area, failure line and kinetic
                   energy of every snapshot, to see when the failure line forms and how it moves

  python3 -m talus_tools.tcases.tcase1 out/tcase1_E084
  python3 -m talus_tools.tcases.tcase1 out/tcase1_E084 --json out/tcase1_E084/tcase1.json --png out/tcase1_E084/tcase1.png
  python3 -m talus_tools.tcases.tcase1 out/tcase1_E084 --snapshot 10
  python3 -m talus_tools.tcases.tcase1 out/tcase1_E084 --history --history-png out/tcase1_E084/history.png

As a module: analyse(outdir) returns the figures as a dict (the JSON written by --json) and
plot(outdir, result, png) draws the figure. Errors raise AnalysisError; the CLI prints them as
one line and exits with status 1.
"""
import argparse
import json
import math
import os
import sys

import h5py
import numpy as np

from talus_tools import run_summary, snapshots
from talus_tools.errors import ReadError
from talus_tools.paths import REFERENCE

DEFAULT_SURFACE_REF = os.path.join(REFERENCE, "bui2008_collapse_surface.csv")
DEFAULT_FAILURE_REF = os.path.join(REFERENCE, "bui2008_collapse_failure_line.csv")

# Experiment (Bui et al. 2008) and the definitions above. SI units.
COLUMN_LENGTH = 0.2          # m, initial column, against the wall at x = 0
COLUMN_HEIGHT = 0.1          # m
REF_RUNOUT = 0.43            # m, where the experimental deposit is 2 mm thick
REF_WALL_HEIGHT = 0.099      # m
THIN = 0.002                 # m, a deposit thinner than this has ended
RUNOUT_WINDOW = 0.01         # m, width over which the deposit thickness is averaged
MOVED = 0.001                # m, a particle displaced more than this has moved
FIT_YMIN, FIT_YMAX = 0.01, 0.09   # m, failure-line fit window
KE_SETTLED = 1e-3            # fraction of the maximum kinetic energy
STILL_FROM = 1.0             # s, start of the "deposit stays still" check
TIME_TOL = 1e-6              # s, when matching a snapshot time


class AnalysisError(ReadError):
    """A problem with the input (missing directory, snapshot, group or dataset)."""


# ---------------------------------------------------------------------------------------------
# Input

def read_dp(outdir):
    """dp [m] from run.json, else from the case.h5 root attribute (a run that has not ended)."""
    if os.path.isfile(run_summary.path_of(outdir)):
        return float(run_summary.read(outdir)["case"]["dp"])
    case = os.path.join(outdir, "case.h5")
    if os.path.isfile(case):
        with h5py.File(case, "r") as f:
            if "dp" in f.attrs:
                return float(f.attrs["dp"])
    raise AnalysisError(f"{outdir}: no run.json and no case.h5 with a dp attribute")


def read_soil(path, columns=("pos", "vel", "disp", "eps_p", "mass", "id")):
    """The /soil columns of one snapshot, plus its time [s] and step."""
    return snapshots.read_group(path, "soil", columns)


def read_reference(path):
    """(n x 2) x, y from a reference CSV (comment lines start with #, header 'x,y')."""
    if not os.path.isfile(path):
        raise AnalysisError(f"{path}: reference file not found (see --surface-ref / --failure-ref)")
    with open(path) as f:
        rows = [l for l in f if l.strip() and not l.lstrip().startswith("#") and not l.lstrip().startswith("x")]
    data = np.loadtxt(rows, delimiter=",", ndmin=2)
    if data.shape[1] != 2 or len(data) < 2:
        raise AnalysisError(f"{path}: expected at least two x,y rows")
    return data


# ---------------------------------------------------------------------------------------------
# Measures (pure functions of arrays)

def deposit_surface(x, y, dp, xmax):
    """Column centres and h(x) for columns [k dp, (k+1) dp), k = 0 .. covering [0, xmax].

    Particles with x < 0 (inside the back wall) count in the first column."""
    ncol = max(int(math.ceil(xmax / dp - 1e-9)), 1)
    k = np.clip(np.floor(x / dp).astype(np.int64), 0, None)
    if len(k) and k.max() >= ncol:
        ncol = int(k.max()) + 1
    h = np.zeros(ncol)
    np.maximum.at(h, k, y + dp / 2)
    centres = (np.arange(ncol) + 0.5) * dp
    return centres, h


def runout(x, dp, thin=THIN, window=RUNOUT_WINDOW):
    """First window centre [m], in steps of dp from the wall, where the deposit thickness
    (particle area n dp^2 per window width) is below thin."""
    xs = np.sort(x)
    for c in np.arange(0.5 * dp, xs[-1] + window, dp):
        n = np.searchsorted(xs, c + window / 2) - np.searchsorted(xs, c - window / 2)
        if n * dp * dp / window < thin:
            return float(c)
    return float(xs[-1] + dp / 2)


def surface_rms(centres, h, ref):
    """RMS [m] of h interpolated at the reference x minus the reference y."""
    sim = np.interp(ref[:, 0], centres, h)
    return float(np.sqrt(np.mean((sim - ref[:, 1]) ** 2))), sim


def static_tops(pos, disp, dp, length=COLUMN_LENGTH, moved=MOVED):
    """Column centres over 0 <= x0 < length and the top of the static (unmoved) region in each:
    the highest initial y of a particle with |disp| <= moved, + dp/2 (0 where none is unmoved)."""
    x0 = pos[:, 0] - disp[:, 0]
    y0 = pos[:, 1] - disp[:, 1]
    ncol = int(round(length / dp))
    still = np.linalg.norm(disp, axis=1) <= moved
    k = np.floor(x0 / dp + 1e-9).astype(np.int64)
    sel = still & (x0 >= 0) & (k < ncol)
    tops = np.zeros(ncol)
    np.maximum.at(tops, k[sel], y0[sel] + dp / 2)
    return (np.arange(ncol) + 0.5) * dp, tops


def fit_failure_line(x, y, ymin=FIT_YMIN, ymax=FIT_YMAX):
    """Least-squares line through the points with ymin < y < ymax.

    Returns dict(angle_deg, floor_x_m, slope, intercept_m, points) or None (fewer than 2 points
    or a line that does not fall towards +x)."""
    sel = (y > ymin) & (y < ymax)
    if sel.sum() < 2 or np.ptp(x[sel]) == 0:
        return None
    a, b = np.polyfit(x[sel], y[sel], 1)
    return {"angle_deg": float(math.degrees(math.atan(-a))),
            "floor_x_m": float(-b / a) if a != 0 else None,
            "slope": float(a), "intercept_m": float(b), "points": int(sel.sum())}


def deposit_area(x, h):
    """Area [m^2 per metre of depth] under the surface h(x) by the trapezoidal rule over the
    points x: the deposit's volume, for the simulated and the measured surface alike."""
    trapezoid = getattr(np, "trapezoid", None) or np.trapz   # numpy >= 2.0 / older
    return float(trapezoid(np.asarray(h, float), np.asarray(x, float)))


def deposit_figures(pos, disp, dp, surf_ref):
    """Shape of the deposit in one snapshot: run-out, tip, surface, wall height, surface RMS,
    deposit area at the reference points, failure line (see the module docstring), with the
    warnings that the columns give."""
    x, y = pos[:, 0], pos[:, 1]
    warnings = []
    tip = float(x.max() + dp / 2)
    centres, h = deposit_surface(x, y, dp, max(tip, surf_ref[:, 0].max()) + dp)
    ntip = int(math.floor(max(x.max(), 0) / dp)) + 1     # columns up to the one of the tip
    empty = np.flatnonzero(h[:ntip] == 0)
    if len(empty):
        warnings.append(f"{len(empty)} empty column(s) between the wall and the tip, the first at "
                        f"x = {empty[0] * dp:.4f} m: the deposit has gaps wider than dp")
    if x.min() < 0 or y.min() < 0:
        warnings.append(f"particles outside the walls: min x = {x.min():.5f} m, min y = {y.min():.5f} m")
    rms, h_at_ref = surface_rms(centres, h, surf_ref)
    fx, ftop = static_tops(pos, disp, dp)
    return {"runout_m": runout(x, dp), "tip_m": tip, "centres": centres, "h": h,
            "wall_height_m": float(h[0]), "surface_rms_m": rms, "h_at_ref": h_at_ref,
            "area_m2": deposit_area(surf_ref[:, 0], h_at_ref),
            "static_x": fx, "static_top": ftop, "failure_line": fit_failure_line(fx, ftop),
            "moved_particles": int((np.linalg.norm(disp, axis=1) > MOVED).sum()),
            "warnings": warnings}


def kinetic_energy(vel, mass):
    """0.5 sum m |v|^2 [J/m in 2D: masses are per metre of depth]."""
    return float(0.5 * np.sum(mass * np.sum(vel * vel, axis=1)))


def settle_time(times, ke, frac=KE_SETTLED):
    """Time of the first snapshot from which KE stays below frac * max(KE); None if the last one
    is not below it (or the energy is zero throughout)."""
    ke = np.asarray(ke)
    kmax = ke.max() if len(ke) else 0.0
    if kmax <= 0:
        return None
    below = ke < frac * kmax
    if not below[-1]:
        return None
    above = np.flatnonzero(~below)
    return float(times[above[-1] + 1]) if len(above) else float(times[0])


def max_displacement_between(a, b):
    """Largest |pos_b - pos_a| [m] over particles (matched by id) present in both snapshots, and the
    number of particles present in only one of them."""
    ia = np.argsort(a["id"])
    ib = np.argsort(b["id"])
    common, ka, kb = np.intersect1d(a["id"][ia], b["id"][ib], assume_unique=True, return_indices=True)
    d = b["pos"][ib[kb]] - a["pos"][ia[ka]]
    unmatched = len(a["id"]) + len(b["id"]) - 2 * len(common)
    return (float(np.linalg.norm(d, axis=1).max()) if len(common) else None), int(unmatched)


# ---------------------------------------------------------------------------------------------
# Analysis of a run

def analyse(outdir, snapshot=None, surface_ref=DEFAULT_SURFACE_REF, failure_ref=DEFAULT_FAILURE_REF,
            still_from=STILL_FROM):
    """All the figures of the module docstring for one snapshot (default: the last) of OUTDIR."""
    snaps = snapshots.numbered(outdir)
    numbers = [n for n, _ in snaps]
    if snapshot is None:
        pick = len(snaps) - 1
    elif snapshot in numbers:
        pick = numbers.index(snapshot)
    else:
        raise AnalysisError(f"{outdir}: no snapshot {snapshot} (have {numbers[0]} .. {numbers[-1]})")
    s = read_soil(snaps[pick][1])
    dp = read_dp(outdir)
    surf_ref = read_reference(surface_ref)
    fail_ref = read_reference(failure_ref)
    pos, disp, vel = s["pos"], s["disp"], s["vel"]
    if len(pos) == 0:
        raise AnalysisError(f"{snaps[pick][1]}: /soil has no particles")
    d = deposit_figures(pos, disp, dp, surf_ref)
    warnings = d["warnings"]
    run, tip, centres, h = d["runout_m"], d["tip_m"], d["centres"], d["h"]
    rms, h_at_ref, fx, ftop, fit = (d["surface_rms_m"], d["h_at_ref"], d["static_x"],
                                    d["static_top"], d["failure_line"])
    ref_fit = fit_failure_line(fail_ref[:, 0], fail_ref[:, 1])
    area_ref = deposit_area(surf_ref[:, 0], surf_ref[:, 1])

    ke = kinetic_energy(vel, s["mass"])
    times, kes = [], []
    by_time = {}
    for n, path in snaps:
        t = read_soil(path, ("vel", "mass")) if n != snaps[pick][0] else s
        times.append(t["time"])
        kes.append(kinetic_energy(t["vel"], t["mass"]))
        by_time[n] = t["time"]
    times = np.array(times)
    kes = np.array(kes)
    if np.any(np.diff(times) <= 0):
        warnings.append("snapshot times do not increase with the snapshot number")
    kmax_i = int(np.argmax(kes))
    t_settle = settle_time(times, kes)

    still = {"from_time_s": still_from, "to_time_s": s["time"], "max_disp_m": None,
             "unmatched_particles": None, "note": None}
    if s["time"] <= still_from + TIME_TOL:
        still["note"] = f"the snapshot analysed is at t = {s['time']:.4g} s, not after {still_from:g} s"
    else:
        at = [n for n, _ in snaps if abs(by_time[n] - still_from) <= TIME_TOL]
        if not at:
            still["note"] = f"no snapshot at t = {still_from:g} s"
        else:
            a = read_soil(dict(snaps)[at[0]], ("pos", "id"))
            still["max_disp_m"], still["unmatched_particles"] = max_displacement_between(a, s)
            still["from_snapshot"] = at[0]

    def rel(v, ref):
        return None if v is None else (v - ref) / ref

    return {
        "outdir": os.path.abspath(outdir),
        "snapshot": snaps[pick][0],
        "time_s": s["time"],
        "step": s["step"],
        "dp_m": dp,
        "soil_particles": int(len(pos)),
        "runout_m": run,
        "runout_ref_m": REF_RUNOUT,
        "runout_error_m": run - REF_RUNOUT,
        "runout_error_rel": rel(run, REF_RUNOUT),
        "tip_m": tip,
        "tip_ref_last_point_m": float(surf_ref[:, 0].max()),
        "wall_height_m": float(h[0]),
        "wall_height_ref_m": REF_WALL_HEIGHT,
        "wall_height_error_rel": rel(float(h[0]), REF_WALL_HEIGHT),
        "surface_rms_m": rms,
        "surface_ref_points": int(len(surf_ref)),
        "failure_line": fit,
        "failure_line_ref": ref_fit,
        "moved_particles": d["moved_particles"],
        "deposit_area_m2": d["area_m2"],
        "deposit_area_ref_m2": area_ref,
        "initial_area_m2": COLUMN_LENGTH * COLUMN_HEIGHT,
        "ke_J_per_m": ke,
        "ke_max_J_per_m": float(kes[kmax_i]),
        "ke_max_time_s": float(times[kmax_i]),
        "ke_settle_fraction": KE_SETTLED,
        "ke_settle_time_s": t_settle,
        "still": still,
        "warnings": warnings,
        "series": {"time_s": times.tolist(), "ke_J_per_m": kes.tolist()},
        "profiles": {
            "surface_x_m": centres.tolist(), "surface_h_m": h.tolist(),
            "surface_ref_x_m": surf_ref[:, 0].tolist(), "surface_ref_y_m": surf_ref[:, 1].tolist(),
            "surface_sim_at_ref_m": h_at_ref.tolist(),
            "static_x_m": fx.tolist(), "static_top_m": ftop.tolist(),
        },
    }


def report(r):
    """The figures of analyse() as text lines."""
    def pct(v):
        return "n/a" if v is None else f"{100 * v:+.1f} %"
    lines = [
        f"T-Case 1: {r['outdir']}, snapshot {r['snapshot']} (t = {r['time_s']:.4g} s, step {r['step']}), "
        f"dp = {r['dp_m']:g} m, {r['soil_particles']} soil particles",
        f"  run-out (< {1000 * THIN:g} mm thick) {r['runout_m']:.4f} m   (reference {REF_RUNOUT} m, "
        f"error {1000 * r['runout_error_m']:+.1f} mm, {pct(r['runout_error_rel'])})",
        f"  tip                  {r['tip_m']:.4f} m   (last reference point {r['tip_ref_last_point_m']:.4f} m)",
        f"  height at the wall   {r['wall_height_m']:.4f} m   (reference {REF_WALL_HEIGHT} m, "
        f"{pct(r['wall_height_error_rel'])})",
        f"  surface RMS          {1000 * r['surface_rms_m']:.2f} mm  (at {r['surface_ref_points']} reference points)",
    ]
    f, fr = r["failure_line"], r["failure_line_ref"]
    if f:
        lines.append(f"  failure line         {f['angle_deg']:.1f} deg to the floor, meets it at x = "
                     f"{f['floor_x_m']:.3f} m   (fit to {f['points']} columns with "
                     f"{FIT_YMIN} < y < {FIT_YMAX} m; {r['moved_particles']} particles moved > {1000 * MOVED:g} mm)")
    else:
        lines.append(f"  failure line         n/a (fewer than 2 static-region tops with {FIT_YMIN} < y < {FIT_YMAX} m)")
    if fr:
        lines.append(f"  failure line, exp.   {fr['angle_deg']:.1f} deg, meets the floor at x = {fr['floor_x_m']:.3f} m"
                     f"   (same fit, {fr['points']} points)")
    a0 = r["initial_area_m2"]
    lines.append(f"  deposit area         {r['deposit_area_m2']:.5f} m^2, initial {pct(r['deposit_area_m2'] / a0 - 1)}   "
                 f"(experiment {r['deposit_area_ref_m2']:.5f} m^2, {pct(r['deposit_area_ref_m2'] / a0 - 1)}; "
                 f"trapezoids at the reference x, 0 to {r['tip_ref_last_point_m']:.3f} m)")
    lines.append(f"  kinetic energy       {r['ke_J_per_m']:.3e} J/m   (max {r['ke_max_J_per_m']:.3e} J/m "
                 f"at t = {r['ke_max_time_s']:.3g} s)")
    ts = r["ke_settle_time_s"]
    lines.append(f"  settled              " + (f"KE < {KE_SETTLED:g} x max from t = {ts:.3g} s on"
                                              if ts is not None else
                                              f"no: KE at the last snapshot is not below {KE_SETTLED:g} x max"))
    st = r["still"]
    if st["max_disp_m"] is not None:
        extra = f", {st['unmatched_particles']} particles not in both" if st["unmatched_particles"] else ""
        lines.append(f"  still check          largest displacement t = {st['from_time_s']:g} -> "
                     f"{st['to_time_s']:.4g} s: {1000 * st['max_disp_m']:.3f} mm{extra}")
    else:
        lines.append(f"  still check          n/a ({st['note']})")
    for w in r["warnings"]:
        lines.append(f"  warning: {w}")
    return lines


def history(outdir, surface_ref=DEFAULT_SURFACE_REF):
    """The deposit figures of every snapshot, in time order: a list of dicts with time_s,
    snapshot, ke_J_per_m, runout_m, tip_m, wall_height_m, surface_rms_m, area_m2,
    failure_angle_deg and failure_floor_x_m (None where no line can be fitted). It shows when
    the failure line forms and how it changes while the deposit settles."""
    snaps = snapshots.numbered(outdir)
    dp = read_dp(outdir)
    surf_ref = read_reference(surface_ref)
    rows = []
    for n, path in snaps:
        s = read_soil(path, ("pos", "vel", "disp", "mass"))
        if len(s["pos"]) == 0:
            raise AnalysisError(f"{path}: /soil has no particles")
        d = deposit_figures(s["pos"], s["disp"], dp, surf_ref)
        f = d["failure_line"]
        rows.append({"snapshot": n, "time_s": s["time"], "ke_J_per_m": kinetic_energy(s["vel"], s["mass"]),
                     "runout_m": d["runout_m"], "tip_m": d["tip_m"], "wall_height_m": d["wall_height_m"],
                     "surface_rms_m": d["surface_rms_m"], "area_m2": d["area_m2"],
                     "failure_angle_deg": f["angle_deg"] if f else None,
                     "failure_floor_x_m": f["floor_x_m"] if f else None})
    return rows


def history_report(rows):
    """history() as a text table."""
    lines = ["  t [s]   KE [J/m]   run-out [m]  tip [m]  wall h [m]  RMS [mm]  area/initial  failure line [deg]  meets floor [m]"]
    a0 = COLUMN_LENGTH * COLUMN_HEIGHT
    for r in rows:
        ang = "   n/a" if r["failure_angle_deg"] is None else f"{r['failure_angle_deg']:6.1f}"
        fx = "  n/a" if r["failure_floor_x_m"] is None else f"{r['failure_floor_x_m']:.3f}"
        lines.append(f"  {r['time_s']:5.3f}  {r['ke_J_per_m']:9.3e}   {r['runout_m']:.4f}     {r['tip_m']:.4f}   "
                     f"{r['wall_height_m']:.4f}    {1000 * r['surface_rms_m']:6.2f}    {r['area_m2'] / a0:6.3f}"
                     f"        {ang}              {fx}")
    return lines


def plot_history(rows, png, failure_ref=DEFAULT_FAILURE_REF):
    """Failure-line angle, run-out and surface RMS against time, with the experiment's final
    values (the failure line by the same fit)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fr = read_reference(failure_ref)
    ref_fit = fit_failure_line(fr[:, 0], fr[:, 1])
    t = np.array([r["time_s"] for r in rows])
    ang = np.array([np.nan if r["failure_angle_deg"] is None else r["failure_angle_deg"] for r in rows])
    fig, ax = plt.subplots(3, 1, figsize=(7, 7), sharex=True, constrained_layout=True)
    ax[0].plot(t, ang, "o-", ms=3, label="Talus")
    if ref_fit:
        ax[0].axhline(ref_fit["angle_deg"], color="tab:red", ls="--",
                      label=f"experiment, final ({ref_fit['angle_deg']:.1f} deg, same fit)")
    ax[0].set_ylabel("failure line [deg]")
    ax[1].plot(t, [r["runout_m"] for r in rows], "o-", ms=3)
    ax[1].axhline(REF_RUNOUT, color="tab:red", ls="--")
    ax[1].set_ylabel("run-out [m]")
    ax[2].plot(t, [1000 * r["surface_rms_m"] for r in rows], "o-", ms=3)
    ax[2].set_ylabel("surface RMS [mm]")
    ax[2].set_xlabel("t [s]")
    ax[0].legend(fontsize=8)
    for a in ax:
        a.grid(alpha=0.3)
    fig.savefig(png, dpi=90)
    plt.close(fig)


# ---------------------------------------------------------------------------------------------
# Figure

def plot(outdir, r, png, failure_ref=DEFAULT_FAILURE_REF):
    """Particles of the analysed snapshot coloured by |disp| and by eps_p, with the experiment's
    surface (line) and failure line (markers) and the simulated failure-line fit (dashed)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    snaps = dict(snapshots.numbered(outdir))
    s = read_soil(snaps[r["snapshot"]])
    x, y = s["pos"][:, 0], s["pos"][:, 1]
    dmag = np.linalg.norm(s["disp"], axis=1)
    dp = r["dp_m"]
    pr = r["profiles"]
    xmax = max(r["tip_m"], max(pr["surface_ref_x_m"])) + 0.01
    xlim, ylim = (-0.01, xmax), (-0.005, 0.115)

    width_in = 11.0
    aspect = (ylim[1] - ylim[0]) / (xlim[1] - xlim[0])
    fig, axes = plt.subplots(2, 1, figsize=(width_in, 2 * 0.85 * width_in * aspect + 1.3),
                             sharex=True, constrained_layout=True)
    # Marker diameter of about one dp (points): the axes take roughly 85 % of the figure width.
    diam_pt = 0.85 * width_in * 72 * dp / (xlim[1] - xlim[0])
    size = max(diam_pt ** 2, 0.05)
    epmax = float(np.percentile(s["eps_p"], 99)) if len(s["eps_p"]) else 1.0
    panels = [(dmag, "displacement |u| [m]", "viridis", None),
              (s["eps_p"], "accumulated plastic strain eps_p [-]\n(colour scale clipped at the 99th percentile)",
               "magma_r", max(epmax, 1e-12))]
    fit = r["failure_line"]
    fref = read_reference(failure_ref)
    for ax, (val, label, cmap, vmax) in zip(axes, panels):
        sc = ax.scatter(x, y, c=val, s=size, cmap=cmap, vmin=0, vmax=vmax, marker="o", linewidths=0,
                        rasterized=True)
        fig.colorbar(sc, ax=ax, label=label, extend="max" if vmax is not None else "neither", pad=0.01)
        ax.plot([0, 0], [0, ylim[1]], color="0.4", lw=1.5)
        ax.plot([xlim[0], xlim[1]], [0, 0], color="0.4", lw=1.5)
        ax.plot(pr["surface_ref_x_m"], pr["surface_ref_y_m"], "-", color="tab:red", lw=1.5,
                label="experiment: surface")
        ax.plot(fref[:, 0], fref[:, 1], "s", mfc="none", mec="tab:red", ms=5,
                label="experiment: failure line")
        if fit and fit["slope"] < 0:
            xa = fit["floor_x_m"]
            xb = (0.1 - fit["intercept_m"]) / fit["slope"]
            ax.plot([xb, xa], [0.1, 0.0], "--", color="tab:blue", lw=1.5,
                    label=f"Talus failure line fit, {fit['angle_deg']:.1f} deg")
        ax.set_aspect("equal")
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        ax.set_ylabel("y [m]")
    axes[0].legend(loc="upper right", fontsize=8)
    axes[1].set_xlabel("x [m]")
    axes[0].set_title(f"T-Case 1, t = {r['time_s']:.3g} s, dp = {dp:g} m: run-out {r['runout_m']:.3f} m "
                      f"(exp. {REF_RUNOUT}), wall height {r['wall_height_m']:.3f} m (exp. {REF_WALL_HEIGHT}), "
                      f"surface RMS {1000 * r['surface_rms_m']:.1f} mm", loc="left", fontsize=9)
    fig.savefig(png, dpi=90)
    plt.close(fig)


# ---------------------------------------------------------------------------------------------

def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir", help="output directory of `talus run` (run.json, parts/)")
    ap.add_argument("--snapshot", type=int, help="snapshot number NNNN to analyse (default: the last)")
    ap.add_argument("--json", metavar="FILE", help="write the figures as JSON")
    ap.add_argument("--png", metavar="FILE", help="write the figure")
    ap.add_argument("--surface-ref", default=DEFAULT_SURFACE_REF, help="experimental free surface CSV (x,y)")
    ap.add_argument("--failure-ref", default=DEFAULT_FAILURE_REF, help="experimental failure line CSV (x,y)")
    ap.add_argument("--still-from", type=float, default=STILL_FROM,
                    help="start time [s] of the still-deposit check (default 1)")
    ap.add_argument("--history", action="store_true",
                    help="also print the deposit figures of every snapshot (how the failure line forms and moves)")
    ap.add_argument("--history-png", metavar="FILE", help="draw failure line, run-out and RMS against time")
    args = ap.parse_args(argv)
    try:
        if args.history or args.history_png:
            rows = history(args.outdir, args.surface_ref)
            if args.history:
                print("\n".join(history_report(rows)))
            if args.history_png:
                plot_history(rows, args.history_png, args.failure_ref)
        r = analyse(args.outdir, args.snapshot, args.surface_ref, args.failure_ref, args.still_from)
        print("\n".join(report(r)))
        if args.json:
            with open(args.json, "w") as f:
                json.dump(r, f, indent=1)
                f.write("\n")
        if args.png:
            plot(args.outdir, r, args.png, args.failure_ref)
    except ReadError as e:
        print(f"tcase1: error: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        print(f"tcase1: error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

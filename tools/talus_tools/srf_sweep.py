#!/usr/bin/env python3
"""Factor of safety of a Talus soil slope by strength reduction (Griffiths & Lane 1999 in FE,
Bui et al. 2011 in SPH).

For each strength reduction factor F the case is copied with srf="F" srf_from="T0"
srf_ramp="R" on its <soil> element and tmax = T0 + window, generated with `talus gencase` and
run with `talus run --quiet`. From t = T0 (--t0, default 1 s: the end of the damped geostatic
stage) the soil has c / F and tan(phi) / F (docs/case-format.md, <soil>), reached over --ramp
seconds (default 1 s, so that the drop in strength does not itself shake the slope; 0 = at
once); the run ends at T0 + --window (default 4 s). Each run is judged from its probes.csv:

  crest displacement  |u(t) - u(T0)| of a <material> probe (default "crest"), the growth after
                      the strength is reduced
  failed              the crest still moves at the end of the window: its mean speed over the
                      last --last seconds (default 1 s) is above --v-fail (default 1 cm/s). A
                      slope that stands under the reduced strength may yield and settle (contained
                      plastic flow), but its motion dies out; a failing one keeps sliding
                      (Bui et al. 2011: the displacement curve runs away instead of levelling off)
  FoS                 the smallest failed F, bracketed by the largest standing one: reported as
                      the midpoint of the bracket with half its width as the resolution

With --bisect LO HI the bracket is halved until it is narrower than --tol; with --srf a fixed
list is run. Writes OUTDIR/sweep.csv (one row per F), OUTDIR/sweep.json (bracket, FoS and the
runs) and OUTDIR/sweep.png (crest displacement growth against time for each F, and the
displacement at the end against F: the sweep curve).

  python3 -m talus_tools.srf_sweep xml_cases/tcase2_cohesive_slope.xml --bisect 0.7 1.2 --outdir out/srf10
  python3 -m talus_tools.srf_sweep xml_cases/tcase2_cohesive_slope_H5.xml --srf 1.2,1.3,1.4 --outdir out/srf5
  python3 -m talus_tools.srf_sweep xml_cases/tcase2_cohesive_slope_H5.xml --replot --outdir out/srf5

Errors print one line and exit with status 1.
"""
import argparse
import glob
import json
import math
import os
import re
import subprocess
import sys

from talus_tools import probes, run_summary
from talus_tools.case_xml import CaseXmlError, set_attr, set_attr_all
from talus_tools.errors import ReadError
from talus_tools.paths import DEFAULT_TALUS


class SweepError(Exception):
    pass


def crest_growth(cols, probe, t0):
    """Times after t0 and |u(t) - u(t0)| of the material probe."""
    for c in ("time", probe + ".ux", probe + ".uy"):
        if c not in cols:
            raise SweepError("probes.csv has no column %s (a <material name=\"%s\"> probe)" % (c, probe))
    t = cols["time"]
    k0 = min(range(len(t)), key=lambda k: abs(t[k] - t0))
    ux0, uy0 = cols[probe + ".ux"][k0], cols[probe + ".uy"][k0]
    ts, us = [], []
    for k in range(k0, len(t)):
        ts.append(t[k])
        us.append(math.hypot(cols[probe + ".ux"][k] - ux0, cols[probe + ".uy"][k] - uy0))
    return ts, us


def value_at(ts, us, t):
    k = min(range(len(ts)), key=lambda i: abs(ts[i] - t))
    return us[k]


def judge(ts, us, t0, window, last, v_fail):
    """Failed when the crest still moves at the end: its mean speed over the last `last`
    seconds of the window is above v_fail."""
    t_end = t0 + window
    u_end = value_at(ts, us, t_end)
    u_before = value_at(ts, us, t_end - last)
    speed = (u_end - u_before) / last
    return {"u_end": u_end, "end_speed": speed, "failed": speed > v_fail}


def run_one(args, xml, srf):
    tag = "srf_%.4f" % srf
    out = os.path.join(args.outdir, tag)
    os.makedirs(out, exist_ok=True)
    # Every soil material of the case is reduced by the same factor.
    text = set_attr_all(xml, "soil", "srf", "%.6g" % srf)
    text = set_attr_all(text, "soil", "srf_from", "%.6g" % args.t0)
    text = set_attr_all(text, "soil", "srf_ramp", "%.6g" % args.ramp)
    text = set_attr(text, "execution", "tmax", "%.6g" % (args.t0 + args.window))
    text = set_attr(text, "execution", "tout", "%.6g" % args.tout)
    if args.dp:
        text = set_attr(text, "constants", "dp", args.dp)
    case = os.path.join(out, "case_srf.xml")
    with open(case, "w") as f:
        f.write(text)
    log = os.path.join(out, "talus.log")
    with open(log, "w") as lf:
        for cmd in ([args.talus, "gencase", case, out],
                    [args.talus, "run", out, "--quiet"] + (["--threads", str(args.threads)] if args.threads else [])):
            r = subprocess.run(cmd, stdout=lf, stderr=subprocess.STDOUT)
            if r.returncode != 0:
                raise SweepError("%s failed (exit %d), see %s" % (" ".join(cmd), r.returncode, log))
    return evaluate(args, out, srf)


def evaluate(args, out, srf):
    """Judges the finished run in `out` (its probes.csv and run.json)."""
    cols = probes.read(os.path.join(out, "probes.csv"))
    ts, us = crest_growth(cols, args.probe, args.t0)
    res = judge(ts, us, args.t0, args.window, args.last, args.v_fail)
    wall = run_summary.read(out)["wall_s"] if os.path.isfile(run_summary.path_of(out)) else float("nan")
    ke = cols.get(args.energy + ".ke")
    res.update({"srf": srf, "dir": out, "wall_s": wall, "t": ts, "u": us,
                "ke_end": float(ke[-1]) if ke is not None else float("nan")})
    print("SRF %.4f: crest growth %.4f m by t = %.2f s, mean crest speed over the last %.2f s %.2e m/s"
          " -> %s  [%.1f s wall]" % (srf, res["u_end"], args.t0 + args.window, args.last, res["end_speed"],
                                     "FAILED" if res["failed"] else "stands", wall),
          flush=True)
    return res


def plot(runs, png, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
    for r in sorted(runs, key=lambda r: r["srf"]):
        a1.plot([t - r["t"][0] for t in r["t"]], r["u"], "-" if r["failed"] else "--",
                label="SRF %.3f%s" % (r["srf"], " (failed)" if r["failed"] else ""))
    a1.set_xlabel("time after the strength reduction (s)")
    a1.set_ylabel("crest displacement growth (m)")
    a1.set_yscale("symlog", linthresh=1e-3)
    a1.legend(fontsize=7)
    a1.grid(alpha=0.3)
    s = sorted(runs, key=lambda r: r["srf"])
    a2.plot([r["srf"] for r in s], [r["u_end"] for r in s], "o-")
    for r in s:
        a2.plot(r["srf"], r["u_end"], "rx" if r["failed"] else "go", ms=8)
    a2.set_xlabel("strength reduction factor SRF")
    a2.set_ylabel("crest displacement growth at the end (m)")
    a2.set_yscale("log")
    a2.grid(alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("case")
    ap.add_argument("--outdir", required=True)
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument("--srf", help="comma-separated list of factors")
    g.add_argument("--replot", action="store_true",
                   help="judge and plot the runs already in OUTDIR (srf_*/) without running anything")
    g.add_argument("--bisect", nargs=2, type=float, metavar=("LO", "HI"),
                   help="a standing and a failing factor to bisect between")
    ap.add_argument("--tol", type=float, default=0.02, help="bisection: stop when HI - LO < tol")
    ap.add_argument("--t0", type=float, default=1.0, help="srf_from: end of the geostatic stage (s)")
    ap.add_argument("--ramp", type=float, default=1.0,
                    help="srf_ramp: F rises from 1 to its value over this time after t0 (s)")
    ap.add_argument("--window", type=float, default=4.0, help="time judged after t0 (s)")
    ap.add_argument("--tout", type=float, default=0.5, help="snapshot interval of the runs (s)")
    ap.add_argument("--last", type=float, default=1.0, help="the end of the window judged (s)")
    ap.add_argument("--v-fail", type=float, default=0.01,
                    help="mean crest speed over the last seconds above which the slope failed (m/s)")
    ap.add_argument("--probe", default="crest", help="the <material> probe at the crest")
    ap.add_argument("--energy", default="soil", help="the <energy> probe")
    ap.add_argument("--dp", help="override <constants dp>")
    ap.add_argument("--threads", type=int)
    ap.add_argument("--talus", default=DEFAULT_TALUS)
    args = ap.parse_args()
    try:
        with open(args.case) as f:
            xml = f.read()
        os.makedirs(args.outdir, exist_ok=True)
        runs = []
        if args.replot:
            for d in sorted(glob.glob(os.path.join(args.outdir, "srf_*"))):
                if os.path.exists(os.path.join(d, "probes.csv")):
                    runs.append(evaluate(args, d, float(os.path.basename(d)[4:])))
            if not runs:
                raise SweepError("%s: no finished srf_*/ runs to replot" % args.outdir)
        elif args.srf:
            for s in args.srf.split(","):
                runs.append(run_one(args, xml, float(s)))
        else:
            lo, hi = args.bisect
            rlo, rhi = run_one(args, xml, lo), run_one(args, xml, hi)
            runs += [rlo, rhi]
            if rlo["failed"] or not rhi["failed"]:
                raise SweepError("--bisect %g %g: the first must stand and the second fail (%s, %s)"
                                 % (lo, hi, "failed" if rlo["failed"] else "stands",
                                    "failed" if rhi["failed"] else "stands"))
            while hi - lo >= args.tol:
                mid = 0.5 * (lo + hi)
                r = run_one(args, xml, mid)
                runs.append(r)
                if r["failed"]:
                    hi = mid
                else:
                    lo = mid
        stand = [r["srf"] for r in runs if not r["failed"]]
        fail = [r["srf"] for r in runs if r["failed"]]
        lo = max([s for s in stand if not fail or s < min(fail)], default=None)
        hi = min(fail) if fail else None
        fos = None if lo is None or hi is None else 0.5 * (lo + hi)
        with open(os.path.join(args.outdir, "sweep.csv"), "w") as f:
            f.write("srf,crest_growth_m,end_speed_m_per_s,failed,ke_end_J_per_m,wall_s\n")
            for r in sorted(runs, key=lambda r: r["srf"]):
                f.write("%.6g,%.6g,%.6g,%d,%.6g,%.3f\n" % (r["srf"], r["u_end"], r["end_speed"],
                                                         r["failed"], r["ke_end"], r["wall_s"]))
        summary = {"case": args.case, "largest_standing": lo, "smallest_failed": hi, "fos": fos,
                   "resolution": None if fos is None else 0.5 * (hi - lo),
                   "criterion": {"v_fail_m_per_s": args.v_fail, "last_s": args.last, "ramp_s": args.ramp,
                                 "t0_s": args.t0, "window_s": args.window, "probe": args.probe},
                   "runs": [{k: v for k, v in r.items() if k not in ("t", "u")} for r in runs]}
        with open(os.path.join(args.outdir, "sweep.json"), "w") as f:
            json.dump(summary, f, indent=1)
        m = re.search(r'<talus\b[^>]*\bname\s*=\s*"([^"]*)"', xml)
        plot(runs, os.path.join(args.outdir, "sweep.png"),
             "%s: crest displacement after the strength reduction" % (m.group(1) if m else args.case))
        if fos is None:
            print("no bracket: standing %s, failed %s" % (stand, fail))
        else:
            print("SPH FoS = %.4f +- %.4f (largest standing SRF %.4f, smallest failed %.4f)"
                  % (fos, 0.5 * (hi - lo), lo, hi))
    except (SweepError, ReadError, CaseXmlError, OSError, ValueError) as e:
        sys.exit("srf_sweep: error: %s" % e)


if __name__ == "__main__":
    main()

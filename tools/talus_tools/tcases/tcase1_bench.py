#!/usr/bin/env python3
"""T-Case 1 convergence and cost: the granular column collapse (Bui et al. 2008) at several dp.

For each dp the case XML is copied with its <constants dp="..."> replaced, generated with
`talus gencase`, run with `talus run --quiet` and analysed with talus_tools.tcases.tcase1
(which writes analysis.json and tcase1.png beside the run). Prints one Markdown row per
resolution: particles, steps, wall time and particle-steps/s from run.json, run-out and its
error against the experiment's 0.43 m, height at the wall, RMS distance to the experimental
surface and the failure-line angle (the experiment gives 34.8 deg with the same fit). Writes a
figure of run-out error and surface RMS against wall time (log x).

Default case: xml_cases/tcase1_granular_collapse_E084.xml (E = 0.84 MPa, Bui's own value, the
validated soil configuration); the 8.4 MPa case is --case xml_cases/tcase1_granular_collapse.xml
(about 3x more steps), the mu(I) friction --case xml_cases/tcase1_granular_collapse_E084_mu_i.xml,
and the constant friction without hourglass control (the benchmarks' soil case)
--case xml_cases/tcase1_granular_collapse_E084_constphi.xml.
Cost with 2 threads and E = 0.84 MPa (CFL 0.4), 1 s: dp = 4 mm about 7 s, 2 mm about 45 s,
1 mm about 8x the 2 mm run.

  python3 -m talus_tools.tcases.tcase1_bench                        (dp = 4, 2, 1 mm; results in a temp dir)
  python3 -m talus_tools.tcases.tcase1_bench --dps 0.004,0.002 --outdir out/tcase1_bench
  python3 -m talus_tools.tcases.tcase1_bench --tmax 2 --dps 0.002   (adds the deposit-stays-still check)
  python3 -m talus_tools.tcases.tcase1_bench --cfl 0.1 --dps 0.002  (another time step; docs/validation.md)
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

from talus_tools import run_summary
from talus_tools.case_xml import set_attr
from talus_tools.paths import DEFAULT_TALUS, REPO, XML_CASES

DEFAULT_CASE = os.path.join(XML_CASES, "tcase1_granular_collapse_E084.xml")
REF_RUNOUT = 0.43  # m
PROG = "talus_tools.tcases.tcase1_bench"


def run_figures(out):
    """Figures of a run from its run.json ({} before it has one): steps and wall time only
    where it finished."""
    if not os.path.isfile(run_summary.path_of(out)):
        return {}
    s = run_summary.read(out)
    done = run_summary.finished(s)
    return {
        "particles": s["particles"]["total"],
        "soil": s["particles"]["continuum"],
        "steps": s["steps"] if done else None,
        "wall": s["wall_s"] if done else None,
        "pss": s["particle_steps_per_s"] if done else None,
        "failed": None if done else s["error"],
    }


def run_one(args, xml, dp):
    tag = f"dp{float(dp) * 1000:g}mm"
    case = os.path.join(args.outdir, f"tcase1_{tag}.xml")
    out = os.path.join(args.outdir, tag)
    with open(case, "w") as f:
        f.write(set_attr(xml, "constants", "dp", dp))
    g = subprocess.run([args.talus, "gencase", case, out, "--force"], capture_output=True, text=True)
    if g.returncode != 0:
        return {"dp": dp, "dir": out, "error": f"gencase failed: {(g.stderr or g.stdout).strip().splitlines()[-1:]}"}
    r = subprocess.run([args.talus, "run", out, "--threads", str(args.threads), "--tmax", str(args.tmax), "--quiet"],
                       capture_output=True, text=True)
    log = run_figures(out)
    row = {"dp": dp, "dir": out, "log": log}
    if r.returncode != 0:
        last = (r.stderr or r.stdout).strip().splitlines()
        row["error"] = f"run failed (exit {r.returncode}): {last[-1] if last else log.get('failed')}"
    js = os.path.join(out, "analysis.json")
    a = subprocess.run([sys.executable, "-m", "talus_tools.tcases.tcase1", out, "--json", js, "--png", os.path.join(out, "tcase1.png")],
                       capture_output=True, text=True)
    if a.returncode == 0:
        with open(js) as f:
            row["an"] = json.load(f)
        row["text"] = a.stdout
    else:
        row.setdefault("error", f"analysis failed: {a.stderr.strip()}")
    return row


def fmt(v, spec, scale=1.0):
    """v * scale formatted with spec ("–" for None); text after a space in spec is a unit."""
    spec, _, unit = spec.partition(" ")
    if v is None:
        return "–"
    return format(v * scale if scale != 1.0 else v, spec) + (" " + unit if unit else "")


def table(rows):
    head = ("| dp [mm] | particles (soil / all) | steps | wall [s] | particle-steps/s | run-out [m] | "
            "run-out error | tip [m] | wall height [m] | surface RMS [mm] | failure line [deg] |")
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for r in rows:
        lg, an = r.get("log", {}), r.get("an")
        parts = [f"{float(r['dp']) * 1000:g}",
                 f"{lg.get('soil', '–')} / {lg.get('particles', '–')}",
                 fmt(lg.get("steps"), "d"), fmt(lg.get("wall"), ".1f"), fmt(lg.get("pss"), ".2f M", 1e-6)]
        if an:
            fl = an["failure_line"]
            parts += [f"{an['runout_m']:.3f}",
                      f"{1000 * an['runout_error_m']:+.0f} mm ({100 * an['runout_error_rel']:+.1f} %)",
                      f"{an['tip_m']:.3f}", f"{an['wall_height_m']:.4f}", f"{1000 * an['surface_rms_m']:.2f}",
                      f"{fl['angle_deg']:.1f}" if fl else "–"]
        else:
            parts += ["–"] * 6
        lines.append("| " + " | ".join(parts) + " |")
    return lines


def figure(rows, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    pts = [(r["log"]["wall"], abs(r["an"]["runout_error_m"]) * 1000, r["an"]["surface_rms_m"] * 1000,
            float(r["dp"])) for r in rows if r.get("an") and r.get("log", {}).get("wall")]
    if not pts:
        print(f"{PROG}: no finished run to plot", file=sys.stderr)
        return False
    pts.sort()
    w, e, s, dps = (list(c) for c in zip(*pts))
    fig, ax = plt.subplots(figsize=(6.4, 4.2), constrained_layout=True)
    ax.plot(w, e, "o-", label="|run-out - 0.43 m|")
    ax.plot(w, s, "s-", label="surface RMS")
    for wi, ei, si, d in pts:
        ax.annotate(f"dp {d * 1000:g} mm", (wi, max(ei, si)), textcoords="offset points", xytext=(4, 6), fontsize=8)
    ax.set_xscale("log")
    ax.set_xlabel("wall time [s]")
    ax.set_ylabel("error [mm]")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    ax.set_title("T-Case 1: error against cost", loc="left", fontsize=10)
    fig.savefig(png, dpi=150)
    plt.close(fig)
    return True


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", default=DEFAULT_CASE, help="case XML (default the E = 0.84 MPa one)")
    ap.add_argument("--dps", default="0.004,0.002,0.001", help="comma-separated dp values [m]")
    ap.add_argument("--tmax", type=float, default=1.0, help="simulated time [s] (default 1)")
    ap.add_argument("--cfl", help="CFL number instead of the case's (<constants cfl>)")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--talus", default=DEFAULT_TALUS)
    ap.add_argument("--outdir", help="where the runs go (default: a new temp directory)")
    ap.add_argument("--png", help="error-against-cost figure (default OUTDIR/tcase1_error_vs_cost.png)")
    args = ap.parse_args()

    if not os.access(args.talus, os.X_OK):
        sys.exit(f"{PROG}: error: {args.talus}: no talus binary (build it, or pass --talus)")
    try:
        xml = open(args.case).read()
    except OSError as e:
        sys.exit(f"{PROG}: error: {e}")
    if args.cfl is not None:
        try:
            if not float(args.cfl) > 0:
                raise ValueError
        except ValueError:
            sys.exit(f"{PROG}: error: --cfl: {args.cfl!r} is not a positive number")
        xml = set_attr(xml, "constants", "cfl", args.cfl)
    dps = [d.strip() for d in args.dps.split(",") if d.strip()]
    for d in dps:
        try:
            if float(d) <= 0:
                raise ValueError
        except ValueError:
            sys.exit(f"{PROG}: error: --dps: {d!r} is not a positive number")
    args.outdir = args.outdir or tempfile.mkdtemp(prefix="talus_tcase1_")
    os.makedirs(args.outdir, exist_ok=True)
    png = args.png or os.path.join(args.outdir, "tcase1_error_vs_cost.png")

    rows = []
    for d in dps:
        print(f"dp = {d} m: running {os.path.basename(args.case)} to {args.tmax:g} s with {args.threads} thread(s) "
              f"in {args.outdir}", file=sys.stderr, flush=True)
        row = run_one(args, xml, d)
        rows.append(row)
        lg = row.get("log", {})
        print(f"  {'ERROR: ' + row['error'] if 'error' in row else 'done'}"
              + (f", wall {lg['wall']:.1f} s" if lg.get("wall") else ""), file=sys.stderr, flush=True)

    print(f"T-Case 1, {os.path.relpath(args.case, REPO)}{', CFL ' + args.cfl if args.cfl else ''}, "
          f"tmax = {args.tmax:g} s, {args.threads} thread(s). "
          f"Experiment: run-out 0.43 m, wall height 0.099 m, failure line 34.8 deg (same fit). "
          f"particle-steps/s counts all particles, walls included.\n")
    print("\n".join(table(rows)))
    for r in rows:
        an = r.get("an")
        if an:
            st = an["still"]
            extra = []
            if st["max_disp_m"] is not None:
                extra.append(f"largest displacement {st['from_time_s']:g} -> {st['to_time_s']:.3g} s "
                             f"{1000 * st['max_disp_m']:.3f} mm")
            ts = an["ke_settle_time_s"]
            extra.append(f"KE < 1e-3 max from t = {ts:.3g} s" if ts is not None else "KE not below 1e-3 max")
            extra += an["warnings"]
            print(f"\ndp = {float(r['dp']) * 1000:g} mm ({r['dir']}): " + "; ".join(extra))
        if "error" in r:
            print(f"\ndp = {float(r['dp']) * 1000:g} mm: {r['error']}")
    if figure(rows, png):
        print(f"\nfigure: {png}")
    return 1 if any("error" in r for r in rows) else 0


if __name__ == "__main__":
    sys.exit(main())

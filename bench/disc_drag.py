#!/usr/bin/env python3
"""A rigid disc pushed sideways through weightless phi = 0 soil: how many particles across a
rock the soil-rock coupling needs.

A disc of diameter D = 0.2 m (a rough rigid body, its <motion> a constant 10 mm/s along +x)
moves 40 mm (0.2 D; --travel sets it) through soil with c = 10 kPa, E = 10 MPa, the soil of
xml_cases/footing_prandtl.xml (hourglass control on), in a no-slip box 8 D long and 5 D high,
or (--channel periodic) in a channel periodic along x with the same period, between a no-slip
floor and roof 5 D apart, so that no wall stands ahead of the disc.
The figure is the drag per unit length over c D, -fx / (c D) from bodies.csv, as the mean over
each 5 mm of travel; the steady value is the mean over the last 10 mm. For each size n = D/dp
(2, 3, 4, 6, 8 particles across by default) the table gives that value, its difference from the
finest size's, the wall time and the particle-steps per second. The plane-strain limit for a
rough cylinder in a rigid-plastic Tresca soil is about 11.94 c D (Randolph & Houlsby 1984; 9.14
for a smooth one): for reference, the check here is the convergence in n.

  bench/disc_drag.py                    (n = 2, 3, 4, 6, 8; about 5 min on 2 cores)
  bench/disc_drag.py --travel 0.12      (0.6 D of travel, about 15 min)
  bench/disc_drag.py --channel periodic --travel 0.2 --bin 0.02 --steady 0.04
                                        (a channel periodic along x, 1 D of travel; 25 min)
  bench/disc_drag.py --sizes 4,8 --set hourglass=0
"""
import argparse
import os
import subprocess
import tempfile
import time

from talus_tools import bodies, footing, run_summary

D, C = 0.2, 1.0e4
SPEED = 0.01  # m/s
RANDOLPH_HOULSBY_ROUGH = 11.94
CHECK_TOL = 0.05   # --check: the coupling resolves a rock when its drag is within this of the finest
LENGTH, HEIGHT = 8 * D, 5 * D  # the box, or the channel's period and height (m)


def make_case(n, soil_set, travel, channel="box"):
    dp = D / n
    attrs = {"name": "clay", "rho": "2000", "E": "1e7", "nu": "0.3", "c": "10000", "phi": "0",
             "psi": "0", "plasticity": "bui-rate", "visco": "0.1", "hourglass": "0.05", "k0": "none"}
    attrs.update(dict(soil_set))
    soil = " ".join('%s="%s"' % kv for kv in attrs.items())
    t = travel / SPEED
    if channel == "periodic":
        # A channel periodic along x between no-slip floor and roof, 3 wall layers each: the
        # soil that the disc pushes ahead can only go round it, as in an unbounded soil.
        walls = (f'<box material="box" min="0 {-3 * dp!r}" max="{LENGTH!r} 0"/>\n    '
                 f'<box material="box" min="0 {HEIGHT!r}" max="{LENGTH!r} {HEIGHT + 3 * dp!r}"/>')
        domain = f'<domain min="0 {-6 * dp!r}" max="{LENGTH!r} {HEIGHT + 6 * dp!r}" periodic="x"/>'
    else:
        walls = f'<box material="box" min="0 0" max="{LENGTH!r} {HEIGHT!r}" fill="shell" layers="3"/>'
        domain = ""
    return f'''<?xml version="1.0" encoding="UTF-8"?>
<talus version="1" name="disc_drag" dim="2">
  <constants dp="{dp!r}" hdp="1.5" kernel="wendland" cfl="0.4" gravity="0 0"/>
  <materials>
    <soil {soil}/>
    <wall name="box" slip="noslip"/>
    <rock name="steel" rho="7800" E="2e11" nu="0.3" slip="noslip" contact="none"/>
  </materials>
  <geometry>
    {walls}
    <box material="clay" min="0 0" max="{LENGTH!r} {HEIGHT!r}"/>
    <circle material="steel" name="disc" center="0.6 0.5" radius="{D / 2!r}"/>
  </geometry>
  {domain}
  <motion>
    <body name="disc">
      <rect duration="{t!r}" vel="{SPEED!r} 0"/>
    </body>
  </motion>
  <execution tmax="{t!r}" tout="{t / 4!r}" integrator="symplectic"/>
  <output bodies_every="{t / 200!r}"/>
</talus>
'''


def drag_per_bin(bodies_csv, travel, bin_m=0.005):
    """Mean -fx / (c D) over each bin_m of travel (ux is the disc's displacement)."""
    disc = bodies.body(bodies.read(bodies_csv), "disc", bodies_csv)
    b = 1000 * bin_m
    k_max = int(round(travel / bin_m))
    means = []
    for k in range(k_max):
        f = [-fx / (C * D) for fx, ux in zip(disc["fx"], disc["ux"]) if b * k < 1000 * ux <= b * (k + 1) + 1e-9]
        means.append(sum(f) / len(f) if f else float("nan"))
    return means


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sizes", default="2,3,4,6,8", help="particles across the disc, D/dp")
    ap.add_argument("--travel", type=float, default=0.04, help="the disc's travel (m), at 10 mm/s")
    ap.add_argument("--channel", choices=("box", "periodic"), default="box",
                    help="box: a closed no-slip box; periodic: a channel periodic along x")
    ap.add_argument("--bin", type=float, default=0.005, help="the table's bins of travel (m)")
    ap.add_argument("--check", type=int, metavar="N",
                    help="exit 1 unless every size from N across is within 5 %% of the finest, by the "
                         "steady value and by the mean over the travel")
    ap.add_argument("--steady", type=float, default=0.01,
                    help="the steady value is the mean over this last travel (m), whole bins")
    footing.add_run_args(ap)
    args = ap.parse_args()
    soil_set = footing.soil_settings(args)
    out = args.outdir or tempfile.mkdtemp(prefix="talus_disc_")
    results = []
    for n in [int(s) for s in args.sizes.split(",")]:
        d = os.path.join(out, "n%d" % n)
        os.makedirs(d, exist_ok=True)
        case = os.path.join(d, "case.xml")
        open(case, "w").write(make_case(n, soil_set, args.travel, args.channel))
        run = os.path.join(d, "run")
        subprocess.run([args.talus, "gencase", case, run, "--force"], check=True,
                       stdout=subprocess.DEVNULL)
        t0 = time.time()
        subprocess.run([args.talus, "run", run, "--quiet", "--threads", str(args.threads)],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        wall = time.time() - t0
        f = drag_per_bin(os.path.join(run, "bodies.csv"), args.travel, args.bin)
        rate = "%.2f M" % (run_summary.read(run)["particle_steps_per_s"] / 1e6)
        k = max(1, int(round(args.steady / args.bin)))
        results.append((n, f, sum(f[-k:]) / k, sum(f) / len(f), wall, rate))
    ref, ref_mean = results[-1][2], results[-1][3]
    last = "%.0f-%.0f mm" % (1000 * (args.travel - args.steady), 1000 * args.travel)
    print("| D/dp | -fx/(c D) per %g mm of travel | steady (%s) | against the finest | mean over the travel "
          "| against the finest | wall (s) | particle-steps/s |" % (1000 * args.bin, last))
    print("|---|---|---|---|---|---|---|---|")
    for n, f, steady, mean, wall, rate in results:
        print("| %d | %s | %.2f | %+.1f %% | %.2f | %+.1f %% | %.0f | %s |" % (
            n, " / ".join("%.2f" % v for v in f), steady, 100 * (steady / ref - 1), mean,
            100 * (mean / ref_mean - 1), wall, rate))
    print("(Randolph & Houlsby 1984, rough: %.2f)" % RANDOLPH_HOULSBY_ROUGH)
    if args.check:
        bad = [n for n, f, steady, mean, wall, rate in results if n >= args.check and
               (abs(steady / ref - 1) > CHECK_TOL or abs(mean / ref_mean - 1) > CHECK_TOL)]
        print("check: every size from %d across within %.0f %% of the finest: %s" % (
            args.check, 100 * CHECK_TOL, "ok" if not bad else "FAIL (%s)" % ", ".join(map(str, bad))))
        if bad:
            raise SystemExit(1)


if __name__ == "__main__":
    main()

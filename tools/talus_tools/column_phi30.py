"""The phi = 30 deg column of xml_cases/column_phi30.xml as bench/column_phi30.py and
tests/verification/column_phi30_check.py run it: the cases at each dp through one `talus sweep`,
the deposit's figures of each finished run (T-Case 1's definitions, talus_tools.tcases.tcase1),
and the observed order of convergence."""
import math
import os
import subprocess
import sys

import numpy as np

from talus_tools import run_summary, snapshots
from talus_tools.case_xml import set_attr
from talus_tools.paths import XML_CASES
from talus_tools.tcases import tcase1 as ta

CASE = os.path.join(XML_CASES, "column_phi30.xml")
SURFACE_BAND = (0.2, 0.8)   # fraction of the height at the wall where the surface angle is fitted


def surface_angle(centres, h, wall_height, band=SURFACE_BAND):
    """Angle [deg] below the horizontal of the least-squares line through (centres, h) where
    band[0] * wall_height <= h <= band[1] * wall_height, and the number of points; None when
    fewer than 3 columns lie in the band."""
    sel = (h >= band[0] * wall_height) & (h <= band[1] * wall_height)
    if sel.sum() < 3:
        return None, int(sel.sum())
    a, _ = np.polyfit(centres[sel], h[sel], 1)
    return float(math.degrees(math.atan(-a))), int(sel.sum())


def measure(outdir):
    """The deposit's figures from the last snapshot of a finished run."""
    snaps = snapshots.numbered(outdir)
    dp = ta.read_dp(outdir)
    last = ta.read_soil(snaps[-1][1], columns=("pos", "vel", "mass"))
    pos = last["pos"]
    centres, h = ta.deposit_surface(pos[:, 0], pos[:, 1], dp, pos[:, 0].max() + dp)
    angle, npts = surface_angle(centres, h, h[0])
    ke = [ta.kinetic_energy(s["vel"], s["mass"])
          for s in (ta.read_soil(p, columns=("vel", "mass")) for _, p in snaps)]
    return {"dp": dp, "time": last["time"], "runout_m": ta.runout(pos[:, 0], dp),
            "tip_m": float(pos[:, 0].max() + dp / 2), "wall_height_m": float(h[0]),
            "surface_angle_deg": angle, "surface_points": npts,
            "ke_last_over_peak": float(ke[-1] / max(ke)) if max(ke) > 0 else None}


def observed_order(values):
    """p for three successive values at dp halving, or None where the changes do not shrink."""
    d1, d2 = values[0] - values[1], values[1] - values[2]
    if d2 == 0 or abs(d2) >= abs(d1):
        return None
    return math.log(abs(d1) / abs(d2)) / math.log(2.0)


def run_all(talus, dps, out, threads, sets):
    """Writes the cases (dp and the --set attributes of <soil>), runs them through one
    `talus sweep` in OUT/runs, and measures each finished one. Returns (rows, sweep exit code):
    a row per finished run, coarse to fine, with its wall time."""
    cases = os.path.join(out, "cases")
    runs = os.path.join(out, "runs")
    os.makedirs(cases, exist_ok=True)
    xml = open(CASE).read()
    names = []
    for dp in dps:
        name = f"column_phi30_dp{dp * 1000:g}mm"
        names.append(name)
        path = os.path.join(cases, name + ".xml")
        text = set_attr(xml, "constants", "dp", f"{dp:g}")
        for kv in sets:
            attr, _, value = kv.partition("=")
            text = set_attr(text, "soil", attr, value)
        if not os.path.isfile(path) or open(path).read() != text:
            open(path, "w").write(text)
    rc = subprocess.run([talus, "sweep", *[os.path.join(cases, n + ".xml") for n in names],
                         "--out", runs, "--workers", "1", "--threads", str(threads), "--quiet"]).returncode
    rows = []
    for name in names:
        run = os.path.join(runs, name)
        if not os.path.isfile(os.path.join(run, "sweep.done")):
            print(f"{name}: not finished (see {run}/sweep.log)", file=sys.stderr)
            continue
        r = measure(run)
        r["wall_s"] = run_summary.read(run)["wall_s"]
        rows.append(r)
    return rows, rc

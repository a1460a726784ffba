"""The strip footing of xml_cases/footing_prandtl.xml as bench/footing.py and
tests/validation/footing_check.py run it: the case at a dp, speed and settlement, the pressure
q/c per mm of settlement from bodies.csv, and the options the soil-body benches share."""
import math
import os
import xml.etree.ElementTree as ET

from talus_tools import bodies
from talus_tools.paths import DEFAULT_TALUS, XML_CASES

CASE = os.path.join(XML_CASES, "footing_prandtl.xml")
B, C = 0.2, 1.0e4  # the case's footing width (m) and cohesion (Pa)
PRANDTL = 2 + math.pi


def make_case(dp, speed, settle_mm, soil_set):
    root = ET.parse(CASE).getroot()
    root.find("constants").set("dp", repr(dp))
    soil = root.find("materials/soil")
    for k, v in soil_set:
        soil.set(k, v)
    for box in root.findall("geometry/box"):
        if box.get("name") == "footing":  # 3 dp thick above the soil's surface at y = 0.5
            x1 = box.get("max").split()[0]
            box.set("max", "%s %r" % (x1, 0.5 + 3 * dp))
    duration = settle_mm / 1000.0 / speed
    rect = root.find("motion/body/rect")
    rect.set("duration", repr(duration))
    rect.set("vel", "0 %r" % -speed)
    ex = root.find("execution")
    ex.set("tmax", repr(duration))
    ex.set("tout", repr(duration / 4))
    root.find("output").set("bodies_every", repr(duration / 100))
    return ET.tostring(root, encoding="unicode")


def pressure_per_mm(bodies_csv, settle_mm):
    """Mean q/c over each mm of settlement (uy is the footing's displacement, negative down)."""
    f = bodies.body(bodies.read(bodies_csv), "footing", bodies_csv)
    means = []
    for k in range(settle_mm):
        q = [fy / (B * C) for fy, uy in zip(f["fy"], f["uy"]) if k < -1000 * uy <= k + 1 + 1e-9]
        means.append(sum(q) / len(q) if q else float("nan"))
    return means


def add_run_args(ap):
    """The options every soil-body bench shares: --set, --threads, --outdir, --talus."""
    ap.add_argument("--set", action="append", default=[], metavar="ATTR=VALUE",
                    help="an attribute of <soil> (repeatable)")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--outdir")
    ap.add_argument("--talus", default=DEFAULT_TALUS)


def soil_settings(args):
    """--set ATTR=VALUE options as (attr, value) pairs."""
    return [tuple(s.split("=", 1)) for s in args.set]

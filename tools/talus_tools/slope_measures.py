"""Measures of the slope study (docs/study.md) that follow the soil as a body, so that no single
particle can spoil them, unlike the material probes P1 and P2 (a few particles within 1.2 dp):

  window probes   P1w, P2w: the mean displacement (ux, uy, R = |mean u|) of the soil particles
                  whose INITIAL position lies within WINDOW of the probe point, and their number
  toe run-out     the distance from the initial toe x_toe to the x beyond which only
                  RUNOUT_AREA of soil lies (m, positive in front of the toe; at t = 0 it is
                  already about -0.3 m, the lattice's thin wedge at the toe)
  front advance   how far that front has moved since t = 0 (m): the run-out less its value on
                  the initial positions
  displaced area  the soil area whose displacement is at least U_MOVED (m^2 per metre)
  slip depth      below P1: the depth from the initial slope top (y = H) to the lowest initial
                  position that moved at least U_MOVED, within SLIP_HALF_WIDTH of P1's x, plus
                  dp / 2 (that particle's cell); 0 when nothing there moved that much

Only the /soil/ group of a snapshot counts: its particles carry `disp` = pos - initial pos
(docs/case-format.md, "Snapshot columns"). Rock particles (/rock/) and walls (parts/solid.h5)
are never soil. Each soil particle stands for dp^2 of soil (m^2 per metre of depth in 2D).

  from talus_tools import slope_measures as sm
  geo = sm.geometry_from_xml("out/study_dp005/cases/N45.xml")     # or sm.study_geometry(45, 12, 0.05)
  m = sm.read_run("out/study_dp005/runs/N45", geo, time=5.0)      # m["P1w_R"], m["runout_m"], ...
  m = sm.measures(pos, disp, geo)                                   # the same on arrays

The measures are pure functions of numpy arrays (pos and disp n x 2 or n x 3; only x and y are
used); the geometry comes as arguments (Geometry). numpy and h5py only.
"""
import importlib.util
import math
import os
import xml.etree.ElementTree as ET
from typing import NamedTuple

import h5py
import numpy as np

from talus_tools import snapshots
from talus_tools.errors import ReadError
from talus_tools.paths import REPO

# The radius (m) of the window probes: 5 dp at dp 0.1 and 10 dp at dp 0.05 m (about 80 and 310
# particles), so that one particle weighs at most about 1 %; it equals P1's depth, so P1's
# window reaches the slope top and the crest edge but not beyond them.
WINDOW = 0.5
# The soil area (m^2 per metre) allowed in front of the run-out: 5 particles at dp 0.1 and 20 at
# dp 0.05 m, so that a single particle (or a few) thrown ahead cannot move the front.
RUNOUT_AREA = 0.05
# The displacement (m) from which soil counts as moved (slid): 5 dp at dp 0.1 and 10 dp at 0.05 m.
# It lies above the settling of a slope that stands (N35 at dp 0.05 m settles by 0.114 m at its
# top by 5 s, which 0.1 m would count as a slide 56 m^2 large and 2.95 m deep) and far below the
# metres that a failing slope's block travels.
U_MOVED = 0.5
# Half the width (m) of the column below P1 that the slip depth reads, half the window, so that
# it reads the depth at P1's x: 10 particle columns at dp 0.05 m, 6 at dp 0.1 m (two on its edges).
SLIP_HALF_WIDTH = 0.25
# The snapshot group that holds the soil (one group per continuum module; rocks are /rock/).
SOIL_GROUP = "soil"
# Round-off allowance on window and column edges (m) and on RUNOUT_AREA / dp^2 (particles):
# lattice positions that lie on an edge in exact arithmetic count as inside.
EPS = 1e-9

COLUMNS = ("P1w_ux", "P1w_uy", "P1w_R", "P1w_n", "P2w_ux", "P2w_uy", "P2w_R", "P2w_n",
           "runout_m", "front_advance_m", "displaced_area_m2", "slip_depth_m")


class Geometry(NamedTuple):
    """A slope case: probe points P1, P2 (x, y), the initial toe x_toe and slope height H (m),
    the particle spacing dp (m)."""
    p1: tuple
    p2: tuple
    x_toe: float
    H: float
    dp: float


def _xy(a):
    a = np.asarray(a, dtype=float)
    if a.ndim != 2 or a.shape[1] < 2:
        raise ValueError("positions and displacements must be n x 2 or n x 3 arrays")
    return a[:, :2]


def initial_positions(pos, disp):
    """The positions at t = 0 (n x 2) of particles at pos with displacement disp."""
    return _xy(pos) - _xy(disp)


def window_mean(pos0, disp, point, radius=WINDOW):
    """(ux, uy, R, n): the mean displacement of the particles whose initial position pos0 lies
    within radius of point, R = |mean u|, and their number n (NaN means when n = 0)."""
    p0, u = _xy(pos0), _xy(disp)
    sel = np.hypot(p0[:, 0] - point[0], p0[:, 1] - point[1]) <= radius + EPS
    n = int(np.count_nonzero(sel))
    if n == 0:
        return math.nan, math.nan, math.nan, 0
    ux, uy = (float(v) for v in u[sel].mean(axis=0))
    return ux, uy, math.hypot(ux, uy), n


def runout(pos, x_toe, dp, area=RUNOUT_AREA):
    """The run-out (m) in front of the initial toe x_toe: x_f - x_toe, where x_f is the x of the
    particle centre beyond which (strictly) at most `area` of soil lies, each particle counting
    dp^2; that is the (k+1)-th largest x with k = floor(area / dp^2). Negative while the front
    has not reached the toe. NaN for no particle."""
    x = np.sort(_xy(pos)[:, 0])[::-1]
    if x.size == 0:
        return math.nan
    k = min(int(math.floor(area / (dp * dp) + EPS)), x.size - 1)
    return float(x[k]) - x_toe


def displaced_area(disp, dp, u_moved=U_MOVED):
    """The area (m^2 per metre) of the particles with |u| >= u_moved, each counting dp^2."""
    u = _xy(disp)
    return int(np.count_nonzero(np.hypot(u[:, 0], u[:, 1]) >= u_moved)) * dp * dp


def slip_depth(pos0, disp, x_probe, H, dp, half_width=SLIP_HALF_WIDTH, u_moved=U_MOVED):
    """The depth (m) of the slip below x_probe: among the particles whose initial x is within
    half_width of x_probe and which moved |u| >= u_moved, H minus the lowest initial y, plus
    dp / 2 (the particle's cell reaches that far down). 0 when none moved that much."""
    p0, u = _xy(pos0), _xy(disp)
    sel = (np.abs(p0[:, 0] - x_probe) <= half_width + EPS) & (np.hypot(u[:, 0], u[:, 1]) >= u_moved)
    if not np.any(sel):
        return 0.0
    return float(H - p0[sel, 1].min() + dp / 2)


def measures(pos, disp, geo):
    """{column: value} of COLUMNS for the soil particles at pos with displacement disp."""
    p0 = initial_positions(pos, disp)
    out = {}
    for name, point in (("P1w", geo.p1), ("P2w", geo.p2)):
        ux, uy, r, n = window_mean(p0, disp, point)
        out.update({name + "_ux": ux, name + "_uy": uy, name + "_R": r, name + "_n": n})
    out["runout_m"] = runout(pos, geo.x_toe, geo.dp)
    out["front_advance_m"] = out["runout_m"] - runout(p0, geo.x_toe, geo.dp)
    out["displaced_area_m2"] = displaced_area(disp, geo.dp)
    out["slip_depth_m"] = slip_depth(p0, disp, geo.p1[0], geo.H, geo.dp)
    return out


# ---- the geometry of a case ----

def _study_cases():
    """tools/study_cases.py as a module: from tools/ on the path (PYTHONPATH=tools, as the tests
    and study scripts run), else from the repository beside this package (pip install -e)."""
    try:
        import study_cases
        return study_cases
    except ImportError:
        path = os.path.join(REPO, "tools", "study_cases.py")
        spec = importlib.util.spec_from_file_location("study_cases", path)
        if spec is None or not os.path.exists(path):
            raise ReadError(f"{path}: missing (the study's case generator)") from None
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        return mod


def study_geometry(angle_deg, height, dp):
    """The Geometry of the study case of slope angle angle_deg and height H (m) at dp, as
    tools/study_cases.py writes it: P1 0.5 m behind the crest edge and 0.5 m deep, P2 1 m inside
    the toe and 0.25 m above the base."""
    sc = _study_cases()
    poly = sc.slope_polygon(height, angle_deg)
    x_toe, (x_edge, _) = poly[1][0], poly[2]
    return Geometry((x_edge - 0.5, height - 0.5), (x_toe - 1.0, 0.25), x_toe, float(height), float(dp))


def geometry_from_xml(path):
    """The Geometry of a study case file (tools/study_cases.py): dp from <constants>, H and the toe
    from the soil <polygon> (the highest point, the farthest point at the base), P1 and P2 from
    the <material> probes of those names. ReadError names the file and what is missing."""
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        raise ReadError(f"{path}: cannot read the case ({e})") from None

    def floats(text, what):
        try:
            return [float(v) for v in text.split()]
        except (AttributeError, ValueError):
            raise ReadError(f"{path}: {what} is not a list of numbers") from None

    const = root.find("constants")
    if const is None or const.get("dp") is None:
        raise ReadError(f"{path}: no <constants dp=...>")
    dp = floats(const.get("dp"), "dp")[0]
    soils = {m.get("name") for m in root.iter("soil")}
    polys = [p for p in root.iter("polygon") if p.get("material") in soils]
    if len(polys) != 1:
        raise ReadError(f"{path}: needs one soil <polygon>, found {len(polys)}")
    v = floats(polys[0].get("points"), "the soil polygon's points")
    pts = list(zip(v[0::2], v[1::2]))
    y0 = min(y for _, y in pts)
    H = max(y for _, y in pts) - y0
    x_toe = max(x for x, y in pts if y == y0)
    probes = {p.get("name"): p.get("pos") for p in root.iter("material") if p.get("pos") is not None}
    for name in ("P1", "P2"):
        if name not in probes:
            raise ReadError(f"{path}: no <material name=\"{name}\" pos=...> probe")
    p1, p2 = (tuple(floats(probes[n], n + " pos")[:2]) for n in ("P1", "P2"))
    return Geometry(p1, p2, x_toe, H, dp)


def rock_coupling_from_xml(path):
    """The soil-rock coupling of a study case file: "none" without a <rock> material, else its
    soil's rock_stress ("adami" when the attribute is absent, the solver's default)."""
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        raise ReadError(f"{path}: cannot read the case ({e})") from None
    if root.find(".//materials/rock") is None:
        return "none"
    stresses = {m.get("rock_stress", "adami") for m in root.iter("soil")}
    if len(stresses) != 1:
        raise ReadError(f"{path}: its soils disagree on rock_stress ({', '.join(sorted(stresses))})")
    return stresses.pop()


# ---- one run ----

def nearest_snapshot(run_dir, time):
    """(path, t) of the snapshot of run_dir whose time is nearest `time` (the earlier on a tie).
    A missing directory or no snapshot raises ReadError."""
    best = None
    for path in snapshots.paths(run_dir):
        t = snapshots.time_of(path)
        if best is None or abs(t - time) < abs(best[1] - time) - 1e-12:
            best = (path, t)
    return best


def read_soil(path):
    """{"pos", "disp", "id", "time", "step"} of the /soil/ group of one snapshot."""
    return snapshots.read_group(path, SOIL_GROUP, ("pos", "disp", "id"))


def read_run(run_dir, geo, time):
    """The measures (measures()) of run_dir at the snapshot nearest `time`, plus "time_s" (the
    snapshot's time) and "snapshot" (its path). Where run_dir/case.h5 has a dp, it must be
    geo.dp (the case file and the run belong together), else ReadError."""
    case = os.path.join(run_dir, "case.h5")
    if os.path.exists(case):
        try:
            with h5py.File(case, "r") as f:
                dp = float(f.attrs["dp"]) if "dp" in f.attrs else None
        except OSError as e:
            raise ReadError(f"{case}: cannot open as HDF5 ({e})") from None
        if dp is not None and abs(dp - geo.dp) > 1e-9 * geo.dp:
            raise ReadError(f"{case}: dp {dp:g} m, but the case file gives {geo.dp:g} m")
    path, t = nearest_snapshot(run_dir, time)
    soil = read_soil(path)
    out = measures(soil["pos"], soil["disp"], geo)
    out["time_s"] = t
    out["snapshot"] = path
    return out

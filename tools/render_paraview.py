"""Render frames of a Talus run with ParaView (needs pvbatch or pvpython, and a display; without
one, tools/xvfb.sh gives a virtual one. Debian: apt-get install paraview xvfb, or
tools/setup.sh --tests):

  tools/xvfb.sh pvbatch tools/render_paraview.py RUN [PATTERN] [TIMES] [FIELD] [options]

  RUN       OUTDIR/parts.xmf or OUTDIR/vtk/parts.pvd of a run (a bare name, a relative or an
            absolute path)
  PATTERN   output PNG, with one %-format for the time (default: frame_%.2f.png beside RUN)
  TIMES     comma-separated times in s, or "last" (the default): each is drawn at the nearest
            snapshot
  FIELD     what colours the fluid or soil (default vel; a vector is drawn as its magnitude)

  --range=MIN,MAX   fix the colour range (default: the fluid's or soil's own range of FIELD at
                    each drawn time). One word with "=": pvbatch turns a lone "-2000" into
                    "--2000" before the script sees it
  --size W H        image size in pixels (default: 1200 wide, and in 2D as high as the
                    particles' aspect asks, at least 300)
  --legend FILE     also write FILE (JSON): per frame the time, the field and its range, and
                    the colours used (the map's samples, the rocks' palette, the walls' grey and
                    the background), for checking a frame by its pixels

What is drawn: every particle as a disc that covers its dp x dp cell (radius dp/sqrt(2)), with
dp the case's particle spacing from the <Information Name="dp"> of parts.xmf, so the particles
tile the material as they do in the run. The fluid or soil is coloured by FIELD (map "Viridis"), each rock by its body index
from a palette of warm colours, the walls grey, on a white background, with a colour bar and
the time.

Example: tools/xvfb.sh pvbatch tools/render_paraview.py out/slope45_earth_rock/parts.xmf \\
             out/slope45_earth_rock/frame_%.2f.png 1,2.5,5 vel
"""
import argparse
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

from paraview import simple

SOIL_MAP = "Viridis (matplotlib)"
# Rocks: one colour per body (index mod 8), warm hues far from every colour of SOIL_MAP.
ROCK_PALETTE = [
    (0.84, 0.15, 0.16), (1.00, 0.50, 0.05), (0.55, 0.34, 0.29), (0.89, 0.47, 0.76),
    (0.74, 0.18, 0.39), (0.96, 0.65, 0.51), (0.60, 0.00, 0.00), (0.85, 0.37, 0.01),
]
WALL_GREY = (0.55, 0.55, 0.55)
BACKGROUND = (1.0, 1.0, 1.0)
UNITS = {"vel": "m/s", "p": "Pa", "rho": "kg/m^3", "mass": "kg", "stress": "Pa", "disp": "m",
         "eps_p": "-", "force": "N"}
FILL_W, FILL_H = 0.92, 0.80  # the share of a 2D image's width and height the particles fill
# What the `group` array of the VTU files means (talus vtk).
GROUP_WALL, GROUP_CONTINUUM, GROUP_ROCK = 0, 1, 2


def fail(msg):
    sys.exit(f"render_paraview: {msg}")


def case_information(run):
    """dimension and dp from the <Information> elements of OUTDIR/parts.xmf."""
    path = os.path.abspath(run)
    outdir = os.path.dirname(path)
    if path.endswith(".pvd"):
        outdir = os.path.dirname(outdir)  # OUTDIR/vtk/parts.pvd
    xmf = os.path.join(outdir, "parts.xmf")
    if not os.path.exists(xmf):
        fail(f"{xmf}: not found (the run's parts.xmf holds dp)")
    info = {e.get("Name"): e.get("Value") for e in ET.parse(xmf).getroot().iter("Information")}
    if "dp" not in info or "dimension" not in info:
        fail(f"{xmf}: no <Information Name=\"dp\"> (an older talus wrote it: run the case again)")
    return int(info["dimension"]), float(info["dp"])


class Xdmf:
    """parts.xmf through ParaView's XDMF (Xdmf2) reader: it keeps the block names (the Xdmf3
    readers drop them, and cannot open a bare file name)."""

    def __init__(self, path):
        self.reader = simple.XDMFReader(FileNames=[path])
        self.times = list(self.reader.TimestepValues or [0.0])

    def parts(self, t):
        """{"continuum" | "rock" | "wall": source} at time t."""
        self.reader.UpdatePipeline(t)
        tree = self.reader.GetDataInformation().DataInformation.GetHierarchy()
        out = {}
        for node in tree.GetChildNodes(0):
            # The reader labels a grid "soil", "soil[1]", ... by its time index.
            label = tree.GetAttributeOrDefault(node, "label", "").split("[")[0]
            kind = {"solid": "wall", "rock": "rock", "soil": "continuum", "fluid": "continuum"}.get(label)
            if kind:
                out[kind] = simple.ExtractBlock(Input=self.reader,
                                                Selectors=["/Root/" + tree.GetNodeName(node)])
        return out


class Pvd:
    """vtk/parts.pvd: one grid per snapshot; its `group` array tells the parts apart."""

    def __init__(self, path):
        self.reader = simple.PVDReader(FileName=path)
        self.times = list(self.reader.TimestepValues or [0.0])
        self.cache = None

    def parts(self, t):
        if self.cache is None:
            self.cache = {}
            for kind, g in (("wall", GROUP_WALL), ("continuum", GROUP_CONTINUUM), ("rock", GROUP_ROCK)):
                self.cache[kind] = simple.Threshold(Input=self.reader, Scalars=["POINTS", "group"],
                                                    LowerThreshold=g - 0.5, UpperThreshold=g + 0.5,
                                                    ThresholdMethod="Between")
        out = {}
        for kind, src in self.cache.items():
            src.UpdatePipeline(t)
            if src.GetDataInformation().GetNumberOfPoints() > 0:
                out[kind] = src
        return out


def as_discs(display, dp, layer):
    """Each particle a flat disc of radius dp/sqrt(2), the circle through the corners of its
    dp x dp cell, so that the discs of a lattice cover it without gaps. Layers keep rocks over
    soil over walls (in 2D a depth offset that the parallel projection does not show)."""
    display.SetRepresentationType("Point Gaussian")
    display.ShaderPreset = "Plain circle"
    display.ScaleByArray = 0
    display.GaussianRadius = dp / math.sqrt(2)
    display.Ambient, display.Diffuse = 1.0, 0.0  # flat colours, as in the map
    display.Position = [0, 0, 0.01 * dp * layer]


def bounds(parts):
    lo = [min(p.GetDataInformation().GetBounds()[2 * a] for p in parts) for a in range(3)]
    hi = [max(p.GetDataInformation().GetBounds()[2 * a + 1] for p in parts) for a in range(3)]
    return lo, hi


def image_size(parts, dim, width):
    """In 2D an image of the given width whose height follows the drawn particles' aspect
    (with room for the colour bar above them); in 3D a 12:7 image."""
    if dim != 2:
        return [width, round(width * 7 / 12)]
    lo, hi = bounds(parts)
    aspect = (hi[1] - lo[1]) / max(hi[0] - lo[0], 1e-30)
    return [width, int(min(max(width * aspect * FILL_W / FILL_H, 300), 2 * width))]


def fit_camera(view, parts, dim, size):
    """A 2D view that the drawn particles fill (with a margin); in 3D an oblique view."""
    lo, hi = bounds(parts)
    centre = [(l + h) / 2 for l, h in zip(lo, hi)]
    if dim == 2:
        view.CameraParallelProjection = 1
        view.CameraViewUp = [0, 1, 0]
        aspect = size[0] / size[1]
        # The particles fill 92 % of the width and 80 % of the height, from 4 % above the
        # bottom (the colour bar sits above them).
        half = 0.5 * max((hi[1] - lo[1]) / FILL_H, (hi[0] - lo[0]) / (FILL_W * aspect))
        shift = (0.5 - (0.04 + FILL_H / 2)) * 2 * half
        view.CameraParallelScale = half
        view.CameraFocalPoint = [centre[0], centre[1] + shift, centre[2]]
        view.CameraPosition = [centre[0], centre[1] + shift, centre[2] + 10 * (hi[0] - lo[0] + 1)]
    else:
        view.CameraParallelProjection = 0
        view.CameraFocalPoint = centre
        view.CameraPosition = [centre[0] + 1, centre[1] - 1, centre[2] + 0.8]
        view.CameraViewUp = [0, 0, 1]
        view.ResetCamera(False)


def field_range(src, field, t):
    src.UpdatePipeline(t)
    arr = src.PointData[field]
    lo, hi = arr.GetRange(-1 if arr.GetNumberOfComponents() > 1 else 0)
    if not hi > lo:  # a uniform field (a run at rest): a range around it
        pad = max(abs(lo), 1.0) * 1e-3
        lo, hi = lo - pad, hi + pad
    return lo, hi


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("run")
    ap.add_argument("pattern", nargs="?")
    ap.add_argument("times", nargs="?", default="last")
    ap.add_argument("field", nargs="?", default="vel")
    ap.add_argument("--range", metavar="MIN,MAX", type=lambda v: [float(x) for x in v.split(",")])
    ap.add_argument("--size", nargs=2, type=int, metavar=("W", "H"))
    ap.add_argument("--legend", metavar="FILE")
    args = ap.parse_args()
    if args.range is not None and len(args.range) != 2:
        fail("--range takes MIN,MAX")

    path = os.path.abspath(args.run)
    if not os.path.exists(path):
        fail(f"{args.run}: not found")
    dim, dp = case_information(path)
    data = Pvd(path) if path.endswith(".pvd") else Xdmf(path)
    pattern = args.pattern or os.path.join(os.path.dirname(path), "frame_%.2f.png")
    if args.times == "last":
        times = [data.times[-1]]
    else:
        times = [min(data.times, key=lambda s: abs(s - float(t))) for t in args.times.split(",")]

    view = simple.CreateView("RenderView")
    view.OrientationAxesVisibility = 0
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = list(BACKGROUND)
    if hasattr(view, "EnableRenderOnInteraction"):
        view.EnableRenderOnInteraction = 0

    lut = simple.GetColorTransferFunction(args.field)
    lut.ApplyPreset(SOIL_MAP, True)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.VectorMode = "Magnitude"
    rock_lut = simple.GetColorTransferFunction("rock_colour")
    rock_lut.InterpretValuesAsCategories = 1
    rock_lut.Annotations = sum(([str(k), str(k)] for k in range(len(ROCK_PALETTE))), [])
    rock_lut.IndexedColors = [c for rgb in ROCK_PALETTE for c in rgb]

    legend = []
    for t in times:
        for src in list(simple.GetSources().values()):
            if src is not data.reader:
                simple.Hide(src, view)
        parts = data.parts(t)
        if "continuum" not in parts:
            fail(f"{args.run}: no fluid or soil at t = {t:g} s")
        cont = parts["continuum"]
        if args.field not in cont.PointData.keys():
            fail(f"{args.run}: the fluid or soil has no field '{args.field}' "
                 f"(it has {', '.join(sorted(cont.PointData.keys()))})")
        lo, hi = args.range if args.range else field_range(cont, args.field, t)

        view.ViewTime = t
        if "wall" in parts:
            d = simple.Show(parts["wall"], view)
            as_discs(d, dp, 0)
            simple.ColorBy(d, None)
            d.AmbientColor = d.DiffuseColor = list(WALL_GREY)
        if "rock" in parts:
            colour = simple.Calculator(Input=parts["rock"], ResultArrayName="rock_colour",
                                       Function=f"body - {len(ROCK_PALETTE)}*floor(body/{len(ROCK_PALETTE)})")
            d = simple.Show(colour, view)
            as_discs(d, dp, 2)
            simple.ColorBy(d, ("POINTS", "rock_colour"))
            d.LookupTable = rock_lut
            d.SetScalarBarVisibility(view, False)
        d = simple.Show(cont, view)
        as_discs(d, dp, 1)
        simple.ColorBy(d, ("POINTS", args.field, "Magnitude"))
        d.LookupTable = lut
        lut.RescaleTransferFunction(lo, hi)  # after ColorBy, which rescales to the data
        d.SetScalarBarVisibility(view, True)
        bar = simple.GetScalarBar(lut, view)
        unit = UNITS.get(args.field, "")
        bar.Title = args.field + (" magnitude" if cont.PointData[args.field].GetNumberOfComponents() > 1
                                  else "") + (f" [{unit}]" if unit else "")
        bar.ComponentTitle = ""
        bar.Orientation = "Horizontal"
        bar.WindowLocation = "Upper Right Corner"
        bar.TitleColor = bar.LabelColor = [0, 0, 0]
        label = simple.Text(Text=f"t = {t:.2f} s")
        td = simple.Show(label, view)
        td.Color = [0, 0, 0]
        td.WindowLocation = "Upper Left Corner"

        size = args.size or image_size(list(parts.values()), dim, 1200)
        view.ViewSize = list(size)
        simple.Render(view)  # the first render resets the camera; the fit comes after it
        fit_camera(view, list(parts.values()), dim, size)
        simple.Render(view)
        out = pattern % t if "%" in pattern else pattern
        simple.SaveScreenshot(out, view, ImageResolution=list(size),
                              TransparentBackground=0)
        print(f"wrote {out}: t = {t:g} s, {args.field} in [{lo:.4g}, {hi:.4g}], dp = {dp:g} m")
        ctf = lut.GetClientSideObject()

        def colour(v):
            rgb = [0.0, 0.0, 0.0]
            ctf.GetColor(v, rgb)
            return rgb
        legend.append({
            "file": out, "time": t, "field": args.field, "dp": dp,
            "range": [lut.RGBPoints[0], lut.RGBPoints[-4]],  # as drawn
            "map": SOIL_MAP,
            "map_colours": [colour(lo + (hi - lo) * k / 63) for k in range(64)],
            "rock_palette": [list(c) for c in ROCK_PALETTE] if "rock" in parts else [],
            "wall_colour": list(WALL_GREY) if "wall" in parts else None,
            "background": list(BACKGROUND),
        })
        simple.Delete(label)
    if args.legend:
        with open(args.legend, "w") as f:
            json.dump(legend, f, indent=1)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Issue 13's rectilinear rows: hexray's sampled ray caster against VTK 9.1's
vtkFixedPointVolumeRayCastMapper, like for like, in one run.

Rows (512x512 unless --size, black background, every pixel traced on both
sides: hexray with [render] adaptive_tolerance = 0, VTK with
AutoAdjustSampleDistances off and ImageSampleDistance 1):
  iron          ../shared/data/rectilinear/ironProt.vtk (68^3 bytes), step 0.5
  iron_shaded   the same, lit (Phong; hexray: one directional light along the
                view, VTK: its headlight), ambient 0.3 diffuse 0.7 specular 0.3
                power 32 on both sides
  blobs256      hexray's gaussian_blobs on 256^3 float nodes over [-1, 1]^3,
                made by hexray (source = "generate:gaussian_blobs") and, for
                VTK, by vtkArrayCalculator from the same formula
                (src/grid/analytic_volume.cpp); step half the spacing
Both sides sample at the same distance with opacity corrected for it against
the same unit distance (1 world unit), through matching piecewise-linear
colour and opacity maps, trilinear interpolation. hexray is timed with the "sampled"
integration, which is what VTK's mapper does, and with its default,
"preintegrated" (a pre-integration table per step, as the rectilinear
marcher has it; --integration picks), each against the same VTK frame.

Rounds are interleaved (every row's hexray frame, then VTK's, then the next
row), and each figure is the median over rounds; VTK's figure per round is
the median of --frames frames after an untimed first. hexray's is its
--stats render_ms (the frame loop; loading and the first frame's tables are
not in VTK's figure either). Prints one JSON line; per row the box samples
and cells (over all pixel-centre rays, before skipping and early
termination) and, for each caster, ns per box sample and per cell crossed,
per core (ms · threads / count).

    xvfb-run -a -s "-screen 0 1024x768x24" /usr/bin/python3 bench/vtk_rectilinear.py \\
        [--rounds 3] [--hexray build/hexray] [--threads 2] [--size 512] [--rows iron,iron_shaded,blobs256]
        [--integration sampled,preintegrated] [--baseline path/to/another/hexray]

--baseline times a second hexray build on the same scenes in every round,
right after this one (before and after a change, interleaved in one run);
its figures are each integration's "baseline_median" and "baseline_ratio".
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import vtk  # noqa: E402  (python3-vtk9)

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, ".."))
IRON = os.path.normpath(os.path.join(ROOT, "..", "shared", "data", "rectilinear", "ironProt.vtk"))

# VTK's SimpleRayCast example's maps for ironProt.
IRON_COLORS = [(0.0, 0.0, 0.0, 0.0), (64.0, 1.0, 0.0, 0.0), (128.0, 0.0, 0.0, 1.0), (192.0, 0.0, 1.0, 0.0),
               (255.0, 0.0, 0.2, 0.0)]
IRON_OPACITY = [(20.0, 0.0), (255.0, 0.2)]
# scenes/rectilinear.toml's maps for the blobs.
BLOB_COLORS = [(0.05, 0.1, 0.2, 0.8), (0.3, 0.2, 0.6, 1.0), (0.6, 1.0, 0.7, 0.2), (1.0, 1.0, 0.2, 0.1)]
BLOB_OPACITY = [(0.05, 0.0), (0.3, 0.05), (0.6, 0.3), (1.0, 0.8)]
BUMPS = [((-0.40, -0.30, 0.20), 1.0, 0.35), ((0.45, 0.25, -0.20), 0.8, 0.30),
         ((0.10, 0.50, 0.45), 0.6, 0.25), ((-0.20, -0.50, -0.50), 0.7, 0.30)]
MATERIAL = {"ambient": 0.3, "diffuse": 0.7, "specular": 0.3, "shininess": 32.0}


def view(lo, hi):
    centre = [0.5 * (a + b) for a, b in zip(lo, hi)]
    size = sum((b - a) ** 2 for a, b in zip(lo, hi)) ** 0.5
    eye = [c + size * d for c, d in zip(centre, (0.9, 0.6, 1.2))]
    return eye, centre, 30.0


ROWS = {
    "iron": {"lo": (0, 0, 0), "hi": (67, 67, 67), "spacing": 1.0, "step": 0.5, "shaded": False},
    "iron_shaded": {"lo": (0, 0, 0), "hi": (67, 67, 67), "spacing": 1.0, "step": 0.5, "shaded": True},
    "blobs256": {"lo": (-1, -1, -1), "hi": (1, 1, 1), "spacing": 2.0 / 255.0, "step": 0.5 * 2.0 / 255.0,
                 "shaded": False},
}


def toml_list(values):
    return "[" + ", ".join(repr(float(v)) if not isinstance(v, (list, tuple)) else toml_list(v) for v in values) + "]"


def hexray_scene(name, row, size, folder, integration):
    eye, centre, fov = view(row["lo"], row["hi"])
    iron = name.startswith("iron")
    colors, opacity = (IRON_COLORS, IRON_OPACITY) if iron else (BLOB_COLORS, BLOB_OPACITY)
    # hexray's transfer points: [value, r, g, b, opacity], one list for both maps.
    values = sorted({c[0] for c in colors} | {o[0] for o in opacity})
    ctf, otf = vtk_maps(colors, opacity)
    points = [[v, *ctf.GetColor(v), otf.GetValue(v)] for v in values]
    source = f'file = "{IRON}"' if iron else 'source = "generate:gaussian_blobs"\ndims = [256, 256, 256]'
    direction = [c - e for c, e in zip(centre, eye)]
    lines = [
        "[image]", f"width = {size}", f"height = {size}", "background = [0.0, 0.0, 0.0]",
        "[render]", "adaptive_tolerance = 0.0", f'integration = "{integration}"', f"step = {row['step']!r}",
        "[camera]", f"eye = {toml_list(eye)}", f"look_at = {toml_list(centre)}", f"fov = {fov}",
        "[[light]]", 'type = "directional"', f"direction = {toml_list(direction)}", "intensity = 1.0",
        "[[object]]", 'type = "rectilinear_volume"', source,
        f"transfer = {{ points = {toml_list(points)}, opacity_unit = 1.0 }}",
        f"shading = {'true' if row['shaded'] else 'false'}",
        "material = { " + ", ".join(f"{k} = {v}" for k, v in MATERIAL.items()) + " }",
    ]
    path = os.path.join(folder, f"{name}.toml")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def vtk_maps(colors, opacity):
    ctf = vtk.vtkColorTransferFunction()
    for v, r, g, b in colors:
        ctf.AddRGBPoint(v, r, g, b)
    otf = vtk.vtkPiecewiseFunction()
    for v, a in opacity:
        otf.AddPoint(v, a)
    return ctf, otf


def blobs_image(n):
    image = vtk.vtkImageData()
    image.SetDimensions(n, n, n)
    image.SetOrigin(-1.0, -1.0, -1.0)
    s = 2.0 / (n - 1)
    image.SetSpacing(s, s, s)
    calc = vtk.vtkArrayCalculator()
    calc.SetInputData(image)
    calc.SetAttributeTypeToPointData()
    calc.AddCoordinateScalarVariable("x", 0)
    calc.AddCoordinateScalarVariable("y", 1)
    calc.AddCoordinateScalarVariable("z", 2)
    terms = [f"{h}*exp(-((x-({c[0]}))^2+(y-({c[1]}))^2+(z-({c[2]}))^2)/{2.0 * sg * sg})" for c, h, sg in BUMPS]
    calc.SetFunction("+".join(terms))
    calc.SetResultArrayName("value")
    calc.SetResultArrayType(vtk.VTK_FLOAT)
    calc.Update()
    out = vtk.vtkImageData()
    out.ShallowCopy(calc.GetOutput())
    out.GetPointData().SetScalars(out.GetPointData().GetArray("value"))
    return out


class VtkRow:
    def __init__(self, name, row, size):
        iron = name.startswith("iron")
        if iron:
            reader = vtk.vtkStructuredPointsReader()
            reader.SetFileName(IRON)
            reader.Update()
            data = reader.GetOutput()
        else:
            data = blobs_image(256)
        colors, opacity = (IRON_COLORS, IRON_OPACITY) if iron else (BLOB_COLORS, BLOB_OPACITY)
        ctf, otf = vtk_maps(colors, opacity)
        prop = vtk.vtkVolumeProperty()
        prop.SetColor(ctf)
        prop.SetScalarOpacity(otf)
        prop.SetScalarOpacityUnitDistance(1.0)
        prop.SetInterpolationTypeToLinear()
        if row["shaded"]:
            prop.ShadeOn()
            prop.SetAmbient(MATERIAL["ambient"])
            prop.SetDiffuse(MATERIAL["diffuse"])
            prop.SetSpecular(MATERIAL["specular"])
            prop.SetSpecularPower(MATERIAL["shininess"])
        else:
            prop.ShadeOff()
        self.mapper = vtk.vtkFixedPointVolumeRayCastMapper()
        self.mapper.SetInputData(data)
        self.mapper.SetAutoAdjustSampleDistances(0)
        self.mapper.SetImageSampleDistance(1.0)
        self.mapper.SetSampleDistance(row["step"])
        volume = vtk.vtkVolume()
        volume.SetMapper(self.mapper)
        volume.SetProperty(prop)
        ren = vtk.vtkRenderer()
        ren.SetBackground(0.0, 0.0, 0.0)
        ren.AddVolume(volume)
        eye, centre, fov = view(row["lo"], row["hi"])
        cam = ren.GetActiveCamera()
        cam.SetPosition(*eye)
        cam.SetFocalPoint(*centre)
        cam.SetViewUp(0.0, 1.0, 0.0)
        cam.SetViewAngle(fov)
        ren.ResetCameraClippingRange()
        self.win = vtk.vtkRenderWindow()
        self.win.SetOffScreenRendering(1)
        self.win.SetSize(size, size)
        self.win.AddRenderer(ren)
        self.keep = (data, ctf, otf, prop, volume, ren)
        self.win.Render()  # setup, untimed

    def frame_ms(self, frames):
        times = []
        for _ in range(frames):
            t = time.perf_counter()
            self.win.Render()
            times.append(1000.0 * (time.perf_counter() - t))
        return statistics.median(times)

    def png(self, path):
        grab = vtk.vtkWindowToImageFilter()
        grab.SetInput(self.win)
        grab.ReadFrontBufferOff()
        grab.Update()
        writer = vtk.vtkPNGWriter()
        writer.SetFileName(path)
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()


def box_samples(row, size):
    """Sample positions inside the volume's box over all pixel-centre rays,
    and the cells those rays cross (cell faces passed, summed over the axes):
    the work both casters face before skipping and early termination."""
    eye, centre, fov = view(row["lo"], row["hi"])
    import math
    w = [c - e for c, e in zip(centre, eye)]
    norm = lambda v: [x / math.sqrt(sum(y * y for y in v)) for x in v]
    cross = lambda a, b: [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    w = norm(w)
    u = norm(cross(w, [0.0, 1.0, 0.0]))
    v = cross(u, w)
    half = math.tan(math.radians(fov) / 2.0)
    total = cells = 0.0
    for py in range(size):
        sy = (1.0 - 2.0 * (py + 0.5) / size) * half
        for px in range(size):
            sx = (2.0 * (px + 0.5) / size - 1.0) * half
            d = norm([w[i] + sx * u[i] + sy * v[i] for i in range(3)])
            t0, t1 = 0.0, float("inf")
            for a in range(3):
                if d[a] == 0.0:
                    continue
                n, f = (row["lo"][a] - eye[a]) / d[a], (row["hi"][a] - eye[a]) / d[a]
                t0, t1 = max(t0, min(n, f)), min(t1, max(n, f))
            if t1 > t0:
                total += (t1 - t0) / row["step"]
                cells += 1.0 + sum(abs(x) for x in d) * (t1 - t0) / row["spacing"]
    return total, cells


def hexray_ms(hexray, scene, threads, out, folder):
    run = subprocess.run([hexray, "render", scene, "-q", "--stats", "--threads", str(threads), "-o", out],
                         check=True, capture_output=True, text=True, cwd=folder)
    return json.loads(run.stdout.strip().splitlines()[-1])["render_ms"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--frames", type=int, default=3, help="VTK frames per round (median)")
    ap.add_argument("--hexray", default=os.path.join(ROOT, "build", "hexray"))
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--rows", default="iron,iron_shaded,blobs256")
    ap.add_argument("--integration", default="sampled,preintegrated",
                    help="hexray integrations timed against each VTK frame, comma-separated")
    ap.add_argument("--images", help="write each row's last frames here (NAME.png, NAME_vtk.png)")
    ap.add_argument("--baseline", help="another hexray build, timed beside this one in every round")
    args = ap.parse_args()
    names = args.rows.split(",")
    if any(n.startswith("iron") for n in names) and not os.path.exists(IRON):
        print(json.dumps({"skipped": f"{IRON} is absent"}))
        return 0
    if not os.access(args.hexray, os.X_OK):
        print(json.dumps({"skipped": f"{args.hexray} is not built"}))
        return 0
    vtk.vtkMultiThreader.SetGlobalMaximumNumberOfThreads(args.threads)
    integrations = args.integration.split(",")
    loads = []  # the machine is shared: the 1-minute load average at each round's start, and at the end
    with tempfile.TemporaryDirectory() as folder:
        scenes = {(n, i): hexray_scene(f"{n}_{i}", ROWS[n], args.size, folder, i) for n in names for i in integrations}
        renderers = {n: VtkRow(n, ROWS[n], args.size) for n in names}
        h = {key: [] for key in scenes}
        base = {key: [] for key in scenes}
        v = {n: [] for n in names}
        for _ in range(args.rounds):
            loads.append(os.getloadavg()[0])
            for n in names:
                for i in integrations:
                    out = os.path.join(args.images or folder, f"{n}_{i}.png")
                    h[(n, i)].append(hexray_ms(os.path.abspath(args.hexray), scenes[(n, i)], args.threads, out, folder))
                    if args.baseline:
                        base[(n, i)].append(hexray_ms(os.path.abspath(args.baseline), scenes[(n, i)], args.threads,
                                                      os.path.join(folder, "baseline.png"), folder))
                v[n].append(renderers[n].frame_ms(args.frames))
        if args.images:
            for n in names:
                renderers[n].png(os.path.join(args.images, f"{n}_vtk.png"))
    loads.append(os.getloadavg()[0])
    result = {"vtk": vtk.vtkVersion.GetVTKVersion(), "size": args.size, "threads": args.threads,
              "rounds": args.rounds, "load_1min": loads}
    for n in names:
        vm = statistics.median(v[n])
        samples, cells = box_samples(ROWS[n], args.size)
        per = lambda ms: round(ms * 1e6 * args.threads / samples, 1)  # ns per box sample per core
        per_cell = lambda ms: round(ms * 1e6 * args.threads / cells, 1)  # ns per cell crossed per core
        result[n] = {"vtk_ms": [round(x, 1) for x in v[n]], "vtk_median": round(vm, 1),
                     "box_samples_M": round(samples / 1e6, 2), "box_cells_M": round(cells / 1e6, 2),
                     "vtk_ns_per_sample_core": per(vm), "vtk_ns_per_cell_core": per_cell(vm)}
        for i in integrations:
            hm = statistics.median(h[(n, i)])
            result[n][i] = {"hexray_ms": h[(n, i)], "hexray_median": hm, "ratio": round(hm / vm, 3),
                            "hexray_ns_per_sample_core": per(hm), "hexray_ns_per_cell_core": per_cell(hm)}
            if args.baseline:
                bm = statistics.median(base[(n, i)])
                result[n][i].update({"baseline_ms": base[(n, i)], "baseline_median": bm,
                                     "baseline_ratio": round(bm / vm, 3), "baseline_ns_per_sample_core": per(bm)})
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""`hexray splat` against VTK 9.1 on the same points and grid: error and time.

Data sets (all points also written as binary PLY for hexray, or read by it
from the PLOT3D files themselves):
  fin     NASA's blunt fin nodes (40 x 32 x 32 = 40,960 points), density,
          hexray reading bluntfinxyz.bin + bluntfinq.bin itself; VTK's points
          from vtkMultiBlockPLOT3DReader (scalar function 100).
  cloud   1,000,000 points uniformly at random in [0, 1]^3 (seeded),
          value f = sin(2 pi x) cos(2 pi y) + z, known everywhere.
  shells  M's Table 3 shells (test_splat_shells.cpp): 30 x 60 x 80 nodes of
          radius 1..80, Mach 23.14550249/sqrt(s - 3) from shell 4, whose
          continuous form f(rho) = 23.14550249/sqrt(rho - 3) is the truth at
          nodes with rho in [4, 80].

Grid: the points' bounds, constant spacing, NXxNYxNZ. Radius r = M x mean of
the smallest and largest cell dimension (hexray's rule, M = 1) for all.
Methods, with the same r:
  hexray gaussian / density / zbuffer  whole process, wall clock (start-up,
                                       reading, splatting, writing the .vti)
  vtkGaussianSplatter    Radius = r / longest side, ExponentFactor = -N^2/2
                         (N = 2: hexray's exp(-d^2/2 sigma^2), sigma = r/N),
                         Sum accumulation, capping off: a density (sum of
                         w v, not divided by sum w), so no error is given
  vtkPointInterpolator   vtkGaussianKernel radius r, sharpness N/sqrt(2)
                         (the same exp), and vtkShepardKernel (power 2)
                         radius r; null points masked (vtkValidPointMask)
VTK times are Update() alone (reading and copying not counted), hexray's
the whole process; both as wall clock and as CPU time (all threads: the
process's for VTK, the child's rusage for hexray), since on a shared,
loaded machine the wall clock measures the other users as much as the code. Errors are
RMS (and max) over the filled nodes against the truth (fin: none known,
so none given). Prints one JSON line per (data set, dims, method).

    /usr/bin/python3 bench/vtk_splat.py [--rounds 3] [--hexray build/hexray] [--sets fin,cloud,shells]

With --speed it measures issue 14's speed target only: per data set and
dims, round by round interleaved (hexray gaussian, vtkGaussianSplatter,
vtkPointInterpolator Gaussian, hexray, ...) so all three see the same
machine; one JSON line each with the three medians, hexray's ratio to the
faster VTK (the target: at most 1/3), the splat phase's points per second
per core and the load average before and after; wall clock and CPU time
(all threads) each:

    /usr/bin/python3 bench/vtk_splat.py --speed --sets fin,cloud --rounds 3

--baseline PATH runs a second hexray (another tree's build) in the same
rounds, after ours, and adds its times and ratio to each row.
"""

import argparse
import json
import math
import os
import resource
import statistics
import subprocess
import tempfile
import time

import numpy as np
import vtk  # python3-vtk9
from vtk.util import numpy_support as nps

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.normpath(os.path.join(HERE, "..", "..", "shared", "data", "bluntfin"))
SIGMAS = 2.0


def write_ply(path, xyz, values):
    rec = np.empty(len(values), dtype=[("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("v", "<f4")])
    rec["x"], rec["y"], rec["z"], rec["v"] = xyz[:, 0], xyz[:, 1], xyz[:, 2], values
    with open(path, "wb") as f:
        f.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\n"
                 "property float y\nproperty float z\nproperty float v\nend_header\n" % len(values)).encode())
        f.write(rec.tobytes())
    return rec


def fin_points():
    reader = vtk.vtkMultiBlockPLOT3DReader()
    reader.SetXYZFileName(os.path.join(DATA, "bluntfinxyz.bin"))
    reader.SetQFileName(os.path.join(DATA, "bluntfinq.bin"))
    reader.AutoDetectFormatOn()
    reader.SetScalarFunctionNumber(100)
    reader.Update()
    block = reader.GetOutput().GetBlock(0)
    xyz = nps.vtk_to_numpy(block.GetPoints().GetData()).astype(np.float64)
    return xyz, nps.vtk_to_numpy(block.GetPointData().GetArray("Density")).astype(np.float32), None


def cloud_points(n=1000000):
    rng = np.random.default_rng(14)
    xyz = rng.random((n, 3), dtype=np.float64).astype(np.float32).astype(np.float64)
    return xyz, cloud_truth(xyz).astype(np.float32), cloud_truth


def cloud_truth(p):
    return np.sin(2 * np.pi * p[:, 0]) * np.cos(2 * np.pi * p[:, 1]) + p[:, 2]


def shell_truth(p):
    rho = np.linalg.norm(p, axis=1)
    out = np.full(len(rho), np.nan)
    ok = (rho >= 4.0) & (rho <= 80.0)
    out[ok] = 23.14550249 / np.sqrt(rho[ok] - 3.0)
    return out


def shells_points(ni=30, nj=60, nk=80):
    phi = np.linspace(0.0, np.pi, ni)
    theta = np.linspace(0.0, 2 * np.pi, nj)
    r = np.arange(1, nk + 1, dtype=np.float64)
    R, T, P = np.meshgrid(r, theta, phi, indexing="ij")  # k slowest, i fastest
    xyz = np.stack([R * np.cos(T) * np.sin(P), R * np.sin(T) * np.sin(P), R * np.cos(P)], axis=-1).reshape(-1, 3)
    xyz = xyz.astype(np.float32).astype(np.float64)
    s = R.reshape(-1)
    mach = np.where(s >= 4, 23.14550249 / np.sqrt(np.maximum(s - 3, 1e-9)), 0.0).astype(np.float32)
    return xyz, mach, shell_truth


def grid_of(xyz, dims):
    lo, hi = xyz.min(axis=0), xyz.max(axis=0)
    spacing = (hi - lo) / (np.array(dims) - 1)
    r = (spacing.min() + spacing.max()) / 2.0
    return lo, hi, spacing, r


def node_positions(lo, spacing, dims):
    i, j, k = np.meshgrid(*[np.arange(n) for n in dims], indexing="ij")
    p = np.stack([lo[0] + i * spacing[0], lo[1] + j * spacing[1], lo[2] + k * spacing[2]], axis=-1)
    return p.transpose(2, 1, 0, 3).reshape(-1, 3)  # x fastest


def errors(values, valid, truth_at_nodes):
    ok = valid & np.isfinite(truth_at_nodes)
    if not ok.any():
        return None, None
    d = values[ok] - truth_at_nodes[ok]
    return float(np.sqrt(np.mean(d * d))), float(np.max(np.abs(d)))


def children_cpu_ms():
    u = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (u.ru_utime + u.ru_stime) * 1000.0


def run_hexray(hexray, args, out):
    cpu0, start = children_cpu_ms(), time.perf_counter()
    line = subprocess.run([hexray, "splat", *args, "-o", out, "--quiet", "--stats"], check=True,
                          capture_output=True, text=True).stdout
    wall = (time.perf_counter() - start) * 1000.0
    return (wall, children_cpu_ms() - cpu0), json.loads(line)


def timed_update(f):
    cpu0, start = time.process_time(), time.perf_counter()
    f.Update()
    return ((time.perf_counter() - start) * 1000.0, (time.process_time() - cpu0) * 1000.0)


def read_vti(path, field):
    reader = vtk.vtkXMLImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    pd = reader.GetOutput().GetPointData()
    values = nps.vtk_to_numpy(pd.GetArray(field)).astype(np.float64)
    return values, nps.vtk_to_numpy(pd.GetArray("valid")).astype(bool)


def vtk_points(xyz, values):
    poly = vtk.vtkPolyData()
    pts = vtk.vtkPoints()
    pts.SetData(nps.numpy_to_vtk(np.ascontiguousarray(xyz), deep=True))
    poly.SetPoints(pts)
    arr = nps.numpy_to_vtk(np.ascontiguousarray(values), deep=True)
    arr.SetName("v")
    poly.GetPointData().SetScalars(arr)
    return poly


def vtk_image(lo, spacing, dims):
    img = vtk.vtkImageData()
    img.SetDimensions(*dims)
    img.SetOrigin(*lo)
    img.SetSpacing(*spacing)
    return img


def vtk_gaussian_splatter(poly, lo, hi, dims, r):
    f = vtk.vtkGaussianSplatter()
    f.SetInputData(poly)
    f.SetSampleDimensions(*dims)
    f.SetModelBounds(lo[0], hi[0], lo[1], hi[1], lo[2], hi[2])
    f.SetRadius(r / float(np.max(hi - lo)))
    f.SetExponentFactor(-SIGMAS * SIGMAS / 2.0)
    f.SetAccumulationModeToSum()
    f.CappingOff()
    f.ScalarWarpingOn()
    f.NormalWarpingOff()
    return timed_update(f), None


def vtk_point_interpolator(poly, lo, spacing, dims, r, kernel_name):
    if kernel_name == "gaussian":
        kernel = vtk.vtkGaussianKernel()
        kernel.SetSharpness(SIGMAS / math.sqrt(2.0))
    else:
        kernel = vtk.vtkShepardKernel()
        kernel.SetPowerParameter(2.0)
    kernel.SetKernelFootprintToRadius()
    kernel.SetRadius(r)
    f = vtk.vtkPointInterpolator()
    f.SetInputData(vtk_image(lo, spacing, dims))
    f.SetSourceData(poly)
    f.SetKernel(kernel)
    f.SetNullPointsStrategyToMaskPoints()
    ms = timed_update(f)
    pd = f.GetOutput().GetPointData()
    values = nps.vtk_to_numpy(pd.GetArray("v")).astype(np.float64)
    valid = nps.vtk_to_numpy(pd.GetArray(f.GetValidPointsMaskArrayName())).astype(bool)
    return ms, (values, valid)


def splat_source(name, tmp):
    """`hexray splat`'s input arguments for a set: the blunt fin's PLOT3D
    files, or the set's PLY written into `tmp`."""
    if name == "fin":
        return [os.path.join(DATA, "bluntfinxyz.bin"), os.path.join(DATA, "bluntfinq.bin"), "--field", "density"]
    return [os.path.join(tmp, name + ".ply"), "--field", "v"]


def bench_set(name, xyz, values, truth, dims, args, tmp):
    lo, hi, spacing, r = grid_of(xyz, dims)
    truth_nodes = truth(node_positions(lo, spacing, dims)) if truth else None
    poly = vtk_points(xyz, values)
    dims_text = "x".join(str(n) for n in dims)
    source = splat_source(name, tmp)
    rows = []
    methods = [("hexray " + f, f) for f in ("gaussian", "density", "zbuffer")]
    methods += [("vtkGaussianSplatter", None), ("vtkPointInterpolator gaussian", "gaussian"),
                ("vtkPointInterpolator shepard", "shepard")]
    for label, what in methods:
        times, result, stats = [], None, None
        for _ in range(args.rounds):
            if label.startswith("hexray"):
                out = os.path.join(tmp, "out.vti")
                ms, stats = run_hexray(args.hexray, source + ["--filter", what, "--dims", dims_text], out)
                result = read_vti(out, "density" if name == "fin" else "v")
            elif what is None:
                ms, result = vtk_gaussian_splatter(poly, lo, hi, dims, r)
            else:
                ms, result = vtk_point_interpolator(poly, lo, spacing, dims, r, what)
            times.append(ms)
        row = {"set": name, "points": len(values), "dims": dims_text, "radius": r, "method": label,
               "wall_ms_min": min(t[0] for t in times), "wall_ms_median": statistics.median(t[0] for t in times),
               "cpu_ms_min": min(t[1] for t in times)}
        if stats:
            row["hexray_cpu_splat_ms"] = stats["splat_ms"]
            row["points_per_second_per_core"] = stats["points_per_second_per_core"]
            row["threads"] = stats["threads"]
        if result is not None:
            row["filled"] = float(result[1].mean())
            if truth_nodes is not None:
                row["rms"], row["max"] = errors(result[0], result[1], truth_nodes)
        print(json.dumps(row), flush=True)
        rows.append(row)
    return rows


def speed_set(name, xyz, values, dims, args, tmp):
    """Issue 14's speed target, interleaved round by round: hexray gaussian's
    whole process against the faster VTK Update(), same points, grid, radius."""
    lo, hi, spacing, r = grid_of(xyz, dims)
    poly = vtk_points(xyz, values)
    dims_text = "x".join(str(n) for n in dims)
    source = splat_source(name, tmp)
    load_before = os.getloadavg()[0]
    ours, splatter, interpolator, stats = [], [], [], []  # (wall ms, CPU ms) per round
    base, base_stats = [], []  # --baseline's, in the same rounds
    for _ in range(args.rounds):
        ms, st = run_hexray(args.hexray, source + ["--filter", "gaussian", "--dims", dims_text],
                            os.path.join(tmp, "out.vti"))
        ours.append(ms)
        stats.append(st)
        if args.baseline:
            ms, st = run_hexray(args.baseline, source + ["--filter", "gaussian", "--dims", dims_text],
                                os.path.join(tmp, "base.vti"))
            base.append(ms)
            base_stats.append(st)
        splatter.append(vtk_gaussian_splatter(poly, lo, hi, dims, r)[0])
        interpolator.append(vtk_point_interpolator(poly, lo, spacing, dims, r, "gaussian")[0])
    if abs(stats[0]["radius"] - r) > 0.0005 + 1e-12:  # --stats prints 3 decimals
        raise SystemExit("hexray's radius %r is not VTK's %r: not like for like" % (stats[0]["radius"], r))
    row = {"set": name, "points": len(values), "dims": dims_text, "radius": r}
    for what, pick in (("wall", 0), ("cpu", 1)):
        med = {label: statistics.median(t[pick] for t in times)
               for label, times in (("hexray", ours), ("splatter", splatter), ("interpolator", interpolator))}
        fastest = min(med["splatter"], med["interpolator"])
        row[what] = {"hexray_process_ms": [round(t[pick], 1) for t in ours],
                     "vtkGaussianSplatter_ms": [round(t[pick], 1) for t in splatter],
                     "vtkPointInterpolator_gaussian_ms": [round(t[pick], 1) for t in interpolator],
                     "hexray_median": round(med["hexray"], 1), "vtk_fastest_median": round(fastest, 1),
                     "ratio": round(med["hexray"] / fastest, 3)}
        if base:
            base_med = statistics.median(t[pick] for t in base)
            row[what].update({"baseline_process_ms": [round(t[pick], 1) for t in base],
                              "baseline_median": round(base_med, 1), "baseline_ratio": round(base_med / fastest, 3)})
    row.update({"target_ratio": round(1 / 3, 3),
                "hexray_splat_ms_median": round(statistics.median(s["splat_ms"] for s in stats), 1),
                "hexray_in_process_ms_median": round(statistics.median(s["total_ms"] for s in stats), 1),
                "points_per_second_per_core": round(statistics.median(s["points_per_second_per_core"] for s in stats)),
                "threads": stats[0]["threads"], "load_before": load_before, "load_after": os.getloadavg()[0]})
    if base_stats:
        row["baseline_splat_ms_median"] = round(statistics.median(s["splat_ms"] for s in base_stats), 1)
        row["baseline_in_process_ms_median"] = round(statistics.median(s["total_ms"] for s in base_stats), 1)
    print(json.dumps(row), flush=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--hexray", default=os.path.join(HERE, "..", "build", "hexray"))
    ap.add_argument("--sets", default="fin,cloud,shells")
    ap.add_argument("--dims", default="80x64x64,160x128x128")
    ap.add_argument("--speed", action="store_true", help="issue 14's speed target only (interleaved rounds)")
    ap.add_argument("--baseline", help="with --speed: another hexray (e.g. main's build), run in the same rounds")
    args = ap.parse_args()
    makers = {"fin": fin_points, "cloud": cloud_points, "shells": shells_points}
    with tempfile.TemporaryDirectory() as tmp:
        for name in args.sets.split(","):
            xyz, values, truth = makers[name]()
            if name != "fin":
                write_ply(os.path.join(tmp, name + ".ply"), xyz, values)
            for dims in args.dims.split(","):
                grid = [int(n) for n in dims.split("x")]
                if args.speed:
                    speed_set(name, xyz, values, grid, args, tmp)
                else:
                    bench_set(name, xyz, values, truth, grid, args, tmp)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""VTK's resample of the blunt fin, and a point-by-point comparison with hexray's.

Reads NASA's blunt fin with vtkMultiBlockPLOT3DReader (density, VTK's scalar
function 100) and resamples its block with vtkResampleToImage at the given
dims over the grid's bounds (UseInputBounds: origin at the bounds' minimum,
spacing (max - min)/(N - 1), exactly hexray's default box). Each round
resamples a fresh deep copy of the grid, so no locator VTK caches on the
data set survives from one Update() to the next; only Update() is timed
(the reading is not). vtkProbeFilter interpolates inside a hexahedron by its
isoparametric (parametric trilinear) map: hexray's `isoparametric`.

With --compare FILE.vti (written by `hexray resample` at the same dims) it
compares the two node by node: the valid masks (VTK's vtkValidPointMask,
hexray's `valid`), and at the nodes both call valid the density, agreeing
where |hexray - vtk| <= TOL * max(1, |vtk|) (TOL = 1e-4: relative above 1,
absolute below; the blunt fin's density lies in 0.19..4.98).

Prints one JSON line. A measuring tool, never a dependency of hexray:

    apt-get install -y python3-vtk9          # VTK 9.1, for /usr/bin/python3
    /usr/bin/python3 bench/vtk_resample.py --dims 80x64x64 [--rounds N] [--compare out.vti]
"""

import argparse
import json
import math
import os
import statistics
import time

import vtk  # python3-vtk9

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.normpath(os.path.join(HERE, "..", "..", "shared", "data", "bluntfin"))
TOLERANCE = 1e-4


def read_bluntfin(folder):
    reader = vtk.vtkMultiBlockPLOT3DReader()
    reader.SetXYZFileName(os.path.join(folder, "bluntfinxyz.bin"))
    reader.SetQFileName(os.path.join(folder, "bluntfinq.bin"))
    reader.AutoDetectFormatOn()  # big-endian float32, no record markers
    reader.SetScalarFunctionNumber(100)  # density
    reader.Update()
    return reader.GetOutput().GetBlock(0)


def resample(grid, dims):
    copy = vtk.vtkStructuredGrid()
    copy.DeepCopy(grid)
    filt = vtk.vtkResampleToImage()
    filt.SetInputDataObject(copy)
    filt.SetSamplingDimensions(*dims)
    filt.UseInputBoundsOn()
    start = time.perf_counter()
    filt.Update()
    return filt.GetOutput(), (time.perf_counter() - start) * 1000.0


def valid_range(image):
    values = image.GetPointData().GetArray("Density")
    mask = image.GetPointData().GetArray("vtkValidPointMask")
    lo, hi, count = math.inf, -math.inf, 0
    for n in range(values.GetNumberOfTuples()):
        if mask.GetTuple1(n):  # a vtkCharArray: GetValue gives text
            v = values.GetValue(n)
            lo, hi, count = min(lo, v), max(hi, v), count + 1
    return lo, hi, count


def compare(vtk_image, path):
    reader = vtk.vtkXMLImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    ours = reader.GetOutput()
    same_grid = (ours.GetDimensions() == vtk_image.GetDimensions() and
                 all(abs(a - b) <= 1e-9 * max(1.0, abs(b))
                     for a, b in zip(ours.GetOrigin() + ours.GetSpacing(),
                                     vtk_image.GetOrigin() + vtk_image.GetSpacing())))
    h_values = ours.GetPointData().GetArray("density")
    h_mask = ours.GetPointData().GetArray("valid")
    v_values = vtk_image.GetPointData().GetArray("Density")
    v_mask = vtk_image.GetPointData().GetArray("vtkValidPointMask")
    n = v_values.GetNumberOfTuples()
    mask_agree = both = value_agree = 0
    worst = 0.0
    only_hexray = only_vtk = 0
    for i in range(n):
        hv, vv = h_mask.GetTuple1(i) != 0, v_mask.GetTuple1(i) != 0
        mask_agree += hv == vv
        only_hexray += hv and not vv
        only_vtk += vv and not hv
        if hv and vv:
            both += 1
            a, b = h_values.GetValue(i), v_values.GetValue(i)
            error = abs(a - b) / max(1.0, abs(b))
            worst = max(worst, error)
            value_agree += error <= TOLERANCE
    return {"same_grid": same_grid, "points": n, "mask_agree_pct": round(100.0 * mask_agree / n, 3),
            "valid_only_hexray": only_hexray, "valid_only_vtk": only_vtk, "both_valid": both,
            "value_agree_pct": round(100.0 * value_agree / max(1, both), 3), "tolerance": TOLERANCE,
            "worst_error": worst}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", default=DATA, help="folder with bluntfinxyz.bin and bluntfinq.bin")
    ap.add_argument("--dims", default="80x64x64", help="NXxNYxNZ (default 80x64x64, R's Interpolate-2)")
    ap.add_argument("--rounds", type=int, default=3, help="timed Update() calls (default 3)")
    ap.add_argument("--compare", help="hexray's .vti at the same dims, compared node by node")
    args = ap.parse_args()
    if not all(os.path.exists(os.path.join(args.data, f)) for f in ("bluntfinxyz.bin", "bluntfinq.bin")):
        print(json.dumps({"skipped": f"{args.data} (bluntfinxyz.bin, bluntfinq.bin) is absent"}))
        return 0
    dims = [int(d) for d in args.dims.lower().split("x")]
    grid = read_bluntfin(args.data)
    times, image = [], None
    for _ in range(max(1, args.rounds)):
        image, ms = resample(grid, dims)
        times.append(ms)
    lo, hi, valid = valid_range(image)
    result = {"dims": args.dims, "update_ms": [round(t, 2) for t in times],
              "update_ms_median": round(statistics.median(times), 2), "origin": image.GetOrigin(),
              "spacing": image.GetSpacing(), "valid_points": valid, "density_min": lo, "density_max": hi}
    if args.compare:
        result["compare"] = compare(image, args.compare)
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

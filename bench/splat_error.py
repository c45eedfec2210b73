#!/usr/bin/python3
"""RMS error of `hexray splat` over its filled nodes, for every filter, radius
multiplier M, spacing, and with and without --adaptive-radius.

  shells  M's Table 3 shells (bench/vtk_splat.py's, 30 x 60 x 80 nodes)
          written as a PLY; truth f(rho) = 23.14550249/sqrt(rho - 3) at
          nodes with rho in [4, 80] (read from the output's own planes, so
          variable spacing is measured too).
  fin     the blunt fin's density, hexray reading the PLOT3D files; truth:
          `hexray resample --method isoparametric` on the same box and dims
          (constant spacing only: a resample has no variable planes), at
          nodes both fill.

Variable spacing sizes r by M's rule over its uneven planes (the mean of the
smallest and largest gap), which makes r several times the constant
spacing's (the shells: 15 against 2.3 at M = 1) and the splat slow, so it
runs at M = 0.5 and 1 only; the blunt fin's is skipped (no truth on its
planes, and its x axis gets a 13-unit gap, r = 6.7: 177 s of splatting
every point over nearly the whole grid).

    /usr/bin/python3 bench/splat_error.py [--hexray build/hexray] [--dims 80x64x64]
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
import vtk
from vtk.util import numpy_support as nps

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vtk_splat as vs  # noqa: E402

MULTIPLIERS = (0.5, 0.75, 1.0, 1.5, 2.0)


def read_output(path, field):
    reader = vtk.vtkXMLImageDataReader() if path.endswith(".vti") else vtk.vtkXMLRectilinearGridReader()
    reader.SetFileName(path)
    reader.Update()
    out = reader.GetOutput()
    pd = out.GetPointData()
    values = nps.vtk_to_numpy(pd.GetArray(field)).astype(np.float64)
    valid = nps.vtk_to_numpy(pd.GetArray("valid")).astype(bool)
    if path.endswith(".vti"):
        dims, origin, spacing = out.GetDimensions(), np.array(out.GetOrigin()), np.array(out.GetSpacing())
        return values, valid, vs.node_positions(origin, spacing, dims)
    axes = [nps.vtk_to_numpy(a).astype(np.float64) for a in
            (out.GetXCoordinates(), out.GetYCoordinates(), out.GetZCoordinates())]
    z, y, x = np.meshgrid(axes[2], axes[1], axes[0], indexing="ij")
    return values, valid, np.stack([x.ravel(), y.ravel(), z.ravel()], axis=-1)


def splat(args, source, field, extra, out):
    line = subprocess.run([args.hexray, "splat", *source, "--field", field, "--dims", args.dims, "-o", out,
                           "--quiet", "--stats", *extra], check=True, capture_output=True, text=True).stdout
    return json.loads(line)


def fin_truth(args, tmp, box):
    data = vs.DATA
    out = os.path.join(tmp, "truth.vti")
    subprocess.run([args.hexray, "resample", os.path.join(data, "bluntfinxyz.bin"), os.path.join(data, "bluntfinq.bin"),
                    "--field", "density", "--method", "isoparametric", "--dims", args.dims, "--box",
                    ",".join("%.17g" % v for v in box), "-o", out, "--quiet"], check=True)
    values, valid, _ = read_output(out, "density")
    return np.where(valid, values, np.nan)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--hexray", default=os.path.join(vs.HERE, "..", "build", "hexray"))
    ap.add_argument("--dims", default="80x64x64")
    ap.add_argument("--sets", default="shells,fin")
    args = ap.parse_args()
    dims = [int(n) for n in args.dims.split("x")]
    with tempfile.TemporaryDirectory() as tmp:
        for name in args.sets.split(","):
            if name == "shells":
                xyz, values, truth = vs.shells_points()
                vs.write_ply(os.path.join(tmp, "shells.ply"), xyz, values)
                source, field = [os.path.join(tmp, "shells.ply")], "v"
            else:
                xyz, values, _ = vs.fin_points()
                source = [os.path.join(vs.DATA, "bluntfinxyz.bin"), os.path.join(vs.DATA, "bluntfinq.bin")]
                field = "density"
                lo, hi = xyz.min(axis=0), xyz.max(axis=0)
                fin_nodes = fin_truth(args, tmp, [lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]])
            for spacing in ("constant", "variable"):
                if name == "fin" and spacing == "variable":
                    print(json.dumps({"set": name, "spacing": spacing, "skipped": "no truth on variable planes; "
                                      "M's radius over them is 6.7 (36x the constant spacing's)"}), flush=True)
                    continue
                for adaptive in (False, True):
                    for filt in ("gaussian", "density", "zbuffer"):
                        for m in (MULTIPLIERS if spacing == "constant" else (0.5, 1.0)):
                            ext = ".vti" if spacing == "constant" else ".vtr"
                            out = os.path.join(tmp, "out" + ext)
                            extra = ["--filter", filt, "--radius-multiplier", str(m), "--spacing", spacing]
                            if spacing == "variable":
                                extra.append("--force-range")
                            if adaptive:
                                extra.append("--adaptive-radius")
                            stats = splat(args, source, field, extra, out)
                            row = {"set": name, "dims": args.dims, "spacing": spacing, "adaptive": adaptive,
                                   "filter": filt, "M": m, "radius": stats["radius"]}
                            v, valid, nodes = read_output(out, field)
                            t = truth(nodes) if name == "shells" else fin_nodes
                            rms, worst = vs.errors(v, valid, t)
                            row.update({"filled": float(valid.mean()), "rms": rms, "max": worst,
                                        "splat_ms": stats["splat_ms"]})
                            print(json.dumps(row), flush=True)


if __name__ == "__main__":
    main()

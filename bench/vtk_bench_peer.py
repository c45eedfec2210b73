#!/usr/bin/python3
"""VTK 9.1's rows for `hexray bench --peer vtk` (issue 15), measured in the same run.

`hexray bench` writes a dataset as raw arrays with a JSON spec (dims, the
points as float64 x, y, z with i fastest, the values as float32 with NaN at
blanked nodes, the camera, the transfer function's range and opacity unit,
the frame size, the Interpolate-1/-2 node counts) and runs

    xvfb-run -a /usr/bin/python3 bench/vtk_bench_peer.py SPEC.json

which builds the same frame three ways and prints one JSON document:

- vtkUnstructuredGridVolumeRayCastMapper on vtkDataSetTriangleFilter's
  tetrahedra (prepare: the tetrahedralisation);
- vtkFixedPointVolumeRayCastMapper on vtkResampleToImage's Interpolate-1 and
  Interpolate-2 (prepare: the resample), trilinear.

The transfer function is hexray's "paper" (R's): green, blue, red over the
range, opacity rising linearly from 0 to 1, the same opacity unit distance;
no shading, black background, every pixel cast. Frames are written as raw
RGB bytes (bottom row first, as VTK reads its framebuffer), which hexray
reads back and compares with its reference frame. Times: the median of N
frames after an untimed first. Not a dependency of hexray.
"""

import json
import os
import statistics
import sys
import time

import numpy as np
import vtk
from vtk.util import numpy_support

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vtk_reference  # noqa: E402  (the paper preset in VTK)


def structured_grid(spec):
    nx, ny, nz = spec["dims"]
    xyz = np.fromfile(spec["points"], dtype="<f8").reshape(-1, 3)
    values = np.fromfile(spec["values"], dtype="<f4")
    points = vtk.vtkPoints()
    points.SetData(numpy_support.numpy_to_vtk(xyz, deep=True))
    grid = vtk.vtkStructuredGrid()
    grid.SetDimensions(nx, ny, nz)
    grid.SetPoints(points)
    scalars = numpy_support.numpy_to_vtk(values, deep=True)
    scalars.SetName(spec["field"])
    grid.GetPointData().SetScalars(scalars)
    blank = ~np.isfinite(values)
    if blank.any():  # blanked nodes: their cells are left out, as hexray leaves them out
        for n in np.nonzero(blank)[0]:
            grid.BlankPoint(int(n))
    return grid


def volume_property(spec):
    return vtk_reference.paper_volume_property(*spec["range"], spec["opacity_unit"])


def render(spec, mapper, name):
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(volume_property(spec))
    ren = vtk.vtkRenderer()
    ren.SetBackground(0.0, 0.0, 0.0)
    ren.AddVolume(volume)
    cam = ren.GetActiveCamera()
    cam.SetPosition(*spec["eye"])
    cam.SetFocalPoint(*spec["look_at"])
    cam.SetViewUp(*spec["up"])
    cam.SetViewAngle(spec["fov"])
    ren.ResetCameraClippingRange()
    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(spec["size"], spec["size"])
    win.AddRenderer(ren)
    win.Render()  # untimed: the mapper's setup
    times = []
    for _ in range(max(1, spec["frames"])):
        t = time.perf_counter()
        win.Render()
        times.append(1000.0 * (time.perf_counter() - t))
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    rgb = numpy_support.vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).astype(np.uint8)
    path = spec["out"] + "/" + name + ".rgb"
    rgb.tofile(path)
    return statistics.median(times), path


def unstructured_row(spec, grid):
    t = time.perf_counter()
    tets = vtk.vtkDataSetTriangleFilter()
    tets.SetInputData(grid)
    tets.Update()
    prepare_ms = 1000.0 * (time.perf_counter() - t)
    ugrid = tets.GetOutput()
    mapper = vtk.vtkUnstructuredGridVolumeRayCastMapper()
    mapper.SetInputData(ugrid)
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetImageSampleDistance(1.0)
    frame_ms, path = render(spec, mapper, "unstructured")
    lo, hi = grid.GetPointData().GetScalars().GetRange()
    return {"representation": "unstructured-raycast", "method": "tetrahedra", "prepare_ms": prepare_ms,
            "frame_ms": frame_ms, "rgb": path, "dims": "%d tets" % ugrid.GetNumberOfCells(),
            "nodes": ugrid.GetNumberOfPoints(), "value_min": lo, "value_max": hi}


def resampled_row(spec, grid, key, name):
    dims = spec[key]
    t = time.perf_counter()
    resample = vtk.vtkResampleToImage()
    resample.SetInputDataObject(grid)
    resample.SetSamplingDimensions(*dims)
    resample.UseInputBoundsOn()
    resample.Update()
    prepare_ms = 1000.0 * (time.perf_counter() - t)
    image = resample.GetOutput()
    image.GetPointData().SetActiveScalars(spec["field"])
    values = numpy_support.vtk_to_numpy(image.GetPointData().GetArray(spec["field"]))
    valid = numpy_support.vtk_to_numpy(image.GetPointData().GetArray("vtkValidPointMask")) != 0
    mapper = vtk.vtkFixedPointVolumeRayCastMapper()
    mapper.SetInputData(image)
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetImageSampleDistance(1.0)
    # Cells with an empty node: vtkResampleToImage leaves 0 there; VTK's
    # fixed-point mapper has no mask, so they render as the value 0 would.
    frame_ms, path = render(spec, mapper, name)
    inside = values[valid] if valid.any() else values
    return {"representation": "fixedpoint-" + name, "method": "trilinear", "prepare_ms": prepare_ms,
            "frame_ms": frame_ms, "rgb": path, "dims": "x".join(str(d) for d in dims),
            "nodes": int(dims[0] * dims[1] * dims[2]), "value_min": float(inside.min()),
            "value_max": float(inside.max())}


def main():
    with open(sys.argv[1]) as f:
        spec = json.load(f)
    grid = structured_grid(spec)
    rows = [unstructured_row(spec, grid),
            resampled_row(spec, grid, "interpolate1", "interpolate-1"),
            resampled_row(spec, grid, "interpolate2", "interpolate-2")]
    print(json.dumps({"vtk": vtk.vtkVersion.GetVTKVersion(), "size": spec["size"], "rows": rows}))
    return 0


if __name__ == "__main__":
    sys.exit(main())

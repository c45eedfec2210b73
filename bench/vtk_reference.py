#!/usr/bin/python3
"""VTK's time for the frame bench_curvilinear_frame times (issue 4 item 9).

Reads NASA's blunt fin with vtkMultiBlockPLOT3DReader (density, VTK's scalar
function 100), tetrahedralises it with vtkDataSetTriangleFilter (the
unstructured-grid ray cast mapper's Bunyk ray caster takes tetrahedra only),
and renders it with vtkUnstructuredGridVolumeRayCastMapper at 512x512
offscreen, with scenes/bluntfin_volume.toml's camera and a transfer function like
hexray's "paper" preset (green - blue - red over the density's range,
opacity linear from 0 to 1, opacity unit distance 2.0, no shading, black
background). Prints one JSON line: ms per frame over N frames after a first,
untimed one (which includes the reader, the tetrahedralisation and the
mapper's setup).

This is a measurement tool, not a dependency of hexray. Debian's VTK:

    apt-get install -y python3-vtk9          # VTK 9.1, for /usr/bin/python3
    /usr/bin/python3 bench/vtk_reference.py [--frames N] [--png out.png]

Debian's VTK renders offscreen through X; without a display run it under
xvfb-run (apt-get install -y xvfb):  xvfb-run -a /usr/bin/python3 bench/...
"""

import argparse
import json
import os
import statistics
import sys
import time

import vtk  # noqa: E402  (python3-vtk9)

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.normpath(os.path.join(HERE, "..", "..", "shared", "data", "bluntfin"))

# scenes/bluntfin_volume.toml's [camera]; fov is the vertical angle in both.
EYE = (-19.3, 30.4, 36.7)
LOOK_AT = (6.7, 4.2, 5.9)
UP = (0.0, 1.0, 0.0)
FOV = 38.0
OPACITY_UNIT = 2.0


def paper_volume_property(lo, hi, opacity_unit):
    """hexray's "paper" preset in VTK: green - blue - red over [lo, hi],
    opacity linear from 0 to 1, unshaded (also used by vtk_bench_peer.py)."""
    mid = 0.5 * (lo + hi)
    color = vtk.vtkColorTransferFunction()
    color.AddRGBPoint(lo, 0.0, 1.0, 0.0)
    color.AddRGBPoint(mid, 0.0, 0.0, 1.0)
    color.AddRGBPoint(hi, 1.0, 0.0, 0.0)
    opacity = vtk.vtkPiecewiseFunction()
    opacity.AddPoint(lo, 0.0)
    opacity.AddPoint(hi, 1.0)
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(opacity_unit)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOff()
    return prop


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", default=DATA, help="folder with bluntfinxyz.bin and bluntfinq.bin")
    ap.add_argument("--frames", type=int, default=5, help="timed frames after the first (default 5)")
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--png", help="write the last frame here")
    ap.add_argument("--orbit", type=float, default=0.0,
                    help="azimuth the camera by +-this many degrees between frames, so nothing "
                         "view-dependent can be reused (default 0: the same view every frame)")
    args = ap.parse_args()

    xyz = os.path.join(args.data, "bluntfinxyz.bin")
    q = os.path.join(args.data, "bluntfinq.bin")
    if not (os.path.exists(xyz) and os.path.exists(q)):
        print(json.dumps({"skipped": f"{args.data} (bluntfinxyz.bin, bluntfinq.bin) is absent"}))
        return 0

    t_setup = time.perf_counter()
    reader = vtk.vtkMultiBlockPLOT3DReader()
    reader.SetXYZFileName(xyz)
    reader.SetQFileName(q)
    reader.AutoDetectFormatOn()  # the blunt fin: big-endian float32, no record markers
    reader.SetScalarFunctionNumber(100)  # density
    reader.Update()
    block = reader.GetOutput().GetBlock(0)
    density = block.GetPointData().GetScalars()
    lo, hi = density.GetRange()

    tets = vtk.vtkDataSetTriangleFilter()
    tets.SetInputData(block)
    tets.Update()
    ugrid = tets.GetOutput()

    prop = paper_volume_property(lo, hi, OPACITY_UNIT)

    mapper = vtk.vtkUnstructuredGridVolumeRayCastMapper()
    mapper.SetInputData(ugrid)
    mapper.SetAutoAdjustSampleDistances(0)  # every pixel cast, every frame
    mapper.SetImageSampleDistance(1.0)
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)

    ren = vtk.vtkRenderer()
    ren.SetBackground(0.0, 0.0, 0.0)
    ren.AddVolume(volume)
    cam = ren.GetActiveCamera()
    cam.SetPosition(*EYE)
    cam.SetFocalPoint(*LOOK_AT)
    cam.SetViewUp(*UP)
    cam.SetViewAngle(FOV)
    ren.ResetCameraClippingRange()

    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(args.size, args.size)
    win.AddRenderer(ren)
    win.Render()  # first frame: setup, untimed
    setup_s = time.perf_counter() - t_setup

    times = []
    for i in range(args.frames):
        if args.orbit:
            cam.Azimuth(args.orbit if i % 2 == 0 else -args.orbit)
            ren.ResetCameraClippingRange()
        t = time.perf_counter()
        win.Render()
        times.append(1000.0 * (time.perf_counter() - t))

    if args.png:
        grab = vtk.vtkWindowToImageFilter()
        grab.SetInput(win)
        grab.ReadFrontBufferOff()
        grab.Update()
        writer = vtk.vtkPNGWriter()
        writer.SetFileName(args.png)
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()

    integrator = mapper.GetRayIntegrator()
    print(json.dumps({
        "vtk": vtk.vtkVersion.GetVTKVersion(),
        "mapper": mapper.GetClassName(),
        "ray_cast_function": mapper.GetRayCastFunction().GetClassName() if mapper.GetRayCastFunction() else None,
        "ray_integrator": integrator.GetClassName() if integrator else "default (chosen per render)",
        "render_window": win.GetClassName(),
        "threads": mapper.GetNumberOfThreads(),
        "size": [args.size, args.size],
        "cells": ugrid.GetNumberOfCells(),
        "points": ugrid.GetNumberOfPoints(),
        "density_range": [lo, hi],
        "setup_and_first_frame_s": round(setup_s, 3),
        "frames": args.frames,
        "ms_per_frame": round(statistics.mean(times), 2) if times else None,
        "ms_median": round(statistics.median(times), 2) if times else None,
        "ms_min": round(min(times), 2) if times else None,
        "ms_all": [round(t, 2) for t in times],
    }))
    return 0


if __name__ == "__main__":
    sys.exit(main())

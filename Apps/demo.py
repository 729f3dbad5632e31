"""BrickVertex demo: VTK's GPU ray caster and vtkBrickVertexVolumeMapper side by
side on a generated sparse scene (a synthetic engine block: cast aluminium,
steel liners, bolts and crankshaft, in noisy air).

Prints both frame rates over a camera orbit (frames interleaved, same window),
their ratio, the image difference, visible/total bricks, the brick build time
and the re-cull time after an opacity edit, and writes demo.png: both
renders, their difference (x16), and each ray's entry and exit positions as
colours (the paper's Fig. 4).
"""
import argparse
import os
import statistics
import sys
import time

import numpy as np
import vtk  # noqa: F401
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderWindow, vtkRenderer,
                                         vtkVolume, vtkVolumeProperty, vtkWindowToImageFilter)
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper

import brickvertex

WHOLE = [(0, 0.0), (60, 0.0), (100, 0.03), (180, 0.08), (230, 0.7), (255, 0.9)]
INTERIOR = [(0, 0.0), (180, 0.0), (230, 0.6), (255, 0.9)]


def parse():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="demo.png", help="output image (default demo.png)")
    parser.add_argument("--size", type=int, default=512, help="window size (default 512)")
    parser.add_argument("--frames", type=int, default=6, help="orbit frames per mapper (default 6)")
    parser.add_argument("--dims", type=int, nargs=3, default=(192, 192, 144),
                        help="generated volume dimensions (default 192 192 144)")
    parser.add_argument("--dpi", type=int, default=90,
                        help="resolution of demo.png (default 90: 1080x774 pixels)")
    parser.add_argument("--brick-size", type=int, default=0, help="brick size (default 0: automatic)")
    return parser.parse_args()


def set_opacity(function, points):
    function.RemoveAllPoints()
    for value, alpha in points:
        function.AddPoint(value, alpha)


def grab(window):
    capture = vtkWindowToImageFilter()
    capture.SetInput(window)
    capture.SetInputBufferTypeToRGB()
    capture.ReadFrontBufferOff()
    capture.Update()
    image = capture.GetOutput()
    w, h, _ = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, 3)[::-1].copy()


def difference(a, b):
    d = np.abs(a.astype(int) - b.astype(int)).max(axis=2)
    covered = (a.max(axis=2) > 0) | (b.max(axis=2) > 0)
    n = max(int(covered.sum()), 1)
    return d, {"covered": n, "identical": 100.0 * float(((d == 0) & covered).sum()) / n,
               "max": int(d.max())}


def positions_as_colours(mapper, bounds):
    image = vtkImageData()
    if not mapper.GetEntryExitImage(image):
        return None, None
    w, h, _ = image.GetDimensions()
    lo = np.array(bounds[0::2])
    size = np.array(bounds[1::2]) - lo
    out = []
    for name in ("Entry", "Exit"):
        p = vtk_to_numpy(image.GetPointData().GetArray(name)).reshape(h, w, 3)[::-1]
        rgb = np.clip((p - lo) / size, 0, 1)
        rgb[np.isnan(p).any(axis=2)] = 0
        out.append(rgb)
    return out


def main():
    args = parse()
    source = brickvertex.vtkSparseVolumeSource()
    source.SetDimensions(*args.dims)
    source.Update()
    volume_data = source.GetOutput()

    color = vtkColorTransferFunction()
    for value, r, g, b in [(0, 0, 0, 0), (90, 0.55, 0.55, 0.6), (215, 1.0, 0.7, 0.3), (250, 1, 1, 0.9)]:
        color.AddRGBPoint(value, r, g, b)
    opacity = vtkPiecewiseFunction()
    set_opacity(opacity, WHOLE)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOn()

    vtk_mapper = vtkOpenGLGPUVolumeRayCastMapper()
    bv_mapper = brickvertex.vtkBrickVertexVolumeMapper()
    bv_mapper.SetBrickSize(args.brick_size)
    for m in (vtk_mapper, bv_mapper):
        m.SetInputData(volume_data)
        m.SetAutoAdjustSampleDistances(0)
        m.SetSampleDistance(0.5)

    volume = vtkVolume()
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(args.size, args.size)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    b = volume_data.GetBounds()
    centre = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    camera.SetFocalPoint(*centre)
    camera.SetPosition(centre[0] + 2.0 * (b[1] - b[0]), centre[1] - 1.0 * (b[3] - b[2]),
                       centre[2] + 1.6 * (b[5] - b[4]))
    camera.SetViewUp(0, 0, 1)
    renderer.ResetCamera()

    def render(mapper):
        volume.SetMapper(mapper)
        start = time.perf_counter()
        window.Render()
        return time.perf_counter() - start

    print("BrickVertex demo: generated engine %dx%dx%d, window %dx%d, brick size %d%s" % (
        tuple(args.dims) + (args.size, args.size, bv_mapper.GetBrickSize(),
                            " (automatic)" if args.brick_size == 0 else "")))
    render(vtk_mapper)
    render(bv_mapper)  # first frames: shader compilation, brick build, first cull
    print("brick ranges built in %.1f ms (%d bricks)" % (bv_mapper.GetLastBrickBuildTime(),
                                                       bv_mapper.GetNumberOfBricks()))
    times = {"vtk": [], "bv": []}
    for frame in range(args.frames):
        camera.Azimuth(360.0 / args.frames)
        renderer.ResetCameraClippingRange()
        times["vtk"].append(render(vtk_mapper))
        times["bv"].append(render(bv_mapper))
    fps = {k: 1.0 / statistics.median(v) for k, v in times.items()}
    print("frames/s over a %d-frame orbit: vtkOpenGLGPUVolumeRayCastMapper %.2f, "
          "vtkBrickVertexVolumeMapper %.2f, ratio %.2fx" % (args.frames, fps["vtk"], fps["bv"],
                                                           fps["bv"] / fps["vtk"]))
    visible = bv_mapper.GetNumberOfVisibleBricks()
    print("visible bricks: %d of %d; skipping %s" % (
        visible, bv_mapper.GetNumberOfBricks(),
        "active" if bv_mapper.GetSkippingActive() else "off (%s)" % bv_mapper.GetFallbackReason()))

    render(vtk_mapper)
    reference = grab(window)
    render(bv_mapper)
    ours = grab(window)
    entry, exit_ = positions_as_colours(bv_mapper, b)
    diff, stats = difference(ours, reference)
    print("image difference: %.3f%% of %d covered pixels identical, max %d/255" % (
        stats["identical"], stats["covered"], stats["max"]))

    culls = bv_mapper.GetCullCount()
    set_opacity(opacity, INTERIOR)
    render(bv_mapper)
    print("opacity edit (whole engine -> metal only): re-culled %d time(s) in %.2f ms; "
          "visible bricks now %d of %d" % (bv_mapper.GetCullCount() - culls,
                                          bv_mapper.GetLastCullTime(),
                                          bv_mapper.GetNumberOfVisibleBricks(),
                                          bv_mapper.GetNumberOfBricks()))
    interior = grab(window)
    render(vtk_mapper)
    _, interior_stats = difference(interior, grab(window))
    print("after the edit: %.3f%% identical, max %d/255" % (interior_stats["identical"],
                                                            interior_stats["max"]))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    panels = [
        (reference, "VTK GPU ray caster\n%.2f frames/s" % fps["vtk"]),
        (ours, "BrickVertex (%d/%d bricks)\n%.2f frames/s, %.2fx" % (
            visible, bv_mapper.GetNumberOfBricks(), fps["bv"], fps["bv"] / fps["vtk"])),
        (np.clip(diff * 16, 0, 255).astype(np.uint8), "|difference| x16\n%.3f%% identical, max %d/255"
         % (stats["identical"], stats["max"])),
        (entry, "ray entry positions (xyz as rgb)"),
        (exit_, "ray exit positions (xyz as rgb)"),
        (interior, "after an opacity edit: metal only\nre-cull %.2f ms" % bv_mapper.GetLastCullTime()),
    ]
    figure, axes = plt.subplots(2, 3, figsize=(12, 8.6), facecolor="black")
    for axis, (pixels, title) in zip(axes.ravel(), panels):
        if pixels is None:
            pixels = np.zeros_like(reference)
        axis.imshow(pixels, cmap="gray", vmin=0, vmax=255)
        axis.set_title(title, color="white", fontsize=10)
        axis.axis("off")
    figure.suptitle("BrickVertex: brick-vertex empty-space skipping inside VTK's ray caster",
                    color="white")
    figure.tight_layout()
    figure.savefig(args.out, facecolor="black", dpi=args.dpi)
    print("wrote %s" % os.path.abspath(args.out))
    return 0 if stats["max"] <= 8 else 1


if __name__ == "__main__":
    sys.exit(main())

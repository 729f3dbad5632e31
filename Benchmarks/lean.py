"""Brick build speed and brick GPU memory (issue 13's goals), measured.

  ./run python Benchmarks/lean.py build [--large]   range builds: MB/s of volume
  ./run python Benchmarks/lean.py memory            brick GPU memory / volume texture

build: the finest range level (brick size 4, what the mapper builds first)
of ct_chest (512x512x275 uint16) and, with --large, of random uint8 volumes
1024x1024x512 and 1024^3 (the build's cost does not depend on the values),
with the one-pass build
and with the per-brick loop (vtkBrickRangeBuilder::SetOnePass), on the
Sequential and STDThread SMP backends; best of --repeat runs, side by side in
one process (on a loaded machine only the ratios mean anything).

memory: the mapper's own counters (GetBrickGPUMemorySize, GetGPUMemorySize)
after a skipping frame at brick sizes 4, 8 and automatic, on real 8-bit and
16-bit data sets, against the volume texture VTK uploads (voxels x bytes).
"""
import argparse
import json
import os
import sys
import time

import vtk  # noqa: F401
from vtkmodules.vtkCommonCore import vtkSMPTools
from vtkmodules.vtkIOXML import vtkXMLImageDataReader

import brickvertex

DATA = os.environ.get("BRICKVERTEX_DATA_DIR",
                      os.path.join(os.path.dirname(__file__), "..", "..", "shared", "data"))


def read(name):
    reader = vtkXMLImageDataReader()
    reader.SetFileName(os.path.join(DATA, name))
    reader.Update()
    return reader.GetOutput()


def blobs(dims, seed=3):
    source = brickvertex.vtkSparseVolumeSource()
    source.SetPhantomToBlobs()
    source.SetNumberOfBlobs(40)
    source.SetSeed(seed)
    source.SetDimensions(*dims)
    source.Update()
    return source.GetOutput()


def noise(dims):
    """A random uint8 volume, for build timings only: the build's loops are
    branch-free, so its cost does not depend on the values (and generating
    the 40-blob phantom at this size takes minutes here)."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData
    values = np.random.default_rng(3).integers(0, 256, size=dims[0] * dims[1] * dims[2], dtype=np.uint8)
    image = vtkImageData()
    image.SetDimensions(*dims)
    array = numpy_to_vtk(values, deep=0)
    array._keep = values
    image.GetPointData().SetScalars(array)
    image._keep = array
    return image


def time_build(image, one_pass, repeat):
    scalars = image.GetPointData().GetScalars()
    dims = image.GetDimensions()
    best = None
    for _ in range(repeat):
        builder = brickvertex.vtkBrickRangeBuilder()
        builder.SetBrickSize(4)
        builder.SetOnePass(one_pass)
        start = time.perf_counter()
        ok = builder.Build(scalars, dims)
        ms = (time.perf_counter() - start) * 1e3
        assert ok
        best = ms if best is None else min(best, ms)
    return best, builder.GetRanges()


def build(args):
    volumes = [("ct_chest 512x512x275 uint16", lambda: read("ct_chest.vti"))]
    if args.large:
        volumes += [("random 1024x1024x512 uint8", lambda: noise((1024, 1024, 512))),
                    ("random 1024x1024x1024 uint8", lambda: noise((1024, 1024, 1024)))]
    # Timings mean something only on an idle machine: the load is recorded.
    rows = [{"load_average": round(os.getloadavg()[0], 2)}]
    for title, make in volumes:
        image = make()
        scalars = image.GetPointData().GetScalars()
        mb = scalars.GetNumberOfValues() * scalars.GetDataTypeSize() / 1e6
        ranges = {}
        for backend in ("Sequential", "STDThread"):
            vtkSMPTools.SetBackend(backend)
            threads = vtkSMPTools.GetEstimatedNumberOfThreads()
            for one_pass in (True, False):
                repeat = args.repeat if (one_pass or mb < 300) else 1
                ms, r = time_build(image, one_pass, repeat)
                ranges[(backend, one_pass)] = r
                row = {"volume": title, "MB": round(mb, 1), "backend": backend, "threads": threads,
                       "build": "one pass" if one_pass else "per brick", "ms": round(ms, 1),
                       "MB/s": round(mb / ms * 1e3, 1)}
                rows.append(row)
                print("%-28s %-10s %d thread(s) %-9s %8.1f ms %8.1f MB/s" % (
                    title, backend, threads, row["build"], ms, row["MB/s"]), flush=True)
        first = next(iter(ranges.values()))
        from vtkmodules.util.numpy_support import vtk_to_numpy
        import numpy as np
        same = all(np.array_equal(vtk_to_numpy(first), vtk_to_numpy(r)) for r in ranges.values())
        print("  all four builds identical: %s" % same, flush=True)
        rows.append({"volume": title, "identical": bool(same)})
        del image, ranges
    return rows


def memory(args):
    scenes = [("engine.vti", [(0, 0.0), (60, 0.0), (100, 0.03), (230, 0.7), (255, 0.9)]),
              ("foot_lossy.vti", [(0, 0.0), (70, 0.0), (110, 0.15), (255, 0.9)]),
              ("ct_chest.vti", [(0, 0.0), (1250, 0.0), (1400, 0.15), (2979, 0.9)]),
              ("stag_beetle_lossy.vti", [(0, 0.0), (800, 0.0), (1600, 0.2), (4095, 0.7)])]
    rows = []
    for name, points in scenes:
        image = read(name)
        scalars = image.GetPointData().GetScalars()
        volume_bytes = scalars.GetNumberOfValues() * min(scalars.GetDataTypeSize(), 4)
        for size in (4, 8, 0):
            mapper = brickvertex.vtkBrickVertexVolumeMapper()
            mapper.SetInputData(image)
            mapper.SetBrickSize(size)
            opacity = vtk.vtkPiecewiseFunction()
            for v, a in points:
                opacity.AddPoint(v, a)
            prop = vtk.vtkVolumeProperty()
            prop.SetScalarOpacity(opacity)
            prop.SetInterpolationTypeToLinear()
            volume = vtk.vtkVolume()
            volume.SetMapper(mapper)
            volume.SetProperty(prop)
            ren = vtk.vtkRenderer()
            ren.AddVolume(volume)
            win = vtk.vtkRenderWindow()
            win.SetOffScreenRendering(1)
            win.SetSize(256, 256)
            win.AddRenderer(ren)
            ren.ResetCamera()
            win.Render()
            bricks = mapper.GetBrickGPUMemorySize()
            row = {"volume": name, "dtype": scalars.GetDataTypeAsString(),
                   "brick size": mapper.GetBrickSize() if size == 0 else size, "auto": size == 0,
                   "bricks": mapper.GetNumberOfBricks(), "skipping": bool(mapper.GetSkippingActive()),
                   "brick GPU bytes": bricks, "GPU bytes": mapper.GetGPUMemorySize(),
                   "volume bytes": volume_bytes, "brick GPU / volume %": round(100.0 * bricks / volume_bytes, 2)}
            rows.append(row)
            print("%-22s %-15s %2d%s %9d bricks  bricks %10d B = %6.2f %% of the volume  (all %d B)" % (
                name, row["dtype"], row["brick size"], " (auto)" if size == 0 else "       ",
                row["bricks"], bricks, row["brick GPU / volume %"], row["GPU bytes"]), flush=True)
            win.Finalize()
    return rows


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("what", choices=["build", "memory"])
    p.add_argument("--large", action="store_true", help="also the generated 512 MiB and 1 GiB volumes")
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--json", help="write the rows here")
    args = p.parse_args()
    rows = build(args) if args.what == "build" else memory(args)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    sys.exit(main())

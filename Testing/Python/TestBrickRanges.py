"""vtkBrickRangeBuilder against a brute-force computation.

Random volumes of several scalar types and odd sizes (including one-voxel
slabs, dimensions brick sizes do not divide, and volumes smaller than one
brick), brick sizes 1, 3, 7, 16 and larger than the volume, apron 0, 1 and 2,
NaNs; and the Sequential and STDThread SMP backends give identical ranges.

The oracle slices the numpy array per brick with its own index arithmetic:
brick b covers cells [b*B, (b+1)*B), i.e. points b*B .. (b+1)*B, extended by
the apron and clamped to the volume."""
import numpy as np
import vtk  # noqa: F401
from vtkmodules.vtkCommonCore import vtkSMPTools
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import brickvertex
import bvtest


def oracle(volume, brick, apron):
    nz, ny, nx = volume.shape
    grid = [max(1, -(-(n - 1) // brick)) for n in (nx, ny, nz)]
    out = np.empty((grid[2], grid[1], grid[0], 2), dtype=np.float64)
    for k in range(grid[2]):
        for j in range(grid[1]):
            for i in range(grid[0]):
                block = volume[max(0, k * brick - apron):min(nz, (k + 1) * brick + apron + 1),
                               max(0, j * brick - apron):min(ny, (j + 1) * brick + apron + 1),
                               max(0, i * brick - apron):min(nx, (i + 1) * brick + apron + 1)]
                values = block[~np.isnan(block)] if block.dtype.kind == "f" else block
                if values.size != block.size:
                    out[k, j, i] = (-np.inf, np.inf)
                else:
                    out[k, j, i] = (values.min(), values.max())
    return grid, out.reshape(-1, 2)


def build(volume, brick, apron):
    nz, ny, nx = volume.shape
    array = numpy_to_vtk(volume.ravel(), deep=1)
    builder = brickvertex.vtkBrickRangeBuilder()
    builder.SetBrickSize(brick)
    builder.SetApron(apron)
    bvtest.check(builder.Build(array, (nx, ny, nz)), "Build failed for %s" % (volume.shape,))
    ranges = builder.GetRanges()
    bvtest.check(ranges.GetDataType() == array.GetDataType(),
                 "ranges are %s, input %s" % (ranges.GetDataTypeAsString(), array.GetDataTypeAsString()))
    return builder.GetBrickGrid(), vtk_to_numpy(ranges).astype(np.float64).reshape(-1, 2)


rng = np.random.default_rng(20261213)
shapes = [(9, 7, 5), (1, 7, 9), (3, 1, 4), (17, 13, 31), (2, 2, 2), (61, 3, 127)]
types = [np.uint8, np.int8, np.int16, np.uint16, np.int32, np.float32, np.float64, np.int64]
cases = 0
for shape in shapes:
    for dtype in types:
        if np.dtype(dtype).kind == "f":
            volume = rng.normal(0, 100, shape).astype(dtype)
        else:
            info = np.iinfo(dtype)
            volume = rng.integers(max(info.min, -30000), min(info.max, 30000), shape, endpoint=True).astype(dtype)
        for brick in (1, 3, 7, 16, 1000):
            if brick == 1 and np.prod(shape) > 5000:
                continue
            for apron in (0, 1, 2):
                grid, got = build(volume, brick, apron)
                want_grid, want = oracle(volume, brick, apron)
                bvtest.check(list(grid) == want_grid, "grid %s, expected %s (%s, B=%d)" % (
                    grid, want_grid, shape, brick))
                bvtest.check(np.array_equal(got, want), "ranges differ: %s %s B=%d apron=%d" % (
                    shape, np.dtype(dtype).name, brick, apron))
                cases += 1

# NaN: a brick holding a NaN may hold any value.
volume = rng.normal(0, 1, (12, 12, 12)).astype(np.float32)
volume[3, 4, 5] = np.nan
grid, got = build(volume, 8, 1)
_, want = oracle(volume, 8, 1)
bvtest.check(np.array_equal(got, want), "NaN ranges differ")
bvtest.check(np.isinf(got[0]).all(), "the brick holding the NaN is not [-inf, inf]: %s" % got[0])
bvtest.check(np.isfinite(got[-1]).all(), "a brick without NaN got an infinite range")
cases += 1

# Both SMP backends, on a volume large enough to be split across threads.
volume = rng.integers(0, 255, (64, 96, 80), endpoint=True).astype(np.uint8)
results = {}
for backend in ("Sequential", "STDThread"):
    bvtest.check(vtkSMPTools.SetBackend(backend), "SMP backend %s unavailable" % backend)
    results[backend] = build(volume, 8, 1)[1]
    print("backend %s: %d thread(s)" % (vtkSMPTools.GetBackend(),
                                        vtkSMPTools.GetEstimatedNumberOfThreads()))
bvtest.check(np.array_equal(results["Sequential"], results["STDThread"]),
             "Sequential and STDThread ranges differ")
bvtest.check(np.array_equal(results["STDThread"], oracle(volume, 8, 1)[1]), "threaded ranges wrong")

# The one-pass build (AOS arrays, the default) against the per-brick loop:
# several components, cell scalars, NaNs and infinities, both backends.
def build_both(volume, nc, brick, apron, cells):
    nz, ny, nx = volume.shape[:3]
    array = numpy_to_vtk(volume.reshape(-1, nc), deep=1)
    out = []
    for one_pass in (True, False):
        builder = brickvertex.vtkBrickRangeBuilder()
        builder.SetBrickSize(brick)
        builder.SetApron(apron)
        builder.SetCellScalars(cells)
        builder.SetOnePass(one_pass)
        bvtest.check(builder.Build(array, (nx, ny, nz)), "Build failed")
        out.append(vtk_to_numpy(builder.GetRanges()).copy())
    return out


for backend in ("Sequential", "STDThread"):
    vtkSMPTools.SetBackend(backend)
    for dtype in (np.uint8, np.int16, np.float32):
        for nc in (1, 2, 3):
            volume = (rng.normal(0, 60, (23, 19, 37, nc))).astype(dtype)
            if np.dtype(dtype).kind == "f":
                volume[5, 6, 7, nc - 1] = np.nan
                volume[17, 2, 30, 0] = np.inf  # infinities count like NaNs
                volume[9, 15, 3, nc - 1] = -np.inf
            for brick, apron, cells in ((4, 1, False), (3, 2, True), (8, 0, False), (1, 1, True)):
                one, loop = build_both(volume, nc, brick, apron, cells)
                bvtest.check(np.array_equal(one, loop, equal_nan=True),
                             "one pass and per-brick loop differ: %s nc=%d B=%d apron=%d cells=%s %s" % (
                                 np.dtype(dtype).name, nc, brick, apron, cells, backend))
                cases += 1
print("%d range cases equal the brute-force oracle or the per-brick loop" % cases)

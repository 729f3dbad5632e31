"""vtkBrickRangePyramid: every level merged from the finest equals a direct
vtkBrickRangeBuilder build at that size, value for value and in the input's
type (point and cell scalars, several components, NaNs, dimensions the brick
sizes do not divide, volumes smaller than a brick); only FinestBrickSize *
2^k are levels; bad input leaves no level."""
import numpy as np
import vtk  # noqa: F401
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import brickvertex
import bvtest


def direct(array, dims, size, cells):
    builder = brickvertex.vtkBrickRangeBuilder()
    builder.SetBrickSize(size)
    builder.SetCellScalars(cells)
    bvtest.check(builder.Build(array, dims), "direct build failed")
    return builder.GetBrickGrid(), vtk_to_numpy(builder.GetRanges()).copy()


rng = np.random.default_rng(4)
shapes = [(37, 21, 18), (5, 3, 2), (64, 64, 1), (129, 8, 33)]
cases = 0
for dtype in (np.uint8, np.int16, np.float32, np.float64):
    for shape in shapes:
        for components in (1, 3):
            for cells in (False, True):
                nz, ny, nx = shape
                values = rng.normal(50, 40, (nz, ny, nx, components))
                if np.dtype(dtype).kind == "f":
                    values[rng.random(values.shape) < 0.002] = np.nan
                values = values.astype(dtype) if np.dtype(dtype).kind == "f" else \
                    np.clip(values, np.iinfo(dtype).min, np.iinfo(dtype).max).astype(dtype)
                array = numpy_to_vtk(values.reshape(-1, components), deep=1)
                dims = (nx, ny, nz)
                pyramid = brickvertex.vtkBrickRangePyramid()
                bvtest.check(pyramid.Build(array, dims, cells), "pyramid build failed")
                for size in (4, 8, 16, 32, 64, 128):
                    ranges = pyramid.GetRanges(size)
                    grid = [0, 0, 0]
                    bvtest.check(ranges is not None and pyramid.GetBrickGrid(size, grid),
                                 "no level %d" % size)
                    want_grid, want = direct(array, dims, size, cells)
                    got = vtk_to_numpy(ranges)
                    bvtest.check(tuple(grid) == tuple(want_grid),
                                 "%s %s size %d: grid %s, direct %s" % (dtype.__name__, shape, size, grid, want_grid))
                    bvtest.check(ranges.GetDataType() == array.GetDataType(), "level %d changed the type" % size)
                    same = np.array_equal(got, want, equal_nan=np.dtype(dtype).kind == "f")
                    bvtest.check(same, "%s %s comps %d cells %d size %d: merged ranges differ from a direct build"
                                 % (dtype.__name__, shape, components, cells, size))
                    cases += 1
print("%d levels equal to direct builds" % cases)

pyramid = brickvertex.vtkBrickRangePyramid()
bvtest.check(pyramid.GetRanges(8) is None, "ranges before any build")
array = numpy_to_vtk(np.arange(1000, dtype=np.uint8), deep=1)
bvtest.check(pyramid.Build(array, (10, 10, 10), False), "build failed")
for size, level in ((4, True), (8, True), (32, True), (2, False), (12, False), (6, False)):
    bvtest.check(pyramid.IsLevel(size) == level, "IsLevel(%d) should be %s" % (size, level))
    bvtest.check((pyramid.GetRanges(size) is not None) == level, "GetRanges(%d)" % size)
# A size of its own: a one-level pyramid.
pyramid.SetFinestBrickSize(6)
bvtest.check(pyramid.Build(array, (10, 10, 10), False) and pyramid.GetRanges(6) is not None
             and pyramid.GetRanges(12) is not None and pyramid.GetRanges(8) is None, "finest 6")

with bvtest.VTKOutput() as output:
    ok = pyramid.Build(array, (10, 10, 11), False)
bvtest.check(not ok and not pyramid.IsBuilt() and pyramid.GetRanges(6) is None,
             "a mismatched size left a level")
bvtest.check(any("tuples" in m for m in output.errors), "no error for the mismatch: %s" % output.errors)
print("levels, own sizes and bad input as expected")

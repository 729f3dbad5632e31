"""Data extremes, equal to VTK's ray caster: every scalar type VTK's mapper
accepts (signed/unsigned char, short, int, long, long long, float, double),
NaN and +-Inf values, a constant volume (min = max; as an isosurface at its
value a fallback: VTK's contour values divide by zero), value ranges near 1e-30
and 1e30, one-voxel-thick slabs, a 2x2x2 volume, prime dimensions
(127x61x3) and a brick larger than every dimension (no brick work: the
volume is one brick; vtkBrickRangeBuilder's own tests build such sizes)."""
import numpy as np
import vtk  # noqa: F401
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import bvscenes

phantom = vtk_to_numpy(bvscenes.phantom(dims=(96, 96, 72)).GetPointData().GetScalars())
phantom = phantom.reshape(72, 96, 96).astype(np.float64)


def make(values, dtype=None):
    image = vtkImageData()
    z, y, x = values.shape
    image.SetDimensions(x, y, z)
    values = np.ascontiguousarray(values if dtype is None else values.astype(dtype)).ravel()
    # numpy's int8 would become VTK_CHAR, which VTK's mapper rejects.
    kind = vtk.VTK_SIGNED_CHAR if values.dtype == np.int8 else None
    array = numpy_to_vtk(values, deep=1, array_type=kind)
    array.SetName("v")
    image.GetPointData().SetScalars(array)
    return image


def in_range(low, high):
    """The phantom mapped affinely onto [low, high] (phantom 0..255)."""
    return low + (high - low) * phantom / 255.0


def scene(image, low=0.0, high=255.0, opacity="ramp", camera="outside"):
    points = [(low + (high - low) * v / 255.0, a) for v, a in bvscenes.OPACITIES[opacity]]
    return lambda: bvscenes.EqualityScene(image, opacity=points, camera=camera, size=(160, 160))


cases = []
for dtype, low, high in ((np.int8, -120, 120), (np.uint8, 0, 255), (np.int16, -30000, 30000),
                         (np.uint16, 0, 65000), (np.int32, -2e9, 2e9), (np.uint32, 0, 4e9),
                         (np.int64, -4e12, 4e12), (np.uint64, 0, 8e12), (np.float32, -5.0, 9.0),
                         (np.float64, -1e5, 1e5)):
    name = "Extreme-type-%s" % np.dtype(dtype).name
    cases.append((name, scene(make(np.round(in_range(low, high)) if np.dtype(dtype).kind != "f"
                                   else in_range(low, high), dtype), low, high), {}))

special = in_range(0.0, 1.0).astype(np.float32)
special[10:14, 10:14, 10:14] = np.nan
special[60:62, 80:84, 5:9] = np.inf
special[30, 30, 70:75] = -np.inf
cases.append(("Extreme-nan-inf", scene(make(special), 0.0, 1.0), {}))
cases.append(("Extreme-constant", scene(make(np.full((40, 50, 60), 100, np.uint8)), opacity="ramp"),
              {"expect": "all"}))
cases.append(("Extreme-constant-transparent",
              scene(make(np.full((40, 50, 60), 10, np.uint8)), opacity="ramp"),
              {"expect": "none", "min_covered": 0}))


def isosurfaces_at(*values):
    def setup(mapper, scene):
        mapper.SetBlendModeToIsoSurface()
        scene.property.GetIsoSurfaceValues().SetNumberOfContours(len(values))
        for i, value in enumerate(values):
            scene.property.GetIsoSurfaceValues().SetValue(i, value)
    return setup


# A constant float volume with infinities (its finite range is one value):
# VTK normalises contour values by it, 0 / 0 (NaN) and -0.5 / 0 (-Inf) in its
# shader, and then draws a surface on rays (fuzz seed 33 case 258).
constant = np.ones((40, 50, 60), np.float32)
constant[20, 10:40, 10:50] = np.inf
cases.append(("Extreme-constant-isosurface",
              lambda: bvscenes.EqualityScene(make(constant), opacity="opaque", size=(160, 160),
                                             background=(60, 70, 90)),
              {"setup": isosurfaces_at(1.0, 0.5), "reason": "not finite in float"}))
cases.append(("Extreme-tiny-values", scene(make(in_range(1e-30, 9e-30), np.float32), 1e-30, 9e-30), {}))
cases.append(("Extreme-huge-values", scene(make(in_range(-3e30, 7e30), np.float32), -3e30, 7e30), {}))
cases.append(("Extreme-slab-z", scene(make(phantom[36:37].copy(), np.uint8), opacity="opaque",
                                      camera="front"), {"reason": "one point thick", "min_covered": 0}))
cases.append(("Extreme-slab-y", scene(make(phantom[:, 40:42].copy(), np.uint8), camera="front"),
              {"brick": 4}))
cases.append(("Extreme-2x2x2", scene(make(np.array([[[0, 255], [40, 120]], [[200, 0], [90, 250]]],
                                                  np.uint8)), opacity="opaque"),
              {"reason": "fits in one brick"}))
cases.append(("Extreme-primes-127x61x3", scene(make(phantom[30:33, 10:71, :].repeat(2, axis=2)[:, :, :127]
                                                    .copy(), np.uint8)), {"brick": 7}))
cases.append(("Extreme-brick-larger-than-volume", scene(make(phantom, np.uint8)),
              {"brick": 500, "reason": "fits in one brick"}))
bvscenes.run_cases(cases)

"""Transfer-function kinds, each equal to VTK's ray caster while skipping:
band-shaped and non-monotone opacity, a step placed exactly on a brick's
maximum and another on a brick's minimum, gradient opacity enabled and
disabled, 2D transfer functions (one VTK resamples to its texture size and
one it does not), independent (2 and 4) and dependent (2 and 4, RGBA)
components, ScalarOpacityRangeType NATIVE, nearest and linear
interpolation, and extreme ScalarOpacityUnitDistance."""
import numpy as np
import vtk  # noqa: F401
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import vtkColorTransferFunction
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import brickvertex
import bvscenes
import bvtest

image = bvscenes.phantom()
values = vtk_to_numpy(image.GetPointData().GetScalars()).astype(np.float64)


def scene(opacity="ramp", data=None, **kwargs):
    return lambda: bvscenes.EqualityScene(data if data is not None else image, opacity=opacity,
                                          camera="outside", size=(200, 200), **kwargs)


def with_components(columns, name):
    out = vtkImageData()
    out.CopyStructure(image)
    array = numpy_to_vtk(np.clip(np.stack(columns, axis=1), 0, 255).astype(np.uint8).copy(), deep=1)
    array.SetName(name)
    out.GetPointData().SetScalars(array)
    return out


# A brick range to place steps on, from the mapper's own cache after a render
# at a fixed size (in the "auto" variant too: the size it picks from a cold
# start may have no brick inside the aluminium).
probe = bvscenes.EqualityScene(image, opacity="ramp", size=(64, 64))
probe_mapper = probe.configure(brickvertex.vtkBrickVertexVolumeMapper())
probe_mapper.SetBrickSize(8)
probe.render(probe_mapper, "TF-probe")
ranges = vtk_to_numpy(probe_mapper.GetBrickRanges()).astype(float)
inner = ranges[(ranges[:, 0] > 80) & (ranges[:, 1] < 200)]
bvtest.check(len(inner), "no brick inside the aluminium to place a step on")
step_max = float(inner[0, 1])
step_min = float(inner[0, 0])
print("steps on a brick's maximum %g and minimum %g" % (step_max, step_min))


def gradient_opacity(enabled):
    def setup(mapper, scene):
        g = vtkPiecewiseFunction()
        g.AddPoint(0, 0.0)
        g.AddPoint(10, 0.3)
        g.AddPoint(60, 1.0)
        scene.property.SetGradientOpacity(g)
        scene.property.SetDisableGradientOpacity(0 if enabled else 1)
    return setup


def transfer_2d(width, height):
    def setup(mapper, scene):
        tf = vtkImageData()
        tf.SetDimensions(width, height, 1)
        x = (np.arange(width) + 0.5) / width
        y = (np.arange(height) + 0.5) / height
        X, Y = np.meshgrid(x, y)
        rgba = np.zeros((height, width, 4), np.float32)
        band = (X > 0.3) & (X < 0.45)  # the aluminium, in normalised scalar
        steel = X > 0.82
        rgba[..., 0] = X
        rgba[..., 1] = 0.6
        rgba[..., 2] = 1.0 - X
        rgba[..., 3] = np.where(band, 0.05 + 0.3 * Y, 0.0) + np.where(steel, 0.5, 0.0)
        tf.GetPointData().SetScalars(numpy_to_vtk(rgba.reshape(-1, 4), deep=1))
        scene.property.SetTransferFunctionModeTo2D()
        scene.property.SetTransferFunction2D(tf)
        scene.keep = tf
    return setup


def components(independent, functions):
    def setup(mapper, scene):
        scene.property.SetIndependentComponents(independent)
        for c, points in enumerate(functions):
            scene.property.SetScalarOpacity(c, bvscenes.opacity_function(points))
            scene.property.SetColor(c, bvscenes.color_function())
    return setup


def native_range(mapper, scene):
    mapper.SetScalarOpacityRangeType(mapper.NATIVE)


def unit_distance(value):
    return lambda mapper, scene: scene.property.SetScalarOpacityUnitDistance(value)


two = with_components([values, 255 - values], "two")
blob = vtk_to_numpy(bvscenes.phantom("blobs", dims=(128, 128, 96)).GetPointData().GetScalars())
four = with_components([values, blob, 255 - values, np.minimum(values, blob)], "four")
rgba = with_components([values, blob, 128 + 0 * values, np.where(values > 180, values, 0)], "rgba")

BAND = bvscenes.OPACITIES["band"]
INTERIOR = bvscenes.OPACITIES["interior"]
TRANSPARENT = bvscenes.OPACITIES["transparent"]
bvscenes.run_cases([
    ("TF-band", scene("band"), {}),
    ("TF-non-monotone", scene([(0, 0), (70, 0), (95, 0.3), (110, 0.0), (200, 0.0), (230, 0.5),
                               (240, 0.05), (255, 0.0)]), {}),
    ("TF-step-on-brick-max", scene([(0, 0.0), (step_max - 0.5, 0.0), (step_max, 0.6), (255, 0.6)]), {}),
    ("TF-step-on-brick-min", scene([(0, 0.0), (step_min - 0.5, 0.0), (step_min, 0.4), (255, 0.4)]), {}),
    ("TF-gradient-opacity-on", scene("ramp"), {"setup": gradient_opacity(True)}),
    ("TF-gradient-opacity-off", scene("ramp"), {"setup": gradient_opacity(False)}),
    ("TF-2d-exact-size", scene("ramp"), {"setup": transfer_2d(1024, 1024)}),
    ("TF-2d-resampled", scene("ramp"), {"setup": transfer_2d(300, 40)}),
    ("TF-independent-2", scene(data=two),
     {"setup": components(True, [INTERIOR, TRANSPARENT])}),
    ("TF-independent-4", scene(data=four),
     {"setup": components(True, [INTERIOR, [(0, 0), (200, 0), (240, 0.3), (255, 0.3)], TRANSPARENT,
                                 TRANSPARENT])}),
    # dependent: the second component (255 - value) drives the opacity
    ("TF-dependent-2", scene(data=two),
     {"setup": components(False, [[(0, 0.4), (50, 0.4), (51, 0.0), (255, 0.0)]])}),
    ("TF-dependent-4-rgba", scene(data=rgba), {"setup": components(False, [[(0, 0.0), (150, 0.0), (200, 0.5), (255, 0.8)]])}),
    # NATIVE: the table spans the function's range [100, 200] while VTK still
    # looks it up with the data-normalised coordinate (a quirk kept as is)
    ("TF-native-range", scene([(100, 0.0), (150, 0.0), (180, 0.5), (200, 0.0)]),
     {"setup": native_range}),
    ("TF-nearest", scene("band", interpolation="nearest"), {}),
    ("TF-linear", scene("band", interpolation="linear"), {}),
    ("TF-unit-distance-tiny", scene("ramp"), {"setup": unit_distance(1e-6)}),
    ("TF-unit-distance-large", scene("opaque"), {"setup": unit_distance(300.0), "expect": "all"}),
    ("TF-unit-distance-large-band", scene("interior"), {"setup": unit_distance(40.0)}),
    # so faint that nothing shows in 8 bits, in either image
    ("TF-unit-distance-huge", scene("ramp"), {"setup": unit_distance(1e6), "min_covered": 0}),
])

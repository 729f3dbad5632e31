"""Where skipping is not exact the mapper renders exactly as the superclass
and says why (a few representative reasons; TestExact* cover the rest):
the slice blend mode, skipping turned off, dependent three-component (RGB)
data (which VTK itself rejects), negative spacing, partitioned cell data. Each falls back with its reason and is bit-identical
to VTK's image; turning skipping back on skips again."""
import numpy as np
import vtk  # noqa: F401
from vtkmodules.vtkCommonDataModel import vtkPlane
from vtkmodules.util.numpy_support import numpy_to_vtk

import bvscenes
import bvtest

image = bvscenes.phantom()


def rgb(image):
    out = vtk.vtkImageData()
    out.DeepCopy(image)
    a = np.frombuffer(memoryview(image.GetPointData().GetScalars()), dtype=np.uint8)
    out.GetPointData().SetScalars(numpy_to_vtk(np.stack([a, 255 - a, a // 2], axis=1).copy(), deep=1))
    return out


def negative_spacing(image):
    out = vtk.vtkImageData()
    out.DeepCopy(image)
    out.SetSpacing(-1, 1, 1)
    return out


def cell_data(image):
    """The same values on the cells of an image one point larger."""
    out = vtk.vtkImageData()
    dims = image.GetDimensions()
    out.SetDimensions(dims[0] + 1, dims[1] + 1, dims[2] + 1)
    out.GetCellData().SetScalars(image.GetPointData().GetScalars())
    return out


def apply(name, mapper, scene):
    if name == "slice":
        mapper.SetBlendModeToSlice()
        plane = vtkPlane()
        plane.SetOrigin(64, 64, 40)
        plane.SetNormal(1, 0.3, 0)
        scene.property.SetSliceFunction(plane)
    elif name == "skipping-off":
        if hasattr(mapper, "EmptySpaceSkippingOff"):
            mapper.EmptySpaceSkippingOff()
    elif name == "partitioned-cells":
        mapper.SetPartitions(2, 1, 1)


CASES = [
    ("slice", image, "slice"),
    ("skipping-off", image, "off"),
    # VTK 9.2 refuses dependent three-component data (it prints an error and
    # renders nothing); so does the mapper, saying so.
    ("rgb", rgb(image), "rejected"),
    ("negative-spacing", negative_spacing(image), "negative spacing"),
    # VTK 9.2's partitioned blocks stretch cell data over other places than
    # the cells' own (found by ./run fuzz, seed 11 case 25).
    ("partitioned-cells", cell_data(image), "partitioned cell data"),
]
for name, data, reason in CASES:
    scene = bvscenes.EqualityScene(data, opacity="ramp", camera="outside")
    mapper = scene.configure(bvscenes.brick_mapper(8))
    reference = scene.configure(bvscenes.vtkOpenGLGPUVolumeRayCastMapper())
    apply(name, mapper, scene)
    apply(name, reference, scene)
    if name == "rgb":
        scene.property.IndependentComponentsOff()
    result = scene.compare(mapper, "Fallback-" + name, reference=reference,
                           min_covered=0 if reason == "rejected" else 1)
    print("%-16s reason %-50r %s" % (name, mapper.GetFallbackReason(), bvtest.summary(result)))
    bvtest.check(not mapper.GetSkippingActive(), "%s: skipping was active" % name)
    bvtest.check(reason in mapper.GetFallbackReason(),
                 "%s: fallback reason %r lacks %r" % (name, mapper.GetFallbackReason(), reason))
    bvtest.check(result["passed"], "%s: the fallback image differs from VTK's" % name)
    bvtest.check(result["identical_fraction"] == 1.0, "%s: the fallback is not bit-identical" % name)

# Back on: skipping again.
scene = bvscenes.EqualityScene(image, opacity="ramp", camera="outside")
mapper = scene.configure(bvscenes.brick_mapper(8))
mapper.EmptySpaceSkippingOff()
scene.render(mapper, "Fallback-toggle-off")
bvtest.check(not mapper.GetSkippingActive(), "skipping active while off")
mapper.EmptySpaceSkippingOn()
result = scene.compare(mapper, "Fallback-toggle-on")
bvscenes.check_skipping(mapper, "toggled back on")
bvtest.check(result["passed"] and mapper.GetFallbackReason() == "", "toggling back on failed")

"""Where skipping is not (yet) exact the mapper renders exactly as the
superclass and says why: blend modes other than composite, skipping turned
off, cropping, clipping planes, multi-component data, cell data. Each falls
back with its reason and equals VTK's image; turning skipping back on skips
again."""
import numpy as np
import vtk  # noqa: F401
from vtkmodules.vtkCommonDataModel import vtkPlane
from vtkmodules.util.numpy_support import numpy_to_vtk

import bvscenes
import bvtest

image = bvscenes.phantom()


def two_components(image):
    out = vtk.vtkImageData()
    out.DeepCopy(image)
    a = np.frombuffer(memoryview(image.GetPointData().GetScalars()), dtype=np.uint8)
    out.GetPointData().SetScalars(numpy_to_vtk(np.stack([a, 255 - a], axis=1).copy(), deep=1))
    return out


def cell_data(image):
    out = vtk.vtkImageData()
    out.DeepCopy(image)
    dims = out.GetDimensions()
    scalars = out.GetPointData().GetScalars()
    out.SetDimensions(dims[0] + 1, dims[1] + 1, dims[2] + 1)
    out.GetPointData().Initialize()
    out.GetCellData().SetScalars(scalars)
    return out


def apply(name, mapper, scene):
    if name == "mip":
        mapper.SetBlendModeToMaximumIntensity()
    elif name == "skipping-off":
        if hasattr(mapper, "EmptySpaceSkippingOff"):
            mapper.EmptySpaceSkippingOff()
    elif name == "cropping":
        mapper.SetCropping(1)
        mapper.SetCroppingRegionPlanes(10, 90, 10, 100, 0, 70)
    elif name == "clipping":
        plane = vtkPlane()
        plane.SetOrigin(64, 64, 40)
        plane.SetNormal(1, 0.3, 0)
        mapper.AddClippingPlane(plane)


CASES = [
    ("mip", image, "maximum intensity"),
    ("skipping-off", image, "off"),
    ("cropping", image, "cropping"),
    ("clipping", image, "clipping"),
    ("two-components", two_components(image), "multi-component"),
    ("cell-data", cell_data(image), "cell scalars"),
]
for name, data, reason in CASES:
    scene = bvscenes.EqualityScene(data, opacity="ramp", camera="outside")
    mapper = scene.configure(bvscenes.brick_mapper(8))
    reference = scene.configure(bvscenes.vtkOpenGLGPUVolumeRayCastMapper())
    apply(name, mapper, scene)
    apply(name, reference, scene)
    if name == "two-components":
        scene.property.IndependentComponentsOff()
    result = scene.compare(mapper, "Fallback-" + name, reference=reference)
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

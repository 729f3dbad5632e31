"""Equality with VTK's ray caster across the life of a mapper:
- time-varying input replaced every frame (bricks rebuilt each frame);
- ReleaseGraphicsResources followed by a render (GPU state rebuilt);
- one mapper shown in two render windows in turn (per-context resources are
  rebuilt on every switch: correct, and documented as slow);
- hardware selection (picking) of the volume: falls back during selection
  passes, selects what VTK's mapper selects, and skips again afterwards;
- RenderToImage: the colour and depth images equal VTK's (a fallback);
- two BrickVertex mappers in one window re-culling in turn (they share the
  cull program), with no VTK message;
- a mapper outliving its window, destroyed while another window is current:
  its GPU resources were released with the first window, so nothing of the
  second is touched (no GL error when the second window goes)."""
import numpy as np
import vtk  # noqa: F401
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkDataObject
from vtkmodules.vtkRenderingCore import vtkHardwareSelector
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper
from vtkmodules.util.numpy_support import vtk_to_numpy

import bvscenes
import bvtest

failures = []


def report(name, result, mapper):
    print("%-36s %s  [skipping %d: %s]" % (name, bvtest.summary(result), mapper.GetSkippingActive(),
                                            mapper.GetFallbackReason() or "active"))
    if not result["passed"]:
        failures.append(name)


# Time-varying input: a new image every frame.
scene = bvscenes.EqualityScene(bvscenes.phantom("blobs", seed=1), opacity="ramp", size=(200, 200))
mapper = scene.configure(bvscenes.brick_mapper(8))
reference = scene.configure(vtkOpenGLGPUVolumeRayCastMapper())
for frame in range(3):
    data = bvscenes.phantom("blobs", seed=frame + 1)
    mapper.SetInputData(data)
    reference.SetInputData(data)
    report("Lifecycle-time-varying-%d" % frame, scene.compare(mapper, "Lifecycle-tv", reference), mapper)
    bvscenes.check_skipping(mapper, "time-varying")
bvtest.check(mapper.GetBrickBuildCount() == 3, "time-varying input: %d brick builds for 3 frames"
             % mapper.GetBrickBuildCount())

# ReleaseGraphicsResources, then render again.
scene = bvscenes.EqualityScene(bvscenes.phantom(), opacity="interior", size=(200, 200))
mapper = scene.configure(bvscenes.brick_mapper(8))
scene.render(mapper, "Lifecycle-before-release")
culls = mapper.GetCullCount()
mapper.ReleaseGraphicsResources(scene.window)
result = scene.compare(mapper, "Lifecycle-after-release")
report("Lifecycle-after-release", result, mapper)
bvscenes.check_skipping(mapper, "after release")
bvtest.check(mapper.GetCullCount() == culls + 1, "released resources were not culled again")

# One mapper in two windows in turn.
first = bvscenes.EqualityScene(bvscenes.phantom(), opacity="ramp", size=(200, 200))
second = bvscenes.EqualityScene(first.image, opacity="ramp", size=(180, 220), camera="front")
shared = first.configure(bvscenes.brick_mapper(8))
for turn in range(2):
    for name, s in (("first", first), ("second", second)):
        report("Lifecycle-two-windows-%s-%d" % (name, turn),
               s.compare(shared, "Lifecycle-two-windows"), shared)
        bvscenes.check_skipping(shared, "two windows")

# Hardware selection of the volume.
selected = {}
for label, make in (("vtk", lambda: vtkOpenGLGPUVolumeRayCastMapper()),
                    ("bv", lambda: bvscenes.brick_mapper(8))):
    s = bvscenes.EqualityScene(bvscenes.phantom(), opacity="interior", size=(200, 200))
    m = s.configure(make())
    s.volume.SetMapper(m)
    s.window.Render()
    selector = vtkHardwareSelector()
    selector.SetRenderer(s.renderer)
    selector.SetFieldAssociation(vtkDataObject.FIELD_ASSOCIATION_CELLS)
    selector.SetArea(0, 0, 199, 199)
    selection = selector.Select()
    selected[label] = selection.GetNumberOfNodes()
    if label == "bv":
        bvtest.check(selection.GetNumberOfNodes() > 0, "the volume was not selected")
        s.window.Render()
        bvscenes.check_skipping(m, "after selection")
print("selection nodes: VTK %(vtk)d, BrickVertex %(bv)d" % selected)
bvtest.check(selected["vtk"] == selected["bv"], "selection differs from VTK's: %s" % selected)

# RenderToImage: compare the images the mapper renders into.
images = {}
for label, make in (("vtk", lambda: vtkOpenGLGPUVolumeRayCastMapper()),
                    ("bv", lambda: bvscenes.brick_mapper(8))):
    s = bvscenes.EqualityScene(bvscenes.phantom(), opacity="ramp", size=(160, 160))
    m = s.configure(make())
    m.RenderToImageOn()
    m.SetClampDepthToBackface(1)
    s.volume.SetMapper(m)
    s.window.Render()
    color, depth = vtkImageData(), vtkImageData()
    m.GetColorImage(color)
    m.GetDepthImage(depth)
    images[label] = (vtk_to_numpy(color.GetPointData().GetScalars()).astype(int),
                     vtk_to_numpy(depth.GetPointData().GetScalars()).astype(float))
    if label == "bv":
        bvtest.check("RenderToImage" in m.GetFallbackReason(), "RenderToImage did not fall back")
color_diff = np.abs(images["vtk"][0] - images["bv"][0]).max()
depth_diff = np.abs(images["vtk"][1] - images["bv"][1]).max()
print("RenderToImage: colour max diff %d, depth max diff %g, %d lit pixels"
      % (color_diff, depth_diff, int((images["vtk"][0][:, :3].max(axis=1) > 0).sum())))
bvtest.check(color_diff == 0 and depth_diff == 0, "RenderToImage images differ")

# Two BrickVertex mappers in one window, re-culling in turn.
scene = bvscenes.EqualityScene(bvscenes.phantom("blobs", seed=2), opacity="band", size=(120, 120))
first, second = (scene.configure(bvscenes.brick_mapper(8)) for _ in range(2))
with bvtest.VTKOutput() as output:
    scene.render(first, "Lifecycle-two-first")
    scene.render(second, "Lifecycle-two-second")
    scene.property.GetScalarOpacity().AddPoint(120, 0.3)
    scene.render(second, "Lifecycle-two-second-edited")
    scene.render(first, "Lifecycle-two-first-edited")
bvtest.check(not output.errors and not output.warnings,
             "two mappers in one window: %s" % (output.errors + output.warnings))
bvtest.check(first.GetCullCount() == 2 and second.GetCullCount() == 2, "two mappers: culls %d, %d"
             % (first.GetCullCount(), second.GetCullCount()))
report("Lifecycle-two-mappers", scene.compare(first, "Lifecycle-two-mappers"), first)

# A mapper outliving its window.
scene = bvscenes.EqualityScene(bvscenes.phantom("blobs", seed=3), opacity="band", size=(96, 96))
orphan = scene.configure(bvscenes.brick_mapper(8))
orphan.SampleCountingOn()
scene.render(orphan, "Lifecycle-orphan")
del scene  # the window goes, the mapper stays
other = bvscenes.EqualityScene(bvscenes.phantom("blobs", seed=3), opacity="band", size=(96, 96))
reference = other.configure(vtkOpenGLGPUVolumeRayCastMapper())
with bvtest.VTKOutput() as output:
    other.render(reference, "Lifecycle-other")
    del orphan  # destroyed while the other window's context is current
    other.render(reference, "Lifecycle-other-again")
    other.window.Finalize()
bvtest.check(not output.errors and not output.warnings,
             "a mapper destroyed after its window: %s" % (output.errors + output.warnings))
print("two mappers in one window, a mapper outliving its window: no VTK message")
bvtest.check(not failures, "images differ from VTK's: %s" % ", ".join(failures))

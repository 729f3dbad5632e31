"""Sample counting measures the samples VTK's ray caster really takes:
- with skipping on and off the non-empty count and the in-visible-brick count
  are equal (no non-empty sample is ever skipped), the taken count drops;
- non-empty <= in visible bricks <= taken; the per-pixel image sums to the
  taken count;
- a parallel camera straight down z through the 64-deep box with skipping off
  takes depth / sample distance - 1 samples per ray (VTK's first sample is
  one step inside the box, the last one inside its far face);
- counting changes no pixel; MIP has no non-empty count (-1)."""
import numpy as np
import vtk  # noqa: F401
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.util.numpy_support import vtk_to_numpy

import bvscenes
import bvtest

image = bvscenes.phantom(dims=(96, 96, 65))


def counts(mapper):
    return (mapper.GetLastSampleCount(), mapper.GetLastNonEmptySampleCount(),
            mapper.GetLastInVisibleBrickSampleCount())


scene = bvscenes.EqualityScene(image, opacity="interior", size=(160, 160))
mapper = scene.configure(bvscenes.brick_mapper(8))
mapper.SampleCountingOn()
result = scene.compare(mapper, "Counting-on")
print("image with counting: %s" % bvtest.summary(result))
bvtest.check(result["passed"] and result["identical_fraction"] == 1.0, "counting changed the image")
with_skip = counts(mapper)
per_pixel = vtkImageData()
bvtest.check(mapper.GetLastSamplesPerPixel(per_pixel), "no per-pixel counts")
pixel_sum = int(vtk_to_numpy(per_pixel.GetPointData().GetScalars()).astype(np.int64).sum())
mapper.EmptySpaceSkippingOff()
scene.render(mapper, "Counting-off")
without = counts(mapper)
print("taken / non-empty / in visible bricks: skipping %s, without %s; per-pixel sum %d"
      % (with_skip, without, pixel_sum))
bvtest.check(with_skip[1] == without[1] > 0, "non-empty counts differ: %s %s" % (with_skip, without))
bvtest.check(with_skip[2] == without[2], "in-visible-brick counts differ")
bvtest.check(with_skip[0] < without[0], "skipping took no fewer samples")
for c in (with_skip, without):
    bvtest.check(c[1] <= c[2] <= c[0], "counts out of order: %s" % (c,))
bvtest.check(pixel_sum == with_skip[0], "per-pixel counts sum to %d, not %d" % (pixel_sum, with_skip[0]))
print("E = %.3f with skipping, %.3f without; B = %.3f with skipping, %.3f without" % (
    with_skip[1] / with_skip[0], without[1] / without[0], with_skip[2] / with_skip[0],
    without[2] / without[0]))

# Samples per ray against the geometry: parallel view down -z, no skipping.
scene = bvscenes.EqualityScene(image, opacity="opaque", size=(64, 64), sample_distance=0.5)
camera = scene.renderer.GetActiveCamera()
camera.SetFocalPoint(47.5, 47.5, 32)
camera.SetPosition(47.5, 47.5, 400)
camera.SetViewUp(0, 1, 0)
camera.ParallelProjectionOn()
camera.SetParallelScale(30)
scene.renderer.ResetCameraClippingRange(*image.GetBounds())
scene.property.SetScalarOpacity(bvscenes.opacity_function([(0, 0.0), (255, 0.0)]))
mapper = scene.configure(bvscenes.brick_mapper(8))
mapper.SampleCountingOn()
mapper.EmptySpaceSkippingOff()
scene.render(mapper, "Counting-geometry")
bvtest.check(mapper.GetLastSamplesPerPixel(per_pixel), "no per-pixel counts")
samples = vtk_to_numpy(per_pixel.GetPointData().GetScalars()).reshape(64, 64)
expected = 64 / 0.5 - 1
print("samples per ray through the box: %d .. %d (geometry: %g)" % (
    samples.min(), samples.max(), expected))
bvtest.check(samples.min() == samples.max() == expected, "samples per ray do not match the box depth")

# MIP: no non-empty count.
scene = bvscenes.EqualityScene(image, opacity="interior", size=(96, 96))
mapper = scene.configure(bvscenes.brick_mapper(8))
mapper.SampleCountingOn()
mapper.SetBlendModeToMaximumIntensity()
scene.render(mapper, "Counting-mip")
print("MIP counts: %s" % (counts(mapper),))
bvtest.check(mapper.GetLastNonEmptySampleCount() == -1 and mapper.GetLastSampleCount() > 0,
             "MIP counts wrong")

"""The ray census (vtkBrickVisibilityCensus::CountRays), which the cost
model's sample and leap predictions come from, measures what the ray caster
really crosses:
- through a volume with every brick visible, each census ray's entry-exit
  length is the whole volume along its direction (63 cells of a 64^3 volume
  along an axis, 63 * sqrt(2) across a face diagonal where it spans it);
- with two opaque slabs and empty space between them, its cavity share (the
  length in culled bricks between the first entry and the last exit) is the
  share of samples a ray taking every sample from entry to exit spends outside
  visible bricks, as sample counting measures it (interior leaping off, a
  parallel camera down the census direction), within 0.05, for slabs across x
  and across the (1, 1, 0) diagonal; and forced interior leaping takes about
  the samples of the visible bricks (within 10 %).
The census once measured each ray from the volume's centre on (its "not yet
entered" mark was a negative length, and the first half of each ray is
negative), so it saw half of every length and none of the cavities in front
of the centre: these checks fail on it."""
import math

import numpy as np
import vtk  # noqa: F401
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkVolume, vtkVolumeProperty

import brickvertex
import bvtest

N = 64
BRICK = 4


def volume(fill):
    a = np.zeros((N, N, N), np.uint8)  # z, y, x
    fill(a)
    image = vtkImageData()
    image.SetDimensions(N, N, N)
    scalars = numpy_to_vtk(a.ravel(), deep=1)
    scalars.SetName("values")
    image.GetPointData().SetScalars(scalars)
    return image


def slabs_x(a):
    a[:, :, :8] = 200
    a[:, :, 56:] = 200


def slabs_diagonal(a):
    x, y = np.meshgrid(np.arange(N), np.arange(N))
    s = x + y  # 0 .. 126 across the (1, 1, 0) diagonal
    a[:, (s < 20) | (s > 106)] = 200


def full(a):
    a[:] = 200


def render(image, direction, leap):
    """A leap-off (or forced) frame down `direction` with a parallel camera;
    returns the mapper after a counting frame."""
    window = bvtest.render_window(160, 160)
    renderer = vtkRenderer()
    window.AddRenderer(renderer)
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(0, 0.0)
    opacity.AddPoint(100, 0.0)
    opacity.AddPoint(200, 0.3)
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    mapper = brickvertex.vtkBrickVertexVolumeMapper()
    mapper.SetInputData(image)
    mapper.SetBrickSize(BRICK)
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetSampleDistance(0.5)
    mapper.SetInteriorLeaping(leap)
    if leap:
        mapper.SetInteriorLeapingThreshold(-1.0)  # forced, whatever the model predicts
    vol = vtkVolume()
    vol.SetProperty(prop)
    vol.SetMapper(mapper)
    renderer.AddVolume(vol)
    camera = renderer.GetActiveCamera()
    centre = [(N - 1) / 2.0] * 3
    camera.SetFocalPoint(*centre)
    camera.SetPosition(*[c - 300.0 * d for c, d in zip(centre, direction)])
    camera.SetViewUp(0, 0, 1) if abs(direction[2]) < 0.9 else camera.SetViewUp(0, 1, 0)
    camera.ParallelProjectionOn()
    renderer.ResetCamera()
    camera.SetParallelScale(camera.GetParallelScale() * 1.2)
    window.Render()
    mapper.SampleCountingOn()
    window.Render()
    mapper.SampleCountingOff()
    taken, in_visible = mapper.GetLastSampleCount(), mapper.GetLastInVisibleBrickSampleCount()
    census = mapper.GetVisibilityCensus()
    window.Finalize()
    return census, taken, in_visible


def direction_index(census, direction):
    best, index = -1.0, -1
    for i in range(13):
        u = [0.0, 0.0, 0.0]
        census.GetRayDirection(i, u)
        c = abs(sum(a * b for a, b in zip(u, direction)))
        if c > best:
            best, index = c, i
    bvtest.check(best > 0.999, "no census direction along %s" % (direction,))
    return index


failures = []

# Every brick visible: full lengths.
census, _, _ = render(volume(full), (1.0, 0.0, 0.0), False)
for axis in range(3):
    direction = [1.0 if a == axis else 0.0 for a in range(3)]
    i = direction_index(census, direction)
    length = census.GetRayEntryExit(i) / census.GetRayCovered(i)
    print("full volume, axis %d: mean entry-exit %.2f cells (expected %d), cavity %.1f" % (
        axis, length, N - 1, census.GetRayCavity(i)))
    if abs(length - (N - 1)) > 1e-3 or census.GetRayCavity(i) != 0.0:
        failures.append("full volume axis %d: mean entry-exit %.2f cells, cavity %g" % (
            axis, length, census.GetRayCavity(i)))

# Gaps: the census's cavity share against the counted one.
d = 1.0 / math.sqrt(2.0)
for name, fill, direction in (("slabs across x", slabs_x, (1.0, 0.0, 0.0)),
                              ("slabs across the diagonal", slabs_diagonal, (d, d, 0.0))):
    image = volume(fill)
    census, taken, in_visible = render(image, direction, False)
    i = direction_index(census, direction)
    share = census.GetRayCavity(i) / census.GetRayEntryExit(i)
    counted = 1.0 - in_visible / float(taken)
    print("%s: census cavity share %.3f, counted %.3f (%d samples, %d in visible bricks)" % (
        name, share, counted, taken, in_visible))
    if abs(share - counted) > 0.05:
        failures.append("%s: census cavity share %.3f, counted %.3f" % (name, share, counted))
    # The leap takes what the census says it leaves: the visible bricks'
    # samples (a probe per leap more, a few fewer where a leap ends).
    _, leap_taken, leap_in_visible = render(image, direction, True)
    print("    leaping: %d samples, %d in visible bricks" % (leap_taken, leap_in_visible))
    if abs(leap_taken - in_visible) > 0.1 * in_visible:
        failures.append("%s: leaping took %d samples, the visible bricks hold %d" % (
            name, leap_taken, in_visible))

for f in failures:
    print("FAILED: " + f)
bvtest.check(not failures, "%d census checks failed" % len(failures))
print("the census measures what the rays cross")

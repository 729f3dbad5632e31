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
  the samples of the visible bricks (within 10 %);
- the termination's bound (vtkBrickVisibilityTable::GetMinimumExtinction)
  is never above what a lookup of VTK's in the range reads, and within two
  texels of its least;
- one lookup's extinction (vtkBrickVisibilityTable::GetExtinction) is VTK's
  lookup's within 1e-3;
- rays end where VTK's early ray termination ends them: through a full
  volume of one opacity a (per unit distance u), after
  ln 255 * u / (-ln(1 - a) * spacing) cells (vtkBrickRayTermination; also
  with an anisotropic spacing and u = 2), and the samples a frame counts
  per ray agree with that within one sample and 3 % (without the termination the
  census says four to ten times as many); a new unit distance moves the
  ends without a new cull; nothing is traced for maximum
  intensity (no ray ends early) nor with gradient opacity (the table's
  bound does not hold); through an opaque ball with a soft edge, whose
  surface bricks have a lower bound of 0, the trace steps through the
  voxels and the census predicts the counted samples within 12 % at 4^3,
  8^3 and 16^3 (0.91x, 0.91x and 1.02x here; the bounds alone predicted
  1.19x, 1.13x and 1.12x);
- a visible brick is grown by the entry/exit pass's margin: rods thinner
  than a brick's cells, with interior leaping off, take the samples the
  census predicts (GetConfigurationPredictedSamples) within 10 %, where the
  ungrown census predicted 19–32 % too few.
The census once measured each ray from the volume's centre on (its "not yet
entered" mark was a negative length, and the first half of each ray is
negative), so it saw half of every length and none of the cavities in front
of the centre: these checks fail on it."""
import math

import numpy as np
import vtk  # noqa: F401
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkVolume, vtkVolumeProperty

import brickvertex
import bvtest

N = 64
BRICK = 4


def volume(fill, spacing=(1.0, 1.0, 1.0)):
    a = np.zeros((N, N, N), np.uint8)  # z, y, x
    fill(a)
    image = vtkImageData()
    image.SetDimensions(N, N, N)
    image.SetSpacing(*spacing)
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


def rods_x(a):
    # Rods along x, 3 x 3 points (2 x 2 cells) across, every 12 points in y and z.
    for y in range(4, N - 4, 12):
        for z in range(4, N - 4, 12):
            a[z:z + 3, y:y + 3, :] = 200


def render(image, direction, leap, top=0.3, brick=BRICK, predicted=False, setup=None, then=None):
    """A leap-off (or forced) frame down `direction` with a parallel camera,
    opacity `top` at 200; returns the census, the samples counted and those
    in visible bricks (and, with `predicted`, the census's prediction for
    that configuration, from an automatic mapper's frame)."""
    window = bvtest.render_window(160, 160)
    renderer = vtkRenderer()
    window.AddRenderer(renderer)
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(0, 0.0)
    opacity.AddPoint(100, 0.0)
    opacity.AddPoint(200, top)
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    mapper = brickvertex.vtkBrickVertexVolumeMapper()
    mapper.SetInputData(image)
    mapper.SetBrickSize(0 if predicted else brick)
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetSampleDistance(0.5)
    mapper.SetInteriorLeaping(leap)
    if leap:
        mapper.SetInteriorLeapingThreshold(-1.0)  # forced, whatever the model predicts
    if setup:
        setup(mapper, prop)
    vol = vtkVolume()
    vol.SetProperty(prop)
    vol.SetMapper(mapper)
    renderer.AddVolume(vol)
    camera = renderer.GetActiveCamera()
    b = image.GetBounds()
    centre = [(b[2 * k] + b[2 * k + 1]) / 2.0 for k in range(3)]
    camera.SetFocalPoint(*centre)
    camera.SetPosition(*[c - 300.0 * d for c, d in zip(centre, direction)])
    camera.SetViewUp(0, 0, 1) if abs(direction[2]) < 0.9 else camera.SetViewUp(0, 1, 0)
    camera.ParallelProjectionOn()
    renderer.ResetCamera()
    camera.SetParallelScale(camera.GetParallelScale() * 1.2)
    window.Render()
    prediction = None
    if then:
        then(window, mapper, prop)
    if predicted:
        for index in range(mapper.GetNumberOfConfigurations()):
            if mapper.GetConfigurationBrickSize(index) == brick and index % 2 == int(leap):
                prediction = mapper.GetConfigurationPredictedSamples(index)
        mapper.SetBrickSize(brick)
        window.Render()
    mapper.SampleCountingOn()
    window.Render()
    mapper.SampleCountingOff()
    taken, in_visible = mapper.GetLastSampleCount(), mapper.GetLastInVisibleBrickSampleCount()
    per_pixel = vtkImageData()
    bvtest.check(mapper.GetLastSamplesPerPixel(per_pixel), "no per-pixel sample counts")
    counts = vtk_to_numpy(per_pixel.GetPointData().GetScalars())
    global last_rays, last_termination, last_voxels
    last_rays = int(np.count_nonzero(counts))
    termination = mapper.GetRayTermination()
    last_termination = (termination.GetTraced(), termination.GetTerminatedFraction())
    last_voxels = termination.GetVoxelsTraced()
    census = mapper.GetVisibilityCensus()
    window.Finalize()
    if predicted:
        return census, taken, in_visible, prediction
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

# The bound itself: the least extinction a value range can read from the
# opacity table (a ramp from 0 at 0 to 0.5 at 255): no lookup VTK makes in
# the range (linear filtering of the table's texels, at t * W - 0.5) reads
# less, and it is within two texels of the least such lookup.
table = brickvertex.vtkBrickVisibilityTable()
ramp = vtkPiecewiseFunction()
ramp.AddPoint(0, 0.0)
ramp.AddPoint(255, 0.5)
bvtest.check(table.Build(ramp, (0.0, 255.0), True, 16384), "the table did not build")
W = table.GetWidth()
texels = [ramp.GetValue(255.0 * i / (W - 1)) for i in range(W)]


def lookup(t):
    x = min(max(t * W - 0.5, 0.0), W - 1.0)
    i = int(math.floor(x))
    j = min(i + 1, W - 1)
    return texels[i] + (x - i) * (texels[j] - texels[i])


for low, high in ((0.2, 0.3), (0.5, 0.9), (0.0, 1.0), (0.95, 1.0)):
    bound = table.GetMinimumExtinction(low, high)
    least = min(-math.log(1.0 - lookup(t)) for t in np.linspace(low, high, 1001))
    print("range [%.2f, %.2f]: least extinction %.6f, the least lookup %.6f" % (low, high, bound, least))
    if bound > least + 1e-6 or bound < least - 2.0 / W:
        failures.append("range [%g, %g]: bound %.6f, the least lookup %.6f" % (low, high, bound, least))

# One lookup's extinction (the estimate the voxel trace reads): the texels'
# extinctions filtered as VTK filters the table, so within the bounds of any
# range around t and close to -log(1 - a) of VTK's own lookup there.
for t in (0.0, 0.13, 0.5, 0.77, 1.0):
    e = table.GetExtinction(t)
    exact = -math.log(1.0 - lookup(t))
    lowest = table.GetMinimumExtinction(max(t - 0.01, 0.0), min(t + 0.01, 1.0))
    print("lookup at %.2f: extinction %.6f, VTK's lookup %.6f" % (t, e, exact))
    if abs(e - exact) > 1e-3 or e < lowest - 1e-6:
        failures.append("lookup at %g: extinction %.6f, VTK's lookup %.6f, the bound %.6f" % (
            t, e, exact, lowest))

# Every brick visible and faint (no ray ends early): full lengths.
census, _, _ = render(volume(full), (1.0, 0.0, 0.0), False, top=0.01)
for axis in range(3):
    direction = [1.0 if a == axis else 0.0 for a in range(3)]
    i = direction_index(census, direction)
    length = census.GetRayEntryExit(i) / census.GetRayCovered(i)
    print("full volume, axis %d: mean entry-exit %.2f cells (expected %d), cavity %.1f" % (
        axis, length, N - 1, census.GetRayCavity(i)))
    if abs(length - (N - 1)) > 1e-3 or census.GetRayCavity(i) != 0.0:
        failures.append("full volume axis %d: mean entry-exit %.2f cells, cavity %g" % (
            axis, length, census.GetRayCavity(i)))

# Every brick visible and opaque: rays end at an optical depth of ln 255,
# after ln 255 * unit distance / (-ln(1 - a) * spacing along the ray) cells;
# also with a spacing of 0.5 along the rays and a unit distance of 2 (4x as
# many cells; the sample distance is 0.5 in world units, so one sample per
# cell there against two).
def unit_distance(d):
    return lambda mapper, prop: prop.SetScalarOpacityUnitDistance(d)


for top, spacing, unit in ((0.3, (1.0, 1.0, 1.0), 1.0), (0.6, (1.0, 1.0, 1.0), 1.0),
                           (0.6, (0.5, 1.0, 2.0), 2.0)):
    census, taken, _ = render(volume(full, spacing), (1.0, 0.0, 0.0), False, top=top,
                              setup=unit_distance(unit))
    expected = math.log(255.0) * unit / (-math.log(1.0 - top) * spacing[0])
    per_cell = spacing[0] / 0.5
    i = direction_index(census, (1.0, 0.0, 0.0))
    length = census.GetRayEntryExit(i) / census.GetRayCovered(i)
    # Over the pixels whose ray took a sample.
    per_ray = taken / float(last_rays)
    print("opaque full volume (%.1f, spacing %s, unit distance %g): mean entry-exit %.2f cells (expected "
          "%.2f); counted %.1f samples per ray, the census %.1f" % (
              top, spacing, unit, length, expected, per_ray, per_cell * length))
    if abs(length - expected) > 0.02 * expected:
        failures.append("opaque %.1f spacing %s: mean entry-exit %.2f cells, expected %.2f" % (
            top, spacing, length, expected))
    # VTK takes whole samples (the one that crosses the threshold too), the
    # census measures a length: within one sample and 3 %.
    if abs(per_ray - per_cell * length) > 1.0 + 0.03 * per_ray:
        failures.append("opaque %.1f spacing %s: %.1f samples per ray counted, the census says %.1f" % (
            top, spacing, per_ray, per_cell * length))
    # Most rays end inside the volume (not those that cut a corner of it).
    if not last_termination[0] or last_termination[1] < 0.75:
        failures.append("opaque %.1f: termination %s, traced for too few rays" % (top, last_termination))

# A new unit distance moves where rays end without a new cull: the census
# alone is taken again (twice the unit distance, twice the length).
culls = []


def double_unit_distance(window, mapper, prop):
    culls.append(mapper.GetCullCount())
    prop.SetScalarOpacityUnitDistance(2.0)
    window.Render()
    culls.append(mapper.GetCullCount())


census, _, _ = render(volume(full), (1.0, 0.0, 0.0), False, top=0.6, then=double_unit_distance)
i = direction_index(census, (1.0, 0.0, 0.0))
length = census.GetRayEntryExit(i) / census.GetRayCovered(i)
expected = 2.0 * math.log(255.0) / -math.log(0.4)
print("unit distance 1 then 2: mean entry-exit %.2f cells (expected %.2f), culls %s" % (length, expected, culls))
if abs(length - expected) > 0.02 * expected or culls[0] != culls[1]:
    failures.append("unit distance 2 after 1: entry-exit %.2f (expected %.2f), culls %s" % (
        length, expected, culls))

# Where VTK ends no ray early (maximum intensity), or the opacity may lie
# below the table's bound (gradient opacity), nothing is traced.
gradient = vtkPiecewiseFunction()
gradient.AddPoint(0, 0.2)
gradient.AddPoint(255, 1.0)
for name, setup in (("maximum intensity", lambda m, p: m.SetBlendModeToMaximumIntensity()),
                    ("gradient opacity", lambda m, p: p.SetGradientOpacity(gradient))):
    census, _, _ = render(volume(full), (1.0, 0.0, 0.0), False, top=0.6, setup=setup)
    i = direction_index(census, (1.0, 0.0, 0.0))
    length = census.GetRayEntryExit(i) / census.GetRayCovered(i)
    print("%s: termination traced %s, mean entry-exit %.2f cells" % (name, last_termination[0], length))
    if last_termination[0] or abs(length - (N - 1)) > 1e-3:
        failures.append("%s: termination traced %s, entry-exit %.2f" % (name, last_termination[0], length))

# Rods thinner than a brick: the margin of the entry/exit pass.
for direction in ((1.0, 0.0, 0.0), (0.0, 0.0, 1.0)):
    _, taken, in_visible, prediction = render(volume(rods_x), direction, False, top=0.05,
                                              predicted=True)
    print("rods along x, viewed down %s: %d samples counted (%d in visible bricks), %.0f predicted" % (
        direction, taken, in_visible, prediction if prediction is not None else -1))
    if prediction is None or abs(prediction - taken) > 0.1 * taken:
        failures.append("rods down %s: predicted %s samples, counted %d" % (direction, prediction, taken))

# An opaque ball with a soft edge: the bricks at its surface span air and
# the ball's value, so their lower bound of extinction is 0 and a bound ends
# a ray only in the first brick inside, up to a brick behind the surface;
# through the voxels the census ends it where VTK does. The census's
# prediction against the samples counted, at 4^3, 8^3 and 16^3, leap off.
def ball(a):
    z, y, x = np.mgrid[0:N, 0:N, 0:N]
    r = np.sqrt((x - 31.5) ** 2 + (y - 31.5) ** 2 + (z - 31.5) ** 2)
    a[:] = np.clip((24.0 - r) * 50.0, 0, 200).astype(np.uint8)  # 200 inside r = 20, 0 beyond 24


for brick in (4, 8, 16):
    _, taken, in_visible, prediction = render(volume(ball), (1.0, 0.0, 0.0), False, top=0.9, brick=brick,
                                              predicted=True)
    print("opaque ball, %d^3: %d samples counted, %.0f predicted; voxels traced %s" % (
        brick, taken, prediction if prediction is not None else -1, last_voxels))
    if prediction is None or abs(prediction - taken) > 0.12 * taken or not last_voxels:
        failures.append("opaque ball %d^3: predicted %s samples, counted %d (voxels traced %s)" % (
            brick, prediction, taken, last_voxels))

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

"""Interior leaping over culled bricks between visible ones, on a volume of
scattered blobs (many gaps along every ray; the engine phantom for minimum
intensity, whose culled bricks are the thick metal), equal to VTK's ray caster with
the leap active in every case but two: composite (shaded, unshaded, nearest
interpolation, jittering), every skippable blend mode (isosurfaces leap from
a taken sample, with one or two contour values; with three the mapper does
not leap, and the image is still VTK's), brick sizes 4 to 16 and one outside
the pyramid, cameras outside, grazing, parallel and inside the volume,
clipping planes, cropping, ImageSampleDistance and a short sample distance,
cell data and two independent components, and volumes split into texture
blocks (SetPartitions: VTK draws one block at a time, the leap maps each
block's texture coordinates to the brick lattice; uneven splits, an extent
that does not start at 0, isosurfaces, MIP, a camera inside). Then: sample
counting shows what the leap saves (no non-empty sample lost, B >= 0.9 on the
blobs, in one texture and in blocks); the multiplied-start control,
which rounds the leap's position differently, changes the image (so the
leaps happen and the accumulated additions matter); switching leaping off
gives the same image; and a scene without gaps does not compile the leap in."""
import numpy as np
import vtk  # noqa: F401
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPlane
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import bvscenes
import bvtest

blobs = bvscenes.phantom("blobs", dims=(112, 112, 96), blobs=50)
engine = bvscenes.phantom()  # thick metal: culled under minimum intensity
GREY = (40, 44, 52)


def scene(opacity="band", data=None, **kwargs):
    return lambda: bvscenes.EqualityScene(data if data is not None else blobs, opacity=opacity,
                                          size=(192, 192), **kwargs)


def leap(extra=None):
    def setup(mapper, scene):
        if hasattr(mapper, "SetInteriorLeapingThreshold"):
            mapper.SetInteriorLeapingThreshold(-1.0)
        if extra:
            extra(mapper, scene)
    return setup


def clipping(mapper, scene):
    for origin, normal in (((56, 56, 40), (1, 0.3, 0)), ((0, 0, 70), (0.2, 0, -1))):
        plane = vtkPlane()
        plane.SetOrigin(*origin)
        plane.SetNormal(*normal)
        mapper.AddClippingPlane(plane)


def cropping(mapper, scene):
    mapper.SetCropping(1)
    mapper.SetCroppingRegionPlanes(15, 90, 20, 100, 10, 80)
    mapper.SetCroppingRegionFlagsToCross()


def image_sample_distance(mapper, scene):
    mapper.SetImageSampleDistance(2.0)


def sample_distance(mapper, scene):
    mapper.SetSampleDistance(0.3)


def cell_data():
    out = vtkImageData()
    out.SetDimensions(113, 113, 97)
    out.GetCellData().SetScalars(blobs.GetPointData().GetScalars())
    return out


def shifted_extent():
    """The blobs with an extent that starts at (11, 5, 3), odd dimensions
    (113 x 112 x 95: VTK's blocks split them unevenly)."""
    values = vtk_to_numpy(blobs.GetPointData().GetScalars()).reshape(96, 112, 112)
    values = values[:95]
    values = np.concatenate([values, values[:, :, -1:]], 2)
    out = vtkImageData()
    out.SetExtent(11, 11 + 112, 5, 5 + 111, 3, 3 + 94)
    out.GetPointData().SetScalars(numpy_to_vtk(values.ravel().copy(), deep=1))
    return out


def partitions(x, y, z, extra=None):
    def setup(mapper, scene):
        mapper.SetPartitions(x, y, z)
        if extra:
            extra(mapper, scene)
    return setup


def two_components():
    values = vtk_to_numpy(blobs.GetPointData().GetScalars())
    second = np.roll(values.reshape(96, 112, 112), 30, axis=2).ravel()
    out = vtkImageData()
    out.CopyStructure(blobs)
    out.GetPointData().SetScalars(numpy_to_vtk(np.stack([values, second], 1).copy(), deep=1))
    return out


def independent(mapper, scene):
    scene.property.IndependentComponentsOn()
    for c in (0, 1):
        scene.property.SetColor(c, bvscenes.color_function())
        scene.property.SetScalarOpacity(c, bvscenes.opacity_function(bvscenes.OPACITIES["band"]))


cases = [
    ("Leap-composite-band", scene(), {}),
    ("Leap-composite-interior", scene("interior", shade=False), {}),
    ("Leap-composite-ramp-nearest", scene("ramp", interpolation="nearest"), {}),
    ("Leap-jitter", scene("band", jitter=True), {}),
    ("Leap-brick-4", scene(), {"brick": 4}),
    ("Leap-brick-16", scene("interior"), {"brick": 16}),
    ("Leap-brick-5", scene(), {"brick": 5}),
    ("Leap-brick-auto", scene(), {"brick": 0}),
    ("Leap-grazing", scene(camera="grazing"), {}),
    ("Leap-parallel", scene(camera="parallel"), {}),
    ("Leap-inside", scene(camera="inside"), {}),
    ("Leap-clipping", scene(), {"extra": clipping}),
    ("Leap-cropping", scene(), {"extra": cropping}),
    ("Leap-image-sample-distance", scene(), {"extra": image_sample_distance}),
    ("Leap-sample-distance", scene(), {"extra": sample_distance}),
    ("Leap-mip", scene("ramp"), {"extra": bvscenes.blend("MaximumIntensity")}),
    ("Leap-minip", scene([(0, 0.0), (3, 0.05), (60, 0.05), (61, 0.0), (255, 0.0)], data=engine),
     {"extra": bvscenes.blend("MinimumIntensity")}),
    ("Leap-additive", scene("band", background=GREY), {"extra": bvscenes.blend("Additive")}),
    ("Leap-average", scene("band"),
     {"extra": bvscenes.blend("AverageIntensity", lambda m, s: m.SetAverageIPScalarRange(90, 255))}),
    ("Leap-iso-one", scene("ramp"), {"extra": bvscenes.blend("IsoSurface", bvscenes.contours(120))}),
    ("Leap-iso-two", scene("ramp"), {"extra": bvscenes.blend("IsoSurface", bvscenes.contours(70, 200))}),
    # Three contour values: VTK's contour index could lag by two samples, one
    # more than a leap keeps, so the mapper does not leap (entry/exit only).
    ("Leap-iso-three", scene("ramp"),
     {"extra": bvscenes.blend("IsoSurface", bvscenes.contours(70, 120, 200)), "leaps": False}),
    # Steps longer than a cell: the rays whose step spans more than one cell
    # along some axis do not leap (the shader's per-ray test); the others do.
    ("Leap-iso-long-steps", scene("ramp", sample_distance=1.7),
     {"extra": bvscenes.blend("IsoSurface", bvscenes.contours(40, 120))}),
    ("Leap-cell-data", scene(data=cell_data()), {}),
    # Volumes split into texture blocks leap from their first frame on (the
    # superclass splits the texture during that frame's render).
    ("Leap-partitioned", scene(), {"extra": partitions(2, 1, 1)}),
    ("Leap-partitioned-222-inside", scene(camera="inside"), {"extra": partitions(2, 2, 2)}),
    ("Leap-partitioned-321-shifted", scene(data=shifted_extent()), {"extra": partitions(3, 2, 1)}),
    ("Leap-partitioned-iso", scene("ramp"),
     {"extra": partitions(1, 3, 2, bvscenes.blend("IsoSurface", bvscenes.contours(70, 200)))}),
    ("Leap-partitioned-mip", scene("ramp"),
     {"extra": partitions(2, 1, 2, bvscenes.blend("MaximumIntensity"))}),
    ("Leap-two-components", scene(data=two_components()), {"extra": independent}),
]
failures = []
for name, make_scene, kwargs in cases:
    result, mapper = bvscenes.equal(make_scene(), name, setup=leap(kwargs.get("extra")),
                                    brick=kwargs.get("brick", 8))
    if mapper.GetInteriorLeapingActive() != kwargs.get("leaps", True):
        failures.append(name + (" (did not leap)" if kwargs.get("leaps", True) else " (leaped)"))
    elif not result["passed"]:
        failures.append(name)
bvtest.check(not failures, "interior leaping: %s" % ", ".join(failures))
print("%d leaping cases equal to vtkOpenGLGPUVolumeRayCastMapper" % len(cases))

# What a leap saves, counted: the same non-empty samples, far fewer taken.
def count(leaping, parts=(1, 1, 1)):
    s = bvscenes.EqualityScene(blobs, opacity="band", size=(160, 160))
    m = s.configure(bvscenes.brick_mapper(8))
    m.SetPartitions(*parts)
    m.SetInteriorLeaping(leaping)
    m.SetInteriorLeapingThreshold(-1.0)
    m.SampleCountingOn()
    s.render(m, "Leap-count-%d-%s" % (leaping, "".join(map(str, parts))))
    bvtest.check(m.GetInteriorLeapingActive() == leaping, "leaping state %s %s" % (leaping, parts))
    return (m.GetLastSampleCount(), m.GetLastNonEmptySampleCount(),
            m.GetLastInVisibleBrickSampleCount())


counted = {}
for leaping in (False, True):
    s = bvscenes.EqualityScene(blobs, opacity="band", size=(160, 160))
    m = s.configure(bvscenes.brick_mapper(8))
    m.SetInteriorLeaping(leaping)
    m.SetInteriorLeapingThreshold(-1.0)
    m.SampleCountingOn()
    s.render(m, "Leap-count-%d" % leaping)
    counted[leaping] = (m.GetLastSampleCount(), m.GetLastNonEmptySampleCount(),
                        m.GetLastInVisibleBrickSampleCount())
    bvtest.check(m.GetInteriorLeapingActive() == leaping, "leaping state %s" % leaping)
(taken0, nonempty0, visible0), (taken1, nonempty1, visible1) = counted[False], counted[True]
print("entry/exit only: taken %d, B %.3f, E %.3f; with leaping: taken %d, B %.3f, E %.3f" % (
    taken0, visible0 / taken0, nonempty0 / taken0, taken1, visible1 / taken1, nonempty1 / taken1))
bvtest.check(nonempty0 == nonempty1 > 0 and visible0 == visible1, "a leap lost a sample: %s" % counted)
bvtest.check(taken1 < 0.75 * taken0, "leaping saved too little: %d -> %d" % (taken0, taken1))
bvtest.check(visible1 / taken1 >= 0.9, "B = %.3f < 0.9 with leaping" % (visible1 / taken1))

# In texture blocks: counted in every block, B >= 0.9 as in one texture, the
# leap losing no non-empty sample (VTK samples blocks a little differently
# from one texture, so the counts are compared within the partitioned runs).
for parts in ((2, 1, 1), (2, 2, 2)):
    (t0, n0, v0), (t1, n1, v1) = count(False, parts), count(True, parts)
    print("partitions %s: entry/exit only taken %d, B %.3f; with leaping taken %d, B %.3f" % (
        parts, t0, v0 / t0, t1, v1 / t1))
    bvtest.check(n0 == n1 > 0 and v0 == v1, "a leap lost a sample in blocks %s" % (parts,))
    bvtest.check(abs(t0 - taken0) < 0.01 * taken0, "blocks %s counted %d samples, one texture %d" % (
        parts, t0, taken0))
    bvtest.check(v1 / t1 >= 0.9, "B = %.3f < 0.9 with leaping in blocks %s" % (v1 / t1, parts))

# The control: leaping with a multiplied position must change the image.
s = bvscenes.EqualityScene(blobs, opacity="band", size=(160, 160))
m = s.configure(bvscenes.brick_mapper(8))
m.SetInteriorLeapingThreshold(-1.0)
m.SetRayCastControl(m.RAY_CAST_MULTIPLIED_START)
control = s.compare(m, "Leap-control-multiplied")
print("multiplied leaps: %s" % bvtest.summary(control))
bvtest.check(control["identical_fraction"] < 0.995, "the multiplied control did not change the image")

# Leaping off (a shader rebuild) and on again: images equal, the state follows.
s = bvscenes.EqualityScene(blobs, opacity="band", size=(160, 160))
m = s.configure(bvscenes.brick_mapper(8))
m.SetInteriorLeapingThreshold(-1.0)
on = s.render(m, "Leap-toggle-on")
m.InteriorLeapingOff()
off = s.render(m, "Leap-toggle-off")
bvtest.check(not m.GetInteriorLeapingActive(), "leaping still active when off")
toggled = bvtest.compare(on, off, bvtest.temp_path("Leap-toggle.diff.png"))
bvtest.check(toggled["identical_fraction"] == 1.0, "leaping on/off changed the image")

# Nothing to leap over: every brick visible.
s = bvscenes.EqualityScene(blobs, opacity="opaque", size=(96, 96))
m = s.configure(bvscenes.brick_mapper(8))
m.SetInteriorLeapingThreshold(-1.0)
s.render(m, "Leap-none")
bvtest.check(not m.GetInteriorLeapingActive() and m.GetVisibilityCensus().GetNumberOfEnclosedGaps() == 0,
             "leaping active with nothing to leap over")
print("counting, control, toggle and the nothing-to-leap case as expected")

"""The six causes of difference issue 11 names, each reduced to a minimal
scene and tested on its own (ctest runs each case as its own entry,
Python-TestExactExtremeCauses-<case>).

A case passes when every frame (each step rendered twice) of
vtkBrickVertexVolumeMapper, constructed directly and through the factory
override, equals vtkOpenGLGPUVolumeRayCastMapper's by the project's rule,
whether the mapper skipped or fell back; a frame without skipping must give
its fallback reason (printed, so that the reason's text is on record), and
nothing may be printed or left in GL that VTK's run did not. An exact skip
and an honest fallback both pass; a different image fails either way.

    TestExactExtremeCauses.py --case NAME    one case
    TestExactExtremeCauses.py --list         the cases
"""
import sys

import numpy as np
import vtk  # noqa: F401

import bvdifferential
import bvtest
from bvfuzz import runtime

CASES = {}
case = bvdifferential.registry(CASES, (96, 96))


def volume(ctx, image, opacity, colors=((0, 1, 1, 1),), blend=None, linear=True, shade=False,
           background=(0, 0, 0), brick=None):
    """One volume, one renderer, camera from an oblique direction."""
    prop = bvdifferential.volume_property(opacity, colors, shade=shade, linear=linear)
    ctx.mapper.SetInputData(image)
    ctx.mapper.SetAutoAdjustSampleDistances(0)
    ctx.mapper.SetSampleDistance(0.5 * min(abs(s) for s in image.GetSpacing()))
    if blend:
        getattr(ctx.mapper, "SetBlendModeTo" + blend)()
    if brick is not None:
        ctx.skip_setting("SetBrickSize", brick)
    v = vtk.vtkVolume()
    v.SetMapper(ctx.mapper)
    v.SetProperty(prop)
    r = ctx.renderer(background=background)
    r.AddVolume(v)
    runtime.place_camera(r, v.GetBounds(), (1.0, -0.8, 0.6), 2.0)
    return v, prop, r


def blocks(n, values, dtype):
    """An n^3 volume of `values[0]` with a cube of values[1] and a smaller
    cube of values[2] (exact integers for integer dtypes)."""
    v = np.full((n, n, n), values[0], dtype=dtype)
    v[n // 4:n // 2, n // 4:n // 2, n // 4:n // 2] = values[1]
    v[n // 2 + 2:n - 2, n // 2:n - 3, n // 3:n // 2 + 3] = values[2]
    return v


# ---- 0: one volume in two renderers, one of them peeling volumes ---------
# (the set-up of VTK's TestGPURayCastCellData and TestGPURayCastJittering,
# here on generated data so that it runs without the shared data sets)

@case("0", (192, 96))
def Peeled_viewport_one_volume_two_renderers(ctx):
    v = blocks(32, (0, 90, 200), np.uint8)
    image = runtime.make_image([v], cells=True)
    ctx.window.SetAlphaBitPlanes(1)
    vol, prop, r = volume(ctx, image, [(0, 0.0), (60, 0.0), (90, 0.4), (255, 0.9)],
                          [(0, 0.6, 0.4, 0.1), (255, 1.0, 0.9, 0.7)], shade=True, background=(0.2, 0.2, 0.5),
                          brick=4)
    r.SetViewport(0, 0, 0.5, 1)
    r2 = bvdifferential.peeled_renderer(ctx, (0.5, 0, 1, 1), (0.2, 0.2, 0.5), r, vol)
    b = image.GetBounds()
    r2.AddActor(bvdifferential.sphere_actor(((b[0] + b[1]) * 0.6, (b[2] + b[3]) * 0.45, (b[4] + b[5]) * 0.4),
                                            0.3 * (b[1] - b[0]), (1, 0.9, 1), 0.4))
    yield


# ---- 1: 32-bit integers far from zero, float64 beyond float32 ------------

@case("1")
def Cause1_uint32_narrow_far(ctx):
    lo = 2881627533
    image = runtime.make_image([blocks(24, (lo, lo + 5, lo + 10), np.uint32)])
    volume(ctx, image, [(lo, 0.0), (lo + 4, 0.0), (lo + 5, 0.4), (lo + 10, 0.9)],
           [(lo, 0.2, 0.4, 1.0), (lo + 10, 1.0, 0.6, 0.2)], brick=4)
    yield


@case("1")
def Cause1_int32_far(ctx):
    lo = 1484316057
    image = runtime.make_image([blocks(24, (lo + 10, lo + 5, lo), np.int32)])
    volume(ctx, image, [(lo, 0.6), (lo + 1, 0.0), (lo + 10, 0.0)],
           [(lo, 1.0, 0.3, 0.2), (lo + 10, 0.9, 0.9, 0.2)], background=(1, 1, 1), brick=4)
    yield


@case("1")
def Cause1_float64_beyond_float32(ctx):
    # Exactly, no value in the data has a non-zero opacity; VTK's float32
    # texture range is not finite, and it draws the whole volume.
    image = runtime.make_image([blocks(24, (1e100, 0.0, 1e99), np.float64)])
    volume(ctx, image, [(-1e100, 0.5), (-1e99, 0.0), (1e100, 0.0)],
           [(-1e100, 0.2, 0.4, 1.0), (1e100, 1.0, 0.6, 0.2)], background=(1, 1, 1), brick=4)
    yield


# ---- 2: +-Inf in float data ---------------------------------------------

def infinite_voxel(ctx, value, opacity, linear):
    """A float32 volume of 0.5 (transparent) with a block at the maximum
    (1.0), a small block at the minimum (0.0) and one infinite voxel in a
    brick of 0.5s: VTK's lookup of an infinite sample, or of the NaN that
    filtering next to it makes (Inf - Inf, 0 * Inf), reads an end of the
    table, which the brick's finite range never reaches."""
    v = np.full((24, 24, 24), 0.5, np.float32)
    v[3:9, 3:9, 3:9] = 1.0
    v[18:21, 2:5, 2:5] = 0.0
    v[14, 13, 14] = value
    image = runtime.make_image([v])
    volume(ctx, image, opacity, [(0.0, 0.1, 0.1, 0.1), (1.0, 0.1, 0.1, 0.1)], background=(1, 1, 1),
           linear=linear, brick=4)
    yield


@case("2")
def Cause2_minus_inf_in_empty_brick_linear(ctx):
    # The opacity's last point is non-zero (the block at 1.0 shows too).
    yield from infinite_voxel(ctx, -np.inf, [(0.0, 0.0), (0.9, 0.0), (1.0, 0.9)], True)


@case("2")
def Cause2_inf_in_empty_brick_nearest(ctx):
    # The opacity's first point is non-zero (the block at 0.0 shows too).
    yield from infinite_voxel(ctx, np.inf, [(0.0, 0.9), (0.1, 0.0), (1.0, 0.0)], False)


@case("2")
def Cause2_offset_float_with_inf(ctx):
    v = np.full((24, 24, 24), 1e6, np.float32)
    v[4:12, 4:12, 4:12] = 1e6 + 0.5
    v[15, 15, 15], v[20, 5, 9], v[6, 19, 18] = np.inf, -np.inf, np.inf
    image = runtime.make_image([v])
    volume(ctx, image, [(1e6, 0.0), (1e6 + 0.25, 0.0), (1e6 + 0.5, 0.8)], [(1e6, 1, 0.8, 0.5)], brick=4)
    yield


# ---- 3: isosurface + cropping ---------------------------------------------

@case("3")
def Cause3_iso_cropping_contour_at_min_cell_data(ctx):
    v = blocks(24, (10, 60, 200), np.uint8)
    image = runtime.make_image([v], cells=True)
    _, prop, _ = volume(ctx, image, [(0, 1.0), (255, 1.0)], [(0, 0.8, 0.7, 0.5)], blend="IsoSurface",
                        shade=True, brick=4)
    prop.GetIsoSurfaceValues().SetValue(0, 10.0)  # the data's minimum
    b = image.GetBounds()
    ctx.mapper.SetCropping(1)
    ctx.mapper.SetCroppingRegionPlanes(b[0] + 5, b[1] - 6, b[2] + 4, b[3] - 3, b[4] + 7, b[5] - 5)
    ctx.mapper.SetCroppingRegionFlagsToSubVolume()
    yield


@case("3")
def Cause3_iso_cropping_transform_after_composite(ctx):
    # A uniform slab above the contour value: its inner bricks hold no
    # crossing, yet VTK draws the crop planes where they cut the slab.
    v = np.zeros((24, 24, 24), np.uint8)
    v[3:21, 3:21, 3:21] = 200
    image = runtime.make_image([v])
    vol, prop, r = volume(ctx, image, [(0, 0.0), (100, 0.0), (120, 0.5), (255, 0.9)],
                          [(0, 0.3, 0.6, 1.0), (255, 1.0, 0.9, 0.6)], shade=True, brick=4)
    yield
    ctx.mapper.SetBlendModeToIsoSurface()
    prop.GetIsoSurfaceValues().SetValue(0, 120.0)
    b = image.GetBounds()
    ctx.mapper.SetCropping(1)
    ctx.mapper.SetCroppingRegionPlanes(b[0] + 3, b[1] - 9, b[2], b[3] - 8, b[4] + 6, b[5])
    ctx.mapper.SetCroppingRegionFlagsToSubVolume()
    runtime.transform(vol, "matrix", rotate=(20, -35, 10), scale=(1.5, 0.75, 1.0), size=40.0)
    runtime.place_camera(r, vol.GetBounds(), (1.0, -0.8, 0.6), 2.0)
    yield


# ---- 4: MIP + gradient opacity + linear interpolation, brick size 2 -------

@case("4")
def Cause4_mip_gradient_linear_brick2(ctx):
    # VTK's MIP takes the gradient where the ray ends: a background of
    # transparent noise gives it a gradient there, in bricks that are culled.
    rng = np.random.default_rng(4)
    v = rng.integers(0, 26, (20, 20, 20)).astype(np.uint8)
    v[5:15, 4:12, 6:16] = rng.integers(40, 255, (10, 8, 10))
    image = runtime.make_image([v])
    _, prop, _ = volume(ctx, image, [(0, 0.0), (30, 0.0), (255, 1.0)], [(0, 0.2, 0.2, 0.2), (255, 1, 0.8, 0.5)],
                        blend="MaximumIntensity", background=(0.3, 0.3, 0.5), brick=2)
    prop.SetGradientOpacity(runtime.piecewise([(0, 0.3), (40, 0.6), (120, 1.0)]))
    yield


# ---- 5: independent 2/4 components with gradient opacity ------------------

def independent_gradient(ctx, count):
    """Gradient opacity on the first component only: VTK 9.2 declares a
    gradient-opacity sampler for each and binds none for the others."""
    comps = []
    for k in range(count):
        v = np.zeros((20, 20, 20), np.uint8)
        v[2 + 3 * k:10 + 3 * k, 4:14, 5 + k:15] = 100 + 40 * k
        comps.append(v)
    image = runtime.make_image(comps)
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOn()
    prop.SetInterpolationTypeToLinear()
    for k in range(count):
        prop.SetScalarOpacity(k, runtime.piecewise([(0, 0.0), (50, 0.0), (255, 0.8)]))
        prop.SetColor(k, runtime.colors([(0, 0, 0, 0), (255, 1.0 - 0.2 * k, 0.3 * k, 0.5)]))
        if k == 0:
            prop.SetGradientOpacity(k, runtime.piecewise([(0, 0.1), (60, 1.0)]))
    ctx.mapper.SetInputData(image)
    ctx.skip_setting("SetBrickSize", 4)
    v = vtk.vtkVolume()
    v.SetMapper(ctx.mapper)
    v.SetProperty(prop)
    r = ctx.renderer()
    r.AddVolume(v)
    runtime.place_camera(r, v.GetBounds(), (1.0, -0.8, 0.6), 2.0)
    yield


@case("5")
def Cause5_independent_2_components_gradient(ctx):
    yield from independent_gradient(ctx, 2)


@case("5")
def Cause5_independent_4_components_gradient(ctx):
    yield from independent_gradient(ctx, 4)


# ---- 6: origin beyond ~2^24 spacings ----------------------------------------

def far_origin(ctx, origin, spacing, shade):
    v = blocks(48, (0, 90, 220), np.uint8)
    image = runtime.make_image([v], spacing=(spacing,) * 3, origin=(origin,) * 3)
    volume(ctx, image, [(0, 0.0), (80, 0.0), (90, 0.3), (255, 0.9)], [(0, 0.2, 0.5, 1), (255, 1, 0.8, 0.3)],
           shade=shade, brick=4)
    yield


@case("6")
def Cause6_origin_5e7_unit_spacing(ctx):
    yield from far_origin(ctx, 5e7, 1.0, True)


@case("6")
def Cause6_origin_1e4_spacing_2e_4(ctx):
    # Unshaded: VTK 9.2 shows nothing of a shaded volume this small.
    yield from far_origin(ctx, 1e4, 2e-4, False)


# ---- found by ./run fuzz after the six were fixed ---------------------------

@case("fuzz", (96, 64))
def Fuzz_flat_volume_locked_spacing(ctx):
    # Seed 11, case 200, shrunk: point data one point thick (VTK's box has no
    # depth), MIP, jitter, the sample distance locked to the spacing (which
    # makes it 1/100 of half a voxel for a flat extent).
    image = runtime.make_image([runtime.component((27, 91, 1), "shell", 306, 192, 218, "int16")],
                               spacing=(2.491, 0.755, 0.2))
    vol, _, r = volume(ctx, image, [(192, 0.0), (195.9, 0.0), (195.900026, 0.999), (218, 0.999)],
                       [(191.168, 0.102, 0.15, 0.089)], blend="MaximumIntensity", background=(1, 1, 1))
    ctx.mapper.SetLockSampleDistanceToInputSpacing(1)
    ctx.mapper.SetImageSampleDistance(0.5)
    ctx.mapper.SetUseJittering(1)
    runtime.place_camera(r, vol.GetBounds(), (5, 1, 5), 1.2, roll=1.0)
    yield


@case("fuzz")
def Fuzz_independent_minip_cropping(ctx):
    # Seed 20, case 485, by hand: two independent components, minimum
    # intensity (VTK 9.2 keeps the per-component maximum, starting from the
    # top of the range), cropping. A ray without an uncropped sample gets the
    # colour at the top of the range, opaque here; with the bricks of the
    # transparent lower values culled, rays whose uncropped samples all lie
    # in them would get it too.
    first = blocks(24, (10, 60, 200), np.uint8)
    second = np.roll(first, 5, axis=2)
    image = runtime.make_image([first, second])
    _, prop, r = volume(ctx, image, [(0, 0.0), (100, 0.0), (255, 0.6)], [(0, 0.9, 0.6, 0.3)],
                        blend="MinimumIntensity", brick=4)
    prop.SetIndependentComponents(1)
    prop.SetScalarOpacity(1, runtime.piecewise([(0, 0.0), (150, 0.0), (255, 0.4)]))
    prop.SetColor(1, runtime.colors([(0, 0.3, 0.5, 1.0)]))
    b = image.GetBounds()
    ctx.mapper.SetCropping(1)
    ctx.mapper.SetCroppingRegionPlanes(b[0] + 4, b[1] - 5, b[2] + 3, b[3] - 6, b[4] + 5, b[5] - 4)
    ctx.mapper.SetCroppingRegionFlagsToInvertedCross()
    yield
    ctx.mapper.SetCroppingRegionFlagsToSubVolume()
    yield
    # Without cropping, an opaque sphere in front of part of the volume (rays
    # it ends before their first sample): skipping, and still VTK's image.
    ctx.mapper.SetCropping(0)
    sphere = vtk.vtkSphereSource()
    sphere.SetCenter(*[(b[2 * i] + b[2 * i + 1]) / 2.0 for i in range(3)])
    sphere.SetRadius(0.45 * (b[1] - b[0]))
    actor = vtk.vtkActor()
    actor.SetMapper(vtk.vtkPolyDataMapper())
    actor.GetMapper().SetInputConnection(sphere.GetOutputPort())
    r.AddActor(actor)
    yield



@case("fuzz", (128, 64))
def Fuzz_partitions_more_than_cells(ctx):
    # Seed 21, case 1217, by hand: a volume 3 points (2 cells) deep in x split
    # into 3 texture blocks there. VTK 9.2's SplitVolume makes block 0 one
    # point thick (x extent 0..0) and draws it as a flat box through a
    # singular matrix, sampling elsewhere (a filled quad in MIP); the bricks
    # there are transparent, so skipping drew the shell alone.
    image = runtime.make_image([runtime.component((16, 21, 3), "shell", 0, 0, 255, "uint8")],
                               origin=(-81.0, -12.0, 52.0))
    vol, prop, r = volume(ctx, image, [(0, 0.0), (147.1, 0.0), (255, 0.49)],
                          [(0, 0.1, 1.0, 0.0), (103, 0.27, 0.29, 0.29), (218, 0.27, 0.56, 0.48)],
                          blend="MaximumIntensity", linear=False, shade=True, background=(0.2, 0.3, 0.4),
                          brick=3)
    ctx.mapper.SetPartitions(3, 3, 2)
    runtime.place_camera(r, vol.GetBounds(), (8, 2, -5), 0.8, roll=26.0)
    yield
    # VTK 9.2 splits again only when it loads the data again: SetPartitions
    # alone keeps the flat block (and the fallback) ...
    ctx.mapper.SetPartitions(2, 3, 2)
    yield
    # ... until the data changes. Two blocks on 2 cells are each one cell
    # thick: skipping, and VTK's image.
    image.Modified()
    yield

def main(argv):
    if "--list" in argv:
        print("\n".join(CASES))
        return
    name = argv[argv.index("--case") + 1]
    bvtest.check(name in CASES, "no case %r (--list)" % name)
    _, size, function = CASES[name]
    runtime.image_compare_tool()
    failures, result = bvdifferential.run_scene(name, size, function, bvtest.arguments()[1] + "/extreme-causes")
    # A scene VTK's mapper draws nothing of would test nothing.
    bvtest.check(any(f["covered"] for f in result["modes"][0]["frames"]),
                 "%s: VTK's mapper draws nothing of this scene" % name)
    bvtest.check(not failures, "%s: %s" % (name, "\n  ".join(failures)))
    print("%s: every frame equals vtkOpenGLGPUVolumeRayCastMapper's" % name)


if __name__ == "__main__":
    main(sys.argv)

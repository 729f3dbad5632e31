"""VTK 9.2's own GPU volume regression scenes as differential tests.

The scenes of VTK's Rendering/Volume/Testing/Cxx/TestGPURayCast*.cxx,
Rendering/VolumeOpenGL2/Testing/Cxx and Rendering/Volume/Testing/Python
(tag v9.2.0), re-created here (written anew from what each test sets up: its
data, transfer functions, blend mode, mapper and camera settings, viewports,
geometry and edits; not copied), with the shared data sets standing in for
VTKData (ironProt -> neghip, headsq/quarter -> cthead subsampled,
HeadMRVolume -> mri_head subsampled, vase -> tooth/bonsai, tooth.nhdr ->
tooth) and generated data elsewhere (VTK's wavelet, sampled implicit
functions, built arrays). Windows are smaller than VTK's (cost: two shared
cores).

Every scene is rendered with vtkOpenGLGPUVolumeRayCastMapper, with
vtkBrickVertexVolumeMapper constructed directly, and with the mapper the
object-factory override makes of vtkGPUVolumeRayCastMapper, one after the
other in one window; every frame of each BrickVertex run is compared with
VTK's frame by the project's rule (bvtest.compare), and a run that prints a
VTK error or warning VTK's own run did not print, or leaves a GL error VTK's
did not, fails. Each scene prints the skipping state or fallback reason of
every BrickVertex mapper in it.

    TestVTKScenes.py --group NAME   the scenes of one group (a ctest entry)
    TestVTKScenes.py --list         the groups and their scenes

Scenes VTK's tests have that are left out: interactor-driven ones whose
content is the interaction (picking, box widget), vtkMultiVolume (another
mapper), user shaders (they replace the program this mapper edits),
shadows and volumetric scattering beyond one scene, the CPU benchmark, and
those whose data has no stand-in (Exodus 2D transfer function, the label
atlas).
"""
import os
import sys

import numpy as np
import vtk  # noqa: F401
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import bvdifferential  # noqa: E402
import bvtest  # noqa: E402
from bvfuzz import runtime  # noqa: E402

SCENES = {}
scene = bvdifferential.registry(SCENES)


# ---- data ---------------------------------------------------------------

_cache = {}
# The shared data sets the "data-*" groups read.
DATA_SETS = ("neghip.vti", "cthead.vti", "mri_head.vti", "tooth.vti")


def shared(name, shrink=(1, 1, 1)):
    """A shared data set (skips the test when absent), subsampled."""
    key = (name, shrink)
    if key not in _cache:
        reader = vtk.vtkXMLImageDataReader()
        reader.SetFileName(bvtest.shared_data(name))
        reader.Update()
        image = reader.GetOutput()
        if shrink != (1, 1, 1):
            s = vtk.vtkImageShrink3D()
            s.SetInputData(image)
            s.SetShrinkFactors(*shrink)
            s.AveragingOff()
            s.Update()
            image = s.GetOutput()
        out = vtk.vtkImageData()
        out.DeepCopy(image)
        out.SetOrigin(0, 0, 0)
        _cache[key] = out
    return _cache[key]


def iron_protein():
    """ironProt (68^3 uint8) stand-in: neghip (64^3 uint8)."""
    return shared("neghip.vti")


def head_quarter():
    """headsq/quarter (64x64x93 uint16, spacing 3.2, 3.2, 1.5) stand-in:
    cthead subsampled to 64x64x57 with that spacing."""
    image = vtk.vtkImageData()
    image.DeepCopy(shared("cthead.vti", (4, 4, 2)))
    image.SetSpacing(3.2, 3.2, 1.5)
    return image


def head_mr():
    """HeadMRVolume stand-in: mri_head subsampled to 64^3."""
    return shared("mri_head.vti", (4, 4, 4))


def vase():
    """vase_1comp stand-in: tooth subsampled (52x47x81 uint8)."""
    return shared("tooth.vti", (2, 2, 2))


def four_components(independent_like=False):
    """vase_4comp stand-in: four uint8 components built from neghip (the
    data, its complement, a shifted copy, and half of it)."""
    image = iron_protein()
    v = vtk_to_numpy(image.GetPointData().GetScalars()).astype(np.int32).reshape(64, 64, 64)
    comps = [v, 255 - v, np.roll(v, 9, axis=2), v // 2]
    out = vtk.vtkImageData()
    out.SetDimensions(64, 64, 64)
    array = numpy_to_vtk(np.stack([c.ravel() for c in comps], axis=1).astype(np.uint8), deep=1,
                         array_type=vtk.VTK_UNSIGNED_CHAR)
    array.SetName("vase4")
    out.GetPointData().SetScalars(array)
    return out


def wavelet(extent=10):
    source = vtk.vtkRTAnalyticSource()
    source.SetWholeExtent(-extent, extent, -extent, extent, -extent, extent)
    source.Update()
    return source.GetOutput()


def sampled_sphere(dims=64, radius=0.1, dtype="uint8"):
    """A sampled implicit sphere (distance field, 0..255), as VTK's additive
    and perspective/parallel tests build it."""
    sphere = vtk.vtkSphere()
    sphere.SetRadius(radius)
    sample = vtk.vtkSampleFunction()
    sample.SetImplicitFunction(sphere)
    sample.SetOutputScalarTypeToDouble()
    sample.SetSampleDimensions(dims, dims, dims)
    sample.SetModelBounds(-1, 1, -1, 1, -1, 1)
    sample.SetCapping(False)
    sample.SetComputeNormals(False)
    sample.Update()
    low, high = sample.GetOutput().GetPointData().GetScalars().GetRange()
    shift = vtk.vtkImageShiftScale()
    shift.SetInputConnection(sample.GetOutputPort())
    shift.SetShift(-low)
    shift.SetScale(255.0 / (high - low))
    shift.SetOutputScalarTypeToUnsignedChar()
    shift.Update()
    return shift.GetOutput()


def hollow_box(n=60, wall=6):
    """A cube of zeros with a 255-valued shell (VTK's blend-modes scene)."""
    v = np.zeros((n, n, n), np.uint8)
    v[:wall], v[-wall:], v[:, :wall], v[:, -wall:], v[:, :, :wall], v[:, :, -wall:] = 255, 255, 255, 255, 255, 255
    return runtime.make_image([v])


def blobs_components(n, count, seed=3):
    """`count` uint8 components, each a sphere at its own place."""
    comps = []
    z, y, x = np.meshgrid(*[np.arange(n)] * 3, indexing="ij")
    rng = np.random.default_rng(seed)
    for _ in range(count):
        c = rng.uniform(0.25 * n, 0.75 * n, 3)
        d = np.sqrt((z - c[0]) ** 2 + (y - c[1]) ** 2 + (x - c[2]) ** 2)
        comps.append(np.clip(255 - d * 255 / (0.3 * n), 0, 255).astype(np.uint8))
    return runtime.make_image(comps)


# ---- helpers ------------------------------------------------------------

def volume_of(ctx, image, prop, mapper=None, renderer=None):
    mapper = mapper or ctx.mapper
    mapper.SetInputData(image)
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    if renderer is not None:
        renderer.AddVolume(volume)
    return volume


prop_of = bvdifferential.volume_property
sphere_actor = bvdifferential.sphere_actor


def outline_actor(image):
    outline = vtk.vtkOutlineFilter()
    outline.SetInputData(image)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(outline.GetOutputPort())
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    return actor


def fixed_steps(mapper, distance):
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetSampleDistance(distance)


def wavelet_property(shade=False):
    return prop_of([(37.3, 0.0), (120, 0.0), (200, 0.3), (276.8, 0.6)],
                   [(37.3, 0.1, 0.1, 0.9), (157, 0.6, 0.8, 0.3), (276.8, 1.0, 0.2, 0.1)], shade=shade)


HEAD_OPACITY = [(0, 0.0), (500, 0.0), (900, 0.02), (1150, 0.85), (2500, 0.9)]
HEAD_COLORS = [(0, 0, 0, 0), (500, 1.0, 0.5, 0.3), (1000, 1.0, 0.5, 0.3), (1150, 1.0, 1.0, 0.9)]
IRON_OPACITY = [(0, 0.0), (40, 0.0), (80, 0.05), (160, 0.4), (255, 0.6)]
IRON_COLORS = [(0, 0, 0, 0), (64, 1.0, 0.0, 0.0), (128, 0.0, 0.0, 1.0), (192, 0.0, 1.0, 0.0), (255, 0, 0.2, 0)]
TOOTH_OPACITY = [(0, 0.0), (90, 0.0), (140, 0.25), (255, 0.9)]
TOOTH_COLORS = [(0, 0, 0, 0), (100, 0.9, 0.6, 0.4), (180, 1.0, 1.0, 0.9), (255, 1, 1, 1)]


def reset(renderer, azimuth=0.0, elevation=0.0, zoom=1.0):
    renderer.ResetCamera()
    camera = renderer.GetActiveCamera()
    camera.Azimuth(azimuth)
    camera.Elevation(elevation)
    camera.OrthogonalizeViewUp()
    camera.Zoom(zoom)
    renderer.ResetCameraClippingRange()


# ---- generated data -----------------------------------------------------

@scene("generated-1", (150, 150))
def Additive(ctx):
    # Composite with a thin shell, then additive with a step opacity.
    image = sampled_sphere()
    prop = prop_of([(0, 0), (80, 1), (80.1, 0), (255, 0)], [(0, 0, 0, 1), (40, 1, 0, 0), (255, 1, 1, 1)])
    fixed_steps(ctx.mapper, 0.02)
    r = ctx.renderer(background=(0.1, 0.4, 0.2))
    volume_of(ctx, image, prop, renderer=r)
    reset(r)
    yield
    ctx.mapper.SetBlendModeToAdditive()
    runtime.piecewise([(0, 0), (200, 0.5), (200.1, 1.0), (255, 1.0)], function=prop.GetScalarOpacity())
    yield


@scene("generated-1", (160, 160))
def BlendModes(ctx):
    # Four viewports, four mappers: maximum, minimum, additive, average.
    image = hollow_box()
    prop = prop_of([(0, 0), (255, 0.8)], [(0, 0.2, 0.3, 0.6), (255, 0.2, 0.6, 0.3)], linear=False)
    mappers = [ctx.mapper] + [ctx.new_mapper() for _ in range(3)]
    for i, (mode, viewport) in enumerate(zip(("MaximumIntensity", "MinimumIntensity", "Additive",
                                               "AverageIntensity"),
                                              ((0, 0, .5, .5), (.5, 0, 1, .5), (0, .5, .5, 1), (.5, .5, 1, 1)))):
        getattr(mappers[i], "SetBlendModeTo" + mode)()
        r = ctx.renderer(viewport, background=(0.3, 0.3, 0.3))
        volume_of(ctx, image, prop, mapper=mappers[i], renderer=r)
        r.GetActiveCamera().Yaw(20)
        r.ResetCamera()
    yield


@scene("generated-1")
def ChangedArray(ctx):
    # Field data array chosen by name, then the array's values replaced.
    source = vtk.vtkRTAnalyticSource()
    calc = vtk.vtkArrayCalculator()
    calc.SetInputConnection(source.GetOutputPort())
    calc.AddScalarArrayName("RTData")
    calc.SetResultArrayName("sin_RTData")
    calc.SetFunction("100*sin(RTData)")
    calc.Update()
    image = calc.GetOutput()
    ctx.mapper.SetScalarModeToUsePointFieldData()
    ctx.mapper.SelectScalarArray("sin_RTData")
    prop = prop_of([(-100, 0), (0, 0), (60, 0.3), (100, 0.8)], [(-100, 0, 0, 1), (0, 0, 1, 0), (100, 1, 0, 0)])
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    reset(r, 30, 20)
    yield
    values = vtk_to_numpy(image.GetPointData().GetArray("sin_RTData"))
    values[:] = -values
    image.GetPointData().GetArray("sin_RTData").Modified()
    yield
    ctx.mapper.SelectScalarArray("RTData")
    runtime.piecewise([(37, 0), (150, 0), (250, 0.5)], function=prop.GetScalarOpacity())
    yield


@scene("generated-1")
def Clipping(ctx):
    image = wavelet(20)
    r = ctx.renderer()
    volume_of(ctx, image, wavelet_property(), renderer=r)
    b = image.GetBounds()
    ctx.mapper.AddClippingPlane(runtime.plane((0.45 * (b[0] + b[1]), 0, 0), (0.8, 0, 0)))
    ctx.mapper.AddClippingPlane(runtime.plane((0.45 * (b[0] + b[1]), 0.35 * (b[2] + b[3]), 0), (0.2, -0.2, 0)))
    r.GetActiveCamera().Azimuth(-40)
    r.ResetCamera()
    yield


@scene("generated-1", (150, 150))
def CompositeToMIP(ctx):
    image = sampled_sphere(48)
    prop = prop_of([(0, 0), (60, 0), (120, 0.4), (255, 0.8)], [(0, 0, 0, 1), (128, 1, 0, 0), (255, 1, 1, 1)])
    fixed_steps(ctx.mapper, 0.03)
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    reset(r, 20, 10)
    yield
    ctx.mapper.SetBlendModeToMaximumIntensity()
    yield


@scene("generated-1", (150, 150))
def MIPToComposite(ctx):
    image = sampled_sphere(48)
    prop = prop_of([(0, 0), (60, 0), (120, 0.4), (255, 0.8)], [(0, 0, 0, 1), (128, 1, 0, 0), (255, 1, 1, 1)])
    ctx.mapper.SetBlendModeToMaximumIntensity()
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    reset(r, -20, 10)
    yield
    ctx.mapper.SetBlendModeToComposite()
    yield


@scene("generated-1")
def ComputeNormalFromOpacity(ctx):
    image = wavelet(16)
    prop = wavelet_property(shade=True)
    prop.SetUseClippedVoxelIntensity(0)
    ctx.mapper.SetComputeNormalFromOpacity(True)
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    reset(r, 30, 30)
    yield


@scene("generated-1", (200, 100))
def Cropping(ctx):
    # Eight copies of a sampled sphere, each with its own cropping flags and
    # user transform, in one renderer (VTK's sphere.slc stand-in).
    image = sampled_sphere(50, radius=0.5)
    image.SetSpacing(1, 1, 1)
    prop = prop_of([(0, 0), (70, 0), (110, 0.6), (255, 1)], [(0, 1, 1, 1), (100, 1, 0.5, 0), (255, 0, 0, 1)],
                   shade=True)
    r = ctx.renderer(background=(0.1, 0.2, 0.4))
    flags = [("SubVolume",), ("Cross",), ("InvertedCross",), (24600,), ("Fence",), ("InvertedFence",), (1,),
             (67117057,)]
    for k, flag in enumerate(flags):
        i, j = divmod(k, 4)
        mapper = ctx.mapper if k == 0 else ctx.new_mapper()
        fixed_steps(mapper, 0.5)
        mapper.CroppingOn()
        mapper.SetCroppingRegionPlanes(17, 33, 17, 33, 17, 33)
        if isinstance(flag[0], str):
            getattr(mapper, "SetCroppingRegionFlagsTo" + flag[0])()
        else:
            mapper.SetCroppingRegionFlags(flag[0])
        volume = volume_of(ctx, image, prop, mapper=mapper, renderer=r)
        t = vtk.vtkTransform()
        t.PostMultiply()
        t.Translate(-25, -25, -25)
        t.RotateX(j * 90 + 20)
        t.RotateY(20)
        t.Translate(j * 55 + 25, i * 55 + 25, 0)
        volume.SetUserTransform(t)
    reset(r, zoom=2.0)
    yield


@scene("generated-1", (160, 160))
def GPUVolumeRayCastMapper(ctx):
    # The basic scene: the wavelet, shaded, then the camera moved.
    r = ctx.renderer()
    volume_of(ctx, wavelet(20), wavelet_property(shade=True), renderer=r)
    reset(r, 20, 20)
    yield
    r.GetActiveCamera().Azimuth(60)
    yield


@scene("generated-1")
def Isosurface(ctx):
    # One contour, none, then three (VTK edits the contour list between frames).
    prop = wavelet_property(shade=True)
    ctx.mapper.SetBlendModeToIsoSurface()
    ctx.mapper.SetSampleDistance(0.5)
    r = ctx.renderer(background=(0.5, 0.5, 0.5))
    volume_of(ctx, wavelet(30), prop, renderer=r)
    reset(r)
    yield
    prop.GetIsoSurfaceValues().SetValue(0, 220.0)
    yield
    prop.GetIsoSurfaceValues().SetNumberOfContours(0)
    yield
    for i, v in enumerate((220.0, 150.0, 190.0)):
        prop.GetIsoSurfaceValues().SetValue(i, v)
    yield


@scene("generated-2", (160, 150))
def PerspectiveParallel(ctx):
    image = sampled_sphere(64)
    prop = prop_of([(0, 0), (80, 1), (80.1, 0), (255, 0)], [(0, 0, 0, 1), (40, 1, 0, 0), (255, 1, 1, 1)])
    r = ctx.renderer(background=(0.1, 0.4, 0.2))
    volume_of(ctx, image, prop, renderer=r)
    reset(r)
    yield
    r.GetActiveCamera().SetParallelProjection(True)
    yield


@scene("generated-2")
def IndependentComponentsLightParameters(ctx):
    # Three independent components, each with its own lighting.
    image = blobs_components(48, 3)
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOn()
    prop.ShadeOn()
    for i, (color, light) in enumerate((((1, 0, 0), (0.2, 0.9, 0.4, 10)), ((0, 1, 0), (0.5, 0.3, 0.1, 1)),
                                        ((0, 0, 1), (0.7, 0.9, 0.4, 10)))):
        prop.SetColor(i, runtime.colors([(0, 0, 0, 0), (255,) + color]))
        prop.SetScalarOpacity(i, runtime.piecewise([(0, 0), (150, 0), (255, 0.8)]))
        prop.SetAmbient(i, light[0])
        prop.SetDiffuse(i, light[1])
        prop.SetSpecular(i, light[2])
        prop.SetSpecularPower(i, light[3])
    ctx.mapper.SetSampleDistance(0.9)
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    reset(r, zoom=1.5)
    yield


@scene("generated-2")
def ThreeComponentsIndependent(ctx):
    image = blobs_components(40, 3, seed=5)
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOn()
    prop.SetInterpolationTypeToLinear()
    for i, color in enumerate(((1, 0, 0), (0, 1, 0), (0, 0, 1))):
        prop.SetColor(i, runtime.colors([(0, 0, 0, 0), (255,) + color]))
        prop.SetScalarOpacity(i, runtime.piecewise([(0, 0), (120, 0), (255, 0.6)]))
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    reset(r, 30, 20)
    yield


@scene("generated-2")
def ThreeComponentsAdditive(ctx):
    image = blobs_components(40, 3, seed=6)
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOn()
    for i, color in enumerate(((1, 0, 0), (0, 1, 0), (0, 0, 1))):
        prop.SetColor(i, runtime.colors([(0, 0, 0, 0), (255,) + color]))
        prop.SetScalarOpacity(i, runtime.piecewise([(0, 0), (150, 0), (255, 0.1)]))
    ctx.mapper.SetBlendModeToAdditive()
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    reset(r, 10, 40)
    yield


def two_components(n=40):
    v = blobs_components(n, 2, seed=8)
    return v


@scene("generated-2")
def TwoComponentsDependent(ctx):
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOff()
    prop.SetInterpolationTypeToLinear()
    prop.SetColor(runtime.colors([(0, 1, 0, 0), (255, 0, 0, 1)]))
    prop.SetScalarOpacity(runtime.piecewise([(0, 0), (100, 0), (255, 0.7)]))
    ctx.mapper.SetSampleDistance(0.9)
    r = ctx.renderer()
    volume_of(ctx, two_components(), prop, renderer=r)
    reset(r, 20, 20)
    yield


@scene("generated-2")
def TwoComponentsDependentGradient(ctx):
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOff()
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOn()
    prop.SetColor(runtime.colors([(0, 1, 0, 0), (255, 0, 0, 1)]))
    prop.SetScalarOpacity(runtime.piecewise([(0, 0), (100, 0), (255, 0.7)]))
    prop.SetGradientOpacity(runtime.piecewise([(0, 0.2), (30, 1.0)]))
    r = ctx.renderer()
    volume_of(ctx, two_components(), prop, renderer=r)
    reset(r, -20, 20)
    yield


@scene("generated-2")
def TwoComponentsGradient(ctx):
    # Independent components, gradient opacity on both.
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOn()
    prop.ShadeOn()
    for i, color in enumerate(((1, 0.5, 0), (0, 0.5, 1))):
        prop.SetColor(i, runtime.colors([(0, 0, 0, 0), (255,) + color]))
        prop.SetScalarOpacity(i, runtime.piecewise([(0, 0), (100, 0), (255, 0.6)]))
        prop.SetGradientOpacity(i, runtime.piecewise([(0, 0.1), (40, 1.0)]))
    r = ctx.renderer()
    volume_of(ctx, two_components(), prop, renderer=r)
    reset(r, 40, 10)
    yield


@scene("generated-2")
def TwoComponentsIndependent(ctx):
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOn()
    prop.SetInterpolationTypeToLinear()
    for i, color in enumerate(((1, 0, 0), (0, 1, 0))):
        prop.SetColor(i, runtime.colors([(0, 0, 0, 0), (255,) + color]))
        prop.SetScalarOpacity(i, runtime.piecewise([(0, 0), (100, 0), (255, 0.5)]))
    prop.SetComponentWeight(1, 0.5)
    r = ctx.renderer()
    volume_of(ctx, two_components(), prop, renderer=r)
    reset(r, 0, 30)
    yield


@scene("generated-2")
def IndependentVectorMode(ctx):
    # Independent components, then the magnitude of the vector shown instead
    # (vtkSmartVolumeMapper's vector mode is the magnitude array; here the
    # mapper gets that array directly).
    image = blobs_components(32, 3, seed=11)
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOn()
    for i in range(3):
        prop.SetColor(i, runtime.colors([(0, 0, 0, 0), (255, 1, 1, 1)]))
        prop.SetScalarOpacity(i, runtime.piecewise([(0, 0), (150, 0), (255, 0.5)]))
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    reset(r, 25, 25)
    yield
    v = vtk_to_numpy(image.GetPointData().GetScalars()).astype(float)
    magnitude = numpy_to_vtk(np.sqrt((v ** 2).sum(axis=1)).astype(np.float32), deep=1)
    magnitude.SetName("magnitude")
    image.GetPointData().AddArray(magnitude)
    ctx.mapper.SetScalarModeToUsePointFieldData()
    ctx.mapper.SelectScalarArray("magnitude")
    prop.IndependentComponentsOff()
    runtime.piecewise([(0, 0), (250, 0), (441, 0.8)], function=prop.GetScalarOpacity(0))
    yield


@scene("generated-2")
def MapperSampleDistance(ctx):
    r = ctx.renderer()
    volume_of(ctx, wavelet(20), wavelet_property(), renderer=r)
    fixed_steps(ctx.mapper, 3.0)
    reset(r, 20, 20)
    yield
    ctx.mapper.SetSampleDistance(0.1)
    yield
    ctx.mapper.SetAutoAdjustSampleDistances(1)
    ctx.mapper.SetLockSampleDistanceToInputSpacing(1)
    yield


@scene("generated-2")
def SlicePlane(ctx):
    # The slice blend mode (this mapper falls back).
    prop = wavelet_property()
    image = wavelet(20)
    plane = runtime.plane(image.GetCenter(), (1, 1, 0))
    prop.SetSliceFunction(plane)
    ctx.mapper.SetBlendModeToSlice()
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    reset(r, 30, 20)
    yield


@scene("generated-2")
def VolumePlane(ctx):
    # A plane cutting through the volume (opaque geometry in the volume).
    image = wavelet(16)
    plane = vtk.vtkPlaneSource()
    plane.SetOrigin(-16, -16, 0)
    plane.SetPoint1(16, -16, 0)
    plane.SetPoint2(-16, 16, 0)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(plane.GetOutputPort())
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    r = ctx.renderer()
    r.AddActor(actor)
    volume_of(ctx, image, wavelet_property(), renderer=r)
    reset(r, 20, 40)
    yield


@scene("generated-2")
def VolumeGhostArrays(ctx):
    # A ghost-cell array beside the scalars (the mapper must render the same).
    image = wavelet(16)
    ghosts = vtk.vtkUnsignedCharArray()
    ghosts.SetName(vtk.vtkDataSetAttributes.GhostArrayName())
    ghosts.SetNumberOfTuples(image.GetNumberOfPoints())
    ghosts.Fill(0)
    image.GetPointData().AddArray(ghosts)
    r = ctx.renderer()
    volume_of(ctx, image, wavelet_property(), renderer=r)
    reset(r, 40, 20)
    yield


@scene("generated-2")
def VolumeGhostArraysCellData(ctx):
    cells = vtk.vtkPointDataToCellData()
    cells.SetInputData(wavelet(16))
    cells.Update()
    image = cells.GetOutput()
    r = ctx.renderer()
    volume_of(ctx, image, wavelet_property(), renderer=r)
    reset(r, -30, 20)
    yield


@scene("generated-2")
def VolumeUniformGridBlanking(ctx):
    # vtkUniformGrid with blanked points (this mapper falls back: blanking).
    image = wavelet(16)
    grid = vtk.vtkUniformGrid()
    grid.ShallowCopy(image)
    for i in range(0, grid.GetNumberOfPoints(), 7):
        grid.BlankPoint(i)
    r = ctx.renderer()
    volume_of(ctx, grid, wavelet_property(), renderer=r)
    reset(r, 20, 20)
    yield


# ---- shared data --------------------------------------------------------

@scene("data-1")
def AverageIP(ctx):
    image = head_quarter()
    ctx.mapper.SetBlendModeToAverageIntensity()
    ctx.mapper.SetAverageIPScalarRange(600, 3926)
    fixed_steps(ctx.mapper, 0.75)
    prop = prop_of([(0, 0), (3926, 1)], [(0, 0, 0, 0), (3926, 1, 1, 1)])
    prop.SetIndependentComponents(True)
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    camera = r.GetActiveCamera()
    camera.SetPosition(-484.6, 262.0, 144.5)
    camera.SetViewUp(-0.078, 0.176, -0.981)
    r.ResetCamera()
    camera.Zoom(1.5)
    yield


@scene("data-1")
def CameraInside(ctx):
    image = iron_protein()
    fixed_steps(ctx.mapper, 1.0)
    prop = prop_of(IRON_OPACITY, IRON_COLORS)
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    reset(r)
    yield
    r.GetActiveCamera().Dolly(3.0)  # into the volume
    r.ResetCameraClippingRange()
    yield


@scene("data-1")
def CameraInsideClipping(ctx):
    image = head_mr()
    prop = prop_of([(0, 0), (4.5, 0), (43, 1), (641, 1)], [(1, 0.82, 0.6, 0.5), (53, 0.63, 0.3, 0.2),
                                                          (256, 0.82, 0.6, 0.5)], shade=True,
                   gradient=[(10, 0), (70, 1)])
    prop.SetDisableGradientOpacity(1)
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    r.AddActor(sphere_actor((30, 20, 33), 13))
    r.AddActor(outline_actor(image))
    camera = r.GetActiveCamera()
    camera.SetFocalPoint(31, 47, 12)
    camera.SetPosition(31, 47, 66)
    camera.SetViewAngle(110)
    r.ResetCameraClippingRange()
    yield
    camera.Elevation(-45)
    camera.OrthogonalizeViewUp()
    camera.Azimuth(34.9)
    camera.OrthogonalizeViewUp()
    yield


@scene("data-1")
def CameraInsideNonUniformScaleTransform(ctx):
    image = vtk.vtkImageData()
    image.DeepCopy(head_quarter())
    image.SetSpacing(1, 1, 1)
    prop = prop_of(HEAD_OPACITY, HEAD_COLORS, shade=True, gradient=[(0, 0), (90, 0.5), (100, 0.7)])
    ctx.mapper.SetUseJittering(1)
    r = ctx.renderer(background=(0.1, 0.1, 0.1))
    volume = volume_of(ctx, image, prop, renderer=r)
    matrix = vtk.vtkMatrix4x4()
    matrix.DeepCopy((3.2, 0, 0, 200, 0, 3.2, 0, 100, 0, 0, 1.5, 40, 0, 0, 0, 1))
    volume.PokeMatrix(matrix)
    r.ResetCamera()
    camera = r.GetActiveCamera()
    camera.SetViewAngle(120)
    camera.SetPosition(256.8, 168.9, 38.7)
    camera.SetFocalPoint(178.4, 110.9, 142.0)
    camera.SetViewUp(-0.105, 0.899, 0.424)
    r.ResetCameraClippingRange()
    yield


@scene("data-1")
def CameraInsideSmallSpacing(ctx):
    image = vtk.vtkImageData()
    image.DeepCopy(iron_protein())
    image.SetSpacing(1e-5, 1e-5, 1e-5)
    fixed_steps(ctx.mapper, 7e-6)
    prop = prop_of(IRON_OPACITY, IRON_COLORS)
    prop.SetScalarOpacityUnitDistance(7e-6)
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    reset(r)
    yield
    r.GetActiveCamera().Dolly(2.5)
    r.ResetCameraClippingRange()
    yield


@scene("data-1")
def CameraInsideTransformation(ctx):
    image = head_quarter()
    prop = prop_of(HEAD_OPACITY, HEAD_COLORS, shade=True, gradient=[(0, 0), (90, 0.5), (100, 0.7)])
    r = ctx.renderer(background=(0.1, 0.1, 0.1))
    volume = volume_of(ctx, image, prop, renderer=r)
    volume.RotateX(180)
    volume.RotateY(85)
    volume.RotateZ(55)
    volume.SetOrigin(100, 20, 30)
    r.ResetCamera()
    r.GetActiveCamera().SetPosition(108.4, 120.9, -42.0)
    r.GetActiveCamera().Dolly(1.6)
    r.ResetCameraClippingRange()
    yield


@scene("data-1", (240, 120))
def CellData(ctx):
    # Cell data; one volume in two renderers sharing a camera, the second
    # with depth peeling of volumes and a translucent sphere.
    cells = vtk.vtkPointDataToCellData()
    cells.SetInputData(vase())
    cells.Update()
    image = cells.GetOutput()
    fixed_steps(ctx.mapper, 0.1)
    low = image.GetCellData().GetScalars().GetRange()[0]
    prop = prop_of([(50, 0.0), (75, 1.0)], [(low, 0.6, 0.4, 0.1)], shade=True)
    ctx.window.SetAlphaBitPlanes(1)
    r = ctx.renderer((0, 0, 0.5, 1), background=(0.2, 0.2, 0.5))
    volume = volume_of(ctx, image, prop, renderer=r)
    r.AddActor(outline_actor(image))
    reset(r, 40, 20)
    r2 = bvdifferential.peeled_renderer(ctx, (0.5, 0, 1, 1), (0.2, 0.2, 0.5), r, volume)
    r2.AddActor(outline_actor(image))
    b = image.GetBounds()
    r2.AddActor(sphere_actor(((b[0] + b[1]) * 0.6, (b[2] + b[3]) * 0.45, (b[4] + b[5]) * 0.4),
                             0.3 * (b[1] - b[0]), (1, 0.9, 1), 0.4))
    yield


@scene("data-1")
def ClippingPolyData(ctx):
    image = vase()
    fixed_steps(ctx.mapper, 0.1)
    prop = prop_of(TOOTH_OPACITY, TOOTH_COLORS, shade=True)
    r = ctx.renderer(background=(0.2, 0.2, 0.5))
    volume_of(ctx, image, prop, renderer=r)
    r.AddActor(outline_actor(image))
    centre = image.GetCenter()
    r.AddActor(sphere_actor(centre, image.GetDimensions()[1] / 4.0))
    ctx.mapper.AddClippingPlane(runtime.plane(centre, (1, 0, 0)))
    ctx.mapper.AddClippingPlane(runtime.plane(centre, (0.2, -0.2, 0)))
    reset(r, -30, 25)
    yield


@scene("data-1")
def ClippingUserTransform(ctx):
    # MIP between two clipping planes (a slab), volume under a user matrix.
    image = head_quarter()
    ctx.mapper.SetBlendModeToMaximumIntensity()
    ctx.mapper.SetSampleDistance(1.0)
    prop = prop_of([(0, 0), (3000, 1)], [(0, 0, 0, 0), (3000, 1, 1, 1)])
    prop.SetAmbient(1.0)
    prop.SetDiffuse(0.0)
    prop.SetSpecular(0.0)
    r = ctx.renderer()
    volume = volume_of(ctx, image, prop, renderer=r)
    t = vtk.vtkTransform()
    t.RotateX(-90)
    t.Translate(0, -50, 0)
    volume.SetUserMatrix(t.GetMatrix())
    reset(r)
    b = volume.GetBounds()
    centre = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    normal = r.GetActiveCamera().GetDirectionOfProjection()
    ctx.mapper.AddClippingPlane(runtime.plane([centre[i] - 10 * normal[i] for i in range(3)], normal))
    ctx.mapper.AddClippingPlane(runtime.plane([centre[i] + 10 * normal[i] for i in range(3)],
                                              [-n for n in normal]))
    yield


def binary_mask(image, seed=2):
    dims = image.GetDimensions()
    z, y, x = np.meshgrid(*[np.linspace(-1, 1, n) for n in reversed(dims)], indexing="ij")
    inside = ((x ** 2 + y ** 2 + z ** 2) < 0.6).astype(np.uint8) * 255
    mask = vtk.vtkImageData()
    mask.CopyStructure(image)
    array = numpy_to_vtk(inside.ravel(), deep=1, array_type=vtk.VTK_UNSIGNED_CHAR)
    mask.GetPointData().SetScalars(array)
    return mask


@scene("data-1")
def CompositeBinaryMask(ctx):
    image = head_quarter()
    ctx.mapper.SetMaskInput(binary_mask(image))
    ctx.mapper.SetMaskTypeToBinary()
    prop = prop_of(HEAD_OPACITY, HEAD_COLORS, shade=True)
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    reset(r, 20, 90)
    yield


@scene("data-1")
def MIPBinaryMask(ctx):
    image = head_quarter()
    ctx.mapper.SetMaskInput(binary_mask(image))
    ctx.mapper.SetMaskTypeToBinary()
    ctx.mapper.SetBlendModeToMaximumIntensity()
    prop = prop_of([(0, 0), (3000, 1)], [(0, 0, 0, 0), (3000, 1, 1, 1)])
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    reset(r, 20, 90)
    yield


@scene("data-1")
def CompositeMask(ctx):
    # A label-map mask (this mapper falls back).
    image = vase()
    mask = binary_mask(image)
    vtk_to_numpy(mask.GetPointData().GetScalars())[:] //= 128
    ctx.mapper.SetMaskInput(mask)
    ctx.mapper.SetMaskTypeToLabelMap()
    prop = prop_of(TOOTH_OPACITY, TOOTH_COLORS)
    prop.SetLabelColor(1, runtime.colors([(0, 1, 0, 0), (255, 1, 1, 0)]))
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    reset(r, 20, 20)
    yield


@scene("data-1")
def Cropping1(ctx):
    image = vase()
    prop = prop_of(TOOTH_OPACITY, TOOTH_COLORS, shade=True)
    b = image.GetBounds()
    ctx.mapper.CroppingOn()
    ctx.mapper.SetCroppingRegionPlanes(b[0] + 0.2 * (b[1] - b[0]), b[1] - 0.3 * (b[1] - b[0]),
                                       b[2] + 0.1 * (b[3] - b[2]), b[3], b[4], b[5] - 0.4 * (b[5] - b[4]))
    ctx.mapper.SetCroppingRegionFlagsToSubVolume()
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    reset(r, 30, -40)
    yield
    ctx.mapper.SetCroppingRegionFlagsToInvertedFence()
    yield


def data_types(ctx, blend, nearest=False):
    # The vase as uint8, int16, uint16, int32, float, double side by side.
    base = vtk_to_numpy(vase().GetPointData().GetScalars()).astype(np.float64)
    dims = vase().GetDimensions()
    r_all = []
    for k, (dtype, scale) in enumerate((("uint8", 1), ("int16", 100), ("uint16", 200), ("int32", 1e5),
                                        ("float32", 0.01), ("float64", 1e-3))):
        values = (base * scale).astype(dtype).reshape(dims[2], dims[1], dims[0])
        image = runtime.make_image([values])
        mapper = ctx.mapper if k == 0 else ctx.new_mapper()
        getattr(mapper, "SetBlendModeTo" + blend)()
        prop = prop_of([(0, 0), (255 * scale, 1)], [(0, 0, 0, 0), (255 * scale, 1, 1, 1)], linear=not nearest)
        i, j = divmod(k, 3)
        r = ctx.renderer((j / 3.0, i / 2.0, (j + 1) / 3.0, (i + 1) / 2.0))
        volume_of(ctx, image, prop, mapper=mapper, renderer=r)
        reset(r, 0, 90)
        r_all.append(r)
    yield


@scene("data-2", (210, 140))
def DataTypesMIP(ctx):
    yield from data_types(ctx, "MaximumIntensity")


@scene("data-2", (210, 140))
def DataTypesMinIP(ctx):
    yield from data_types(ctx, "MinimumIntensity")


@scene("data-2", (210, 140))
def NearestDataTypesMIP(ctx):
    yield from data_types(ctx, "MaximumIntensity", nearest=True)


def four_component_scene(ctx, blend, independent, gradient=False, shade=False):
    image = four_components()
    prop = vtk.vtkVolumeProperty()
    prop.SetIndependentComponents(independent)
    prop.SetShade(1 if shade else 0)
    if independent:
        for i, color in enumerate(((1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0))):
            prop.SetColor(i, runtime.colors([(0, 0, 0, 0), (255,) + color]))
            prop.SetScalarOpacity(i, runtime.piecewise([(0, 0), (110, 0), (255, 0.4 + 0.1 * i)]))
            if gradient:
                prop.SetGradientOpacity(i, runtime.piecewise([(0, 0.2), (30, 1.0)]))
        prop.SetComponentWeight(1, 0.3)
    else:
        prop.SetScalarOpacity(runtime.piecewise([(0, 0), (60, 0), (128, 0.3), (255, 0.6)]))
        if gradient:
            prop.SetGradientOpacity(runtime.piecewise([(0, 0.3), (50, 1.0)]))
    getattr(ctx.mapper, "SetBlendModeTo" + blend)()
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    reset(r, 30, 15)
    yield


@scene("data-2")
def FourComponentsComposite(ctx):
    yield from four_component_scene(ctx, "Composite", False)


@scene("data-2")
def FourComponentsCompositeStreaming(ctx):
    ctx.mapper.SetPartitions(1, 2, 2)
    yield from four_component_scene(ctx, "Composite", False)


@scene("data-2")
def FourComponentsDependentGradient(ctx):
    yield from four_component_scene(ctx, "Composite", False, gradient=True, shade=True)


@scene("data-2")
def FourComponentsMIP(ctx):
    yield from four_component_scene(ctx, "MaximumIntensity", False)


@scene("data-2")
def FourComponentsMinIP(ctx):
    yield from four_component_scene(ctx, "MinimumIntensity", False)


@scene("data-2")
def FourComponentsAdditive(ctx):
    yield from four_component_scene(ctx, "Additive", False)


@scene("data-2")
def FourComponentsAverage(ctx):
    ctx.mapper.SetAverageIPScalarRange(20, 255)
    yield from four_component_scene(ctx, "AverageIntensity", False)


@scene("data-2")
def IndependentComponent(ctx):
    yield from four_component_scene(ctx, "Composite", True)


@scene("data-2")
def IndependentComponentMIP(ctx):
    yield from four_component_scene(ctx, "MaximumIntensity", True)


@scene("data-2")
def IndependentComponentMinIP(ctx):
    yield from four_component_scene(ctx, "MinimumIntensity", True)


@scene("data-2")
def DependentComponentsLightParameters(ctx):
    image = four_components()
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOff()
    prop.ShadeOn()
    prop.SetAmbient(0.3)
    prop.SetDiffuse(0.6)
    prop.SetSpecular(0.5)
    prop.SetSpecularPower(40)
    prop.SetScalarOpacity(runtime.piecewise([(0, 0), (60, 0), (255, 0.8)]))
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    reset(r, -20, 30)
    yield


@scene("data-3")
def DepthPeeling(ctx):
    # Translucent spheres with depth peeling (not of volumes).
    image = vase()
    fixed_steps(ctx.mapper, 0.2)
    prop = prop_of(TOOTH_OPACITY, TOOTH_COLORS, shade=True)
    ctx.window.SetAlphaBitPlanes(1)
    r = ctx.renderer(background=(0.3, 0.3, 0.3))
    r.SetUseDepthPeeling(1)
    r.SetOcclusionRatio(0.0)
    volume_of(ctx, image, prop, renderer=r)
    c = image.GetCenter()
    r.AddActor(sphere_actor((c[0] - 10, c[1], c[2]), 18, (0.9, 0.9, 0.9), 0.3))
    r.AddActor(sphere_actor((c[0] + 10, c[1] + 5, c[2] + 20), 14, (0.1, 0.9, 0.3), 0.5))
    reset(r, 30, 20)
    yield


def peeled_scene(ctx, blend=None, opaque=False, clip=False):
    image = vase()
    prop = prop_of(TOOTH_OPACITY, TOOTH_COLORS)
    if blend:
        getattr(ctx.mapper, "SetBlendModeTo" + blend)()
    ctx.window.SetAlphaBitPlanes(1)
    r = ctx.renderer(background=(0.3, 0.3, 0.3))
    r.SetUseDepthPeeling(1)
    r.SetOcclusionRatio(0.0)
    r.SetUseDepthPeelingForVolumes(True)
    volume_of(ctx, image, prop, renderer=r)
    c = image.GetCenter()
    r.AddActor(sphere_actor(c, 15, (0.9, 0.2, 0.2), 1.0 if opaque else 0.4))
    if clip:
        ctx.mapper.AddClippingPlane(runtime.plane(c, (1, 0.3, 0)))
    reset(r, 20, 30)
    yield


@scene("data-3")
def DepthPeelingTransparentPolyData(ctx):
    yield from peeled_scene(ctx)


@scene("data-3")
def DepthPeelingOpaque(ctx):
    yield from peeled_scene(ctx, opaque=True)


@scene("data-3")
def DepthPeelingClip(ctx):
    yield from peeled_scene(ctx, clip=True)


@scene("data-3")
def DepthPeelingBlendModes(ctx):
    yield from peeled_scene(ctx, blend="MaximumIntensity")


@scene("data-3")
def GradientOpacity(ctx):
    image = head_mr()
    prop = prop_of([(0, 0), (20, 0), (60, 0.6), (255, 0.9)], [(0, 0, 0, 0), (60, 0.9, 0.6, 0.5),
                                                           (255, 1, 1, 1)],
                   gradient=[(0, 0), (10, 0), (40, 1)])
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    reset(r, 0, -90)
    yield
    prop.SetDisableGradientOpacity(1)
    yield


@scene("data-3")
def GradientOpacityLight(ctx):
    image = head_mr()
    prop = prop_of([(0, 0), (20, 0), (60, 0.6), (255, 0.9)], [(0, 0, 0, 0), (60, 0.9, 0.6, 0.5),
                                                           (255, 1, 1, 1)],
                   shade=True, gradient=[(0, 0), (10, 0), (40, 1)])
    r = ctx.renderer()
    light = vtk.vtkLight()
    light.SetPosition(200, 200, 200)
    light.SetFocalPoint(32, 32, 32)
    r.AddLight(light)
    volume_of(ctx, image, prop, renderer=r)
    reset(r, 60, -60)
    yield


@scene("data-3", (160, 160))
def ImageSampleXY(ctx):
    image = head_quarter()
    prop = prop_of(HEAD_OPACITY, HEAD_COLORS, shade=True)
    ctx.mapper.SetAutoAdjustSampleDistances(0)
    ctx.mapper.SetImageSampleDistance(3.0)
    r = ctx.renderer()
    cone = vtk.vtkConeSource()
    cone.SetCenter(100, 100, 40)
    cone.SetRadius(40)
    cone.SetHeight(120)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(cone.GetOutputPort())
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    r.AddActor(actor)
    volume_of(ctx, image, prop, renderer=r)
    reset(r, 20, 90)
    yield
    ctx.mapper.SetImageSampleDistance(1.5)
    yield


@scene("data-3", (240, 120))
def Jittering(ctx):
    # Jittering; the same volume in a second renderer with depth peeling of
    # volumes and two translucent spheres.
    image = iron_protein()
    fixed_steps(ctx.mapper, 2.0)
    ctx.mapper.UseJitteringOn()
    prop = prop_of(IRON_OPACITY, IRON_COLORS)
    ctx.window.SetAlphaBitPlanes(1)
    r = ctx.renderer((0, 0, 0.5, 1))
    volume = volume_of(ctx, image, prop, renderer=r)
    r.ResetCamera()
    r.GetActiveCamera().SetPosition(115.5, 5.5, 89.9)
    r.GetActiveCamera().SetFocalPoint(32.1, 26.5, 28.0)
    r.ResetCameraClippingRange()
    r2 = ctx.renderer((0.5, 0, 1, 1))
    r2.SetUseDepthPeeling(1)
    r2.SetOcclusionRatio(0.0)
    r2.SetMaximumNumberOfPeels(5)
    r2.SetUseDepthPeelingForVolumes(True)
    r2.AddVolume(volume)
    r2.AddActor(sphere_actor((45, 45, 45), 25, (0, 1, 0), 0.3))
    r2.AddActor(sphere_actor((30, 30, 30), 25, (0.9, 0.9, 0.9), 0.3))
    r2.SetActiveCamera(r.GetActiveCamera())
    yield


@scene("data-3")
def ToggleJittering(ctx):
    image = iron_protein()
    fixed_steps(ctx.mapper, 2.0)
    ctx.mapper.UseJitteringOn()
    prop = prop_of(IRON_OPACITY, IRON_COLORS)
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    reset(r, 40, 30)
    yield
    ctx.mapper.UseJitteringOff()
    yield
    ctx.mapper.UseJitteringOn()
    yield


@scene("data-3")
def OrientedVolume(ctx):
    image = vtk.vtkImageData()
    image.DeepCopy(head_quarter())
    image.SetDirectionMatrix(0.866, -0.5, 0, 0.5, 0.866, 0, 0, 0, 1)
    prop = prop_of(HEAD_OPACITY, HEAD_COLORS, shade=True)
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    r.AddActor(outline_actor(image))
    reset(r, 20, 80)
    yield


@scene("data-3")
def PositionalLights(ctx):
    image = vase()
    prop = prop_of(TOOTH_OPACITY, TOOTH_COLORS, shade=True)
    r = ctx.renderer()
    r.RemoveAllLights()
    c = image.GetCenter()
    for position, color in (((c[0] + 60, c[1], c[2]), (1, 0.3, 0.3)), ((c[0], c[1] - 60, c[2] + 30), (0.3, 0.3, 1))):
        light = vtk.vtkLight()
        light.SetPositional(True)
        light.SetPosition(*position)
        light.SetFocalPoint(*c)
        light.SetConeAngle(40)
        light.SetColor(*color)
        r.AddLight(light)
    volume_of(ctx, image, prop, renderer=r)
    reset(r, 30, 20)
    yield


@scene("data-3")
def TextureStreaming(ctx):
    image = head_quarter()
    prop = prop_of(HEAD_OPACITY, HEAD_COLORS, shade=True, gradient=[(0, 0), (90, 0.5), (100, 0.7)])
    ctx.mapper.SetPartitions(2, 1, 2)
    r = ctx.renderer(background=(0.1, 0.1, 0.1))
    volume_of(ctx, image, prop, renderer=r)
    reset(r, 0, 90, zoom=1.4)
    yield


@scene("data-3")
def Transfer2D(ctx):
    image = shared("tooth.vti", (2, 2, 2))
    prop = prop_of(TOOTH_OPACITY, TOOTH_COLORS, shade=True, gradient=[(0, 0.5), (50, 1)])
    prop.SetTransferFunction2D(runtime.transfer2d(256, 128, ((0.35, 0.6, 0.0, 0.4, 0.9, 0.6, 0.3, 0.05),
                                                             (0.6, 1.0, 0.0, 1.0, 1.0, 1.0, 0.9, 0.4))))
    prop.SetTransferFunctionModeTo2D()
    ctx.mapper.SetUseJittering(1)
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    reset(r, 0, -90, zoom=1.4)
    yield


@scene("data-3")
def VolumeLightKit(ctx):
    image = vase()
    prop = prop_of(TOOTH_OPACITY, TOOTH_COLORS, shade=True)
    r = ctx.renderer()
    kit = vtk.vtkLightKit()
    kit.AddLightsToRenderer(r)
    volume_of(ctx, image, prop, renderer=r)
    reset(r, -30, 20)
    yield


@scene("data-3")
def VolumeOrientation(ctx):
    image = vase()
    prop = prop_of(TOOTH_OPACITY, TOOTH_COLORS)
    r = ctx.renderer()
    volume = volume_of(ctx, image, prop, renderer=r)
    volume.SetOrientation(30, 45, 60)
    reset(r)
    yield


@scene("data-3")
def VolumeRotation(ctx):
    image = vase()
    prop = prop_of(TOOTH_OPACITY, TOOTH_COLORS, shade=True)
    r = ctx.renderer()
    volume = volume_of(ctx, image, prop, renderer=r)
    volume.RotateX(40)
    volume.RotateZ(-25)
    reset(r)
    yield
    volume.RotateY(70)
    r.ResetCameraClippingRange()
    yield


@scene("data-3")
def VolumeScale(ctx):
    image = vase()
    prop = prop_of(TOOTH_OPACITY, TOOTH_COLORS)
    r = ctx.renderer()
    volume = volume_of(ctx, image, prop, renderer=r)
    volume.SetScale(2, 1, 0.5)
    reset(r, 20, 20)
    yield


@scene("data-3")
def VolumePolyData(ctx):
    image = vase()
    prop = prop_of(TOOTH_OPACITY, TOOTH_COLORS)
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    c = image.GetCenter()
    r.AddActor(sphere_actor(c, 20, (0.2, 0.4, 1.0)))
    r.AddActor(outline_actor(image))
    reset(r, 40, 10)
    yield


@scene("data-3")
def VolumeUpdate(ctx):
    # The input replaced by another data set (a wavelet) between frames.
    image = vase()
    fixed_steps(ctx.mapper, 0.5)
    prop = prop_of(TOOTH_OPACITY, TOOTH_COLORS, shade=True)
    r = ctx.renderer(background=(0.2, 0.2, 0.5))
    volume_of(ctx, image, prop, renderer=r)
    reset(r)
    yield
    w = wavelet(30)
    w.SetOrigin(*image.GetCenter())
    ctx.mapper.SetInputData(w)
    runtime.piecewise([(37, 0), (150, 0), (270, 0.4)], function=prop.GetScalarOpacity())
    r.ResetCamera()
    yield


@scene("data-3")
def RenderToImage(ctx):
    # RenderToImage mode (this mapper falls back).
    image = head_quarter()
    ctx.mapper.RenderToImageOn()
    prop = prop_of(HEAD_OPACITY, HEAD_COLORS)
    r = ctx.renderer()
    volume_of(ctx, image, prop, renderer=r)
    reset(r, 20, 90)
    yield


def main(argv):
    if "--list" in argv:
        for group in sorted(set(g for g, _, _ in SCENES.values())):
            print("%s: %s" % (group, " ".join(n for n, (g, _, _) in SCENES.items() if g == group)))
        return
    group = argv[argv.index("--group") + 1]
    if group.startswith("data"):
        # Before any scene renders: skip (or, with BRICKVERTEX_REQUIRE_DATA=1,
        # fail) when a shared data set is absent.
        for name in DATA_SETS:
            bvtest.shared_data(name)
    runtime.image_compare_tool()
    folder = os.path.join(bvtest.arguments()[1], "vtkscenes")
    failures, count = [], 0
    for name, (g, size, function) in SCENES.items():
        if g == group:
            count += 1
            failures += bvdifferential.run_scene("VTK-" + name, size, function, folder)[0]
    bvtest.check(count > 0, "no scenes in group %r" % group)
    bvtest.check(not failures, "%d of %d scenes differ from VTK's mapper or misbehave:\n  %s" % (
        len(set(f.split(" ")[0] for f in failures)), count, "\n  ".join(failures)))
    print("%d scenes of VTK's regression tests equal to vtkOpenGLGPUVolumeRayCastMapper (direct and factory)" % count)


if __name__ == "__main__":
    main(sys.argv)

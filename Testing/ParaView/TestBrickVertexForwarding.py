"""Every setting ParaView 5.11's image volume representation forwards to its
mapper reaches the BrickVertex mappers of "Brick Vertex Volume" (through
the vtkBrickVertexSmartVolumeMapper front), and the image stays ParaView's
"Volume" image (exactly, whether the BrickVertex mapper skips or falls back
to VTK's ray caster for settings it has no exact skipping rule for: the
slice blend mode, volumetric scattering, the CPU ray-cast render mode).

5.11 reaches the mapper by down-cast to vtkSmartVolumeMapper or
vtkMultiBlockVolumeMapper; the front is a vtkSmartVolumeMapper, and the one
setting 5.11 gives only to vtkMultiBlockVolumeMapper (the 2D transfer
function's Y-axis array) is forwarded by the representation itself.

Checked: colour array and scalar mode, jittering (on, as ParaView's
vtkMultiBlockVolumeMapper sets it), sample distance (vtkSmartVolumeMapper's
spacing-derived value, locked to the input spacing), render mode (smart, GPU,
CPU ray cast), blend modes (composite, isosurface with its values, slice with
its function), cropping (planes from CroppingOrigin/Scale), global
illumination reach and volumetric scattering, anisotropy, shading and its
coefficients, scalar opacity unit distance, interpolation, vector mode and
component (magnitude, one component), MapScalars / MultiComponentsMapping,
separate opacity array, 2D transfer function and its Y-axis array, BrickSize
and EmptySpaceSkipping (both GPU mappers), composite input (rendered by
ParaView's multiblock mapper, as Volume does); and every property of ParaView's
Volume representation holds the same value in "Brick Vertex Volume".
"""
from paraview.simple import Calculator, ColorBy, Render, Wavelet

import bvtest
import pvtest

NAME = "TestBrickVertexForwarding"
pvtest.ensure_plugin()
import vtk  # noqa: E402  (VTK constants)

view = pvtest.make_view((128, 128))
wavelet = Wavelet(WholeExtent=[-20, 20, -20, 20, -20, 20])
# A vector array (for vector mode) and a second scalar (for the 2D transfer
# function's Y axis), beside RTData.
vectors = Calculator(Input=wavelet, ResultArrayName="vec",
                     Function="RTData*iHat + (RTData-100)*jHat + 2*coordsZ*kHat")
source = Calculator(Input=vectors, ResultArrayName="height", Function="coordsZ*3+150")
display = pvtest.show_volume(source, view, "RTData")
pvtest.set_opacity("RTData", [(37.0, 0.0), (170.0, 0.0), (277.0, 0.7)])
pvtest.camera(view, (90.0, -70.0, 60.0), (0.0, 0.0, 0.0))
Render(view)

mapper = pvtest.smart_mapper(display)          # vtkBrickVertexSmartVolumeMapper
gpu = mapper.GetBrickVertexMapper()             # its full-resolution GPU mapper
lowres = mapper.GetBrickVertexLowResMapper()    # its low-resolution GPU mapper
volume_property = pvtest.active_vtk_representation(display).GetActor().GetProperty()
failures = []
checked = []


def check(condition, what):
    checked.append(what)
    if not condition:
        failures.append(what)
        print("FAILED: %s" % what)


def close(a, b):
    return abs(a - b) < 1e-5


def images(name, min_covered=1, skipping=None):
    """Volume vs Brick Vertex Volume; skipping: expected SkippingActive."""
    name = NAME + "-" + name
    result, _, _ = pvtest.against_volume(view, display, name, min_covered=min_covered)
    check(result["passed"], "%s: image equals Volume's" % name)
    reason = mapper.GetFallbackReason()
    print("%-40s skipping=%d %s" % (name, mapper.GetSkippingActive(), reason))
    if skipping is not None:
        check(bool(mapper.GetSkippingActive()) == skipping,
              "%s: skipping %s (%s)" % (name, "on" if skipping else "off", reason))
    return reason


# Colour array, scalar mode, jittering, sample distance.
images("composite", skipping=True)
check(gpu.GetArrayName() == "RTData", "colour array reaches the GPU mapper (%s)" % gpu.GetArrayName())
check(gpu.GetScalarMode() == vtk.VTK_SCALAR_MODE_USE_POINT_FIELD_DATA, "scalar mode (point field data)")
check(gpu.GetUseJittering() == 1, "jittering on, as ParaView's own Volume")
check(mapper.GetSampleDistance() > 0 and close(gpu.GetSampleDistance(), mapper.GetSampleDistance()),
      "sample distance %g from the smart mapper (%g)" % (gpu.GetSampleDistance(),
                                                          mapper.GetSampleDistance()))
check(gpu.GetLockSampleDistanceToInputSpacing() == 1, "sample distance locked to the input spacing")
check(gpu.GetAutoAdjustSampleDistances() == 0, "still frame: no automatic sample distances")

# BrickSize and EmptySpaceSkipping reach both GPU mappers.
display.BrickSize = 4
display.EmptySpaceSkipping = 0
Render(view)
check(gpu.GetBrickSize() == 4 and lowres.GetBrickSize() == 4, "BrickSize reaches both GPU mappers")
check(not gpu.GetEmptySpaceSkipping() and not lowres.GetEmptySpaceSkipping(),
      "EmptySpaceSkipping reaches both GPU mappers")
images("skipping-off-bricks-4", skipping=False)
display.EmptySpaceSkipping = 1
images("bricks-4", skipping=True)
check(pvtest.statistics(display)["BrickSizeInUse"] == 4, "the mapper bricks with BrickSize 4")
display.BrickSize = 0

# Render mode.
display.VolumeRenderingMode = "GPU Based"
images("render-mode-gpu", skipping=True)
check(mapper.GetRequestedRenderMode() == 2 and mapper.GetLastUsedRenderMode() == 2,
      "VolumeRenderingMode 'GPU Based' reaches the front")
display.VolumeRenderingMode = "Ray Cast Only"
reason = images("render-mode-raycast", skipping=False)
check(mapper.GetRequestedRenderMode() == 1 and mapper.GetLastUsedRenderMode() == 1,
      "VolumeRenderingMode 'Ray Cast Only' reaches the front")
check(mapper.GetLastUsedBrickVertexMapper() is None and "ray cast" in reason,
      "a CPU ray-cast frame says it did not use BrickVertex (%s)" % reason)
display.VolumeRenderingMode = "Smart"
Render(view)
check(mapper.GetRequestedRenderMode() == 0, "VolumeRenderingMode 'Smart'")

# Blend modes.
display.BlendMode = "Isosurface"
display.IsosurfaceValues = [190.0, 230.0]
reason = images("isosurface", skipping=True)
check(gpu.GetBlendMode() == vtk.vtkVolumeMapper.ISOSURFACE_BLEND, "blend mode isosurface reaches the GPU mapper")
iso = volume_property.GetIsoSurfaceValues()
check(iso.GetNumberOfContours() == 2 and close(iso.GetValue(1), 230.0), "isosurface values")
display.BlendMode = "Slice"
display.SliceFunction.Origin = [0.0, 0.0, 3.0]
display.SliceFunction.Normal = [0.2, 0.3, 1.0]
reason = images("slice", skipping=False)
check("slice" in reason, "slice falls back and says so (%s)" % reason)
check(gpu.GetBlendMode() == vtk.vtkVolumeMapper.SLICE_BLEND, "blend mode slice reaches the GPU mapper")
plane = volume_property.GetSliceFunction()
check(plane is not None and close(plane.GetOrigin()[2], 3.0), "slice function reaches the volume property")
display.BlendMode = "Composite"
Render(view)
check(gpu.GetBlendMode() == vtk.vtkVolumeMapper.COMPOSITE_BLEND, "blend mode composite")

# Cropping: planes from CroppingOrigin + bounds * CroppingScale.
display.UseCropping = 1
display.CroppingOrigin = [2.0, -1.0, 0.0]
display.CroppingScale = [0.5, 0.8, 0.6]
images("cropping", skipping=True)
planes = gpu.GetCroppingRegionPlanes()
bounds = [-20.0, 20.0, -20.0, 20.0, -20.0, 20.0]
expected = [display.CroppingOrigin[i // 2] + bounds[i] * display.CroppingScale[i // 2] for i in range(6)]
check(gpu.GetCropping() == 1 and all(close(a, b) for a, b in zip(planes, expected)),
      "cropping planes %s reach the GPU mapper (expected %s)" % (list(planes), expected))
display.UseCropping = 0
Render(view)
check(gpu.GetCropping() == 0, "cropping off")

# Shading and its coefficients, global illumination, scattering, anisotropy.
display.Shade = 1
display.Ambient = 0.2
display.Diffuse = 0.7
display.Specular = 0.4
display.SpecularPower = 30.0
images("shaded", skipping=True)
check(volume_property.GetShade() == 1 and close(volume_property.GetAmbient(), 0.2) and
      close(volume_property.GetDiffuse(), 0.7) and close(volume_property.GetSpecular(), 0.4) and
      close(volume_property.GetSpecularPower(), 30.0), "shading coefficients")
display.GlobalIlluminationReach = 0.4
display.VolumetricScatteringBlending = 0.6
display.VolumeAnisotropy = 0.3
reason = images("scattering", skipping=False)
check(close(mapper.GetGlobalIlluminationReach(), 0.4) and close(gpu.GetGlobalIlluminationReach(), 0.4),
      "global illumination reach reaches the GPU mapper")
check(close(mapper.GetVolumetricScatteringBlending(), 0.6) and
      close(gpu.GetVolumetricScatteringBlending(), 0.6), "volumetric scattering reaches the GPU mapper")
check(close(volume_property.GetScatteringAnisotropy(), 0.3), "anisotropy reaches the volume property")
check("scattering" in reason, "volumetric scattering falls back and says so (%s)" % reason)
display.VolumetricScatteringBlending = 0.0
display.GlobalIlluminationReach = 0.0
display.VolumeAnisotropy = 0.0
display.Shade = 0

# Unit distance, interpolation.
display.ScalarOpacityUnitDistance = 2.5
display.InterpolationType = "Nearest"
images("nearest", skipping=True)
check(close(volume_property.GetScalarOpacityUnitDistance(), 2.5), "scalar opacity unit distance")
check(volume_property.GetInterpolationType() == vtk.VTK_NEAREST_INTERPOLATION, "interpolation nearest")
display.InterpolationType = "Linear"
display.ScalarOpacityUnitDistance = 1.0

# Vector mode: magnitude (vtkSmartVolumeMapper renders a magnitude image,
# which BrickVertex bricks and skips), then one component.
ColorBy(display, ("POINTS", "vec", "Magnitude"))
pvtest.set_opacity("vec", [(0.0, 0.0), (260.0, 0.0), (420.0, 0.6)])
images("vector-magnitude", skipping=True)
check(mapper.GetVectorMode() == 0, "vector mode magnitude reaches the front (%d)" % mapper.GetVectorMode())
check(gpu.GetArrayName() == "Magnitude", "the GPU mapper renders the magnitude (%s)" % gpu.GetArrayName())
ColorBy(display, ("POINTS", "vec", "Y"))
pvtest.set_opacity("vec", [(-70.0, 0.0), (100.0, 0.0), (180.0, 0.6)])
# (On Mesa llvmpipe VTK 9.2's GPU ray caster renders nothing for one
# component of a 3-component array, for ParaView's Volume as well: an OpenGL
# "invalid value" from glActiveTexture, which VTK reports as warnings. The
# images are compared anyway, and the warnings must be those VTK's own
# mapper gives.)
with bvtest.VTKOutput() as volume_output:
    display.SetRepresentationType("Volume")
    Render(view)
    display.SetRepresentationType(pvtest.REPRESENTATION)
with bvtest.VTKOutput() as output:
    reason = images("vector-component", min_covered=0)
print("vector-component: %d VTK warnings with Volume alone, %d with both; skipping=%d %s" % (
    len(volume_output.warnings), len(output.warnings), mapper.GetSkippingActive(), reason))
foreign = [m for m in output.errors + output.warnings if "OpenGL errors detected" not in m]
check(not foreign, "vector-component: only VTK's OpenGL-error warnings (%s)" % foreign[:2])
check(not output.warnings or volume_output.warnings,
      "vector-component: OpenGL errors with Brick Vertex Volume but not with Volume")
check(mapper.GetVectorMode() == 1 and mapper.GetVectorComponent() == 1,
      "vector mode component 1 reaches the front (%d, %d)" % (mapper.GetVectorMode(),
                                                              mapper.GetVectorComponent()))
check(close(volume_property.GetComponentWeight(1), 1.0) and close(volume_property.GetComponentWeight(0), 0.0),
      "component weights select component 1")

# MapScalars / MultiComponentsMapping -> IndependentComponents.
ColorBy(display, ("POINTS", "RTData"))
display.MapScalars = 1
Render(view)
check(volume_property.GetIndependentComponents() == 1, "MapScalars on: independent components")

# Separate opacity array: a two-component RTData_and_opacity array.
display.UseSeparateOpacityArray = 1
display.OpacityArrayName = ["POINTS", "height"]
reason = images("separate-opacity", min_covered=0, skipping=True)
check(gpu.GetArrayName() == "RTData_and_opacity", "separate opacity array reaches the GPU mapper (%s)" %
      gpu.GetArrayName())
display.UseSeparateOpacityArray = 0

# 2D transfer function with a Y-axis array (5.11 forwards that one to
# vtkMultiBlockVolumeMapper only).
display.UseTransfer2D = 1
display.UseGradientForTransfer2D = 0
display.ColorArray2Name = ["POINTS", "height"]
reason = images("transfer-2d", min_covered=0, skipping=True)
check(mapper.GetTransfer2DYAxisArray() == "height" and gpu.GetTransfer2DYAxisArray() == "height",
      "2D transfer function Y-axis array reaches the GPU mapper (%s, %s)" % (
          mapper.GetTransfer2DYAxisArray(), gpu.GetTransfer2DYAxisArray()))
check(volume_property.GetTransferFunctionMode() == vtk.vtkVolumeProperty.TF_2D, "2D transfer-function mode")
display.UseGradientForTransfer2D = 1
Render(view)
check(gpu.GetTransfer2DYAxisArray() is None, "gradient as Y axis clears the array")
display.UseTransfer2D = 0
images("back-to-1d", skipping=True)

# Composite image data (what 5.11 renders with vtkMultiBlockVolumeMapper
# only): rendered like Volume, without skipping, and said so; mapper-level
# settings follow (composite blend mode here).
from paraview.simple import GroupDatasets, Hide  # noqa: E402
Hide(source, view)
group = GroupDatasets(Input=[Wavelet(WholeExtent=[-20, 0, -20, 20, -20, 20]),
                             Wavelet(WholeExtent=[0, 20, -20, 20, -20, 20])])
composite = pvtest.show_volume(group, view, "RTData")
composite.BlendMode = "Composite"
display, saved = composite, display
images("composite-input")
stats = pvtest.statistics(composite)
check("composite input" in stats["FallbackReason"] and stats["NumberOfPieces"] == 1 and
      stats["SkippingActive"] == 0,
      "composite input reported as %r (%d pieces)" % (stats["FallbackReason"], stats["NumberOfPieces"]))
display = saved
Hide(group, view)

# Every property of ParaView's Volume has the same value in Brick Vertex
# Volume after all these edits (ShareProperties).
compared, differences = pvtest.shared_property_differences(display)
check(not differences, "%d shared properties, differing: %s" % (compared, differences))
print("%d properties of Volume shared, none differs" % compared if not differences else "")

print("%d checks, %d failed" % (len(checked), len(failures)))
bvtest.check(not failures, "not forwarded: %s" % "; ".join(failures))
print("passed")

"""Scenes shared by the Python tests (VTK objects only, no BrickVertex)."""
from vtkmodules.vtkImagingCore import vtkRTAnalyticSource
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer, vtkVolume,
                                         vtkVolumeProperty)
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper


def wavelet_scene(window, mapper=None, blend="composite", shade=True):
    """VTK's wavelet (64^3) volume rendered with `mapper` (default: VTK's GPU
    ray caster) into `window`. Returns (window, mapper)."""
    source = vtkRTAnalyticSource()
    source.SetWholeExtent(-31, 32, -31, 32, -31, 32)
    mapper = mapper or vtkOpenGLGPUVolumeRayCastMapper()
    mapper.SetInputConnection(source.GetOutputPort())
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetSampleDistance(0.5)
    getattr(mapper, "SetBlendModeTo" + {"composite": "Composite", "mip": "MaximumIntensity"}[blend])()

    color = vtkColorTransferFunction()
    color.AddRGBPoint(40, 0.1, 0.2, 0.9)
    color.AddRGBPoint(160, 0.9, 0.8, 0.2)
    color.AddRGBPoint(280, 1.0, 0.2, 0.1)
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(40, 0.0)
    opacity.AddPoint(140, 0.0)
    opacity.AddPoint(200, 0.08)
    opacity.AddPoint(280, 0.3)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    prop.SetShade(shade)

    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(120, 90, 150)
    camera.SetFocalPoint(0.5, 0.5, 0.5)
    renderer.ResetCamera()
    window.AddRenderer(renderer)
    return window, mapper

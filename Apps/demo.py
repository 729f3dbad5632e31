"""BrickVertex demo: renders a generated volume with VTK's GPU ray caster and
writes demo.png."""
import argparse
import sys

import vtk  # noqa: F401
from vtkmodules.vtkImagingCore import vtkRTAnalyticSource
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderWindow, vtkRenderer,
                                         vtkVolume, vtkVolumeProperty, vtkWindowToImageFilter)
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper

parser = argparse.ArgumentParser(description=__doc__)
parser.add_argument("--out", default="demo.png")
args = parser.parse_args()

source = vtkRTAnalyticSource()
source.SetWholeExtent(-63, 64, -63, 64, -63, 64)
mapper = vtkOpenGLGPUVolumeRayCastMapper()
mapper.SetInputConnection(source.GetOutputPort())
opacity = vtkPiecewiseFunction()
opacity.AddPoint(40, 0.0)
opacity.AddPoint(150, 0.0)
opacity.AddPoint(280, 0.3)
color = vtkColorTransferFunction()
color.AddRGBPoint(40, 0.1, 0.2, 0.9)
color.AddRGBPoint(280, 1.0, 0.3, 0.1)
prop = vtkVolumeProperty()
prop.SetScalarOpacity(opacity)
prop.SetColor(color)
prop.ShadeOn()
volume = vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)
renderer = vtkRenderer()
renderer.AddVolume(volume)
renderer.ResetCamera()
window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetSize(512, 512)
window.AddRenderer(renderer)
window.Render()
grab = vtkWindowToImageFilter()
grab.SetInput(window)
writer = vtkPNGWriter()
writer.SetFileName(args.out)
writer.SetInputConnection(grab.GetOutputPort())
writer.Write()
print("wrote %s" % args.out)
sys.exit(0)

// VTK's own vtkOpenGLGPUVolumeRayCastMapper renders a generated volume (VTK's
// wavelet source) on this platform and matches its baseline: the reference
// the project's mapper is compared with elsewhere.
#include "bvTestRendering.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkOpenGLGPUVolumeRayCastMapper.h>
#include <vtkPiecewiseFunction.h>
#include <vtkRTAnalyticSource.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

int TestGPURayCastBaseline(int argc, char* argv[])
{
  vtkNew<vtkRTAnalyticSource> wavelet;
  wavelet->SetWholeExtent(-31, 32, -31, 32, -31, 32);

  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> mapper;
  mapper->SetInputConnection(wavelet->GetOutputPort());
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetSampleDistance(0.5);

  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(40, 0.1, 0.2, 0.9);
  color->AddRGBPoint(160, 0.9, 0.8, 0.2);
  color->AddRGBPoint(280, 1.0, 0.2, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(40, 0.0);
  opacity->AddPoint(140, 0.0);
  opacity->AddPoint(200, 0.08);
  opacity->AddPoint(280, 0.3);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->ShadeOn();

  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->GetActiveCamera()->SetPosition(120, 90, 150);
  renderer->GetActiveCamera()->SetFocalPoint(0.5, 0.5, 0.5);
  renderer->ResetCamera();

  auto window = bvtest::NewRenderWindow(256, 256);
  window->AddRenderer(renderer);
  window->Render();
  return bvtest::RegressionTest(argc, argv, bvtest::Capture(window), "GPURayCastBaseline");
}

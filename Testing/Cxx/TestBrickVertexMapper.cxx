// A regression image of vtkBrickVertexVolumeMapper itself (C++): the
// generated engine with only its metal visible, perspective camera, shading;
// skipping must be active with 0 < visible bricks < bricks.
#include "bvTestRendering.h"

#include "vtkBrickVertexVolumeMapper.h"
#include "vtkSparseVolumeSource.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <iostream>

int TestBrickVertexMapper(int argc, char* argv[])
{
  vtkNew<vtkSparseVolumeSource> engine;
  vtkNew<vtkBrickVertexVolumeMapper> mapper;
  mapper->SetInputConnection(engine->GetOutputPort());
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetSampleDistance(0.5);

  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(180, 0.9, 0.5, 0.2);
  color->AddRGBPoint(250, 1.0, 0.95, 0.8);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.0);
  opacity->AddPoint(180, 0.0);
  opacity->AddPoint(230, 0.6);
  opacity->AddPoint(255, 0.9);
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
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(64, 64, 48);
  camera->SetPosition(260, -110, 210);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCamera();

  auto window = bvtest::NewRenderWindow(256, 256);
  window->AddRenderer(renderer);
  window->Render();
  std::cout << "skipping " << mapper->GetSkippingActive() << ", visible bricks "
            << mapper->GetNumberOfVisibleBricks() << " of " << mapper->GetNumberOfBricks() << "\n";
  if (!mapper->GetSkippingActive() || mapper->GetNumberOfVisibleBricks() <= 0 ||
    mapper->GetNumberOfVisibleBricks() >= mapper->GetNumberOfBricks())
  {
    std::cerr << "ERROR: skipping not really active (" << mapper->GetFallbackReason() << ")\n";
    return 1;
  }
  return bvtest::RegressionTest(argc, argv, bvtest::Capture(window), "BrickVertexMapper");
}

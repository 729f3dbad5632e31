#include "ViewerScene.h"

#include "CameraFraming.h"
#include "VolumeReader.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkBrickVertexVolumeMapper.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkColorTransferFunction.h>
#include <vtkCoordinate.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkImageMapper.h>
#include <vtkIntArray.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace bvviewer
{

namespace
{
void StyleText(vtkTextActor* actor, int size, double x, double y, bool top)
{
  vtkTextProperty* text = actor->GetTextProperty();
  text->SetFontSize(size);
  text->SetFontFamilyToCourier();
  text->SetColor(1.0, 1.0, 1.0);
  text->SetShadow(1);
  text->SetVerticalJustification(top ? VTK_TEXT_TOP : VTK_TEXT_BOTTOM);
  actor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  actor->GetPositionCoordinate()->SetValue(x, y);
  actor->VisibilityOff();
}
} // namespace

//------------------------------------------------------------------------------
ViewerScene::ViewerScene()
  : Mapper(vtkSmartPointer<vtkBrickVertexVolumeMapper>::New())
{
  this->Renderer->SetBackground(0.0, 0.0, 0.0);

  // Reproducible frames: no jitter, no sample distance that follows the
  // frame rate (vtkRenderWindowInteractor's desired update rates).
  this->Mapper->SetAutoAdjustSampleDistances(0);
  this->Mapper->SetUseJittering(0);
  this->Property->SetScalarOpacity(this->Opacity);
  this->Property->SetColor(this->Color);
  this->Property->SetInterpolationTypeToLinear();
  this->Property->ShadeOn();
  this->VolumeProp->SetMapper(this->Mapper);
  this->VolumeProp->SetProperty(this->Property);
  this->Renderer->AddVolume(this->VolumeProp);

  vtkNew<vtkPolyDataMapper> bricksMapper;
  bricksMapper->SetInputData(this->Bricks);
  this->BricksActor->SetMapper(bricksMapper);
  this->BricksActor->GetProperty()->SetColor(1.0, 0.85, 0.1);
  this->BricksActor->GetProperty()->SetLighting(false);
  this->BricksActor->VisibilityOff();
  this->Renderer->AddActor(this->BricksActor);

  this->EntryExitMapper->SetInputData(this->EntryExitColors);
  this->EntryExitMapper->SetColorWindow(255.0);
  this->EntryExitMapper->SetColorLevel(127.5);
  this->EntryExitActor->SetMapper(this->EntryExitMapper);
  this->EntryExitActor->SetPosition(0.0, 0.0);
  this->EntryExitActor->VisibilityOff();
  this->Renderer->AddActor2D(this->EntryExitActor);

  StyleText(this->HUD, 14, 0.01, 0.99, true);
  StyleText(this->Help, 12, 0.01, 0.01, false);
  this->Renderer->AddActor2D(this->HUD);
  this->Renderer->AddActor2D(this->Help);
}

//------------------------------------------------------------------------------
ViewerScene::~ViewerScene() = default;

//------------------------------------------------------------------------------
void ViewerScene::SetRenderWindow(vtkRenderWindow* window)
{
  this->Window = window;
  window->AddRenderer(this->Renderer);
}

//------------------------------------------------------------------------------
void ViewerScene::SetVolume(const Volume& volume, double sampleDistance)
{
  this->Image = volume.Image;
  this->Mapper->SetInputData(volume.Image);
  if (!(sampleDistance > 0.0))
  {
    const double* spacing = volume.Image->GetSpacing();
    sampleDistance = 0.5 * std::min({ spacing[0], spacing[1], spacing[2] });
  }
  this->Mapper->SetSampleDistance(static_cast<float>(sampleDistance));
  this->Pose = volume.Pose;
  this->VolumeProp->SetUserMatrix(volume.Pose);
  this->BricksActor->SetUserMatrix(volume.Pose);
  this->BricksCullCount = -1;
}

//------------------------------------------------------------------------------
vtkBrickVertexVolumeMapper* ViewerScene::GetMapper() const
{
  return this->Mapper;
}

//------------------------------------------------------------------------------
vtkPiecewiseFunction* ViewerScene::GetOpacity() const
{
  return this->Opacity;
}

//------------------------------------------------------------------------------
vtkColorTransferFunction* ViewerScene::GetColor() const
{
  return this->Color;
}

//------------------------------------------------------------------------------
vtkRenderer* ViewerScene::GetRenderer() const
{
  return this->Renderer;
}

//------------------------------------------------------------------------------
vtkCamera* ViewerScene::GetCamera() const
{
  return this->Renderer->GetActiveCamera();
}

//------------------------------------------------------------------------------
bool ViewerScene::SetView(const std::string& name)
{
  struct NamedView
  {
    const char* Name;
    double Direction[3]; // from the focal point towards the camera
    double Up[3];
  };
  static const NamedView views[] = {
    { "iso", { 1.6, -1.1, 1.4 }, { 0, 0, 1 } },
    { "front", { 0, -1, 0 }, { 0, 0, 1 } },
    { "back", { 0, 1, 0 }, { 0, 0, 1 } },
    { "left", { -1, 0, 0 }, { 0, 0, 1 } },
    { "right", { 1, 0, 0 }, { 0, 0, 1 } },
    { "top", { 0, 0, 1 }, { 0, 1, 0 } },
    { "bottom", { 0, 0, -1 }, { 0, 1, 0 } },
  };
  for (const NamedView& view : views)
  {
    if (name == view.Name)
    {
      vtkCamera* camera = this->GetCamera();
      camera->SetViewAngle(30.0);
      camera->ParallelProjectionOff();
      const int* size = this->Window ? this->Window->GetSize() : nullptr;
      const double aspect = size && size[0] > 0 && size[1] > 0 ? double(size[0]) / size[1] : 1.0;
      // The whole box first (the culling frame needs the volume in view),
      // then what the cull keeps.
      std::vector<double> points;
      this->BoxCorners(points);
      CameraFraming::Fit(camera, points, 0.0, view.Direction, view.Up, aspect,
        CameraFraming::DefaultFill);
      this->CameraMoved();
      double radius = 0.0;
      if (this->VisibleBrickCentres(points, radius))
      {
        CameraFraming::Fit(camera, points, radius, view.Direction, view.Up, aspect,
          CameraFraming::DefaultFill);
        this->CameraMoved();
        // Bricks bound what can be visible; a faint haze (noise above the
        // background, soft material at a low opacity) can make the object
        // itself much smaller than they are: re-centre on what the frame shows.
        for (int step = 0; step < 2; ++step)
        {
          double box[4], full[4];
          if (!this->VisibleImageBox(box, full) ||
            !CameraFraming::Refine(camera, box, aspect, CameraFraming::DefaultFill, full))
          {
            break;
          }
          this->CameraMoved();
        }
      }
      this->CameraMoved();
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void ViewerScene::BoxCorners(std::vector<double>& corners) const
{
  double bounds[6];
  this->VolumeProp->GetBounds(bounds);
  corners.clear();
  for (int c = 0; c < 8; ++c)
  {
    corners.push_back(bounds[(c & 1) ? 1 : 0]);
    corners.push_back(bounds[(c & 2) ? 3 : 2]);
    corners.push_back(bounds[(c & 4) ? 5 : 4]);
  }
}

//------------------------------------------------------------------------------
bool ViewerScene::VisibleBrickCentres(std::vector<double>& centres, double& radius)
{
  if (!this->Window || !this->Image)
  {
    return false;
  }
  // A frame that only culls: coarse rays, not swapped to the screen.
  vtkBrickVertexVolumeMapper* mapper = this->Mapper;
  const bool skipping = mapper->GetEmptySpaceSkipping();
  const float imageSampleDistance = mapper->GetImageSampleDistance();
  mapper->SetEmptySpaceSkipping(true);
  mapper->SetImageSampleDistance(8.0f);
  this->Window->SwapBuffersOff();
  this->Window->Render();
  this->Window->SwapBuffersOn();
  mapper->SetImageSampleDistance(imageSampleDistance);
  mapper->SetEmptySpaceSkipping(skipping);

  vtkNew<vtkIntArray> indices;
  if (!mapper->GetSkippingActive() || !mapper->GetVisibleBrickIndices(indices) ||
    indices->GetNumberOfTuples() == 0)
  {
    return false;
  }
  const int brickSize = mapper->GetBrickSize();
  std::vector<int> ijk(indices->GetPointer(0), indices->GetPointer(0) + 3 * indices->GetNumberOfTuples());
  this->KeepSignificant(ijk);
  int lo[3], hi[3];
  CameraFraming::MainRange(ijk, lo, hi);
  int dims[3];
  this->Image->GetDimensions(dims);
  const int* extent = this->Image->GetExtent();
  centres.clear();
  for (size_t b = 0; b + 2 < ijk.size(); b += 3)
  {
    const int* index = &ijk[b];
    if (index[0] < lo[0] || index[0] > hi[0] || index[1] < lo[1] || index[1] > hi[1] ||
      index[2] < lo[2] || index[2] > hi[2])
    {
      continue;
    }
    double centre[3], world[4];
    for (int a = 0; a < 3; ++a)
    {
      const double first = index[a] * brickSize;
      const double last = std::min((index[a] + 1) * brickSize, dims[a] - 1);
      centre[a] = extent[2 * a] + 0.5 * (first + last);
    }
    this->Image->TransformContinuousIndexToPhysicalPoint(centre, world);
    world[3] = 1.0;
    if (this->Pose)
    {
      this->Pose->MultiplyPoint(world, world);
    }
    centres.insert(centres.end(), world, world + 3);
  }
  // Half a brick's diagonal, in world units.
  const double* spacing = this->Image->GetSpacing();
  double scale = 1.0;
  if (this->Pose)
  {
    scale = std::cbrt(std::abs(this->Pose->Determinant()));
  }
  radius = 0.5 * brickSize * scale *
    std::sqrt(spacing[0] * spacing[0] + spacing[1] * spacing[1] + spacing[2] * spacing[2]);
  return !centres.empty();
}

//------------------------------------------------------------------------------
bool ViewerScene::VisibleImageBox(double box[4], double full[4])
{
  if (!this->Window)
  {
    return false;
  }
  // An undisplayed coarse frame without the overlays.
  vtkBrickVertexVolumeMapper* mapper = this->Mapper;
  const float imageSampleDistance = mapper->GetImageSampleDistance();
  const bool hud = this->HUD->GetVisibility() != 0;
  const bool bricks = this->BricksActor->GetVisibility() != 0;
  this->HUD->SetVisibility(false);
  this->BricksActor->SetVisibility(false);
  mapper->SetImageSampleDistance(4.0f);
  this->Window->SwapBuffersOff();
  this->Window->Render();
  const int* size = this->Window->GetSize();
  const int w = size[0], h = size[1];
  vtkNew<vtkUnsignedCharArray> rgb;
  this->Window->GetPixelData(0, 0, w - 1, h - 1, 0, rgb, 0);
  this->Window->SwapBuffersOn();
  mapper->SetImageSampleDistance(imageSampleDistance);
  this->HUD->SetVisibility(hud);
  this->BricksActor->SetVisibility(bricks);
  return rgb->GetNumberOfTuples() == static_cast<vtkIdType>(w) * h &&
    CameraFraming::ImageBox(rgb->GetPointer(0), w, h, box, full);
}

//------------------------------------------------------------------------------
void ViewerScene::KeepSignificant(std::vector<int>& ijk)
{
  vtkDataArray* ranges = this->Mapper->GetBrickRanges();
  int grid[3];
  this->Mapper->GetBrickGrid(grid);
  vtkDataArray* scalars = this->Image->GetPointData()->GetScalars();
  if (!(this->SignificantOpacity > 0.0) || !ranges || !scalars ||
    ranges->GetNumberOfTuples() != static_cast<vtkIdType>(grid[0]) * grid[1] * grid[2])
  {
    return;
  }
  // The values whose opacity reaches the threshold: [first, last] (the
  // viewer's windows are single intervals).
  double range[2];
  scalars->GetRange(range, 0);
  const int samples = 1024;
  double first = 0.0, last = -1.0;
  for (int i = 0; i <= samples; ++i)
  {
    const double v = range[0] + (range[1] - range[0]) * i / samples;
    if (this->Opacity->GetValue(v) >= this->SignificantOpacity)
    {
      if (last < first)
      {
        first = v;
      }
      last = v;
    }
  }
  if (last < first)
  {
    return;
  }
  std::vector<int> kept;
  for (size_t b = 0; b + 2 < ijk.size(); b += 3)
  {
    const vtkIdType id = ijk[b] + static_cast<vtkIdType>(grid[0]) * (ijk[b + 1] + static_cast<vtkIdType>(grid[1]) * ijk[b + 2]);
    if (id >= 0 && id < ranges->GetNumberOfTuples() && ranges->GetComponent(id, 1) >= first &&
      ranges->GetComponent(id, 0) <= last)
    {
      kept.insert(kept.end(), ijk.begin() + b, ijk.begin() + b + 3);
    }
  }
  if (!kept.empty())
  {
    ijk.swap(kept);
  }
}

//------------------------------------------------------------------------------
void ViewerScene::CameraMoved()
{
  this->GetCamera()->OrthogonalizeViewUp();
  this->Renderer->ResetCameraClippingRange();
}

//------------------------------------------------------------------------------
void ViewerScene::Pan(double dx, double dy)
{
  vtkCamera* camera = this->GetCamera();
  double position[3], focal[3], up[3], direction[3], right[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  camera->GetViewUp(up);
  camera->GetDirectionOfProjection(direction);
  vtkMath::Cross(direction, up, right);
  vtkMath::Normalize(right);
  const double height = camera->GetParallelProjection()
    ? 2.0 * camera->GetParallelScale()
    : 2.0 * camera->GetDistance() * std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle() / 2));
  // The scene moves by (dx, dy): the camera moves the other way.
  for (int i = 0; i < 3; ++i)
  {
    const double shift = -(dx * right[i] + dy * up[i]) * height;
    position[i] += shift;
    focal[i] += shift;
  }
  camera->SetPosition(position);
  camera->SetFocalPoint(focal);
  this->CameraMoved();
}

//------------------------------------------------------------------------------
const char* ViewerScene::ViewName(EntryExitView view)
{
  switch (view)
  {
    case EntryExitView::Entry:
      return "entry";
    case EntryExitView::Exit:
      return "exit";
    default:
      return "volume";
  }
}

//------------------------------------------------------------------------------
void ViewerScene::SetEntryExitView(EntryExitView view)
{
  this->View = view;
  if (view == EntryExitView::Off)
  {
    this->EntryExitNote.clear();
  }
}

//------------------------------------------------------------------------------
void ViewerScene::SetShowBricks(bool show)
{
  this->ShowBricks = show;
  this->BricksCullCount = -1;
  this->BricksActor->SetVisibility(false);
}

//------------------------------------------------------------------------------
void ViewerScene::SetHUDText(bool show, const std::string& text)
{
  this->HUD->SetInput(text.c_str());
  this->HUD->SetVisibility(show && !text.empty());
}

//------------------------------------------------------------------------------
void ViewerScene::SetHelpText(bool show, const std::string& text)
{
  this->Help->SetInput(text.c_str());
  this->Help->SetVisibility(show && !text.empty());
}

//------------------------------------------------------------------------------
double ViewerScene::Render()
{
  const bool entryExit = this->View != EntryExitView::Off;
  this->VolumeProp->SetVisibility(true);
  this->EntryExitActor->SetVisibility(false);
  if (entryExit)
  {
    this->Window->SwapBuffersOff(); // the entry/exit colours replace this pass
  }
  const auto start = std::chrono::steady_clock::now();
  this->Window->Render();
  this->Window->WaitForCompletion();
  const double ms =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  this->Window->SwapBuffersOn();

  bool again = entryExit;
  if (this->UpdateBrickWireframe())
  {
    again = true;
  }
  if (entryExit && this->UpdateEntryExit())
  {
    this->VolumeProp->SetVisibility(false);
    this->EntryExitActor->SetVisibility(true);
  }
  if (again)
  {
    this->Window->Render();
  }
  this->VolumeProp->SetVisibility(true);
  return ms;
}

//------------------------------------------------------------------------------
bool ViewerScene::UpdateBrickWireframe()
{
  const bool show = this->ShowBricks && this->Mapper->GetEmptySpaceSkipping();
  const bool wasShown = this->BricksActor->GetVisibility() != 0;
  if (!show)
  {
    this->BricksActor->SetVisibility(false);
    return wasShown;
  }
  const int culls = this->Mapper->GetCullCount();
  const int brickSize = this->Mapper->GetBrickSize();
  if (culls == this->BricksCullCount && brickSize == this->BricksBrickSize && wasShown)
  {
    return false;
  }
  this->BricksCullCount = culls;
  this->BricksBrickSize = brickSize;
  vtkNew<vtkIntArray> indices;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  if (this->Image && this->Mapper->GetVisibleBrickIndices(indices))
  {
    int dims[3];
    this->Image->GetDimensions(dims);
    const int* extent = this->Image->GetExtent();
    static const int edges[12][2] = { { 0, 1 }, { 2, 3 }, { 4, 5 }, { 6, 7 }, { 0, 2 }, { 1, 3 },
      { 4, 6 }, { 5, 7 }, { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 } };
    for (vtkIdType b = 0; b < indices->GetNumberOfTuples(); ++b)
    {
      int lo[3], hi[3];
      for (int a = 0; a < 3; ++a)
      {
        const int index = indices->GetTypedComponent(b, a);
        lo[a] = extent[2 * a] + index * brickSize;
        hi[a] = extent[2 * a] + std::min((index + 1) * brickSize, dims[a] - 1);
      }
      vtkIdType corner[8];
      for (int c = 0; c < 8; ++c)
      {
        const int ijk[3] = { (c & 1) ? hi[0] : lo[0], (c & 2) ? hi[1] : lo[1],
          (c & 4) ? hi[2] : lo[2] };
        double xyz[3];
        this->Image->TransformIndexToPhysicalPoint(ijk, xyz);
        corner[c] = points->InsertNextPoint(xyz);
      }
      for (const auto& edge : edges)
      {
        const vtkIdType line[2] = { corner[edge[0]], corner[edge[1]] };
        lines->InsertNextCell(2, line);
      }
    }
  }
  this->Bricks->SetPoints(points);
  this->Bricks->SetLines(lines);
  this->Bricks->Modified();
  this->BricksActor->SetVisibility(points->GetNumberOfPoints() > 0);
  return true;
}

//------------------------------------------------------------------------------
bool ViewerScene::UpdateEntryExit()
{
  this->EntryExitFloats.clear();
  this->EntryExitSize[0] = this->EntryExitSize[1] = 0;
  vtkNew<vtkImageData> positions;
  if (!this->Mapper->GetSkippingActive())
  {
    const char* reason = this->Mapper->GetFallbackReason();
    this->EntryExitNote = std::string("no entry/exit positions: ") +
      (reason && *reason ? reason : "skipping is not active");
    return false;
  }
  if (!this->Mapper->GetEntryExitImage(positions))
  {
    this->EntryExitNote = "no entry/exit positions to show";
    return false;
  }
  this->EntryExitNote.clear();
  int dims[3];
  positions->GetDimensions(dims);
  vtkDataArray* array =
    positions->GetPointData()->GetArray(this->View == EntryExitView::Entry ? "Entry" : "Exit");
  double bounds[6];
  this->VolumeProp->GetBounds(bounds);
  const size_t n = static_cast<size_t>(dims[0]) * dims[1];
  this->EntryExitColors->SetDimensions(dims[0], dims[1], 1);
  this->EntryExitColors->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* rgb = static_cast<unsigned char*>(this->EntryExitColors->GetScalarPointer());
  this->EntryExitFloats.resize(4 * n);
  for (size_t i = 0; i < n; ++i)
  {
    double p[3];
    array->GetTuple(static_cast<vtkIdType>(i), p);
    const bool covered = !std::isnan(p[0]);
    for (int c = 0; c < 3; ++c)
    {
      const double extent = bounds[2 * c + 1] - bounds[2 * c];
      const double t = covered && extent > 0 ? (p[c] - bounds[2 * c]) / extent : 0.0;
      rgb[3 * i + c] =
        static_cast<unsigned char>(std::lround(255.0 * std::min(std::max(t, 0.0), 1.0)));
      this->EntryExitFloats[4 * i + c] = static_cast<float>(p[c]);
    }
    this->EntryExitFloats[4 * i + 3] = covered ? 1.0f : 0.0f;
  }
  this->EntryExitColors->Modified();
  this->EntryExitSize[0] = dims[0];
  this->EntryExitSize[1] = dims[1];
  return true;
}

//------------------------------------------------------------------------------
bool ViewerScene::GetEntryExitPixels(int& width, int& height, std::vector<float>& rgba) const
{
  if (this->View == EntryExitView::Off || this->EntryExitFloats.empty())
  {
    return false;
  }
  width = this->EntryExitSize[0];
  height = this->EntryExitSize[1];
  rgba = this->EntryExitFloats;
  return true;
}

} // namespace bvviewer

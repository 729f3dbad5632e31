#include "vtkBrickVertexVolumeMapper.h"

#include "vtkBrickCuller.h"
#include "vtkBrickEntryExitRenderer.h"
#include "vtkBrickRangeBuilder.h"
#include "vtkBrickRayCastPass.h"
#include "vtkBrickScalarMapping.h"
#include "vtkBrickVisibilityTable.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiVolume.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkVolumeInputHelper.h"
#include "vtkVolumeTexture.h"
#include "vtkWeakPointer.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkBrickVertexVolumeMapper);

//------------------------------------------------------------------------------
// What the cached pieces were built from, and the observers that flag edits.
struct vtkBrickVertexVolumeMapper::Internals
{
  // Brick ranges: rebuilt when any of these change.
  vtkWeakPointer<vtkDataArray> Scalars;
  vtkMTimeType ScalarsMTime = 0;
  vtkMTimeType InputMTime = 0;
  int Dimensions[3] = { 0, 0, 0 };
  int BrickSize = 0;
  bool GPUBricksValid = false;
  int BricksVersion = 0;

  // Cull: re-run when any of these change (or an observer fired).
  vtkWeakPointer<vtkPiecewiseFunction> Opacity;
  vtkMTimeType OpacityMTime = 0;
  double ScalarRange[2] = { 0.0, 0.0 };
  int Interpolation = -1;
  int RangeType = -1;
  int CulledBricksVersion = -1;
  bool CullDirty = true;     // the observed opacity function was edited
  bool PropertyDirty = true; // the observed property was edited

  // Observed objects: the property (to follow a replaced opacity function at
  // once) and its opacity function (editing its points fires no event on the
  // property). Both are backed by the modification-time comparison above.
  vtkWeakPointer<vtkVolumeProperty> ObservedProperty;
  unsigned long PropertyTag = 0;
  vtkWeakPointer<vtkPiecewiseFunction> ObservedOpacity;
  unsigned long OpacityTag = 0;
  vtkNew<vtkCallbackCommand> PropertyEdited;
  vtkNew<vtkCallbackCommand> OpacityEdited;

  // The last skipping frame, for GetEntryExitImage().
  vtkNew<vtkMatrix4x4> WindowToWorld; // NDC -> world
  int GridSize[2] = { 0, 0 };

  Internals()
  {
    this->PropertyEdited->SetClientData(this);
    this->PropertyEdited->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      static_cast<Internals*>(self)->PropertyDirty = true;
    });
    this->OpacityEdited->SetClientData(this);
    this->OpacityEdited->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      static_cast<Internals*>(self)->CullDirty = true;
    });
  }

  ~Internals()
  {
    this->ObserveOpacity(nullptr);
    this->ObserveProperty(nullptr);
  }

  void ObserveProperty(vtkVolumeProperty* property)
  {
    if (property == this->ObservedProperty)
    {
      return;
    }
    if (this->ObservedProperty)
    {
      this->ObservedProperty->RemoveObserver(this->PropertyTag);
    }
    this->ObservedProperty = property;
    if (property)
    {
      this->PropertyTag = property->AddObserver(vtkCommand::ModifiedEvent, this->PropertyEdited);
    }
  }

  void ObserveOpacity(vtkPiecewiseFunction* opacity)
  {
    if (opacity == this->ObservedOpacity)
    {
      return;
    }
    if (this->ObservedOpacity)
    {
      this->ObservedOpacity->RemoveObserver(this->OpacityTag);
    }
    this->ObservedOpacity = opacity;
    if (opacity)
    {
      this->OpacityTag = opacity->AddObserver(vtkCommand::ModifiedEvent, this->OpacityEdited);
    }
    this->CullDirty = true;
  }
};

namespace
{
const char* BlendModeName(int mode)
{
  switch (mode)
  {
    case vtkVolumeMapper::COMPOSITE_BLEND:
      return "composite";
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      return "maximum intensity";
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      return "minimum intensity";
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
      return "average intensity";
    case vtkVolumeMapper::ADDITIVE_BLEND:
      return "additive";
    case vtkVolumeMapper::ISOSURFACE_BLEND:
      return "isosurface";
    case vtkVolumeMapper::SLICE_BLEND:
      return "slice";
    default:
      return "unknown";
  }
}

// Point index (of the transformed input, extent starting at 0) to dataset
// coordinates: origin + direction * diag(spacing) * ijk.
void IndexToDataset(vtkImageData* image, vtkMatrix4x4* m)
{
  const double* origin = image->GetOrigin();
  const double* spacing = image->GetSpacing();
  const int* extent = image->GetExtent();
  const double* d = image->GetDirectionMatrix()->GetData();
  m->Identity();
  for (int r = 0; r < 3; ++r)
  {
    double t = origin[r];
    for (int c = 0; c < 3; ++c)
    {
      m->SetElement(r, c, d[3 * r + c] * spacing[c]);
      t += d[3 * r + c] * spacing[c] * extent[2 * c];
    }
    m->SetElement(r, 3, t);
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkBrickVertexVolumeMapper::vtkBrickVertexVolumeMapper()
  : Internal(new Internals)
{
  this->RangeBuilder = vtkSmartPointer<vtkBrickRangeBuilder>::New();
  this->ScalarMapping = vtkSmartPointer<vtkBrickScalarMapping>::New();
  this->VisibilityTable = vtkSmartPointer<vtkBrickVisibilityTable>::New();
  this->Culler = vtkSmartPointer<vtkBrickCuller>::New();
  this->EntryExit = vtkSmartPointer<vtkBrickEntryExitRenderer>::New();
  this->RayCastPass = vtkSmartPointer<vtkBrickRayCastPass>::New();
  this->RayCastPass->SetOwner(this);
}

//------------------------------------------------------------------------------
vtkBrickVertexVolumeMapper::~vtkBrickVertexVolumeMapper() = default;

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeMapper::SetBrickSize(int size)
{
  int value = size;
  if (size < 0)
  {
    vtkWarningMacro("BrickSize " << size << " is negative; using automatic (0).");
    value = 0;
  }
  else if (size > MaximumBrickSize)
  {
    vtkWarningMacro("BrickSize " << size << " is larger than " << MaximumBrickSize
                                 << "; using " << MaximumBrickSize << ".");
    value = MaximumBrickSize;
  }
  if (value != this->RequestedBrickSize)
  {
    this->RequestedBrickSize = value;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkBrickVertexVolumeMapper::GetBrickSize() const
{
  return this->RequestedBrickSize > 0 ? this->RequestedBrickSize : DefaultAutomaticBrickSize;
}

//------------------------------------------------------------------------------
int vtkBrickVertexVolumeMapper::GetNumberOfBricks() const
{
  vtkDataArray* ranges = this->RangeBuilder->GetRanges();
  return ranges ? static_cast<int>(ranges->GetNumberOfTuples()) : 0;
}

//------------------------------------------------------------------------------
int vtkBrickVertexVolumeMapper::GetNumberOfVisibleBricks()
{
  return this->Culler->GetNumberOfVisibleBricks();
}

//------------------------------------------------------------------------------
vtkDataArray* vtkBrickVertexVolumeMapper::GetBrickRanges()
{
  return this->RangeBuilder->GetRanges();
}

//------------------------------------------------------------------------------
double vtkBrickVertexVolumeMapper::GetLastBrickBuildTime() const
{
  return this->RangeBuilder->GetLastBuildTime();
}

//------------------------------------------------------------------------------
double vtkBrickVertexVolumeMapper::GetLastCullTime() const
{
  return this->Culler->GetLastCullTime();
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeMapper::SetFallback(const std::string& reason)
{
  this->SkippingActive = reason.empty();
  if (reason != this->FallbackReason)
  {
    if (!reason.empty())
    {
      vtkDebugMacro("Rendering without empty-space skipping: " << reason << ".");
    }
    this->FallbackReason = reason;
  }
}

//------------------------------------------------------------------------------
std::string vtkBrickVertexVolumeMapper::CheckSkippingSupport(vtkRenderer* ren, vtkVolume* vol)
{
  if (!this->EmptySpaceSkipping)
  {
    return "empty-space skipping is off";
  }
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!window)
  {
    return "not an OpenGL render window";
  }
  // Transform feedback drawn with glDrawTransformFeedback (GL 4.0 or
  // ARB_transform_feedback2), geometry shaders and depth clamping (GL 3.2).
  if (!(GLEW_VERSION_4_0 || (GLEW_VERSION_3_2 && GLEW_ARB_transform_feedback2)))
  {
    static bool warned = false;
    if (!warned)
    {
      vtkWarningMacro("This OpenGL context lacks transform feedback 2 or geometry shaders; "
                      "rendering without empty-space skipping.");
      warned = true;
    }
    return "OpenGL context without transform feedback 2 / geometry shaders";
  }
  if (vtkMultiVolume::SafeDownCast(vol) || this->GetInputCount() != 1)
  {
    return "several inputs (vtkMultiVolume)";
  }
  if (this->GetBlendMode() != vtkVolumeMapper::COMPOSITE_BLEND)
  {
    return std::string("blend mode ") + BlendModeName(this->GetBlendMode()) +
      " has no exact skipping rule yet";
  }
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetTransformedInput(0));
  if (!input)
  {
    return "input is not vtkImageData";
  }
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(input, this->ScalarMode,
    this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  if (!scalars)
  {
    return "no scalars";
  }
  if (cellFlag != 0)
  {
    return "cell scalars";
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    return "multi-component scalars";
  }
  vtkVolumeProperty* property = vol->GetProperty();
  if (property->GetTransferFunctionMode() != vtkVolumeProperty::TF_1D)
  {
    return "2D transfer function";
  }
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  if (!opacity || opacity->GetSize() < 1)
  {
    return "empty opacity function";
  }
  if (this->RenderToImage)
  {
    return "RenderToImage";
  }
  if (this->UseDepthPass)
  {
    return "UseDepthPass";
  }
  if (this->MaskInput)
  {
    return "mask input";
  }
  if (this->Cropping)
  {
    return "cropping";
  }
  if (this->ClippingPlanes && this->ClippingPlanes->GetNumberOfItems() > 0)
  {
    return "clipping planes";
  }
  if (this->VolumetricScatteringBlending > 0.0)
  {
    return "volumetric scattering";
  }
  bool partitioned = this->Partitioned;
  if (!this->AssembledInputs.empty() && this->AssembledInputs.begin()->second.Texture)
  {
    const auto& parts = this->AssembledInputs.begin()->second.Texture->GetPartitions();
    partitioned = partitioned || parts[0] > 1 || parts[1] > 1 || parts[2] > 1;
  }
  if (partitioned)
  {
    return "partitioned volume";
  }
  if (ren->GetSelector())
  {
    return "hardware selection";
  }
  if (input->GetPointGhostArray() || input->GetCellGhostArray())
  {
    return "blanked points or cells";
  }
  return std::string();
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeMapper::UpdateBricks(
  vtkOpenGLRenderWindow* window, vtkImageData* input, vtkDataArray* scalars)
{
  Internals& in = *this->Internal;
  int dims[3];
  input->GetDimensions(dims);
  const int brickSize = this->GetBrickSize();
  const bool stale = !this->RangeBuilder->GetRanges() || scalars != in.Scalars ||
    scalars->GetMTime() != in.ScalarsMTime || input->GetMTime() != in.InputMTime ||
    brickSize != in.BrickSize || !std::equal(dims, dims + 3, in.Dimensions);
  if (stale)
  {
    this->RangeBuilder->SetBrickSize(brickSize);
    if (!this->RangeBuilder->Build(scalars, dims))
    {
      return false;
    }
    ++this->BrickBuildCount;
    in.Scalars = scalars;
    in.ScalarsMTime = scalars->GetMTime();
    in.InputMTime = input->GetMTime();
    in.BrickSize = brickSize;
    std::copy(dims, dims + 3, in.Dimensions);
    in.GPUBricksValid = false;
  }
  if (!in.GPUBricksValid)
  {
    double range[2];
    scalars->GetFiniteRange(range, 0);
    if (!this->ScalarMapping->Configure(scalars->GetDataType(), range))
    {
      return false;
    }
    if (!this->Culler->UploadBricks(window, this->RangeBuilder->GetRanges(),
          this->RangeBuilder->GetBrickGrid(), 0, this->ScalarMapping))
    {
      return false;
    }
    in.GPUBricksValid = true;
    ++in.BricksVersion;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeMapper::UpdateCull(vtkOpenGLRenderWindow* window, vtkVolume* vol)
{
  Internals& in = *this->Internal;
  vtkVolumeProperty* property = vol->GetProperty();
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  if (in.PropertyDirty || property != in.ObservedProperty)
  {
    // A property edit may have replaced the opacity function: follow it.
    in.ObserveProperty(property);
    in.ObserveOpacity(opacity);
    in.PropertyDirty = false;
  }

  const double* range = this->ScalarMapping->GetScalarRange();
  const int interpolation = property->GetInterpolationType();
  const bool changed = in.CullDirty || opacity != in.Opacity ||
    opacity->GetMTime() != in.OpacityMTime || range[0] != in.ScalarRange[0] ||
    range[1] != in.ScalarRange[1] || interpolation != in.Interpolation ||
    this->ScalarOpacityRangeType != in.RangeType || in.CulledBricksVersion != in.BricksVersion ||
    !this->Culler->HasCulled();
  if (!changed)
  {
    return true;
  }
  if (!this->VisibilityTable->Build(opacity, range,
        this->ScalarOpacityRangeType == vtkGPUVolumeRayCastMapper::NATIVE,
        interpolation == VTK_LINEAR_INTERPOLATION,
        vtkTextureObject::GetMaximumTextureSize(window)))
  {
    return false;
  }
  if (!this->Culler->Cull(window, this->VisibilityTable))
  {
    return false;
  }
  ++this->CullCount;
  in.Opacity = opacity;
  in.OpacityMTime = opacity->GetMTime();
  in.ScalarRange[0] = range[0];
  in.ScalarRange[1] = range[1];
  in.Interpolation = interpolation;
  in.RangeType = this->ScalarOpacityRangeType;
  in.CulledBricksVersion = in.BricksVersion;
  in.CullDirty = false;
  return true;
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeMapper::CameraInsideVisibleBrick(
  vtkRenderer* ren, vtkMatrix4x4* indexToWorld)
{
  vtkCamera* camera = ren->GetActiveCamera();
  if (camera->GetParallelProjection())
  {
    // Parallel rays all start at the near plane; faces behind it are
    // depth-clamped to it.
    return false;
  }
  vtkNew<vtkMatrix4x4> worldToIndex;
  vtkMatrix4x4::Invert(indexToWorld, worldToIndex);
  const double* eye = camera->GetPosition();
  double p[4] = { eye[0], eye[1], eye[2], 1.0 };
  worldToIndex->MultiplyPoint(p, p);
  const int* grid = this->RangeBuilder->GetBrickGrid();
  const int* dims = this->Internal->Dimensions;
  const int size = this->Internal->BrickSize;
  vtkDataArray* ranges = this->RangeBuilder->GetRanges();
  // Bricks whose grown cube (vtkBrickEntryExitRenderer::CubeMargin) may
  // contain the eye, with half a voxel to spare.
  const double reach = vtkBrickEntryExitRenderer::CubeMargin + 0.5;
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    const double first = std::floor((p[a] / p[3] - reach) / size);
    const double last = std::floor((p[a] / p[3] + reach) / size);
    if (last < 0 || first > grid[a] - 1 || p[a] / p[3] > dims[a] - 1 + reach)
    {
      return false;
    }
    lo[a] = static_cast<int>(std::max(first, 0.0));
    hi[a] = static_cast<int>(std::min(last, grid[a] - 1.0));
  }
  for (int k = lo[2]; k <= hi[2]; ++k)
  {
    for (int j = lo[1]; j <= hi[1]; ++j)
    {
      for (int i = lo[0]; i <= hi[0]; ++i)
      {
        const vtkIdType b = (static_cast<vtkIdType>(k) * grid[1] + j) * grid[0] + i;
        if (this->VisibilityTable->IsRangeVisible(this->ScalarMapping->Map(ranges->GetComponent(b, 0)),
              this->ScalarMapping->Map(ranges->GetComponent(b, 1))))
        {
          return true;
        }
      }
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeMapper::GPURender(vtkRenderer* ren, vtkVolume* vol)
{
  std::string reason = this->CheckSkippingSupport(ren, vol);
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetTransformedInput(0));
  if (reason.empty())
  {
    window->MakeCurrent();
    int cellFlag = 0;
    vtkDataArray* scalars = vtkAbstractMapper::GetScalars(input, this->ScalarMode,
      this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
    if (!this->UpdateBricks(window, input, scalars))
    {
      reason = "brick ranges unavailable";
    }
    else if (!this->UpdateCull(window, vol))
    {
      reason = "cull unavailable";
    }
  }

  // Every brick visible: nothing can be skipped, so no per-frame work (the
  // pass stays attached with its code switched off by a uniform, so that an
  // opacity edit in and out of this state does not rebuild VTK's shader).
  const bool nothingToSkip =
    reason.empty() && this->Culler->GetNumberOfVisibleBricks() == this->Culler->GetNumberOfBricks();
  this->RayCastPass->SetSkipping(!nothingToSkip);

  // The ray grid: the viewport VTK will read, divided by ImageSampleDistance
  // exactly as the superclass divides it.
  int viewport[4] = { 0, 0, 0, 0 };
  if (reason.empty() && !nothingToSkip)
  {
    window->GetState()->vtkglGetIntegerv(GL_VIEWPORT, viewport);
    int gridSize[2] = { viewport[2], viewport[3] };
    if (this->ImageSampleDistance != 1.f)
    {
      gridSize[0] = static_cast<int>(gridSize[0] / this->ImageSampleDistance);
      gridSize[1] = static_cast<int>(gridSize[1] / this->ImageSampleDistance);
    }

    vtkNew<vtkMatrix4x4> indexToWorld, volumeMatrix, worldToClip;
    IndexToDataset(input, indexToWorld);
    vol->GetModelToWorldMatrix(volumeMatrix);
    vtkMatrix4x4::Multiply4x4(volumeMatrix, indexToWorld, indexToWorld);
    worldToClip->DeepCopy(
      ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1));
    vtkNew<vtkMatrix4x4> indexToClip;
    vtkMatrix4x4::Multiply4x4(worldToClip, indexToWorld, indexToClip);

    if (!this->EntryExit->Render(window, this->Culler, indexToClip, this->Internal->BrickSize,
          this->Internal->Dimensions, gridSize[0], gridSize[1]))
    {
      reason = "entry/exit rendering unavailable";
    }
    else
    {
      vtkMatrix4x4::Invert(worldToClip, this->Internal->WindowToWorld);
      this->Internal->GridSize[0] = gridSize[0];
      this->Internal->GridSize[1] = gridSize[1];
      this->RayCastPass->SetDepthTextures(
        this->EntryExit->GetEntryTexture(), this->EntryExit->GetExitTexture());
      this->RayCastPass->SetEntryFromRayStart(this->CameraInsideVisibleBrick(ren, indexToWorld));
    }
  }

  this->SetFallback(reason.empty() && nothingToSkip ? "every brick is visible: nothing to skip"
                                                     : reason);
  if (!reason.empty())
  {
    this->Superclass::GPURender(ren, vol);
    return;
  }

  // Attach the pass for this render only, first in the list (VTK sizes its
  // ImageSampleDistance framebuffer by the last pass, e.g. depth peeling's).
  vtkInformation* keys = vol->GetPropertyKeys();
  if (!keys)
  {
    vtkNew<vtkInformation> newKeys;
    vol->SetPropertyKeys(newKeys);
    keys = newKeys;
  }
  std::vector<vtkObjectBase*> others;
  const int count = keys->Length(vtkOpenGLRenderPass::RenderPasses());
  for (int i = 0; i < count; ++i)
  {
    others.push_back(keys->Get(vtkOpenGLRenderPass::RenderPasses(), i));
    others.back()->Register(this);
  }
  keys->Remove(vtkOpenGLRenderPass::RenderPasses());
  keys->Append(vtkOpenGLRenderPass::RenderPasses(), this->RayCastPass);
  for (vtkObjectBase* pass : others)
  {
    keys->Append(vtkOpenGLRenderPass::RenderPasses(), pass);
    pass->UnRegister(this);
  }

  this->Superclass::GPURender(ren, vol);

  this->RayCastPass->DeactivateTextures();
  keys->Remove(vtkOpenGLRenderPass::RenderPasses(), this->RayCastPass);
  if (keys->Length(vtkOpenGLRenderPass::RenderPasses()) == 0)
  {
    keys->Remove(vtkOpenGLRenderPass::RenderPasses());
  }
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeMapper::GetEntryExitImage(vtkImageData* output)
{
  vtkTextureObject* entry = this->EntryExit->GetEntryTexture();
  vtkTextureObject* exit = this->EntryExit->GetExitTexture();
  const int* size = this->Internal->GridSize;
  if (!output || !entry || !exit || size[0] < 1 || size[1] < 1)
  {
    return false;
  }
  entry->GetContext()->MakeCurrent();
  const size_t n = static_cast<size_t>(size[0]) * size[1];
  std::vector<float> depths[2] = { std::vector<float>(n), std::vector<float>(n) };
  vtkTextureObject* textures[2] = { entry, exit };
  for (int t = 0; t < 2; ++t)
  {
    textures[t]->Activate();
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RED, GL_FLOAT, depths[t].data());
    textures[t]->Deactivate();
  }

  output->SetDimensions(size[0], size[1], 1);
  vtkNew<vtkFloatArray> positions[2], windowDepths;
  const char* names[2] = { "Entry", "Exit" };
  windowDepths->SetName("Depths");
  windowDepths->SetNumberOfComponents(2);
  windowDepths->SetNumberOfTuples(static_cast<vtkIdType>(n));
  for (int t = 0; t < 2; ++t)
  {
    positions[t]->SetName(names[t]);
    positions[t]->SetNumberOfComponents(3);
    positions[t]->SetNumberOfTuples(static_cast<vtkIdType>(n));
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int y = 0; y < size[1]; ++y)
  {
    for (int x = 0; x < size[0]; ++x)
    {
      const vtkIdType i = static_cast<vtkIdType>(y) * size[0] + x;
      const bool covered = depths[1][i] >= 0.0f;
      for (int t = 0; t < 2; ++t)
      {
        windowDepths->SetTypedComponent(i, t, depths[t][i]);
        double p[4] = { 2.0 * (x + 0.5) / size[0] - 1.0, 2.0 * (y + 0.5) / size[1] - 1.0,
          2.0 * depths[t][i] - 1.0, 1.0 };
        this->Internal->WindowToWorld->MultiplyPoint(p, p);
        for (int c = 0; c < 3; ++c)
        {
          positions[t]->SetTypedComponent(i, c, covered ? static_cast<float>(p[c] / p[3]) : nan);
        }
      }
    }
  }
  output->GetPointData()->Initialize();
  output->GetPointData()->AddArray(positions[0]);
  output->GetPointData()->AddArray(positions[1]);
  output->GetPointData()->AddArray(windowDepths);
  return true;
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeMapper::GetVisibleBrickIndices(vtkIntArray* indices)
{
  const int count = this->Culler->GetNumberOfVisibleBricks();
  if (!indices || count < 0)
  {
    return false;
  }
  indices->SetNumberOfComponents(3);
  indices->SetNumberOfTuples(count);
  return this->Culler->ReadVisibleBricks(indices->GetPointer(0), count);
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeMapper::GetBrickGrid(int grid[3])
{
  std::copy(this->RangeBuilder->GetBrickGrid(), this->RangeBuilder->GetBrickGrid() + 3, grid);
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeMapper::SetRayCastControl(int control)
{
  this->RayCastPass->SetControl(std::min(std::max(control, 0), 3));
}

//------------------------------------------------------------------------------
int vtkBrickVertexVolumeMapper::GetRayCastControl()
{
  return this->RayCastPass->GetControl();
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeMapper::SetPartitions(unsigned short x, unsigned short y, unsigned short z)
{
  this->Partitioned = x > 1 || y > 1 || z > 1;
  this->Superclass::SetPartitions(x, y, z);
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Culler->ReleaseGraphicsResources(window);
  this->EntryExit->ReleaseGraphicsResources(window);
  this->RayCastPass->SetDepthTextures(nullptr, nullptr);
  this->Internal->GPUBricksValid = false;
  this->Internal->CullDirty = true;
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BrickSize: " << this->GetBrickSize()
     << (this->GetAutomaticBrickSize() ? " (automatic)" : "") << "\n";
  os << indent << "EmptySpaceSkipping: " << (this->EmptySpaceSkipping ? "On" : "Off") << "\n";
  os << indent << "SkippingActive: " << (this->SkippingActive ? "yes" : "no") << "\n";
  os << indent << "FallbackReason: "
     << (this->FallbackReason.empty() ? "(none)" : this->FallbackReason) << "\n";
  os << indent << "NumberOfBricks: " << this->GetNumberOfBricks() << "\n";
  os << indent << "BrickBuildCount: " << this->BrickBuildCount << "\n";
  os << indent << "CullCount: " << this->CullCount << "\n";
  os << indent << "LastBrickBuildTime: " << this->GetLastBrickBuildTime() << " ms\n";
  os << indent << "LastCullTime: " << this->GetLastCullTime() << " ms\n";
  os << indent << "RangeBuilder:\n";
  this->RangeBuilder->PrintSelf(os, indent.GetNextIndent());
  os << indent << "VisibilityTable:\n";
  this->VisibilityTable->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Culler:\n";
  this->Culler->PrintSelf(os, indent.GetNextIndent());
}

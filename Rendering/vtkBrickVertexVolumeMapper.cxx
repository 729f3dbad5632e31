#include "vtkBrickVertexVolumeMapper.h"

#include "vtkBrickClassifier.h"
#include "vtkBrickCostCache.h"
#include "vtkBrickCostExplorer.h"
#include "vtkBrickCuller.h"
#include "vtkBrickFrameTimer.h"
#include "vtkBrickEntryExitRenderer.h"
#include "vtkBrickCostModel.h"
#include "vtkBrickGPUMemory.h"
#include "vtkBrickRangeBuilder.h"
#include "vtkBrickRangePyramid.h"
#include "vtkBrickRayCastPass.h"
#include "vtkBrickRayTermination.h"
#include "vtkBrickSampleCounter.h"
#include "vtkBrickScalarMapping.h"
#include "vtkBrickSkippingPolicy.h"
#include "vtkBrickVisibilityCensus.h"
#include "vtkBrickVisibilityTable.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseVectorKey.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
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
#include "vtkSMPTools.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkVolumeInputHelper.h"
#include "vtkVolumeTexture.h"
#include "vtkWeakPointer.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <iomanip>
#include <limits>
#include <set>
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
  int Dimensions[3] = { 0, 0, 0 }; // point dimensions
  int FinestBrickSize = 0;         // of the pyramid
  int BrickSize = 0;               // in use (fixed, or chosen by the cost model)
  bool CellScalars = false;
  std::string MappingKey; // components, their ranges and scaling
  bool GPUBricksValid = false;
  int BricksVersion = 0; // of the uploaded bricks in use
  int BrickUploads = 0;  // uploads so far: each upload's version

  // The bricks of the size the explorer left (or tried), kept on the GPU,
  // uploaded and culled, while it explores and returns: going back to them
  // costs no upload. Dropped once the explorer settles, and whenever the
  // bricks in use are rebuilt.
  struct SpareBricks
  {
    vtkSmartPointer<vtkBrickCuller> Culler;
    int BrickSize = 0;
    std::string MappingKey;
    int BricksVersion = -1;
    std::string CullKey;
    int CulledBricksVersion = -1;
  } Spare;

  // Cull: re-run when the policy's key changes (or an observer fired).
  std::string CullKey;
  int CulledBricksVersion = -1;
  bool CullDirty = true;     // an observed transfer function was edited
  bool PropertyDirty = true; // the observed property was edited
  bool CensusValid = false; // the census describes the last cull

  // The last decision, reused while nothing it depends on changed.
  vtkBrickSkippingPolicy::Decision Decision;
  std::string DecisionInputs; // modification times and objects it came from

  // The transfer functions the cull depends on (opacity functions, a 2D
  // transfer function, contour values), observed for edits; the property is
  // observed too, so that a replaced function is followed. Both are backed by
  // the policy's key, which holds their modification times.
  vtkWeakPointer<vtkVolumeProperty> ObservedProperty;
  unsigned long PropertyTag = 0;
  std::vector<std::pair<vtkWeakPointer<vtkObject>, unsigned long>> ObservedFunctions;
  vtkNew<vtkCallbackCommand> Edited;
  vtkNew<vtkCallbackCommand> PropertyEdited;

  // Skipping within a tolerance: the per-brick costs on the GPU and what
  // they were computed from.
  vtkSmartPointer<vtkTextureObject> FaintCosts;
  // GL storage the mapper allocates itself (the faint bricks' costs).
  vtkBrickGPUMemory Memory;
  std::string FaintKey;
  int FaintBricks = 0; // visible bricks one sample of which fits the budget

  // The last skipping frame, for GetEntryExitImage().
  vtkNew<vtkMatrix4x4> WindowToWorld; // NDC -> world
  int GridSize[2] = { 0, 0 };

  // Cost learning (see BeginCostFrame): this frame's view and kind of
  // sample, the configuration in use (candidate index: size index * 2 +
  // leap), and the frames whose times are awaited.
  bool CostFrame = false;    // the frame was begun
  bool Chosen = false;       // this frame's configuration is chosen
  bool FrameSwitched = false; // it switched the size (upload and cull)
  int FramesSinceChange = 0;  // frames since the configuration last changed
  bool FrameCompiles = false; // a ray-cast variant new to this context
  int FrameChange = 0;        // the configuration's change this frame (1 << vtkBrickCostModel::Changes)
  bool FrameCulled = false;   // a cull for a new classification ran
  vtkBrickCostModel::View View;
  bool ViewValid = false;
  std::string Kind;
  double KindWeight = 1.0;
  std::string Regime;
  int Configuration = -1;
  bool ChosenLeap = false;
  long long FrameId = -1;
  long long Frames = 0; // cost frames begun in this context
  bool CalibrateNext = true;
  vtkBrickCostModel::Features FrameFeatures;
  double FramePredictedRayCast = -1.0;
  struct PendingFrame
  {
    long long Id = -1;
    int Configuration = -1;
    bool Clean = false;
    bool Compiles = false;
    int Change = 0;
    int Refreshes = 0; // the explorer's refreshes by then (a new regime)
    double PredictedRayCast = -1.0;
    vtkBrickCostModel::Features Features;
  };
  std::deque<PendingFrame> Pending;
  // The last completed first frame of a change, until the frame after it
  // tells what the change added.
  struct ChangeFrame
  {
    long long Id = -1;
    int Configuration = -1;
    int Change = 0;
    int Refreshes = 0;
    bool Clocked = false;
    double Ms = -1.0;
  };
  ChangeFrame LastChange;
  std::set<std::string> CompiledVariants; // kind + leap, in this context
  double FirstFrameRayCast = -1.0;         // a compile's measure: the first frame
  std::string DeviceKey;
  bool DeviceLoaded = false;
  int ObservationsStored = 0;
  bool WasCalibrated = false;
  bool CullFollows = false; // ChooseConfiguration() inside UpdateCull(): no cull of its own
  // The last frame's candidates (diagnostics).
  std::vector<vtkBrickCostExplorer::Candidate> Candidates;
  std::vector<int> CandidateSizes;
  std::vector<double> CandidateSamples;
  std::string TerminationKey; // of the last census ("": termination not modelled)
  double TerminationUnitDistance = 1.0;

  Internals()
  {
    this->Edited->SetClientData(this);
    this->Edited->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      static_cast<Internals*>(self)->CullDirty = true;
    });
    this->PropertyEdited->SetClientData(this);
    this->PropertyEdited->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      static_cast<Internals*>(self)->PropertyDirty = true;
    });
  }

  ~Internals() { this->Observe(nullptr, {}); }

  void Observe(vtkVolumeProperty* property, const std::vector<vtkObject*>& functions)
  {
    if (property != this->ObservedProperty)
    {
      if (this->ObservedProperty)
      {
        this->ObservedProperty->RemoveObserver(this->PropertyTag);
      }
      this->ObservedProperty = property;
      if (property)
      {
        // A property edit may replace a function or change a setting the
        // decision depends on: decide again (re-culling only if the key
        // changes, so colour or shading edits do not re-cull).
        this->PropertyTag =
          property->AddObserver(vtkCommand::ModifiedEvent, this->PropertyEdited);
      }
    }
    bool same = functions.size() == this->ObservedFunctions.size();
    for (size_t i = 0; same && i < functions.size(); ++i)
    {
      same = functions[i] == this->ObservedFunctions[i].first;
    }
    if (same)
    {
      return;
    }
    for (auto& observed : this->ObservedFunctions)
    {
      if (observed.first)
      {
        observed.first->RemoveObserver(observed.second);
      }
    }
    this->ObservedFunctions.clear();
    for (vtkObject* function : functions)
    {
      this->ObservedFunctions.emplace_back(
        function, function->AddObserver(vtkCommand::ModifiedEvent, this->Edited));
    }
    this->CullDirty = true;
  }
};

namespace
{
bool IsPyramidSize(int size)
{
  const int ratio = size / vtkBrickVertexVolumeMapper::FinestBrickSize;
  return size % vtkBrickVertexVolumeMapper::FinestBrickSize == 0 && (ratio & (ratio - 1)) == 0;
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

// Point index to dataset (`indexToDataset`) and to world (`indexToWorld`)
// coordinates, with the volume's model-to-world matrix (`volumeMatrix`).
void IndexToWorld(vtkImageData* image, vtkVolume* vol, vtkMatrix4x4* volumeMatrix,
  vtkMatrix4x4* indexToDataset, vtkMatrix4x4* indexToWorld)
{
  IndexToDataset(image, indexToDataset);
  vol->GetModelToWorldMatrix(volumeMatrix);
  vtkMatrix4x4::Multiply4x4(volumeMatrix, indexToDataset, indexToWorld);
}

// The shortest edge of one voxel under `m` (point index -> some frame).
double VoxelSize(vtkMatrix4x4* m)
{
  const double* e = m->GetData();
  double voxel = std::numeric_limits<double>::max();
  for (int c = 0; c < 3; ++c)
  {
    voxel = std::min(voxel, std::sqrt(e[c] * e[c] + e[4 + c] * e[4 + c] + e[8 + c] * e[8 + c]));
  }
  return std::max(voxel, 1e-300);
}

double LargestCoordinate(const double p[3])
{
  return std::max({ std::fabs(p[0]), std::fabs(p[1]), std::fabs(p[2]) });
}

// Corner `i` (0-7) of a volume of `dims` points under `m` (point index ->
// some frame), homogeneous.
void VolumeCorner(vtkMatrix4x4* m, const int dims[3], int i, double p[4])
{
  p[0] = (i & 1) ? dims[0] - 1.0 : 0.0;
  p[1] = (i & 2) ? dims[1] - 1.0 : 0.0;
  p[2] = (i & 4) ? dims[2] - 1.0 : 0.0;
  p[3] = 1.0;
  m->MultiplyPoint(p, p);
}

// Largest |coordinate| of the volume's corners under `m` (point index -> some
// frame), and of `eye` (in that frame), in voxels of that frame.
double MagnitudeInVoxels(vtkMatrix4x4* m, const int dims[3], const double eye[3])
{
  double magnitude = LargestCoordinate(eye);
  for (int i = 0; i < 8; ++i)
  {
    double p[4];
    VolumeCorner(m, dims, i, p);
    magnitude = std::max(magnitude, LargestCoordinate(p));
  }
  return magnitude / VoxelSize(m);
}

// Distances from the eye to the volume's box (a lower bound: to the
// world-aligned box around its corners; 0 inside) and to its farthest
// corner, in voxels of the world frame; and whether the near plane surely
// cuts the box (corners more than a voxel on either side of it).
void EyeDistancesInVoxels(vtkRenderer* ren, vtkMatrix4x4* indexToWorld, const int dims[3],
  double& nearest, double& farthest, bool& cut)
{
  vtkCamera* camera = ren->GetActiveCamera();
  const double* eye = camera->GetPosition();
  double view[3];
  camera->GetDirectionOfProjection(view);
  const double voxel = VoxelSize(indexToWorld);
  double low[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double high[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  bool before = false, beyond = false;
  farthest = 0.0;
  for (int i = 0; i < 8; ++i)
  {
    double p[4];
    VolumeCorner(indexToWorld, dims, i, p);
    farthest = std::max(farthest, std::sqrt(vtkMath::Distance2BetweenPoints(p, eye)));
    double depth = -camera->GetClippingRange()[0];
    for (int a = 0; a < 3; ++a)
    {
      low[a] = std::min(low[a], p[a]);
      high[a] = std::max(high[a], p[a]);
      depth += (p[a] - eye[a]) * view[a];
    }
    before = before || depth < -voxel;
    beyond = beyond || depth > voxel;
  }
  double outside2 = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double d = std::max({ low[a] - eye[a], eye[a] - high[a], 0.0 });
    outside2 += d * d;
  }
  nearest = std::sqrt(outside2) / voxel;
  farthest /= voxel;
  cut = before && beyond;
}

// The first texture block of vtkVolumeTexture 9.2's split of point data
// `extent` into `parts` that has no thickness along an axis the volume has,
// as text ("x extent 0..0 of 0..2 in 3 blocks"); empty when there is none.
// SplitVolume gives block i of an axis int(lo + i * delta) ..
// int(lo + (i + 1) * delta), delta = (hi - lo) / parts: more blocks than
// cells leave blocks one point thick, which VTK draws as a flat box through a
// singular texture-to-dataset matrix (1 / 0 steps), sampling elsewhere.
std::string FlatTextureBlock(const int extent[6], const unsigned short parts[3])
{
  for (int a = 0; a < 3; ++a)
  {
    const int lo = extent[2 * a];
    const int hi = extent[2 * a + 1];
    if (hi <= lo || parts[a] < 2)
    {
      continue;
    }
    const double delta = (hi - lo) / static_cast<double>(parts[a]);
    for (int i = 0; i < parts[a]; ++i)
    {
      const int first = static_cast<int>(lo + i * delta);
      const int last = static_cast<int>(lo + (i + 1) * delta);
      if (last <= first)
      {
        std::ostringstream text;
        text << "xyz"[a] << " extent " << first << ".." << last << " of " << lo << ".." << hi
             << " in " << parts[a] << " blocks";
        return text.str();
      }
    }
  }
  return std::string();
}
} // namespace

//------------------------------------------------------------------------------
vtkBrickVertexVolumeMapper::vtkBrickVertexVolumeMapper()
  : Internal(new Internals)
{
  this->Pyramid = vtkSmartPointer<vtkBrickRangePyramid>::New();
  this->CostModel = vtkSmartPointer<vtkBrickCostModel>::New();
  for (auto& census : this->Censuses)
  {
    census = vtkSmartPointer<vtkBrickVisibilityCensus>::New();
  }
  this->Census = this->Censuses[2]; // 8^3 (DefaultAutomaticBrickSize)
  this->Termination = vtkSmartPointer<vtkBrickRayTermination>::New();
  this->FrameTimer = vtkSmartPointer<vtkBrickFrameTimer>::New();
  this->CostExplorer = vtkSmartPointer<vtkBrickCostExplorer>::New();
  this->CostCache = vtkSmartPointer<vtkBrickCostCache>::New();
  for (auto& mapping : this->ScalarMappings)
  {
    mapping = vtkSmartPointer<vtkBrickScalarMapping>::New();
  }
  for (auto& table : this->VisibilityTables)
  {
    table = vtkSmartPointer<vtkBrickVisibilityTable>::New();
  }
  this->Classifier = vtkSmartPointer<vtkBrickClassifier>::New();
  this->Policy = vtkSmartPointer<vtkBrickSkippingPolicy>::New();
  this->Culler = vtkSmartPointer<vtkBrickCuller>::New();
  this->EntryExit = vtkSmartPointer<vtkBrickEntryExitRenderer>::New();
  this->RayCastPass = vtkSmartPointer<vtkBrickRayCastPass>::New();
  this->RayCastPass->SetOwner(this);
  this->SampleCounter = vtkSmartPointer<vtkBrickSampleCounter>::New();
}

//------------------------------------------------------------------------------
vtkBrickVertexVolumeMapper::~vtkBrickVertexVolumeMapper()
{
  this->RememberDeviceCosts(true);
}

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
    this->Internal->CullDirty = true; // automatic: the census chooses again
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkBrickVertexVolumeMapper::GetBrickSize() const
{
  if (this->RequestedBrickSize > 0)
  {
    return this->RequestedBrickSize;
  }
  return this->Internal->BrickSize > 0 ? this->Internal->BrickSize : DefaultAutomaticBrickSize;
}

//------------------------------------------------------------------------------
vtkDataArray* vtkBrickVertexVolumeMapper::CurrentRanges(int grid[3])
{
  const int size = this->Internal->BrickSize;
  int ignored[3];
  if (size <= 0 || !this->Pyramid->IsBuilt() || !this->Pyramid->GetBrickGrid(size, grid ? grid : ignored))
  {
    if (grid)
    {
      grid[0] = grid[1] = grid[2] = 0;
    }
    return nullptr;
  }
  return this->Pyramid->GetRanges(size);
}

//------------------------------------------------------------------------------
int vtkBrickVertexVolumeMapper::GetNumberOfBricks()
{
  vtkDataArray* ranges = this->CurrentRanges(nullptr);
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
  return this->CurrentRanges(nullptr);
}

//------------------------------------------------------------------------------
double vtkBrickVertexVolumeMapper::GetLastBrickBuildTime() const
{
  return this->Pyramid->GetLastBuildTime();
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
vtkDataArray* vtkBrickVertexVolumeMapper::InputScalars(vtkImageData* input, int* cellFlag)
{
  int flag = 0;
  vtkDataArray* scalars = input ? vtkAbstractMapper::GetScalars(input, this->ScalarMode,
                                    this->ArrayAccessMode, this->ArrayId, this->ArrayName, flag)
                                : nullptr;
  if (cellFlag)
  {
    *cellFlag = flag;
  }
  return scalars;
}

//------------------------------------------------------------------------------
const vtkBrickSkippingPolicy::Decision& vtkBrickVertexVolumeMapper::Decide(
  vtkRenderer* ren, vtkVolume* vol)
{
  Internals& in = *this->Internal;
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetTransformedInput(0));
  int cellFlag = 0;
  vtkDataArray* scalars = this->InputScalars(input, &cellFlag);
  vtkVolumeProperty* property = vol->GetProperty();
  // Decide again only when something the decision depends on may have
  // changed: an observed event, or the modification times (the property's
  // includes its transfer functions') of what it reads.
  // One volume may be shown in several renderers, each with its own passes
  // (e.g. one peels volumes, another not): the renderer and the render passes
  // attached to the volume for this render are inputs too.
  std::ostringstream inputs;
  inputs << property << ' ' << property->GetMTime() << ' ' << this->GetMTime() << ' ' << input
         << ' ' << (input ? input->GetMTime() : 0) << ' ' << scalars << ' '
         << (scalars ? scalars->GetMTime() : 0) << ' ' << ren << ' ' << ren->GetSelector() << ' '
         << ren->GetRenderWindow() << ' ' << vol->GetMTime() << " partitions";
  const std::array<unsigned short, 3> loaded = this->LoadedPartitions();
  for (int a = 0; a < 3; ++a)
  {
    inputs << ' ' << this->RequestedPartitions[a] << '/' << loaded[a];
  }
  inputs << " passes";
  if (vtkInformation* keys = vol->GetPropertyKeys())
  {
    for (int i = 0; i < keys->Length(vtkOpenGLRenderPass::RenderPasses()); ++i)
    {
      inputs << ' ' << keys->Get(vtkOpenGLRenderPass::RenderPasses(), i);
    }
  }
  if (!in.PropertyDirty && !in.CullDirty && inputs.str() == in.DecisionInputs)
  {
    return in.Decision;
  }
  in.DecisionInputs = inputs.str();
  in.PropertyDirty = false;

  double ranges[4][2] = { { 0, 1 }, { 0, 1 }, { 0, 1 }, { 0, 1 } };
  if (scalars)
  {
    for (int c = 0; c < std::min(scalars->GetNumberOfComponents(), 4); ++c)
    {
      // vtkVolumeTexture keeps the finite range of each component as float.
      double range[2];
      scalars->GetFiniteRange(range, c);
      ranges[c][0] = vtkBrickScalarMapping::RoundToFloat(range[0]);
      ranges[c][1] = vtkBrickScalarMapping::RoundToFloat(range[1]);
    }
  }
  in.Decision = this->Policy->Decide(ren, vol, this, input, scalars, cellFlag, ranges);
  if (in.Decision.Reason.empty() && cellFlag && this->Partitioned())
  {
    // vtkVolumeTexture 9.2 shrinks cell extents twice when it splits them
    // (SplitVolume and AdjustExtentForCell): its blocks stretch their cells
    // over other places than the cells' own, which the bricks cannot follow.
    in.Decision.Reason = "partitioned cell data (VTK 9.2's blocks do not place the cells where "
                         "they lie)";
  }
  if (in.Decision.Reason.empty() && input && !cellFlag && this->Partitioned())
  {
    // VTK 9.2 splits the texture again only when it loads the data again
    // (SetPartitions alone keeps the old split): either split may be drawn.
    std::string flat = FlatTextureBlock(input->GetExtent(), this->RequestedPartitions);
    if (flat.empty())
    {
      flat = FlatTextureBlock(input->GetExtent(), loaded.data());
    }
    if (!flat.empty())
    {
      in.Decision.Reason = "a texture block of VTK 9.2's split has no thickness (" + flat +
        "): VTK samples it through a singular matrix, elsewhere than the bricks";
    }
  }
  if (in.Decision.Reason.empty() && input)
  {
    // Beyond 2^24 voxels from the origin a float32 coordinate no longer
    // resolves a voxel: VTK's own samples collapse there, in ways the bricks'
    // precision margin cannot follow.
    int dims[3];
    input->GetDimensions(dims);
    vtkNew<vtkMatrix4x4> indexToDataset, volumeMatrix, indexToWorld;
    IndexToWorld(input, vol, volumeMatrix, indexToDataset, indexToWorld);
    const double origin[3] = { 0.0, 0.0, 0.0 };
    const double voxels = std::max(MagnitudeInVoxels(indexToDataset, dims, origin),
      MagnitudeInVoxels(indexToWorld, dims, origin));
    if (voxels >= std::ldexp(1.0, 24))
    {
      std::ostringstream why;
      why << "the volume lies " << voxels
          << " voxels from the origin (float32 coordinates do not resolve a voxel beyond 2^24)";
      in.Decision.Reason = why.str();
    }
  }
  in.Observe(property, in.Decision.Observed);
  std::copy(&ranges[0][0], &ranges[0][0] + 8, &this->ComponentRanges[0][0]);
  // A context without the features is worth one warning (the reason says it
  // on every frame).
  if (in.Decision.Reason.find("OpenGL context") != std::string::npos && !this->WarnedAboutContext)
  {
    vtkWarningMacro(<< in.Decision.Reason << ": rendering without empty-space skipping.");
    this->WarnedAboutContext = true;
  }
  return in.Decision;
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeMapper::UpdateBricks(
  vtkOpenGLRenderWindow* window, const vtkBrickSkippingPolicy::Decision& decision)
{
  Internals& in = *this->Internal;
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetTransformedInput(0));
  vtkDataArray* scalars = this->InputScalars(input);
  int dims[3];
  input->GetDimensions(dims);
  // Sizes FinestBrickSize * 2^k come from one pyramid (switching between
  // them never re-reads the volume); another fixed size is its own finest.
  const int requested = this->RequestedBrickSize;
  // The automatic size starts its pyramid at 2^3 where those bricks fit.
  const int finest = requested > 0 && !IsPyramidSize(requested)
    ? requested
    : (requested == 0 && this->SmallBricksFit(window, decision)
          ? SmallestAutomaticBrickSize
          : vtkBrickVertexVolumeMapper::FinestBrickSize);
  const bool stale = !this->Pyramid->IsBuilt() || scalars != in.Scalars ||
    scalars->GetMTime() != in.ScalarsMTime || input->GetMTime() != in.InputMTime ||
    finest != in.FinestBrickSize || decision.CellScalars != in.CellScalars ||
    !std::equal(dims, dims + 3, in.Dimensions);
  if (stale)
  {
    int valueDims[3];
    this->ValueDimensions(decision, valueDims);
    this->Pyramid->SetFinestBrickSize(finest);
    if (!this->Pyramid->Build(scalars, valueDims, decision.CellScalars))
    {
      in.BrickSize = 0;
      return false;
    }
    ++this->BrickBuildCount;
    in.Scalars = scalars;
    in.ScalarsMTime = scalars->GetMTime();
    in.InputMTime = input->GetMTime();
    in.FinestBrickSize = finest;
    in.CellScalars = decision.CellScalars;
    std::copy(dims, dims + 3, in.Dimensions);
    in.GPUBricksValid = false;
    this->DropSpareBricks();
    in.BrickSize = 0; // automatic: chosen again at the next cull
  }
  // A fixed size, or the automatic size the last cull chose (the default,
  // or the smallest size above it whose bricks the culler takes, until the
  // first cull chooses).
  int size = requested > 0 ? requested : (in.BrickSize > 0 ? in.BrickSize : DefaultAutomaticBrickSize);
  while (requested == 0 && size < LargestAutomaticBrickSize && !this->BricksFit(window, decision, size))
  {
    size *= 2;
  }
  if (size != in.BrickSize)
  {
    in.BrickSize = size;
    in.GPUBricksValid = false;
  }
  return this->UploadBricks(window, decision);
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeMapper::UploadBricks(
  vtkOpenGLRenderWindow* window, const vtkBrickSkippingPolicy::Decision& decision)
{
  Internals& in = *this->Internal;
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetTransformedInput(0));
  vtkDataArray* scalars = this->InputScalars(input);
  int grid[3];
  vtkDataArray* ranges = this->CurrentRanges(grid);
  if (!ranges)
  {
    return false;
  }

  // Map each component's ranges to table coordinates the way VTK's texture
  // does (type, range, whether the shader scales).
  const int nc = decision.NumberOfComponents;
  std::ostringstream mappingKey;
  mappingKey << std::setprecision(17) << scalars->GetDataType() << ' ' << nc << ' '
             << decision.ScaledComponents;
  for (int c = 0; c < nc; ++c)
  {
    mappingKey << ' ' << this->ComponentRanges[c][0] << ' ' << this->ComponentRanges[c][1];
  }
  // Resources live in one context: another window (or a release) means a
  // new upload, and with it a new cull.
  if (!in.GPUBricksValid || mappingKey.str() != in.MappingKey ||
    this->Culler->GetContext() != window || this->Culler->GetNumberOfBricks() == 0)
  {
    vtkBrickScalarMapping* mappings[4];
    for (int c = 0; c < nc; ++c)
    {
      mappings[c] = this->ScalarMappings[c];
      if (!mappings[c]->Configure(scalars->GetDataType(), this->ComponentRanges[c],
            decision.ScaledComponents, decision.NumberOfComponents))
      {
        return false;
      }
    }
    if (!this->Culler->UploadBricks(window, ranges, grid, nc, mappings))
    {
      return false;
    }
    in.MappingKey = mappingKey.str();
    in.GPUBricksValid = true;
    in.BricksVersion = ++in.BrickUploads;
    ++this->BrickUploadCount;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeMapper::UpdateCull(
  vtkOpenGLRenderWindow* window, const vtkBrickSkippingPolicy::Decision& decision, vtkVolume* vol)
{
  Internals& in = *this->Internal;
  const std::string terminationKey = this->TerminationKey(vol, decision);
  const bool changed = in.CullDirty || decision.Key != in.CullKey ||
    in.CulledBricksVersion != in.BricksVersion || !this->Culler->HasCulled();
  const bool terminationChanged = terminationKey != in.TerminationKey;
  in.TerminationKey = terminationKey;
  in.TerminationUnitDistance = vol->GetProperty()->GetScalarOpacityUnitDistance(0);
  if (!changed)
  {
    // Where the census's rays end (the unit distance, the blend mode...)
    // changes no cull: the census alone is taken again.
    if (terminationChanged && !this->CountBricks(window, decision))
    {
      in.CullDirty = true;
      return false;
    }
    return true;
  }
  in.CullDirty = true; // until this cull completes: a failure below re-culls next frame
  // What one sample costs in this scene (gradients: six more volume reads),
  // and how many a voxel gets, for the cost model.
  vtkVolumeProperty* property = vol->GetProperty();
  bool gradients = property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D;
  for (int c = 0; c < decision.NumberOfComponents; ++c)
  {
    gradients = gradients || property->GetShade(c) ||
      (property->HasGradientOpacity(c) && !property->GetDisableGradientOpacity(c));
  }
  this->CostModel->SetSampleWeight(gradients ? vtkBrickCostModel::GradientSampleWeight : 1.0);
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetTransformedInput(0));
  const double* spacing = input->GetSpacing();
  const double voxel = std::max(
    std::min({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) }), 1e-30);
  this->CostModel->SetSampleDistance(this->SampleDistance / voxel);
  const int maxTextureSize = vtkTextureObject::GetMaximumTextureSize(window);
  this->Classifier->Reset(decision.Rule);
  for (size_t t = 0; t < decision.Tests.size(); ++t)
  {
    const vtkBrickSkippingPolicy::Test& test = decision.Tests[t];
    vtkBrickVisibilityTable* table = this->VisibilityTables[t];
    bool ok = true;
    if (test.Opacity)
    {
      ok = table->Build(test.Opacity, test.TableRange, decision.Linear, maxTextureSize) &&
        this->Classifier->AddTableTest(test.Component, table);
    }
    else if (test.Transfer2D)
    {
      ok = table->Build2D(test.Transfer2D, decision.Linear, maxTextureSize) &&
        this->Classifier->AddTableTest(test.Component, table);
    }
    else
    {
      ok = this->Classifier->AddIntervalTest(test.Component, test.Interval[0], test.Interval[1]);
    }
    if (!ok)
    {
      return false;
    }
  }
  // The CPU census of what the cull leaves, at each candidate size when the
  // size is automatic (the cost model picks one), else at the size in use.
  if (!this->CountBricks(window, decision))
  {
    return false;
  }
  // This frame's size and leap, before the cull (a new size is uploaded
  // first, and culled once).
  in.CullFollows = true;
  const bool chosen = this->ChooseConfiguration(window, decision, vol);
  in.CullFollows = false;
  if (!chosen)
  {
    return false;
  }
  this->FrameTimer->BeginPhase(vtkBrickFrameTimer::CULL);
  const bool culled = this->Culler->Cull(window, this->Classifier);
  this->FrameTimer->EndPhase(vtkBrickFrameTimer::CULL);
  if (!culled)
  {
    return false;
  }
  ++this->CullCount;
  in.CullKey = decision.Key;
  in.CulledBricksVersion = in.BricksVersion;
  in.CullDirty = false;
  return true;
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeMapper::FitsInOneBrick(const vtkBrickSkippingPolicy::Decision& decision)
{
  // The smallest brick the mapper would use.
  const int size = this->RequestedBrickSize > 0 ? this->RequestedBrickSize : FinestBrickSize;
  int grid[3];
  this->BrickGridOf(decision, size, grid);
  return grid[0] == 1 && grid[1] == 1 && grid[2] == 1;
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeMapper::ValueDimensions(
  const vtkBrickSkippingPolicy::Decision& decision, int dims[3])
{
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetTransformedInput(0));
  input->GetDimensions(dims);
  if (decision.CellScalars)
  {
    // Cell scalars have one value less than points along each axis.
    for (int a = 0; a < 3; ++a)
    {
      dims[a] = std::max(dims[a] - 1, 1);
    }
  }
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeMapper::BrickGridOf(
  const vtkBrickSkippingPolicy::Decision& decision, int size, int grid[3])
{
  int dims[3];
  this->ValueDimensions(decision, dims);
  vtkBrickRangeBuilder::ComputeBrickGrid(dims, size, grid, decision.CellScalars);
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeMapper::CountBricks(
  vtkOpenGLRenderWindow* window, const vtkBrickSkippingPolicy::Decision& decision)
{
  Internals& in = *this->Internal;
  vtkBrickScalarMapping* mappings[4];
  const int nc = std::min(decision.NumberOfComponents, 4);
  for (int c = 0; c < nc; ++c)
  {
    mappings[c] = this->ScalarMappings[c];
  }
  in.CensusValid = false;
  // The census at the size in use, or at each candidate size of the
  // automatic size (the pyramid's levels from 2 or 4 up to 32): the cost
  // model chooses among them every frame (ChooseConfiguration()).
  std::vector<int> sizes;
  if (this->RequestedBrickSize > 0)
  {
    sizes.push_back(in.BrickSize);
  }
  else
  {
    for (int size = in.FinestBrickSize; size <= LargestAutomaticBrickSize; size *= 2)
    {
      sizes.push_back(size);
    }
  }
  const int cells[3] = { std::max(in.Dimensions[0] - 1, 1), std::max(in.Dimensions[1] - 1, 1),
    std::max(in.Dimensions[2] - 1, 1) };
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < NumberOfCandidateSizes; ++k)
  {
    this->Censuses[k]->Initialize();
  }
  this->Termination->Initialize();
  bool traceTried = false;
  for (int size : sizes)
  {
    int grid[3];
    if (this->RequestedBrickSize == 0 && !this->BricksFit(window, decision, size))
    {
      continue; // more bricks than the culler takes: not a candidate (nor merged)
    }
    vtkDataArray* ranges = this->Pyramid->GetRanges(size);
    vtkBrickVisibilityCensus* census = this->Censuses[this->CensusSlot(size)];
    if (!ranges || !this->Pyramid->GetBrickGrid(size, grid) ||
      !census->Count(ranges, grid, nc, mappings, this->Classifier))
    {
      return false;
    }
    if (!traceTried)
    {
      // Where rays end holds for every size: traced once, on the finest
      // candidate (a failed trace models no termination at any size).
      traceTried = true;
      this->TraceTermination(ranges, grid, size, cells);
    }
    if (!census->CountRays(size, cells, vtkBrickEntryExitRenderer::CubeMargin,
          this->Termination->GetTraced() ? this->Termination.Get() : nullptr))
    {
      return false;
    }
  }
  this->LastCensusTime =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  this->Census = this->Censuses[this->CensusSlot(in.BrickSize)];
  in.CensusValid = true;
  return true;
}

//------------------------------------------------------------------------------
std::string vtkBrickVertexVolumeMapper::TerminationKey(
  vtkVolume* vol, const vtkBrickSkippingPolicy::Decision& decision)
{
  vtkVolumeProperty* property = vol->GetProperty();
  // Cropping and clipping planes remove material the trace would count.
  const bool clipped = this->GetCropping() ||
    (this->GetClippingPlanes() && this->GetClippingPlanes()->GetNumberOfItems() > 0);
  if (clipped || this->BlendMode != COMPOSITE_BLEND || decision.Rule != vtkBrickClassifier::ANY_OPACITY ||
    decision.NumberOfComponents != 1 || decision.Tests.size() != 1 || !decision.Tests[0].Opacity ||
    property->GetTransferFunctionMode() != vtkVolumeProperty::TF_1D ||
    (property->HasGradientOpacity(0) && !property->GetDisableGradientOpacity(0)))
  {
    return std::string();
  }
  const double unitDistance = property->GetScalarOpacityUnitDistance(0);
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetTransformedInput(0));
  if (!(unitDistance > 0.0) || !std::isfinite(unitDistance) || !input)
  {
    return std::string();
  }
  const double* spacing = input->GetSpacing();
  for (int a = 0; a < 3; ++a)
  {
    if (!(std::abs(spacing[a]) > 0.0) || !std::isfinite(spacing[a]))
    {
      return std::string();
    }
  }
  std::ostringstream key;
  key << std::setprecision(17) << unitDistance << ' ' << spacing[0] << ' ' << spacing[1] << ' '
      << spacing[2];
  return key.str();
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeMapper::TraceTermination(
  vtkDataArray* ranges, const int grid[3], int brickSize, const int cells[3])
{
  Internals& in = *this->Internal;
  this->Termination->Initialize();
  vtkBrickVisibilityTable* table = this->VisibilityTables[0];
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetTransformedInput(0));
  if (in.TerminationKey.empty() || !ranges || !input || table->GetWidth() <= 0)
  {
    return;
  }
  // Per brick, the least and the most extinction per world length its
  // values can have (the most over the texels VTK corrects: the others' is
  // per sample, and the estimate below reads them as 0).
  const vtkIdType n = ranges->GetNumberOfTuples();
  vtkNew<vtkFloatArray> extinction;
  extinction->SetNumberOfComponents(2);
  extinction->SetNumberOfTuples(n);
  vtkBrickScalarMapping* mapping = this->ScalarMappings[0];
  const double perUnit = 1.0 / in.TerminationUnitDistance;
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType b = begin; b < end; ++b)
    {
      const double low = mapping->MapLow(ranges->GetComponent(b, 0));
      const double high = mapping->MapHigh(ranges->GetComponent(b, 1));
      double lowest = 0.0, corrected = 0.0;
      table->GetExtinctionBounds(low, high, lowest, corrected);
      extinction->SetTypedComponent(b, 0, static_cast<float>(lowest * perUnit));
      extinction->SetTypedComponent(b, 1, static_cast<float>(corrected * perUnit));
    }
  });
  const double* spacing = input->GetSpacing(); // finite and non-zero (TerminationKey)
  const double worldPerCell[3] = { std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) };
  // Where the bounds differ the trace steps through the point data's own
  // values (an estimate of where VTK ends the ray; the bound alone ends it
  // late behind every surface): the table coordinate is linear in the value.
  int cellFlag = 0;
  vtkDataArray* scalars = this->InputScalars(input, &cellFlag);
  vtkBrickRayTermination::Voxels voxels;
  const double* range = this->ComponentRanges[0];
  if (scalars && cellFlag == 0 && scalars->GetNumberOfComponents() == 1 && range[1] > range[0])
  {
    voxels.Values = scalars;
    voxels.Table = table;
    voxels.Scale = (mapping->Map(range[1]) - mapping->Map(range[0])) / (range[1] - range[0]);
    voxels.Shift = mapping->Map(range[0]) - voxels.Scale * range[0];
    voxels.PerUnit = perUnit;
  }
  this->Termination->Trace(
    extinction, grid, brickSize, cells, worldPerCell, voxels.Values ? &voxels : nullptr);
}

//------------------------------------------------------------------------------
int vtkBrickVertexVolumeMapper::CensusSlot(int size) const
{
  // A fixed size has one census (slot 0); the automatic sizes 2^(k+1) one each.
  if (this->RequestedBrickSize > 0)
  {
    return 0;
  }
  int slot = 0;
  for (int s = SmallestAutomaticBrickSize; s < size && slot < NumberOfCandidateSizes - 1; s *= 2)
  {
    ++slot;
  }
  return slot;
}

//------------------------------------------------------------------------------
double vtkBrickVertexVolumeMapper::EstimateBrickGPUMemory(
  vtkIdType bricks, int numberOfComponents, int dataType)
{
  return vtkBrickCuller::EstimateGPUMemory(bricks, numberOfComponents, dataType);
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeMapper::BricksFit(
  vtkOpenGLRenderWindow* window, const vtkBrickSkippingPolicy::Decision& decision, int size)
{
  int grid[3];
  this->BrickGridOf(decision, size, grid);
  return vtkBrickCuller::GridFits(
    grid, std::min(decision.NumberOfComponents, 4), vtkTextureObject::GetMaximumTextureSize3D(window));
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeMapper::SmallBricksFit(
  vtkOpenGLRenderWindow* window, const vtkBrickSkippingPolicy::Decision& decision)
{
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetTransformedInput(0));
  vtkDataArray* scalars = this->InputScalars(input);
  if (!input || !scalars || this->SmallBrickMemoryBudget <= 0.0)
  {
    return false;
  }
  int valueDims[3], grid[3];
  this->ValueDimensions(decision, valueDims);
  this->BrickGridOf(decision, SmallestAutomaticBrickSize, grid);
  const vtkIdType bricks = static_cast<vtkIdType>(grid[0]) * grid[1] * grid[2];
  // The volume texture as VTK 9.2 uploads it: 8- and 16-bit types as they
  // are, everything else as float.
  const int type = scalars->GetDataType();
  const int bytes = (type == VTK_CHAR || type == VTK_SIGNED_CHAR || type == VTK_UNSIGNED_CHAR)
    ? 1
    : ((type == VTK_SHORT || type == VTK_UNSIGNED_SHORT) ? 2 : 4);
  const int nc = std::min(decision.NumberOfComponents, 4);
  const double volume = static_cast<double>(valueDims[0]) * valueDims[1] * valueDims[2] * nc * bytes;
  return vtkBrickCuller::GridFits(grid, nc, vtkTextureObject::GetMaximumTextureSize3D(window)) &&
    EstimateBrickGPUMemory(bricks, nc, type) <= this->SmallBrickMemoryBudget * volume;
}

//------------------------------------------------------------------------------
double vtkBrickVertexVolumeMapper::PrecisionMargin(vtkRenderer* ren, vtkMatrix4x4* volumeMatrix,
  vtkMatrix4x4* indexToDataset, vtkMatrix4x4* indexToWorld)
{
  // VTK sets its rays up in float from dataset and world coordinates (its
  // proxy box, the eye, the texture-dataset matrices): far from the origin,
  // relative to a voxel, their rounding moves its samples by a few float
  // ulps of those coordinates. Grow the bricks by a generous bound on that
  // (16 ulps), so that VTK's rays meet a grown brick before the brick itself.
  const int* dims = this->Internal->Dimensions;
  vtkCamera* camera = ren->GetActiveCamera();
  const double* eye = camera->GetPosition();
  double world[4] = { eye[0], eye[1], eye[2], 1.0 }, dataset[4];
  vtkNew<vtkMatrix4x4> worldToDataset;
  vtkMatrix4x4::Invert(volumeMatrix, worldToDataset);
  worldToDataset->MultiplyPoint(world, dataset);
  const double voxels = std::max(MagnitudeInVoxels(indexToDataset, dims, dataset),
    MagnitudeInVoxels(indexToWorld, dims, world));
  const double ulp = std::ldexp(1.0, -24) * voxels; // a float ulp there, in voxels
  if (camera->GetParallelProjection())
  {
    return 16.0 * ulp; // one direction for every ray, no eye
  }
  // A perspective ray's direction is its start (a vertex of VTK's box,
  // stored in float, interpolated) minus the eye (the float camera position
  // through the float inverse volume matrix): a difference off by a few ulps
  // (an estimate, 8: half an ulp for each stored value and each rounded
  // matrix element, the rest for the interpolation and the matrix
  // product's sums), so the ray turns by up to 8 ulp / D radians, D the
  // distance from the eye to where the ray starts, and strays by that times
  // its length from the eye. When the near plane cuts the box VTK starts the
  // rays on it, moved further by 0.001 of the clipping range in dataset
  // units along the plane's dataset normal (vtkOpenGLGPUVolumeRayCastMapper's
  // camera-inside geometry): |M^T view| times that in world units, M the
  // volume matrix; else on the box, beyond the near plane.
  double nearest = 0.0, farthest = 0.0;
  bool cut = false;
  EyeDistancesInVoxels(ren, indexToWorld, dims, nearest, farthest, cut);
  const double* range = camera->GetClippingRange();
  double start = range[0];
  if (cut)
  {
    double view[3], datasetNormal[3] = { 0.0, 0.0, 0.0 };
    camera->GetDirectionOfProjection(view);
    for (int c = 0; c < 3; ++c)
    {
      for (int r = 0; r < 3; ++r)
      {
        datasetNormal[c] += volumeMatrix->GetElement(r, c) * view[r];
      }
    }
    start += vtkMath::Norm(datasetNormal) *
      std::max((range[1] - range[0]) * 0.001,
        static_cast<double>(std::numeric_limits<float>::epsilon()) * 1000.0);
  }
  start = std::max({ start / VoxelSize(indexToWorld), nearest - 1.0, 1e-30 });
  return 16.0 * ulp + 8.0 * ulp * farthest / start;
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
  int grid[3];
  vtkDataArray* ranges = this->CurrentRanges(grid);
  const int* dims = this->Internal->Dimensions;
  const int size = this->Internal->BrickSize;
  const int nc = ranges->GetNumberOfComponents() / 2;
  // Bricks whose grown cube (vtkBrickEntryExitRenderer::GetMargin) may
  // contain the eye, with half a voxel to spare.
  const double reach = this->EntryExit->GetMargin() + 0.5;
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    const double q = p[a] / p[3];
    const double first = std::floor((q - reach) / size);
    const double last = std::floor((q + reach) / size);
    if (last < 0 || first > grid[a] - 1 || q > dims[a] - 1 + reach)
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
        double low[4] = { 0, 0, 0, 0 }, high[4] = { 0, 0, 0, 0 };
        for (int c = 0; c < std::min(nc, 4); ++c)
        {
          low[c] = this->ScalarMappings[c]->MapLow(ranges->GetComponent(b, 2 * c));
          high[c] = this->ScalarMappings[c]->MapHigh(ranges->GetComponent(b, 2 * c + 1));
        }
        if (this->Classifier->IsVisible(low, high))
        {
          return true;
        }
      }
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  // GPURender() replaces this if the superclass accepts the input.
  this->SetFallback("not rendered: the input was rejected (see VTK's error)");
  this->Superclass::Render(ren, vol);
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeMapper::GPURender(vtkRenderer* ren, vtkVolume* vol)
{
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (this->LastWindow && this->LastWindow != window)
  {
    // One mapper shown in several windows: the GL resources (ours and the
    // superclass's) live in one context, so re-create them in the new one.
    this->ReleaseGraphicsResources(this->LastWindow);
    window->MakeCurrent();
  }
  this->LastWindow = window;
  this->SampleCounter->Invalidate();
  std::string reason;
  int emptyRays = vtkBrickSkippingPolicy::DISCARD;
  const vtkBrickSkippingPolicy::Decision* decision = nullptr;
  if (!this->EmptySpaceSkipping && !this->SampleCounting)
  {
    reason = "empty-space skipping is off";
  }
  else
  {
    // Counting without skipping still needs the bricks and the cull (for the
    // samples inside surviving bricks).
    decision = &this->Decide(ren, vol);
    reason = decision->Reason;
    emptyRays = decision->EmptyRays;
    if (reason.empty() && this->FitsInOneBrick(*decision))
    {
      // One brick is visible (nothing to skip) or not (VTK's rays are all
      // transparent anyway): no brick work can pay off.
      reason = "the volume fits in one brick: nothing to skip";
    }
    if (reason.empty())
    {
      window->MakeCurrent();
      this->BeginCostFrame(ren, vol, window, *decision);
      if (!this->UpdateBricks(window, *decision))
      {
        reason = "brick ranges unavailable";
      }
      else if (!this->UpdateCull(window, *decision, vol))
      {
        reason = "cull unavailable";
      }
      else if (!this->Internal->Chosen && !this->ChooseConfiguration(window, *decision, vol))
      {
        reason = "cull unavailable";
      }
    }
  }

  // Every brick visible: nothing can be skipped, so no per-frame work (the
  // pass stays attached with its code switched off by a uniform, so that an
  // opacity edit in and out of this state does not rebuild VTK's shader).
  const bool nothingToSkip =
    reason.empty() && this->Culler->GetNumberOfVisibleBricks() == this->Culler->GetNumberOfBricks();
  bool skipping = reason.empty() && this->EmptySpaceSkipping && !nothingToSkip;
  this->RayCastPass->SetEmptyRays(emptyRays);
  const bool keepRayEnd = decision && decision->KeepRayEnd;
  this->RayCastPass->SetKeepRayEnd(keepRayEnd);

  // The ray grid: the viewport VTK will read, divided by ImageSampleDistance
  // exactly as the superclass divides it.
  int viewport[4] = { 0, 0, 0, 0 };
  int gridSize[2] = { 1, 1 };
  vtkNew<vtkMatrix4x4> indexToWorld;
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetTransformedInput(0));
  if (reason.empty())
  {
    window->GetState()->vtkglGetIntegerv(GL_VIEWPORT, viewport);
    gridSize[0] = viewport[2];
    gridSize[1] = viewport[3];
    if (this->ImageSampleDistance != 1.f)
    {
      gridSize[0] = static_cast<int>(gridSize[0] / this->ImageSampleDistance);
      gridSize[1] = static_cast<int>(gridSize[1] / this->ImageSampleDistance);
    }
    vtkNew<vtkMatrix4x4> volumeMatrix, indexToDataset;
    IndexToWorld(input, vol, volumeMatrix, indexToDataset, indexToWorld);
    const double precision = this->PrecisionMargin(ren, volumeMatrix, indexToDataset, indexToWorld);
    const int* dims = this->Internal->Dimensions;
    const double largest = std::max({ dims[0], dims[1], dims[2] });
    if (!(precision < largest))
    {
      // Every brick would grow over the whole volume: nothing to skip, and
      // VTK's own frame is the one to show.
      std::ostringstream why;
      why << "VTK's rays are set up too imprecisely to skip exactly here (they may stray by "
          << precision << " voxels: the volume or the camera lies far from the origin for how "
          << "close the camera is to where the rays start)";
      reason = why.str();
      skipping = false;
    }
    this->EntryExit->SetMargin(vtkBrickEntryExitRenderer::CubeMargin + precision);
  }
  this->RayCastPass->SetSkipping(skipping);
  if (skipping)
  {
    vtkNew<vtkMatrix4x4> worldToClip;
    worldToClip->DeepCopy(
      ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1));
    vtkNew<vtkMatrix4x4> indexToClip;
    vtkMatrix4x4::Multiply4x4(worldToClip, indexToWorld, indexToClip);
    this->FrameTimer->BeginPhase(vtkBrickFrameTimer::ENTRY_EXIT);
    const bool rendered = this->EntryExit->Render(window, this->Culler, indexToClip,
      this->Internal->BrickSize, this->Internal->Dimensions, gridSize[0], gridSize[1]);
    this->FrameTimer->EndPhase(vtkBrickFrameTimer::ENTRY_EXIT);
    if (!rendered)
    {
      reason = "entry/exit rendering unavailable";
    }
    else
    {
      vtkMatrix4x4::Invert(worldToClip, this->Internal->WindowToWorld);
      vtkNew<vtkMatrix4x4> windowToIndex;
      vtkMatrix4x4::Invert(indexToClip, windowToIndex);
      this->RayCastPass->SetWindowToIndex(windowToIndex);
      this->Internal->GridSize[0] = gridSize[0];
      this->Internal->GridSize[1] = gridSize[1];
      this->RayCastPass->SetEntryFromRayStart(this->CameraInsideVisibleBrick(ren, indexToWorld));
    }
  }
  else if (reason.empty())
  {
    // The samplers stay bound to valid textures (their content is unused).
    this->EntryExit->Allocate(window, 1, 1);
  }
  if (reason.empty())
  {
    this->RayCastPass->SetDepthTextures(
      this->EntryExit->GetEntryTexture(), this->EntryExit->GetExitTexture());
  }

  if (!reason.empty())
  {
    this->SetFallback(reason);
  }
  else if (!this->EmptySpaceSkipping)
  {
    this->SetFallback("empty-space skipping is off");
  }
  else
  {
    this->SetFallback(nothingToSkip ? "every brick is visible: nothing to skip" : "");
  }
  // Leaping and counting map texture coordinates to the brick lattice; a
  // volume in texture blocks maps them per block (point data: partitioned
  // cell data falls back).
  const bool blocks = reason.empty() && this->Partitioned();
  // Isosurfaces leap from a taken sample, and only with at most two contour
  // values: VTK's contour index moves by one per sample, and with more it
  // can lag behind by more than the one sample a leap keeps (see
  // vtkBrickRayCastLeap.glsl).
  const bool iso = this->BlendMode == ISOSURFACE_BLEND;
  const bool leapable = !keepRayEnd &&
    (!iso || vol->GetProperty()->GetIsoSurfaceValues()->GetNumberOfContours() <= 2);
  // The leap the cost model chose for this frame (ChooseConfiguration()).
  const bool leapWanted = this->Internal->Chosen
    ? this->Internal->ChosenLeap
    : this->LeapingPays(this->Census, this->InteriorLeapingActive);
  this->InteriorLeapingActive = skipping && leapable && this->InteriorLeaping &&
    this->Internal->CensusValid && leapWanted;
  // Skipping within the tolerance leaps over faint bricks too (entries and
  // exits stay those of the exact cull), also when every brick is visible.
  this->LastSkippingError = 0.0;
  this->SkippingToleranceReason.clear();
  if (this->SkippingTolerance > 0.0)
  {
    if (!reason.empty() || !this->EmptySpaceSkipping)
    {
      this->SkippingToleranceReason = "no skipping in this frame";
    }
    else if (blocks)
    {
      // VTK casts one ray per block: each would spend the whole budget.
      this->SkippingToleranceReason = "the volume is split into texture blocks";
    }
    else if (!leapable || this->BlendMode != COMPOSITE_BLEND)
    {
      this->SkippingToleranceReason = "only composite blending skips within a tolerance";
    }
    else
    {
      this->LastSkippingError = this->UpdateFaintSkipping(window, ren, vol, *decision);
    }
  }
  if (this->LastSkippingError <= 0.0)
  {
    this->RayCastPass->SetFaintSkipping(nullptr, 0.0, 1.0);
  }
  this->RayCastPass->SetLeaping(
    this->InteriorLeapingActive || this->RayCastPass->GetFaintSkipping(), !iso);
  const bool counting = this->SampleCounting && reason.empty();
  if (reason.empty())
  {
    // Bound whenever the pass is attached: the sampler is live in the shader
    // even while the leap is switched off.
    int grid[3];
    this->CurrentRanges(grid);
    const int* dims = this->Internal->Dimensions;
    double scale[3], offset[3];
    for (int a = 0; a < 3; ++a)
    {
      // Texture coordinate to point index: texel centres sit on the points
      // (point data), or the texture spans the cells (cell data).
      scale[a] = decision->CellScalars ? dims[a] - 1 : dims[a];
      offset[a] = decision->CellScalars ? 0.0 : -0.5;
    }
    this->RayCastPass->SetBrickLattice(
      this->Culler->GetOccupancyTexture(), scale, offset, this->Internal->BrickSize, grid);
    int extent[6];
    input->GetExtent(extent);
    const int extentMin[3] = { extent[0], extent[2], extent[4] };
    this->RayCastPass->SetTextureBlocks(blocks, extentMin);
  }
  if (counting)
  {
    const bool nonEmpty = decision->Rule == vtkBrickClassifier::ANY_OPACITY &&
      (this->BlendMode == COMPOSITE_BLEND || this->BlendMode == ADDITIVE_BLEND);
    this->RayCastPass->SetCounting(true, decision->NumberOfComponents,
      vol->GetProperty()->GetIndependentComponents() != 0, nonEmpty);
  }
  else
  {
    this->RayCastPass->SetCounting(false, 1, false, false);
  }
  if (!reason.empty() || (!this->EmptySpaceSkipping && !counting))
  {
    this->RayCastPass->EndFrame(); // not attached: holds nothing
    this->EndCostFrame(false);
    this->Superclass::GPURender(ren, vol);
    return;
  }

  // Attach the pass for this render only (the policy has made sure no other
  // render pass edits this volume's ray caster).
  vtkInformation* keys = vol->GetPropertyKeys();
  if (!keys)
  {
    vtkNew<vtkInformation> newKeys;
    vol->SetPropertyKeys(newKeys);
    keys = newKeys;
  }
  keys->Append(vtkOpenGLRenderPass::RenderPasses(), this->RayCastPass);

  if (counting && !this->SampleCounter->Begin(window, gridSize[0], gridSize[1]))
  {
    vtkErrorMacro("Sample counting unavailable.");
  }
  this->FrameTimer->BeginPhase(vtkBrickFrameTimer::RAY_CAST);
  this->Superclass::GPURender(ren, vol); // ends in glFinish()
  this->FrameTimer->EndPhase(vtkBrickFrameTimer::RAY_CAST);
  if (counting)
  {
    this->SampleCounter->End();
  }
  this->EndCostFrame(skipping && !counting);

  // The pass keeps no texture past the frame (the superclass's
  // LastRenderPassInfo holds the pass until the mapper goes).
  this->RayCastPass->EndFrame();
  // Remove the pass by value, as vtkOpenGLRenderPass::PostRender does: VTK
  // 9.2's vtkInformationObjectBaseVectorKey::Append registers the value twice
  // (an explicit Register beside the vector's smart pointer) and only
  // Remove(info, value) undoes both; removing the whole key would leak one
  // reference to the pass per frame.
  keys->Remove(vtkOpenGLRenderPass::RenderPasses(), this->RayCastPass);
  if (keys->Length(vtkOpenGLRenderPass::RenderPasses()) == 0)
  {
    keys->Remove(vtkOpenGLRenderPass::RenderPasses());
  }
}

//------------------------------------------------------------------------------
namespace
{
// The kind of sample a frame takes: everything that changes what one sample
// costs (a gradient costs six more volume reads; shading adds lighting).
std::string SampleKind(vtkVolumeProperty* property, int blendMode, int components, double& weight)
{
  const bool independent = property->GetIndependentComponents() != 0;
  const bool tf2d = property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D;
  bool shade = false, gradientOpacity = false;
  for (int c = 0; c < (independent ? components : 1); ++c)
  {
    shade = shade || property->GetShade(c);
    gradientOpacity =
      gradientOpacity || (property->HasGradientOpacity(c) && !property->GetDisableGradientOpacity(c));
  }
  weight = (shade || gradientOpacity || tf2d) ? vtkBrickCostModel::GradientSampleWeight : 1.0;
  std::ostringstream kind;
  kind << "blend" << blendMode << (shade ? "-shaded" : "") << (gradientOpacity ? "-gradop" : "")
       << (tf2d ? "-tf2d" : "") << "-c" << components << (independent ? "i" : "")
       << (property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION ? "-nearest" : "");
  return kind.str();
}
}

//------------------------------------------------------------------------------
double vtkBrickVertexVolumeMapper::ActualSampleDistance(vtkVolume* vol)
{
  // As vtkOpenGLGPUVolumeRayCastMapper::vtkInternal::UpdateSamplingDistance
  // (the reduction factor of the last frame).
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetTransformedInput(0));
  double spacing[3];
  input->GetSpacing(spacing);
  if (!this->AutoAdjustSampleDistances)
  {
    if (this->LockSampleDistanceToInputSpacing)
    {
      int extent[6];
      input->GetExtent(extent);
      const float d = static_cast<float>(this->SpacingAdjustedSampleDistance(spacing, extent));
      const float sample = this->SampleDistance;
      return (sample / d < 0.999f || sample / d > 1.001f) ? d : this->SampleDistance;
    }
    return this->SampleDistance;
  }
  vtkNew<vtkMatrix4x4> model;
  vol->GetModelToWorldMatrix(model);
  double minimum = VTK_DOUBLE_MAX;
  for (int i = 0; i < 3; ++i)
  {
    double norm2 = 0.0;
    for (int r = 0; r < 3; ++r)
    {
      norm2 += model->GetElement(r, i) * model->GetElement(r, i);
    }
    minimum = std::min(minimum, std::abs(spacing[i] * std::sqrt(norm2)));
  }
  double distance = minimum;
  if (this->ReductionFactor < 1.0 && this->ReductionFactor != 0.0)
  {
    distance /= this->ReductionFactor;
  }
  return distance;
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeMapper::BeginCostFrame(vtkRenderer* ren, vtkVolume* vol,
  vtkOpenGLRenderWindow* window, const vtkBrickSkippingPolicy::Decision& decision)
{
  Internals& in = *this->Internal;
  in.CostFrame = true;
  in.Chosen = in.FrameSwitched = in.FrameCompiles = false;
  in.FrameChange = 0;
  in.FrameId = -1;
  if (in.DeviceKey.empty())
  {
    // The device: what the constants are remembered by.
    auto text = [](GLenum name) {
      const GLubyte* value = glGetString(name);
      return value ? std::string(reinterpret_cast<const char*>(value)) : std::string("?");
    };
    in.DeviceKey = text(GL_VENDOR) + " | " + text(GL_RENDERER) + " | " + text(GL_VERSION);
  }
  if (!in.DeviceLoaded && this->RememberCosts && this->CostLearning)
  {
    in.DeviceLoaded = true;
    std::map<std::string, std::vector<double>> state;
    if (this->CostCache->Load(in.DeviceKey, state))
    {
      this->CostModel->SetState(state);
      this->CostsRemembered = true;
    }
  }
  if (this->CostLearning)
  {
    in.FrameId = this->FrameTimer->BeginFrame(window, in.CalibrateNext);
    // What came in by now (the last frame, if its results are ready) is
    // learned before this frame chooses: an exploration's second frame
    // decides whether it stays.
    this->LearnCompletedFrames();
  }

  // The view: direction, pixels per cell across the rays and samples per
  // cell along them, on the ray grid (the viewport over ImageSampleDistance).
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetTransformedInput(0));
  int viewport[4] = { 0, 0, 0, 0 };
  window->GetState()->vtkglGetIntegerv(GL_VIEWPORT, viewport);
  double grid[2] = { static_cast<double>(viewport[2]), static_cast<double>(viewport[3]) };
  if (this->ImageSampleDistance != 1.f)
  {
    grid[0] = static_cast<int>(grid[0] / this->ImageSampleDistance);
    grid[1] = static_cast<int>(grid[1] / this->ImageSampleDistance);
  }
  vtkNew<vtkMatrix4x4> indexToWorld, volumeMatrix, indexToDataset;
  IndexToWorld(input, vol, volumeMatrix, indexToDataset, indexToWorld);
  double linear[3][3], inverse[3][3];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      linear[r][c] = indexToWorld->GetElement(r, c);
    }
  }
  const double determinant = std::abs(vtkMath::Determinant3x3(linear));
  const double worldSample = std::max(this->ActualSampleDistance(vol), 1e-30);
  vtkCamera* camera = ren->GetActiveCamera();
  int dims[3];
  input->GetDimensions(dims);
  double centre[4] = { 0.5 * (dims[0] - 1), 0.5 * (dims[1] - 1), 0.5 * (dims[2] - 1), 1.0 };
  indexToWorld->MultiplyPoint(centre, centre);
  double direction[3];
  camera->GetDirectionOfProjection(direction);
  double pixelsPerWorld = 0.0;
  if (camera->GetParallelProjection())
  {
    pixelsPerWorld = grid[1] / (2.0 * std::max(camera->GetParallelScale(), 1e-30));
  }
  else
  {
    const double* eye = camera->GetPosition();
    double toCentre[3] = { centre[0] - eye[0], centre[1] - eye[1], centre[2] - eye[2] };
    const double depth = vtkMath::Dot(toCentre, direction);
    const double extent = std::max(
      { std::abs(determinant) > 0.0 ? std::cbrt(determinant * dims[0] * dims[1] * dims[2]) : 1.0,
        1e-30 });
    // Not closer than a tenth of the volume's size (a camera inside it).
    const double distance = std::max(depth, 0.1 * extent);
    if (vtkMath::Norm(toCentre) > 0.0 && depth > 0.0)
    {
      vtkMath::Normalize(toCentre);
      std::copy(toCentre, toCentre + 3, direction);
    }
    const double angle = vtkMath::RadiansFromDegrees(camera->GetViewAngle());
    pixelsPerWorld = grid[1] / (2.0 * distance * std::tan(0.5 * angle));
  }
  vtkBrickCostModel::View& view = in.View;
  in.ViewValid = determinant > 0.0;
  if (in.ViewValid)
  {
    vtkMath::Invert3x3(linear, inverse);
    double u[3];
    vtkMath::Multiply3x3(inverse, direction, u);
    vtkMath::Normalize(u);
    double along[3];
    vtkMath::Multiply3x3(linear, u, along);
    const double length = std::max(vtkMath::Norm(along), 1e-30); // world per cell along u
    std::copy(u, u + 3, view.Direction);
    view.PixelsPerArea = pixelsPerWorld * pixelsPerWorld * determinant / length;
    view.SamplesPerLength = length / worldSample;
    view.GridPixels = grid[0] * grid[1];
  }

  // The kind of sample; and what changes what a sample costs: a change
  // refreshes the policy (its measurements no longer say what the
  // configurations cost).
  const int components = std::min(decision.NumberOfComponents, 4);
  in.Kind = SampleKind(vol->GetProperty(), this->BlendMode, components, in.KindWeight);
  this->CostModel->SetSampleKind(in.Kind, in.KindWeight);
  this->CostModel->SetSampleWeight(in.KindWeight);
  std::ostringstream regime;
  double minimumSpacing = VTK_DOUBLE_MAX;
  for (int c = 0; c < 3; ++c)
  {
    minimumSpacing = std::min(minimumSpacing,
      std::sqrt(linear[0][c] * linear[0][c] + linear[1][c] * linear[1][c] + linear[2][c] * linear[2][c]));
  }
  regime << in.Kind << " d" << std::lround(4.0 * std::log2(worldSample / std::max(minimumSpacing, 1e-30)))
         << " g" << grid[0] << "x" << grid[1] << " a" << this->AutoAdjustSampleDistances << " m"
         << std::setprecision(4) << linear[0][0] << "," << linear[1][1] << "," << linear[2][2] << ","
         << determinant;
  if (regime.str() != in.Regime)
  {
    if (!in.Regime.empty())
    {
      this->CostExplorer->Refresh();
      this->CostModel->ResetCorrections();
    }
    in.Regime = regime.str();
  }
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeMapper::ChooseConfiguration(
  vtkOpenGLRenderWindow* window, const vtkBrickSkippingPolicy::Decision& decision, vtkVolume* vol)
{
  Internals& in = *this->Internal;
  in.Chosen = true;
  if (!in.CensusValid || !in.CostFrame || !in.ViewValid)
  {
    in.ChosenLeap = this->LeapingPays(this->Census, this->InteriorLeapingActive);
    return true;
  }
  // Leaping: possible (also in texture blocks), for isosurfaces with at
  // most two contour values; forced (threshold < 0) wherever there are
  // culled bricks between visible ones.
  const bool iso = this->BlendMode == ISOSURFACE_BLEND;
  // (MIP/MinIP that keep their ray end do not leap: vtkBrickSkippingPolicy.)
  const bool leapable = !decision.KeepRayEnd &&
    (!iso || vol->GetProperty()->GetIsoSurfaceValues()->GetNumberOfContours() <= 2);
  const bool possible = this->InteriorLeaping && leapable;
  const bool forced = this->InteriorLeapingThreshold < 0.0;
  const bool leapingNow = in.Configuration >= 0 ? in.ChosenLeap : false;
  const std::string variantNow = in.Kind + (leapingNow ? " leap" : "");
  const bool nowCompiled = in.CompiledVariants.count(variantNow) > 0;

  // A size at which every brick is visible renders as the superclass
  // (nothing to skip, no frame measured): not a candidate while another
  // size skips something.
  bool someSizeSkips = false;
  for (int k = 0; k < NumberOfCandidateSizes; ++k)
  {
    vtkBrickVisibilityCensus* census = this->Censuses[k];
    someSizeSkips = someSizeSkips ||
      (census->GetRaysCounted() && census->GetNumberOfVisibleBricks() < census->GetNumberOfBricks());
  }
  std::vector<vtkBrickCostExplorer::Candidate> candidates(2 * NumberOfCandidateSizes);
  std::vector<vtkBrickCostModel::Features> features(candidates.size());
  std::vector<vtkBrickCostModel::Prediction> predictions(candidates.size());
  std::vector<int> sizes(candidates.size(), 0);
  for (int k = 0; k < NumberOfCandidateSizes; ++k)
  {
    const int size = this->RequestedBrickSize > 0 ? in.BrickSize : SmallestAutomaticBrickSize << k;
    vtkBrickVisibilityCensus* census = this->Censuses[k];
    if ((this->RequestedBrickSize > 0 && k > 0) || !census->GetRaysCounted())
    {
      continue;
    }
    if (someSizeSkips && census->GetNumberOfVisibleBricks() == census->GetNumberOfBricks())
    {
      continue;
    }
    const bool gaps = census->GetNumberOfEnclosedGaps() > 0;
    for (int leap = 0; leap < 2; ++leap)
    {
      const int index = 2 * k + leap;
      vtkBrickCostExplorer::Candidate& c = candidates[index];
      c.Admissible = leap ? (possible && gaps) : !(possible && gaps && forced);
      if (!c.Admissible ||
        !this->CostModel->ComputeFeatures(census, size, leap != 0, in.View, features[index]))
      {
        c.Admissible = false;
        continue;
      }
      sizes[index] = size;
      predictions[index] = this->CostModel->Predict(features[index], index);
      c.Mean = predictions[index].Mean;
      c.Sd = predictions[index].Sd;
      // The switch: bricks uploaded and culled, and what the first frame in
      // the new configuration costs beyond the next (its new bricks, the
      // leap turned on or off; measured on this device, see LearnChange()).
      c.SwitchCost = 0.0;
      if (size != in.BrickSize && !this->HasSpareBricks(window, size))
      {
        c.SwitchCost += this->CostModel->PredictBrickSwitch(census->GetNumberOfBricks()) +
          this->CostModel->PredictChange(vtkBrickCostModel::CHANGE_BRICKS, this->LastMeasuredFrameTime);
      }
      if (in.Configuration >= 0 && (leap != 0) != leapingNow)
      {
        c.SwitchCost +=
          this->CostModel->PredictChange(vtkBrickCostModel::CHANGE_LEAP, this->LastMeasuredFrameTime);
      }
      // A variant compiled for the first time costs a compile, unless the
      // one in use must be compiled anyway (a new kind of sample).
      const std::string variant = in.Kind + (leap ? " leap" : "");
      if (in.CompiledVariants.count(variant) == 0 && nowCompiled)
      {
        c.SwitchCost += this->CostModel->GetCompileCost();
      }
      // Turning the leap on must save InteriorLeapingThreshold of the frame;
      // off, that less 0.05 (the hysteresis of the threshold).
      if (in.Configuration >= 0 && (leap != 0) != leapingNow)
      {
        c.Margin = leap ? std::max(this->InteriorLeapingThreshold, 0.0)
                        : std::max(this->InteriorLeapingThreshold - 0.05, 0.0);
      }
      if (!predictions[index].Scaled)
      {
        c.Sd = 0.0; // nothing measured: the prior ranks, it does not explore
      }
    }
  }
  const int current = (in.Configuration >= 0 && sizes[in.Configuration] == in.BrickSize)
    ? in.Configuration
    : (in.Configuration >= 0 ? 2 * this->CensusSlot(in.BrickSize) + (leapingNow ? 1 : 0) : -1);
  const bool scaled = current >= 0 && predictions[current].Scaled;
  in.Candidates = candidates;
  in.CandidateSizes = sizes;
  in.CandidateSamples.resize(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i)
  {
    in.CandidateSamples[i] = candidates[i].Admissible ? features[i].Samples : -1.0;
  }
  const int chosen = this->CostExplorer->Choose(candidates, current,
    scaled && this->CostLearning ? this->LastMeasuredFrameTime : -1.0, this->CostLearning);
  this->LastFrameExplored = this->CostExplorer->GetExploring() || this->CostExplorer->GetReturning();
  if (chosen < 0)
  {
    in.ChosenLeap = false;
    return true;
  }
  const int size = sizes[chosen];
  int change = 0;
  if (in.Configuration >= 0 && chosen != in.Configuration)
  {
    if (size != in.BrickSize && !this->HasSpareBricks(window, size))
    {
      change |= 1 << vtkBrickCostModel::CHANGE_BRICKS;
    }
    if ((chosen % 2 == 1) != leapingNow)
    {
      change |= 1 << vtkBrickCostModel::CHANGE_LEAP;
    }
  }
  if (size != in.BrickSize)
  {
    if (!this->SwitchBrickSize(window, decision, size))
    {
      return false;
    }
    in.FrameSwitched = true;
    this->Census = this->Censuses[this->CensusSlot(size)];
  }
  if (!this->CostExplorer->GetExploring() && !this->CostExplorer->GetReturning())
  {
    this->DropSpareBricks(); // settled: the other size's bricks are not needed
  }
  if (chosen != in.Configuration)
  {
    in.FramesSinceChange = 0;
  }
  // A change's first frame and the frame after it are timed on the clock
  // (whatever the queries' trust: the queries do not see the work a
  // driver does on the CPU), to learn what the change costs.
  in.FrameChange = change;
  if (change != 0 && in.FrameId >= 0)
  {
    this->FrameTimer->CalibrateRest();
  }
  in.Configuration = chosen;
  this->Configuration = chosen;
  in.ChosenLeap = (chosen % 2) == 1;
  const std::string variant = in.Kind + (in.ChosenLeap ? " leap" : "");
  if (in.CompiledVariants.insert(variant).second)
  {
    in.FrameCompiles = true;
  }
  in.FrameFeatures = features[chosen];
  in.FramePredictedRayCast = predictions[chosen].Scaled ? predictions[chosen].RayCast : -1.0;
  this->LastPredictedFrameTime = predictions[chosen].Scaled ? predictions[chosen].Mean : -1.0;
  return true;
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeMapper::SwitchBrickSize(
  vtkOpenGLRenderWindow* window, const vtkBrickSkippingPolicy::Decision& decision, int size)
{
  Internals& in = *this->Internal;
  Internals::SpareBricks& spare = in.Spare;
  // The bricks in use become the spare; the spare's, if they are the size
  // asked for, come back without an upload.
  const bool resident = this->HasSpareBricks(window, size);
  Internals::SpareBricks left;
  left.Culler = this->Culler;
  left.BrickSize = in.GPUBricksValid ? in.BrickSize : 0;
  left.MappingKey = in.MappingKey;
  left.BricksVersion = in.BricksVersion;
  left.CullKey = in.CullKey;
  left.CulledBricksVersion = in.CulledBricksVersion;
  in.BrickSize = size;
  if (resident)
  {
    this->Culler = spare.Culler;
    in.MappingKey = spare.MappingKey;
    in.BricksVersion = spare.BricksVersion;
    in.CullKey = spare.CullKey;
    in.CulledBricksVersion = spare.CulledBricksVersion;
    in.GPUBricksValid = true;
    spare = left;
    // Culled for this classification already, unless it changed since (or
    // the bricks were left before their first cull).
    if (!in.CullFollows &&
      (in.CullDirty || in.CullKey != decision.Key || in.CulledBricksVersion != in.BricksVersion ||
        !this->Culler->HasCulled()))
    {
      if (!this->Culler->Cull(window, this->Classifier))
      {
        return false;
      }
      in.CullKey = decision.Key;
      in.CulledBricksVersion = in.BricksVersion;
    }
    ++this->BrickSwitchCount;
    return true;
  }
  // Uploaded, and culled unless the cull of a new classification follows
  // anyway; the switch's time teaches the cost model what a switch costs.
  const auto start = std::chrono::steady_clock::now();
  this->Culler = spare.Culler && spare.Culler != left.Culler ? spare.Culler
                                                             : vtkSmartPointer<vtkBrickCuller>::New();
  spare = left;
  in.GPUBricksValid = false;
  if (!this->UploadBricks(window, decision))
  {
    return false;
  }
  ++this->BrickSwitchCount;
  if (!in.CullFollows)
  {
    if (!this->Culler->Cull(window, this->Classifier))
    {
      return false;
    }
    in.CullKey = decision.Key;
    in.CulledBricksVersion = in.BricksVersion;
    const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    this->CostModel->ObserveBrickSwitch(this->Culler->GetNumberOfBricks(), ms);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeMapper::HasSpareBricks(vtkOpenGLRenderWindow* window, int size) const
{
  const Internals::SpareBricks& spare = this->Internal->Spare;
  return spare.Culler && spare.BrickSize == size && spare.Culler->GetContext() == window &&
    spare.Culler->GetNumberOfBricks() > 0 && spare.MappingKey == this->Internal->MappingKey;
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeMapper::DropSpareBricks()
{
  Internals::SpareBricks& spare = this->Internal->Spare;
  if (spare.Culler && spare.Culler->GetContext())
  {
    spare.Culler->ReleaseGraphicsResources(spare.Culler->GetContext());
  }
  spare = Internals::SpareBricks();
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeMapper::EndCostFrame(bool measured)
{
  Internals& in = *this->Internal;
  if (!in.CostFrame)
  {
    return;
  }
  in.CostFrame = false;
  if (in.FrameId < 0)
  {
    return; // not learning
  }
  this->FrameTimer->EndFrame();
  if (measured && in.Configuration >= 0 && in.Chosen)
  {
    Internals::PendingFrame pending;
    pending.Id = in.FrameId;
    pending.Configuration = in.Configuration;
    pending.Compiles = in.FrameCompiles;
    pending.Change = in.FrameChange;
    pending.Refreshes = this->CostExplorer->GetNumberOfRefreshes();
    pending.Clean = !in.FrameSwitched && !in.FrameCompiles && in.FrameChange == 0 && in.Frames > 0;
    pending.PredictedRayCast = in.FramePredictedRayCast;
    pending.Features = in.FrameFeatures;
    in.Pending.push_back(pending);
    while (in.Pending.size() > 2 * vtkBrickFrameTimer::RingSize)
    {
      in.Pending.pop_front();
    }
  }
  ++in.Frames;

  this->LearnCompletedFrames();

  // Calibrate (glFinish around each phase) the first frames; the frame
  // after a change of configuration (the change's own frame is calibrated
  // from its choice on: the two tell what the change costs, LearnChange());
  // and, while some phase's queries are not trusted, the three frames after
  // a change (a prediction several times off is corrected on its second
  // outlier in a row), the frames while exploring and every 16th; never
  // every frame.
  const bool untrusted = !this->FrameTimer->GetPhaseTrusted(vtkBrickFrameTimer::ENTRY_EXIT) ||
    !this->FrameTimer->GetPhaseTrusted(vtkBrickFrameTimer::RAY_CAST);
  in.CalibrateNext = in.Frames < 3 || in.FrameChange != 0 ||
    (untrusted &&
      (in.FramesSinceChange < 3 || this->CostExplorer->GetExploring() || in.Frames % 16 == 0));
  ++in.FramesSinceChange;
  // Remember the device once calibrated, then now and then.
  const int observations = this->CostModel->GetNumberOfObservations();
  if ((this->CostExplorer->GetCalibrated() && !in.WasCalibrated && observations >= 4) ||
    observations - in.ObservationsStored >= 200)
  {
    in.WasCalibrated = in.WasCalibrated || this->CostExplorer->GetCalibrated();
    this->RememberDeviceCosts(true);
  }
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeMapper::LearnCompletedFrames()
{
  Internals& in = *this->Internal;
  vtkBrickFrameTimer::Frame frame;
  while (this->FrameTimer->PopCompletedFrame(frame))
  {
    while (!in.Pending.empty() && in.Pending.front().Id < frame.Id)
    {
      in.Pending.pop_front();
    }
    if (in.Pending.empty() || in.Pending.front().Id != frame.Id)
    {
      continue;
    }
    const Internals::PendingFrame pending = in.Pending.front();
    in.Pending.pop_front();
    // A phase's time: its query where the queries agree with the clock,
    // else the clock of a calibrating frame.
    auto phase = [&](int p) {
      if (this->FrameTimer->GetPhaseTrusted(p) && frame.GPU[p] > 0.0)
      {
        return frame.GPU[p];
      }
      return frame.CPU[p] > 0.0 ? frame.CPU[p] : -1.0;
    };
    const double rayCast = phase(vtkBrickFrameTimer::RAY_CAST);
    const double entryExit = phase(vtkBrickFrameTimer::ENTRY_EXIT);
    // A change's frame and the next on one clock: the CPU's where
    // calibrated (it sees the driver's work too), else the phases'.
    const bool clocked = frame.Calibrated && frame.CPU[vtkBrickFrameTimer::RAY_CAST] >= 0.0;
    this->LearnChange(frame.Id, clocked,
      clocked ? frame.CPU[vtkBrickFrameTimer::RAY_CAST] +
          std::max(frame.CPU[vtkBrickFrameTimer::ENTRY_EXIT], 0.0)
              : (rayCast > 0.0 && entryExit >= 0.0 ? rayCast + entryExit : -1.0),
      pending.Configuration, pending.Change, pending.Refreshes, pending.Clean, pending.Compiles);
    if (frame.Id == 0 && rayCast > 0.0)
    {
      in.FirstFrameRayCast = rayCast; // compiles VTK's program, uploads the volume
    }
    if (pending.Compiles && rayCast > 0.0 && pending.PredictedRayCast > 0.0)
    {
      this->CostModel->ObserveCompile(std::max(rayCast - pending.PredictedRayCast, 0.0));
    }
    if (pending.Clean && (rayCast > 0.0 || entryExit > 0.0))
    {
      if (in.FirstFrameRayCast > 0.0 && rayCast > 0.0)
      {
        // The first frame's excess: a compile (and the volume's upload).
        this->CostModel->ObserveCompile(std::max(in.FirstFrameRayCast - rayCast, 0.0));
        in.FirstFrameRayCast = -1.0;
      }
      if (this->CostModel->Observe(pending.Features, pending.Configuration, rayCast, entryExit))
      {
        this->CostExplorer->RecordMeasurement(pending.Configuration);
      }
      const vtkBrickCostModel::Prediction predicted =
        this->CostModel->Predict(pending.Features, pending.Configuration);
      if (rayCast > 0.0 && predicted.Scaled)
      {
        this->LastMeasuredFrameTime = rayCast + (entryExit > 0.0 ? entryExit : predicted.EntryExit);
      }
    }
  }
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeMapper::LearnChange(long long frameId, bool clocked, double ms,
  int configuration, int change, int refreshes, bool clean, bool compiles)
{
  Internals& in = *this->Internal;
  const Internals::ChangeFrame first = in.LastChange;
  in.LastChange = Internals::ChangeFrame();
  if (change != 0)
  {
    if (!compiles && ms > 0.0) // (a compile's frame tells nothing of the change)
    {
      in.LastChange.Id = frameId;
      in.LastChange.Configuration = configuration;
      in.LastChange.Change = change;
      in.LastChange.Refreshes = refreshes;
      in.LastChange.Clocked = clocked;
      in.LastChange.Ms = ms;
    }
    return;
  }
  // The next frame, clean, in the same configuration and regime, on the
  // same clock.
  if (!clean || first.Id < 0 || ms <= 0.0 || frameId != first.Id + 1 ||
    configuration != first.Configuration || refreshes != first.Refreshes || clocked != first.Clocked)
  {
    return;
  }
  // The excess of the change's frame over the next; a change of both kinds
  // leaves the other's estimate aside where that is measured, else halves.
  const double excess = first.Ms - ms;
  const int bricks = vtkBrickCostModel::CHANGE_BRICKS, leap = vtkBrickCostModel::CHANGE_LEAP;
  const bool newBricks = (first.Change & (1 << bricks)) != 0;
  const bool leapChanged = (first.Change & (1 << leap)) != 0;
  if (newBricks && leapChanged)
  {
    if (this->CostModel->GetNumberOfChangeMeasurements(bricks) > 0)
    {
      this->CostModel->ObserveChange(leap, excess - this->CostModel->PredictChange(bricks, ms));
    }
    else if (this->CostModel->GetNumberOfChangeMeasurements(leap) > 0)
    {
      this->CostModel->ObserveChange(bricks, excess - this->CostModel->PredictChange(leap, ms));
    }
    else
    {
      this->CostModel->ObserveChange(bricks, 0.5 * excess);
      this->CostModel->ObserveChange(leap, 0.5 * excess);
    }
  }
  else
  {
    this->CostModel->ObserveChange(newBricks ? bricks : leap, excess);
  }
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeMapper::RememberDeviceCosts(bool force)
{
  Internals& in = *this->Internal;
  const int observations = this->CostModel->GetNumberOfObservations();
  if (!this->RememberCosts || !this->CostLearning || in.DeviceKey.empty() || observations < 4 ||
    observations == in.ObservationsStored || (!force && observations - in.ObservationsStored < 4))
  {
    return;
  }
  std::map<std::string, std::vector<double>> state;
  this->CostModel->GetState(state);
  if (this->CostCache->Store(in.DeviceKey, state))
  {
    in.ObservationsStored = observations;
  }
}

//------------------------------------------------------------------------------
vtkBrickFrameTimer* vtkBrickVertexVolumeMapper::GetFrameTimer()
{
  return this->FrameTimer;
}

//------------------------------------------------------------------------------
vtkBrickCostExplorer* vtkBrickVertexVolumeMapper::GetCostExplorer()
{
  return this->CostExplorer;
}

//------------------------------------------------------------------------------
vtkBrickCostCache* vtkBrickVertexVolumeMapper::GetCostCache()
{
  return this->CostCache;
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeMapper::GetConfigurationAdmissible(int index)
{
  const auto& c = this->Internal->Candidates;
  return index >= 0 && index < static_cast<int>(c.size()) && c[index].Admissible;
}

//------------------------------------------------------------------------------
int vtkBrickVertexVolumeMapper::GetConfigurationBrickSize(int index)
{
  const auto& sizes = this->Internal->CandidateSizes;
  return index >= 0 && index < static_cast<int>(sizes.size()) ? sizes[index] : 0;
}

//------------------------------------------------------------------------------
double vtkBrickVertexVolumeMapper::GetConfigurationPredictedTime(int index)
{
  const auto& c = this->Internal->Candidates;
  return this->GetConfigurationAdmissible(index) && c[index].Sd > 0.0 ? c[index].Mean : -1.0;
}

//------------------------------------------------------------------------------
double vtkBrickVertexVolumeMapper::GetConfigurationPredictedSd(int index)
{
  const auto& c = this->Internal->Candidates;
  return this->GetConfigurationAdmissible(index) && c[index].Sd > 0.0 ? c[index].Sd : -1.0;
}

//------------------------------------------------------------------------------
double vtkBrickVertexVolumeMapper::GetConfigurationSwitchCost(int index)
{
  if (!this->GetConfigurationAdmissible(index))
  {
    return -1.0;
  }
  return index == this->Configuration ? 0.0 : this->Internal->Candidates[index].SwitchCost;
}

//------------------------------------------------------------------------------
double vtkBrickVertexVolumeMapper::GetConfigurationPredictedSamples(int index)
{
  const auto& samples = this->Internal->CandidateSamples;
  return this->GetConfigurationAdmissible(index) && index < static_cast<int>(samples.size())
    ? samples[index]
    : -1.0;
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeMapper::GetCostCalibrated()
{
  return this->CostExplorer->GetCalibrated();
}

//------------------------------------------------------------------------------
int vtkBrickVertexVolumeMapper::GetNumberOfShaderVariants()
{
  return static_cast<int>(this->Internal->CompiledVariants.size());
}

//------------------------------------------------------------------------------
const char* vtkBrickVertexVolumeMapper::GetDeviceKey()
{
  return this->Internal->DeviceKey.c_str();
}

//------------------------------------------------------------------------------
double vtkBrickVertexVolumeMapper::UpdateFaintSkipping(vtkOpenGLRenderWindow* window,
  vtkRenderer* ren, vtkVolume* vol, const vtkBrickSkippingPolicy::Decision& decision)
{
  Internals& in = *this->Internal;
  vtkVolumeProperty* property = vol->GetProperty();
  // Where the bound below holds: one component whose sample opacity is the
  // corrected 1D table's (no gradient factor, no 2D table) and colours that
  // reach the window unscaled.
  if (decision.Rule != vtkBrickClassifier::ANY_OPACITY || decision.NumberOfComponents != 1 ||
    decision.Tests.size() != 1 || !decision.Tests[0].Opacity ||
    property->GetTransferFunctionMode() != vtkVolumeProperty::TF_1D ||
    (property->HasGradientOpacity(0) && !property->GetDisableGradientOpacity(0)))
  {
    this->SkippingToleranceReason =
      "only one component with a 1D scalar opacity and no gradient opacity skips within a tolerance";
    return 0.0;
  }
  if (this->FinalColorWindow != 1.0f || this->FinalColorLevel != 0.5f)
  {
    this->SkippingToleranceReason = "FinalColorWindow/Level scale the error";
    return 0.0;
  }
  const double unitDistance = property->GetScalarOpacityUnitDistance(0);
  if (!(unitDistance > 0.0) || !std::isfinite(unitDistance))
  {
    this->SkippingToleranceReason = "no finite scalar opacity unit distance";
    return 0.0;
  }
  // K: the largest colour a sample can composite (VTK's shading is not
  // clamped: ambient + diffuse + specular over the lights).
  double colourBound = 1.0;
  if (property->GetShade(0))
  {
    double diffuse = 0.0, specular = 0.0;
    vtkLightCollection* lights = ren->GetLights();
    vtkCollectionSimpleIterator it;
    lights->InitTraversal(it);
    while (vtkLight* light = lights->GetNextLight(it))
    {
      if (light->GetSwitch())
      {
        const double* d = light->GetDiffuseColor();
        const double* s = light->GetSpecularColor();
        diffuse += light->GetIntensity() * std::max({ d[0], d[1], d[2] });
        specular += light->GetIntensity() * std::max({ s[0], s[1], s[2] });
      }
    }
    colourBound = std::max(1.0,
      property->GetAmbient(0) + property->GetDiffuse(0) * diffuse +
        property->GetSpecular(0) * specular);
  }
  // One level (K/255) of the tolerance covers VTK's early ray termination
  // at an opacity of 254/255; the rest, in opacity, is the budget.
  const double terminationSlack = colourBound / 255.0;
  const double opacityBudget = (this->SkippingTolerance - terminationSlack) / colourBound;
  if (opacityBudget <= 0.0)
  {
    this->SkippingToleranceReason = "the tolerance is within VTK's ray termination";
    return 0.0;
  }
  // An opacity each ray may drop in all (weighted by what reaches the eye),
  // less a float margin for the shader's sums.
  const double budget = std::min(opacityBudget, 1.0) * (1.0 - 1e-4);

  // The per-brick costs, again when the cull or the brick size changed.
  int grid[3];
  vtkDataArray* ranges = this->CurrentRanges(grid);
  vtkBrickVisibilityTable* table = this->VisibilityTables[0];
  if (!ranges || table->GetWidth() <= 0)
  {
    this->SkippingToleranceReason = "no brick ranges";
    return 0.0;
  }
  std::ostringstream key;
  key << window << ' ' << this->CullCount << ' ' << in.BricksVersion << ' ' << in.BrickSize << ' '
      << table->GetMTime();
  if (key.str() != in.FaintKey || !in.FaintCosts)
  {
    const vtkIdType n = ranges->GetNumberOfTuples();
    std::vector<float> costs(2 * static_cast<size_t>(n));
    const double factor = this->SampleDistance / unitDistance; // an estimate, for the count
    in.FaintBricks = 0;
    vtkBrickScalarMapping* mapping = this->ScalarMappings[0];
    for (vtkIdType b = 0; b < n; ++b)
    {
      double corrected, uncorrected;
      table->GetMaximumExtinction(mapping->MapLow(ranges->GetComponent(b, 0)),
        mapping->MapHigh(ranges->GetComponent(b, 1)), corrected, uncorrected);
      // Rounded up to floats (+inf stays +inf).
      float c = static_cast<float>(corrected), u = static_cast<float>(uncorrected);
      c = c < corrected ? std::nextafter(c, std::numeric_limits<float>::infinity()) : c;
      u = u < uncorrected ? std::nextafter(u, std::numeric_limits<float>::infinity()) : u;
      costs[2 * b] = std::min(c, std::numeric_limits<float>::max());
      costs[2 * b + 1] = std::min(u, std::numeric_limits<float>::max());
      // Faint: one sample of it fits the budget at full transmittance.
      const double cost = std::max(factor * corrected, uncorrected);
      in.FaintBricks += (cost > 0.0 && std::min(cost, 1.0) <= budget) ? 1 : 0;
    }
    if (!in.FaintCosts || in.FaintCosts->GetContext() != window)
    {
      in.FaintCosts = vtkSmartPointer<vtkTextureObject>::New();
      in.FaintCosts->SetContext(window);
    }
    in.FaintCosts->SetMinificationFilter(vtkTextureObject::Nearest);
    in.FaintCosts->SetMagnificationFilter(vtkTextureObject::Nearest);
    in.FaintCosts->SetWrapS(vtkTextureObject::ClampToEdge);
    in.FaintCosts->SetWrapT(vtkTextureObject::ClampToEdge);
    in.FaintCosts->SetWrapR(vtkTextureObject::ClampToEdge);
    if (!in.FaintCosts->Create3DFromRaw(grid[0], grid[1], grid[2], 2, VTK_FLOAT, costs.data()))
    {
      in.FaintCosts = nullptr;
      in.FaintKey.clear();
      in.Memory.Set("faint brick costs", vtkBrickGPUMemory::BRICKS, 0);
      this->SkippingToleranceReason = "brick cost texture unavailable";
      return 0.0;
    }
    in.FaintKey = key.str();
    in.Memory.Set("faint brick costs", vtkBrickGPUMemory::BRICKS,
      vtkBrickGPUMemory::TextureBytes(in.FaintCosts));
  }
  if (in.FaintBricks == 0)
  {
    this->SkippingToleranceReason = "no visible brick is faint enough";
    return 0.0;
  }
  this->RayCastPass->SetFaintSkipping(in.FaintCosts, budget, 1.0 / unitDistance);
  return colourBound * budget + terminationSlack;
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeMapper::LeapingPays(vtkBrickVisibilityCensus* census, bool leapingNow)
{
  if (census->GetNumberOfEnclosedGaps() == 0)
  {
    return false; // nothing between the entries and the exits to leap over
  }
  // Hysteresis: edits near the threshold do not switch (rebuild) each time.
  const double threshold = this->InteriorLeapingThreshold - (leapingNow ? 0.05 : 0.0);
  return this->CostModel->PredictLeapSaving(census) >= threshold;
}

//------------------------------------------------------------------------------
vtkBrickCostModel* vtkBrickVertexVolumeMapper::GetCostModel()
{
  return this->CostModel;
}

//------------------------------------------------------------------------------
vtkBrickVisibilityCensus* vtkBrickVertexVolumeMapper::GetVisibilityCensus()
{
  return this->Internal->CensusValid ? this->Census.Get() : nullptr;
}

//------------------------------------------------------------------------------
vtkBrickRayTermination* vtkBrickVertexVolumeMapper::GetRayTermination()
{
  return this->Termination;
}

//------------------------------------------------------------------------------
vtkIdType vtkBrickVertexVolumeMapper::GetLastSampleCount()
{
  return this->SampleCounter->GetSamplesTaken();
}

//------------------------------------------------------------------------------
vtkIdType vtkBrickVertexVolumeMapper::GetLastNonEmptySampleCount()
{
  const bool nonEmpty = this->BlendMode == COMPOSITE_BLEND || this->BlendMode == ADDITIVE_BLEND;
  return nonEmpty ? this->SampleCounter->GetNonEmptySamples() : -1;
}

//------------------------------------------------------------------------------
vtkIdType vtkBrickVertexVolumeMapper::GetLastInVisibleBrickSampleCount()
{
  return this->SampleCounter->GetInVisibleBrickSamples();
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeMapper::GetLastSamplesPerPixel(vtkImageData* output)
{
  return this->SampleCounter->GetSamplesPerPixel(output);
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeMapper::SetPartitions(unsigned short x, unsigned short y, unsigned short z)
{
  this->RequestedPartitions[0] = x;
  this->RequestedPartitions[1] = y;
  this->RequestedPartitions[2] = z;
  this->Superclass::SetPartitions(x, y, z);
}

//------------------------------------------------------------------------------
std::array<unsigned short, 3> vtkBrickVertexVolumeMapper::LoadedPartitions()
{
  std::array<unsigned short, 3> loaded = { 1, 1, 1 };
  if (!this->AssembledInputs.empty() && this->AssembledInputs.begin()->second.Texture)
  {
    const auto& parts = this->AssembledInputs.begin()->second.Texture->GetPartitions();
    for (int a = 0; a < 3; ++a)
    {
      loaded[a] = static_cast<unsigned short>(parts[a]);
    }
  }
  return loaded;
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeMapper::Partitioned()
{
  // The requested split is known before the superclass splits the texture
  // (in its first render); the loaded one lasts until it loads the data again.
  const unsigned short* asked = this->RequestedPartitions;
  const std::array<unsigned short, 3> loaded = this->LoadedPartitions();
  for (int a = 0; a < 3; ++a)
  {
    if (asked[a] > 1 || loaded[a] > 1)
    {
      return true;
    }
  }
  return false;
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
vtkIdType vtkBrickVertexVolumeMapper::GetGPUMemorySize()
{
  vtkBrickCuller* spare = this->Internal->Spare.Culler;
  return this->Culler->GetGPUMemory().GetTotal() + this->EntryExit->GetGPUMemory().GetTotal() +
    this->SampleCounter->GetGPUMemory().GetTotal() + this->Internal->Memory.GetTotal() +
    (spare ? spare->GetGPUMemory().GetTotal() : 0);
}

//------------------------------------------------------------------------------
vtkIdType vtkBrickVertexVolumeMapper::GetBrickGPUMemorySize()
{
  const auto bricks = vtkBrickGPUMemory::BRICKS;
  vtkBrickCuller* spare = this->Internal->Spare.Culler;
  return this->Culler->GetGPUMemory().GetTotal(bricks) +
    this->EntryExit->GetGPUMemory().GetTotal(bricks) +
    this->SampleCounter->GetGPUMemory().GetTotal(bricks) + this->Internal->Memory.GetTotal(bricks) +
    (spare ? spare->GetGPUMemory().GetTotal(bricks) : 0);
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeMapper::GetBrickGrid(int grid[3])
{
  this->CurrentRanges(grid);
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
void vtkBrickVertexVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Culler->ReleaseGraphicsResources(window);
  if (this->Internal->Spare.Culler)
  {
    this->Internal->Spare.Culler->ReleaseGraphicsResources(window);
  }
  this->Internal->Spare = Internals::SpareBricks();
  this->EntryExit->ReleaseGraphicsResources(window);
  this->FrameTimer->ReleaseGraphicsResources(window);
  // A new context compiles its shaders again and starts a new first frame.
  this->Internal->CompiledVariants.clear();
  this->Internal->Pending.clear();
  this->Internal->LastChange = Internals::ChangeFrame();
  this->Internal->Frames = 0;
  this->Internal->CalibrateNext = true;
  this->Internal->CostFrame = false;
  this->RememberDeviceCosts(false);
  this->RayCastPass->SetDepthTextures(nullptr, nullptr);
  this->SampleCounter->ReleaseGraphicsResources(window);
  this->RayCastPass->SetFaintSkipping(nullptr, 0.0, 1.0);
  if (this->Internal->FaintCosts)
  {
    this->Internal->FaintCosts->ReleaseGraphicsResources(window);
    this->Internal->FaintCosts = nullptr;
    this->Internal->FaintKey.clear();
    this->Internal->Memory.Set("faint brick costs", vtkBrickGPUMemory::BRICKS, 0);
  }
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
  os << indent << "BrickSwitchCount: " << this->BrickSwitchCount
     << ", BrickUploadCount: " << this->BrickUploadCount << "\n";
  os << indent << "Spare bricks: "
     << (this->Internal->Spare.Culler ? std::to_string(this->Internal->Spare.BrickSize) : std::string("none"))
     << "\n";
  os << indent << "CullCount: " << this->CullCount << "\n";
  os << indent << "LastBrickBuildTime: " << this->GetLastBrickBuildTime() << " ms\n";
  os << indent << "LastCullTime: " << this->GetLastCullTime() << " ms\n";
  os << indent << "InteriorLeaping: " << (this->InteriorLeaping ? "On" : "Off")
     << (this->InteriorLeapingActive ? " (active)" : "") << "\n";
  os << indent << "InteriorLeapingThreshold: " << this->InteriorLeapingThreshold << "\n";
  os << indent << "SkippingTolerance: " << this->SkippingTolerance
     << " (composite blending of one component only; other modes stay exact)\n";
  os << indent << "LastSkippingError: " << this->LastSkippingError
     << (this->SkippingToleranceReason.empty() ? "" : " (exact: " + this->SkippingToleranceReason + ")")
     << "\n";
  os << indent << "LastCensusTime: " << this->LastCensusTime << " ms\n";
  os << indent << "Partitions (requested here): " << this->RequestedPartitions[0] << " "
     << this->RequestedPartitions[1] << " " << this->RequestedPartitions[2] << "\n";
  os << indent << "RayCastControl: " << this->RayCastPass->GetControl() << "\n";
  os << indent << "SampleCounting: " << (this->SampleCounting ? "On" : "Off") << "\n";
  os << indent << "LastSampleCount: " << this->SampleCounter->GetSamplesTaken()
     << ", non-empty " << this->GetLastNonEmptySampleCount() << ", in visible bricks "
     << this->SampleCounter->GetInVisibleBrickSamples() << "\n";
  os << indent << "GPUMemorySize: " << this->GetGPUMemorySize() << " bytes, of which bricks "
     << this->GetBrickGPUMemorySize() << "\n";
  this->Culler->GetGPUMemory().Print(os, indent.GetNextIndent());
  this->EntryExit->GetGPUMemory().Print(os, indent.GetNextIndent());
  this->SampleCounter->GetGPUMemory().Print(os, indent.GetNextIndent());
  this->Internal->Memory.Print(os, indent.GetNextIndent());
  os << indent << "Pyramid:\n";
  this->Pyramid->PrintSelf(os, indent.GetNextIndent());
  if (vtkBrickVisibilityCensus* census = this->GetVisibilityCensus())
  {
    os << indent << "VisibilityCensus (the size in use):\n";
    census->PrintSelf(os, indent.GetNextIndent());
  }
  os << indent << "Termination (where the census's rays end):\n";
  this->Termination->PrintSelf(os, indent.GetNextIndent());
  os << indent << "CostModel:\n";
  this->CostModel->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Classifier:\n";
  this->Classifier->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Culler:\n";
  this->Culler->PrintSelf(os, indent.GetNextIndent());
}

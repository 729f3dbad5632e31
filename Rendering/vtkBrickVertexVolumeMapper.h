/**
 * @class   vtkBrickVertexVolumeMapper
 * @brief   VTK's GPU ray caster with brick-vertex empty-space skipping
 *          (Chae and Shin), rendering the same image.
 *
 * A drop-in replacement for vtkOpenGLGPUVolumeRayCastMapper. The volume is
 * split into bricks of BrickSize^3 cells whose value ranges (plus a one-voxel
 * apron) are kept on the CPU (vtkBrickRangePyramid) and, as brick vertices, on
 * the GPU. When the opacity transfer function changes, a transform-feedback
 * pass keeps the bricks whose range can have a non-zero opacity as VTK's ray
 * caster looks it up (vtkBrickVisibilityTable, vtkBrickCuller). Every frame
 * the surviving bricks are rasterised into per-pixel entry and exit depths
 * (vtkBrickEntryExitRenderer), and VTK's own ray-cast program starts each ray
 * at the entry, snapped to its own sample lattice, and ends it past the exit
 * or at opaque geometry, whichever is nearer; pixels no visible brick covers
 * are not ray cast at all (vtkBrickRayCastPass). Where the cost model
 * predicts it pays, a sample that lands in a culled brick between visible
 * ones also leaps past it, on the same lattice (InteriorLeaping).
 *
 * Skipping is used only where it is provably exact. Anything this mapper does
 * not (yet) handle exactly makes it render exactly as the superclass, and say
 * why (GetFallbackReason(), and vtkDebugMacro once per change).
 *
 * Caching: brick ranges are rebuilt only when the input data or the active
 * scalars change, or for a fixed brick size outside FinestBrickSize * 2^k
 * (those sizes share one pyramid); the cull re-runs only when the opacity
 * function or anything that changes VTK's opacity table changes (observed
 * through the modified events of the volume property and of its opacity
 * functions, backed by a modification-time comparison). The mapper never
 * marks itself modified for its own state (that would rebuild VTK's shader).
 *
 * @sa vtkOpenGLGPUVolumeRayCastMapper vtkBrickRangePyramid vtkBrickCuller vtkBrickCostModel
 */
#ifndef vtkBrickVertexVolumeMapper_h
#define vtkBrickVertexVolumeMapper_h

#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkBrickSkippingPolicy.h"        // For the decision
#include "vtkRenderingBrickVertexModule.h" // For export macro
#include "vtkSmartPointer.h"               // For members
#include "vtkWeakPointer.h"                // For the last window

#include <array>  // For the loaded partitions
#include <memory> // For the internals
#include <string> // For the fallback reason

class vtkBrickClassifier;
class vtkBrickCostCache;
class vtkBrickCostExplorer;
class vtkBrickCuller;
class vtkBrickFrameTimer;
class vtkBrickEntryExitRenderer;
class vtkBrickCostModel;
class vtkBrickRangePyramid;
class vtkBrickVisibilityCensus;
class vtkBrickRayTermination;
class vtkBrickRayCastPass;
class vtkBrickSampleCounter;
class vtkBrickScalarMapping;
class vtkBrickVisibilityTable;
class vtkDataArray;
class vtkImageData;
class vtkIntArray;
class vtkMatrix4x4;
class vtkOpenGLRenderWindow;

class VTKRENDERINGBRICKVERTEX_EXPORT vtkBrickVertexVolumeMapper
  : public vtkOpenGLGPUVolumeRayCastMapper
{
public:
  static vtkBrickVertexVolumeMapper* New();
  vtkTypeMacro(vtkBrickVertexVolumeMapper, vtkOpenGLGPUVolumeRayCastMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Largest accepted brick edge; larger values are clamped (with a warning).
   */
  static constexpr int MaximumBrickSize = 4096;

  ///@{
  /**
   * The automatic brick size: candidates FinestBrickSize * 2^k up to
   * LargestAutomaticBrickSize, all merged from one range pyramid; until the
   * first cull chooses, DefaultAutomaticBrickSize.
   */
  static constexpr int FinestBrickSize = 4;
  static constexpr int LargestAutomaticBrickSize = 32;
  static constexpr int DefaultAutomaticBrickSize = 8;
  ///@}

  /**
   * 2^3 bricks are a candidate of the automatic size too, where their memory
   * fits SmallBrickMemoryBudget (the pyramid then starts at 2).
   */
  static constexpr int SmallestAutomaticBrickSize = 2;
  static constexpr int NumberOfCandidateSizes = 5;

  ///@{
  /**
   * Edge of a brick in cells (>= 1), or 0 for automatic (the default): after
   * each cull the cost model (vtkBrickCostModel) picks the candidate size
   * with the cheapest predicted frame for the data and the current transfer
   * functions. Negative values mean automatic, values above
   * MaximumBrickSize are clamped; both with a warning. GetBrickSize()
   * returns the edge in use. Sizes FinestBrickSize * 2^k share one range
   * pyramid: switching between them never re-reads the volume.
   */
  void SetBrickSize(int size);
  int GetBrickSize() const;
  bool GetAutomaticBrickSize() const { return this->RequestedBrickSize == 0; }
  ///@}

  ///@{
  /**
   * Use empty-space skipping (default on). Off renders exactly like the
   * superclass.
   */
  vtkSetMacro(EmptySpaceSkipping, bool);
  vtkGetMacro(EmptySpaceSkipping, bool);
  vtkBooleanMacro(EmptySpaceSkipping, bool);
  ///@}

  ///@{
  /**
   * Leap over the culled bricks between a ray's entry and exit (default on):
   * a sample that lands in a culled brick jumps to the first sample past it,
   * on VTK's own sample lattice, so the image is unchanged. The leap is
   * compiled into the ray caster only while it pays (see
   * InteriorLeapingThreshold), so a change of state rebuilds the shader.
   */
  vtkSetMacro(InteriorLeaping, bool);
  vtkGetMacro(InteriorLeaping, bool);
  vtkBooleanMacro(InteriorLeaping, bool);
  ///@}

  ///@{
  /**
   * Leap only when the cost model predicts the leap saves at least this
   * fraction of the ray-casting time (default 0.05): the leap test costs
   * every sample a lookup (llvmpipe runs it whether a lane leaps or not),
   * which a few cavities do not repay. -1 leaps wherever a culled brick lies
   * between visible ones. Once on, leaping stays on until the predicted
   * saving falls 0.05 below the threshold, so that edits near it do not
   * rebuild the shader each time.
   */
  vtkSetClampMacro(InteriorLeapingThreshold, double, -1.0, 1.0);
  vtkGetMacro(InteriorLeapingThreshold, double);
  ///@}

  ///@{
  /**
   * The largest error any pixel may get from skipping, per colour channel,
   * in [0, 1] (2/255: two grey levels); default 0, exact. Above 0 the
   * interior leap also leaps over bricks whose samples are faint, as long as
   * the opacity a ray skips keeps the pixel within the tolerance: each ray
   * has a budget of opacity that every leap over faint samples spends, the
   * opacity those samples may have at most after VTK's opacity correction,
   * weighted by the ray's transmittance there (a leap behind half-opaque
   * samples costs half), see the README, "Skipping within a tolerance". One level of the budget
   * covers VTK's early ray termination (a ray that skipped may run past
   * VTK's 254/255 opacity), so tolerances at or below that level (1/255
   * without shading) skip exactly. Applies to composite blending of one
   * component with a 1D scalar opacity, no gradient opacity and the default
   * FinalColorWindow/Level, in a volume kept in one texture; everything else
   * (other blend modes included) stays exact, ignoring the tolerance.
   * GetLastSkippingError() is the bound that held for the last frame: 0 when
   * it was exact, else at most the tolerance. The bound is per volume: N
   * volumes overlapping in one renderer add up to 1 - (1 - e)^N.
   */
  vtkSetClampMacro(SkippingTolerance, double, 0.0, 1.0);
  vtkGetMacro(SkippingTolerance, double);
  vtkGetMacro(LastSkippingError, double);
  ///@}

  /**
   * Why the last frame skipped exactly although SkippingTolerance > 0 (empty
   * when the tolerance applied, or when it is 0).
   */
  const char* GetSkippingToleranceReason() const { return this->SkippingToleranceReason.c_str(); }

  /**
   * Whether the last frame leaped: InteriorLeaping is on, skipping was
   * active, enough culled bricks lay between visible ones and VTK kept the
   * volume in one texture.
   */
  vtkGetMacro(InteriorLeapingActive, bool);

  ///@{
  /**
   * Learn what frames cost on this device while rendering (default on): the
   * phases of a frame are timed (vtkBrickFrameTimer), the cost model's
   * constants are fitted to them (vtkBrickCostModel), and the automatic
   * brick size and the leap are chosen from the fitted model every frame,
   * exploring another configuration only when the model's uncertainty says
   * it might win (vtkBrickCostExplorer: a bounded share of frames, each at
   * most 1.5 times the frame before as predicted). Off: the prior model
   * alone decides, from the census, and nothing is measured. Either way the
   * image is VTK's.
   */
  vtkSetMacro(CostLearning, bool);
  vtkGetMacro(CostLearning, bool);
  vtkBooleanMacro(CostLearning, bool);
  ///@}

  ///@{
  /**
   * Remember the fitted constants per device (GL vendor, renderer, version)
   * in the user's cache folder (vtkBrickCostCache), so that the next process
   * starts calibrated (default on; BRICKVERTEX_COST_CACHE=off in the
   * environment turns it off too, BRICKVERTEX_COST_CACHE=FILE names the
   * file).
   */
  vtkSetMacro(RememberCosts, bool);
  vtkGetMacro(RememberCosts, bool);
  vtkBooleanMacro(RememberCosts, bool);
  ///@}

  ///@{
  /**
   * 2^3 bricks are a candidate of the automatic size only where their GPU
   * memory (EstimateBrickGPUMemory()) is at most this multiple of the volume
   * texture's (default 1; one 8-bit component needs 0.875, 16-bit 0.56,
   * float 0.41) and the culler can take their grid
   * (vtkBrickCuller::GridFits(): at most 2^24 bricks); 0 never. Larger
   * automatic candidates must fit the culler too.
   */
  vtkSetClampMacro(SmallBrickMemoryBudget, double, 0.0, 1e6);
  vtkGetMacro(SmallBrickMemoryBudget, double);
  ///@}

  /**
   * The GPU memory (bytes) of `bricks` bricks of `numberOfComponents`
   * components of scalars of `dataType` as this mapper allocates them
   * (vtkBrickCuller::EstimateGPUMemory(): range codes, survivor indices,
   * occupancy): the one estimate behind SmallBrickMemoryBudget.
   */
  static double EstimateBrickGPUMemory(vtkIdType bricks, int numberOfComponents, int dataType);

  ///@{
  /**
   * The frame timer, the configuration policy and the device memory behind
   * CostLearning and RememberCosts.
   */
  vtkBrickFrameTimer* GetFrameTimer();
  vtkBrickCostExplorer* GetCostExplorer();
  vtkBrickCostCache* GetCostCache();
  ///@}

  ///@{
  /**
   * After a frame: whether it was rendered in a configuration being
   * explored, whether the policy wants no more exploration (calibrated), the
   * device's key, whether its constants came from the cache, and how many
   * times the automatic size was switched (each uploads and culls the bricks
   * of the new size, except a switch back to the size the explorer just
   * left, whose bricks are kept on the GPU while it explores; not counted in
   * GetCullCount()), and how many times bricks were uploaded in all.
   */
  vtkGetMacro(LastFrameExplored, bool);
  bool GetCostCalibrated();
  const char* GetDeviceKey();
  vtkGetMacro(CostsRemembered, bool);
  vtkGetMacro(BrickSwitchCount, int);
  vtkGetMacro(BrickUploadCount, int);
  ///@}

  /**
   * How many variants of VTK's ray-cast program (a kind of sample, with or
   * without the leap) the automatic choice has had compiled in the current
   * context. VTK keeps one program per variant, so the programs alive grow
   * with this number, and only with it.
   */
  int GetNumberOfShaderVariants();

  ///@{
  /**
   * The configurations the last frame chose among (diagnostics, benchmarks):
   * index = 2 * k + leap for the brick size 2^(k+1) (a fixed size: k = 0);
   * whether each was admissible, its brick size, its predicted frame cost
   * and standard deviation (ms; -1 before anything was measured), what a
   * switch to it would add (ms: bricks uploaded and culled, a first
   * compile, the change's first frame; 0 for the one in use, -1 where
   * inadmissible), and the samples the census predicts it takes (-1 where
   * inadmissible; what sample counting, SampleCountingOn(), would count at
   * that configuration).
   */
  static int GetNumberOfConfigurations() { return 2 * NumberOfCandidateSizes; }
  bool GetConfigurationAdmissible(int index);
  int GetConfigurationBrickSize(int index);
  double GetConfigurationPredictedTime(int index);
  double GetConfigurationPredictedSd(int index);
  double GetConfigurationSwitchCost(int index);
  double GetConfigurationPredictedSamples(int index);
  vtkGetMacro(Configuration, int);
  ///@}

  /**
   * The predicted cost (ms) of the last frame's configuration, and the last
   * measured one (ray cast plus entry/exit; -1 if unknown).
   */
  vtkGetMacro(LastPredictedFrameTime, double);
  vtkGetMacro(LastMeasuredFrameTime, double);

  /**
   * What the last cull left at the size in use, counted on the CPU: visible
   * bricks, their boundary faces, culled bricks between visible ones
   * (nullptr before the first cull).
   */
  vtkBrickVisibilityCensus* GetVisibilityCensus();

  /**
   * Where the last census ended its rays (VTK's early ray termination,
   * estimated from the finest candidate bricks; not traced where it is not
   * modelled: see vtkBrickRayTermination).
   */
  vtkBrickRayTermination* GetRayTermination();

  /**
   * The cost model behind the automatic brick size and the leap decision.
   */
  vtkBrickCostModel* GetCostModel();

  /**
   * Milliseconds the last census took (all candidate sizes when automatic).
   */
  vtkGetMacro(LastCensusTime, double);

  /**
   * Number of bricks of the current input (0 before the first skipping
   * frame).
   */
  int GetNumberOfBricks();

  /**
   * Bricks that survived the last cull (-1 if none ran). Reads the count back
   * from the GPU on request, never in the render path.
   */
  int GetNumberOfVisibleBricks();

  /**
   * The cached brick ranges: one tuple per brick (x fastest) of 2*C values,
   * min and max of each component over the brick's points plus a one-voxel
   * apron, in the input's value type. nullptr before the first build.
   */
  vtkDataArray* GetBrickRanges();

  ///@{
  /**
   * How many times the brick ranges were built and the cull ran for a new
   * classification (not for a switch of the automatic size:
   * GetBrickSwitchCount()).
   */
  vtkGetMacro(BrickBuildCount, int);
  vtkGetMacro(CullCount, int);
  ///@}

  ///@{
  /**
   * Duration of the last brick build and of the last cull, in milliseconds
   * (CPU wall clock; the cull is bracketed by glFinish, only when it runs).
   */
  double GetLastBrickBuildTime() const;
  double GetLastCullTime() const;
  ///@}

  ///@{
  /**
   * Whether the last frame used skipping, and if not, why (a short reason;
   * empty when skipping was active).
   */
  vtkGetMacro(SkippingActive, bool);
  const char* GetFallbackReason() const { return this->FallbackReason.c_str(); }
  ///@}

  ///@{
  /**
   * Count the samples VTK's ray caster takes (default off; a counting frame
   * stalls for the read-back and serialises llvmpipe's lanes: never time
   * one). Works with skipping on and off; the counts of the last frame:
   * samples taken; of those, samples with a non-zero classified opacity
   * (composite and additive blending only, else -1); of those taken, samples
   * inside a surviving brick. -1 when the last frame did not count.
   */
  vtkSetMacro(SampleCounting, bool);
  vtkGetMacro(SampleCounting, bool);
  vtkBooleanMacro(SampleCounting, bool);
  vtkIdType GetLastSampleCount();
  vtkIdType GetLastNonEmptySampleCount();
  vtkIdType GetLastInVisibleBrickSampleCount();
  ///@}

  /**
   * Samples taken per pixel in the last counting frame (an unsigned int
   * image on the ray grid). Returns false if the last frame did not count.
   */
  bool GetLastSamplesPerPixel(vtkImageData* output);

  /**
   * The entry and exit positions of the last skipping frame, in world
   * coordinates, for display (the paper's Fig. 4): an image of the ray grid's
   * size with point arrays "Entry" and "Exit" (3 components, NaN where no
   * visible brick lies on the ray) and "Depths" (entry and exit window
   * depths). Reads the GPU textures back; returns false if there is nothing to
   * show. The render window's context must be available.
   */
  bool GetEntryExitImage(vtkImageData* output);

  /**
   * Read back the indices (i, j, k on the brick grid) of the bricks that
   * survived the last cull, for tests and diagnostics (never in the render
   * path). Returns false if no cull ran.
   */
  bool GetVisibleBrickIndices(vtkIntArray* indices);

  ///@{
  /**
   * Bytes of GL storage (buffers and textures) this mapper holds beyond what
   * the superclass allocates, recorded where each is allocated and released
   * (0 after ReleaseGraphicsResources()); and the part of it that grows with
   * the number of bricks (brick ranges, survivors, occupancy). The rest grows
   * with the ray grid (entry/exit targets, sample counters) or with neither.
   */
  vtkIdType GetGPUMemorySize();
  vtkIdType GetBrickGPUMemorySize();
  ///@}

  /**
   * Number of bricks along each axis (0 before the first skipping frame).
   */
  void GetBrickGrid(int grid[3]);

  /**
   * Controls for tests, changing the injected ray-cast code:
   * RAY_CAST_EXACT (default) skips exactly; RAY_CAST_NULL_INJECTION runs the
   * same lookups and changes nothing; RAY_CAST_OFF_LATTICE starts rays half a
   * step off VTK's sample lattice (must change the image);
   * RAY_CAST_MULTIPLIED_START computes the start as origin + k * step instead
   * of k accumulated steps (the rounding the exact mode avoids).
   */
  enum RayCastControls
  {
    RAY_CAST_EXACT = 0,
    RAY_CAST_NULL_INJECTION = 1,
    RAY_CAST_OFF_LATTICE = 2,
    RAY_CAST_MULTIPLIED_START = 3
  };
  void SetRayCastControl(int control);
  int GetRayCastControl();

  /**
   * The superclass's (not virtual there), also remembered here: a volume
   * split into texture blocks neither leaps nor counts samples (the brick
   * lattice is mapped from one block's coordinates), and this is known
   * before the superclass splits the texture in its first render. Call it
   * on this class, not through a vtkOpenGLGPUVolumeRayCastMapper pointer.
   */
  void SetPartitions(unsigned short x, unsigned short y, unsigned short z);

  /**
   * As the superclass; a frame the superclass refuses to render (invalid
   * input, reported by VTK) is recorded as a frame without skipping.
   */
  void Render(vtkRenderer* ren, vtkVolume* vol) override;

  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkBrickVertexVolumeMapper();
  ~vtkBrickVertexVolumeMapper() override;

  void GPURender(vtkRenderer* ren, vtkVolume* vol) override;

  /**
   * The policy's decision for this frame (reused while nothing it depends on
   * changed).
   */
  /**
   * The scalars the superclass renders (its scalar mode and array
   * selection), or nullptr; cellFlag as vtkAbstractMapper::GetScalars sets it.
   */
  vtkDataArray* InputScalars(vtkImageData* input, int* cellFlag = nullptr);

  const vtkBrickSkippingPolicy::Decision& Decide(vtkRenderer* ren, vtkVolume* vol);

  /**
   * Rebuild the brick ranges if the data, the active scalars or the brick
   * size changed, and the GPU brick vertices if their mapping changed too.
   */
  bool UpdateBricks(vtkOpenGLRenderWindow* window, const vtkBrickSkippingPolicy::Decision& decision);

  /**
   * Re-run the cull if the decision's key changed or a function was edited.
   */
  bool UpdateCull(
    vtkOpenGLRenderWindow* window, const vtkBrickSkippingPolicy::Decision& decision, vtkVolume* vol);

  /**
   * Whether the camera is inside (or within a voxel of) a visible brick.
   */
  bool CameraInsideVisibleBrick(vtkRenderer* ren, vtkMatrix4x4* indexToWorld);

  /**
   * Voxels by which VTK's float ray set-up may move its samples, for this
   * volume placement and camera: the rounding of its coordinates (0.001
   * near the origin, 1 at about a million voxels from it) and, in
   * perspective, how far that rounding can turn a ray (its direction is its
   * start minus the eye) over its length; the bricks' cubes grow by it, and
   * where it exceeds the volume's size the mapper falls back.
   */
  double PrecisionMargin(vtkRenderer* ren, vtkMatrix4x4* volumeMatrix,
    vtkMatrix4x4* indexToDataset, vtkMatrix4x4* indexToWorld);

  void SetFallback(const std::string& reason);

  /**
   * Whether the volume is split into texture blocks (SetPartitions here, or
   * VTK's texture already is).
   */
  bool Partitioned();

  /**
   * The texture blocks per axis of VTK's loaded texture (1 1 1 before it is).
   */
  std::array<unsigned short, 3> LoadedPartitions();

  /**
   * Whether a census left culled bricks between visible ones and the cost
   * model predicts a leap saves at least InteriorLeapingThreshold
   * (hysteresis on the current state).
   */
  bool LeapingPays(vtkBrickVisibilityCensus* census, bool leapingNow);

  /**
   * Count what the classifier leaves at the size in use or, for the
   * automatic size, at each candidate size, and switch to the cheapest.
   */
  bool CountBricks(vtkOpenGLRenderWindow* window, const vtkBrickSkippingPolicy::Decision& decision);

  /**
   * What VTK's early ray termination depends on where the census models it
   * (composite blending of one component with a 1D scalar opacity, no
   * gradient opacity, no cropping or clipping planes: the unit distance and
   * the spacing), or "" where it does not (other blend modes end no ray
   * early; gradient opacity and 2D tables lower the opacity below the
   * table's bound; cropping and clipping remove material the trace counts).
   */
  std::string TerminationKey(vtkVolume* vol, const vtkBrickSkippingPolicy::Decision& decision);

  /**
   * Trace where the census's rays end (Termination) from the bricks of
   * `ranges` (the finest candidate size: each brick's least and most
   * extinction), through the input's voxels where a brick's extinction
   * varies (point data of one component), or forget it where the
   * termination is not modelled.
   */
  void TraceTermination(vtkDataArray* ranges, const int grid[3], int brickSize, const int cells[3]);

  /**
   * Whether the volume is a single brick at the smallest size in use.
   */
  bool FitsInOneBrick(const vtkBrickSkippingPolicy::Decision& decision);

  /**
   * Upload the brick ranges of the size in use if they changed.
   */
  bool UploadBricks(vtkOpenGLRenderWindow* window, const vtkBrickSkippingPolicy::Decision& decision);

  ///@{
  /**
   * The explorer's switch to brick size `size`: the bricks in use become the
   * spare, and the spare's come back without an upload when they are that
   * size (HasSpareBricks), else that size is uploaded (and culled unless a
   * cull follows). DropSpareBricks() releases the spare.
   */
  bool SwitchBrickSize(
    vtkOpenGLRenderWindow* window, const vtkBrickSkippingPolicy::Decision& decision, int size);
  bool HasSpareBricks(vtkOpenGLRenderWindow* window, int size) const;
  void DropSpareBricks();
  ///@}

  /**
   * Set the ray-cast pass up for skipping within SkippingTolerance if it
   * applies to this frame (returns the error bound, 0 if it does not; the
   * reason in SkippingToleranceReason), uploading the per-brick costs when
   * the cull or the brick size changed.
   */
  double UpdateFaintSkipping(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkVolume* vol,
    const vtkBrickSkippingPolicy::Decision& decision);

  /**
   * The ranges (and grid) of the size in use; nullptr before a build.
   */
  vtkDataArray* CurrentRanges(int grid[3]);

  ///@{
  /**
   * Cost learning hooks: start a frame (the timer, the view, the kind of
   * sample; a change of what a sample costs refreshes the policy), choose
   * this frame's brick size and leap (switching the size uploads and culls),
   * and after the ray cast learn from the frames whose times came in.
   */
  void BeginCostFrame(vtkRenderer* ren, vtkVolume* vol, vtkOpenGLRenderWindow* window,
    const vtkBrickSkippingPolicy::Decision& decision);
  bool ChooseConfiguration(vtkOpenGLRenderWindow* window,
    const vtkBrickSkippingPolicy::Decision& decision, vtkVolume* vol);
  void EndCostFrame(bool measured);
  // Learn from the frames whose times have come in (the cost model, the
  // explorer's measurements, the last measured frame, a change's cost).
  void LearnCompletedFrames();
  // What a change of configuration costs (vtkBrickCostModel::ObserveChange):
  // a completed frame's entry/exit pass and ray cast (`ms`; on the CPU's
  // clock where `clocked`), its configuration, change (0: none) and the
  // explorer's refreshes by then; a change's first frame is compared with
  // the next, if that is clean, in the same regime and on the same clock.
  void LearnChange(long long frameId, bool clocked, double ms, int configuration, int change,
    int refreshes, bool clean, bool compiles);
  void RememberDeviceCosts(bool force);
  ///@}

  /**
   * Whether 2^3 bricks fit SmallBrickMemoryBudget for the current input.
   */
  bool SmallBricksFit(vtkOpenGLRenderWindow* window, const vtkBrickSkippingPolicy::Decision& decision);

  /**
   * The dimensions of the scalars (points, or cells for cell data) and the
   * brick grid of `size` on them; whether the culler takes that grid
   * (vtkBrickCuller::GridFits()).
   */
  void ValueDimensions(const vtkBrickSkippingPolicy::Decision& decision, int dims[3]);
  void BrickGridOf(const vtkBrickSkippingPolicy::Decision& decision, int size, int grid[3]);
  bool BricksFit(
    vtkOpenGLRenderWindow* window, const vtkBrickSkippingPolicy::Decision& decision, int size);

  /**
   * The sample distance (world) VTK's ray caster uses this frame, as
   * vtkOpenGLGPUVolumeRayCastMapper computes it (AutoAdjustSampleDistances
   * with the last frame's reduction factor, LockSampleDistanceToInputSpacing).
   */
  double ActualSampleDistance(vtkVolume* vol);

  /**
   * The census slot of a brick size.
   */
  int CensusSlot(int size) const;

  int RequestedBrickSize = 0;
  unsigned short RequestedPartitions[3] = { 1, 1, 1 };
  bool SampleCounting = false;
  bool EmptySpaceSkipping = true;
  bool InteriorLeaping = true;
  double InteriorLeapingThreshold = 0.05;
  bool CostLearning = true;
  bool RememberCosts = true;
  double SmallBrickMemoryBudget = 1.0;
  bool LastFrameExplored = false;
  bool CostsRemembered = false;
  int BrickSwitchCount = 0;
  int BrickUploadCount = 0;
  double LastPredictedFrameTime = -1.0;
  int Configuration = -1;
  double LastMeasuredFrameTime = -1.0;
  double SkippingTolerance = 0.0;
  double LastSkippingError = 0.0;
  std::string SkippingToleranceReason;
  double LastCensusTime = 0.0;
  bool InteriorLeapingActive = false;
  int BrickBuildCount = 0;
  int CullCount = 0;
  bool SkippingActive = false;
  std::string FallbackReason = "not rendered yet";

  bool WarnedAboutContext = false;
  vtkWeakPointer<vtkWindow> LastWindow;
  double ComponentRanges[4][2] = { { 0, 1 }, { 0, 1 }, { 0, 1 }, { 0, 1 } };

  vtkSmartPointer<vtkBrickSkippingPolicy> Policy;
  vtkSmartPointer<vtkBrickRangePyramid> Pyramid;
  vtkSmartPointer<vtkBrickCostModel> CostModel;
  vtkSmartPointer<vtkBrickScalarMapping> ScalarMappings[4];
  vtkSmartPointer<vtkBrickVisibilityTable> VisibilityTables[8];
  vtkSmartPointer<vtkBrickClassifier> Classifier;
  vtkSmartPointer<vtkBrickCuller> Culler;
  // One per candidate size: SmallestAutomaticBrickSize * 2^k up to LargestAutomaticBrickSize.
  vtkSmartPointer<vtkBrickVisibilityCensus> Censuses[NumberOfCandidateSizes];
  static_assert(SmallestAutomaticBrickSize * 16 == LargestAutomaticBrickSize,
    "one census per candidate size");
  vtkSmartPointer<vtkBrickFrameTimer> FrameTimer;
  vtkSmartPointer<vtkBrickCostExplorer> CostExplorer;
  vtkSmartPointer<vtkBrickCostCache> CostCache;
  vtkSmartPointer<vtkBrickVisibilityCensus> Census;      // of the size in use
  vtkSmartPointer<vtkBrickRayTermination> Termination;  // where the census's rays end
  vtkSmartPointer<vtkBrickEntryExitRenderer> EntryExit;
  vtkSmartPointer<vtkBrickRayCastPass> RayCastPass;
  vtkSmartPointer<vtkBrickSampleCounter> SampleCounter;

private:
  vtkBrickVertexVolumeMapper(const vtkBrickVertexVolumeMapper&) = delete;
  void operator=(const vtkBrickVertexVolumeMapper&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif

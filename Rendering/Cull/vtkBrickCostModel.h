/**
 * @class   vtkBrickCostModel
 * @brief   Predicts what a frame costs at a brick size, with or without
 *          interior leaping, from the census of the cull and the view, and
 *          learns its constants on the device it runs on.
 *
 * A frame of skipping is two measured phases (vtkBrickFrameTimer), each a
 * linear model (vtkBrickCostRegression) of quantities the census predicts
 * for the current view:
 *
 *   ray cast   = sum over kinds k of c_k * samples [k]  +  c_leap * leap tests
 *                + c_hops * hops  +  c_rays * rays  +  c_ray_frame
 *   entry/exit = c_faces * face fragments  +  c_bricks * visible bricks
 *                + c_pixels * ray-grid pixels  +  c_ee_frame
 *
 * - samples: the view's pixels per cell^2 across the rays times the samples
 *   per cell along them, times the census's ray length between entries and
 *   exits (vtkBrickVisibilityCensus::EstimateRays), less LeapEfficiency
 *   times the culled length when leaping (what sample counting counts);
 *   only the term of the current kind of sample (SetSampleKind: a
 *   shaded sample, one with gradient opacity, a maximum-intensity sample...)
 *   gets them, so each kind has its own cost;
 * - leap tests: the samples taken with the leap compiled in (every sample
 *   tests whether it landed in a culled brick);
 * - hops: the culled bricks the rays leap over (the census's crossings), one
 *   pass of the leap's loop each, of one cost whatever the kind of sample
 *   (prior: one unshaded sample; until this round a hop was counted as a
 *   sample of the current kind, seven unshaded ones when shaded);
 * - rays: pixels whose ray meets a visible brick; face fragments: the
 *   boundary faces' projected area in pixels (both sides are rasterised).
 *
 * The constants are in milliseconds. Before anything is measured their prior
 * is a shape in units of one unshaded sample (LeapCost 0.3, FaceCost 8 per
 * face fragment, BrickCost 100 per visible brick, a gradient sample
 * GradientSampleWeight = 7), scaled by the first measurement; the mapper
 * replaces that shape with the one remembered for its device
 * (vtkBrickCostCache) when there is one. Predictions carry the posterior's
 * uncertainty, plus a misfit share per configuration that measurements in
 * that configuration shrink (and correct: a per-configuration bias).
 *
 * The setters of LeapCost, FaceCost and BrickCost pin those constants (in
 * unshaded samples, multiplied by the fitted unshaded sample cost): a pinned
 * constant is not refitted (UnpinConstants() lets them be fitted again).
 * The getters return the pinned value, else the fitted one (the prior before
 * any measurement). PredictCost()/PredictLeapSaving() are the
 * view-independent estimates in unshaded samples (axis lines of the census).
 *
 * All decisions it drives keep the image exact.
 *
 * @sa vtkBrickVisibilityCensus vtkBrickCostRegression vtkBrickCostExplorer
 */
#ifndef vtkBrickCostModel_h
#define vtkBrickCostModel_h

#include "vtkObject.h"
#include "vtkRenderingBrickVertexModule.h" // For export macro
#include "vtkSmartPointer.h"               // For members

#include <map>    // For the state and the kinds of sample
#include <string> // For the kinds of sample
#include <vector> // For the state

class vtkBrickCostRegression;
class vtkBrickVisibilityCensus;

class VTKRENDERINGBRICKVERTEX_EXPORT vtkBrickCostModel : public vtkObject
{
public:
  static vtkBrickCostModel* New();
  vtkTypeMacro(vtkBrickCostModel, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The prior weight of a sample that computes a gradient (shading, gradient
   * opacity, 2D transfer functions), against an unshaded one.
   */
  static constexpr double GradientSampleWeight = 7.0;

  ///@{
  /**
   * Constants in units of one unshaded sample: the leap test per sample
   * (prior 0.3), a face fragment (8) and a visible brick (100). Setting one
   * pins it (not refitted); the getters return what is in use.
   */
  void SetLeapCost(double value);
  double GetLeapCost();
  void SetFaceCost(double value);
  double GetFaceCost();
  void SetBrickCost(double value);
  double GetBrickCost();
  bool GetLeapCostPinned() const { return this->Pinned[LEAP]; }
  bool GetFaceCostPinned() const { return this->Pinned[FACES]; }
  bool GetBrickCostPinned() const { return this->Pinned[BRICKS]; }
  void UnpinConstants();
  ///@}

  ///@{
  /**
   * The share of the culled length between entry and exit a leap saves
   * (default 1: the ray census measures it; not fitted).
   */
  vtkSetClampMacro(LeapEfficiency, double, 0.0, 1.0);
  vtkGetMacro(LeapEfficiency, double);
  ///@}

  ///@{
  /**
   * The scene's sample for the view-independent estimates: its weight
   * against an unshaded one (default 1) and the sample distance in voxels
   * (default 1).
   */
  vtkSetMacro(SampleWeight, double);
  vtkGetMacro(SampleWeight, double);
  vtkSetMacro(SampleDistance, double);
  vtkGetMacro(SampleDistance, double);
  ///@}

  /**
   * View-independent cost of a frame at brick edge `brickSize` (census of
   * that size), in unshaded samples per cell of ray length.
   */
  double PredictCost(vtkBrickVisibilityCensus* census, int brickSize, bool leap);

  /**
   * The fraction of the ray-casting cost a leap is predicted to save
   * (negative: it would cost more than it saves), view-independent.
   */
  double PredictLeapSaving(vtkBrickVisibilityCensus* census);

  /**
   * The view, as the features need it: the view direction in the volume's
   * index space (unit), pixels of the ray grid per cell^2 across the rays,
   * samples per cell along them, and the ray grid's pixels.
   */
  struct View
  {
    double Direction[3] = { 0, 0, 1 };
    double PixelsPerArea = 1.0;
    double SamplesPerLength = 1.0;
    double GridPixels = 0.0;
  };

  /**
   * The kind of sample the next predictions and observations are about (a
   * key of everything that changes a sample's cost) and its prior weight
   * against an unshaded sample. A new kind gets its own cost term.
   */
  void SetSampleKind(const std::string& kind, double priorWeight);
  const std::string& GetSampleKind() const { return this->Kind; }

  /**
   * A predicted frame: total, ray cast and entry/exit (ms; before the first
   * measurement, in unscaled units with Scaled false), and the standard
   * deviation of the total.
   */
  struct Prediction
  {
    double Mean = -1.0;
    double Sd = 0.0;
    double RayCast = -1.0;
    double EntryExit = -1.0;
    bool Scaled = false;
  };

  /**
   * The terms' values of a frame at brick size `brickSize` (its census, with
   * rays counted), leaping or not, for `view`, with the current kind of
   * sample. False if the census has no rays.
   */
  struct Features
  {
    std::vector<double> RayCast;
    std::vector<double> EntryExit;
    double Samples = 0.0;
  };
  bool ComputeFeatures(vtkBrickVisibilityCensus* census, int brickSize, bool leap, const View& view,
    Features& features);

  /**
   * Predict a frame from its features; `configuration` (>= 0) names it for
   * the per-configuration correction.
   */
  Prediction Predict(const Features& features, int configuration = -1);
  Prediction Predict(vtkBrickVisibilityCensus* census, int brickSize, bool leap, const View& view,
    int configuration = -1);

  /**
   * A measured frame: its features and the phases measured (ms; < 0 not
   * measured). A frame more than OutlierFactor (3) times its prediction
   * (with the configuration's correction) is not learned from (a compile, a
   * hitch), unless it is that configuration's second such frame in a row:
   * then it corrects that configuration alone. Returns false if nothing
   * could be learned from it.
   */
  bool Observe(const Features& features, int configuration, double rayCastMs, double entryExitMs);

  /**
   * Forget the per-configuration corrections (something changed what
   * configurations cost relative to each other).
   */
  void ResetCorrections();

  ///@{
  /**
   * What a switch costs: compiling a ray-cast variant for the first time
   * (prior 300 ms until measured), and uploading and culling bricks (prior
   * 0.2 us per brick).
   */
  void ObserveCompile(double ms);
  double GetCompileCost() const { return this->CompileCost; }
  void ObserveBrickSwitch(double bricks, double ms);
  double PredictBrickSwitch(double bricks) const { return this->SwitchCostPerBrick * bricks; }
  ///@}

  /**
   * The kinds of configuration change whose first frame costs more than
   * the frames after it.
   */
  enum Changes
  {
    CHANGE_BRICKS = 0, // another brick size, its bricks uploaded in that frame
    CHANGE_LEAP = 1,   // the leap turned on or off (a ray-cast variant compiled before)
    NUMBER_OF_CHANGES = 2
  };

  ///@{
  /**
   * What the first frame in a new configuration costs beyond the frame
   * after it, in its entry/exit pass and ray cast (ms): first use of new
   * textures and buffers, another program bound, whatever the device does
   * on a change. The brick upload and cull are not part of it
   * (PredictBrickSwitch()), nor is a first compile (GetCompileCost()).
   * ObserveChange() averages the measured excess in (it may be negative:
   * noise); PredictChange() gives it, at least 0, and until a change of
   * that kind was measured ChangePriorFraction (0.25) of `frameMs`, the
   * frame the change follows.
   */
  void ObserveChange(int kind, double ms);
  double PredictChange(int kind, double frameMs) const;
  int GetNumberOfChangeMeasurements(int kind) const;
  static constexpr double ChangePriorFraction = 0.25;
  ///@}

  /**
   * Measured frames learned from, in total.
   */
  vtkGetMacro(NumberOfObservations, int);
  vtkGetMacro(NumberOfOutliers, int);

  /**
   * The fitted cost of the current kind of sample against an unshaded one
   * (the prior weight before measurements).
   */
  double GetLearnedSampleWeight();

  ///@{
  /**
   * The device's constants as remembered: term name to (ratio to the scale,
   * relative standard deviation), plus "compile_ms", "switch_ms_per_brick",
   * "change_ms/bricks", "change_ms/leap" (where measured) and
   * "observations". SetState() makes them the priors (the scale is measured
   * again).
   */
  void GetState(std::map<std::string, std::vector<double>>& state);
  void SetState(const std::map<std::string, std::vector<double>>& state);
  ///@}

  ///@{
  /**
   * The two regressions, for diagnostics and tests.
   */
  vtkBrickCostRegression* GetRayCastModel();
  vtkBrickCostRegression* GetEntryExitModel();
  ///@}

protected:
  vtkBrickCostModel();
  ~vtkBrickCostModel() override;

  enum Constants
  {
    LEAP = 0,
    FACES = 1,
    BRICKS = 2
  };

  double RayLength(vtkBrickVisibilityCensus* census, int brickSize, bool leap) const;
  void Pad(Features& features) const;
  // `given` padded to the terms there are now, the scale shared and the
  // pins applied; false if it has no features.
  bool Prepare(const Features& given, Features& features);
  // The configuration's correction learned from a measured frame against the
  // fitted model's phases r and e (ms), and the factor it applies to the
  // fitted model's prediction (1 without one).
  void Correct(int configuration, double r, double e, double rayCastMs, double entryExitMs);
  double CorrectionFactor(int configuration) const;
  int KindTerm(const std::string& kind, double priorWeight);
  double UnshadedSampleCost();
  double GetConstant(int which); // LEAP, FACES, BRICKS in unshaded samples
  void ApplyPins();
  void ShareScale();

  vtkSmartPointer<vtkBrickCostRegression> RayCastModel;
  vtkSmartPointer<vtkBrickCostRegression> EntryExitModel;
  // Terms of the ray-cast model, and one per kind of sample.
  int LeapTerm = -1;
  int RaysTerm = -1;
  int HopsTerm = -1;
  int RayFrameTerm = -1;
  std::map<std::string, int> KindTerms;
  std::map<std::string, double> KindWeights;
  std::map<std::string, std::vector<double>> RememberedKinds; // from SetState()
  std::string Kind;
  int SampleTerm = -1;
  // Terms of the entry/exit model.
  int FacesTerm = -1;
  int BricksTerm = -1;
  int PixelsTerm = -1;
  int EntryExitFrameTerm = -1;

  double Prior[3] = { 0.3, 8.0, 100.0 };
  double PinnedValue[3] = { 0.3, 8.0, 100.0 };
  bool Pinned[3] = { false, false, false };
  double LeapEfficiency = 1.0;
  double SampleWeight = 1.0;
  double SampleDistance = 1.0;

  // Per configuration: sum of log(measured / predicted) and its weight.
  std::map<int, std::pair<double, double>> Corrections;
  // Per configuration, the outliers observed since its last learned frame.
  std::map<int, int> OutliersInARow;
  double CompileCost = 300.0;
  int CompileMeasurements = 0;
  double SwitchCostPerBrick = 2e-4;
  int SwitchMeasurements = 0;
  double ChangeCost[NUMBER_OF_CHANGES] = { 0.0, 0.0 };
  int ChangeMeasurements[NUMBER_OF_CHANGES] = { 0, 0 };
  int NumberOfObservations = 0;
  int NumberOfOutliers = 0;

private:
  vtkBrickCostModel(const vtkBrickCostModel&) = delete;
  void operator=(const vtkBrickCostModel&) = delete;
};

#endif

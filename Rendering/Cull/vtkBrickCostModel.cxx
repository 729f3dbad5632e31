#include "vtkBrickCostModel.h"

#include "vtkBrickCostRegression.h"
#include "vtkBrickVisibilityCensus.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkBrickCostModel);

namespace
{
// Relative uncertainty of the prior shape on a device never measured, of a
// kind of sample first seen, and the floor of a remembered one.
constexpr double UnknownShape = 1.0;
constexpr double UnknownKind = 0.5;
constexpr double RememberedFloor = 0.15;
// The share a configuration's prediction may be off by before it is
// measured in, shrinking with each measurement in it.
constexpr double Misfit = 0.08;
// Weight of the prior in a configuration's correction, in measurements.
constexpr double CorrectionPrior = 2.0;
// Prior shape of the other terms, in unshaded samples: a ray that meets a
// visible brick (set-up, entry/exit look-ups) and a pixel of the ray grid
// (the entry/exit targets are cleared).
constexpr double RayPrior = 10.0;
constexpr double PixelPrior = 1.0;
// Prior cost of a leap over one culled brick (a hop), in unshaded samples:
// one pass of the leap's loop (an occupancy fetch, the steps to the brick's
// far face), no volume fetch, no gradient, whatever the kind of sample.
constexpr double HopPrior = 1.0;
// A measured phase this many times its prediction is not learned from.
constexpr double OutlierFactor = 3.0;
// The remembered names of the change costs (vtkBrickCostModel::Changes).
const char* const ChangeNames[vtkBrickCostModel::NUMBER_OF_CHANGES] = { "change_ms/bricks",
  "change_ms/leap" };
}

//------------------------------------------------------------------------------
vtkBrickCostModel::vtkBrickCostModel()
{
  this->RayCastModel = vtkSmartPointer<vtkBrickCostRegression>::New();
  this->EntryExitModel = vtkSmartPointer<vtkBrickCostRegression>::New();
  this->LeapTerm = this->RayCastModel->AddTerm(this->Prior[LEAP], UnknownShape);
  this->RaysTerm = this->RayCastModel->AddTerm(RayPrior, UnknownShape);
  this->HopsTerm = this->RayCastModel->AddTerm(HopPrior, UnknownShape);
  this->RayFrameTerm = this->RayCastModel->AddTerm(0.0, UnknownShape, 0.5);
  this->FacesTerm = this->EntryExitModel->AddTerm(this->Prior[FACES], UnknownShape);
  this->BricksTerm = this->EntryExitModel->AddTerm(this->Prior[BRICKS], UnknownShape);
  this->PixelsTerm = this->EntryExitModel->AddTerm(PixelPrior, UnknownShape);
  this->EntryExitFrameTerm = this->EntryExitModel->AddTerm(0.0, UnknownShape, 0.5);
  this->SetSampleKind("blend0-c1", 1.0); // unshaded composite, until told
}

//------------------------------------------------------------------------------
vtkBrickCostModel::~vtkBrickCostModel() = default;

//------------------------------------------------------------------------------
vtkBrickCostRegression* vtkBrickCostModel::GetRayCastModel()
{
  return this->RayCastModel;
}

//------------------------------------------------------------------------------
vtkBrickCostRegression* vtkBrickCostModel::GetEntryExitModel()
{
  return this->EntryExitModel;
}

//------------------------------------------------------------------------------
void vtkBrickCostModel::SetLeapCost(double value)
{
  this->PinnedValue[LEAP] = std::max(value, 0.0);
  this->Pinned[LEAP] = true;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkBrickCostModel::SetFaceCost(double value)
{
  this->PinnedValue[FACES] = std::max(value, 0.0);
  this->Pinned[FACES] = true;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkBrickCostModel::SetBrickCost(double value)
{
  this->PinnedValue[BRICKS] = std::max(value, 0.0);
  this->Pinned[BRICKS] = true;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkBrickCostModel::UnpinConstants()
{
  std::fill(this->Pinned, this->Pinned + 3, false);
  this->RayCastModel->UnpinTerm(this->LeapTerm);
  this->EntryExitModel->UnpinTerm(this->FacesTerm);
  this->EntryExitModel->UnpinTerm(this->BricksTerm);
  this->Modified();
}

//------------------------------------------------------------------------------
double vtkBrickCostModel::UnshadedSampleCost()
{
  // The fitted cost of an unshaded sample: of the kind whose prior weight is
  // 1 if one was seen, else the current kind's over its prior weight.
  vtkBrickCostRegression* model = this->RayCastModel;
  if (model->GetPriorScale() <= 0.0)
  {
    return -1.0;
  }
  for (const auto& kind : this->KindTerms)
  {
    if (this->KindWeights[kind.first] == 1.0 && model->GetTermObserved(kind.second))
    {
      const double c = model->GetCoefficient(kind.second);
      if (c > 0.0)
      {
        return c;
      }
    }
  }
  const double c = model->GetCoefficient(this->SampleTerm);
  return c > 0.0 ? c / std::max(this->KindWeights[this->Kind], 1e-6) : model->GetPriorScale();
}

//------------------------------------------------------------------------------
void vtkBrickCostModel::ApplyPins()
{
  if (!this->Pinned[LEAP] && !this->Pinned[FACES] && !this->Pinned[BRICKS])
  {
    return;
  }
  const double unit = this->UnshadedSampleCost();
  if (unit <= 0.0)
  {
    return;
  }
  if (this->Pinned[LEAP])
  {
    this->RayCastModel->PinTerm(this->LeapTerm, this->PinnedValue[LEAP] * unit);
  }
  if (this->Pinned[FACES])
  {
    this->EntryExitModel->PinTerm(this->FacesTerm, this->PinnedValue[FACES] * unit);
  }
  if (this->Pinned[BRICKS])
  {
    this->EntryExitModel->PinTerm(this->BricksTerm, this->PinnedValue[BRICKS] * unit);
  }
}

//------------------------------------------------------------------------------
double vtkBrickCostModel::GetConstant(int which)
{
  if (this->Pinned[which])
  {
    return this->PinnedValue[which];
  }
  // In unshaded samples: the fitted coefficient over the fitted cost of one
  // unshaded sample (the prior's ratio before any measurement).
  const double unit = this->UnshadedSampleCost();
  vtkBrickCostRegression* model = which == LEAP ? this->RayCastModel.Get() : this->EntryExitModel.Get();
  const int term = which == LEAP ? this->LeapTerm : (which == FACES ? this->FacesTerm : this->BricksTerm);
  if (which != LEAP)
  {
    this->ShareScale();
  }
  const double c = model->GetCoefficient(term);
  return unit > 0.0 && c >= 0.0 ? c / unit : model->GetTermRatio(term);
}

//------------------------------------------------------------------------------
double vtkBrickCostModel::GetLeapCost()
{
  return this->GetConstant(LEAP);
}

//------------------------------------------------------------------------------
double vtkBrickCostModel::GetFaceCost()
{
  return this->GetConstant(FACES);
}

//------------------------------------------------------------------------------
double vtkBrickCostModel::GetBrickCost()
{
  return this->GetConstant(BRICKS);
}

//------------------------------------------------------------------------------
double vtkBrickCostModel::GetLearnedSampleWeight()
{
  const double unit = this->UnshadedSampleCost();
  const double c = this->RayCastModel->GetCoefficient(this->SampleTerm);
  return unit > 0.0 && c > 0.0 ? c / unit : this->KindWeights[this->Kind];
}

//------------------------------------------------------------------------------
int vtkBrickCostModel::KindTerm(const std::string& kind, double priorWeight)
{
  auto found = this->KindTerms.find(kind);
  if (found != this->KindTerms.end())
  {
    return found->second;
  }
  vtkBrickCostRegression* model = this->RayCastModel;
  auto remembered = this->RememberedKinds.find(kind);
  int term;
  if (remembered != this->RememberedKinds.end() && remembered->second.size() >= 2)
  {
    term = model->AddTerm(remembered->second[0], std::max(remembered->second[1], RememberedFloor));
  }
  else
  {
    // The prior weight times what an unshaded sample was fitted to cost (in
    // units of the scale), if that is known yet.
    double unit = 1.0;
    if (model->GetPriorScale() > 0.0 && !this->KindTerms.empty())
    {
      const double c = this->UnshadedSampleCost();
      unit = c > 0.0 ? c / model->GetPriorScale() : 1.0;
    }
    term = model->AddTerm(priorWeight * unit, UnknownKind);
  }
  this->KindTerms[kind] = term;
  this->KindWeights[kind] = priorWeight;
  return term;
}

//------------------------------------------------------------------------------
void vtkBrickCostModel::SetSampleKind(const std::string& kind, double priorWeight)
{
  if (kind == this->Kind && this->SampleTerm >= 0)
  {
    return;
  }
  this->SampleTerm = this->KindTerm(kind, std::max(priorWeight, 1e-3));
  this->Kind = kind;
}

//------------------------------------------------------------------------------
void vtkBrickCostModel::ShareScale()
{
  // One scale for both phases until each is measured: the prior shape says
  // how entry/exit costs compare with samples.
  const double rc = this->RayCastModel->GetPriorScale();
  const double ee = this->EntryExitModel->GetPriorScale();
  if (rc > 0.0 && ee <= 0.0)
  {
    this->EntryExitModel->SetPriorScale(rc);
  }
  else if (ee > 0.0 && rc <= 0.0)
  {
    this->RayCastModel->SetPriorScale(ee);
  }
}

//------------------------------------------------------------------------------
void vtkBrickCostModel::Pad(Features& features) const
{
  // Kinds of sample added since the features were computed.
  features.RayCast.resize(this->RayCastModel->GetNumberOfTerms(), 0.0);
  features.EntryExit.resize(this->EntryExitModel->GetNumberOfTerms(), 0.0);
}

//------------------------------------------------------------------------------
bool vtkBrickCostModel::ComputeFeatures(vtkBrickVisibilityCensus* census, int brickSize, bool leap,
  const View& view, Features& features)
{
  std::vector<double>& rayCast = features.RayCast;
  std::vector<double>& entryExit = features.EntryExit;
  rayCast.assign(this->RayCastModel->GetNumberOfTerms(), 0.0);
  entryExit.assign(this->EntryExitModel->GetNumberOfTerms(), 0.0);
  features.Samples = 0.0;
  if (!census || !census->GetRaysCounted() || brickSize < 1)
  {
    return false;
  }
  const vtkBrickVisibilityCensus::RaySums rays = census->EstimateRays(view.Direction);
  const double p = std::max(view.PixelsPerArea, 0.0);
  const double k = std::max(view.SamplesPerLength, 0.0);
  // A leap takes no sample in the culled bricks it skips (sample counting
  // counts none there); each skipped brick costs a hop instead, whatever the
  // kind of sample.
  const double samples = leap
    ? p * k * std::max(rays.EntryExit - this->LeapEfficiency * rays.Cavity, 0.0)
    : p * k * rays.EntryExit;
  rayCast[this->SampleTerm] = samples;
  features.Samples = samples;
  rayCast[this->LeapTerm] = leap ? samples : 0.0;
  rayCast[this->HopsTerm] = leap ? p * rays.Crossings : 0.0;
  rayCast[this->RaysTerm] = p * rays.Covered;
  rayCast[this->RayFrameTerm] = 1.0;
  const double norm = std::sqrt(view.Direction[0] * view.Direction[0] +
    view.Direction[1] * view.Direction[1] + view.Direction[2] * view.Direction[2]);
  double projected = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    projected += static_cast<double>(census->GetNumberOfBoundaryFaces(a)) *
      std::abs(view.Direction[a]) / std::max(norm, 1e-12);
  }
  entryExit[this->FacesTerm] = p * brickSize * brickSize * projected;
  entryExit[this->BricksTerm] = static_cast<double>(census->GetNumberOfVisibleBricks());
  entryExit[this->PixelsTerm] = std::max(view.GridPixels, 0.0);
  entryExit[this->EntryExitFrameTerm] = 1.0;
  return true;
}

//------------------------------------------------------------------------------
vtkBrickCostModel::Prediction vtkBrickCostModel::Predict(vtkBrickVisibilityCensus* census,
  int brickSize, bool leap, const View& view, int configuration)
{
  Features features;
  if (!this->ComputeFeatures(census, brickSize, leap, view, features))
  {
    return Prediction();
  }
  return this->Predict(features, configuration);
}

//------------------------------------------------------------------------------
bool vtkBrickCostModel::Prepare(const Features& given, Features& features)
{
  if (given.RayCast.empty() || given.EntryExit.empty())
  {
    return false;
  }
  features = given;
  this->Pad(features);
  this->ShareScale();
  this->ApplyPins();
  return true;
}

//------------------------------------------------------------------------------
vtkBrickCostModel::Prediction vtkBrickCostModel::Predict(const Features& given, int configuration)
{
  Prediction prediction;
  Features features;
  if (!this->Prepare(given, features))
  {
    return prediction;
  }
  const std::vector<double>& rc = features.RayCast;
  const std::vector<double>& ee = features.EntryExit;
  if (this->RayCastModel->GetPriorScale() <= 0.0)
  {
    // Nothing measured: the prior shape at scale 1 (it ranks, it does not
    // say milliseconds).
    double r = 0.0, e = 0.0;
    for (size_t i = 0; i < rc.size(); ++i)
    {
      r += this->RayCastModel->GetTermRatio(static_cast<int>(i)) * rc[i];
    }
    for (size_t i = 0; i < ee.size(); ++i)
    {
      e += this->EntryExitModel->GetTermRatio(static_cast<int>(i)) * ee[i];
    }
    prediction.RayCast = r;
    prediction.EntryExit = e;
    prediction.Mean = r + e;
    return prediction;
  }
  double sdR = 0.0, sdE = 0.0;
  prediction.RayCast = this->RayCastModel->Predict(rc.data(), &sdR);
  prediction.EntryExit = this->EntryExitModel->Predict(ee.data(), &sdE);
  prediction.Scaled = true;
  double total = prediction.RayCast + prediction.EntryExit;
  double misfit = Misfit;
  auto correction = this->Corrections.find(configuration);
  if (configuration >= 0 && correction != this->Corrections.end())
  {
    total *= this->CorrectionFactor(configuration);
    misfit /= std::sqrt(1.0 + correction->second.second);
  }
  prediction.Mean = total;
  prediction.Sd = std::sqrt(sdR * sdR + sdE * sdE + misfit * misfit * total * total);
  return prediction;
}

//------------------------------------------------------------------------------
bool vtkBrickCostModel::Observe(
  const Features& given, int configuration, double rayCastMs, double entryExitMs)
{
  Features features;
  if ((rayCastMs <= 0.0 && entryExitMs <= 0.0) || !this->Prepare(given, features))
  {
    return false;
  }
  const std::vector<double>& rc = features.RayCast;
  const std::vector<double>& ee = features.EntryExit;
  // A frame far slower than predicted (with the configuration's correction)
  // is not what these terms cost (a compile, a stall): not learned from, once
  // the model has seen a few. A stall does not come back; a configuration
  // that is that slow every time does: its second outlier in a row corrects
  // that configuration alone (the shared fit stays as it was), else a
  // prediction several times too low could never be measured away.
  if (this->RayCastModel->GetPriorScale() > 0.0 && this->NumberOfObservations >= 3)
  {
    // The fitted model's phases (the frame not learned from).
    const double r = this->RayCastModel->Predict(rc.data());
    const double e = this->EntryExitModel->Predict(ee.data());
    const double correction = this->CorrectionFactor(configuration);
    if ((rayCastMs > 0.0 && r > 0.0 && rayCastMs > OutlierFactor * correction * r) ||
      (entryExitMs > 0.0 && e > 0.0 && entryExitMs > OutlierFactor * correction * e))
    {
      ++this->NumberOfOutliers;
      if (configuration < 0 || ++this->OutliersInARow[configuration] < 2)
      {
        return false;
      }
      this->Correct(configuration, r, e, rayCastMs, entryExitMs);
      return true;
    }
  }
  if (configuration >= 0)
  {
    this->OutliersInARow[configuration] = 0;
  }
  bool learned = false;
  if (rayCastMs > 0.0)
  {
    learned = this->RayCastModel->Observe(rc.data(), rayCastMs) || learned;
  }
  this->ShareScale();
  if (entryExitMs > 0.0)
  {
    learned = this->EntryExitModel->Observe(ee.data(), entryExitMs) || learned;
  }
  this->ShareScale();
  if (!learned)
  {
    return false;
  }
  ++this->NumberOfObservations;
  this->ApplyPins();
  // What the model, fitted with this frame, still misses in its configuration.
  this->Correct(configuration, this->RayCastModel->Predict(rc.data()),
    this->EntryExitModel->Predict(ee.data()), rayCastMs, entryExitMs);
  return true;
}

//------------------------------------------------------------------------------
void vtkBrickCostModel::Correct(
  int configuration, double r, double e, double rayCastMs, double entryExitMs)
{
  if (configuration < 0)
  {
    return;
  }
  const double measured = (rayCastMs > 0.0 ? rayCastMs : r) + (entryExitMs > 0.0 ? entryExitMs : e);
  if (r + e > 0.0 && measured > 0.0)
  {
    auto& c = this->Corrections[configuration];
    c.first = 0.9 * c.first + std::log(measured / (r + e));
    c.second = 0.9 * c.second + 1.0;
  }
}

//------------------------------------------------------------------------------
double vtkBrickCostModel::CorrectionFactor(int configuration) const
{
  auto correction = this->Corrections.find(configuration);
  if (configuration < 0 || correction == this->Corrections.end())
  {
    return 1.0;
  }
  return std::exp(correction->second.first / (correction->second.second + CorrectionPrior));
}

//------------------------------------------------------------------------------
void vtkBrickCostModel::ResetCorrections()
{
  this->Corrections.clear();
  this->OutliersInARow.clear();
}

//------------------------------------------------------------------------------
void vtkBrickCostModel::ObserveCompile(double ms)
{
  if (!(ms >= 0.0) || !std::isfinite(ms))
  {
    return;
  }
  // The first measurement replaces the prior; later ones average in.
  this->CompileCost = this->CompileMeasurements == 0 ? ms : 0.7 * this->CompileCost + 0.3 * ms;
  ++this->CompileMeasurements;
}

//------------------------------------------------------------------------------
void vtkBrickCostModel::ObserveBrickSwitch(double bricks, double ms)
{
  if (!(bricks > 0.0) || !(ms >= 0.0) || !std::isfinite(ms))
  {
    return;
  }
  const double perBrick = ms / bricks;
  this->SwitchCostPerBrick =
    this->SwitchMeasurements == 0 ? perBrick : 0.7 * this->SwitchCostPerBrick + 0.3 * perBrick;
  ++this->SwitchMeasurements;
}

//------------------------------------------------------------------------------
void vtkBrickCostModel::ObserveChange(int kind, double ms)
{
  if (kind < 0 || kind >= NUMBER_OF_CHANGES || !std::isfinite(ms))
  {
    return;
  }
  // Averaged as measured, negative ones too: a clamp would bias the noise
  // of two frames' difference upwards.
  double& cost = this->ChangeCost[kind];
  cost = this->ChangeMeasurements[kind] == 0 ? ms : 0.7 * cost + 0.3 * ms;
  ++this->ChangeMeasurements[kind];
}

//------------------------------------------------------------------------------
double vtkBrickCostModel::PredictChange(int kind, double frameMs) const
{
  if (kind < 0 || kind >= NUMBER_OF_CHANGES)
  {
    return 0.0;
  }
  if (this->ChangeMeasurements[kind] == 0)
  {
    return frameMs > 0.0 ? ChangePriorFraction * frameMs : 0.0;
  }
  return std::max(this->ChangeCost[kind], 0.0);
}

//------------------------------------------------------------------------------
int vtkBrickCostModel::GetNumberOfChangeMeasurements(int kind) const
{
  return kind >= 0 && kind < NUMBER_OF_CHANGES ? this->ChangeMeasurements[kind] : 0;
}

//------------------------------------------------------------------------------
void vtkBrickCostModel::GetState(std::map<std::string, std::vector<double>>& state)
{
  state.clear();
  this->ShareScale();
  auto put = [&](const std::string& name, vtkBrickCostRegression* model, int term) {
    const double scale = model->GetPriorScale();
    if (scale <= 0.0 || model->GetNumberOfObservations() <= 0.0 || model->GetTermPinned(term))
    {
      return;
    }
    const double c = model->GetCoefficient(term);
    const double sd = model->GetCoefficientSd(term);
    const double ratio = c / scale;
    const double relative = c > 0.0 ? std::min(std::max(sd / c, 0.05), 1.0) : 1.0;
    state[name] = { ratio, relative };
  };
  put("raycast/leap", this->RayCastModel, this->LeapTerm);
  put("raycast/rays", this->RayCastModel, this->RaysTerm);
  put("raycast/hops", this->RayCastModel, this->HopsTerm);
  put("raycast/frame", this->RayCastModel, this->RayFrameTerm);
  for (const auto& kind : this->KindTerms)
  {
    put("raycast/samples:" + kind.first, this->RayCastModel, kind.second);
  }
  // The entry/exit terms against the ray cast's scale, so that the two
  // phases keep their proportion when the scale is measured again.
  const double rcScale = this->RayCastModel->GetPriorScale();
  const double eeScale = this->EntryExitModel->GetPriorScale();
  const std::string names[4] = { "entryexit/faces", "entryexit/bricks", "entryexit/pixels",
    "entryexit/frame" };
  const int terms[4] = { this->FacesTerm, this->BricksTerm, this->PixelsTerm, this->EntryExitFrameTerm };
  for (int i = 0; i < 4; ++i)
  {
    put(names[i], this->EntryExitModel, terms[i]);
    auto found = state.find(names[i]);
    if (found != state.end() && rcScale > 0.0 && eeScale > 0.0)
    {
      found->second[0] *= eeScale / rcScale;
    }
  }
  if (this->CompileMeasurements > 0)
  {
    state["compile_ms"] = { this->CompileCost };
  }
  if (this->SwitchMeasurements > 0)
  {
    state["switch_ms_per_brick"] = { this->SwitchCostPerBrick };
  }
  for (int kind = 0; kind < NUMBER_OF_CHANGES; ++kind)
  {
    if (this->ChangeMeasurements[kind] > 0)
    {
      state[ChangeNames[kind]] = { std::max(this->ChangeCost[kind], 0.0) };
    }
  }
  state["observations"] = { static_cast<double>(this->NumberOfObservations) };
}

//------------------------------------------------------------------------------
void vtkBrickCostModel::SetState(const std::map<std::string, std::vector<double>>& state)
{
  auto shape = [&](const std::string& name, vtkBrickCostRegression* model, int term) {
    auto found = state.find(name);
    if (found != state.end() && found->second.size() >= 2 && std::isfinite(found->second[0]) &&
      found->second[0] >= 0.0)
    {
      model->SetTermShape(term, found->second[0], std::max(found->second[1], RememberedFloor));
    }
  };
  shape("raycast/leap", this->RayCastModel, this->LeapTerm);
  shape("raycast/rays", this->RayCastModel, this->RaysTerm);
  shape("raycast/hops", this->RayCastModel, this->HopsTerm);
  shape("raycast/frame", this->RayCastModel, this->RayFrameTerm);
  shape("entryexit/faces", this->EntryExitModel, this->FacesTerm);
  shape("entryexit/bricks", this->EntryExitModel, this->BricksTerm);
  shape("entryexit/pixels", this->EntryExitModel, this->PixelsTerm);
  shape("entryexit/frame", this->EntryExitModel, this->EntryExitFrameTerm);
  const std::string prefix = "raycast/samples:";
  for (const auto& entry : state)
  {
    if (entry.first.compare(0, prefix.size(), prefix) == 0 && entry.second.size() >= 2)
    {
      const std::string kind = entry.first.substr(prefix.size());
      this->RememberedKinds[kind] = entry.second;
      auto term = this->KindTerms.find(kind);
      if (term != this->KindTerms.end())
      {
        shape(entry.first, this->RayCastModel, term->second);
      }
    }
  }
  auto scalar = [&](const char* name, double& value, int& count) {
    auto found = state.find(name);
    if (found != state.end() && !found->second.empty() && std::isfinite(found->second[0]) &&
      found->second[0] >= 0.0)
    {
      value = found->second[0];
      count = std::max(count, 1);
    }
  };
  scalar("compile_ms", this->CompileCost, this->CompileMeasurements);
  scalar("switch_ms_per_brick", this->SwitchCostPerBrick, this->SwitchMeasurements);
  for (int kind = 0; kind < NUMBER_OF_CHANGES; ++kind)
  {
    scalar(ChangeNames[kind], this->ChangeCost[kind], this->ChangeMeasurements[kind]);
  }
}

//------------------------------------------------------------------------------
double vtkBrickCostModel::RayLength(
  vtkBrickVisibilityCensus* census, int brickSize, bool leap) const
{
  const double s = brickSize;
  const double bricks = static_cast<double>(census->GetNumberOfSpannedBricks()) -
    (leap ? this->LeapEfficiency * static_cast<double>(census->GetNumberOfCavityBricks()) : 0.0);
  return s * s * s * std::max(bricks, 0.0) / 3.0;
}

//------------------------------------------------------------------------------
double vtkBrickCostModel::PredictCost(vtkBrickVisibilityCensus* census, int brickSize, bool leap)
{
  const double s = brickSize;
  const double samples =
    this->RayLength(census, brickSize, leap) / std::max(this->SampleDistance, 1e-6);
  const double rayCast = samples * (this->SampleWeight + (leap ? this->GetLeapCost() : 0.0));
  const double entryExit =
    this->GetFaceCost() * static_cast<double>(census->GetNumberOfBoundaryFaces()) * s * s;
  const double bricks = this->GetBrickCost() * static_cast<double>(census->GetNumberOfVisibleBricks());
  return rayCast + entryExit + bricks;
}

//------------------------------------------------------------------------------
double vtkBrickCostModel::PredictLeapSaving(vtkBrickVisibilityCensus* census)
{
  const double without = this->RayLength(census, 1, false) * this->SampleWeight;
  if (without <= 0.0)
  {
    return 0.0; // no ray casting at all
  }
  // Without cavities this is the leap test's cost alone (negative).
  const double with =
    this->RayLength(census, 1, true) * (this->SampleWeight + this->GetLeapCost());
  return 1.0 - with / without;
}

//------------------------------------------------------------------------------
void vtkBrickCostModel::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LeapCost: " << this->GetLeapCost() << (this->Pinned[LEAP] ? " (pinned)" : "") << "\n";
  os << indent << "FaceCost: " << this->GetFaceCost() << (this->Pinned[FACES] ? " (pinned)" : "") << "\n";
  os << indent << "BrickCost: " << this->GetBrickCost() << (this->Pinned[BRICKS] ? " (pinned)" : "")
     << "\n";
  os << indent << "LeapEfficiency: " << this->LeapEfficiency << "\n";
  os << indent << "SampleWeight: " << this->SampleWeight << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "SampleKind: " << this->Kind << " (fitted weight " << this->GetLearnedSampleWeight()
     << ")\n";
  os << indent << "CompileCost: " << this->CompileCost << " ms (" << this->CompileMeasurements
     << " measured)\n";
  os << indent << "SwitchCostPerBrick: " << this->SwitchCostPerBrick << " ms ("
     << this->SwitchMeasurements << " measured)\n";
  for (int kind = 0; kind < NUMBER_OF_CHANGES; ++kind)
  {
    os << indent << ChangeNames[kind] << ": " << this->ChangeCost[kind] << " ms ("
       << this->ChangeMeasurements[kind] << " measured)\n";
  }
  os << indent << "NumberOfObservations: " << this->NumberOfObservations << "\n";
  os << indent << "RayCastModel:\n";
  this->RayCastModel->PrintSelf(os, indent.GetNextIndent());
  os << indent << "EntryExitModel:\n";
  this->EntryExitModel->PrintSelf(os, indent.GetNextIndent());
}

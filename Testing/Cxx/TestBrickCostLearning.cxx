// The cost learning without a GPU, on synthetic costs: the online regression
// (vtkBrickCostRegression), the exploration policy (vtkBrickCostExplorer),
// the two together on a synthetic device, the model's outlier rule
// (vtkBrickCostModel), and the device memory
// (vtkBrickCostCache: corrupt files, other devices' entries, concurrent
// writers, the environment's file name).
#include "vtkBrickCostCache.h"
#include "vtkBrickCostExplorer.h"
#include "vtkBrickCostModel.h"
#include "vtkBrickCostRegression.h"
#include "vtkNew.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace
{
int failures = 0;

void Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++failures;
  }
}

double Dot(const std::vector<double>& a, const std::vector<double>& b)
{
  double s = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    s += a[i] * b[i];
  }
  return s;
}

//------------------------------------------------------------------------------
void TestRegression()
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.2, 1.0);
  std::normal_distribution<double> noise(0.0, 0.03);
  // The truth: the prior's shape is off by 2x and 0.5x on two terms; a third
  // term costs nothing although its prior says it does.
  const std::vector<double> truth = { 2.0, 6.0, 0.0, 1.5 };
  vtkNew<vtkBrickCostRegression> model;
  model->AddTerm(1.0, 1.0);
  model->AddTerm(6.0 * 0.5, 1.0); // prior half the truth
  model->AddTerm(1.0, 1.0);        // prior says it costs
  model->AddTerm(0.0, 1.0, 0.5);   // an offset
  std::vector<double> x(4);
  Check(model->Predict(x.data()) < 0.0, "a prediction before the scale is known");
  double firstSd = -1.0;
  for (int i = 0; i < 60; ++i)
  {
    x = { unit(random), unit(random), unit(random), 1.0 };
    const double y = Dot(truth, x) * (1.0 + noise(random));
    Check(model->Observe(x.data(), y), "an observation was refused");
    if (i == 0)
    {
      // The scale: the prior's shape predicts the first observation.
      std::vector<double> prior = { 1.0, 3.0, 1.0, 0.0 };
      Check(std::abs(model->GetPriorScale() * Dot(prior, x) - y) < 1e-6 * y,
        "the first observation does not set the scale");
      double sd = 0.0;
      model->Predict(x.data(), &sd);
      firstSd = sd;
    }
  }
  for (int t = 0; t < 4; ++t)
  {
    const double c = model->GetCoefficient(t);
    Check(c >= 0.0, "a negative coefficient");
    Check(std::abs(c - truth[t]) < 0.15 * std::max(truth[t], 1.0),
      "term " + std::to_string(t) + " fitted to " + std::to_string(c) + ", truth " +
        std::to_string(truth[t]));
  }
  x = { 0.6, 0.4, 0.8, 1.0 };
  double sd = 0.0;
  const double predicted = model->Predict(x.data(), &sd);
  Check(std::abs(predicted - Dot(truth, x)) < 0.04 * Dot(truth, x), "prediction off");
  Check(sd > 0.0 && sd < firstSd, "the uncertainty did not shrink");
  Check(model->GetEstimatedNoise() > 0.01 && model->GetEstimatedNoise() < 0.08,
    "estimated noise " + std::to_string(model->GetEstimatedNoise()) + " for 3 %");

  // A pinned term keeps its value; the others take up what it misses.
  model->PinTerm(1, 3.0);
  Check(model->GetCoefficient(1) == 3.0 && model->GetCoefficientSd(1) == 0.0, "pinned term refitted");
  for (int i = 0; i < 20; ++i)
  {
    x = { unit(random), unit(random), unit(random), 1.0 };
    model->Observe(x.data(), Dot(truth, x));
  }
  Check(model->GetCoefficient(1) == 3.0, "pinned term changed by observations");
  model->UnpinTerm(1);
  Check(std::abs(model->GetCoefficient(1) - truth[1]) < 0.15 * truth[1], "unpinned term not refitted");

  // Forgetting follows a device that becomes twice as slow.
  model->SetForgetting(0.9);
  for (int i = 0; i < 80; ++i)
  {
    x = { unit(random), unit(random), unit(random), 1.0 };
    model->Observe(x.data(), 2.0 * Dot(truth, x));
  }
  x = { 0.6, 0.4, 0.8, 1.0 };
  Check(std::abs(model->Predict(x.data()) - 2.0 * Dot(truth, x)) < 0.1 * 2.0 * Dot(truth, x),
    "forgetting did not follow a slower device");

  // Bad input is refused, not learned.
  x = { 1.0, std::nan(""), 1.0, 1.0 };
  Check(!model->Observe(x.data(), 1.0), "NaN feature accepted");
  x = { 1.0, 1.0, 1.0, 1.0 };
  Check(!model->Observe(x.data(), -1.0) && !model->Observe(x.data(), 0.0), "non-positive cost accepted");

  // A term added later (a new kind of sample) joins the fit.
  const int added = model->AddTerm(4.0, 0.5);
  Check(added == 4 && model->GetNumberOfTerms() == 5, "AddTerm");
  std::vector<double> x5 = { 0.5, 0.5, 0.5, 1.0, 0.7 };
  const double before = model->Predict(x5.data());
  for (int i = 0; i < 30; ++i)
  {
    x5 = { unit(random), unit(random), unit(random), 1.0, unit(random) };
    std::vector<double> t5 = { 2.0 * truth[0], 2.0 * truth[1], 0.0, 2.0 * truth[3], 20.0 };
    model->Observe(x5.data(), Dot(t5, x5));
  }
  Check(std::abs(model->GetCoefficient(4) - 20.0) < 3.0 && before > 0.0,
    "a new term fitted to " + std::to_string(model->GetCoefficient(4)));
}

//------------------------------------------------------------------------------
// A synthetic device: configuration c costs truth[c] (ms) times view noise;
// the "model" knows a configuration's cost after one measurement and,
// before, believes truth * (1 + bias[c]) with an uncertainty of sd.
struct Device
{
  std::vector<double> Truth;
  std::vector<double> Bias;
  std::vector<double> Switch;
  double Sd = 0.15;
};

struct Run
{
  int Frames = 0;
  int Explorations = 0;
  int ExplorationFrames = 0;
  int Switches = 0;
  int Final = -1;
  double WorstSlowdown = 0.0; // exploring frame / frame before (predicted costs)
  int CalibratedAt = -1;
};

Run Simulate(vtkBrickCostExplorer* explorer, const Device& d, int frames, int start,
  std::mt19937& random, bool refreshEveryFrame = false)
{
  std::normal_distribution<double> noise(0.0, 0.02);
  const int n = static_cast<int>(d.Truth.size());
  std::vector<int> measured(n, 0);
  Run run;
  int current = start;
  double last = d.Truth[start];
  for (int f = 0; f < frames; ++f)
  {
    if (refreshEveryFrame)
    {
      explorer->Refresh();
    }
    std::vector<vtkBrickCostExplorer::Candidate> candidates(n);
    for (int c = 0; c < n; ++c)
    {
      candidates[c].Admissible = true;
      const bool known = measured[c] > 0 && !refreshEveryFrame;
      candidates[c].Mean = known ? d.Truth[c] : d.Truth[c] * (1.0 + d.Bias[c]);
      candidates[c].Sd = (known ? 0.02 : d.Sd) * candidates[c].Mean;
      candidates[c].SwitchCost = c == current ? 0.0 : d.Switch[c];
    }
    const int next = explorer->Choose(candidates, current, last);
    const double cost =
      d.Truth[next] * (1.0 + noise(random)) + (next != current ? d.Switch[next] : 0.0);
    if (explorer->GetExploring() || explorer->GetReturning())
    {
      run.WorstSlowdown = std::max(run.WorstSlowdown, cost / last);
    }
    if (next != current)
    {
      ++run.Switches;
    }
    else
    {
      ++measured[next]; // a clean frame
      explorer->RecordMeasurement(next);
    }
    if (explorer->GetCalibrated() && run.CalibratedAt < 0)
    {
      run.CalibratedAt = f;
    }
    else if (!explorer->GetCalibrated())
    {
      run.CalibratedAt = -1;
    }
    current = next;
    last = cost;
  }
  run.Frames = explorer->GetNumberOfFrames();
  run.Explorations = explorer->GetNumberOfExplorations();
  run.ExplorationFrames = explorer->GetNumberOfExplorationFrames();
  run.Final = current;
  return run;
}

//------------------------------------------------------------------------------
void TestExplorer()
{
  std::mt19937 random(11);
  // 10 configurations; the best (3) looks 20 % worse than it is before it
  // is measured, within its uncertainty of 15 %... of 25 %.
  Device d;
  d.Truth = { 100, 90, 120, 70, 150, 160, 200, 210, 95, 300 };
  d.Bias = { 0, 0, 0, 0.3, 0, 0, 0, 0, 0.2, 0 };
  d.Switch = std::vector<double>(10, 10.0);
  d.Sd = 0.25;
  {
    vtkNew<vtkBrickCostExplorer> explorer;
    const Run run = Simulate(explorer, d, 40, 0, random);
    Check(run.Final == 3, "did not find the best configuration: ended in " + std::to_string(run.Final));
    Check(run.CalibratedAt >= 0 && run.CalibratedAt < 20,
      "not calibrated within 20 frames: " + std::to_string(run.CalibratedAt));
    Check(run.WorstSlowdown <= 1.5 + 1e-9,
      "an exploring frame " + std::to_string(run.WorstSlowdown) + " x the frame before");
    std::cout << "explorer: best found, calibrated at frame " << run.CalibratedAt << ", "
              << run.Explorations << " explorations, " << run.ExplorationFrames
              << " exploring frames, worst slowdown " << run.WorstSlowdown << "\n";
  }
  // What cannot win is never explored (its optimistic bound is worse), and
  // neither is what would slow a frame down more than 1.5x (pessimistic).
  {
    Device sure = d;
    sure.Bias = std::vector<double>(10, 0.0);
    sure.Sd = 0.01;
    vtkNew<vtkBrickCostExplorer> explorer;
    const Run run = Simulate(explorer, sure, 30, 3, random);
    Check(run.Explorations == 0 && run.Final == 3 && run.Switches == 0,
      "explored although nothing might win: " + std::to_string(run.Explorations));
    Device risky = d;
    risky.Truth = { 100, 100, 100, 100, 100, 100, 100, 100, 100, 100 };
    risky.Bias = std::vector<double>(10, 0.0);
    risky.Bias[5] = 0.0;
    risky.Sd = 0.3;
    risky.Switch = std::vector<double>(10, 60.0); // a compile: 100 + 60 + 30 > 150
    vtkNew<vtkBrickCostExplorer> guarded;
    const Run g = Simulate(guarded, risky, 30, 0, random);
    Check(g.Explorations == 0, "explored a candidate whose frame may be > 1.5x the last");
  }
  // Hysteresis: two configurations within 1 % of each other, noisy
  // predictions: no flapping.
  {
    vtkNew<vtkBrickCostExplorer> explorer;
    int switches = 0, current = 0;
    std::normal_distribution<double> noise(0.0, 0.005);
    for (int f = 0; f < 300; ++f)
    {
      std::vector<vtkBrickCostExplorer::Candidate> c(2);
      c[0].Admissible = c[1].Admissible = true;
      c[0].Mean = 100.0 * (1.0 + noise(random));
      c[1].Mean = 99.0 * (1.0 + noise(random));
      c[0].Sd = c[1].Sd = 0.5;
      c[0].SwitchCost = c[1].SwitchCost = 1.0;
      const int next = explorer->Choose(c, current, 100.0);
      switches += next != current ? 1 : 0;
      current = next;
    }
    // At most one exploration (there and back), then no switch at all.
    Check(switches <= 2 && current == 0,
      "flapping between two equal configurations: " + std::to_string(switches));
    // A margin: a leap that must save 5 % is not taken for 4 %.
    std::vector<vtkBrickCostExplorer::Candidate> c(2);
    c[0].Admissible = c[1].Admissible = true;
    c[0].Mean = 100.0;
    c[1].Mean = 96.0;
    c[0].Sd = c[1].Sd = 0.1;
    c[1].Margin = 0.05;
    Check(explorer->Choose(c, 0, 100.0) == 0, "switched for less than the margin");
    c[1].Mean = 94.0;
    Check(explorer->Choose(c, 0, 100.0) == 1, "did not switch for more than the margin");
  }
  // The budget: however uncertain everything stays (a refresh every frame),
  // exploring frames stay within (initial + rate * frames) * 3 / 2.
  {
    Device always = d;
    always.Truth = { 100, 101, 102, 103, 104, 105, 106, 107, 108, 109 };
    always.Bias = std::vector<double>(10, 0.0);
    always.Sd = 0.3;
    always.Switch = std::vector<double>(10, 1.0);
    vtkNew<vtkBrickCostExplorer> explorer;
    const int frames = 1000;
    const Run run = Simulate(explorer, always, frames, 0, random, true);
    const double bound = (explorer->GetInitialExplorationFrames() + explorer->GetExplorationRate() * frames) *
      (explorer->GetFramesPerExploration() + 1.0) / explorer->GetFramesPerExploration();
    Check(run.ExplorationFrames <= bound && run.ExplorationFrames > 0,
      "exploring frames " + std::to_string(run.ExplorationFrames) + " > bound " + std::to_string(bound));
    std::cout << "budget: " << run.ExplorationFrames << " exploring frames of " << frames
              << " (bound " << bound << ")\n";
  }
  // Without exploring, the prior's cheapest is exploited.
  {
    vtkNew<vtkBrickCostExplorer> explorer;
    std::vector<vtkBrickCostExplorer::Candidate> c(3);
    for (int i = 0; i < 3; ++i)
    {
      c[i].Admissible = true;
      c[i].Mean = 100.0 - 10.0 * i;
      c[i].Sd = 0.0;
    }
    c[2].Admissible = false;
    Check(explorer->Choose(c, -1, -1.0, false) == 1, "no exploration: not the cheapest admissible");
    c[0].Admissible = c[1].Admissible = false;
    Check(explorer->Choose(c, 1, -1.0, false) == -1, "nothing admissible: a candidate");
  }
}

//------------------------------------------------------------------------------
// The regression and the policy on a synthetic device whose costs the prior
// shape gets wrong: sizes trade samples against faces and bricks, the leap
// trades samples against tests per sample; the view changes every frame.
void TestLearningLoop()
{
  std::mt19937 random(5);
  std::normal_distribution<double> noise(0.0, 0.03);
  std::uniform_real_distribution<double> view(0.7, 1.4);
  // Terms: samples, leap tests, faces, bricks, offset.
  const std::vector<double> device = { 1.0, 0.9, 0.5, 40.0, 5.0 };  // a "GPU": cheap faces, costly leap test
  const std::vector<double> shape = { 1.0, 0.3, 8.0, 100.0, 0.0 };  // llvmpipe's prior
  // Configurations: (samples, leaped samples, faces, bricks) at view 1.
  struct Config
  {
    double Samples, Leaped, Faces, Bricks;
  };
  const std::vector<Config> configs = { { 60, 40, 30, 0.40 }, { 70, 55, 12, 0.06 }, { 90, 80, 5, 0.01 },
    { 120, 115, 2, 0.002 } };
  auto features = [&](int c, double v) {
    const Config& k = configs[c / 2];
    const bool leap = c % 2 == 1;
    const double samples = (leap ? k.Leaped : k.Samples) * v;
    return std::vector<double>{ samples, leap ? samples : 0.0, k.Faces * v, k.Bricks, 1.0 };
  };
  vtkNew<vtkBrickCostRegression> model;
  for (size_t t = 0; t < shape.size(); ++t)
  {
    model->AddTerm(shape[t], 1.0, t == 4 ? 0.5 : 0.0);
  }
  vtkNew<vtkBrickCostExplorer> explorer;
  const int n = static_cast<int>(2 * configs.size());
  // The truth at view 1, and the best.
  int best = 0;
  for (int c = 0; c < n; ++c)
  {
    if (Dot(device, features(c, 1.0)) < Dot(device, features(best, 1.0)))
    {
      best = c;
    }
  }
  int current = -1, calibratedAt = -1, settledAt = 0;
  std::vector<int> chosen;
  double last = -1.0;
  for (int f = 0; f < 30; ++f)
  {
    const double v = view(random);
    std::vector<vtkBrickCostExplorer::Candidate> candidates(n);
    for (int c = 0; c < n; ++c)
    {
      std::vector<double> x = features(c, v);
      candidates[c].Admissible = true;
      if (model->GetPriorScale() > 0.0)
      {
        double sd = 0.0;
        candidates[c].Mean = model->Predict(x.data(), &sd);
        candidates[c].Sd = std::sqrt(sd * sd + std::pow(0.05 * candidates[c].Mean, 2));
      }
      else
      {
        candidates[c].Mean = Dot(shape, x);
      }
      candidates[c].SwitchCost = 2.0;
    }
    const int next = explorer->Choose(candidates, current, last);
    std::vector<double> x = features(next, v);
    const double y = Dot(device, x) * (1.0 + noise(random));
    if (next == current || current < 0)
    {
      model->Observe(x.data(), y);
      explorer->RecordMeasurement(next);
    }
    if (explorer->GetCalibrated() && calibratedAt < 0)
    {
      calibratedAt = f; // the first frame the policy wants no more exploration
    }
    chosen.push_back(explorer->GetExploring() || explorer->GetReturning() ? -1 : next);
    if (std::getenv("BV_VERBOSE"))
    {
      std::cout << f << ": " << next << (explorer->GetExploring() ? " exploring" : "")
                << (explorer->GetCalibrated() ? " calibrated" : "") << " |";
      for (const auto& c : candidates)
      {
        std::cout << " " << static_cast<int>(c.Mean) << "+-" << static_cast<int>(c.Sd);
      }
      std::cout << "\n";
    }
    current = next;
    last = y;
  }
  for (size_t f = 0; f < chosen.size(); ++f)
  {
    if (chosen[f] >= 0 && chosen[f] != current)
    {
      settledAt = static_cast<int>(f) + 1; // the last frame outside the final choice
    }
  }
  const double ratio = Dot(device, features(best, 1.0)) / Dot(device, features(current, 1.0));
  std::cout << "learning loop: best " << best << ", chosen " << current << " (" << ratio
            << " of the best's speed), settled from frame " << settledAt << "\n";
  Check(ratio >= 0.93, "the learned choice is " + std::to_string(ratio) + " of the best's speed");
  Check(settledAt < 20, "not settled within 20 frames: " + std::to_string(settledAt));
  Check(current == best, "did not end in the best configuration");
}

//------------------------------------------------------------------------------
// A configuration the fitted model predicts several times too cheap (seen on
// llvmpipe: a switch to 2^3 bricks predicted at 10 ms, every frame 26-37
// ms) must be measured away: a one-off hitch is not learned from, the second
// outlier in a row of one configuration corrects that configuration. And the
// explorer does not switch for good to a configuration never measured whose
// promise holds only at its mean.
// Two admissible candidates, predicted at (mean, sd) each.
std::vector<vtkBrickCostExplorer::Candidate> TwoCandidates(
  double mean0, double sd0, double mean1, double sd1)
{
  std::vector<vtkBrickCostExplorer::Candidate> c(2);
  c[0].Admissible = c[1].Admissible = true;
  c[0].Mean = mean0;
  c[0].Sd = sd0;
  c[1].Mean = mean1;
  c[1].Sd = sd1;
  return c;
}

void TestOutliersAndUnmeasured()
{
  vtkNew<vtkBrickCostModel> model;
  // Features by hand, padded by the model: ray cast terms (leap tests,
  // rays, per frame, samples of the kind), entry/exit terms (faces, bricks,
  // pixels, per frame).
  vtkBrickCostModel::Features a, b;
  a.RayCast = { 0.0, 2000.0, 1.0, 40000.0 };
  a.EntryExit = { 3000.0, 200.0, 65536.0, 1.0 };
  b.RayCast = { 0.0, 2000.0, 1.0, 30000.0 };
  b.EntryExit = { 9000.0, 1600.0, 65536.0, 1.0 };
  a.Samples = 40000.0;
  b.Samples = 30000.0;
  // Configuration 0 measured as the prior shape says, at some scale.
  for (int i = 0; i < 6; ++i)
  {
    model->Observe(a, 0, 20.0, 5.0);
  }
  const double predictedA = model->Predict(a, 0).Mean;
  const double predictedB = model->Predict(b, 1).Mean;
  Check(predictedA > 0.0 && predictedB > 0.0, "no scaled prediction after six frames");
  // One hitch in configuration 0: not learned.
  model->Observe(a, 0, 20.0 * 6.0, 5.0 * 6.0);
  const double afterHitch = model->Predict(a, 0).Mean;
  Check(std::abs(afterHitch - predictedA) < 0.01 * predictedA,
    "a one-off hitch moved the prediction from " + std::to_string(predictedA) + " to " +
      std::to_string(afterHitch));
  // Configuration 1 costs 3.5 times its prediction, every frame.
  const vtkBrickCostModel::Prediction p = model->Predict(b, 1);
  for (int i = 0; i < 6; ++i)
  {
    model->Observe(b, 1, 3.5 * p.RayCast, 3.5 * p.EntryExit);
  }
  const double corrected = model->Predict(b, 1).Mean;
  std::cout << "outliers: configuration 1 predicted " << predictedB << " ms, measured "
            << 3.5 * predictedB << " ms six times, now predicted " << corrected << " ms\n";
  Check(corrected > 2.0 * predictedB,
    "a configuration 3.5x slower than predicted in six frames still predicted at " +
      std::to_string(corrected) + " (was " + std::to_string(predictedB) + ")");
  Check(std::abs(model->Predict(a, 0).Mean - predictedA) < 0.35 * predictedA,
    "correcting configuration 1 moved configuration 0's prediction far");

  // The explorer: candidate 1 never measured, 15 % cheaper at its mean but
  // not at its pessimistic bound; without exploring it is not switched to,
  // once measured it is.
  vtkNew<vtkBrickCostExplorer> explorer;
  std::vector<vtkBrickCostExplorer::Candidate> c = TwoCandidates(100.0, 5.0, 85.0, 20.0);
  explorer->RecordMeasurement(0);
  Check(explorer->Choose(c, 0, 100.0, false) == 0,
    "switched for good to a configuration never measured, on its mean alone");
  explorer->RecordMeasurement(1);
  Check(explorer->Choose(c, 0, 100.0, false) == 1, "did not switch to a measured, cheaper configuration");
}

//------------------------------------------------------------------------------
// Two terms measured only in one proportion (the faces and the bricks of one
// brick size) whose fit puts one at 0: the clamp moves the mean, and a
// prediction in another proportion (another brick size) stays uncertain.
void TestClampedUncertainty()
{
  vtkNew<vtkBrickCostRegression> model;
  model->AddTerm(1.0, 1.0);
  model->AddTerm(1.0, 1.0);
  model->SetPriorScale(1.0); // priors 1 +- 1 each
  for (int i = 0; i < 40; ++i)
  {
    const double a = 1.0 + 0.025 * i;
    const double x[2] = { a, 2.0 * a };
    model->Observe(x, 0.3 * a * (i % 2 ? 1.01 : 0.99));
  }
  const double b0 = model->GetCoefficient(0), b1 = model->GetCoefficient(1);
  const double measured[2] = { 1.5, 3.0 }, other[2] = { 1.0, 10.0 };
  double sdMeasured = 0.0, sdOther = 0.0;
  const double atMeasured = model->Predict(measured, &sdMeasured);
  const double atOther = model->Predict(other, &sdOther);
  std::cout << "clamped: coefficients " << b0 << ", " << b1 << " (sd " << model->GetCoefficientSd(0)
            << ", " << model->GetCoefficientSd(1) << "); where measured " << atMeasured << " +- "
            << sdMeasured << ", elsewhere " << atOther << " +- " << sdOther << "\n";
  Check(b1 == 0.0 && std::abs(b0 - 0.3) < 0.02, "the fit did not clamp the second term: " +
      std::to_string(b0) + ", " + std::to_string(b1));
  Check(model->GetCoefficientSd(1) > 0.1, "a clamped term reads as known exactly");
  Check(std::abs(atMeasured - 0.45) < 0.02 && sdMeasured < 0.1 * atMeasured,
    "where measured the prediction is off or uncertain");
  Check(sdOther > 1.0, "a prediction in a proportion never measured is certain: sd " + std::to_string(sdOther));
}

//------------------------------------------------------------------------------
// What a change of configuration costs beyond the frame after it: a share of
// the frame until measured, then the measurements' running average (noise
// below 0 averaged in, the prediction never below 0), remembered per kind.
void TestChangeCosts()
{
  vtkNew<vtkBrickCostModel> model;
  const int bricks = vtkBrickCostModel::CHANGE_BRICKS, leap = vtkBrickCostModel::CHANGE_LEAP;
  Check(std::abs(model->PredictChange(bricks, 40.0) - 40.0 * vtkBrickCostModel::ChangePriorFraction) < 1e-9,
    "the unmeasured change cost is not its share of the frame");
  Check(model->PredictChange(leap, -1.0) == 0.0, "an unmeasured change after no frame is not 0");
  model->ObserveChange(bricks, 6.0);
  Check(model->GetNumberOfChangeMeasurements(bricks) == 1 && model->GetNumberOfChangeMeasurements(leap) == 0,
    "a change of one kind counted for the other");
  Check(std::abs(model->PredictChange(bricks, 1000.0) - 6.0) < 1e-9,
    "the first measured change does not replace the prior: " + std::to_string(model->PredictChange(bricks, 1000.0)));
  model->ObserveChange(bricks, -2.0);
  const double averaged = 0.7 * 6.0 + 0.3 * -2.0;
  Check(std::abs(model->PredictChange(bricks, 0.0) - averaged) < 1e-9,
    "a negative excess was not averaged in: " + std::to_string(model->PredictChange(bricks, 0.0)));
  model->ObserveChange(leap, -3.0);
  Check(model->PredictChange(leap, 50.0) == 0.0, "a change predicted to save time");
  model->ObserveChange(leap, std::nan(""));
  model->ObserveChange(7, 5.0);
  Check(model->GetNumberOfChangeMeasurements(leap) == 1 && model->PredictChange(7, 5.0) == 0.0,
    "a NaN or a kind out of range was taken");
  std::map<std::string, std::vector<double>> state;
  model->GetState(state);
  Check(state.count("change_ms/bricks") && std::abs(state["change_ms/bricks"][0] - averaged) < 1e-9 &&
      state.count("change_ms/leap") && state["change_ms/leap"][0] == 0.0,
    "the change costs are not in the remembered state");
  vtkNew<vtkBrickCostModel> next;
  next->SetState(state);
  Check(std::abs(next->PredictChange(bricks, 1000.0) - averaged) < 1e-9 &&
      next->GetNumberOfChangeMeasurements(bricks) == 1 && next->PredictChange(leap, 1000.0) == 0.0,
    "a remembered change cost is not the next model's");

  // The explorer with the change priced: a candidate 10 % cheaper whose
  // frame stays within 1.5 times the last without it, but not with it, is
  // not explored.
  vtkNew<vtkBrickCostExplorer> explorer;
  std::vector<vtkBrickCostExplorer::Candidate> c = TwoCandidates(10.0, 0.2, 9.0, 2.0);
  c[1].SwitchCost = 1.0;
  explorer->RecordMeasurement(0);
  Check(explorer->Choose(c, 0, 10.0) == 1 && explorer->GetExploring(), "did not explore a candidate that might win");
  explorer->Reset();
  explorer->RecordMeasurement(0);
  c[1].SwitchCost = 1.0 + 4.0; // its change's first frame: 4 ms more
  Check(explorer->Choose(c, 0, 10.0) == 0 && !explorer->GetExploring(),
    "explored a candidate whose first frame would take more than 1.5 times the last");
}

//------------------------------------------------------------------------------
bool WriteText(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  return static_cast<bool>(out);
}

void TestCache(const std::string& temp)
{
  const std::string folder = temp + "/cost-cache-test-" + std::to_string(getpid());
  mkdir(folder.c_str(), 0755);
  const std::string file = folder + "/sub/cost-model.json";
  vtkNew<vtkBrickCostCache> cache;
  cache->SetFileName(file);
  std::map<std::string, std::vector<double>> state = { { "raycast/leap", { 0.4, 0.2 } },
    { "entryexit/faces", { 3.0, 0.5 } }, { "compile_ms", { 120.0 } } }, read;
  Check(!cache->Load("dev A", read) && read.empty(), "a missing file loaded");
  Check(cache->Store("dev A", state), "store: " + cache->GetLastProblem());
  Check(cache->Load("dev A", read) && read == state, "round trip");
  Check(!cache->Load("dev B", read), "another device's entry loaded");
  Check(cache->Store("dev B", { { "raycast/leap", { 0.9, 0.1 } } }), "store B");
  Check(cache->Load("dev A", read) && read == state, "storing B lost A");
  Check(cache->Load("dev B", read) && read.at("raycast/leap")[0] == 0.9, "B not stored");

  // Corrupt files: ignored on load, rewritten on store.
  const std::vector<std::string> corrupt = { "", "{", "not json at all",
    "{\"format\": \"brickvertex-cost-model\", \"version\": 99, \"devices\": {}}",
    // Version 1 (features measured from the volume's centre), 2 (no margin,
    // no termination, hops counted as samples) and 3: not carried over.
    "{\"format\": \"brickvertex-cost-model\", \"version\": 1, \"devices\": {\"dev A\": "
    "{\"updated\": 1, \"state\": {\"raycast/leap\": [0.5, 0.2]}}}}",
    "{\"format\": \"brickvertex-cost-model\", \"version\": 2, \"devices\": {\"dev A\": "
    "{\"updated\": 1, \"state\": {\"raycast/leap\": [0.5, 0.2]}}}}",
    // Version 3: rays ended at the bricks' lower bound of extinction.
    "{\"format\": \"brickvertex-cost-model\", \"version\": 3, \"devices\": {\"dev A\": "
    "{\"updated\": 1, \"state\": {\"raycast/leap\": [0.5, 0.2]}}}}",
    "{\"format\": \"other\", \"version\": 1, \"devices\": {}}", "[1, 2, 3]",
    std::string(2 << 20, '{') };
  for (const std::string& text : corrupt)
  {
    Check(WriteText(file, text), "write a corrupt file");
    Check(!cache->Load("dev A", read) && read.empty(), "a corrupt file loaded: " + text.substr(0, 40));
    Check(cache->Store("dev A", state), "store over a corrupt file: " + cache->GetLastProblem());
    Check(cache->Load("dev A", read) && read == state, "the corrupt file was not rewritten");
  }
  // A corrupt entry (a value out of bounds, a wrong type) is ignored; the
  // other device's entry survives a store.
  const std::string badEntries =
    "{\"format\": \"brickvertex-cost-model\", \"version\": 4, \"devices\": {"
    "\"dev A\": {\"updated\": 1, \"state\": {\"raycast/leap\": [-1, 0.2]}},"
    "\"dev B\": {\"updated\": 1, \"state\": {\"raycast/leap\": [0.5, 0.2]}},"
    "\"dev C\": {\"updated\": 1, \"state\": {\"raycast/leap\": \"x\"}},"
    "\"dev D\": {\"updated\": 1, \"state\": {\"raycast/leap\": [1e300, 0.2]}}}}";
  Check(WriteText(file, badEntries), "write entries");
  Check(!cache->Load("dev A", read), "a negative constant loaded");
  Check(!cache->Load("dev C", read), "a string constant loaded");
  Check(!cache->Load("dev D", read), "an out-of-range constant loaded");
  Check(cache->Load("dev B", read) && read.at("raycast/leap")[0] == 0.5, "a valid entry beside bad ones");
  Check(cache->Store("dev A", state), "store beside bad entries");
  Check(cache->Load("dev B", read) && !cache->Load("dev C", read) && cache->Load("dev A", read),
    "store kept a bad entry or lost a good one");
  // NaN and negative values are not written.
  Check(cache->Store("dev E", { { "a", { std::nan("") } }, { "b", { 1.0 } } }), "store E");
  Check(cache->Load("dev E", read) && read.count("a") == 0 && read.count("b") == 1, "NaN written");

  // Concurrent writers, each its own device, and a reader: every device ends
  // up in the file, and the reader never sees a half-written file.
  std::remove(file.c_str());
  const int writers = 6, rounds = 25;
  std::vector<pid_t> children;
  for (int w = 0; w <= writers; ++w)
  {
    const pid_t pid = fork();
    if (pid == 0)
    {
      vtkNew<vtkBrickCostCache> mine;
      mine->SetFileName(file);
      int bad = 0;
      for (int r = 0; r < rounds; ++r)
      {
        std::map<std::string, std::vector<double>> s;
        if (w == writers)
        {
          // The reader.
          if (!mine->Load("writer 0", s) && mine->GetLastProblem().find("corrupt") != std::string::npos)
          {
            ++bad;
          }
          usleep(2000);
          continue;
        }
        s["round"] = { static_cast<double>(r) };
        // Stores may be refused while another holds the lock: try again.
        for (int attempt = 0; attempt < 20 && !mine->Store("writer " + std::to_string(w), s); ++attempt)
        {
          usleep(1000);
        }
      }
      _exit(bad == 0 ? 0 : 1);
    }
    children.push_back(pid);
  }
  bool readerOk = true;
  for (size_t i = 0; i < children.size(); ++i)
  {
    int status = 0;
    waitpid(children[i], &status, 0);
    if (static_cast<int>(i) == writers)
    {
      readerOk = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    }
  }
  Check(readerOk, "a reader saw a corrupt file while writers wrote");
  for (int w = 0; w < writers; ++w)
  {
    Check(cache->Load("writer " + std::to_string(w), read) && read.at("round")[0] == rounds - 1,
      "writer " + std::to_string(w) + " lost: " + cache->GetLastProblem());
  }
  // No temporary files left behind.
  const std::string folderOfFile = folder + "/sub";
  int leftovers = 0;
  if (FILE* p = popen(("ls " + folderOfFile + " | grep -c tmp").c_str(), "r"))
  {
    if (fscanf(p, "%d", &leftovers) != 1)
    {
      leftovers = 0;
    }
    pclose(p);
  }
  Check(leftovers == 0, std::to_string(leftovers) + " temporary files left");

  // At most MaximumDevices entries, the oldest dropped.
  for (int i = 0; i < vtkBrickCostCache::MaximumDevices + 5; ++i)
  {
    cache->Store("many " + std::to_string(i), { { "x", { 1.0 } } });
  }
  Check(!cache->Load("writer 0", read) &&
      cache->Load("many " + std::to_string(vtkBrickCostCache::MaximumDevices + 4), read),
    "the number of entries is not bounded");

  // The environment's file name.
  setenv("XDG_CACHE_HOME", folder.c_str(), 1);
  unsetenv("BRICKVERTEX_COST_CACHE");
  Check(vtkBrickCostCache::GetDefaultFileName() == folder + "/brickvertex/cost-model.json",
    "XDG_CACHE_HOME: " + vtkBrickCostCache::GetDefaultFileName());
  setenv("XDG_CACHE_HOME", "relative/path", 1); // not absolute: ignored (XDG)
  setenv("HOME", folder.c_str(), 1);
  Check(vtkBrickCostCache::GetDefaultFileName() == folder + "/.cache/brickvertex/cost-model.json",
    "HOME: " + vtkBrickCostCache::GetDefaultFileName());
  setenv("BRICKVERTEX_COST_CACHE", "off", 1);
  Check(vtkBrickCostCache::GetDefaultFileName().empty(), "BRICKVERTEX_COST_CACHE=off");
  vtkNew<vtkBrickCostCache> off;
  Check(!off->Store("dev", state) && !off->Load("dev", read), "stored while off");
  setenv("BRICKVERTEX_COST_CACHE", (folder + "/named.json").c_str(), 1);
  Check(vtkBrickCostCache::GetDefaultFileName() == folder + "/named.json", "BRICKVERTEX_COST_CACHE=FILE");
  std::system(("rm -rf " + folder).c_str());
}
}

//------------------------------------------------------------------------------
int TestBrickCostLearning(int argc, char* argv[])
{
  std::string temp = "/tmp";
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-T")
    {
      temp = argv[i + 1];
    }
  }
  TestRegression();
  TestExplorer();
  TestLearningLoop();
  TestOutliersAndUnmeasured();
  TestClampedUncertainty();
  TestChangeCosts();
  TestCache(temp);
  if (failures)
  {
    std::cerr << failures << " checks failed\n";
    return EXIT_FAILURE;
  }
  std::cout << "cost learning: every check passed\n";
  return EXIT_SUCCESS;
}

#include "vtkBrickCostExplorer.h"

#include "vtkObjectFactory.h"

#include <algorithm>

vtkStandardNewMacro(vtkBrickCostExplorer);

//------------------------------------------------------------------------------
vtkBrickCostExplorer::vtkBrickCostExplorer() = default;

//------------------------------------------------------------------------------
vtkBrickCostExplorer::~vtkBrickCostExplorer() = default;

//------------------------------------------------------------------------------
double vtkBrickCostExplorer::Required(const Candidate& c) const
{
  return std::max(this->Hysteresis, c.Margin);
}

//------------------------------------------------------------------------------
int vtkBrickCostExplorer::Choose(
  const std::vector<Candidate>& candidates, int current, double lastFrameMs, bool explore)
{
  ++this->NumberOfFrames;
  this->Returning = false;
  this->Tokens = std::min(this->InitialExplorationFrames, this->Tokens + this->ExplorationRate);
  const int n = static_cast<int>(candidates.size());
  if (static_cast<int>(this->Measurements.size()) < n)
  {
    this->Measurements.resize(n, 0);
    this->ExploredSince.resize(n, 0);
  }
  auto known = [&](int i) { return i >= 0 && i < n && candidates[i].Admissible && candidates[i].Mean >= 0.0; };
  int best = -1;
  for (int i = 0; i < n; ++i)
  {
    if (known(i) && (best < 0 || candidates[i].Mean < candidates[best].Mean))
    {
      best = i;
    }
  }
  if (best < 0)
  {
    // Nothing predicted yet (no measurement has set the scale): keep the
    // current candidate if it is admissible, else the first that is.
    this->Exploring = false;
    this->Calibrated = false;
    if (current >= 0 && current < n && candidates[current].Admissible)
    {
      return current;
    }
    for (int i = 0; i < n; ++i)
    {
      if (candidates[i].Admissible)
      {
        return i;
      }
    }
    return -1;
  }

  if (this->Exploring)
  {
    if (known(this->Explored) && current == this->Explored && this->ExplorationLeft > 0)
    {
      --this->ExplorationLeft;
      ++this->NumberOfExplorationFrames;
      this->Calibrated = false;
      return this->Explored;
    }
    // The exploration is over: keep the explored candidate only if it beats
    // the one before by the margin, else go back.
    this->Exploring = false;
    const int home = known(this->Home) ? this->Home : best;
    if (known(current) && current != home &&
      candidates[current].Mean < candidates[home].Mean * (1.0 - this->Required(candidates[current])))
    {
      this->Home = current; // stays: it is the one in use now
    }
    else if (current != home)
    {
      current = home;
      this->Returning = true; // part of the exploration's cost
      ++this->NumberOfExplorationFrames;
      this->Calibrated = false;
      return current; // the frame goes back; the next one decides again
    }
  }
  if (!known(current))
  {
    if (current >= 0)
    {
      ++this->NumberOfSwitches;
    }
    this->Calibrated = false;
    return best;
  }
  const Candidate& now = candidates[current];

  // Which candidates might still win (their optimistic bound beats the one
  // in use by the margin, with a saving that could repay the switch) and may
  // be tried; calibrated when none is left.
  int pick = -1;
  double pickBound = 0.0;
  bool mightWin = false;
  for (int i = 0; i < n; ++i)
  {
    // Explored once since the last Refresh(), or measured: the model knows it.
    if (i == current || !known(i) || this->Measurements[i] >= 2 || this->ExploredSince[i])
    {
      continue;
    }
    const Candidate& c = candidates[i];
    const double bound = c.Mean - this->Confidence * c.Sd;
    if (bound >= now.Mean * (1.0 - this->Required(c)) ||
      (now.Mean - bound) * this->SwitchHorizon <= c.SwitchCost)
    {
      continue;
    }
    // Too risky to try (its frame might be more than MaximumSlowdown times
    // the last): left to the model, never explored.
    const double pessimistic = c.Mean + this->Confidence * c.Sd + c.SwitchCost;
    if (lastFrameMs > 0.0 && pessimistic > this->MaximumSlowdown * lastFrameMs)
    {
      continue;
    }
    mightWin = true; // worth exploring, when the budget allows
    if (this->Tokens < this->FramesPerExploration)
    {
      continue;
    }
    if (pick < 0 || bound < pickBound)
    {
      pick = i;
      pickBound = bound;
    }
  }
  this->Calibrated = !mightWin;

  // Exploit: the cheapest predicted, when it beats the one in use by the
  // margin and repays its switch. One not measured since the last Refresh()
  // must do so even at its pessimistic bound: else only an exploration (which
  // comes back if it does not win) tries it, and a prediction several times
  // too low is not switched to for good.
  if (best != current)
  {
    const Candidate& b = candidates[best];
    const double promise =
      this->Measurements[best] > 0 ? b.Mean : b.Mean + this->Confidence * b.Sd;
    if (promise < now.Mean * (1.0 - this->Required(b)) &&
      (now.Mean - promise) * this->SwitchHorizon > b.SwitchCost)
    {
      ++this->NumberOfSwitches;
      return best;
    }
  }
  if (pick >= 0 && explore)
  {
    this->Exploring = true;
    this->Explored = pick;
    this->ExploredSince[pick] = 1;
    this->Home = current;
    this->ExplorationLeft = this->FramesPerExploration - 1;
    this->Tokens -= this->FramesPerExploration;
    ++this->NumberOfExplorations;
    ++this->NumberOfExplorationFrames;
    return pick;
  }
  return current;
}

//------------------------------------------------------------------------------
void vtkBrickCostExplorer::RecordMeasurement(int candidate)
{
  if (candidate < 0)
  {
    return;
  }
  if (static_cast<int>(this->Measurements.size()) <= candidate)
  {
    this->Measurements.resize(candidate + 1, 0);
    this->ExploredSince.resize(candidate + 1, 0);
  }
  ++this->Measurements[candidate];
}

//------------------------------------------------------------------------------
void vtkBrickCostExplorer::Refresh()
{
  std::fill(this->Measurements.begin(), this->Measurements.end(), 0);
  std::fill(this->ExploredSince.begin(), this->ExploredSince.end(), 0);
  ++this->NumberOfRefreshes;
  this->Calibrated = false;
}

//------------------------------------------------------------------------------
void vtkBrickCostExplorer::Reset()
{
  this->Measurements.clear();
  this->ExploredSince.clear();
  this->Returning = false;
  this->Tokens = this->InitialExplorationFrames;
  this->Exploring = false;
  this->Calibrated = false;
  this->Explored = this->Home = -1;
  this->ExplorationLeft = 0;
  this->NumberOfFrames = this->NumberOfExplorationFrames = this->NumberOfExplorations = 0;
  this->NumberOfSwitches = this->NumberOfRefreshes = 0;
}

//------------------------------------------------------------------------------
void vtkBrickCostExplorer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Hysteresis: " << this->Hysteresis << "\n";
  os << indent << "Confidence: " << this->Confidence << "\n";
  os << indent << "MaximumSlowdown: " << this->MaximumSlowdown << "\n";
  os << indent << "FramesPerExploration: " << this->FramesPerExploration << "\n";
  os << indent << "InitialExplorationFrames: " << this->InitialExplorationFrames << "\n";
  os << indent << "ExplorationRate: " << this->ExplorationRate << "\n";
  os << indent << "SwitchHorizon: " << this->SwitchHorizon << "\n";
  os << indent << "Tokens: " << this->Tokens << "\n";
  os << indent << "Exploring: " << this->Exploring << ", Calibrated: " << this->Calibrated << "\n";
  os << indent << "Frames: " << this->NumberOfFrames << ", exploring " << this->NumberOfExplorationFrames
     << " (" << this->NumberOfExplorations << " explorations), switches " << this->NumberOfSwitches
     << ", refreshes " << this->NumberOfRefreshes << "\n";
}

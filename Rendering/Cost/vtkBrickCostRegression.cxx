#include "vtkBrickCostRegression.h"

#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkBrickCostRegression);

namespace
{
// Cholesky factorisation of the n x n matrix a (in place, lower); false if
// not positive definite.
bool Cholesky(std::vector<double>& a, int n)
{
  for (int j = 0; j < n; ++j)
  {
    double d = a[j * n + j];
    for (int k = 0; k < j; ++k)
    {
      d -= a[j * n + k] * a[j * n + k];
    }
    if (!(d > 0.0))
    {
      return false;
    }
    d = std::sqrt(d);
    a[j * n + j] = d;
    for (int i = j + 1; i < n; ++i)
    {
      double s = a[i * n + j];
      for (int k = 0; k < j; ++k)
      {
        s -= a[i * n + k] * a[j * n + k];
      }
      a[i * n + j] = s / d;
    }
  }
  return true;
}

// Solve L L^T x = b with the factor of Cholesky().
void CholeskySolve(const std::vector<double>& l, int n, std::vector<double>& b)
{
  for (int i = 0; i < n; ++i)
  {
    double s = b[i];
    for (int k = 0; k < i; ++k)
    {
      s -= l[i * n + k] * b[k];
    }
    b[i] = s / l[i * n + i];
  }
  for (int i = n - 1; i >= 0; --i)
  {
    double s = b[i];
    for (int k = i + 1; k < n; ++k)
    {
      s -= l[k * n + i] * b[k];
    }
    b[i] = s / l[i * n + i];
  }
}

// Observations kept for the noise estimate.
constexpr size_t RecentObservations = 48;
// Weight of NoiseFraction in the noise estimate, in observations.
constexpr double NoisePriorWeight = 4.0;
}

//------------------------------------------------------------------------------
vtkBrickCostRegression::vtkBrickCostRegression() = default;

//------------------------------------------------------------------------------
vtkBrickCostRegression::~vtkBrickCostRegression() = default;

//------------------------------------------------------------------------------
int vtkBrickCostRegression::AddTerm(double ratio, double relativeSd, double absoluteSd)
{
  Term term;
  term.Ratio = std::max(ratio, 0.0);
  term.RelativeSd = std::max(relativeSd, 1e-6);
  term.AbsoluteSd = std::max(absoluteSd, 0.0);
  const int n = this->GetNumberOfTerms();
  // Grow the normal equations by one row and column of zeros.
  std::vector<double> grown(static_cast<size_t>(n + 1) * (n + 1), 0.0);
  for (int i = 0; i < n; ++i)
  {
    std::copy(this->XtX.begin() + i * n, this->XtX.begin() + (i + 1) * n, grown.begin() + i * (n + 1));
  }
  this->XtX.swap(grown);
  this->XtY.push_back(0.0);
  for (auto& recent : this->Recent)
  {
    recent.first.push_back(0.0);
  }
  this->Terms.push_back(term);
  this->Solved = false;
  return n;
}

//------------------------------------------------------------------------------
void vtkBrickCostRegression::SetPriorScale(double scale)
{
  this->Scale = scale > 0.0 ? scale : -1.0;
  this->Solved = false;
}

//------------------------------------------------------------------------------
void vtkBrickCostRegression::SetTermPrior(int term, double mean, double sd)
{
  if (term < 0 || term >= this->GetNumberOfTerms())
  {
    return;
  }
  this->Terms[term].Absolute = true;
  this->Terms[term].Mean = std::max(mean, 0.0);
  this->Terms[term].Sd = std::max(sd, 1e-12);
  this->Solved = false;
}

//------------------------------------------------------------------------------
void vtkBrickCostRegression::SetTermShape(int term, double ratio, double relativeSd)
{
  if (term < 0 || term >= this->GetNumberOfTerms() || !std::isfinite(ratio) || !std::isfinite(relativeSd))
  {
    return;
  }
  Term& t = this->Terms[term];
  t.Absolute = false;
  t.Ratio = std::max(ratio, 0.0);
  t.RelativeSd = std::max(relativeSd, 1e-6);
  if (t.Ratio == 0.0 && t.AbsoluteSd == 0.0)
  {
    t.AbsoluteSd = 0.5;
  }
  this->Solved = false;
}

//------------------------------------------------------------------------------
double vtkBrickCostRegression::GetTermRatio(int term) const
{
  return term >= 0 && term < this->GetNumberOfTerms() ? this->Terms[term].Ratio : 0.0;
}

//------------------------------------------------------------------------------
void vtkBrickCostRegression::PinTerm(int term, double value)
{
  if (term >= 0 && term < this->GetNumberOfTerms())
  {
    this->Terms[term].Pinned = true;
    this->Terms[term].PinnedValue = std::max(value, 0.0);
    this->Solved = false;
  }
}

//------------------------------------------------------------------------------
void vtkBrickCostRegression::UnpinTerm(int term)
{
  if (term >= 0 && term < this->GetNumberOfTerms())
  {
    this->Terms[term].Pinned = false;
    this->Solved = false;
  }
}

//------------------------------------------------------------------------------
bool vtkBrickCostRegression::GetTermPinned(int term) const
{
  return term >= 0 && term < this->GetNumberOfTerms() && this->Terms[term].Pinned;
}

//------------------------------------------------------------------------------
void vtkBrickCostRegression::PriorOf(int i, double& mean, double& sd) const
{
  const Term& t = this->Terms[i];
  if (t.Absolute)
  {
    mean = t.Mean;
    sd = t.Sd;
  }
  else if (t.Ratio > 0.0)
  {
    mean = t.Ratio * this->Scale;
    sd = std::max(t.RelativeSd * mean, 1e-12);
  }
  else
  {
    mean = 0.0;
    sd = std::max(t.AbsoluteSd * std::max(this->FirstY, 1e-3), 1e-12);
  }
}

//------------------------------------------------------------------------------
bool vtkBrickCostRegression::Observe(const double* x, double y)
{
  const int n = this->GetNumberOfTerms();
  if (!x || n == 0 || !(y > 0.0) || !std::isfinite(y))
  {
    return false;
  }
  for (int i = 0; i < n; ++i)
  {
    if (!std::isfinite(x[i]) || x[i] < 0.0)
    {
      return false;
    }
  }
  if (this->FirstY < 0.0)
  {
    this->FirstY = y;
  }
  if (this->Scale <= 0.0)
  {
    // Empirical Bayes: the scale at which the prior's shape predicts y.
    double unit = 0.0;
    for (int i = 0; i < n; ++i)
    {
      if (!this->Terms[i].Absolute)
      {
        unit += this->Terms[i].Ratio * x[i];
      }
    }
    double fixed = 0.0;
    for (int i = 0; i < n; ++i)
    {
      if (this->Terms[i].Absolute)
      {
        fixed += this->Terms[i].Mean * x[i];
      }
    }
    if (unit <= 0.0)
    {
      return false; // nothing to scale by yet
    }
    this->Scale = std::max(y - fixed, 0.05 * y) / unit;
  }
  // Relative noise: weight 1 / y^2 (the noise fraction is applied in Solve).
  const double w = 1.0 / (y * y);
  const double f = this->Forgetting;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      this->XtX[i * n + j] = f * this->XtX[i * n + j] + w * x[i] * x[j];
    }
    this->XtY[i] = f * this->XtY[i] + w * x[i] * y;
  }
  this->Weight = f * this->Weight + 1.0;
  this->Recent.emplace_back(std::vector<double>(x, x + n), y);
  if (this->Recent.size() > RecentObservations)
  {
    this->Recent.pop_front();
  }
  this->Solved = false;
  return true;
}

//------------------------------------------------------------------------------
bool vtkBrickCostRegression::GetTermObserved(int term) const
{
  const int n = this->GetNumberOfTerms();
  return term >= 0 && term < n && this->XtX[term * n + term] > 0.0;
}

//------------------------------------------------------------------------------
double vtkBrickCostRegression::GetEstimatedNoise() const
{
  return this->Noise > 0.0 ? this->Noise : this->NoiseFraction;
}

//------------------------------------------------------------------------------
void vtkBrickCostRegression::Solve()
{
  if (this->Solved)
  {
    return;
  }
  const int n = this->GetNumberOfTerms();
  this->Mean.assign(n, 0.0);
  this->Covariance.assign(static_cast<size_t>(n) * n, 0.0);
  this->Solved = true;
  if (this->Scale <= 0.0 || n == 0)
  {
    return;
  }
  std::vector<double> priorMean(n), priorSd(n);
  for (int i = 0; i < n; ++i)
  {
    this->PriorOf(i, priorMean[i], priorSd[i]);
  }
  // Two passes: fit with the current noise, estimate the noise from the
  // fit's residuals, fit again.
  double noise = this->GetEstimatedNoise();
  for (int pass = 0; pass < 2; ++pass)
  {
    const double invNoise2 = 1.0 / (noise * noise);
    // Fixed terms: pinned ones at their value, clamped ones at 0.
    std::vector<char> fixed(n, 0);
    std::vector<double> value(n, 0.0);
    for (int i = 0; i < n; ++i)
    {
      if (this->Terms[i].Pinned)
      {
        fixed[i] = 1;
        value[i] = this->Terms[i].PinnedValue;
      }
    }
    std::vector<int> free;
    std::vector<double> a, b;
    for (int iteration = 0; iteration <= n; ++iteration)
    {
      free.clear();
      for (int i = 0; i < n; ++i)
      {
        if (!fixed[i])
        {
          free.push_back(i);
        }
      }
      const int m = static_cast<int>(free.size());
      a.assign(static_cast<size_t>(m) * m, 0.0);
      b.assign(m, 0.0);
      for (int r = 0; r < m; ++r)
      {
        const int i = free[r];
        const double precision = 1.0 / (priorSd[i] * priorSd[i]);
        b[r] = precision * priorMean[i] + invNoise2 * this->XtY[i];
        for (int j = 0; j < n; ++j)
        {
          if (fixed[j])
          {
            b[r] -= invNoise2 * this->XtX[i * n + j] * value[j];
          }
        }
        for (int c = 0; c < m; ++c)
        {
          a[r * m + c] = invNoise2 * this->XtX[i * n + free[c]];
        }
        a[r * m + r] += precision;
      }
      std::vector<double> l = a;
      if (m > 0 && !Cholesky(l, m))
      {
        break; // cannot happen with positive prior precisions; keep the prior
      }
      std::vector<double> solution = b;
      if (m > 0)
      {
        CholeskySolve(l, m, solution);
      }
      int worst = -1;
      for (int r = 0; r < m; ++r)
      {
        if (solution[r] < 0.0 && (worst < 0 || solution[r] < solution[worst]))
        {
          worst = r;
        }
      }
      if (worst >= 0)
      {
        fixed[free[worst]] = 1; // a cost cannot be negative: fix it at 0
        value[free[worst]] = 0.0;
        continue;
      }
      for (int i = 0; i < n; ++i)
      {
        this->Mean[i] = fixed[i] ? value[i] : 0.0;
      }
      for (int r = 0; r < m; ++r)
      {
        this->Mean[free[r]] = solution[r];
      }
      break;
    }
    this->SolveCovariance(priorSd, invNoise2);
    // The noise from the recent observations' relative residuals.
    double squares = 0.0;
    for (const auto& recent : this->Recent)
    {
      double predicted = 0.0;
      for (int i = 0; i < n; ++i)
      {
        predicted += this->Mean[i] * recent.first[i];
      }
      const double r = (recent.second - predicted) / recent.second;
      squares += r * r;
    }
    const double dof =
      std::max(static_cast<double>(this->Recent.size()) - static_cast<double>(free.size()), 0.0);
    noise = std::sqrt((NoisePriorWeight * this->NoiseFraction * this->NoiseFraction + squares) /
      (NoisePriorWeight + dof));
    this->Noise = noise;
  }
}

//------------------------------------------------------------------------------
void vtkBrickCostRegression::SolveCovariance(const std::vector<double>& priorSd, double invNoise2)
{
  // The posterior covariance of every term that is not pinned, clamped ones
  // included: the clamp at 0 moves a term's mean, not what is known of it.
  // (A clamped term left out would read as known to be 0 exactly, and a
  // prediction far from what was measured, through it, as certain.)
  const int n = this->GetNumberOfTerms();
  std::vector<int> unpinned;
  for (int i = 0; i < n; ++i)
  {
    if (!this->Terms[i].Pinned)
    {
      unpinned.push_back(i);
    }
  }
  const int m = static_cast<int>(unpinned.size());
  std::fill(this->Covariance.begin(), this->Covariance.end(), 0.0);
  std::vector<double> l(static_cast<size_t>(m) * m, 0.0);
  for (int r = 0; r < m; ++r)
  {
    for (int c = 0; c < m; ++c)
    {
      l[r * m + c] = invNoise2 * this->XtX[unpinned[r] * n + unpinned[c]];
    }
    l[r * m + r] += 1.0 / (priorSd[unpinned[r]] * priorSd[unpinned[r]]);
  }
  if (m == 0 || !Cholesky(l, m))
  {
    return;
  }
  for (int r = 0; r < m; ++r)
  {
    // Column r of the inverse.
    std::vector<double> e(m, 0.0);
    e[r] = 1.0;
    CholeskySolve(l, m, e);
    for (int c = 0; c < m; ++c)
    {
      this->Covariance[unpinned[r] * n + unpinned[c]] = e[c];
    }
  }
}

//------------------------------------------------------------------------------
double vtkBrickCostRegression::GetCoefficient(int term)
{
  if (term < 0 || term >= this->GetNumberOfTerms() || this->Scale <= 0.0)
  {
    return -1.0;
  }
  this->Solve();
  return this->Mean[term];
}

//------------------------------------------------------------------------------
double vtkBrickCostRegression::GetCoefficientSd(int term)
{
  if (term < 0 || term >= this->GetNumberOfTerms() || this->Scale <= 0.0)
  {
    return -1.0;
  }
  this->Solve();
  const int n = this->GetNumberOfTerms();
  return std::sqrt(std::max(this->Covariance[term * n + term], 0.0));
}

//------------------------------------------------------------------------------
double vtkBrickCostRegression::Predict(const double* x, double* sd)
{
  const int n = this->GetNumberOfTerms();
  if (!x || this->Scale <= 0.0)
  {
    if (sd)
    {
      *sd = -1.0;
    }
    return -1.0;
  }
  this->Solve();
  double mean = 0.0;
  for (int i = 0; i < n; ++i)
  {
    mean += this->Mean[i] * x[i];
  }
  if (sd)
  {
    double variance = 0.0;
    for (int i = 0; i < n; ++i)
    {
      for (int j = 0; j < n; ++j)
      {
        variance += x[i] * this->Covariance[i * n + j] * x[j];
      }
    }
    *sd = std::sqrt(std::max(variance, 0.0));
  }
  return mean;
}

//------------------------------------------------------------------------------
double vtkBrickCostRegression::PredictDifferenceSd(const double* a, const double* b)
{
  const int n = this->GetNumberOfTerms();
  if (!a || !b || this->Scale <= 0.0)
  {
    return -1.0;
  }
  std::vector<double> d(n);
  for (int i = 0; i < n; ++i)
  {
    d[i] = a[i] - b[i];
  }
  double sd = 0.0;
  // The mean of a difference is the difference of means; only the sd is new.
  this->Predict(d.data(), &sd);
  return sd;
}

//------------------------------------------------------------------------------
void vtkBrickCostRegression::Reset()
{
  std::fill(this->XtX.begin(), this->XtX.end(), 0.0);
  std::fill(this->XtY.begin(), this->XtY.end(), 0.0);
  this->Recent.clear();
  this->Weight = 0.0;
  this->Noise = -1.0;
  this->Solved = false;
}

//------------------------------------------------------------------------------
void vtkBrickCostRegression::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Terms: " << this->GetNumberOfTerms() << "\n";
  os << indent << "PriorScale: " << this->Scale << "\n";
  os << indent << "Observations: " << this->Weight << "\n";
  os << indent << "NoiseFraction: " << this->NoiseFraction << " (estimated "
     << this->GetEstimatedNoise() << ")\n";
  os << indent << "Forgetting: " << this->Forgetting << "\n";
  for (int i = 0; i < this->GetNumberOfTerms(); ++i)
  {
    os << indent << "  term " << i << ": " << this->GetCoefficient(i) << " +- "
       << this->GetCoefficientSd(i) << (this->Terms[i].Pinned ? " (pinned)" : "") << "\n";
  }
}

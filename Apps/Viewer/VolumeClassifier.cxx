#include "VolumeClassifier.h"

#include <vtkArrayDispatch.h>
#include <vtkDataArray.h>
#include <vtkDataArrayRange.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace bvviewer
{

namespace
{
constexpr int MaximumBins = 256;

// Finite range, then the histogram, of component 0 (two passes; any type).
struct HistogramWorker
{
  double Range[2] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest() };
  double Width = 1.0; // of a bin; bin 0 starts at Range[0]
  std::vector<double> Bins;

  template <typename ArrayT>
  void FindRange(ArrayT* array)
  {
    const auto tuples = vtk::DataArrayTupleRange(array);
    for (const auto tuple : tuples)
    {
      const double v = static_cast<double>(tuple[0]);
      if (std::isfinite(v))
      {
        this->Range[0] = std::min(this->Range[0], v);
        this->Range[1] = std::max(this->Range[1], v);
      }
    }
  }

  template <typename ArrayT>
  void Count(ArrayT* array)
  {
    const int n = static_cast<int>(this->Bins.size());
    const double scale = 1.0 / this->Width;
    const auto tuples = vtk::DataArrayTupleRange(array);
    for (const auto tuple : tuples)
    {
      const double v = static_cast<double>(tuple[0]);
      if (std::isfinite(v))
      {
        const int bin = static_cast<int>((v - this->Range[0]) * scale);
        this->Bins[std::min(std::max(bin, 0), n - 1)] += 1.0;
      }
    }
  }
};

struct RangeFunctor
{
  HistogramWorker& W;
  template <typename ArrayT>
  void operator()(ArrayT* array)
  {
    this->W.FindRange(array);
  }
};

struct CountFunctor
{
  HistogramWorker& W;
  template <typename ArrayT>
  void operator()(ArrayT* array)
  {
    this->W.Count(array);
  }
};

template <typename Functor>
void Dispatch(vtkDataArray* array, Functor functor)
{
  if (!vtkArrayDispatch::Dispatch::Execute(array, functor))
  {
    functor(array); // vtkDataArray's generic (slower) path
  }
}

// The histogram smoothed with a Gaussian of two bins (for peaks and valleys).
std::vector<double> Smooth(const std::vector<double>& h)
{
  const int n = static_cast<int>(h.size());
  const int radius = 6;
  std::vector<double> kernel(2 * radius + 1);
  double sum = 0.0;
  for (int k = -radius; k <= radius; ++k)
  {
    kernel[k + radius] = std::exp(-0.5 * (k / 2.0) * (k / 2.0));
    sum += kernel[k + radius];
  }
  std::vector<double> s(n, 0.0);
  for (int i = 0; i < n; ++i)
  {
    for (int k = -radius; k <= radius; ++k)
    {
      const int j = i + k;
      if (j >= 0 && j < n)
      {
        s[i] += h[j] * kernel[k + radius] / sum;
      }
    }
  }
  return s;
}
} // namespace

//------------------------------------------------------------------------------
int VolumeClassifier::Otsu(const std::vector<double>& h, int first, int last)
{
  first = std::max(first, 0);
  last = std::min(last, static_cast<int>(h.size()));
  double total = 0.0, moment = 0.0;
  for (int i = first; i < last; ++i)
  {
    total += h[i];
    moment += h[i] * i;
  }
  int best = first + 1;
  double bestVariance = -1.0;
  double w0 = 0.0, m0 = 0.0;
  for (int t = first + 1; t < last; ++t)
  {
    w0 += h[t - 1];
    m0 += h[t - 1] * (t - 1);
    const double w1 = total - w0;
    if (w0 <= 0.0 || w1 <= 0.0)
    {
      continue;
    }
    const double d = m0 / w0 - (moment - m0) / w1;
    const double variance = w0 * w1 * d * d;
    if (variance > bestVariance)
    {
      bestVariance = variance;
      best = t;
    }
  }
  return best;
}

//------------------------------------------------------------------------------
int VolumeClassifier::BackgroundThreshold(const std::vector<double>& h, std::string* how)
{
  const int n = static_cast<int>(h.size());
  int threshold = Otsu(h, 0, n);
  if (how)
  {
    *how = "otsu";
  }
  double total = 0.0;
  for (double c : h)
  {
    total += c;
  }
  const std::vector<double> s = Smooth(h);
  const int background = static_cast<int>(std::max_element(s.begin(), s.end()) - s.begin());
  if (background >= n / 2)
  {
    return threshold; // no low background mode
  }
  // The most prominent peak above the background's: its height over the
  // lowest point between the two.
  int mode = background, valley = background;
  double prominence = 0.0, low = s[background];
  int lowAt = background;
  for (int i = background; i < n; ++i)
  {
    if (s[i] < low)
    {
      low = s[i];
      lowAt = i;
    }
    if (s[i] - low > prominence)
    {
      prominence = s[i] - low;
      mode = i;
      valley = lowAt;
    }
  }
  if (mode < threshold && prominence >= 0.5 * s[mode] && prominence >= 0.0005 * total)
  {
    const double rise = s[valley] + 0.5 * (s[mode] - s[valley]);
    int i = valley;
    while (i < mode && s[i] < rise)
    {
      ++i;
    }
    threshold = std::max(i, 1);
    if (how)
    {
      *how = "mode rise";
    }
  }
  return threshold;
}

//------------------------------------------------------------------------------
VolumeClasses VolumeClassifier::Classify(vtkDataArray* scalars)
{
  VolumeClasses classes;
  if (!scalars || scalars->GetNumberOfTuples() == 0)
  {
    return classes;
  }
  HistogramWorker worker;
  Dispatch(scalars, RangeFunctor{ worker });
  const double lower = worker.Range[0], upper = worker.Range[1];
  if (!(upper > lower))
  {
    return classes; // no finite value, or a constant volume
  }
  int bins = MaximumBins;
  worker.Width = (upper - lower) / bins;
  if (scalars->GetDataType() != VTK_FLOAT && scalars->GetDataType() != VTK_DOUBLE &&
    upper - lower + 1.0 <= bins)
  {
    bins = static_cast<int>(upper - lower + 1.0); // one bin per integer value
    worker.Width = 1.0;
  }
  worker.Bins.assign(bins, 0.0);
  Dispatch(scalars, CountFunctor{ worker });
  const std::vector<double>& h = worker.Bins;
  const int n = static_cast<int>(h.size());

  int background = BackgroundThreshold(h, &classes.How);
  int dense = Otsu(h, background, n);
  if (dense <= background)
  {
    dense = std::min(background + std::max((n - background) / 2, 1), n);
  }
  const auto value = [&](int bin) { return lower + worker.Width * bin; };
  classes.Valid = true;
  classes.Range[0] = lower;
  classes.Range[1] = upper;
  classes.Background = value(background);
  classes.Dense = value(dense);
  return classes;
}

} // namespace bvviewer

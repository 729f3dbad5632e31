#include "vtkBrickVisibilityTable.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageResize.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkBrickVisibilityTable);

//------------------------------------------------------------------------------
vtkBrickVisibilityTable::vtkBrickVisibilityTable() = default;
vtkBrickVisibilityTable::~vtkBrickVisibilityTable() = default;

//------------------------------------------------------------------------------
int vtkBrickVisibilityTable::SupportedWidth(int idealWidth, int maxTextureSize)
{
  // vtkOpenGLVolumeLookupTable::GetMaximumSupportedTextureWidth in VTK 9.2.
  const int ideal = vtkMath::NearestPowerOfTwo(idealWidth);
  if (maxTextureSize < 0)
  {
    return 1024;
  }
  if (maxTextureSize >= ideal)
  {
    return std::max(1024, ideal);
  }
  return maxTextureSize;
}

//------------------------------------------------------------------------------
int vtkBrickVisibilityTable::ComputeTableWidth(
  vtkPiecewiseFunction* opacity, const double range[2], int maxTextureSize)
{
  // vtkOpenGLVolumeLookupTable::ComputeIdealTextureSize in VTK 9.2.
  return vtkBrickVisibilityTable::SupportedWidth(
    opacity->EstimateMinNumberOfSamples(range[0], range[1]), maxTextureSize);
}

//------------------------------------------------------------------------------
void vtkBrickVisibilityTable::SetPrefixFromNonZero(const std::vector<bool>& nonZero)
{
  this->Width = static_cast<int>(nonZero.size());
  this->Prefix.resize(nonZero.size());
  float count = 0.0f;
  for (size_t i = 0; i < nonZero.size(); ++i)
  {
    count += nonZero[i] ? 1.0f : 0.0f;
    this->Prefix[i] = count;
  }
  this->Modified();
}

namespace
{
// Sparse table for range extremes: levels[k][i] = pick of values[i .. i + 2^k)
// (pick: the larger or the smaller of two).
template <class Pick>
void BuildRangeExtreme(const std::vector<float>& values, std::vector<std::vector<float>>& levels, Pick pick)
{
  levels.assign(1, values);
  for (size_t span = 1; 2 * span <= values.size(); span *= 2)
  {
    const std::vector<float>& previous = levels.back();
    std::vector<float> next(values.size() - 2 * span + 1);
    for (size_t i = 0; i < next.size(); ++i)
    {
      next[i] = pick(previous[i], previous[i + span]);
    }
    levels.push_back(std::move(next));
  }
}

template <class Pick>
double RangeExtreme(const std::vector<std::vector<float>>& levels, int first, int last, Pick pick)
{
  if (levels.empty() || first > last)
  {
    return 0.0;
  }
  int k = 0;
  while ((2 << k) <= last - first + 1)
  {
    ++k;
  }
  return pick(levels[k][first], levels[k][last - (1 << k) + 1]);
}

float Larger(float a, float b)
{
  return std::max(a, b);
}

float Smaller(float a, float b)
{
  return std::min(a, b);
}

// -log(1 - a) rounded up to a float; +inf for a >= 1 or NaN.
float Extinction(float a)
{
  if (!(a < 1.0f))
  {
    return std::numeric_limits<float>::infinity();
  }
  const double e = -std::log1p(-static_cast<double>(std::max(a, 0.0f)));
  const float rounded = static_cast<float>(e);
  return rounded < e ? std::nextafter(rounded, std::numeric_limits<float>::infinity()) : rounded;
}
} // namespace

//------------------------------------------------------------------------------
void vtkBrickVisibilityTable::GetMaximumExtinction(
  double tLow, double tHigh, double& corrected, double& uncorrected) const
{
  if (this->Width <= 0 || this->CorrectedMax.empty())
  {
    corrected = uncorrected = std::numeric_limits<double>::infinity();
    return;
  }
  int texels[2];
  this->GetTouchedTexels(tLow, tHigh, texels);
  corrected = RangeExtreme(this->CorrectedMax, texels[0], texels[1], Larger);
  uncorrected = RangeExtreme(this->UncorrectedMax, texels[0], texels[1], Larger);
}

//------------------------------------------------------------------------------
double vtkBrickVisibilityTable::GetMinimumExtinction(double tLow, double tHigh) const
{
  if (this->Width <= 0 || this->ExtinctionMin.empty())
  {
    return 0.0;
  }
  int texels[2];
  this->GetTouchedTexels(tLow, tHigh, texels);
  return RangeExtreme(this->ExtinctionMin, texels[0], texels[1], Smaller);
}

//------------------------------------------------------------------------------
void vtkBrickVisibilityTable::GetExtinctionBounds(
  double tLow, double tHigh, double& lowest, double& corrected) const
{
  if (this->Width <= 0 || this->ExtinctionMin.empty() || this->CorrectedMax.empty())
  {
    lowest = 0.0; // as GetMinimumExtinction() and GetMaximumExtinction() without a 1D table
    corrected = std::numeric_limits<double>::infinity();
    return;
  }
  int texels[2];
  this->GetTouchedTexels(tLow, tHigh, texels);
  lowest = RangeExtreme(this->ExtinctionMin, texels[0], texels[1], Smaller);
  corrected = RangeExtreme(this->CorrectedMax, texels[0], texels[1], Larger);
}

//------------------------------------------------------------------------------
double vtkBrickVisibilityTable::GetExtinction(double t) const
{
  if (this->Width <= 0 || this->ExtinctionMin.empty() || std::isnan(t))
  {
    return 0.0;
  }
  const std::vector<float>& texels = this->ExtinctionMin[0];
  const double last = this->Width - 1;
  if (!this->Linear)
  {
    return texels[static_cast<size_t>(std::min(std::max(std::floor(t * this->Width), 0.0), last))];
  }
  const double x = std::min(std::max(t * this->Width - 0.5, 0.0), last);
  const size_t i = static_cast<size_t>(x);
  const size_t j = std::min(i + 1, texels.size() - 1);
  const double f = x - static_cast<double>(i);
  return (1.0 - f) * texels[i] + f * texels[j];
}

//------------------------------------------------------------------------------
bool vtkBrickVisibilityTable::Build2D(vtkImageData* transfer2D, bool linear, int maxTextureSize)
{
  this->Prefix.clear();
  this->CorrectedMax.clear();
  this->UncorrectedMax.clear();
  this->ExtinctionMin.clear();
  this->Width = 0;
  vtkDataArray* rgba = transfer2D ? transfer2D->GetPointData()->GetScalars() : nullptr;
  if (!rgba || rgba->GetNumberOfComponents() != 4)
  {
    return false;
  }
  // vtkOpenGLVolumeTransferFunction2D: the image, resized to the supported
  // texture size by vtkImageResize if that differs from its dimensions.
  const int* dims = transfer2D->GetDimensions();
  const int width = vtkBrickVisibilityTable::SupportedWidth(dims[0], maxTextureSize);
  const int height = dims[1] > 1 ? vtkBrickVisibilityTable::SupportedWidth(dims[1], maxTextureSize) : 1;
  vtkNew<vtkImageResize> resize;
  if (dims[0] != width || dims[1] != height)
  {
    resize->SetInputData(transfer2D);
    resize->SetResizeMethodToOutputDimensions();
    resize->SetOutputDimensions(width, height, 1);
    resize->Update();
    rgba = resize->GetOutput()->GetPointData()->GetScalars();
  }
  std::vector<bool> nonZero(width, false);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      nonZero[x] = nonZero[x] || rgba->GetComponent(static_cast<vtkIdType>(y) * width + x, 3) != 0.0;
    }
  }
  this->TableRange[0] = 0.0;
  this->TableRange[1] = 1.0;
  this->Linear = linear;
  this->SetPrefixFromNonZero(nonZero);
  return true;
}

//------------------------------------------------------------------------------
bool vtkBrickVisibilityTable::Build(
  vtkPiecewiseFunction* opacity, const double tableRange[2], bool linear, int maxTextureSize)
{
  this->Prefix.clear();
  this->CorrectedMax.clear();
  this->UncorrectedMax.clear();
  this->ExtinctionMin.clear();
  this->Width = 0;
  if (!opacity || opacity->GetSize() < 1)
  {
    return false;
  }
  this->TableRange[0] = tableRange[0];
  this->TableRange[1] = tableRange[1];
  this->Linear = linear;
  this->Width = vtkBrickVisibilityTable::ComputeTableWidth(opacity, this->TableRange, maxTextureSize);

  std::vector<float> table(this->Width);
  opacity->GetTable(this->TableRange[0], this->TableRange[1], this->Width, table.data());
  std::vector<bool> nonZero(table.size());
  for (size_t i = 0; i < table.size(); ++i)
  {
    // NaN compares unequal to zero too: an undefined opacity counts as visible.
    nonZero[i] = table[i] != 0.0f;
  }
  // VTK's composite correction (vtkOpenGLVolumeOpacityTable) changes only
  // the texels above 0.0001 (compared in float).
  std::vector<float> corrected(table.size(), 0.0f), uncorrected(table.size(), 0.0f);
  for (size_t i = 0; i < table.size(); ++i)
  {
    const bool corrects = table[i] > 0.0001f;
    (corrects ? corrected : uncorrected)[i] = Extinction(table[i]);
    if (std::isnan(table[i]))
    {
      corrected[i] = uncorrected[i] = std::numeric_limits<float>::infinity();
    }
  }
  BuildRangeExtreme(corrected, this->CorrectedMax, Larger);
  BuildRangeExtreme(uncorrected, this->UncorrectedMax, Larger);
  // The smallest extinction, rounded down; 0 for the texels VTK does not
  // correct (at most 0.0001: their extinction per length depends on the
  // sample distance) and NaN.
  std::vector<float> lowest(table.size(), 0.0f);
  for (size_t i = 0; i < table.size(); ++i)
  {
    const float a = table[i];
    lowest[i] = a > 0.0001f
      ? static_cast<float>(-std::log1p(-static_cast<double>(std::min(a, 0.9999f))) * (1.0 - 1e-6))
      : 0.0f;
  }
  BuildRangeExtreme(lowest, this->ExtinctionMin, Smaller);
  this->SetPrefixFromNonZero(nonZero);
  return true;
}

//------------------------------------------------------------------------------
void vtkBrickVisibilityTable::GetTouchedTexels(double tLow, double tHigh, int texels[2]) const
{
  const double w = this->Width;
  const double e = vtkBrickVisibilityTable::TexelTolerance(this->Width);
  double first, last;
  if (this->Linear)
  {
    first = std::floor(tLow * w - 0.5 - e);
    last = std::ceil(tHigh * w - 0.5 + e);
  }
  else
  {
    first = std::floor(tLow * w - e);
    last = std::floor(tHigh * w + e);
  }
  // Clamp to the table (ClampToEdge); +-inf and huge values clamp too.
  const double maxTexel = this->Width - 1;
  first = std::isnan(first) ? 0.0 : std::min(std::max(first, 0.0), maxTexel);
  last = std::isnan(last) ? maxTexel : std::min(std::max(last, 0.0), maxTexel);
  texels[0] = static_cast<int>(first);
  texels[1] = static_cast<int>(last);
}

//------------------------------------------------------------------------------
bool vtkBrickVisibilityTable::IsRangeVisible(double tLow, double tHigh) const
{
  if (this->Width <= 0)
  {
    return true;
  }
  int texels[2];
  this->GetTouchedTexels(tLow, tHigh, texels);
  const float before = texels[0] > 0 ? this->Prefix[texels[0] - 1] : 0.0f;
  return this->Prefix[texels[1]] - before > 0.0f;
}

//------------------------------------------------------------------------------
int vtkBrickVisibilityTable::GetNumberOfNonZeroTexels() const
{
  return this->Prefix.empty() ? 0 : static_cast<int>(this->Prefix.back());
}

//------------------------------------------------------------------------------
void vtkBrickVisibilityTable::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Width: " << this->Width << "\n";
  os << indent << "TableRange: " << this->TableRange[0] << " " << this->TableRange[1] << "\n";
  os << indent << "Linear: " << this->Linear << "\n";
  os << indent << "NonZeroTexels: " << this->GetNumberOfNonZeroTexels() << "\n";
}

#include "vtkBrickVisibilityTable.h"

#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkBrickVisibilityTable);

//------------------------------------------------------------------------------
vtkBrickVisibilityTable::vtkBrickVisibilityTable() = default;
vtkBrickVisibilityTable::~vtkBrickVisibilityTable() = default;

//------------------------------------------------------------------------------
int vtkBrickVisibilityTable::ComputeTableWidth(
  vtkPiecewiseFunction* opacity, const double range[2], int maxTextureSize)
{
  // vtkOpenGLVolumeLookupTable::ComputeIdealTextureSize and
  // GetMaximumSupportedTextureWidth in VTK 9.2.
  const int ideal = vtkMath::NearestPowerOfTwo(
    opacity->EstimateMinNumberOfSamples(range[0], range[1]));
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
bool vtkBrickVisibilityTable::Build(vtkPiecewiseFunction* opacity, const double dataRange[2],
  bool useFunctionRange, bool linear, int maxTextureSize)
{
  this->Prefix.clear();
  this->Width = 0;
  if (!opacity || opacity->GetSize() < 1)
  {
    return false;
  }
  // vtkVolumeInputHelper::UpdateOpacityTransferFunction
  if (useFunctionRange)
  {
    opacity->GetRange(this->TableRange);
  }
  else
  {
    this->TableRange[0] = dataRange[0];
    this->TableRange[1] = dataRange[1];
  }
  this->Linear = linear;
  this->Width = vtkBrickVisibilityTable::ComputeTableWidth(opacity, this->TableRange, maxTextureSize);

  std::vector<float> table(this->Width);
  opacity->GetTable(this->TableRange[0], this->TableRange[1], this->Width, table.data());
  this->Prefix.resize(this->Width);
  float count = 0.0f;
  for (int i = 0; i < this->Width; ++i)
  {
    // NaN compares unequal to zero too: an undefined opacity counts as visible.
    count += (table[i] != 0.0f) ? 1.0f : 0.0f;
    this->Prefix[i] = count;
  }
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

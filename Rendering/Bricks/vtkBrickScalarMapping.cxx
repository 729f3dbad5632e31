#include "vtkBrickScalarMapping.h"

#include "vtkObjectFactory.h"
#include "vtkVolumeTexture.h"

#include <algorithm>
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkBrickScalarMapping);

//------------------------------------------------------------------------------
vtkBrickScalarMapping::vtkBrickScalarMapping() = default;
vtkBrickScalarMapping::~vtkBrickScalarMapping() = default;

//------------------------------------------------------------------------------
double vtkBrickScalarMapping::RoundToFloat(double x)
{
  volatile float rounded = static_cast<float>(x);
  return rounded;
}

//------------------------------------------------------------------------------
bool vtkBrickScalarMapping::ScaleIsFinite(
  int scalarType, const double finiteRange[2], bool shaderScaled)
{
  float range[2] = { static_cast<float>(RoundToFloat(finiteRange[0])),
    static_cast<float>(RoundToFloat(finiteRange[1])) };
  if (!std::isfinite(range[0]) || !std::isfinite(range[1]))
  {
    return false;
  }
  float scale = 1.0f, bias = 0.0f;
  vtkVolumeTexture::GetScaleAndBias(scalarType, range, scale, bias);
  if (!std::isfinite(scale) || !std::isfinite(bias) || scale == 0.0f)
  {
    return false;
  }
  // Applied by the GPU (not for the large types, scaled on the CPU in
  // double): a subnormal scale may be flushed to zero there.
  const bool large = scalarType == VTK_INT || scalarType == VTK_UNSIGNED_INT ||
    scalarType == VTK_LONG || scalarType == VTK_UNSIGNED_LONG || scalarType == VTK_LONG_LONG ||
    scalarType == VTK_UNSIGNED_LONG_LONG || scalarType == VTK_DOUBLE;
  return large || !shaderScaled || std::fpclassify(scale) == FP_NORMAL;
}

//------------------------------------------------------------------------------
bool vtkBrickScalarMapping::Configure(
  int scalarType, const double finiteRange[2], bool shaderScaled, int numberOfComponents)
{
  switch (scalarType)
  {
    case VTK_UNSIGNED_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_UNSIGNED_SHORT:
    case VTK_SHORT:
    case VTK_FLOAT:
      this->LargeType = false;
      break;
    case VTK_INT:
    case VTK_UNSIGNED_INT:
    case VTK_LONG:
    case VTK_UNSIGNED_LONG:
    case VTK_LONG_LONG:
    case VTK_UNSIGNED_LONG_LONG:
    case VTK_DOUBLE:
      this->LargeType = true;
      break;
    default:
      return false;
  }
  if (!vtkBrickScalarMapping::ScaleIsFinite(scalarType, finiteRange, shaderScaled))
  {
    return false;
  }
  this->ScalarType = scalarType;
  // VTK 9.2 uploads multi-component large types with an unsized internal
  // format (vtkVolumeTexture::SelectTextureFormat), possibly 8 bits deep.
  this->QuantisedUpload = this->LargeType && numberOfComponents > 1;
  // vtkVolumeTexture keeps the range as float.
  float range[2] = { static_cast<float>(RoundToFloat(finiteRange[0])),
    static_cast<float>(RoundToFloat(finiteRange[1])) };
  this->ScalarRange[0] = range[0];
  this->ScalarRange[1] = range[1];
  float scale = 1.0f, bias = 0.0f;
  vtkVolumeTexture::GetScaleAndBias(scalarType, range, scale, bias);
  if (this->LargeType)
  {
    this->UploadScale = scale;
    this->UploadBias = bias;
    this->ShaderScale = 1.0f;
    this->ShaderBias = 0.0f;
  }
  else
  {
    this->UploadScale = 1.0f;
    this->UploadBias = 0.0f;
    this->ShaderScale = shaderScaled ? scale : 1.0f;
    this->ShaderBias = shaderScaled ? bias : 0.0f;
  }
  return true;
}

//------------------------------------------------------------------------------
double vtkBrickScalarMapping::Map(double x) const
{
  return this->TextureValue(x) * this->ShaderScale + this->ShaderBias;
}

//------------------------------------------------------------------------------
double vtkBrickScalarMapping::TextureValue(double x) const
{
  double v; // what the volume texture returns
  switch (this->ScalarType)
  {
    case VTK_UNSIGNED_CHAR:
      v = x / 255.0;
      break;
    case VTK_SIGNED_CHAR:
      v = std::max(x / 127.0, -1.0);
      break;
    case VTK_UNSIGNED_SHORT:
      v = x / 65535.0;
      break;
    case VTK_SHORT:
      v = std::max(x / 32767.0, -1.0);
      break;
    case VTK_FLOAT:
      v = RoundToFloat(x);
      break;
    default: // large types, converted on upload as x * Scale + Bias in float
      v = RoundToFloat(x * this->UploadScale + this->UploadBias);
      break;
  }
  return v;
}

//------------------------------------------------------------------------------
double vtkBrickScalarMapping::GetRoundingBound(double x) const
{
  // Filtering (a convex combination of texels, in float at worst) and
  // t = v * scale + bias in float, fused or not: a few ulps of each term;
  // the large types' upload, if rounded differently here, one ulp of v.
  const double ulp = std::ldexp(1.0, -24);
  const double v = this->TextureValue(x);
  const double product = std::fabs(v * this->ShaderScale);
  const double t = std::fabs(product + this->ShaderBias);
  double bound = 4.0 * ulp * (product + std::fabs(this->ShaderBias) + t) +
    std::numeric_limits<float>::min();
  if (this->QuantisedUpload)
  {
    bound += 1.0 / 255.0; // v in [0, 1], stored in 8 bits at worst
  }
  return bound;
}

//------------------------------------------------------------------------------
double vtkBrickScalarMapping::MapLow(double x) const
{
  const double t = this->Map(x) - this->GetRoundingBound(x);
  return std::isnan(t) ? -FiniteLimit : std::min(std::max(t, -FiniteLimit), FiniteLimit);
}

//------------------------------------------------------------------------------
double vtkBrickScalarMapping::MapHigh(double x) const
{
  const double t = this->Map(x) + this->GetRoundingBound(x);
  return std::isnan(t) ? FiniteLimit : std::min(std::max(t, -FiniteLimit), FiniteLimit);
}

//------------------------------------------------------------------------------
void vtkBrickScalarMapping::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ScalarType: " << this->ScalarType << "\n";
  os << indent << "LargeType: " << this->LargeType << "\n";
  os << indent << "QuantisedUpload: " << this->QuantisedUpload << "\n";
  os << indent << "ScalarRange: " << this->ScalarRange[0] << " " << this->ScalarRange[1] << "\n";
  os << indent << "ShaderScale/Bias: " << this->ShaderScale << " " << this->ShaderBias << "\n";
  os << indent << "UploadScale/Bias: " << this->UploadScale << " " << this->UploadBias << "\n";
}

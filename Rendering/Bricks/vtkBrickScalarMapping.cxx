#include "vtkBrickScalarMapping.h"

#include "vtkObjectFactory.h"
#include "vtkVolumeTexture.h"

#include <algorithm>

vtkStandardNewMacro(vtkBrickScalarMapping);

//------------------------------------------------------------------------------
vtkBrickScalarMapping::vtkBrickScalarMapping() = default;
vtkBrickScalarMapping::~vtkBrickScalarMapping() = default;

//------------------------------------------------------------------------------
bool vtkBrickScalarMapping::Configure(
  int scalarType, const double finiteRange[2], bool shaderScaled)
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
  this->ScalarType = scalarType;
  // vtkVolumeTexture keeps the range as float.
  float range[2] = { static_cast<float>(finiteRange[0]), static_cast<float>(finiteRange[1]) };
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
      v = static_cast<float>(x);
      break;
    default: // large types, converted on upload as x * Scale + Bias in float
      v = static_cast<float>(x * this->UploadScale + this->UploadBias);
      break;
  }
  return v * this->ShaderScale + this->ShaderBias;
}

//------------------------------------------------------------------------------
void vtkBrickScalarMapping::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ScalarType: " << this->ScalarType << "\n";
  os << indent << "LargeType: " << this->LargeType << "\n";
  os << indent << "ScalarRange: " << this->ScalarRange[0] << " " << this->ScalarRange[1] << "\n";
  os << indent << "ShaderScale/Bias: " << this->ShaderScale << " " << this->ShaderBias << "\n";
  os << indent << "UploadScale/Bias: " << this->UploadScale << " " << this->UploadBias << "\n";
}

#include "TransferFunctionWindow.h"

#include <vtkColorTransferFunction.h>
#include <vtkPiecewiseFunction.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace bvviewer
{

//------------------------------------------------------------------------------
const std::vector<TransferFunctionWindow::Preset>& TransferFunctionWindow::Presets()
{
  static const std::vector<ColorPoint> metal = { { 0.0, { 0.55, 0.55, 0.60 } },
    { 0.5, { 1.0, 0.70, 0.30 } }, { 1.0, { 1.0, 1.0, 0.90 } } };
  static const std::vector<ColorPoint> bone = { { 0.0, { 0.45, 0.28, 0.20 } },
    { 1.0, { 1.0, 0.96, 0.88 } } };
  static const std::vector<ColorPoint> tissue = { { 0.0, { 0.55, 0.25, 0.15 } },
    { ClassesSplit, { 0.95, 0.65, 0.50 } }, { 1.0, { 1.0, 0.95, 0.85 } } };
  static const std::vector<ColorPoint> coolWarm = { { 0.0, { 0.23, 0.30, 0.75 } },
    { 0.5, { 0.87, 0.87, 0.87 } }, { 1.0, { 0.71, 0.02, 0.15 } } };
  static const std::vector<Preset> presets = {
    { "auto", Shape::Classes, 0.6, 0.5, 0.80, tissue,
      "from the histogram: background clear, soft material translucent, dense opaque" },
    { "metal", Shape::Ramp, 0.80, 0.20, 0.80, metal, "ramp over the dense end (engine interior)" },
    { "band", Shape::Tent, 0.40, 0.10, 0.50, coolWarm, "a narrow band (a single material)" },
    { "material", Shape::Ramp, 0.55, 0.50, 0.60, bone, "ramp over most materials" },
    { "soft", Shape::Ramp, 0.35, 0.60, 0.12, bone, "low-opacity ramp (x-ray like)" },
    { "box", Shape::Box, 0.90, 0.16, 1.00, metal, "opaque top of the range" },
  };
  return presets;
}

//------------------------------------------------------------------------------
void TransferFunctionWindow::SetDataRange(double lower, double upper)
{
  if (!(upper > lower))
  {
    upper = lower + 1.0;
  }
  this->DataRange[0] = lower;
  this->DataRange[1] = upper;
  this->SetPreset(this->GetPreset().Name);
}

//------------------------------------------------------------------------------
bool TransferFunctionWindow::SetPreset(const std::string& name)
{
  const auto& presets = Presets();
  if (name == "next" || name == "previous")
  {
    const size_t n = presets.size();
    this->PresetIndex = (this->PresetIndex + (name == "next" ? 1 : n - 1)) % n;
  }
  else
  {
    auto it = std::find_if(
      presets.begin(), presets.end(), [&](const Preset& p) { return p.Name == name; });
    if (it == presets.end())
    {
      return false;
    }
    this->PresetIndex = static_cast<size_t>(it - presets.begin());
  }
  const Preset& p = this->GetPreset();
  const double range = this->DataRange[1] - this->DataRange[0];
  this->Centre = this->DataRange[0] + p.Centre * range;
  this->Width = p.Width * range;
  if (p.WindowShape == Shape::Classes && this->HasAutomatic)
  {
    this->Centre = 0.5 * (this->AutomaticLower + this->AutomaticUpper);
    this->Width = this->AutomaticUpper - this->AutomaticLower;
  }
  this->Clamp();
  return true;
}

//------------------------------------------------------------------------------
void TransferFunctionWindow::SetAutomatic(double background, double dense, double softOpacity)
{
  if (!(dense > background))
  {
    dense = background + 1.0;
  }
  this->HasAutomatic = true;
  this->AutomaticLower = background;
  this->AutomaticUpper = background + (dense - background) / ClassesSplit;
  this->SoftOpacity = std::min(std::max(softOpacity, 0.0), 1.0);
  if (this->GetPreset().WindowShape == Shape::Classes)
  {
    this->SetPreset(this->GetPreset().Name);
  }
}

//------------------------------------------------------------------------------
void TransferFunctionWindow::Move(double fraction)
{
  this->Centre += fraction * (this->DataRange[1] - this->DataRange[0]);
  this->Clamp();
}

//------------------------------------------------------------------------------
void TransferFunctionWindow::Widen(double fraction)
{
  this->Width *= 1.0 + std::abs(fraction);
  this->Clamp();
}

//------------------------------------------------------------------------------
void TransferFunctionWindow::Narrow(double fraction)
{
  this->Width /= 1.0 + std::abs(fraction);
  this->Clamp();
}

//------------------------------------------------------------------------------
void TransferFunctionWindow::SetWindow(double centre, double width)
{
  this->Centre = centre;
  this->Width = width;
  this->Clamp();
}

//------------------------------------------------------------------------------
void TransferFunctionWindow::Clamp()
{
  const double range = this->DataRange[1] - this->DataRange[0];
  this->Width = std::min(std::max(this->Width, range / 500.0), 2.0 * range);
  this->Centre = std::min(std::max(this->Centre, this->DataRange[0]), this->DataRange[1]);
}

//------------------------------------------------------------------------------
void TransferFunctionWindow::Apply(
  vtkPiecewiseFunction* opacity, vtkColorTransferFunction* color) const
{
  const Preset& p = this->GetPreset();
  const double lower = this->GetLower();
  const double upper = this->GetUpper();
  if (opacity)
  {
    // Clamping (vtkPiecewiseFunction's default) extends the end values.
    opacity->RemoveAllPoints();
    opacity->ClampingOn();
    switch (p.WindowShape)
    {
      case Shape::Ramp:
        opacity->AddPoint(lower, 0.0);
        opacity->AddPoint(upper, p.PeakOpacity);
        break;
      case Shape::Tent:
        opacity->AddPoint(lower, 0.0);
        opacity->AddPoint(this->Centre, p.PeakOpacity);
        opacity->AddPoint(upper, 0.0);
        break;
      case Shape::Box:
      {
        const double edge = 0.05 * this->Width;
        opacity->AddPoint(lower, 0.0);
        opacity->AddPoint(lower + edge, p.PeakOpacity);
        opacity->AddPoint(upper - edge, p.PeakOpacity);
        opacity->AddPoint(upper, 0.0);
        break;
      }
      case Shape::Classes:
      {
        const double split = lower + ClassesSplit * this->Width;
        opacity->AddPoint(lower, 0.0);
        opacity->AddPoint(lower + 0.25 * (split - lower), this->SoftOpacity);
        opacity->AddPoint(split, this->SoftOpacity);
        opacity->AddPoint(upper, p.PeakOpacity);
        break;
      }
    }
  }
  if (color)
  {
    color->RemoveAllPoints();
    color->ClampingOn();
    for (const ColorPoint& c : p.Colors)
    {
      color->AddRGBPoint(lower + c.Position * this->Width, c.RGB[0], c.RGB[1], c.RGB[2]);
    }
  }
}

//------------------------------------------------------------------------------
double TransferFunctionWindow::GetSignificantOpacity() const
{
  const Preset& p = this->GetPreset();
  return p.WindowShape == Shape::Classes ? 0.5 * this->SoftOpacity : 0.25 * p.PeakOpacity;
}

//------------------------------------------------------------------------------
std::string TransferFunctionWindow::Describe() const
{
  std::ostringstream o;
  o.precision(4);
  o << this->GetPreset().Name << " [" << this->GetLower() << ", " << this->GetUpper() << "]";
  return o.str();
}

} // namespace bvviewer

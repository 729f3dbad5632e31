#include "vtkBrickCostModel.h"

#include "vtkBrickVisibilityCensus.h"
#include "vtkObjectFactory.h"

#include <algorithm>

vtkStandardNewMacro(vtkBrickCostModel);

//------------------------------------------------------------------------------
vtkBrickCostModel::vtkBrickCostModel() = default;

//------------------------------------------------------------------------------
vtkBrickCostModel::~vtkBrickCostModel() = default;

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
  const double samples = this->RayLength(census, brickSize, leap) / std::max(this->SampleDistance, 1e-6);
  const double rayCast = samples * (this->SampleWeight + (leap ? this->LeapCost : 0.0));
  const double entryExit =
    this->FaceCost * static_cast<double>(census->GetNumberOfBoundaryFaces()) * s * s;
  const double bricks = this->BrickCost * static_cast<double>(census->GetNumberOfVisibleBricks());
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
  const double with = this->RayLength(census, 1, true) * (this->SampleWeight + this->LeapCost);
  return 1.0 - with / without;
}

//------------------------------------------------------------------------------
void vtkBrickCostModel::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LeapCost: " << this->LeapCost << "\n";
  os << indent << "LeapEfficiency: " << this->LeapEfficiency << "\n";
  os << indent << "FaceCost: " << this->FaceCost << "\n";
  os << indent << "BrickCost: " << this->BrickCost << "\n";
  os << indent << "SampleWeight: " << this->SampleWeight << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
}

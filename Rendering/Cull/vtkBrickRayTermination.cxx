#include "vtkBrickRayTermination.h"

#include "vtkBrickRayWalk.h"
#include "vtkBrickVisibilityCensus.h"
#include "vtkDataArray.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"

#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkBrickRayTermination);

//------------------------------------------------------------------------------
vtkBrickRayTermination::vtkBrickRayTermination() = default;

//------------------------------------------------------------------------------
vtkBrickRayTermination::~vtkBrickRayTermination() = default;

//------------------------------------------------------------------------------
double vtkBrickRayTermination::GetTerminationDepth()
{
  return std::log(255.0);
}

//------------------------------------------------------------------------------
void vtkBrickRayTermination::Initialize()
{
  this->Traced = false;
  this->TerminatedFraction = 0.0;
  std::vector<double>().swap(this->Ends);
}

//------------------------------------------------------------------------------
bool vtkBrickRayTermination::Trace(vtkDataArray* extinction, const int grid[3], int brickSize,
  const int cells[3], const double worldPerCell[3])
{
  this->Initialize();
  const vtkIdType n = static_cast<vtkIdType>(grid[0]) * grid[1] * grid[2];
  if (!extinction || n <= 0 || brickSize < 1 || extinction->GetNumberOfTuples() != n ||
    extinction->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("Inconsistent brick extinctions for the ray termination.");
    return false;
  }
  double size[3];
  for (int a = 0; a < 3; ++a)
  {
    size[a] = std::max(cells[a], 1);
    if ((cells[a] + brickSize - 1) / brickSize > grid[a] + 1 || !(worldPerCell[a] > 0.0) ||
      !std::isfinite(worldPerCell[a]))
    {
      vtkErrorMacro("Brick grid, cells or spacing inconsistent for the ray termination.");
      return false;
    }
  }
  // Per brick, the lower bound as a float array (NaN or negative: 0).
  std::vector<float> sigma(n);
  for (vtkIdType b = 0; b < n; ++b)
  {
    const double e = extinction->GetComponent(b, 0);
    sigma[b] = e > 0.0 ? static_cast<float>(std::min(e, 1e30)) : 0.0f;
  }
  constexpr int directions = vtkBrickVisibilityCensus::NumberOfRayDirections;
  constexpr int perSide = vtkBrickVisibilityCensus::RaysPerDirection;
  constexpr int perDirection = perSide * perSide;
  this->Ends.assign(static_cast<size_t>(directions) * perDirection, std::numeric_limits<double>::infinity());
  std::vector<int> met(directions, 0), ended(directions, 0);
  const double depth = GetTerminationDepth();
  const double s = brickSize;
  vtkSMPTools::For(0, directions, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType dirIndex = begin; dirIndex < end; ++dirIndex)
    {
      double u[3];
      vtkBrickVisibilityCensus::GetRayDirection(static_cast<int>(dirIndex), u);
      // World length of one cell of t along u.
      const double w = std::sqrt(std::pow(worldPerCell[0] * u[0], 2) +
        std::pow(worldPerCell[1] * u[1], 2) + std::pow(worldPerCell[2] * u[2], 2));
      const vtkBrickRayWalk::Rays rays(u, size, static_cast<int>(dirIndex));
      for (int ry = 0; ry < perSide; ++ry)
      {
        for (int rx = 0; rx < perSide; ++rx)
        {
          double o[3], t0, t1;
          if (!rays.Get(rx, ry, perSide, o, t0, t1))
          {
            continue;
          }
          ++met[dirIndex];
          double tau = 0.0, stop = std::numeric_limits<double>::infinity();
          vtkBrickRayWalk::Walk(o, u, t0, t1, s, grid,
            [&](const int*, vtkIdType brick, double t, double tn) {
              const double rate = sigma[brick] * w; // optical depth per cell of t
              if (rate > 0.0 && tau + rate * (tn - t) >= depth)
              {
                stop = t + (depth - tau) / rate;
                return false;
              }
              tau += rate * (tn - t);
              return true;
            });
          if (std::isfinite(stop))
          {
            this->Ends[dirIndex * perDirection + ry * perSide + rx] = stop;
            ++ended[dirIndex];
          }
        }
      }
    }
  });
  int allMet = 0, allEnded = 0;
  for (int d = 0; d < directions; ++d)
  {
    allMet += met[d];
    allEnded += ended[d];
  }
  this->TerminatedFraction = allMet > 0 ? static_cast<double>(allEnded) / allMet : 0.0;
  this->Traced = true;
  return true;
}

//------------------------------------------------------------------------------
double vtkBrickRayTermination::GetEnd(int direction, int ray) const
{
  constexpr int perDirection =
    vtkBrickVisibilityCensus::RaysPerDirection * vtkBrickVisibilityCensus::RaysPerDirection;
  const size_t i = static_cast<size_t>(direction) * perDirection + ray;
  return this->Traced && direction >= 0 && ray >= 0 && ray < perDirection && i < this->Ends.size()
    ? this->Ends[i]
    : std::numeric_limits<double>::infinity();
}

//------------------------------------------------------------------------------
void vtkBrickRayTermination::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Traced: " << this->Traced << "\n";
  os << indent << "TerminatedFraction: " << this->TerminatedFraction << "\n";
}

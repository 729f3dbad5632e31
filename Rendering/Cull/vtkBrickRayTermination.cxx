#include "vtkBrickRayTermination.h"

#include "vtkArrayDispatch.h"
#include "vtkBrickRayWalk.h"
#include "vtkBrickVisibilityCensus.h"
#include "vtkBrickVisibilityTable.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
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
  this->VoxelsTraced = false;
  this->TerminatedFraction = 0.0;
  std::vector<double>().swap(this->Ends);
}

namespace
{
// The spread of optical depth (between the bricks' bounds) below which a
// brick's stretch is not stepped through voxel by voxel: its midpoint is
// within 0.025 of the stretch's depth (ln 255, 5.5, ends a ray).
constexpr double FaintSpread = 0.05;

// What one trace reads: the bricks' bounds and, where they differ, the
// voxels (`Voxels` set).
struct TraceInput
{
  const int* Grid = nullptr;
  double BrickSize = 1.0;
  int Cells[3] = { 1, 1, 1 }; // at least 1 per axis
  const double* WorldPerCell = nullptr;
  const float* Low = nullptr;
  const float* High = nullptr; // null: the lower bound everywhere
  const vtkBrickRayTermination::Voxels* Voxels = nullptr;
};

// The trace of every census ray; `valueAt(point id)` reads a voxel.
template <class ValueAt>
void TraceRays(const TraceInput& in, ValueAt&& valueAt, std::vector<double>& ends,
  std::vector<int>& met, std::vector<int>& ended)
{
  constexpr int perSide = vtkBrickVisibilityCensus::RaysPerDirection;
  constexpr int perDirection = perSide * perSide;
  const double depth = vtkBrickRayTermination::GetTerminationDepth();
  const vtkBrickRayTermination::Voxels* voxels = in.Voxels;
  const vtkIdType px = in.Cells[0] + 1;
  const vtkIdType pxy = px * (in.Cells[1] + 1);
  const double size[3] = { double(in.Cells[0]), double(in.Cells[1]), double(in.Cells[2]) };
  vtkSMPTools::For(0, vtkBrickVisibilityCensus::NumberOfRayDirections, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType dirIndex = begin; dirIndex < end; ++dirIndex)
    {
      double u[3];
      vtkBrickVisibilityCensus::GetRayDirection(static_cast<int>(dirIndex), u);
      // World length of one cell of t along u.
      const double* wpc = in.WorldPerCell;
      const double w = std::sqrt(
        std::pow(wpc[0] * u[0], 2) + std::pow(wpc[1] * u[1], 2) + std::pow(wpc[2] * u[2], 2));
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
          // A stretch [t, tn] at `rate` (optical depth per cell of t): true
          // if the ray ends in it.
          auto spend = [&](double rate, double t, double tn) {
            if (rate > 0.0 && tau + rate * (tn - t) >= depth)
            {
              stop = t + (depth - tau) / rate;
              return true;
            }
            tau += rate * (tn - t);
            return false;
          };
          vtkBrickRayWalk::Walk(o, u, t0, t1, in.BrickSize, in.Grid,
            [&](const int*, vtkIdType brick, double t, double tn) {
              const double low = in.Low[brick];
              const double high = in.High ? in.High[brick] : low;
              if (!voxels || !(high > low))
              {
                return !spend(low * w, t, tn);
              }
              if ((high - low) * w * (tn - t) <= FaintSpread)
              {
                // Whatever the voxels, the stretch's optical depth is known
                // within FaintSpread / 2: no step through them.
                return !spend(0.5 * (low + high) * w, t, tn);
              }
              // Through the brick's cells: each cell's value trilinear at the
              // middle of the ray's stretch in it.
              bool stopped = false;
              vtkBrickRayWalk::Walk(o, u, t, tn, 1.0, in.Cells,
                [&](const int cell[3], vtkIdType, double a, double b) {
                  const double m = 0.5 * (a + b);
                  double f[3];
                  for (int k = 0; k < 3; ++k)
                  {
                    f[k] = std::min(std::max(o[k] + m * u[k] - cell[k], 0.0), 1.0);
                  }
                  // The cell's 8 corners, each read once (x fastest).
                  const vtkIdType p = cell[0] + cell[1] * px + cell[2] * pxy;
                  const vtkIdType rows[4] = { p, p + px, p + pxy, p + pxy + px };
                  double c[4];
                  for (int r = 0; r < 4; ++r)
                  {
                    const double v0 = valueAt(rows[r]);
                    c[r] = v0 + f[0] * (valueAt(rows[r] + 1) - v0);
                  }
                  const double c00 = c[0], c10 = c[1], c01 = c[2], c11 = c[3];
                  const double c0 = c00 + f[1] * (c10 - c00);
                  const double c1 = c01 + f[1] * (c11 - c01);
                  const double v = c0 + f[2] * (c1 - c0);
                  // Held within the brick's bounds (a table that is not
                  // the bounds' own reads 0 everywhere, and no ray ends).
                  const double e = std::min(std::max(
                    voxels->Table->GetExtinction(voxels->Scale * v + voxels->Shift) * voxels->PerUnit, low), high);
                  stopped = spend(e * w, a, b);
                  return !stopped;
                });
              return !stopped;
            });
          if (std::isfinite(stop))
          {
            ends[dirIndex * perDirection + ry * perSide + rx] = stop;
            ++ended[dirIndex];
          }
        }
      }
    }
  });
}

// TraceRays with the voxels read through their own type.
struct VoxelTrace
{
  template <class ArrayT>
  void operator()(ArrayT* array, const TraceInput& in, std::vector<double>& ends,
    std::vector<int>& met, std::vector<int>& ended) const
  {
    const auto values = vtk::DataArrayValueRange<1>(array);
    TraceRays(
      in, [&](vtkIdType id) { return static_cast<double>(values[id]); }, ends, met, ended);
  }
};
} // namespace

//------------------------------------------------------------------------------
bool vtkBrickRayTermination::Trace(vtkDataArray* extinction, const int grid[3], int brickSize,
  const int cells[3], const double worldPerCell[3], const Voxels* voxels)
{
  this->Initialize();
  const vtkIdType n = static_cast<vtkIdType>(grid[0]) * grid[1] * grid[2];
  if (!extinction || n <= 0 || brickSize < 1 || extinction->GetNumberOfTuples() != n ||
    extinction->GetNumberOfComponents() < 1 || extinction->GetNumberOfComponents() > 2)
  {
    vtkErrorMacro("Inconsistent brick extinctions for the ray termination.");
    return false;
  }
  TraceInput in;
  for (int a = 0; a < 3; ++a)
  {
    in.Cells[a] = std::max(cells[a], 1);
    if ((cells[a] + brickSize - 1) / brickSize > grid[a] + 1 || !(worldPerCell[a] > 0.0) ||
      !std::isfinite(worldPerCell[a]))
    {
      vtkErrorMacro("Brick grid, cells or spacing inconsistent for the ray termination.");
      return false;
    }
  }
  // Per brick, the bounds as float arrays (negative or NaN: 0; a NaN upper
  // bound: +inf, which steps through the voxels).
  const bool upper = extinction->GetNumberOfComponents() == 2;
  std::vector<float> low(n), high(upper ? n : 0);
  auto bound = [](double e) { return e > 0.0 ? static_cast<float>(std::min(e, 1e30)) : 0.0f; };
  for (vtkIdType b = 0; b < n; ++b)
  {
    low[b] = bound(extinction->GetComponent(b, 0));
    if (upper)
    {
      const double e = extinction->GetComponent(b, 1);
      high[b] = std::isnan(e) ? std::numeric_limits<float>::infinity() : std::max(bound(e), low[b]);
    }
  }
  in.Grid = grid;
  in.BrickSize = brickSize;
  in.WorldPerCell = worldPerCell;
  in.Low = low.data();
  in.High = upper ? high.data() : nullptr;
  // The voxels, where they are the cells' corners and their table is there.
  vtkDataArray* values = voxels ? voxels->Values : nullptr;
  const vtkIdType points =
    static_cast<vtkIdType>(cells[0] + 1) * (cells[1] + 1) * static_cast<vtkIdType>(cells[2] + 1);
  const bool stepVoxels = upper && values && voxels->Table && values->GetNumberOfComponents() == 1 &&
    values->GetNumberOfTuples() == points && cells[0] >= 1 && cells[1] >= 1 && cells[2] >= 1 &&
    std::isfinite(voxels->Scale) && std::isfinite(voxels->Shift) && voxels->PerUnit >= 0.0 &&
    std::isfinite(voxels->PerUnit);
  in.Voxels = stepVoxels ? voxels : nullptr;

  constexpr int directions = vtkBrickVisibilityCensus::NumberOfRayDirections;
  constexpr int perSide = vtkBrickVisibilityCensus::RaysPerDirection;
  this->Ends.assign(
    static_cast<size_t>(directions) * perSide * perSide, std::numeric_limits<double>::infinity());
  std::vector<int> met(directions, 0), ended(directions, 0);
  if (stepVoxels)
  {
    VoxelTrace worker;
    if (!vtkArrayDispatch::Dispatch::Execute(values, worker, in, this->Ends, met, ended))
    {
      worker(values, in, this->Ends, met, ended); // any other array type
    }
  }
  else
  {
    TraceRays(
      in, [](vtkIdType) { return 0.0; }, this->Ends, met, ended);
  }
  int allMet = 0, allEnded = 0;
  for (int d = 0; d < directions; ++d)
  {
    allMet += met[d];
    allEnded += ended[d];
  }
  this->TerminatedFraction = allMet > 0 ? static_cast<double>(allEnded) / allMet : 0.0;
  this->VoxelsTraced = stepVoxels;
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
  os << indent << "VoxelsTraced: " << this->VoxelsTraced << "\n";
  os << indent << "TerminatedFraction: " << this->TerminatedFraction << "\n";
}

#include "vtkBrickVisibilityCensus.h"

#include "vtkBrickClassifier.h"
#include "vtkBrickScalarMapping.h"
#include "vtkDataArray.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkBrickVisibilityCensus);

//------------------------------------------------------------------------------
vtkBrickVisibilityCensus::vtkBrickVisibilityCensus() = default;

//------------------------------------------------------------------------------
vtkBrickVisibilityCensus::~vtkBrickVisibilityCensus() = default;

//------------------------------------------------------------------------------
bool vtkBrickVisibilityCensus::Count(vtkDataArray* ranges, const int grid[3], int components,
  vtkBrickScalarMapping* const mappings[], const vtkBrickClassifier* classifier)
{
  this->NumberOfBricks = this->NumberOfVisibleBricks = 0;
  this->NumberOfBoundaryFaces = this->NumberOfEnclosedGaps = 0;
  this->NumberOfSpannedBricks = this->NumberOfCavityBricks = 0;
  std::fill(this->BoundaryFaces, this->BoundaryFaces + 3, 0);
  std::fill(this->Grid, this->Grid + 3, 0);
  this->Visible.clear();
  this->RaysCounted = false;
  const int empty[6] = { 0, -1, 0, -1, 0, -1 };
  std::copy(empty, empty + 6, this->VisibleBounds);
  const vtkIdType n = static_cast<vtkIdType>(grid[0]) * grid[1] * grid[2];
  if (!ranges || !classifier || components < 1 || components > 4 || n <= 0 ||
    ranges->GetNumberOfTuples() != n || ranges->GetNumberOfComponents() < 2 * components)
  {
    vtkErrorMacro("Inconsistent brick ranges for the census.");
    return false;
  }
  for (int c = 0; c < components; ++c)
  {
    if (!mappings[c])
    {
      vtkErrorMacro("No scalar mapping for component " << c << ".");
      return false;
    }
  }

  std::vector<unsigned char> visible(n);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    double low[4] = { 0, 0, 0, 0 }, high[4] = { 0, 0, 0, 0 };
    for (vtkIdType b = begin; b < end; ++b)
    {
      for (int c = 0; c < components; ++c)
      {
        low[c] = mappings[c]->MapLow(ranges->GetComponent(b, 2 * c));
        high[c] = mappings[c]->MapHigh(ranges->GetComponent(b, 2 * c + 1));
      }
      visible[b] = classifier->IsVisible(low, high) ? 1 : 0;
    }
  });

  int bounds[6] = { grid[0], -1, grid[1], -1, grid[2], -1 };
  vtkIdType visibleCount = 0, faces = 0;
  const vtkIdType sx = 1, sy = grid[0], sz = static_cast<vtkIdType>(grid[0]) * grid[1];
  for (int k = 0; k < grid[2]; ++k)
  {
    for (int j = 0; j < grid[1]; ++j)
    {
      for (int i = 0; i < grid[0]; ++i)
      {
        const vtkIdType b = k * sz + j * sy + i * sx;
        if (!visible[b])
        {
          continue;
        }
        ++visibleCount;
        const int index[3] = { i, j, k };
        const vtkIdType stride[3] = { sx, sy, sz };
        for (int a = 0; a < 3; ++a)
        {
          bounds[2 * a] = std::min(bounds[2 * a], index[a]);
          bounds[2 * a + 1] = std::max(bounds[2 * a + 1], index[a]);
          const int boundary = ((index[a] == 0 || !visible[b - stride[a]]) ? 1 : 0) +
            ((index[a] == grid[a] - 1 || !visible[b + stride[a]]) ? 1 : 0);
          faces += boundary;
          this->BoundaryFaces[a] += boundary;
        }
      }
    }
  }
  // Along each axis, every line of bricks from its first visible brick to its
  // last: the culled bricks there are the cavities a ray keeps after its
  // entry and exit (an axis-aligned ray; oblique ones fall in between).
  vtkIdType spanned = 0, cavities = 0;
  if (visibleCount > 0)
  {
    for (int a = 0; a < 3; ++a)
    {
      const int b1 = (a + 1) % 3, b2 = (a + 2) % 3;
      const vtkIdType stride[3] = { sx, sy, sz };
      for (int v = 0; v < grid[b2]; ++v)
      {
        for (int u = 0; u < grid[b1]; ++u)
        {
          const vtkIdType base = u * stride[b1] + v * stride[b2];
          int first = -1, last = -1, count = 0;
          for (int t = 0; t < grid[a]; ++t)
          {
            if (visible[base + t * stride[a]])
            {
              first = first < 0 ? t : first;
              last = t;
              ++count;
            }
          }
          if (first >= 0)
          {
            spanned += last - first + 1;
            cavities += last - first + 1 - count;
          }
        }
      }
    }
  }
  vtkIdType enclosed = 0;
  if (visibleCount > 0)
  {
    enclosed = static_cast<vtkIdType>(bounds[1] - bounds[0] + 1) * (bounds[3] - bounds[2] + 1) *
        (bounds[5] - bounds[4] + 1) -
      visibleCount;
    std::copy(bounds, bounds + 6, this->VisibleBounds);
  }
  this->NumberOfBricks = n;
  this->NumberOfVisibleBricks = visibleCount;
  this->NumberOfBoundaryFaces = faces;
  this->NumberOfEnclosedGaps = enclosed;
  this->NumberOfSpannedBricks = spanned;
  this->NumberOfCavityBricks = cavities;
  std::copy(grid, grid + 3, this->Grid);
  this->Visible.swap(visible);
  return true;
}

//------------------------------------------------------------------------------
void vtkBrickVisibilityCensus::Initialize()
{
  this->NumberOfBricks = this->NumberOfVisibleBricks = 0;
  this->NumberOfBoundaryFaces = this->NumberOfEnclosedGaps = 0;
  this->NumberOfSpannedBricks = this->NumberOfCavityBricks = 0;
  std::fill(this->BoundaryFaces, this->BoundaryFaces + 3, 0);
  std::fill(this->Grid, this->Grid + 3, 0);
  const int empty[6] = { 0, -1, 0, -1, 0, -1 };
  std::copy(empty, empty + 6, this->VisibleBounds);
  std::vector<unsigned char>().swap(this->Visible);
  this->RaysCounted = false;
}

//------------------------------------------------------------------------------
vtkIdType vtkBrickVisibilityCensus::GetNumberOfBoundaryFaces(int axis) const
{
  return axis >= 0 && axis < 3 ? this->BoundaryFaces[axis] : 0;
}

//------------------------------------------------------------------------------
void vtkBrickVisibilityCensus::GetRayDirection(int index, double direction[3])
{
  // The axes, the face diagonals and the body diagonals, one of each pair of
  // opposites.
  static const double directions[NumberOfRayDirections][3] = { { 1, 0, 0 }, { 0, 1, 0 },
    { 0, 0, 1 }, { 1, 1, 0 }, { 1, -1, 0 }, { 1, 0, 1 }, { 1, 0, -1 }, { 0, 1, 1 }, { 0, 1, -1 },
    { 1, 1, 1 }, { 1, 1, -1 }, { 1, -1, 1 }, { -1, 1, 1 } };
  const int i = std::min(std::max(index, 0), NumberOfRayDirections - 1);
  const double* d = directions[i];
  const double norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for (int a = 0; a < 3; ++a)
  {
    direction[a] = d[a] / norm;
  }
}

namespace
{
// A fixed, well-spread jitter in [0, 1) for stratified ray positions.
double Jitter(int a, int b, int salt)
{
  unsigned int h = static_cast<unsigned int>(a) * 73856093u ^ static_cast<unsigned int>(b) * 19349663u ^
    static_cast<unsigned int>(salt) * 83492791u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return (h & 0xffffffu) / static_cast<double>(0x1000000);
}
}

//------------------------------------------------------------------------------
bool vtkBrickVisibilityCensus::CountRays(int brickSize, const int cells[3])
{
  this->RaysCounted = false;
  for (RaySums& sums : this->Rays)
  {
    sums = RaySums();
  }
  const vtkIdType n = static_cast<vtkIdType>(this->Grid[0]) * this->Grid[1] * this->Grid[2];
  if (brickSize < 1 || n <= 0 || static_cast<vtkIdType>(this->Visible.size()) != n)
  {
    return false;
  }
  double size[3];
  for (int a = 0; a < 3; ++a)
  {
    // The volume in cells; a flat axis still has the extent of one cell's
    // worth of rays so that nothing divides by zero.
    size[a] = std::max(cells[a], 1);
    if ((cells[a] + brickSize - 1) / brickSize > this->Grid[a] + 1)
    {
      return false;
    }
  }
  const int* grid = this->Grid;
  const unsigned char* visible = this->Visible.data();
  const double s = brickSize;
  vtkSMPTools::For(0, NumberOfRayDirections, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType dirIndex = begin; dirIndex < end; ++dirIndex)
    {
      double u[3];
      GetRayDirection(static_cast<int>(dirIndex), u);
      // An orthonormal basis of the plane across the rays.
      double e1[3], e2[3];
      const double pick[3] = { std::abs(u[0]) < 0.9 ? 1.0 : 0.0, std::abs(u[0]) < 0.9 ? 0.0 : 1.0, 0.0 };
      e1[0] = pick[1] * u[2] - pick[2] * u[1];
      e1[1] = pick[2] * u[0] - pick[0] * u[2];
      e1[2] = pick[0] * u[1] - pick[1] * u[0];
      const double n1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
      for (double& c : e1)
      {
        c /= n1;
      }
      e2[0] = u[1] * e1[2] - u[2] * e1[1];
      e2[1] = u[2] * e1[0] - u[0] * e1[2];
      e2[2] = u[0] * e1[1] - u[1] * e1[0];
      // The silhouette's bounding rectangle in that plane.
      const double centre[3] = { 0.5 * size[0], 0.5 * size[1], 0.5 * size[2] };
      double lo[2] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max() };
      double hi[2] = { -lo[0], -lo[1] };
      for (int corner = 0; corner < 8; ++corner)
      {
        double p[3];
        for (int a = 0; a < 3; ++a)
        {
          p[a] = ((corner >> a) & 1 ? size[a] : 0.0) - centre[a];
        }
        const double q[2] = { p[0] * e1[0] + p[1] * e1[1] + p[2] * e1[2],
          p[0] * e2[0] + p[1] * e2[1] + p[2] * e2[2] };
        for (int k = 0; k < 2; ++k)
        {
          lo[k] = std::min(lo[k], q[k]);
          hi[k] = std::max(hi[k], q[k]);
        }
      }
      const int rays = RaysPerDirection;
      const double area = (hi[0] - lo[0]) * (hi[1] - lo[1]) / (rays * rays);
      RaySums sums;
      for (int ry = 0; ry < rays; ++ry)
      {
        for (int rx = 0; rx < rays; ++rx)
        {
          const double a = lo[0] + (rx + Jitter(rx, ry, 2 * static_cast<int>(dirIndex))) / rays * (hi[0] - lo[0]);
          const double b =
            lo[1] + (ry + Jitter(rx, ry, 2 * static_cast<int>(dirIndex) + 1)) / rays * (hi[1] - lo[1]);
          double o[3];
          for (int k = 0; k < 3; ++k)
          {
            o[k] = centre[k] + a * e1[k] + b * e2[k];
          }
          // Where the ray is inside the volume (slabs).
          double t0 = -std::numeric_limits<double>::max(), t1 = std::numeric_limits<double>::max();
          for (int k = 0; k < 3; ++k)
          {
            if (std::abs(u[k]) < 1e-12)
            {
              if (o[k] < 0.0 || o[k] > size[k])
              {
                t0 = t1 = 0.0;
              }
              continue;
            }
            double ta = (0.0 - o[k]) / u[k], tb = (size[k] - o[k]) / u[k];
            if (ta > tb)
            {
              std::swap(ta, tb);
            }
            t0 = std::max(t0, ta);
            t1 = std::min(t1, tb);
          }
          if (!(t1 > t0))
          {
            continue;
          }
          // Through the brick grid (Amanatides and Woo).
          int cell[3], step[3];
          double next[3], delta[3];
          for (int k = 0; k < 3; ++k)
          {
            const double p = o[k] + (t0 + 1e-9) * u[k];
            cell[k] = std::min(std::max(static_cast<int>(std::floor(p / s)), 0), grid[k] - 1);
            if (std::abs(u[k]) < 1e-12)
            {
              step[k] = 0;
              next[k] = delta[k] = std::numeric_limits<double>::max();
            }
            else
            {
              step[k] = u[k] > 0 ? 1 : -1;
              const double boundary = (cell[k] + (u[k] > 0 ? 1 : 0)) * s;
              next[k] = (boundary - o[k]) / u[k];
              delta[k] = s / std::abs(u[k]);
            }
          }
          // t runs from the volume's centre (negative before it): whether
          // the ray has met a visible brick is a flag, not a sign.
          bool entered = false;
          double t = t0, first = 0.0, lastEnd = 0.0;
          double cavity = 0.0, pendingLength = 0.0;
          int crossings = 0, pendingBricks = 0;
          while (t < t1)
          {
            const int axis = next[0] < next[1] ? (next[0] < next[2] ? 0 : 2) : (next[1] < next[2] ? 1 : 2);
            const double tn = std::min(next[axis], t1);
            const double length = tn - t;
            const vtkIdType brick =
              (static_cast<vtkIdType>(cell[2]) * grid[1] + cell[1]) * grid[0] + cell[0];
            if (length > 1e-9)
            {
              if (visible[brick])
              {
                first = entered ? first : t;
                entered = true;
                cavity += pendingLength;
                crossings += pendingBricks;
                pendingLength = 0.0;
                pendingBricks = 0;
                lastEnd = tn;
              }
              else if (entered)
              {
                pendingLength += length;
                ++pendingBricks;
              }
            }
            t = tn;
            cell[axis] += step[axis];
            next[axis] += delta[axis];
            if (cell[axis] < 0 || cell[axis] >= grid[axis])
            {
              break;
            }
          }
          if (entered)
          {
            sums.EntryExit += (lastEnd - first) * area;
            sums.Cavity += cavity * area;
            sums.Crossings += crossings * area;
            sums.Covered += area;
          }
        }
      }
      sums.Silhouette = std::abs(u[0]) * size[1] * size[2] + std::abs(u[1]) * size[0] * size[2] +
        std::abs(u[2]) * size[0] * size[1];
      this->Rays[dirIndex] = sums;
    }
  });
  std::copy(size, size + 3, this->Cells);
  this->RaysCounted = true;
  return true;
}

//------------------------------------------------------------------------------
vtkBrickVisibilityCensus::RaySums vtkBrickVisibilityCensus::GetRaySums(int index) const
{
  return index >= 0 && index < NumberOfRayDirections ? this->Rays[index] : RaySums();
}

//------------------------------------------------------------------------------
vtkBrickVisibilityCensus::RaySums vtkBrickVisibilityCensus::EstimateRays(
  const double direction[3]) const
{
  RaySums blend;
  const double norm = std::sqrt(
    direction[0] * direction[0] + direction[1] * direction[1] + direction[2] * direction[2]);
  if (!this->RaysCounted || !(norm > 0.0))
  {
    return blend;
  }
  const double u[3] = { direction[0] / norm, direction[1] / norm, direction[2] / norm };
  double total = 0.0;
  for (int i = 0; i < NumberOfRayDirections; ++i)
  {
    double d[3];
    GetRayDirection(i, d);
    const double c = std::abs(u[0] * d[0] + u[1] * d[1] + u[2] * d[2]);
    const double c2 = c * c, c4 = c2 * c2, c8 = c4 * c4;
    const double w = c8 * c8;
    const RaySums& r = this->Rays[i];
    // Per unit of silhouette area, so that directions of different
    // silhouettes blend fairly; scaled back by this direction's silhouette.
    const double per = r.Silhouette > 0.0 ? 1.0 / r.Silhouette : 0.0;
    blend.EntryExit += w * r.EntryExit * per;
    blend.Cavity += w * r.Cavity * per;
    blend.Crossings += w * r.Crossings * per;
    blend.Covered += w * r.Covered * per;
    total += w;
  }
  const double* size = this->Cells;
  const double silhouette =
    std::abs(u[0]) * size[1] * size[2] + std::abs(u[1]) * size[0] * size[2] + std::abs(u[2]) * size[0] * size[1];
  const double scale = total > 0.0 ? silhouette / total : 0.0;
  blend.EntryExit *= scale;
  blend.Cavity *= scale;
  blend.Crossings *= scale;
  blend.Covered *= scale;
  blend.Silhouette = silhouette;
  return blend;
}

//------------------------------------------------------------------------------
double vtkBrickVisibilityCensus::GetCavityFraction()
{
  return this->NumberOfSpannedBricks > 0
    ? static_cast<double>(this->NumberOfCavityBricks) / this->NumberOfSpannedBricks
    : 0.0;
}

//------------------------------------------------------------------------------
void vtkBrickVisibilityCensus::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfBricks: " << this->NumberOfBricks << "\n";
  os << indent << "NumberOfVisibleBricks: " << this->NumberOfVisibleBricks << "\n";
  os << indent << "NumberOfBoundaryFaces: " << this->NumberOfBoundaryFaces << "\n";
  os << indent << "NumberOfEnclosedGaps: " << this->NumberOfEnclosedGaps << "\n";
  os << indent << "NumberOfSpannedBricks: " << this->NumberOfSpannedBricks << "\n";
  os << indent << "NumberOfCavityBricks: " << this->NumberOfCavityBricks << "\n";
  os << indent << "CavityFraction: " << this->GetCavityFraction() << "\n";
  os << indent << "VisibleBounds: " << this->VisibleBounds[0] << " " << this->VisibleBounds[1]
     << " " << this->VisibleBounds[2] << " " << this->VisibleBounds[3] << " "
     << this->VisibleBounds[4] << " " << this->VisibleBounds[5] << "\n";
  os << indent << "BoundaryFaces per axis: " << this->BoundaryFaces[0] << " " << this->BoundaryFaces[1]
     << " " << this->BoundaryFaces[2] << "\n";
  os << indent << "RaysCounted: " << this->RaysCounted << "\n";
  if (this->RaysCounted)
  {
    const RaySums& r = this->Rays[2];
    os << indent << "Rays along z: entry-exit " << r.EntryExit << ", cavity " << r.Cavity
       << ", crossings " << r.Crossings << ", covered " << r.Covered << " of " << r.Silhouette << "\n";
  }
}

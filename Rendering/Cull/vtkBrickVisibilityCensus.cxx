#include "vtkBrickVisibilityCensus.h"

#include "vtkBrickClassifier.h"
#include "vtkBrickRayTermination.h"
#include "vtkBrickRayWalk.h"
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
// Culled bricks with a visible one among their 26 neighbours (separable:
// a 3-wide maximum along each axis in turn).
std::vector<unsigned char> NextToVisible(const std::vector<unsigned char>& visible, const int grid[3])
{
  std::vector<unsigned char> a = visible, b(visible.size());
  const vtkIdType stride[3] = { 1, grid[0], static_cast<vtkIdType>(grid[0]) * grid[1] };
  for (int axis = 0; axis < 3; ++axis)
  {
    const vtkIdType step = stride[axis];
    const int length = grid[axis];
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    vtkSMPTools::For(0, grid[v], [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType j = begin; j < end; ++j)
      {
        for (int i = 0; i < grid[u]; ++i)
        {
          const vtkIdType base = j * stride[v] + i * stride[u];
          for (int t = 0; t < length; ++t)
          {
            const vtkIdType at = base + t * step;
            unsigned char value = a[at];
            value |= t > 0 ? a[at - step] : 0;
            value |= t + 1 < length ? a[at + step] : 0;
            b[at] = value;
          }
        }
      }
    });
    a.swap(b);
  }
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    a[i] = a[i] && !visible[i];
  }
  return a;
}

// Where the ray o + t u, within cover = [t_in, t_out] inside the culled
// brick `cell`, lies inside a visible neighbour grown by m cells: narrows
// cover to the first and last such t and returns true, or returns false.
bool GrownCover(const unsigned char* visible, const int grid[3], const int cell[3], double s, double m,
  const double o[3], const double u[3], double cover[2])
{
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (int dz = -1; dz <= 1; ++dz)
  {
    for (int dy = -1; dy <= 1; ++dy)
    {
      for (int dx = -1; dx <= 1; ++dx)
      {
        const int nb[3] = { cell[0] + dx, cell[1] + dy, cell[2] + dz };
        if ((dx == 0 && dy == 0 && dz == 0) || nb[0] < 0 || nb[1] < 0 || nb[2] < 0 ||
          nb[0] >= grid[0] || nb[1] >= grid[1] || nb[2] >= grid[2] ||
          !visible[(static_cast<vtkIdType>(nb[2]) * grid[1] + nb[1]) * grid[0] + nb[0]])
        {
          continue;
        }
        double a = cover[0], b = cover[1];
        double low[3], high[3];
        for (int k = 0; k < 3; ++k)
        {
          low[k] = nb[k] * s - m;
          high[k] = (nb[k] + 1) * s + m;
        }
        if (vtkBrickRayWalk::ClipToBox(o, u, low, high, a, b))
        {
          lo = std::min(lo, a);
          hi = std::max(hi, b);
        }
      }
    }
  }
  if (!(lo < hi))
  {
    return false;
  }
  cover[0] = lo;
  cover[1] = hi;
  return true;
}
}

//------------------------------------------------------------------------------
bool vtkBrickVisibilityCensus::CountRays(
  int brickSize, const int cells[3], double margin, const vtkBrickRayTermination* termination)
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
  // The entry/exit pass grows every visible brick by `margin` cells (less
  // than a brick: only the 26 neighbours of a culled brick can reach into
  // it). Culled bricks next to a visible one are marked, so that the walk
  // looks for grown neighbours only there.
  const double m = std::min(std::max(margin, 0.0), 0.999 * s);
  std::vector<unsigned char> near;
  if (m > 0.0)
  {
    near = NextToVisible(this->Visible, grid);
  }
  vtkSMPTools::For(0, NumberOfRayDirections, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType dirIndex = begin; dirIndex < end; ++dirIndex)
    {
      double u[3];
      GetRayDirection(static_cast<int>(dirIndex), u);
      const vtkBrickRayWalk::Rays rays(u, size, static_cast<int>(dirIndex));
      const int n = RaysPerDirection;
      const double area = rays.Area(n);
      RaySums sums;
      for (int ry = 0; ry < n; ++ry)
      {
        for (int rx = 0; rx < n; ++rx)
        {
          double o[3], t0, t1;
          if (!rays.Get(rx, ry, n, o, t0, t1))
          {
            continue;
          }
          if (termination)
          {
            // The ray's samples end where VTK's early termination ends it.
            t1 = std::min(t1, termination->GetEnd(static_cast<int>(dirIndex), ry * n + rx));
            if (!(t1 > t0))
            {
              continue;
            }
          }
          // Whether the ray has met a (grown) visible brick is a flag, not
          // a sign (t is negative before the centre). Its samples run from
          // its first entry into a grown visible brick to its last exit; of
          // those, the ones in culled bricks are what a leap skips
          // (`culled`, in `culledBricks` bricks), counted up to the last
          // exit seen so far (`cavity`, `crossings`).
          bool entered = false;
          double first = 0.0, lastEnd = 0.0, cavity = 0.0, culled = 0.0;
          int crossings = 0, culledBricks = 0;
          vtkBrickRayWalk::Walk(o, u, t0, t1, s, grid,
            [&](const int cell[3], vtkIdType brick, double t, double tn) {
              double cover[2] = { t, tn };
              const bool covered = visible[brick] ||
                (m > 0.0 && near[brick] && GrownCover(visible, grid, cell, s, m, o, u, cover));
              if (covered && !entered)
              {
                entered = true;
                first = cover[0];
              }
              if (visible[brick])
              {
                cavity = culled;
                crossings = culledBricks;
                lastEnd = tn;
              }
              else if (entered)
              {
                const double from = std::max(t, first);
                if (covered)
                {
                  cavity = culled + (cover[1] - from);
                  crossings = culledBricks + 1;
                  lastEnd = cover[1];
                }
                culled += tn - from;
                ++culledBricks;
              }
              return true;
            });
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

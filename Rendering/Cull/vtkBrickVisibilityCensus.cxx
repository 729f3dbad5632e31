#include "vtkBrickVisibilityCensus.h"

#include "vtkBrickClassifier.h"
#include "vtkBrickScalarMapping.h"
#include "vtkDataArray.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"

#include <algorithm>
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
          faces += (index[a] == 0 || !visible[b - stride[a]]) ? 1 : 0;
          faces += (index[a] == grid[a] - 1 || !visible[b + stride[a]]) ? 1 : 0;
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
  return true;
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
}

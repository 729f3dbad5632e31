#include "vtkBrickRangeBuilder.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <string>
#include <type_traits>

vtkStandardNewMacro(vtkBrickRangeBuilder);

namespace
{
// Fills one tuple of 2*C values per brick. `Out` is an AOS array of the
// input's value type, so no value is converted on the way.
struct BrickRangeWorker
{
  template <typename InArrayT>
  void operator()(InArrayT* input, vtkDataArray* outputBase, const int* dims, const int* grid,
    int brickSize, int apron, bool cells)
  {
    using T = vtk::GetAPIType<InArrayT>;
    auto* output = static_cast<vtkAOSDataArrayTemplate<T>*>(outputBase);
    const auto in = vtk::DataArrayValueRange(input);
    T* out = output->GetPointer(0);
    const int nc = input->GetNumberOfComponents();
    const vtkIdType nbx = grid[0], nby = grid[1];
    const vtkIdType nBricks = nbx * nby * grid[2];
    const vtkIdType rowStride = dims[0];
    const vtkIdType sliceStride = rowStride * dims[1];

    vtkSMPTools::For(0, nBricks, [&](vtkIdType begin, vtkIdType end) {
      T lo[16], hi[16];
      bool nan[16];
      for (vtkIdType b = begin; b < end; ++b)
      {
        const int bx = static_cast<int>(b % nbx);
        const int by = static_cast<int>((b / nbx) % nby);
        const int bz = static_cast<int>(b / (nbx * nby));
        int xr[2], yr[2], zr[2];
        vtkBrickRangeBuilder::ComputeBrickPoints(bx, dims[0], brickSize, apron, xr, cells);
        vtkBrickRangeBuilder::ComputeBrickPoints(by, dims[1], brickSize, apron, yr, cells);
        vtkBrickRangeBuilder::ComputeBrickPoints(bz, dims[2], brickSize, apron, zr, cells);
        for (int c = 0; c < nc; ++c)
        {
          lo[c] = std::numeric_limits<T>::max();
          hi[c] = std::numeric_limits<T>::lowest();
          nan[c] = false;
        }
        for (int z = zr[0]; z <= zr[1]; ++z)
        {
          for (int y = yr[0]; y <= yr[1]; ++y)
          {
            vtkIdType idx = (z * sliceStride + y * rowStride + xr[0]) * nc;
            for (int x = xr[0]; x <= xr[1]; ++x)
            {
              for (int c = 0; c < nc; ++c, ++idx)
              {
                const T v = in[idx];
                // NaN, and +-Inf (trilinear filtering of an infinite texel
                // can give NaN, as 0 * Inf or Inf - Inf).
                if (std::is_floating_point<T>::value && !(v - v == T(0)))
                {
                  nan[c] = true;
                  continue;
                }
                lo[c] = v < lo[c] ? v : lo[c];
                hi[c] = v > hi[c] ? v : hi[c];
              }
            }
          }
        }
        T* tuple = out + b * 2 * nc;
        for (int c = 0; c < nc; ++c)
        {
          if (nan[c] || lo[c] > hi[c])
          {
            // A NaN or an infinity among the values (or only those): the GPU
            // may turn it into anything, so the brick may hold any value.
            tuple[2 * c] = std::numeric_limits<T>::has_infinity
              ? -std::numeric_limits<T>::infinity()
              : std::numeric_limits<T>::lowest();
            tuple[2 * c + 1] = std::numeric_limits<T>::has_infinity
              ? std::numeric_limits<T>::infinity()
              : std::numeric_limits<T>::max();
          }
          else
          {
            tuple[2 * c] = lo[c];
            tuple[2 * c + 1] = hi[c];
          }
        }
      }
    });
  }
};
} // namespace

//------------------------------------------------------------------------------
vtkBrickRangeBuilder::vtkBrickRangeBuilder() = default;

//------------------------------------------------------------------------------
vtkBrickRangeBuilder::~vtkBrickRangeBuilder()
{
  if (this->Ranges)
  {
    this->Ranges->Delete();
  }
}

//------------------------------------------------------------------------------
void vtkBrickRangeBuilder::ComputeBrickGrid(
  const int dimensions[3], int brickSize, int grid[3], bool cellScalars)
{
  brickSize = std::max(brickSize, 1);
  for (int a = 0; a < 3; ++a)
  {
    const int cells = cellScalars ? dimensions[a] : std::max(dimensions[a] - 1, 0);
    grid[a] = std::max(1, (cells + brickSize - 1) / brickSize);
  }
}

//------------------------------------------------------------------------------
void vtkBrickRangeBuilder::ComputeBrickPoints(
  int b, int n, int brickSize, int apron, int range[2], bool cells)
{
  // Points: a brick's cells [b*B, (b+1)*B) have the points b*B .. (b+1)*B;
  // cells: the values are the cells themselves. 64-bit intermediates:
  // b * brickSize may exceed an int for huge brick sizes.
  const long long first = static_cast<long long>(b) * brickSize - apron;
  const long long last = (static_cast<long long>(b) + 1) * brickSize - (cells ? 1 : 0) + apron;
  range[0] = static_cast<int>(std::max<long long>(first, 0));
  range[1] = static_cast<int>(std::min<long long>(last, n - 1));
}

//------------------------------------------------------------------------------
bool vtkBrickRangeBuilder::Build(vtkDataArray* scalars, const int dimensions[3])
{
  const auto start = std::chrono::steady_clock::now();
  if (this->Ranges)
  {
    this->Ranges->Delete();
    this->Ranges = nullptr;
  }
  this->BrickGrid[0] = this->BrickGrid[1] = this->BrickGrid[2] = 0;

  if (!scalars || !dimensions)
  {
    vtkErrorMacro("No scalars to build brick ranges from.");
    return false;
  }
  const int nc = scalars->GetNumberOfComponents();
  const vtkIdType nPoints =
    static_cast<vtkIdType>(dimensions[0]) * dimensions[1] * dimensions[2];
  if (dimensions[0] < 1 || dimensions[1] < 1 || dimensions[2] < 1 || nPoints == 0)
  {
    vtkErrorMacro("Empty volume: dimensions " << dimensions[0] << " x " << dimensions[1]
                                              << " x " << dimensions[2] << ".");
    return false;
  }
  if (scalars->GetNumberOfTuples() != nPoints)
  {
    vtkErrorMacro("The scalars hold " << scalars->GetNumberOfTuples() << " tuples, the volume has "
                                      << nPoints << " points.");
    return false;
  }
  if (nc < 1 || nc > 16)
  {
    vtkErrorMacro("Unsupported number of components: " << nc << ".");
    return false;
  }

  int grid[3];
  vtkBrickRangeBuilder::ComputeBrickGrid(dimensions, this->BrickSize, grid, this->CellScalars);
  const vtkIdType nBricks = static_cast<vtkIdType>(grid[0]) * grid[1] * grid[2];

  if (scalars->GetDataType() == VTK_BIT)
  {
    vtkErrorMacro("Bit arrays cannot be volume rendered.");
    return false;
  }
  BrickRangeWorker worker;
  vtkDataArray* ranges = vtkDataArray::CreateDataArray(scalars->GetDataType());
  this->AllocateRanges(ranges, nBricks, nc);
  if (!vtkArrayDispatch::Dispatch::Execute(
        scalars, worker, ranges, dimensions, grid, this->BrickSize, this->Apron, this->CellScalars))
  {
    // Arrays outside the dispatch list (e.g. implicit arrays) go through the
    // generic vtkDataArray API, into doubles.
    ranges->Delete();
    ranges = vtkDataArray::CreateDataArray(VTK_DOUBLE);
    this->AllocateRanges(ranges, nBricks, nc);
    worker(scalars, ranges, dimensions, grid, this->BrickSize, this->Apron, this->CellScalars);
  }

  this->Ranges = ranges;
  std::copy(grid, grid + 3, this->BrickGrid);
  this->LastBuildTime =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return true;
}

//------------------------------------------------------------------------------
void vtkBrickRangeBuilder::AllocateRanges(vtkDataArray* ranges, vtkIdType nBricks, int nc)
{
  ranges->SetName("BrickRanges");
  ranges->SetNumberOfComponents(2 * nc);
  ranges->SetNumberOfTuples(nBricks);
  for (int c = 0; c < nc; ++c)
  {
    ranges->SetComponentName(2 * c, ("min_" + std::to_string(c)).c_str());
    ranges->SetComponentName(2 * c + 1, ("max_" + std::to_string(c)).c_str());
  }
}

//------------------------------------------------------------------------------
void vtkBrickRangeBuilder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BrickSize: " << this->BrickSize << "\n";
  os << indent << "Apron: " << this->Apron << "\n";
  os << indent << "CellScalars: " << this->CellScalars << "\n";
  os << indent << "BrickGrid: " << this->BrickGrid[0] << " " << this->BrickGrid[1] << " "
     << this->BrickGrid[2] << "\n";
  os << indent << "LastBuildTime: " << this->LastBuildTime << " ms\n";
  os << indent << "Ranges: " << (this->Ranges ? this->Ranges->GetNumberOfTuples() : 0)
     << " bricks\n";
}

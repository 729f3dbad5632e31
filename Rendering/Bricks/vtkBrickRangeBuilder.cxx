#include "vtkBrickRangeBuilder.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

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

// One pass over the volume for arrays in one block of memory (AOS): each z
// plane is read once; the rows of a brick row are folded element by element
// (vectorisable) and the result folded, again element by element, into the
// row accumulators of every brick slab that holds the plane; when a slab's
// last plane is in, windows along x turn its accumulators into brick
// ranges. A task owns a run of slabs and reads its planes once; only the
// planes two neighbouring runs share (the aprons) are read twice.
// Non-finite float values are tracked per element like NaNs in
// BrickRangeWorker.
template <typename T>
struct PlaneRangeWorker
{
  const T* In;
  T* Out;
  const int* Dims;
  const int* Grid;
  int BrickSize, Apron, NC;
  bool Cells;
  std::vector<std::array<int, 2>> XR, YR, ZR; // points of each brick per axis

  static constexpr bool Floating = std::is_floating_point<T>::value;

  void operator()(vtkIdType firstSlab, vtkIdType endSlab) const
  {
    const int nc = this->NC;
    const vtkIdType row = static_cast<vtkIdType>(this->Dims[0]) * nc;
    const vtkIdType planeSize = row * this->Dims[1];
    const int gy = this->Grid[1];
    // Slabs alive at once: slab s + K starts only after slab s ended.
    const int K = 3 + (2 * this->Apron) / this->BrickSize;
    const vtkIdType accSize = static_cast<vtkIdType>(gy) * row;
    std::vector<T> accLo(K * accSize), accHi(K * accSize);
    std::vector<unsigned char> accBad(Floating ? K * accSize : 0);
    std::vector<T> lo(row), hi(row);
    std::vector<unsigned char> bad(Floating ? row : 0);
    const int z0 = this->ZR[firstSlab][0], z1 = this->ZR[endSlab - 1][1];
    for (int z = z0; z <= z1; ++z)
    {
      const T* plane = this->In + z * planeSize;
      for (int by = 0; by < gy; ++by)
      {
        // Fold the brick row's rows (its apron included).
        const int y0 = this->YR[by][0], y1 = this->YR[by][1];
        const T* first = plane + y0 * row;
        for (vtkIdType i = 0; i < row; ++i)
        {
          lo[i] = first[i];
          hi[i] = first[i];
        }
        for (int y = y0 + 1; y <= y1; ++y)
        {
          const T* r = plane + y * row;
          for (vtkIdType i = 0; i < row; ++i)
          {
            const T v = r[i];
            lo[i] = v < lo[i] ? v : lo[i];
            hi[i] = v > hi[i] ? v : hi[i];
          }
        }
        if (Floating)
        {
          // NaN, and +-Inf (trilinear filtering of an infinite texel can
          // give NaN): v - v is 0 only for finite v.
          for (vtkIdType i = 0; i < row; ++i)
          {
            bad[i] = 0;
          }
          for (int y = y0; y <= y1; ++y)
          {
            const T* r = plane + y * row;
            for (vtkIdType i = 0; i < row; ++i)
            {
              bad[i] |= static_cast<unsigned char>(!(r[i] - r[i] == T(0)));
            }
          }
        }
        // Into the accumulators of the slabs that hold this plane.
        for (vtkIdType s = firstSlab; s < endSlab; ++s)
        {
          if (z < this->ZR[s][0] || z > this->ZR[s][1])
          {
            continue;
          }
          const vtkIdType offset = ((s - firstSlab) % K) * accSize + by * row;
          T* aLo = accLo.data() + offset;
          T* aHi = accHi.data() + offset;
          if (z == this->ZR[s][0])
          {
            std::copy(lo.begin(), lo.end(), aLo);
            std::copy(hi.begin(), hi.end(), aHi);
            if (Floating)
            {
              std::copy(bad.begin(), bad.end(), accBad.begin() + offset);
            }
            continue;
          }
          for (vtkIdType i = 0; i < row; ++i)
          {
            aLo[i] = lo[i] < aLo[i] ? lo[i] : aLo[i];
            aHi[i] = hi[i] > aHi[i] ? hi[i] : aHi[i];
          }
          if (Floating)
          {
            unsigned char* aBad = accBad.data() + offset;
            for (vtkIdType i = 0; i < row; ++i)
            {
              aBad[i] |= bad[i];
            }
          }
        }
      }
      // Slabs whose last plane this was: windows along x.
      for (vtkIdType s = firstSlab; s < endSlab; ++s)
      {
        if (z == this->ZR[s][1])
        {
          this->FinishSlab(s, accLo.data() + ((s - firstSlab) % K) * accSize,
            accHi.data() + ((s - firstSlab) % K) * accSize,
            Floating ? accBad.data() + ((s - firstSlab) % K) * accSize : nullptr);
        }
      }
    }
  }

  void FinishSlab(vtkIdType s, const T* aLo, const T* aHi, const unsigned char* aBad) const
  {
    const int nc = this->NC;
    const vtkIdType row = static_cast<vtkIdType>(this->Dims[0]) * nc;
    const int gx = this->Grid[0], gy = this->Grid[1];
    T* out = this->Out + s * static_cast<vtkIdType>(gx) * gy * 2 * nc;
    for (int by = 0; by < gy; ++by)
    {
      const T* lo = aLo + by * row;
      const T* hi = aHi + by * row;
      const unsigned char* bad = aBad ? aBad + by * row : nullptr;
      for (int bx = 0; bx < gx; ++bx)
      {
        T* tuple = out + (static_cast<vtkIdType>(by) * gx + bx) * 2 * nc;
        const int x0 = this->XR[bx][0], x1 = this->XR[bx][1];
        for (int c = 0; c < nc; ++c)
        {
          T l = lo[x0 * nc + c], h = hi[x0 * nc + c];
          unsigned char b = 0;
          for (int x = x0; x <= x1; ++x)
          {
            const T vl = lo[x * nc + c], vh = hi[x * nc + c];
            l = vl < l ? vl : l;
            h = vh > h ? vh : h;
            b |= bad ? bad[x * nc + c] : 0;
          }
          if (b)
          {
            // A NaN or an infinity among the values: the GPU may turn it
            // into anything, so the brick may hold any value.
            l = -std::numeric_limits<T>::infinity();
            h = std::numeric_limits<T>::infinity();
          }
          tuple[2 * c] = l;
          tuple[2 * c + 1] = h;
        }
      }
    }
  }
};

// Dispatches the one-pass worker over AOS arrays; others (SOA, implicit)
// take BrickRangeWorker.
struct OnePassDispatch
{
  bool Done = false;

  template <typename ArrayT>
  void operator()(ArrayT* input, vtkDataArray* outputBase, const int* dims, const int* grid,
    int brickSize, int apron, bool cells)
  {
    using T = vtk::GetAPIType<ArrayT>;
    if constexpr (std::is_base_of<vtkAOSDataArrayTemplate<T>, ArrayT>::value)
    {
      this->Run(input, outputBase, dims, grid, brickSize, apron, cells);
      this->Done = true;
    }
  }

  template <typename T>
  void Run(vtkAOSDataArrayTemplate<T>* input, vtkDataArray* outputBase, const int* dims,
    const int* grid, int brickSize, int apron, bool cells)
  {
    PlaneRangeWorker<T> worker;
    worker.In = input->GetPointer(0);
    worker.Out = static_cast<vtkAOSDataArrayTemplate<T>*>(outputBase)->GetPointer(0);
    worker.Dims = dims;
    worker.Grid = grid;
    worker.BrickSize = brickSize;
    worker.Apron = apron;
    worker.NC = input->GetNumberOfComponents();
    worker.Cells = cells;
    std::vector<std::array<int, 2>>* ranges[3] = { &worker.XR, &worker.YR, &worker.ZR };
    for (int a = 0; a < 3; ++a)
    {
      ranges[a]->resize(grid[a]);
      for (int b = 0; b < grid[a]; ++b)
      {
        vtkBrickRangeBuilder::ComputeBrickPoints(
          b, dims[a], brickSize, apron, (*ranges[a])[b].data(), cells);
      }
    }
    // Runs of slabs: a few per thread for balance, long enough that the
    // planes two runs share stay a small part of each.
    const int threads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
    const vtkIdType grain = std::max<vtkIdType>(2, grid[2] / (4 * threads));
    vtkSMPTools::For(0, grid[2], grain, worker);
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
  OnePassDispatch onePass;
  vtkDataArray* ranges = vtkDataArray::CreateDataArray(scalars->GetDataType());
  this->AllocateRanges(ranges, nBricks, nc);
  if (this->OnePass &&
    vtkArrayDispatch::Dispatch::Execute(
      scalars, onePass, ranges, dimensions, grid, this->BrickSize, this->Apron, this->CellScalars) &&
    onePass.Done)
  {
    // done in one pass
  }
  else if (!vtkArrayDispatch::Dispatch::Execute(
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
  os << indent << "OnePass: " << this->OnePass << "\n";
  os << indent << "BrickGrid: " << this->BrickGrid[0] << " " << this->BrickGrid[1] << " "
     << this->BrickGrid[2] << "\n";
  os << indent << "LastBuildTime: " << this->LastBuildTime << " ms\n";
  os << indent << "Ranges: " << (this->Ranges ? this->Ranges->GetNumberOfTuples() : 0)
     << " bricks\n";
}

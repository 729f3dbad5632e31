#include "vtkBrickRangePyramid.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkArrayDispatch.h"
#include "vtkBrickRangeBuilder.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <chrono>

vtkStandardNewMacro(vtkBrickRangePyramid);

namespace
{
// Coarse brick (I, J, K) = union of the fine bricks 2I..2I+1 (and so on) that
// exist; both arrays are of the same class (NewInstance()).
struct MergeWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* fine, vtkDataArray* coarseBase, const int* fineGrid, const int* grid)
  {
    using T = vtk::GetAPIType<ArrayT>;
    auto* coarse = static_cast<ArrayT*>(coarseBase);
    const int width = fine->GetNumberOfComponents();
    const auto in = vtk::DataArrayValueRange(fine);
    auto out = vtk::DataArrayValueRange(coarse);
    const vtkIdType n = static_cast<vtkIdType>(grid[0]) * grid[1] * grid[2];
    vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType b = begin; b < end; ++b)
      {
        const int i = static_cast<int>(b % grid[0]);
        const int j = static_cast<int>((b / grid[0]) % grid[1]);
        const int k = static_cast<int>(b / (static_cast<vtkIdType>(grid[0]) * grid[1]));
        const vtkIdType tuple = b * width;
        bool first = true;
        for (int kk = 2 * k; kk < std::min(2 * k + 2, fineGrid[2]); ++kk)
        {
          for (int jj = 2 * j; jj < std::min(2 * j + 2, fineGrid[1]); ++jj)
          {
            for (int ii = 2 * i; ii < std::min(2 * i + 2, fineGrid[0]); ++ii)
            {
              const vtkIdType child =
                ((static_cast<vtkIdType>(kk) * fineGrid[1] + jj) * fineGrid[0] + ii) * width;
              for (int c = 0; c < width; c += 2)
              {
                const T low = in[child + c], high = in[child + c + 1];
                out[tuple + c] = first ? low : std::min<T>(out[tuple + c], low);
                out[tuple + c + 1] = first ? high : std::max<T>(out[tuple + c + 1], high);
              }
              first = false;
            }
          }
        }
      }
    });
  }
};
} // namespace

//------------------------------------------------------------------------------
vtkBrickRangePyramid::vtkBrickRangePyramid()
  : Builder(vtkSmartPointer<vtkBrickRangeBuilder>::New())
{
}

//------------------------------------------------------------------------------
vtkBrickRangePyramid::~vtkBrickRangePyramid() = default;

//------------------------------------------------------------------------------
bool vtkBrickRangePyramid::Build(vtkDataArray* scalars, const int dimensions[3], bool cellScalars)
{
  this->Levels.clear();
  this->MergeTime = 0.0;
  this->Builder->SetBrickSize(this->FinestBrickSize);
  this->Builder->SetCellScalars(cellScalars);
  if (!this->Builder->Build(scalars, dimensions))
  {
    return false;
  }
  Level finest;
  finest.Ranges = this->Builder->GetRanges();
  this->Builder->GetBrickGrid(finest.Grid);
  this->Levels.push_back(finest);
  this->BuiltFinestBrickSize = this->FinestBrickSize;
  this->LastBuildTime = this->Builder->GetLastBuildTime();
  // The builder hands out its array; the next Build() makes a new one.
  return true;
}

//------------------------------------------------------------------------------
int vtkBrickRangePyramid::LevelOf(int brickSize) const
{
  if (brickSize < this->BuiltFinestBrickSize || brickSize % this->BuiltFinestBrickSize != 0)
  {
    return -1;
  }
  const int ratio = brickSize / this->BuiltFinestBrickSize;
  if ((ratio & (ratio - 1)) != 0)
  {
    return -1;
  }
  int level = 0;
  while ((1 << level) < ratio)
  {
    ++level;
  }
  return level;
}

//------------------------------------------------------------------------------
bool vtkBrickRangePyramid::IsLevel(int brickSize) const
{
  return this->LevelOf(brickSize) >= 0;
}

//------------------------------------------------------------------------------
vtkDataArray* vtkBrickRangePyramid::GetRanges(int brickSize)
{
  const int level = this->LevelOf(brickSize);
  if (level < 0 || this->Levels.empty())
  {
    return nullptr;
  }
  const auto start = std::chrono::steady_clock::now();
  while (static_cast<int>(this->Levels.size()) <= level)
  {
    const Level& fine = this->Levels.back();
    Level coarse;
    for (int a = 0; a < 3; ++a)
    {
      coarse.Grid[a] = (fine.Grid[a] + 1) / 2;
    }
    const vtkIdType n = static_cast<vtkIdType>(coarse.Grid[0]) * coarse.Grid[1] * coarse.Grid[2];
    coarse.Ranges = vtk::TakeSmartPointer(fine.Ranges->NewInstance());
    coarse.Ranges->SetNumberOfComponents(fine.Ranges->GetNumberOfComponents());
    coarse.Ranges->SetNumberOfTuples(n);
    coarse.Ranges->SetName(fine.Ranges->GetName());
    for (int c = 0; c < fine.Ranges->GetNumberOfComponents(); ++c)
    {
      coarse.Ranges->SetComponentName(c, fine.Ranges->GetComponentName(c));
    }
    MergeWorker worker;
    if (!vtkArrayDispatch::Dispatch::Execute(
          fine.Ranges.Get(), worker, coarse.Ranges.Get(), fine.Grid, coarse.Grid))
    {
      worker(fine.Ranges.Get(), coarse.Ranges.Get(), fine.Grid, coarse.Grid);
    }
    this->Levels.push_back(coarse);
  }
  this->MergeTime +=
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return this->Levels[level].Ranges;
}

//------------------------------------------------------------------------------
bool vtkBrickRangePyramid::GetBrickGrid(int brickSize, int grid[3])
{
  if (!this->GetRanges(brickSize))
  {
    return false;
  }
  std::copy(this->Levels[this->LevelOf(brickSize)].Grid,
    this->Levels[this->LevelOf(brickSize)].Grid + 3, grid);
  return true;
}

//------------------------------------------------------------------------------
void vtkBrickRangePyramid::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FinestBrickSize: " << this->FinestBrickSize << "\n";
  os << indent << "Levels built: " << this->Levels.size() << "\n";
  os << indent << "LastBuildTime: " << this->LastBuildTime << " ms\n";
  os << indent << "MergeTime: " << this->MergeTime << " ms\n";
}

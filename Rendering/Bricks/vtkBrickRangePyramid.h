/**
 * @class   vtkBrickRangePyramid
 * @brief   Brick ranges at several brick sizes from one pass over the volume.
 *
 * Builds the ranges once at FinestBrickSize (vtkBrickRangeBuilder) and derives
 * each coarser level, of twice the brick edge, by merging the ranges of 2x2x2
 * bricks of the level below, on request and cached. Merging is exact: a
 * brick of edge 2B covers its eight children's cells, and the union of the
 * children's one-voxel aprons is the parent's apron (clamped alike at the
 * volume's edges), so level k equals a direct build at FinestBrickSize * 2^k
 * value for value. Changing the brick size between levels never re-reads the
 * volume.
 *
 * @sa vtkBrickRangeBuilder vtkBrickVertexVolumeMapper
 */
#ifndef vtkBrickRangePyramid_h
#define vtkBrickRangePyramid_h

#include "vtkObject.h"
#include "vtkRenderingBrickVertexModule.h" // For export macro
#include "vtkSmartPointer.h"               // For the levels

#include <vector> // For the levels

class vtkBrickRangeBuilder;
class vtkDataArray;

class VTKRENDERINGBRICKVERTEX_EXPORT vtkBrickRangePyramid : public vtkObject
{
public:
  static vtkBrickRangePyramid* New();
  vtkTypeMacro(vtkBrickRangePyramid, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Brick edge of the finest level (default 4); takes effect at the next
   * Build().
   */
  vtkSetClampMacro(FinestBrickSize, int, 1, 1 << 20);
  vtkGetMacro(FinestBrickSize, int);
  ///@}

  /**
   * Build the finest level from `scalars` with the given value dimensions
   * (points, or cells with `cellScalars`), dropping the other levels.
   * Returns false, leaving no level, on bad input (vtkBrickRangeBuilder says
   * why).
   */
  bool Build(vtkDataArray* scalars, const int dimensions[3], bool cellScalars);

  /**
   * Whether `brickSize` is a level: FinestBrickSize times a power of two.
   */
  bool IsLevel(int brickSize) const;

  /**
   * The ranges (one tuple of min/max pairs per brick, x fastest, as
   * vtkBrickRangeBuilder lays them out) and grid at `brickSize`, merged on
   * first request; nullptr if it is not a level or nothing was built.
   */
  vtkDataArray* GetRanges(int brickSize);
  bool GetBrickGrid(int brickSize, int grid[3]);

  /**
   * Whether a level was built, and from what.
   */
  bool IsBuilt() const { return !this->Levels.empty(); }

  /**
   * Milliseconds taken by the last Build() (the finest level) and by the
   * merges since.
   */
  vtkGetMacro(LastBuildTime, double);
  vtkGetMacro(MergeTime, double);

protected:
  vtkBrickRangePyramid();
  ~vtkBrickRangePyramid() override;

  /**
   * Index of the level of `brickSize`, -1 if it is none.
   */
  int LevelOf(int brickSize) const;

  struct Level
  {
    vtkSmartPointer<vtkDataArray> Ranges;
    int Grid[3] = { 0, 0, 0 };
  };
  std::vector<Level> Levels; // finest first, as far as requested
  int FinestBrickSize = 4;
  int BuiltFinestBrickSize = 4;
  double LastBuildTime = 0.0;
  double MergeTime = 0.0;
  vtkSmartPointer<vtkBrickRangeBuilder> Builder;

private:
  vtkBrickRangePyramid(const vtkBrickRangePyramid&) = delete;
  void operator=(const vtkBrickRangePyramid&) = delete;
};

#endif

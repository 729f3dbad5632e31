/**
 * @class   vtkBrickRangeBuilder
 * @brief   Per-brick value ranges of a volume's scalars (the "brick vertices").
 *
 * Splits the points of a structured volume into bricks of BrickSize^3 cells
 * and stores, per brick and per scalar component, the minimum and maximum of
 * the brick's points plus an apron of `Apron` points beyond every brick face
 * (trilinear interpolation at a brick face reads the neighbouring points, and
 * the apron also absorbs the rounding of brick-face depths later on).
 *
 * Brick (i, j, k) covers the cells [i*B, min((i+1)*B, n-1)) along x (and so
 * on), i.e. the points i*B .. min((i+1)*B, n-1), extended by the apron and
 * clamped to the volume. Dimensions that B does not divide get a thinner last
 * brick; a volume smaller than one brick is a single brick, and an axis with a
 * single point (a slab) has one brick along it.
 *
 * The result is a vtkDataArray of the input's value type with one tuple per
 * brick (x fastest) and 2*C components: min_0, max_0, min_1, max_1, ... for C
 * components. A brick holding a NaN or an infinity gets the range
 * [-inf, +inf] for that component, since what the GPU makes of a NaN sample is
 * undefined, and filtering an infinite texel can make NaNs (0 * Inf).
 *
 * With CellScalars on, the scalars are given on cells (dimensions = number of
 * cells): brick (i, j, k) covers the cells [i*B, min((i+1)*B, n)), read with
 * the apron; there are ceil(n / B) bricks along an axis.
 *
 * Arrays in one block of memory (AOS, the usual case) are read in one pass:
 * each z plane is reduced once to its 2D brick ranges with element-wise,
 * vectorisable loops, and merged into every brick slab that holds it (only
 * the aprons two parallel tasks share are read twice); other arrays take a
 * per-brick loop. Both give identical results (OnePass off forces the
 * per-brick loop, for comparison).
 *
 * The computation runs in parallel with vtkSMPTools (select the STDThread
 * backend, e.g. VTK_SMP_BACKEND_IN_USE=STDThread; this VTK defaults to
 * Sequential). Both backends give identical results.
 *
 * @sa vtkBrickVertexVolumeMapper
 */
#ifndef vtkBrickRangeBuilder_h
#define vtkBrickRangeBuilder_h

#include "vtkObject.h"
#include "vtkRenderingBrickVertexModule.h" // For export macro

class vtkDataArray;

class VTKRENDERINGBRICKVERTEX_EXPORT vtkBrickRangeBuilder : public vtkObject
{
public:
  static vtkBrickRangeBuilder* New();
  vtkTypeMacro(vtkBrickRangeBuilder, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Edge of a brick in cells (>= 1). Default 8.
   */
  vtkSetClampMacro(BrickSize, int, 1, VTK_INT_MAX);
  vtkGetMacro(BrickSize, int);
  ///@}

  ///@{
  /**
   * Read AOS arrays in one pass over the volume (default on); off: one loop
   * per brick over its points, apron included.
   */
  vtkSetMacro(OnePass, bool);
  vtkGetMacro(OnePass, bool);
  vtkBooleanMacro(OnePass, bool);
  ///@}

  ///@{
  /**
   * Points read beyond every brick face (>= 0). Default 1.
   */
  vtkSetClampMacro(Apron, int, 0, 64);
  vtkGetMacro(Apron, int);
  ///@}

  ///@{
  /**
   * Scalars on cells rather than points (default off).
   */
  vtkSetMacro(CellScalars, bool);
  vtkGetMacro(CellScalars, bool);
  vtkBooleanMacro(CellScalars, bool);
  ///@}

  /**
   * Compute the ranges of `scalars`, the point scalars of a volume with the
   * given point dimensions (x fastest). Returns false (and leaves no result)
   * if the sizes do not match or there is nothing to do.
   */
  bool Build(vtkDataArray* scalars, const int dimensions[3]);

  /**
   * The ranges of the last successful Build(), or nullptr.
   */
  vtkDataArray* GetRanges() { return this->Ranges; }

  /**
   * Number of bricks along each axis of the last successful Build().
   */
  vtkGetVector3Macro(BrickGrid, int);

  /**
   * Number of bricks along each axis for the scalars' dimensions (points, or
   * cells with `cells`) and a brick size.
   */
  static void ComputeBrickGrid(
    const int dimensions[3], int brickSize, int grid[3], bool cells = false);

  /**
   * Index range [first, last] of the values read for brick `b` along an axis
   * with `n` values (brick size `brickSize`, apron `apron`; point or cell
   * scalars).
   */
  static void ComputeBrickPoints(
    int b, int n, int brickSize, int apron, int range[2], bool cells = false);

  /**
   * Wall-clock time of the last Build() in milliseconds.
   */
  vtkGetMacro(LastBuildTime, double);

protected:
  vtkBrickRangeBuilder();
  ~vtkBrickRangeBuilder() override;

  void AllocateRanges(vtkDataArray* ranges, vtkIdType nBricks, int nc);

  int BrickSize = 8;
  int Apron = 1;
  bool CellScalars = false;
  bool OnePass = true;
  int BrickGrid[3] = { 0, 0, 0 };
  double LastBuildTime = 0.0;
  vtkDataArray* Ranges = nullptr;

private:
  vtkBrickRangeBuilder(const vtkBrickRangeBuilder&) = delete;
  void operator=(const vtkBrickRangeBuilder&) = delete;
};

#endif

/**
 * @class   vtkBrickVisibilityCensus
 * @brief   CPU-side count of what a cull leaves: visible bricks, their
 *          boundary faces, and the culled bricks a ray can leap over.
 *
 * Classifies every brick of one grid with vtkBrickClassifier::IsVisible()
 * (the CPU twin of the GPU cull) and counts
 * - the visible bricks,
 * - the boundary faces vtkBrickEntryExitRenderer rasterises (faces of a
 *   visible brick whose neighbour is culled or outside the grid),
 * - the culled bricks inside the bounding box of the visible ones: the only
 *   ones a ray can meet between its entry and its exit, so none means interior
 *   leaping has nothing to leap over (the box is convex);
 * - along each axis, the bricks of every line from its first visible brick to
 *   its last, and the culled ones among them (cavities): the share of a
 *   ray's samples between entry and exit that a leap saves, for rays along
 *   the axes.
 *
 * vtkBrickVertexVolumeMapper runs it before each GPU cull, per candidate
 * brick size, to feed its cost model (vtkBrickCostModel), which chooses the
 * size and whether interior leaping pays.
 * It only informs decisions that keep the image exact either way.
 */
#ifndef vtkBrickVisibilityCensus_h
#define vtkBrickVisibilityCensus_h

#include "vtkObject.h"
#include "vtkRenderingBrickVertexModule.h" // For export macro

class vtkBrickClassifier;
class vtkBrickScalarMapping;
class vtkDataArray;

class VTKRENDERINGBRICKVERTEX_EXPORT vtkBrickVisibilityCensus : public vtkObject
{
public:
  static vtkBrickVisibilityCensus* New();
  vtkTypeMacro(vtkBrickVisibilityCensus, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Count the bricks of `ranges` (one tuple of min/max pairs per brick, x
   * fastest on a `grid`), whose first `components` components (at most 4) go
   * through `mappings` to the classifier's coordinates. Returns false (and
   * counts nothing) on inconsistent input.
   */
  bool Count(vtkDataArray* ranges, const int grid[3], int components,
    vtkBrickScalarMapping* const mappings[], const vtkBrickClassifier* classifier);

  vtkGetMacro(NumberOfBricks, vtkIdType);
  vtkGetMacro(NumberOfVisibleBricks, vtkIdType);
  vtkGetMacro(NumberOfBoundaryFaces, vtkIdType);
  /**
   * Culled bricks inside the bounding box of the visible ones.
   */
  vtkGetMacro(NumberOfEnclosedGaps, vtkIdType);
  ///@{
  /**
   * Bricks on the axis-aligned lines of bricks between a line's first and
   * last visible brick (summed over the three axes), the culled ones among
   * them, and their ratio (0 without visible bricks).
   */
  vtkGetMacro(NumberOfSpannedBricks, vtkIdType);
  vtkGetMacro(NumberOfCavityBricks, vtkIdType);
  double GetCavityFraction();
  ///@}

  /**
   * The visible bricks' bounding box (brick indices, inclusive); empty (min >
   * max) when none is visible.
   */
  vtkGetVector6Macro(VisibleBounds, int);

protected:
  vtkBrickVisibilityCensus();
  ~vtkBrickVisibilityCensus() override;

  vtkIdType NumberOfBricks = 0;
  vtkIdType NumberOfVisibleBricks = 0;
  vtkIdType NumberOfBoundaryFaces = 0;
  vtkIdType NumberOfEnclosedGaps = 0;
  vtkIdType NumberOfSpannedBricks = 0;
  vtkIdType NumberOfCavityBricks = 0;
  int VisibleBounds[6] = { 0, -1, 0, -1, 0, -1 };

private:
  vtkBrickVisibilityCensus(const vtkBrickVisibilityCensus&) = delete;
  void operator=(const vtkBrickVisibilityCensus&) = delete;
};

#endif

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
 *   the axes;
 * - with CountRays(), what rays really cross, for NumberOfRayDirections
 *   directions (the three axes, the six face diagonals and the four body
 *   diagonals, each standing for its opposite too): RaysPerDirection^2
 *   parallel rays, stratified over the volume's silhouette, are traced
 *   through the brick grid, and their length between the first entry into
 *   a visible brick (grown by the entry/exit pass's margin) and the last
 *   exit, the length of the culled bricks between (what a leap skips), the
 *   culled bricks they cross (a leap's hops), the area the
 *   rays that meet a grown visible brick cover and the silhouette's area are
 *   integrated over the silhouette (in cells: voxel lengths times voxel
 *   areas). EstimateRays() blends them for any view direction.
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

#include <vector> // For the classification

class vtkBrickClassifier;
class vtkBrickRayTermination;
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

  /**
   * Forget the last count (nothing counted).
   */
  void Initialize();

  vtkGetMacro(NumberOfBricks, vtkIdType);
  vtkGetMacro(NumberOfVisibleBricks, vtkIdType);
  vtkGetMacro(NumberOfBoundaryFaces, vtkIdType);
  /**
   * Boundary faces whose normal is along `axis` (0, 1, 2).
   */
  vtkIdType GetNumberOfBoundaryFaces(int axis) const;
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

  /**
   * Directions of the ray census and rays per direction (per side).
   */
  static constexpr int NumberOfRayDirections = 13;
  static constexpr int RaysPerDirection = 24;
  static void GetRayDirection(int index, double direction[3]);

  /**
   * Trace the ray census through the classification of the last Count(),
   * for bricks of `brickSize` cells on a volume of `cells` cells per axis
   * (the last brick along an axis may be partial), each visible brick grown
   * by `margin` cells on every side as vtkBrickEntryExitRenderer draws it
   * (its CubeMargin; clamped below the brick size): a ray's samples start
   * where it enters the first grown brick, so rays that pass a visible
   * brick within the margin take samples too, and those in the margin lie
   * in culled bricks (a leap skips them). With a `termination` traced on
   * the same volume, each ray stops where it says VTK ends the ray (early
   * ray termination). Returns false if Count() has not run or the sizes do
   * not match its grid.
   */
  bool CountRays(int brickSize, const int cells[3], double margin = 0.0,
    const vtkBrickRayTermination* termination = nullptr);
  vtkGetMacro(RaysCounted, bool);

  /**
   * What the rays of one direction cross, integrated over the silhouette
   * (see the class description): lengths in cells times areas in cells^2,
   * crossings and areas in cells^2.
   */
  struct RaySums
  {
    double EntryExit = 0.0; // length from the first entry to the last exit
    double Cavity = 0.0;    // of which inside culled bricks
    double Crossings = 0.0; // culled bricks crossed between them
    double Covered = 0.0;   // area of the rays that meet a visible brick
    double Silhouette = 0.0; // area of the volume's silhouette
  };

  ///@{
  /**
   * The sums of direction `index`, and a blend of the directions nearest to
   * `direction` (in index space; the sign does not matter), weighted by
   * |cos|^16. Zero before CountRays().
   */
  RaySums GetRaySums(int index) const;
  RaySums EstimateRays(const double direction[3]) const;
  double GetRayEntryExit(int index) const { return this->GetRaySums(index).EntryExit; }
  double GetRayCavity(int index) const { return this->GetRaySums(index).Cavity; }
  double GetRayCrossings(int index) const { return this->GetRaySums(index).Crossings; }
  double GetRayCovered(int index) const { return this->GetRaySums(index).Covered; }
  double GetRaySilhouette(int index) const { return this->GetRaySums(index).Silhouette; }
  ///@}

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
  vtkIdType BoundaryFaces[3] = { 0, 0, 0 };
  int Grid[3] = { 0, 0, 0 };
  std::vector<unsigned char> Visible; // of the last Count()
  bool RaysCounted = false;
  double Cells[3] = { 0, 0, 0 };
  RaySums Rays[NumberOfRayDirections];

private:
  vtkBrickVisibilityCensus(const vtkBrickVisibilityCensus&) = delete;
  void operator=(const vtkBrickVisibilityCensus&) = delete;
};

#endif

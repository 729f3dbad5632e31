/**
 * @class   vtkBrickRayTermination
 * @brief   Where the census's rays stop taking samples: VTK's early ray
 *          termination, estimated from each brick's bounds of opacity and,
 *          where they differ, from the voxels.
 *
 * VTK's composite ray caster ends a ray once its opacity exceeds 254/255
 * (its transmittance falls below 1/255, an optical depth of ln 255). Behind
 * an opaque surface no configuration takes a sample, so a census that
 * counts every ray to its last exit predicts too many samples, and more so
 * for the configurations whose extra samples lie behind the surface (small
 * bricks, which hug it): the cost model then misjudges sizes on opaque
 * scenes (the tooth: 2.5x the counted samples at 2^3, 1.7x at 32^3).
 *
 * Trace() walks vtkBrickVisibilityCensus's rays (the same rays, through
 * vtkBrickRayWalk) through one brick grid whose bricks each carry a lower
 * bound of their extinction per unit of world length (the smallest
 * -log(1 - a) / unit distance their value range can read from the opacity
 * table, vtkBrickVisibilityTable::GetMinimumExtinction), and records for
 * each ray the t at which that bound's optical depth reaches ln 255: the
 * ray ends there at the latest. The finest bricks give the tightest bound;
 * the end holds for every brick size, since the image (and so where VTK
 * ends the ray) does not depend on it. vtkBrickVisibilityCensus::CountRays()
 * stops each ray there.
 *
 * A bound ends rays late wherever a brick's values span transparent and
 * opaque ones (the surface bricks of an opaque object): the census then
 * counts the samples VTK never takes behind every surface, the same number
 * at every brick size, so many more in proportion for the configurations
 * that take few (small bricks, the leap): on the tooth and the engine's
 * interior 1.6-1.7x the counted samples at 2^3 against 1.3x at 32^3. Given
 * the voxels (Voxels) and an upper bound per brick, the rays step through
 * the voxels themselves inside the bricks whose bounds differ by more than
 * 0.05 of optical depth along the ray's stretch (one value per cell,
 * trilinear at the middle of the ray's segment in it, and that value's
 * extinction from the opacity table, held within the brick's bounds): an
 * estimate of where VTK ends the ray, no longer a bound (the ray ends there
 * at the latest holds only without the voxels). A stretch whose bounds
 * differ by less takes their midpoint (within 0.025 of its depth), and
 * transparent bricks are crossed without a step.
 *
 * An estimate for the cost model only: it never changes an image.
 *
 * @sa vtkBrickVisibilityCensus vtkBrickCostModel
 */
#ifndef vtkBrickRayTermination_h
#define vtkBrickRayTermination_h

#include "vtkObject.h"
#include "vtkRenderingBrickVertexModule.h" // For export macro

#include <vector> // For the ends

class vtkBrickVisibilityTable;
class vtkDataArray;

class VTKRENDERINGBRICKVERTEX_EXPORT vtkBrickRayTermination : public vtkObject
{
public:
  static vtkBrickRayTermination* New();
  vtkTypeMacro(vtkBrickRayTermination, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The optical depth at which VTK ends a ray: ln 255 (opacity above
   * 1 - 1/255).
   */
  static double GetTerminationDepth();

  /**
   * The voxels a trace may step through: `Values`, one component per point
   * (x fastest, cells + 1 points per axis), a value v at table coordinate
   * Scale * v + Shift of `Table`, whose GetExtinction() times PerUnit is its
   * extinction per world length.
   */
  struct Voxels
  {
    vtkDataArray* Values = nullptr;
    const vtkBrickVisibilityTable* Table = nullptr;
    double Scale = 1.0;
    double Shift = 0.0;
    double PerUnit = 1.0;
  };

  /**
   * Trace the census's rays through a grid of bricks of `brickSize` cells
   * on a volume of `cells` cells per axis, `extinction` holding per brick
   * (x fastest) a lower bound of its extinction per world length (>= 0) and
   * optionally, as a second component, an upper bound; `worldPerCell` the
   * world length of a cell along each axis. With `voxels` (and upper
   * bounds), the rays step through the voxels of the bricks whose bounds
   * differ (see the class description). Returns false (and traces nothing)
   * on inconsistent input; voxels that do not match `cells` are not used.
   */
  bool Trace(vtkDataArray* extinction, const int grid[3], int brickSize, const int cells[3],
    const double worldPerCell[3], const Voxels* voxels = nullptr);

  /**
   * Forget the last trace.
   */
  void Initialize();
  vtkGetMacro(Traced, bool);

  /**
   * The t (cells from the volume's centre, as the census measures it) past
   * which ray `ray` (ry * RaysPerDirection + rx) of direction `direction`
   * takes no sample; +inf where it runs to the volume's exit, or before a
   * trace.
   */
  double GetEnd(int direction, int ray) const;

  /**
   * The share of the rays that meet the volume and end before leaving it.
   */
  vtkGetMacro(TerminatedFraction, double);

  /**
   * Whether the last trace stepped through the voxels (an estimate) rather
   * than ending rays on the bricks' bounds alone.
   */
  vtkGetMacro(VoxelsTraced, bool);

protected:
  vtkBrickRayTermination();
  ~vtkBrickRayTermination() override;

  bool Traced = false;
  bool VoxelsTraced = false;
  double TerminatedFraction = 0.0;
  std::vector<double> Ends; // direction-major

private:
  vtkBrickRayTermination(const vtkBrickRayTermination&) = delete;
  void operator=(const vtkBrickRayTermination&) = delete;
};

#endif

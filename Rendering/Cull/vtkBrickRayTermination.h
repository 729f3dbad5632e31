/**
 * @class   vtkBrickRayTermination
 * @brief   Where the census's rays stop taking samples: VTK's early ray
 *          termination, estimated from a lower bound of each brick's opacity.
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
 * An estimate for the cost model only: it never changes an image.
 *
 * @sa vtkBrickVisibilityCensus vtkBrickCostModel
 */
#ifndef vtkBrickRayTermination_h
#define vtkBrickRayTermination_h

#include "vtkObject.h"
#include "vtkRenderingBrickVertexModule.h" // For export macro

#include <vector> // For the ends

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
   * Trace the census's rays through a grid of bricks of `brickSize` cells
   * on a volume of `cells` cells per axis, `extinction` holding one value per
   * brick (x fastest; a lower bound of its extinction per world length, >=
   * 0), `worldPerCell` the world length of a cell along each axis. Returns
   * false (and traces nothing) on inconsistent input.
   */
  bool Trace(vtkDataArray* extinction, const int grid[3], int brickSize, const int cells[3],
    const double worldPerCell[3]);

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

protected:
  vtkBrickRayTermination();
  ~vtkBrickRayTermination() override;

  bool Traced = false;
  double TerminatedFraction = 0.0;
  std::vector<double> Ends; // direction-major

private:
  vtkBrickRayTermination(const vtkBrickRayTermination&) = delete;
  void operator=(const vtkBrickRayTermination&) = delete;
};

#endif

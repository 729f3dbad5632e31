/**
 * @class   vtkBrickCostModel
 * @brief   Predicts what a frame costs at a brick size, from a census of the
 *          cull, and whether interior leaping pays there.
 *
 * The frame cost of skipping at brick edge s, in units of one unshaded ray
 * sample per voxel of ray length (view-independent: every term scales alike
 * with the pixels a voxel covers):
 *
 *   ray casting  = L(s) / d * (w + leap * LeapCost)
 *   entry/exit   = FaceCost * F(s) * s^2
 *   bricks       = BrickCost * V(s)
 *
 * - L(s): voxels between the entries and the exits, s^3 * (spanned bricks
 *   along the three axes / 3), less LeapEfficiency times the cavity bricks
 *   when leaping (vtkBrickVisibilityCensus);
 * - d: the sample distance in voxels; w: the cost of one sample relative to
 *   an unshaded one (SetSampleWeight: gradients cost six more volume reads);
 * - F(s), V(s): boundary faces and visible bricks.
 *
 * The constants were fitted to frame times measured side by side on
 * llvmpipe (see BENCHMARKS.md and the README); all decisions they drive keep
 * the image exact.
 */
#ifndef vtkBrickCostModel_h
#define vtkBrickCostModel_h

#include "vtkObject.h"
#include "vtkRenderingBrickVertexModule.h" // For export macro

class vtkBrickVisibilityCensus;

class VTKRENDERINGBRICKVERTEX_EXPORT vtkBrickCostModel : public vtkObject
{
public:
  static vtkBrickCostModel* New();
  vtkTypeMacro(vtkBrickCostModel, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The weight of a sample that computes a gradient (shading, gradient
   * opacity, 2D transfer functions), measured against an unshaded one.
   */
  static constexpr double GradientSampleWeight = 7.0;

  ///@{
  /**
   * Fitted constants (see the class description): the leap test's cost per
   * sample (0.3 unshaded samples), the share of the cavity bricks a leap
   * saves (0.75), the cost of a voxel^2 of boundary face (8 samples) and of
   * a visible brick (100 samples).
   */
  vtkSetMacro(LeapCost, double);
  vtkGetMacro(LeapCost, double);
  vtkSetMacro(LeapEfficiency, double);
  vtkGetMacro(LeapEfficiency, double);
  vtkSetMacro(FaceCost, double);
  vtkGetMacro(FaceCost, double);
  vtkSetMacro(BrickCost, double);
  vtkGetMacro(BrickCost, double);
  ///@}

  ///@{
  /**
   * The scene's sample: its cost relative to an unshaded one (default 1) and
   * the sample distance in voxels (default 1).
   */
  vtkSetMacro(SampleWeight, double);
  vtkGetMacro(SampleWeight, double);
  vtkSetMacro(SampleDistance, double);
  vtkGetMacro(SampleDistance, double);
  ///@}

  /**
   * Predicted cost of a frame at brick edge `brickSize` given the census of
   * that size, with or without leaping.
   */
  double PredictCost(vtkBrickVisibilityCensus* census, int brickSize, bool leap);

  /**
   * The fraction of the ray-casting cost a leap is predicted to save at this
   * census (negative: it would cost more than it saves).
   */
  double PredictLeapSaving(vtkBrickVisibilityCensus* census);

protected:
  vtkBrickCostModel();
  ~vtkBrickCostModel() override;

  double RayLength(vtkBrickVisibilityCensus* census, int brickSize, bool leap) const;

  double LeapCost = 0.3;
  double LeapEfficiency = 0.75;
  double FaceCost = 8.0;
  double BrickCost = 100.0;
  double SampleWeight = 1.0;
  double SampleDistance = 1.0;

private:
  vtkBrickCostModel(const vtkBrickCostModel&) = delete;
  void operator=(const vtkBrickCostModel&) = delete;
};

#endif

/**
 * @class   vtkBrickClassifier
 * @brief   The per-brick test: can the brick change the image?
 *
 * A brick is described by the range [low_c, high_c] of each scalar component
 * c, in the coordinates VTK's ray caster looks its tables up with
 * (vtkBrickScalarMapping). What makes a brick matter depends on the blend
 * mode (vtkBrickSkippingPolicy decides); the classifier holds one of four
 * rules and up to MaximumNumberOfTests tests, and a brick matters if any test
 * says so:
 * - ANY_OPACITY (composite, additive, isosurface shading): some value in
 *   [low, high] has a non-zero opacity in the test's table;
 * - OPACITY_UP_TO_HIGH (maximum intensity, which keeps the ray's raw
 *   maximum whatever its opacity): some value <= high has a non-zero opacity;
 * - OPACITY_FROM_LOW (minimum intensity): some value >= low does;
 * - VALUE_INTERVALS (average intensity's AverageIPScalarRange, isosurface
 *   values): [low, high] meets the test's interval.
 * Tables are vtkBrickVisibilityTable replicas of VTK's (prefix counts of the
 * non-zero texels, touched-texel rule with a float tolerance); intervals are
 * widened by IntervalTolerance.
 *
 * The same test runs on the GPU (vtkBrickVisibilityTest.glsl); this class
 * packs its data (PackPrefixCounts(), SetUniforms()) and is its CPU twin
 * (IsVisible()).
 */
#ifndef vtkBrickClassifier_h
#define vtkBrickClassifier_h

#include "vtkObject.h"
#include "vtkRenderingBrickVertexModule.h" // For export macro
#include "vtkSmartPointer.h"               // For the tables

#include <vector> // For the tests

class vtkBrickVisibilityTable;
class vtkShaderProgram;

class VTKRENDERINGBRICKVERTEX_EXPORT vtkBrickClassifier : public vtkObject
{
public:
  static vtkBrickClassifier* New();
  vtkTypeMacro(vtkBrickClassifier, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Rules
  {
    ANY_OPACITY = 0,
    OPACITY_UP_TO_HIGH = 1,
    OPACITY_FROM_LOW = 2,
    VALUE_INTERVALS = 3
  };

  static constexpr int MaximumNumberOfTests = 8;

  /**
   * Widening of value intervals, in table coordinates.
   */
  static constexpr double IntervalTolerance = 1e-5;

  /**
   * Start over with a rule and no tests.
   */
  void Reset(int rule);
  int GetRule() const { return this->Rule; }

  /**
   * Add a test on `component` with an opacity table (opacity rules). Returns
   * false if there are already MaximumNumberOfTests tests.
   */
  bool AddTableTest(int component, vtkBrickVisibilityTable* table);

  /**
   * Add a test on `component` with a value interval (VALUE_INTERVALS).
   */
  bool AddIntervalTest(int component, double low, double high);

  int GetNumberOfTests() const { return static_cast<int>(this->Tests.size()); }

  /**
   * CPU twin of the GPU test, for 4-component low/high arrays.
   */
  bool IsVisible(const double low[4], const double high[4]) const;

  /**
   * The prefix counts of the tests' tables as rows of one texture (width =
   * the widest table); empty for VALUE_INTERVALS.
   */
  void PackPrefixCounts(std::vector<float>& texels, int& width, int& rows) const;

  /**
   * Set the uniforms of vtkBrickVisibilityTest.glsl (the prefix texture is
   * bound by the caller on `prefixUnit`).
   */
  void SetUniforms(vtkShaderProgram* program, int prefixUnit) const;

  /**
   * Changes whenever the rule or a test changes (to re-cull).
   */
  vtkMTimeType GetMTime() override;

protected:
  vtkBrickClassifier();
  ~vtkBrickClassifier() override;

  struct Test
  {
    int Component = 0;
    vtkSmartPointer<vtkBrickVisibilityTable> Table;
    double Interval[2] = { 0.0, 0.0 };
  };
  int Rule = ANY_OPACITY;
  std::vector<Test> Tests;

private:
  vtkBrickClassifier(const vtkBrickClassifier&) = delete;
  void operator=(const vtkBrickClassifier&) = delete;
};

#endif

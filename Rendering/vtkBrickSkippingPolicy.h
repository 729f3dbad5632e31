/**
 * @class   vtkBrickSkippingPolicy
 * @brief   Decides, for one frame, whether skipping is exact and how: the
 *          brick rule, the tests and what an empty ray becomes.
 *
 * "Exact" means equal to what VTK 9.2's ray caster does, quirks included. Per
 * blend mode (see the README's matrix):
 * - composite, isosurface: a sample with zero opacity adds nothing, and a ray
 *   without one is transparent (discarded). Composite keeps bricks with some
 *   non-zero opacity in their range; isosurface keeps bricks whose range
 *   holds a contour value (normalised by component 0's range, as VTK does).
 * - additive: as composite, but VTK writes an opaque pixel for every ray, so
 *   an empty ray takes one (transparent) sample instead of being discarded.
 * - maximum intensity: VTK keeps a ray's raw maximum whatever its opacity, so
 *   a brick matters if any value up to its maximum has a non-zero opacity.
 * - minimum intensity: the mirror image (values from its minimum up); with
 *   independent components VTK 9.2 actually keeps the maximum, so the
 *   maximum-intensity rule applies there.
 * - average intensity: every sample inside AverageIPScalarRange counts,
 *   whatever its opacity, so a brick matters if its range meets that range;
 *   with independent components empty rays are opaque (one sample).
 *   With gradient opacity or a 2D transfer function, VTK colours the pixel
 *   with the gradient at the ray's last position, so rays keep VTK's end
 *   (KeepRayEnd); only their start moves.
 * - slice: no rule; falls back.
 * Components: one, independent (each component's own table; a brick matters
 * if any component's does), dependent two (the second component drives
 * opacity) and dependent four (the fourth, unscaled); dependent three
 * components and dependent multi-component MIP/MinIP fall back. 2D transfer
 * functions use the maximum over the gradient axis of each scalar column.
 *
 * Independent components with gradient opacity on the first component but
 * not on every other fall back (VTK 9.2 samples tables it never filled), and
 * so do scenes whose textures would not fit the texture units.
 * Isosurfaces with cropping fall back: VTK finds a ray's first contour
 * interval at its first sample, and when that one is cropped it starts from
 * the lowest interval, drawing surfaces where the ray leaves the cropped
 * region. Ranges whose float scale or bias is not finite (beyond float's
 * range) fall back too: VTK's table coordinates are then degenerate.
 *
 * Anything not handled exactly gives a fallback reason and the superclass
 * renders. The decision also yields a key: the cull re-runs only when it
 * changes.
 */
#ifndef vtkBrickSkippingPolicy_h
#define vtkBrickSkippingPolicy_h

#include "vtkObject.h"
#include "vtkRenderingBrickVertexModule.h" // For export macro

#include <string> // For reasons and keys
#include <vector> // For the tests

class vtkDataArray;
class vtkImageData;
class vtkObject;
class vtkOpenGLGPUVolumeRayCastMapper;
class vtkPiecewiseFunction;
class vtkRenderer;
class vtkVolume;

class VTKRENDERINGBRICKVERTEX_EXPORT vtkBrickSkippingPolicy : public vtkObject
{
public:
  static vtkBrickSkippingPolicy* New();
  vtkTypeMacro(vtkBrickSkippingPolicy, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * What an empty ray (no brick that matters on it) becomes.
   */
  enum EmptyRays
  {
    DISCARD = 0,    // transparent: not ray cast at all
    ONE_SAMPLE = 1, // one sample at the ray start (VTK writes an opaque pixel)
  };

  /**
   * One test of the classifier (vtkBrickClassifier), in terms of VTK objects.
   */
  struct Test
  {
    int Component = 0;                      // scalar component tested
    vtkPiecewiseFunction* Opacity = nullptr; // 1D opacity function, or
    vtkImageData* Transfer2D = nullptr;      // 2D transfer function, or
    double Interval[2] = { 0.0, 0.0 };      // value interval (table coordinates)
    double TableRange[2] = { 0.0, 1.0 };    // range of the 1D table
  };

  /**
   * Texture units this mapper adds to VTK's ray caster: entry and exit
   * depths, brick occupancy.
   */
  static constexpr int ExtraTextureUnits = 3;

  struct Decision
  {
    std::string Reason; // non-empty: fall back to the superclass, and why
    int Rule = 0;       // vtkBrickClassifier::Rules
    int EmptyRays = DISCARD;
    bool Linear = true; // table filtering
    int NumberOfComponents = 1;
    bool ScaledComponents = true; // VTK applies scale/bias in the shader
    bool CellScalars = false;
    // The ray must end where VTK ends it (no early exit, no leap): VTK's
    // maximum and minimum intensity colour the pixel at the ray's last
    // position (gradient opacity, 2D transfer functions read the gradient
    // there).
    bool KeepRayEnd = false;
    std::vector<Test> Tests;
    std::vector<vtkObject*> Observed; // transfer functions the cull depends on
    std::string Key;                  // changes iff the cull must re-run
  };

  /**
   * Decide for the frame about to be rendered. `input` is the mapper's
   * transformed input and `scalars` the scalars it renders; `ranges` the
   * finite range of each component (as VTK computes it).
   */
  Decision Decide(vtkRenderer* ren, vtkVolume* vol, vtkOpenGLGPUVolumeRayCastMapper* mapper,
    vtkImageData* input, vtkDataArray* scalars, int cellFlag, const double (*ranges)[2]);

protected:
  vtkBrickSkippingPolicy();
  ~vtkBrickSkippingPolicy() override;

  std::string CheckScene(vtkRenderer* ren, vtkVolume* vol, vtkOpenGLGPUVolumeRayCastMapper* mapper,
    vtkImageData* input, vtkDataArray* scalars);
  void AddOpacityTests(Decision& d, vtkVolume* vol, vtkOpenGLGPUVolumeRayCastMapper* mapper,
    const double (*ranges)[2]);

  /**
   * Whether VTK's textures and this mapper's (ExtraTextureUnits) fit the
   * window's texture units, and VTK binds every table it samples; else the
   * reason to fall back.
   */
  std::string CheckTextureUnits(
    vtkRenderer* ren, vtkVolume* vol, vtkOpenGLGPUVolumeRayCastMapper* mapper, int nc);

  /**
   * Texture units vtkOpenGLGPUVolumeRayCastMapper 9.2 activates for one
   * input with nc components.
   */
  static int CountSuperclassTextures(vtkVolume* vol, vtkOpenGLGPUVolumeRayCastMapper* mapper, int nc);

private:
  vtkBrickSkippingPolicy(const vtkBrickSkippingPolicy&) = delete;
  void operator=(const vtkBrickSkippingPolicy&) = delete;
};

#endif

/**
 * @class   vtkBrickScalarMapping
 * @brief   Maps data values to the coordinate VTK's ray caster looks its
 *          transfer-function tables up with.
 *
 * In VTK 9.2 the volume texture returns v_gl for a data value x, depending on
 * the texture format vtkVolumeTexture picks: x/255 (unsigned char, GL_R8),
 * max(x/127, -1) (signed char, GL_R8_SNORM), x/65535 (unsigned short),
 * max(x/32767, -1) (short), x itself (float), and for the "large" types (int,
 * unsigned int, long, long long, double) the float x*Scale + Bias computed on
 * the CPU at upload. The shader then computes t = v_gl * in_volume_scale +
 * in_volume_bias with vtkVolumeTexture::GetScaleAndBias of the component's
 * scalar range (scale 1, bias 0 for the large types, already applied). This
 * class reproduces t(x); it is monotonically increasing, so a brick's range
 * [min, max] maps to [t(min), t(max)].
 *
 * The GPU evaluates t in float (with or without fused multiply-adds) after
 * filtering the texture, so for classification MapLow() and MapHigh() widen
 * t by a bound on that rounding: a few float ulps of |v_gl * scale|, |bias|
 * and |t|, which matters when the data lie far from zero relative to their
 * range (large |bias|). Multi-component large types are uploaded by VTK 9.2
 * with an unsized internal format (GL_RG, GL_RGB, GL_RGBA), which a driver
 * may store with 8 bits per channel: there the bound is one 8-bit level.
 * Both stay finite (clamped to +-FiniteLimit), so that +-Inf values and
 * huge ones clamp to the table's ends as VTK's ClampToEdge lookups do.
 */
#ifndef vtkBrickScalarMapping_h
#define vtkBrickScalarMapping_h

#include "vtkObject.h"
#include "vtkRenderingBrickVertexModule.h" // For export macro

class VTKRENDERINGBRICKVERTEX_EXPORT vtkBrickScalarMapping : public vtkObject
{
public:
  static vtkBrickScalarMapping* New();
  vtkTypeMacro(vtkBrickScalarMapping, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Set up the mapping of one component: the array's VTK scalar type, the
   * component's finite range as VTK computes it (vtkDataArray::GetFiniteRange)
   * and whether VTK applies the texture's scale and bias in the shader (not
   * for dependent 3- and 4-component data), and the array's number of
   * components. Returns false for types VTK's mapper rejects (char, bit, id,
   * string) and for ranges whose float scale or bias is not finite (see
   * ScaleIsFinite()).
   */
  bool Configure(int scalarType, const double finiteRange[2], bool shaderScaled = true,
    int numberOfComponents = 1);

  /**
   * The table coordinate of data value x (as computed exactly; the GPU's
   * float evaluation may differ by GetRoundingBound(x)).
   */
  double Map(double x) const;

  ///@{
  /**
   * Conservative table coordinates for a brick's lowest and highest value:
   * Map(x) widened by the GPU's rounding bound, clamped to +-FiniteLimit
   * (NaN maps to the limit on the side that keeps the brick visible).
   */
  double MapLow(double x) const;
  double MapHigh(double x) const;
  ///@}

  /**
   * A bound on |t_GPU(x) - Map(x)|.
   */
  double GetRoundingBound(double x) const;

  /**
   * Largest magnitude of a mapped coordinate: far beyond any table's end,
   * and finite in float after multiplication by a table width.
   */
  static constexpr double FiniteLimit = 1e30;

  /**
   * x rounded to float, as VTK stores ranges, scales and biases. Kept out of
   * line of the caller's arithmetic: GCC 12's SLP vectoriser at -O2 has been
   * seen to drop a pair of (double)(float) round trips stored side by side,
   * which made ranges keep their double values.
   */
  static double RoundToFloat(double x);

  /**
   * The component range as vtkVolumeTexture stores it (rounded to float).
   */
  vtkGetVector2Macro(ScalarRange, double);

  /**
   * Whether VTK uploads this type as floats converted on the CPU.
   */
  vtkGetMacro(LargeType, bool);

  ///@{
  /**
   * VTK's in_volume_scale and in_volume_bias for this component (1 and 0
   * where the shader does not scale), for GPU code that repeats VTK's float
   * computation of t from the texture value.
   */
  vtkGetMacro(ShaderScale, float);
  vtkGetMacro(ShaderBias, float);
  ///@}

  /**
   * Whether VTK's float scale and bias for this range are finite and non-zero
   * (for shader-scaled types also not subnormal, which a GPU may flush to
   * zero). When not, VTK's table coordinates are degenerate (NaN, or the same
   * for every value) and no classification can follow them.
   */
  static bool ScaleIsFinite(int scalarType, const double finiteRange[2], bool shaderScaled);

protected:
  vtkBrickScalarMapping();
  ~vtkBrickScalarMapping() override;

  /**
   * What the volume texture returns for x (v_gl).
   */
  double TextureValue(double x) const;

  int ScalarType = 0;
  bool LargeType = false;
  bool QuantisedUpload = false; // multi-component large types (unsized GL format)
  double ScalarRange[2] = { 0.0, 1.0 };
  float ShaderScale = 1.0f; // in_volume_scale
  float ShaderBias = 0.0f;  // in_volume_bias
  float UploadScale = 1.0f; // large types: applied on the CPU before upload
  float UploadBias = 0.0f;

private:
  vtkBrickScalarMapping(const vtkBrickScalarMapping&) = delete;
  void operator=(const vtkBrickScalarMapping&) = delete;
};

#endif

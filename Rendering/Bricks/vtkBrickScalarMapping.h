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
   * for dependent 3- and 4-component data). Returns false for types VTK's
   * mapper rejects (char, bit, id, string).
   */
  bool Configure(int scalarType, const double finiteRange[2], bool shaderScaled = true);

  /**
   * The table coordinate of data value x.
   */
  double Map(double x) const;

  /**
   * The component range as vtkVolumeTexture stores it (rounded to float).
   */
  vtkGetVector2Macro(ScalarRange, double);

  /**
   * Whether VTK uploads this type as floats converted on the CPU.
   */
  vtkGetMacro(LargeType, bool);

protected:
  vtkBrickScalarMapping();
  ~vtkBrickScalarMapping() override;

  int ScalarType = 0;
  bool LargeType = false;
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

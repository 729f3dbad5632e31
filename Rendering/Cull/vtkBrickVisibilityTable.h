/**
 * @class   vtkBrickVisibilityTable
 * @brief   Which scalar ranges can produce non-zero opacity, exactly as VTK's
 *          GPU ray caster looks opacity up.
 *
 * VTK's ray caster (9.2) classifies a sample by looking up its opacity table:
 * a W x 1 texture filled by vtkPiecewiseFunction::GetTable(r0, r1, W), read at
 * the texture coordinate t = v * scale + bias, where v is the value the volume
 * texture returns (e.g. v = x/255 for unsigned char) and scale/bias map the
 * data's scalar range to [0, 1] (vtkVolumeTexture::GetScaleAndBias). The
 * table's range [r0, r1] is the data range, or the function's own range with
 * ScalarOpacityRangeType NATIVE, while t stays normalised by the data range.
 * W = max(1024, next power of two of the function's ideal sample count),
 * capped by the maximum texture size. Filtering is linear or nearest, like the
 * volume property's interpolation.
 *
 * This class rebuilds that same table on the CPU, marks its non-zero texels
 * and keeps their inclusive prefix count, so that "can any value in
 * [t_lo, t_hi] have non-zero opacity?" is an O(1) test: the texels a lookup in
 * [t_lo, t_hi] can touch are floor(t_lo*W - 0.5) .. ceil(t_hi*W - 0.5) with
 * linear filtering (clamped to the table), floor(t_lo*W) .. floor(t_hi*W) with
 * nearest, widened by TexelTolerance to absorb float rounding differences
 * between this computation and the GPU's. Zero is the only opacity the
 * classification can rely on: VTK's opacity-correction of the table keeps zero
 * at zero and positive values positive (or, at absurd unit distances, rounds
 * them to zero, which this table then conservatively still counts).
 *
 * The same test runs on the GPU (vtkBrickCuller) from the uploaded prefix
 * counts; IsRangeVisible() is its CPU twin.
 *
 * @sa vtkBrickCuller vtkBrickVertexVolumeMapper
 */
#ifndef vtkBrickVisibilityTable_h
#define vtkBrickVisibilityTable_h

#include "vtkObject.h"
#include "vtkRenderingBrickVertexModule.h" // For export macro

#include <vector> // For the prefix counts

class vtkDataArray;
class vtkImageData;
class vtkPiecewiseFunction;

class VTKRENDERINGBRICKVERTEX_EXPORT vtkBrickVisibilityTable : public vtkObject
{
public:
  static vtkBrickVisibilityTable* New();
  vtkTypeMacro(vtkBrickVisibilityTable, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Widening of the touched-texel range, in texels: 1/128 texel (texture
   * units may place coordinates in fixed point with 8 bits of sub-texel
   * precision) plus a few float ulps of t*W (the rule itself runs in float on
   * the GPU). It only ever keeps a brick more.
   */
  static double TexelTolerance(int width) { return 1.0 / 128.0 + 2.5e-7 * width; }

  /**
   * Rebuild the table for an opacity function as VTK's ray caster would see
   * it: `tableRange` is the range VTK gives the table (the component's scalar
   * range as vtkVolumeTexture stores it, in float, or the function's own
   * range with ScalarOpacityRangeType NATIVE), `linear` the interpolation,
   * and `maxTextureSize` caps the width. Returns false for an empty function
   * (VTK would add default points to it).
   */
  bool Build(
    vtkPiecewiseFunction* opacity, const double tableRange[2], bool linear, int maxTextureSize);

  /**
   * Rebuild the table for a 2D transfer function (scalar along x, gradient
   * magnitude along y, RGBA float) as VTK's ray caster sees it: resampled by
   * vtkImageResize to W x H = max(1024, next power of two) of its dimensions
   * when they differ, looked up at x = t. A column is non-zero if any of its
   * texels has a non-zero alpha (the gradient axis is not culled on).
   */
  bool Build2D(vtkImageData* transfer2D, bool linear, int maxTextureSize);

  /**
   * Can a lookup anywhere in [tLow, tHigh] (table coordinates) return a
   * non-zero opacity?
   */
  bool IsRangeVisible(double tLow, double tHigh) const;

  /**
   * Same rule, returning the touched texel range [first, last].
   */
  void GetTouchedTexels(double tLow, double tHigh, int texels[2]) const;

  /**
   * The opacity VTK's ray caster can read from a lookup in [tLow, tHigh]
   * (the touched texels above), as the largest extinction -log(1 - a) of
   * those texels, split the way VTK's composite opacity correction treats
   * them (1 - (1 - a)^f for a > 0.0001, a itself below): `corrected` over the
   * texels VTK corrects (multiply by f = sample distance / unit distance),
   * `uncorrected` over the others. A sample there then has an extinction of
   * at most max(f * corrected, uncorrected). +inf for an opacity of 1 or
   * NaN; 0 and 0 where the range is invisible. Only after Build() (1D
   * tables); a 2D table returns +inf.
   */
  void GetMaximumExtinction(double tLow, double tHigh, double& corrected, double& uncorrected) const;

  /**
   * The smallest extinction -log(1 - a) of the texels a lookup in
   * [tLow, tHigh] touches (a at most 0.9999; before VTK's opacity
   * correction, so per unit distance; 0 for the texels at most 0.0001,
   * which VTK does not correct): a lower bound of the extinction of any
   * sample there (linear filtering blends two touched texels). 0 where the
   * range is invisible, before Build(), and for 2D tables.
   */
  double GetMinimumExtinction(double tLow, double tHigh) const;

  /**
   * GetMinimumExtinction() and the `corrected` bound of
   * GetMaximumExtinction() at once (one look-up of the touched texels).
   */
  void GetExtinctionBounds(double tLow, double tHigh, double& lowest, double& corrected) const;

  /**
   * The extinction -log(1 - a) of one lookup at table coordinate t, filtered
   * as VTK's lookup (linear: between the texels at t * W - 0.5; nearest:
   * the texel at t * W; clamped to the table), from the texels'
   * extinctions of GetMinimumExtinction() (0 for the texels at most 0.0001,
   * a at most 0.9999): an estimate, not a bound (VTK filters the opacities,
   * not their logarithms). 0 before Build() and for 2D tables.
   */
  double GetExtinction(double t) const;

  /**
   * Table width W, range [r0, r1] and filtering of the last Build().
   */
  int GetWidth() const { return this->Width; }
  const double* GetTableRange() const { return this->TableRange; }
  bool GetLinear() const { return this->Linear; }

  /**
   * Number of non-zero texels in [0, i], i = 0 .. W-1 (as floats, to upload).
   */
  const std::vector<float>& GetPrefixCounts() const { return this->Prefix; }

  /**
   * Number of non-zero texels in the whole table.
   */
  int GetNumberOfNonZeroTexels() const;

  /**
   * The width VTK 9.2 gives an opacity table for `opacity` over `range`.
   */
  static int ComputeTableWidth(vtkPiecewiseFunction* opacity, const double range[2],
    int maxTextureSize);

  /**
   * VTK 9.2's texture width for an ideal width (next power of two, at least
   * 1024, capped by the maximum texture size).
   */
  static int SupportedWidth(int idealWidth, int maxTextureSize);

protected:
  vtkBrickVisibilityTable();
  ~vtkBrickVisibilityTable() override;

  int Width = 0;
  double TableRange[2] = { 0.0, 1.0 };
  bool Linear = true;
  std::vector<float> Prefix;
  // Range-maximum tables (level k: max over [i, i + 2^k)) of the texels'
  // extinctions, corrected and uncorrected (GetMaximumExtinction).
  std::vector<std::vector<float>> CorrectedMax;
  std::vector<std::vector<float>> UncorrectedMax;
  // Range-minimum table of the texels' extinctions (GetMinimumExtinction).
  std::vector<std::vector<float>> ExtinctionMin;

  void SetPrefixFromNonZero(const std::vector<bool>& nonZero);

private:
  vtkBrickVisibilityTable(const vtkBrickVisibilityTable&) = delete;
  void operator=(const vtkBrickVisibilityTable&) = delete;
};

#endif

// TransferFunctionWindow: the viewer's opacity model, a window on the data
// range that the keys move, widen and narrow, in one of a few shapes.
//
// Outside the window the opacity is exactly 0, so every edit changes which
// bricks the mapper culls (it re-culls on the next frame). The colours span
// the window too, so that editing is visible in both.
//
// Shapes (lower/upper = centre -/+ width/2):
//   ramp  0 at lower, rising linearly to the peak at upper, the peak above
//   tent  0 at lower and upper, the peak at the centre (a band)
//   box   the peak from lower to upper with short linear edges (5 % of width)
#ifndef bvviewer_TransferFunctionWindow_h
#define bvviewer_TransferFunctionWindow_h

#include <string>
#include <vector>

class vtkColorTransferFunction;
class vtkPiecewiseFunction;

namespace bvviewer
{

class TransferFunctionWindow
{
public:
  enum class Shape
  {
    Ramp,
    Tent,
    Box
  };

  struct ColorPoint
  {
    double Position; // 0 at the window's lower end, 1 at its upper end
    double RGB[3];
  };

  struct Preset
  {
    std::string Name;
    Shape WindowShape;
    double Centre; // fractions of the data range
    double Width;
    double PeakOpacity;
    std::vector<ColorPoint> Colors;
    std::string Description;
  };

  /// The presets, in the order `next` cycles through them. The first is the
  /// default ("metal": the sparse interior of the generated engine).
  static const std::vector<Preset>& Presets();

  /// The data range the window lives on (lower < upper; equal values are
  /// widened by one). Resets the window to the current preset's.
  void SetDataRange(double lower, double upper);
  const double* GetDataRange() const { return this->DataRange; }

  /// Select a preset by name, or "next"/"previous"; resets the window.
  bool SetPreset(const std::string& name);
  const Preset& GetPreset() const { return Presets()[this->PresetIndex]; }

  ///@{
  /// Edits. Move shifts the centre by `fraction` of the data range; Widen
  /// multiplies the width by (1 + fraction), Narrow divides it by that.
  /// The centre stays within the data range and the width within
  /// [range/500, 2*range].
  void Move(double fraction);
  void Widen(double fraction);
  void Narrow(double fraction);
  void SetWindow(double centre, double width); // data values
  ///@}

  double GetCentre() const { return this->Centre; }
  double GetWidth() const { return this->Width; }
  double GetLower() const { return this->Centre - 0.5 * this->Width; }
  double GetUpper() const { return this->Centre + 0.5 * this->Width; }

  /// Write the opacity and colour functions (replacing their points).
  void Apply(vtkPiecewiseFunction* opacity, vtkColorTransferFunction* color) const;

  /// "metal [178.5, 229.5]".
  std::string Describe() const;

private:
  void Clamp();

  double DataRange[2] = { 0.0, 255.0 };
  size_t PresetIndex = 0;
  double Centre = 204.0;
  double Width = 51.0;
};

} // namespace bvviewer

#endif

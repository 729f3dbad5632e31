// TransferFunctionWindow: the viewer's opacity model, a window on the data
// range that the keys move, widen and narrow, in one of a few shapes.
//
// Outside the window the opacity is exactly 0, so every edit changes which
// bricks the mapper culls (it re-culls on the next frame). The colours span
// the window too, so that editing is visible in both.
//
// Shapes (lower/upper = centre -/+ width/2):
//   ramp     0 at lower, rising linearly to the peak at upper, the peak above
//   tent     0 at lower and upper, the peak at the centre (a band)
//   box      the peak from lower to upper with short linear edges (5 % of width)
//   classes  two levels: 0 at lower, the soft opacity from a quarter of the
//            soft part on, then a ramp over the last 1/11 of the window to the
//            peak, the peak above (background, soft and dense material)
//
// The default preset, "auto", is a classes window made from the data
// (SetAutomatic: VolumeClassifier's background and dense thresholds, a soft
// opacity for the volume's size); the others are fractions of the range.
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
    Box,
    Classes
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
    double Centre; // fractions of the data range (auto: from SetAutomatic)
    double Width;
    double PeakOpacity;
    std::vector<ColorPoint> Colors;
    std::string Description;
  };

  /// The presets, in the order `next` cycles through them. The first is the
  /// default ("auto": from the data's histogram).
  static const std::vector<Preset>& Presets();

  /// Where the soft part of a classes window ends (a fraction of its width).
  static constexpr double ClassesSplit = 1.0 / 1.1;

  /// The "auto" window: opacity 0 up to `background`, `softOpacity` in the
  /// soft material up to `dense`, the peak from just above `dense` on
  /// (values; dense > background). Selects "auto" again if it is current.
  void SetAutomatic(double background, double dense, double softOpacity);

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

  /// The opacity below which a value counts as faint when the viewer frames
  /// what is visible: half the soft opacity of a classes window, a quarter of
  /// the peak otherwise.
  double GetSignificantOpacity() const;

  /// e.g. "metal [178.5, 229.5]".
  std::string Describe() const;

private:
  void Clamp();

  double DataRange[2] = { 0.0, 255.0 };
  size_t PresetIndex = 0;
  double Centre = 204.0;
  double Width = 51.0;
  // The auto window (data values) once SetAutomatic ran, else fractions.
  bool HasAutomatic = false;
  double AutomaticLower = 0.0;
  double AutomaticUpper = 0.0;
  double SoftOpacity = 0.05;
};

} // namespace bvviewer

#endif

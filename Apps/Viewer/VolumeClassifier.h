// VolumeClassifier: what the viewer's default transfer function ("auto") is
// made from: the volume's histogram split into background, soft material
// and dense material.
//
// On a histogram of the first component (256 bins over the finite range; one
// bin per value for integers with fewer values):
//   background / object: Otsu's threshold over the whole histogram. Where the
//     background holds most voxels (sparse scans: the stag beetle, the
//     bonsai) that threshold can fall inside the object's main mode; then it
//     moves down to where that mode rises (half-way from the valley below it
//     to its peak). The mode is the histogram's most prominent peak above the
//     background peak, taken only when its valley is below half its height.
//   soft / dense: Otsu's threshold over the histogram above the background.
// In the shared CT and MRI scans these are air / skin, fat and muscle /
// bone (ct_chest: 535 and 1361 in HU + 1000), background / head / brighter
// tissue (mri_head), air / dentin / enamel (tooth).
#ifndef bvviewer_VolumeClassifier_h
#define bvviewer_VolumeClassifier_h

#include <string>
#include <vector>

class vtkDataArray;

namespace bvviewer
{

struct VolumeClasses
{
  bool Valid = false;      // false: no finite values, or only one
  double Range[2] = { 0.0, 0.0 }; // finite range of the first component
  double Background = 0.0; // the background ends here: opacity 0 at and below
  double Dense = 0.0;      // the dense material starts here (> Background)
  std::string How;         // how Background was found ("otsu", "mode rise")
};

class VolumeClassifier
{
public:
  /// Classify the first component of `scalars`.
  static VolumeClasses Classify(vtkDataArray* scalars);

  ///@{
  /// The steps, on a histogram (exposed for the unit tests).
  /// Otsu's threshold over bins [first, last): the first bin of the upper
  /// class (first < t < last; first + 1 when the bins hold fewer than two
  /// values).
  static int Otsu(const std::vector<double>& histogram, int first, int last);
  /// The background/object threshold bin (see above); `how` says which rule.
  static int BackgroundThreshold(const std::vector<double>& histogram, std::string* how = nullptr);
  ///@}
};

} // namespace bvviewer

#endif

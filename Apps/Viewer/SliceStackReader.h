// SliceStackReader: a volume from 2-D images, read with OpenImageIO.
//
// Either one multi-page file (a TIFF stack: one page, i.e. OpenImageIO
// subimage, per slice; or a file OpenImageIO reads as a volume), or a folder of
// slice images (TIFF, PNG, JPEG, ...) in natural name order (slice2 before
// slice10). Every slice must have the same size and pixel type. The voxel type
// is the images' (8/16/32-bit integers, half -> float, float, double). One- and
// two-channel images give their first channel; colour images their Rec. 709
// luminance in the same type.
//
// Orientation follows vtkImageReader2 and VTK's PNG and JPEG readers: the
// first row of a slice (the top of the picture) is the highest y, so slices
// show upright; slice 0 is z = 0. (vtkTIFFReader keeps the first row at y = 0
// instead.) Spacing 1 and origin 0 (the viewer's --spacing and --origin set
// them).
#ifndef bvviewer_SliceStackReader_h
#define bvviewer_SliceStackReader_h

#include <string>
#include <vector>

class vtkImageData;

namespace bvviewer
{

class SliceStackReader
{
public:
  /// A multi-page image file.
  static bool ReadFile(const std::string& path, vtkImageData* output, std::string& error);

  /// A folder of slice images.
  static bool ReadFolder(const std::string& folder, vtkImageData* output, std::string& error);

  /// The slice images of `folder`, in natural name order.
  static std::vector<std::string> ListSlices(const std::string& folder);

  /// Whether `path` has the extension of an image format slices may come in.
  static bool IsSliceImage(const std::string& path);

  /// Natural order: digit runs compare as numbers ("s2" < "s10").
  static bool NaturalLess(const std::string& a, const std::string& b);
};

} // namespace bvviewer

#endif

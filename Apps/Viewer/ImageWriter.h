// ImageWriter: screenshots, written with OpenImageIO.
//
// The colour buffer is 8-bit (VTK renders into an RGBA8 framebuffer), so a
// screenshot of it is PNG or TIFF; EXR is refused there rather than storing
// 8-bit values as floats. Float data (the entry/exit positions read back from
// the mapper) is written as EXR (or float TIFF).
//
// Pixel rows are passed bottom to top (OpenGL's order) and written top to
// bottom.
#ifndef bvviewer_ImageWriter_h
#define bvviewer_ImageWriter_h

#include <string>
#include <vector>

namespace bvviewer
{

class ImageWriter
{
public:
  /// The lower-case extension of `path` (".png").
  static std::string Extension(const std::string& path);

  /// Whether `path` names a format for 8-bit screenshots (.png .tif .tiff).
  static bool IsEightBitFormat(const std::string& path);

  /// Write 8-bit RGB (`width` * `height` * 3 bytes, rows bottom to top).
  static bool WriteRGB(const std::string& path, int width, int height,
    const unsigned char* rgb, std::string& error);

  /// Write float pixels with named channels (rows bottom to top); .exr or
  /// .tif/.tiff.
  static bool WriteFloat(const std::string& path, int width, int height,
    const std::vector<std::string>& channels, const float* pixels, std::string& error);
};

} // namespace bvviewer

#endif

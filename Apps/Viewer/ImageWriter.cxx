#include "ImageWriter.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>

namespace bvviewer
{

namespace
{
bool Write(const std::string& path, OIIO::ImageSpec spec, const void* bottomUp, std::string& error)
{
  auto out = OIIO::ImageOutput::create(path);
  if (!out)
  {
    error = "cannot write '" + path + "': " + OIIO::geterror();
    return false;
  }
  // Flip to rows top to bottom.
  const size_t row = spec.scanline_bytes();
  std::vector<unsigned char> topDown(row * spec.height);
  const auto* src = static_cast<const unsigned char*>(bottomUp);
  for (int y = 0; y < spec.height; ++y)
  {
    std::memcpy(&topDown[row * y], src + row * (spec.height - 1 - y), row);
  }
  spec.attribute("Software", "brickvertex-viewer");
  if (!out->open(path, spec) || !out->write_image(spec.format, topDown.data()) || !out->close())
  {
    error = "cannot write '" + path + "': " + out->geterror();
    return false;
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
std::string ImageWriter::Extension(const std::string& path)
{
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(
    ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

//------------------------------------------------------------------------------
bool ImageWriter::IsEightBitFormat(const std::string& path)
{
  const std::string ext = Extension(path);
  return ext == ".png" || ext == ".tif" || ext == ".tiff";
}

//------------------------------------------------------------------------------
bool ImageWriter::WriteRGB(
  const std::string& path, int width, int height, const unsigned char* rgb, std::string& error)
{
  if (Extension(path) == ".exr")
  {
    error = "'" + path +
      "': EXR holds floats, and the framebuffer is 8-bit; write .png or .tif "
      "(EXR is written from the entry/exit view's float read-back)";
    return false;
  }
  if (!IsEightBitFormat(path))
  {
    error = "'" + path + "': screenshots are .png, .tif or .tiff";
    return false;
  }
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  return Write(path, spec, rgb, error);
}

//------------------------------------------------------------------------------
bool ImageWriter::WriteFloat(const std::string& path, int width, int height,
  const std::vector<std::string>& channels, const float* pixels, std::string& error)
{
  const std::string ext = Extension(path);
  if (ext != ".exr" && ext != ".tif" && ext != ".tiff")
  {
    error = "'" + path + "': float images are .exr, .tif or .tiff";
    return false;
  }
  OIIO::ImageSpec spec(width, height, static_cast<int>(channels.size()), OIIO::TypeDesc::FLOAT);
  spec.channelnames = channels;
  const auto alpha = std::find(channels.begin(), channels.end(), "A");
  spec.alpha_channel = alpha == channels.end() ? -1 : static_cast<int>(alpha - channels.begin());
  return Write(path, spec, pixels, error);
}

} // namespace bvviewer

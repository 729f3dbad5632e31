#include "SliceStackReader.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkType.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>

namespace fs = std::filesystem;

namespace bvviewer
{

namespace
{

/// VTK's scalar type for an OpenImageIO pixel type (0 if unsupported), and
/// the type to read it as.
int VTKType(OIIO::TypeDesc format, OIIO::TypeDesc& readAs)
{
  readAs = format;
  switch (format.basetype)
  {
    case OIIO::TypeDesc::UINT8:
      return VTK_UNSIGNED_CHAR;
    case OIIO::TypeDesc::INT8:
      return VTK_SIGNED_CHAR;
    case OIIO::TypeDesc::UINT16:
      return VTK_UNSIGNED_SHORT;
    case OIIO::TypeDesc::INT16:
      return VTK_SHORT;
    case OIIO::TypeDesc::UINT32:
      return VTK_UNSIGNED_INT;
    case OIIO::TypeDesc::INT32:
      return VTK_INT;
    case OIIO::TypeDesc::HALF:
      readAs = OIIO::TypeDesc::FLOAT;
      return VTK_FLOAT;
    case OIIO::TypeDesc::FLOAT:
      return VTK_FLOAT;
    case OIIO::TypeDesc::DOUBLE:
      return VTK_DOUBLE;
    default:
      return 0;
  }
}

template <class T>
void StoreLuminance(const float* rgb, int channels, size_t n, T* out)
{
  for (size_t i = 0; i < n; ++i)
  {
    const float* p = rgb + i * channels;
    double y = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
    if (std::numeric_limits<T>::is_integer)
    {
      y = std::round(std::min<double>(std::max<double>(y, std::numeric_limits<T>::min()),
        std::numeric_limits<T>::max()));
    }
    out[i] = static_cast<T>(y);
  }
}

/// The slices read so far, all of one size and type.
class Stack
{
public:
  /// Append the slices of the current subimage of `in` (one, or `depth`).
  bool Append(OIIO::ImageInput& in, int subimage, const std::string& name, std::string& error)
  {
    const OIIO::ImageSpec spec = in.spec(subimage);
    OIIO::TypeDesc readAs;
    const int type = VTKType(spec.format, readAs);
    if (!type)
    {
      error = name + ": unsupported pixel type " + std::string(spec.format.c_str());
      return false;
    }
    if (spec.width < 1 || spec.height < 1 || spec.depth < 1 || spec.nchannels < 1)
    {
      error = name + ": empty image";
      return false;
    }
    if (this->Slices == 0)
    {
      this->Width = spec.width;
      this->Height = spec.height;
      this->Type = type;
      this->ReadAs = readAs;
    }
    else if (spec.width != this->Width || spec.height != this->Height || type != this->Type)
    {
      std::ostringstream o;
      o << name << ": " << spec.width << "x" << spec.height << " " << spec.format
        << " differs from the first slice (" << this->Width << "x" << this->Height << " "
        << this->ReadAs << ")";
      error = o.str();
      return false;
    }
    const size_t pixels = size_t(spec.width) * spec.height * spec.depth;
    const size_t valueSize = readAs.size();
    std::vector<unsigned char> plane(pixels * valueSize);
    if (spec.nchannels < 3)
    {
      if (!in.read_image(subimage, 0, 0, 1, readAs, plane.data()))
      {
        error = name + ": " + in.geterror();
        return false;
      }
    }
    else
    {
      std::vector<float> rgb(pixels * 3);
      if (!in.read_image(subimage, 0, 0, 3, OIIO::TypeDesc::FLOAT, rgb.data()))
      {
        error = name + ": " + in.geterror();
        return false;
      }
      switch (type)
      {
        vtkTemplateMacro(StoreLuminance(
          rgb.data(), 3, pixels, reinterpret_cast<VTK_TT*>(plane.data())));
      }
    }
    // Rows top to bottom in the file, bottom to top in VTK.
    const size_t row = size_t(spec.width) * valueSize;
    const size_t slice = row * spec.height;
    const size_t offset = this->Data.size();
    this->Data.resize(offset + plane.size());
    for (int z = 0; z < spec.depth; ++z)
    {
      for (int y = 0; y < spec.height; ++y)
      {
        std::memcpy(&this->Data[offset + z * slice + (spec.height - 1 - y) * row],
          &plane[z * slice + y * row], row);
      }
    }
    this->Slices += spec.depth;
    return true;
  }

  bool Finish(vtkImageData* output, std::string& error)
  {
    if (this->Slices < 2)
    {
      error = "a slice stack needs at least 2 slices, found " + std::to_string(this->Slices);
      return false;
    }
    output->Initialize();
    output->SetDimensions(this->Width, this->Height, this->Slices);
    output->SetSpacing(1.0, 1.0, 1.0);
    output->SetOrigin(0.0, 0.0, 0.0);
    output->AllocateScalars(this->Type, 1);
    vtkDataArray* scalars = output->GetPointData()->GetScalars();
    scalars->SetName("ImageScalars");
    std::memcpy(scalars->GetVoidPointer(0), this->Data.data(), this->Data.size());
    return true;
  }

private:
  int Width = 0;
  int Height = 0;
  int Slices = 0;
  int Type = 0;
  OIIO::TypeDesc ReadAs;
  std::vector<unsigned char> Data;
};

std::unique_ptr<OIIO::ImageInput> Open(const std::string& path, std::string& error)
{
  auto in = OIIO::ImageInput::open(path);
  if (!in)
  {
    error = fs::path(path).filename().string() + ": " + OIIO::geterror();
  }
  return in;
}

} // namespace

//------------------------------------------------------------------------------
bool SliceStackReader::ReadFile(const std::string& path, vtkImageData* output, std::string& error)
{
  auto in = Open(path, error);
  if (!in)
  {
    return false;
  }
  Stack stack;
  const std::string name = fs::path(path).filename().string();
  for (int subimage = 0; in->seek_subimage(subimage, 0); ++subimage)
  {
    if (!stack.Append(*in, subimage, name + " page " + std::to_string(subimage + 1), error))
    {
      return false;
    }
  }
  return stack.Finish(output, error);
}

//------------------------------------------------------------------------------
bool SliceStackReader::ReadFolder(
  const std::string& folder, vtkImageData* output, std::string& error)
{
  const std::vector<std::string> files = ListSlices(folder);
  if (files.empty())
  {
    error = "no slice images in the folder";
    return false;
  }
  Stack stack;
  for (const std::string& file : files)
  {
    auto in = Open(file, error);
    if (!in || !stack.Append(*in, 0, fs::path(file).filename().string(), error))
    {
      return false;
    }
  }
  return stack.Finish(output, error);
}

//------------------------------------------------------------------------------
std::vector<std::string> SliceStackReader::ListSlices(const std::string& folder)
{
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec))
  {
    if (entry.is_regular_file(ec) && IsSliceImage(entry.path().string()))
    {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end(), NaturalLess);
  return files;
}

//------------------------------------------------------------------------------
bool SliceStackReader::IsSliceImage(const std::string& path)
{
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  static const char* const extensions[] = { ".tif", ".tiff", ".png", ".jpg", ".jpeg", ".bmp",
    ".pgm", ".ppm", ".pnm", ".exr", ".tga", ".sgi", ".rgb", ".hdr", ".jp2", ".webp" };
  return std::find(std::begin(extensions), std::end(extensions), ext) != std::end(extensions);
}

//------------------------------------------------------------------------------
bool SliceStackReader::NaturalLess(const std::string& a, const std::string& b)
{
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size())
  {
    if (std::isdigit(static_cast<unsigned char>(a[i])) &&
      std::isdigit(static_cast<unsigned char>(b[j])))
    {
      size_t ei = i, ej = j;
      while (ei < a.size() && std::isdigit(static_cast<unsigned char>(a[ei])))
      {
        ++ei;
      }
      while (ej < b.size() && std::isdigit(static_cast<unsigned char>(b[ej])))
      {
        ++ej;
      }
      // Compare the digit runs as numbers: strip leading zeros, then length, then digits.
      size_t si = i, sj = j;
      while (si + 1 < ei && a[si] == '0')
      {
        ++si;
      }
      while (sj + 1 < ej && b[sj] == '0')
      {
        ++sj;
      }
      if (ei - si != ej - sj)
      {
        return ei - si < ej - sj;
      }
      const int c = a.compare(si, ei - si, b, sj, ej - sj);
      if (c != 0)
      {
        return c < 0;
      }
      i = ei;
      j = ej;
    }
    else
    {
      if (a[i] != b[j])
      {
        return a[i] < b[j];
      }
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

} // namespace bvviewer

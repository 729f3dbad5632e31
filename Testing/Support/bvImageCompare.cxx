#include "bvImageCompare.h"

#include <OpenImageIO/imagebuf.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace bvtest
{

namespace
{
bool IsBackground(const std::uint8_t* p, const std::array<int, 3>& bg)
{
  return p[0] == bg[0] && p[1] == bg[1] && p[2] == bg[2];
}

std::string Number(double v)
{
  if (std::isinf(v))
  {
    return "Infinity";
  }
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}
} // namespace

//------------------------------------------------------------------------------
Comparison Compare(const Image& test, const Image& ref, const Limits& limits)
{
  Comparison c;
  if (test.Width != ref.Width || test.Height != ref.Height || test.Empty() || ref.Empty())
  {
    c.SizeMismatch = true;
    std::ostringstream o;
    o << "image sizes differ: " << test.Width << "x" << test.Height << " vs " << ref.Width << "x"
      << ref.Height;
    c.Reason = o.str();
    return c;
  }
  c.Pixels = long(test.Width) * test.Height;
  double sumAbs = 0.0, sumSq = 0.0;
  for (long i = 0; i < c.Pixels; ++i)
  {
    const std::uint8_t* a = &test.RGB[3 * i];
    const std::uint8_t* b = &ref.RGB[3 * i];
    if (IsBackground(a, limits.Background) && IsBackground(b, limits.Background))
    {
      continue;
    }
    ++c.Covered;
    int m = 0;
    for (int k = 0; k < 3; ++k)
    {
      const int d = std::abs(int(a[k]) - int(b[k]));
      m = std::max(m, d);
      sumAbs += d;
      sumSq += double(d) * d;
    }
    c.MaxDifference = std::max(c.MaxDifference, m);
    c.Identical += (m == 0);
    c.Major += (m > limits.MinorLevel);
  }
  c.MeanAbsDifference = c.Covered ? sumAbs / (3.0 * c.Covered) : 0.0;
  const double mse = c.Covered ? sumSq / (3.0 * c.Covered) : 0.0;
  c.PSNR = mse > 0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();

  std::ostringstream why;
  if (c.Covered < limits.MinCoveredPixels)
  {
    why << "only " << c.Covered << " covered pixels (need " << limits.MinCoveredPixels << ")";
  }
  else if (c.IdenticalFraction() < limits.MinIdenticalFraction)
  {
    why << "identical pixels " << 100.0 * c.IdenticalFraction() << "% < "
        << 100.0 * limits.MinIdenticalFraction << "%";
  }
  else if (c.MajorFraction() > limits.MaxMajorFraction)
  {
    why << "pixels differing by more than " << limits.MinorLevel << "/255: "
        << 100.0 * c.MajorFraction() << "% > " << 100.0 * limits.MaxMajorFraction << "%";
  }
  else if (c.MaxDifference > limits.MaxLevel)
  {
    why << "max difference " << c.MaxDifference << "/255 > " << limits.MaxLevel << "/255";
  }
  c.Reason = why.str();
  c.Passed = c.Reason.empty();
  return c;
}

//------------------------------------------------------------------------------
std::string Comparison::Summary() const
{
  std::ostringstream o;
  if (this->SizeMismatch)
  {
    return this->Reason;
  }
  o << (this->Passed ? "PASS" : "FAIL") << ": covered " << this->Covered << " px, identical "
    << 100.0 * this->IdenticalFraction() << "%, >2/255 " << 100.0 * this->MajorFraction()
    << "%, max " << this->MaxDifference << "/255, mean " << this->MeanAbsDifference << ", PSNR "
    << Number(this->PSNR) << " dB";
  if (!this->Passed)
  {
    o << " (" << this->Reason << ")";
  }
  return o.str();
}

//------------------------------------------------------------------------------
std::string Comparison::Json() const
{
  std::ostringstream o;
  o << "{\"passed\": " << (this->Passed ? "true" : "false")
    << ", \"size_mismatch\": " << (this->SizeMismatch ? "true" : "false")
    << ", \"pixels\": " << this->Pixels << ", \"covered\": " << this->Covered
    << ", \"identical\": " << this->Identical << ", \"major\": " << this->Major
    << ", \"identical_fraction\": " << Number(this->IdenticalFraction())
    << ", \"major_fraction\": " << Number(this->MajorFraction())
    << ", \"max_difference\": " << this->MaxDifference
    << ", \"mean_abs_difference\": " << Number(this->MeanAbsDifference)
    << ", \"psnr\": " << Number(this->PSNR) << ", \"reason\": \"" << this->Reason << "\"}";
  return o.str();
}

//------------------------------------------------------------------------------
Image DifferenceImage(const Image& test, const Image& ref)
{
  Image d;
  if (test.Width != ref.Width || test.Height != ref.Height)
  {
    return d;
  }
  d.Width = test.Width;
  d.Height = test.Height;
  d.RGB.resize(test.RGB.size());
  for (size_t i = 0; i < d.RGB.size(); ++i)
  {
    d.RGB[i] = std::uint8_t(std::min(255, 16 * std::abs(int(test.RGB[i]) - int(ref.RGB[i]))));
  }
  return d;
}

//------------------------------------------------------------------------------
bool ReadImage(const std::string& path, Image& image, std::string& error)
{
  OIIO::ImageBuf buf(path);
  if (!buf.read(0, 0, true, OIIO::TypeDesc::UINT8))
  {
    error = "cannot read " + path + ": " + buf.geterror();
    return false;
  }
  const OIIO::ImageSpec& spec = buf.spec();
  if (spec.nchannels < 3)
  {
    error = path + " has fewer than 3 channels";
    return false;
  }
  image.Width = spec.width;
  image.Height = spec.height;
  image.RGB.resize(size_t(3) * spec.width * spec.height);
  OIIO::ROI roi(0, spec.width, 0, spec.height, 0, 1, 0, 3);
  if (!buf.get_pixels(roi, OIIO::TypeDesc::UINT8, image.RGB.data()))
  {
    error = "cannot read pixels of " + path + ": " + buf.geterror();
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool WriteImage(const std::string& path, const Image& image, std::string& error)
{
  OIIO::ImageSpec spec(image.Width, image.Height, 3, OIIO::TypeDesc::UINT8);
  OIIO::ImageBuf buf(spec, const_cast<std::uint8_t*>(image.RGB.data()));
  if (!buf.write(path))
  {
    error = "cannot write " + path + ": " + buf.geterror();
    return false;
  }
  return true;
}

} // namespace bvtest

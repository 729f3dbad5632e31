// The project's image comparison, on OpenImageIO. Every image test goes through
// it (C++ tests directly, Python tests through the bv-image-compare tool), so
// there is one definition of "equal" in the project.
//
// Differences are per-channel absolute differences in 8-bit levels over RGB.
// Percentages are taken over the pixels the rendering covers (a pixel counts if
// it differs from the background in either image), not over the whole window,
// whose background would dilute them.
#ifndef bvImageCompare_h
#define bvImageCompare_h

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace bvtest
{

/// An 8-bit RGB image, rows top to bottom.
struct Image
{
  int Width = 0;
  int Height = 0;
  std::vector<std::uint8_t> RGB;
  bool Empty() const { return this->RGB.empty(); }
};

/// The project's limits (see README, "Image tests").
struct Limits
{
  double MinIdenticalFraction = 0.995; // of covered pixels, bit-identical
  int MinorLevel = 2;                  // a difference above this is "major"...
  double MaxMajorFraction = 0.0005;    // ...allowed on at most this fraction
  int MaxLevel = 8;                    // no difference above this anywhere
  long MinCoveredPixels = 1;           // an empty comparison fails unless 0
  std::array<int, 3> Background = { 0, 0, 0 };
};

struct Comparison
{
  bool SizeMismatch = false;
  long Pixels = 0;
  long Covered = 0;
  long Identical = 0;
  long Major = 0; // pixels with a difference above Limits::MinorLevel
  int MaxDifference = 0;
  double MeanAbsDifference = 0.0; // per channel, over covered pixels
  double PSNR = 0.0;              // over covered pixels; infinity if identical
  bool Passed = false;
  std::string Reason; // why it failed, empty if it passed

  double IdenticalFraction() const { return this->Covered ? double(this->Identical) / this->Covered : 1.0; }
  double MajorFraction() const { return this->Covered ? double(this->Major) / this->Covered : 0.0; }
  std::string Summary() const;
  std::string Json() const;
};

Comparison Compare(const Image& test, const Image& reference, const Limits& limits = Limits());

/// |test - reference| amplified (x16) so that one level is visible.
Image DifferenceImage(const Image& test, const Image& reference);

/// Read/write PNG (or anything OpenImageIO reads). Returns false and sets
/// `error` on failure.
bool ReadImage(const std::string& path, Image& image, std::string& error);
bool WriteImage(const std::string& path, const Image& image, std::string& error);

} // namespace bvtest

#endif

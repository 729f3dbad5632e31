// bv-image-compare TEST REFERENCE [--diff OUT.png] [--background R,G,B]
//                  [--min-covered N] [--json]
// Compares two images with the project's limits (bvImageCompare.h).
// Exit status: 0 equal within the limits, 1 not, 2 error.
#include "bvImageCompare.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  std::string test, reference, diff;
  bool json = false;
  bvtest::Limits limits;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--json")
    {
      json = true;
    }
    else if (a == "--diff" && i + 1 < argc)
    {
      diff = argv[++i];
    }
    else if (a == "--min-covered" && i + 1 < argc)
    {
      limits.MinCoveredPixels = std::atol(argv[++i]);
    }
    else if (a == "--background" && i + 1 < argc)
    {
      if (std::sscanf(argv[++i], "%d,%d,%d", &limits.Background[0], &limits.Background[1],
            &limits.Background[2]) != 3)
      {
        std::cerr << "bad --background, expected R,G,B\n";
        return 2;
      }
    }
    else if (test.empty())
    {
      test = a;
    }
    else if (reference.empty())
    {
      reference = a;
    }
    else
    {
      std::cerr << "usage: bv-image-compare TEST REFERENCE [--diff OUT] [--background R,G,B] "
                   "[--min-covered N] [--json]\n";
      return 2;
    }
  }
  if (reference.empty())
  {
    std::cerr << "usage: bv-image-compare TEST REFERENCE [--diff OUT] [--background R,G,B] "
                 "[--min-covered N] [--json]\n";
    return 2;
  }
  bvtest::Image a, b;
  std::string error;
  if (!bvtest::ReadImage(test, a, error) || !bvtest::ReadImage(reference, b, error))
  {
    std::cerr << error << "\n";
    return 2;
  }
  const bvtest::Comparison c = bvtest::Compare(a, b, limits);
  std::cout << (json ? c.Json() : c.Summary()) << std::endl;
  if (!c.Passed && !diff.empty() && !c.SizeMismatch)
  {
    if (!bvtest::WriteImage(diff, bvtest::DifferenceImage(a, b), error))
    {
      std::cerr << error << "\n";
    }
  }
  return c.Passed ? 0 : 1;
}

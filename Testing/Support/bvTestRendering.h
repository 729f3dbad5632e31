// Helpers shared by the C++ tests: a display that never aborts the process, a
// render window set up like VTK's own volume tests, capture, and the
// VTK-style regression check (-V baseline -T tempdir) on bvImageCompare.
#ifndef bvTestRendering_h
#define bvTestRendering_h

#include "bvImageCompare.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkRenderWindow;

namespace bvtest
{

/// Exit code CTest treats as "skipped" (SKIP_RETURN_CODE).
constexpr int SKIP = 125;

/// The X display of this process, opened once with a short retry (XOpenDisplay
/// fails intermittently here, and VTK aborts when its own attempt fails).
/// Returns nullptr, after printing why, if no display can be opened.
void* OpenDisplay();

/// An offscreen render window on OpenDisplay(), no multisampling.
vtkSmartPointer<vtkRenderWindow> NewRenderWindow(int width, int height);

/// The window's current colour buffer as RGB, rows top to bottom.
Image Capture(vtkRenderWindow* window);

/// VTK-style regression check: finds "-V baseline" and "-T dir" in argv,
/// writes dir/<name>.png, compares it with the baseline under `limits` and on
/// failure writes dir/<name>.diff.png. With BRICKVERTEX_UPDATE_BASELINES=1 it
/// rewrites the baseline instead. Returns 0 on success, 1 on failure.
int RegressionTest(int argc, char* argv[], const Image& image, const std::string& name,
  const Limits& limits = Limits());

/// Value following `flag` in argv, or "".
std::string Argument(int argc, char* argv[], const std::string& flag);

/// Captures what VTK prints (errors, warnings, text) while alive, so a test
/// can fail on messages it did not expect; nothing reaches stderr meanwhile.
class OutputCapture
{
public:
  OutputCapture();
  ~OutputCapture();
  OutputCapture(const OutputCapture&) = delete;
  OutputCapture& operator=(const OutputCapture&) = delete;
  /// Errors and warnings so far (one string each).
  std::vector<std::string> Messages() const;
  /// Those not containing any of `allowed`.
  std::vector<std::string> Unexpected(const std::vector<std::string>& allowed) const;

private:
  struct Internals;
  Internals* Internal;
};

/// Path of a file of the shared real data sets, or "" if it is absent (then
/// the test should return SKIP; with BRICKVERTEX_REQUIRE_DATA=1 it reports the
/// absence as an error and the caller should fail).
std::string SharedData(const std::string& file, bool& required);

} // namespace bvtest

#endif

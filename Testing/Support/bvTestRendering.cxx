#include "bvTestRendering.h"

#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>

#include <X11/Xlib.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <thread>

namespace
{
class CollectingOutputWindow : public vtkOutputWindow
{
public:
  static CollectingOutputWindow* New();
  vtkTypeMacro(CollectingOutputWindow, vtkOutputWindow);
  void DisplayText(const char*) override {}
  void DisplayErrorText(const char* text) override { this->Messages.emplace_back(text); }
  void DisplayWarningText(const char* text) override { this->Messages.emplace_back(text); }
  void DisplayGenericWarningText(const char* text) override { this->Messages.emplace_back(text); }
  std::vector<std::string> Messages;
};
vtkStandardNewMacro(CollectingOutputWindow);
} // namespace

namespace bvtest
{

struct OutputCapture::Internals
{
  vtkSmartPointer<vtkOutputWindow> Previous;
  vtkSmartPointer<CollectingOutputWindow> Window;
};

//------------------------------------------------------------------------------
OutputCapture::OutputCapture()
  : Internal(new Internals)
{
  this->Internal->Previous = vtkOutputWindow::GetInstance();
  this->Internal->Window = vtkSmartPointer<CollectingOutputWindow>::New();
  vtkOutputWindow::SetInstance(this->Internal->Window);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

//------------------------------------------------------------------------------
OutputCapture::~OutputCapture()
{
  vtkOutputWindow::SetInstance(this->Internal->Previous);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_INFO);
  delete this->Internal;
}

//------------------------------------------------------------------------------
std::vector<std::string> OutputCapture::Messages() const
{
  return this->Internal->Window->Messages;
}

//------------------------------------------------------------------------------
std::vector<std::string> OutputCapture::Unexpected(const std::vector<std::string>& allowed) const
{
  std::vector<std::string> out;
  for (const std::string& m : this->Internal->Window->Messages)
  {
    bool ok = false;
    for (const std::string& a : allowed)
    {
      ok = ok || m.find(a) != std::string::npos;
    }
    if (!ok)
    {
      out.push_back(m);
    }
  }
  return out;
}

//------------------------------------------------------------------------------
void* OpenDisplay()
{
  static Display* display = nullptr;
  for (int attempt = 0; !display && attempt < 40; ++attempt)
  {
    display = XOpenDisplay(nullptr);
    if (!display)
    {
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
  }
  if (!display)
  {
    const char* name = std::getenv("DISPLAY");
    std::cerr << "ERROR: cannot open X display '" << (name ? name : "") << "'\n";
  }
  return display;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkRenderWindow> NewRenderWindow(int width, int height)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  if (void* display = OpenDisplay())
  {
    window->SetDisplayId(display);
  }
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  return window;
}

//------------------------------------------------------------------------------
Image Capture(vtkRenderWindow* window)
{
  Image image;
  const int* size = window->GetSize();
  image.Width = size[0];
  image.Height = size[1];
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, /*front=*/0, pixels);
  image.RGB.resize(size_t(3) * size[0] * size[1]);
  const size_t row = size_t(3) * size[0];
  for (int y = 0; y < size[1]; ++y) // VTK rows run bottom to top
  {
    std::memcpy(&image.RGB[row * (size[1] - 1 - y)], pixels->GetPointer(row * y), row);
  }
  return image;
}

//------------------------------------------------------------------------------
std::string Argument(int argc, char* argv[], const std::string& flag)
{
  for (int i = 0; i + 1 < argc; ++i)
  {
    if (flag == argv[i])
    {
      return argv[i + 1];
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
int RegressionTest(int argc, char* argv[], const Image& image, const std::string& name,
  const Limits& limits)
{
  const std::string baseline = Argument(argc, argv, "-V");
  std::string dir = Argument(argc, argv, "-T");
  if (dir.empty())
  {
    dir = ".";
  }
  std::string error;
  const std::string output = dir + "/" + name + ".png";
  if (!WriteImage(output, image, error))
  {
    std::cerr << "ERROR: " << error << "\n";
    return 1;
  }
  if (baseline.empty())
  {
    std::cerr << "ERROR: no baseline given (-V baseline.png)\n";
    return 1;
  }
  const char* update = std::getenv("BRICKVERTEX_UPDATE_BASELINES");
  if (update && std::string(update) == "1")
  {
    if (!WriteImage(baseline, image, error))
    {
      std::cerr << "ERROR: " << error << "\n";
      return 1;
    }
    std::cout << "baseline updated: " << baseline << "\n";
    return 0;
  }
  Image reference;
  if (!ReadImage(baseline, reference, error))
  {
    std::cerr << "ERROR: " << error
              << "\n  (create it on purpose with BRICKVERTEX_UPDATE_BASELINES=1, see README)\n";
    return 1;
  }
  const Comparison c = Compare(image, reference, limits);
  std::cout << name << " vs " << baseline << ": " << c.Summary() << "\n";
  if (!c.Passed)
  {
    const std::string diff = dir + "/" + name + ".diff.png";
    if (WriteImage(diff, DifferenceImage(image, reference), error))
    {
      std::cerr << "difference image: " << diff << "\n";
    }
    std::cerr << "ERROR: " << name << " does not match its baseline\n";
    return 1;
  }
  return 0;
}

//------------------------------------------------------------------------------
std::string SharedData(const std::string& file, bool& required)
{
  const char* req = std::getenv("BRICKVERTEX_REQUIRE_DATA");
  required = req && std::string(req) == "1";
  const char* dir = std::getenv("BRICKVERTEX_DATA_DIR");
  const std::string path = std::string(dir ? dir : "") + "/" + file;
  if (dir && std::ifstream(path).good())
  {
    return path;
  }
  if (required)
  {
    std::cerr << "ERROR: data set " << path << " is missing (BRICKVERTEX_REQUIRE_DATA=1)\n";
  }
  else
  {
    std::cout << "skipped: data set " << path << " is absent\n";
  }
  return std::string();
}

} // namespace bvtest

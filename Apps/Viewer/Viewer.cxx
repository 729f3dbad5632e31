#include "Viewer.h"

#include "ImageWriter.h"
#include "KeyBindings.h"
#include "VolumeClassifier.h"
#include "VolumeInfo.h"

#include <vtkBrickVertexVolumeMapper.h>
#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace bvviewer
{

namespace
{
constexpr const char* Program = "brickvertex-viewer";

// The sizes `brick-size next` cycles through; 0 is automatic.
constexpr int BrickSizes[] = { 0, 4, 8, 16, 32 };

std::string Fixed(double value, int digits)
{
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << value;
  return o.str();
}
} // namespace

//------------------------------------------------------------------------------
Viewer::Viewer(const ViewerOptions& options)
  : Options(options)
{
}

//------------------------------------------------------------------------------
Viewer::~Viewer() = default;

//------------------------------------------------------------------------------
int Viewer::Run()
{
  // Parse the commands first: a bad script fails before anything is loaded.
  std::vector<Command> commands;
  std::string error;
  if ((!this->Options.ScriptFile.empty() &&
        !CommandInterpreter::ParseFile(this->Options.ScriptFile, commands, error)) ||
    (!this->Options.Commands.empty() &&
      !CommandInterpreter::Parse(this->Options.Commands, "--commands", commands, error)))
  {
    std::cerr << Program << ": " << error << "\n";
    return 2;
  }
  if (!VolumeReader::Read(this->Options.Input, this->Data, error))
  {
    std::cerr << Program << ": " << error << "\n";
    return 1;
  }
  if (this->Options.Info)
  {
    VolumeInfo::Print(this->Data, std::cout);
    return 0;
  }
  if (!this->SetUp(error))
  {
    std::cerr << Program << ": " << error << "\n";
    return 1;
  }
  return this->Options.Scripted() ? this->RunScripted(commands) : this->RunInteractive();
}

//------------------------------------------------------------------------------
bool Viewer::SetUp(std::string& error)
{
  const bool visible = !this->Options.Scripted() && !this->Options.Hidden;
  if (!this->Window.Open(this->Options.WindowSize[0], this->Options.WindowSize[1], visible,
        std::string(Program) + " - " + this->Data.Name, error))
  {
    return false;
  }
  if (!this->Options.RecordFile.empty() && !this->Recorder.Open(this->Options.RecordFile, error))
  {
    return false;
  }
  this->Scene.SetRenderWindow(this->Window.GetRenderWindow());
  this->Scene.SetVolume(this->Data, this->Options.SampleDistance);
  vtkBrickVertexVolumeMapper* mapper = this->Scene.GetMapper();
  mapper->SetBrickSize(this->Options.BrickSize);
  mapper->SetEmptySpaceSkipping(this->Options.Skipping);

  double range[2];
  vtkDataArray* scalars = this->Data.Image->GetPointData()->GetScalars();
  scalars->GetRange(range, 0);
  this->TransferFunction.SetDataRange(range[0], range[1]);
  // The default ("auto") window: from the histogram, with a soft opacity
  // that lets a ray through a quarter of the volume's thinnest side keep
  // half its light.
  const VolumeClasses classes = VolumeClassifier::Classify(scalars);
  if (classes.Valid)
  {
    double bounds[6];
    this->Data.Image->GetBounds(bounds);
    const double thinnest =
      std::max(std::min({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] }),
        1e-12);
    this->TransferFunction.SetAutomatic(
      classes.Background, classes.Dense, 1.0 - std::pow(0.5, 4.0 / thinnest));
  }
  if (!this->Options.Preset.empty())
  {
    this->TransferFunction.SetPreset(this->Options.Preset);
  }
  this->ApplyTransferFunction();
  this->Scene.ResetCamera();
  this->ShowHUD = this->Options.HUD < 0 ? !this->Options.Scripted() : this->Options.HUD == 1;
  this->UpdateFigures();
  return true;
}

//------------------------------------------------------------------------------
int Viewer::RunScripted(const std::vector<Command>& commands)
{
  std::string error;
  for (const Command& command : commands)
  {
    if (!this->Execute(command, error))
    {
      std::cerr << Program << ": " << error << "\n";
      return 1;
    }
    if (this->QuitRequested)
    {
      return 0;
    }
  }
  const int frames = std::max(this->Options.Frames, this->Options.OutFile.empty() ? 0 : 1);
  for (int i = 0; i < frames; ++i)
  {
    this->RenderFrame("frames");
  }
  if (!this->Options.OutFile.empty() && !this->Screenshot(this->Options.OutFile, error))
  {
    std::cerr << Program << ": " << error << "\n";
    return 1;
  }
  return 0;
}

//------------------------------------------------------------------------------
int Viewer::RunInteractive()
{
  this->Window.SetKeyHandler([this](const std::string& key) {
    std::string error;
    if (!KeyBindings::CommandFor(key).empty() && !this->PressKey(key, error))
    {
      std::cerr << Program << ": " << error << "\n";
    }
  });
  this->Window.SetDamageHandler([this]() { this->Dirty = true; });
  std::cout << Program << ": " << this->Data.Name << " in " << this->Window.GetContextDescription()
            << "; press h for the keys\n";
  while (!this->QuitRequested && !this->Window.ShouldClose())
  {
    if (this->Dirty || this->Continuous)
    {
      this->RenderFrame(this->Continuous ? "continuous" : "interactive");
    }
    this->Window.WaitEvents(this->Dirty || this->Continuous ? 0.0 : 0.25);
  }
  return 0;
}

//------------------------------------------------------------------------------
bool Viewer::PressKey(const std::string& key, std::string& error)
{
  const std::string text = KeyBindings::CommandFor(key);
  if (text.empty())
  {
    error = "no command is bound to the key '" + key + "'";
    return false;
  }
  std::vector<Command> commands;
  if (!CommandInterpreter::Parse(text, "key " + key, commands, error))
  {
    return false;
  }
  for (Command& command : commands)
  {
    command.Where = "key " + key;
    if (!this->Execute(command, error))
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
const std::map<std::string, Viewer::Handler>& Viewer::Handlers()
{
  static const std::map<std::string, Handler> handlers = {
    { "render", &Viewer::DoRender },
    { "azimuth", &Viewer::DoCamera },
    { "elevation", &Viewer::DoCamera },
    { "roll", &Viewer::DoCamera },
    { "dolly", &Viewer::DoCamera },
    { "zoom", &Viewer::DoCamera },
    { "pan", &Viewer::DoCamera },
    { "view", &Viewer::DoCamera },
    { "reset-camera", &Viewer::DoCamera },
    { "window-move", &Viewer::DoWindow },
    { "window-widen", &Viewer::DoWindow },
    { "window-narrow", &Viewer::DoWindow },
    { "window", &Viewer::DoWindow },
    { "preset", &Viewer::DoPreset },
    { "skipping", &Viewer::DoSkipping },
    { "brick-size", &Viewer::DoBrickSize },
    { "entry-exit", &Viewer::DoEntryExit },
    { "bricks", &Viewer::DoSwitch },
    { "hud", &Viewer::DoSwitch },
    { "continuous", &Viewer::DoSwitch },
    { "size", &Viewer::DoSize },
    { "screenshot", &Viewer::DoScreenshot },
    { "benchmark", &Viewer::DoBenchmark },
    { "stats", &Viewer::DoInfo },
    { "key", &Viewer::DoKey },
    { "help", &Viewer::DoInfo },
    { "quit", &Viewer::DoInfo },
  };
  return handlers;
}

//------------------------------------------------------------------------------
bool Viewer::Execute(const Command& command, std::string& error)
{
  const auto it = Handlers().find(command.Name);
  if (it == Handlers().end())
  {
    error = command.Where + ": unknown command '" + command.Name + "'";
    return false;
  }
  return (this->*(it->second))(command, error);
}

//------------------------------------------------------------------------------
bool Viewer::DoRender(const Command& c, std::string& error)
{
  int frames = 1;
  if (!c.Arguments.empty() && !CommandInterpreter::ToInt(c, 0, frames, error))
  {
    return false;
  }
  if (frames < 1)
  {
    error = c.Where + ": render: N must be at least 1";
    return false;
  }
  for (int i = 0; i < frames; ++i)
  {
    this->RenderFrame("render");
  }
  return true;
}

//------------------------------------------------------------------------------
bool Viewer::DoCamera(const Command& c, std::string& error)
{
  vtkCamera* camera = this->Scene.GetCamera();
  double value = 0.0;
  if (c.Name == "reset-camera")
  {
    this->Scene.ResetCamera();
  }
  else if (c.Name == "view")
  {
    if (!this->Scene.SetView(c.Arguments[0]))
    {
      error = c.Where + ": view: unknown view '" + c.Arguments[0] +
        "' (iso front back left right top bottom)";
      return false;
    }
  }
  else if (c.Name == "pan")
  {
    double dy = 0.0;
    if (!CommandInterpreter::ToDouble(c, 0, value, error) ||
      !CommandInterpreter::ToDouble(c, 1, dy, error))
    {
      return false;
    }
    this->Scene.Pan(value, dy);
  }
  else
  {
    if (!CommandInterpreter::ToDouble(c, 0, value, error))
    {
      return false;
    }
    if ((c.Name == "dolly" || c.Name == "zoom") && !(value > 0.0))
    {
      error = c.Where + ": " + c.Name + ": FACTOR must be positive";
      return false;
    }
    if (c.Name == "azimuth")
    {
      camera->Azimuth(value);
    }
    else if (c.Name == "elevation")
    {
      camera->Elevation(value);
    }
    else if (c.Name == "roll")
    {
      camera->Roll(value);
    }
    else if (c.Name == "dolly")
    {
      camera->Dolly(value);
    }
    else
    {
      camera->Zoom(value);
    }
    this->Scene.CameraMoved();
  }
  this->Dirty = true;
  return true;
}

//------------------------------------------------------------------------------
bool Viewer::DoWindow(const Command& c, std::string& error)
{
  double value = 0.0;
  if (!CommandInterpreter::ToDouble(c, 0, value, error))
  {
    return false;
  }
  if (c.Name == "window-move")
  {
    this->TransferFunction.Move(value);
  }
  else if (c.Name == "window-widen")
  {
    this->TransferFunction.Widen(value);
  }
  else if (c.Name == "window-narrow")
  {
    this->TransferFunction.Narrow(value);
  }
  else
  {
    double width = 0.0;
    if (!CommandInterpreter::ToDouble(c, 1, width, error))
    {
      return false;
    }
    if (!(width > 0.0))
    {
      error = c.Where + ": window: WIDTH must be positive";
      return false;
    }
    this->TransferFunction.SetWindow(value, width);
  }
  this->ApplyTransferFunction();
  return true;
}

//------------------------------------------------------------------------------
bool Viewer::DoPreset(const Command& c, std::string& error)
{
  if (!this->TransferFunction.SetPreset(c.Arguments[0]))
  {
    std::string names;
    for (const auto& preset : TransferFunctionWindow::Presets())
    {
      names += " " + preset.Name;
    }
    error = c.Where + ": preset: unknown preset '" + c.Arguments[0] + "' (next previous" + names +
      ")";
    return false;
  }
  this->ApplyTransferFunction();
  return true;
}

//------------------------------------------------------------------------------
bool Viewer::DoSkipping(const Command& c, std::string& error)
{
  vtkBrickVertexVolumeMapper* mapper = this->Scene.GetMapper();
  bool on = false;
  if (!CommandInterpreter::ToSwitch(c, 0, mapper->GetEmptySpaceSkipping(), on, error))
  {
    return false;
  }
  mapper->SetEmptySpaceSkipping(on);
  this->Dirty = true;
  return true;
}

//------------------------------------------------------------------------------
bool Viewer::DoBrickSize(const Command& c, std::string& error)
{
  vtkBrickVertexVolumeMapper* mapper = this->Scene.GetMapper();
  const std::string& arg = c.Arguments[0];
  int size = 0;
  if (arg == "next")
  {
    const int current = mapper->GetAutomaticBrickSize() ? 0 : mapper->GetBrickSize();
    const int n = static_cast<int>(std::size(BrickSizes));
    int i = 0;
    while (i < n && BrickSizes[i] != current)
    {
      ++i;
    }
    size = BrickSizes[(i + 1) % n]; // an unlisted size goes back to automatic
  }
  else if (arg != "auto")
  {
    if (!CommandInterpreter::ToInt(c, 0, size, error))
    {
      return false;
    }
    if (size < 1 || size > vtkBrickVertexVolumeMapper::MaximumBrickSize)
    {
      error = c.Where + ": brick-size: N must be between 1 and " +
        std::to_string(vtkBrickVertexVolumeMapper::MaximumBrickSize) + " (or auto)";
      return false;
    }
  }
  mapper->SetBrickSize(size);
  this->Dirty = true;
  return true;
}

//------------------------------------------------------------------------------
bool Viewer::DoEntryExit(const Command& c, std::string& error)
{
  using View = ViewerScene::EntryExitView;
  const std::string& arg = c.Arguments[0];
  View view = View::Off;
  if (arg == "next")
  {
    const View current = this->Scene.GetEntryExitView();
    view = current == View::Off ? View::Entry : current == View::Entry ? View::Exit : View::Off;
  }
  else if (arg == "entry")
  {
    view = View::Entry;
  }
  else if (arg == "exit")
  {
    view = View::Exit;
  }
  else if (arg != "off")
  {
    error = c.Where + ": entry-exit: off, entry, exit or next, not '" + arg + "'";
    return false;
  }
  this->Scene.SetEntryExitView(view);
  this->Dirty = true;
  return true;
}

//------------------------------------------------------------------------------
bool Viewer::DoSwitch(const Command& c, std::string& error)
{
  bool* flag = c.Name == "hud" ? &this->ShowHUD : c.Name == "continuous" ? &this->Continuous : nullptr;
  const bool current = flag ? *flag : this->Scene.GetShowBricks();
  bool on = false;
  if (!CommandInterpreter::ToSwitch(c, 0, current, on, error))
  {
    return false;
  }
  if (flag)
  {
    *flag = on;
  }
  else
  {
    this->Scene.SetShowBricks(on);
  }
  this->UpdateFigures();
  this->Dirty = true;
  return true;
}

//------------------------------------------------------------------------------
bool Viewer::DoSize(const Command& c, std::string& error)
{
  int width = 0, height = 0;
  if (!CommandInterpreter::ToInt(c, 0, width, error) ||
    !CommandInterpreter::ToInt(c, 1, height, error))
  {
    return false;
  }
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
  {
    error = c.Where + ": size: WIDTH and HEIGHT must be between 16 and 8192";
    return false;
  }
  this->Window.SetSize(width, height);
  this->Dirty = true;
  return true;
}

//------------------------------------------------------------------------------
bool Viewer::DoScreenshot(const Command& c, std::string& error)
{
  if (!this->Screenshot(c.Arguments.empty() ? std::string() : c.Arguments[0], error))
  {
    error = c.Where + ": screenshot: " + error;
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool Viewer::DoBenchmark(const Command& c, std::string& error)
{
  int frames = 10;
  if (!c.Arguments.empty() && !CommandInterpreter::ToInt(c, 0, frames, error))
  {
    return false;
  }
  if (frames < 1)
  {
    error = c.Where + ": benchmark: N must be at least 1";
    return false;
  }
  vtkBrickVertexVolumeMapper* mapper = this->Scene.GetMapper();
  const bool original = mapper->GetEmptySpaceSkipping();
  double fps[2] = { 0.0, 0.0 };
  for (const bool skipping : { true, false })
  {
    mapper->SetEmptySpaceSkipping(skipping);
    this->RenderFrame("benchmark-warmup");
    double total = 0.0;
    for (int i = 0; i < frames; ++i)
    {
      this->RenderFrame("benchmark");
      total += this->Recorder.GetLast().Milliseconds;
    }
    fps[skipping ? 1 : 0] = total > 0.0 ? 1000.0 * frames / total : 0.0;
  }
  mapper->SetEmptySpaceSkipping(original);
  this->Dirty = true;
  std::cout << "benchmark: " << frames << " frames each: skipping " << Fixed(fps[1], 2)
            << " fps, baseline " << Fixed(fps[0], 2) << " fps, speed-up "
            << Fixed(fps[0] > 0.0 ? fps[1] / fps[0] : 0.0, 2) << "x\n";
  return true;
}

//------------------------------------------------------------------------------
bool Viewer::DoInfo(const Command& c, std::string&)
{
  if (c.Name == "quit")
  {
    this->QuitRequested = true;
    this->Window.Close();
  }
  else if (c.Name == "stats")
  {
    std::cout << this->Figures(false) << "\n";
  }
  else
  {
    std::cout << "keys:\n" << KeyBindings::Help() << "commands:\n" << CommandInterpreter::Help();
    this->ShowHelp = !this->ShowHelp;
    this->UpdateFigures();
    this->Dirty = true;
  }
  return true;
}

//------------------------------------------------------------------------------
bool Viewer::DoKey(const Command& c, std::string& error)
{
  if (!this->PressKey(c.Arguments[0], error))
  {
    error = c.Where + ": key: " + error;
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void Viewer::ApplyTransferFunction()
{
  // Each edit changes the opacity function: the mapper re-culls on the next frame.
  this->TransferFunction.Apply(this->Scene.GetOpacity(), this->Scene.GetColor());
  this->Scene.SetSignificantOpacity(this->TransferFunction.GetSignificantOpacity());
  this->Dirty = true;
}

//------------------------------------------------------------------------------
bool Viewer::Screenshot(std::string path, std::string& error)
{
  namespace fs = std::filesystem;
  if (path.empty())
  {
    do
    {
      char name[32];
      std::snprintf(name, sizeof(name), "brickvertex-%03d.png", ++this->ScreenshotNumber);
      path = name;
    } while (fs::exists(path));
  }
  // Validate the format before rendering.
  const std::string ext = ImageWriter::Extension(path);
  if (ext != ".exr" && !ImageWriter::IsEightBitFormat(path))
  {
    error = "'" + path + "': screenshots are .png, .tif or .tiff (.exr from the entry/exit view)";
    return false;
  }
  if (this->Dirty || this->Recorder.GetNumberOfFrames() == 0)
  {
    this->RenderFrame("screenshot");
  }
  if (ext == ".exr")
  {
    int width = 0, height = 0;
    std::vector<float> rgba;
    if (!this->Scene.GetEntryExitPixels(width, height, rgba))
    {
      error = "'" + path +
        "': EXR is written only from a float read-back (the entry/exit view: entry-exit "
        "entry|exit, with skipping active); the framebuffer is 8-bit";
      return false;
    }
    if (!ImageWriter::WriteFloat(path, width, height, { "R", "G", "B", "A" }, rgba.data(), error))
    {
      return false;
    }
  }
  else
  {
    vtkRenderWindow* window = this->Window.GetRenderWindow();
    const int* size = window->GetSize();
    vtkNew<vtkUnsignedCharArray> pixels;
    if (!window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, /*front=*/0, pixels, 0) ||
      !ImageWriter::WriteRGB(path, size[0], size[1], pixels->GetPointer(0), error))
    {
      if (error.empty())
      {
        error = "cannot read the framebuffer";
      }
      return false;
    }
  }
  std::cout << "wrote " << path << "\n";
  return true;
}

//------------------------------------------------------------------------------
void Viewer::RenderFrame(const std::string& label)
{
  const double ms = this->Scene.Render();
  this->Dirty = false;
  vtkBrickVertexVolumeMapper* mapper = this->Scene.GetMapper();
  if (mapper->GetCullCount() != this->VisibleBricksCull)
  {
    this->VisibleBricks = mapper->GetNumberOfVisibleBricks(); // a GPU read-back: once per cull
    this->VisibleBricksCull = mapper->GetCullCount();
  }
  FrameStats stats;
  stats.Label = label;
  stats.Milliseconds = ms;
  stats.Skipping = mapper->GetEmptySpaceSkipping();
  stats.SkippingActive = mapper->GetSkippingActive();
  stats.VisibleBricks = this->VisibleBricks;
  stats.TotalBricks = mapper->GetNumberOfBricks();
  stats.BrickSize = mapper->GetBrickSize();
  stats.AutomaticBrickSize = mapper->GetAutomaticBrickSize();
  stats.CullCount = mapper->GetCullCount();
  stats.CullMilliseconds = mapper->GetLastCullTime();
  stats.View = ViewerScene::ViewName(this->Scene.GetEntryExitView());
  stats.FallbackReason = mapper->GetFallbackReason();
  this->Recorder.Add(stats);
  this->UpdateFigures();
}

//------------------------------------------------------------------------------
std::string Viewer::Figures(bool multiline) const
{
  const FrameStats& last = this->Recorder.GetLast();
  const std::string separator = multiline ? "\n" : " | ";
  std::ostringstream o;
  const double fps = this->Recorder.GetFramesPerSecond(true);
  const double baseline = this->Recorder.GetFramesPerSecond(false);
  if (this->Recorder.GetNumberOfFrames() == 0)
  {
    o << "no frame yet";
  }
  else if (last.Skipping)
  {
    o << Fixed(fps, 1) << " fps";
    if (baseline > 0.0)
    {
      o << " (baseline " << Fixed(baseline, 1) << " fps, " << Fixed(fps / baseline, 2) << "x)";
    }
  }
  else
  {
    o << "baseline " << Fixed(baseline, 1) << " fps";
    if (fps > 0.0)
    {
      o << " (skipping " << Fixed(fps, 1) << " fps)";
    }
  }
  o << separator << "skipping " << (last.Skipping ? "on" : "off");
  if (last.Skipping && !last.SkippingActive && !last.FallbackReason.empty())
  {
    o << " (inactive: " << last.FallbackReason << ")";
  }
  o << separator << "bricks " << (last.VisibleBricks < 0 ? std::string("-") : std::to_string(last.VisibleBricks))
    << "/" << last.TotalBricks << " visible, size " << last.BrickSize
    << (last.AutomaticBrickSize ? " (auto)" : "");
  o << separator << "cull " << Fixed(last.CullMilliseconds, 2) << " ms (" << last.CullCount
    << " culls)";
  o << separator << "opacity " << this->TransferFunction.Describe();
  if (this->Scene.GetEntryExitView() != ViewerScene::EntryExitView::Off)
  {
    o << separator << "view: " << ViewerScene::ViewName(this->Scene.GetEntryExitView())
      << " positions";
    if (!this->Scene.GetEntryExitNote().empty())
    {
      o << " (" << this->Scene.GetEntryExitNote() << ")";
    }
  }
  return o.str();
}

//------------------------------------------------------------------------------
void Viewer::UpdateFigures()
{
  const FrameStats& last = this->Recorder.GetLast();
  std::ostringstream title;
  title << Program << " - " << this->Data.Name;
  if (this->Recorder.GetNumberOfFrames() > 0)
  {
    const double fps = this->Recorder.GetFramesPerSecond(last.Skipping);
    title << " - " << Fixed(fps, 1) << " fps" << (last.Skipping ? "" : " (baseline, no skipping)");
    const double baseline = this->Recorder.GetFramesPerSecond(false);
    if (last.Skipping && baseline > 0.0)
    {
      title << " (baseline " << Fixed(baseline, 1) << " fps)";
    }
    title << " - bricks " << last.VisibleBricks << "/" << last.TotalBricks << " - cull "
          << Fixed(last.CullMilliseconds, 2) << " ms";
  }
  this->Window.SetTitle(title.str());
  this->Scene.SetHUDText(this->ShowHUD, this->Figures(true));
  this->Scene.SetHelpText(this->ShowHelp, "keys:\n" + KeyBindings::Help());
}

} // namespace bvviewer

// Viewer: the brickvertex-viewer application.
//
// Loads the volume, opens the GLFW window, and then either replays commands
// and exits (scripted mode) or runs the interactive loop, where keys are
// turned into the same commands (KeyBindings). Every frame goes through
// RenderFrame(), which times it and records its figures (FrameRecorder) for
// the title bar, the on-screen text and --record.
#ifndef bvviewer_Viewer_h
#define bvviewer_Viewer_h

#include "CommandInterpreter.h"
#include "FrameRecorder.h"
#include "GLFWRenderWindow.h"
#include "TransferFunctionWindow.h"
#include "ViewerOptions.h"
#include "ViewerScene.h"
#include "VolumeReader.h"

#include <map>
#include <string>
#include <vector>

namespace bvviewer
{

class Viewer
{
public:
  explicit Viewer(const ViewerOptions& options);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  /// Run as the options say; returns the exit status (0 success, 1 error,
  /// 2 bad usage, e.g. a script that does not parse).
  int Run();

  /// Run one command now (scripted mode, keys).
  bool Execute(const Command& command, std::string& error);

private:
  bool SetUp(std::string& error);
  int RunScripted(const std::vector<Command>& commands);
  int RunInteractive();
  bool PressKey(const std::string& key, std::string& error);

  void RenderFrame(const std::string& label);
  void UpdateFigures();
  std::string Figures(bool multiline) const;
  bool Screenshot(std::string path, std::string& error);
  void ApplyTransferFunction();

  // One handler per command family (see CommandInterpreter::Specs()).
  using Handler = bool (Viewer::*)(const Command&, std::string&);
  static const std::map<std::string, Handler>& Handlers();
  bool DoRender(const Command& c, std::string& error);
  bool DoCamera(const Command& c, std::string& error);
  bool DoWindow(const Command& c, std::string& error);
  bool DoPreset(const Command& c, std::string& error);
  bool DoSkipping(const Command& c, std::string& error);
  bool DoBrickSize(const Command& c, std::string& error);
  bool DoEntryExit(const Command& c, std::string& error);
  bool DoSwitch(const Command& c, std::string& error);
  bool DoSize(const Command& c, std::string& error);
  bool DoScreenshot(const Command& c, std::string& error);
  bool DoBenchmark(const Command& c, std::string& error);
  bool DoInfo(const Command& c, std::string& error);
  bool DoKey(const Command& c, std::string& error);

  ViewerOptions Options;
  // Declared first, destroyed last: VTK's objects go while the context exists.
  GLFWRenderWindow Window;
  Volume Data;
  ViewerScene Scene;
  TransferFunctionWindow TransferFunction;
  FrameRecorder Recorder;

  bool Dirty = true;   // the view changed since the last frame
  bool QuitRequested = false;
  bool Continuous = false;
  bool ShowHUD = false;
  bool ShowHelp = false;
  int ScreenshotNumber = 0;
  int VisibleBricks = -1; // read back once per cull
  int VisibleBricksCull = -1;
};

} // namespace bvviewer

#endif

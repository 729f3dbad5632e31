// ViewerOptions: brickvertex-viewer's command line.
#ifndef bvviewer_ViewerOptions_h
#define bvviewer_ViewerOptions_h

#include "VolumeReader.h"

#include <string>

namespace bvviewer
{

struct ViewerOptions
{
  VolumeRequest Input;

  bool Help = false;
  bool Info = false; // print the volume's figures and exit (no window)

  std::string ScriptFile;
  std::string Commands;
  int Frames = 0;
  std::string OutFile;
  std::string RecordFile;
  bool Hidden = false;

  int WindowSize[2] = { 800, 600 };
  std::string Preset;
  int BrickSize = 0; // 0: automatic
  bool Skipping = true;
  double SampleDistance = 0.0; // 0: half the smallest spacing
  int HUD = -1;                // -1: on when interactive, off when scripted

  /// Scripted (headless) mode: run commands and/or frames, then exit (also
  /// with --hidden alone: open the window and leave, a smoke test).
  bool Scripted() const
  {
    return !this->ScriptFile.empty() || !this->Commands.empty() || this->Frames > 0 ||
      !this->OutFile.empty() || this->Hidden;
  }

  /// Parse argv. False with a message on a usage error.
  bool Parse(int argc, char* argv[], std::string& error);

  /// The --help text: usage, options, keys, commands.
  static std::string Usage();
};

} // namespace bvviewer

#endif

#include "ViewerOptions.h"

#include "CommandInterpreter.h"
#include "ImageWriter.h"
#include "KeyBindings.h"
#include "TransferFunctionWindow.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace bvviewer
{

namespace
{
bool ParseTriple(const std::string& text, double v[3])
{
  char tail = 0;
  return std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &tail) == 3;
}

bool ParseDimensions(const std::string& text, int* v, int n)
{
  std::istringstream in(text);
  std::string part;
  int i = 0;
  while (std::getline(in, part, 'x'))
  {
    char* end = nullptr;
    const long value = std::strtol(part.c_str(), &end, 10);
    if (i >= n || part.empty() || *end || value < 1 || value > 16384)
    {
      return false;
    }
    v[i++] = static_cast<int>(value);
  }
  return i == n;
}
} // namespace

//------------------------------------------------------------------------------
bool ViewerOptions::Parse(int argc, char* argv[], std::string& error)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= argc)
      {
        error = arg + " needs a value";
        return false;
      }
      out = argv[++i];
      return true;
    };
    auto number = [&](double& out) {
      std::string text;
      if (!value(text))
      {
        return false;
      }
      char* end = nullptr;
      out = std::strtod(text.c_str(), &end);
      if (text.empty() || *end)
      {
        error = arg + ": '" + text + "' is not a number";
        return false;
      }
      return true;
    };
    std::string text;
    double x = 0.0;
    if (arg == "-h" || arg == "--help")
    {
      this->Help = true;
    }
    else if (arg == "--info")
    {
      this->Info = true;
    }
    else if (arg == "--raw")
    {
      if (!value(this->Input.RawLayout))
      {
        return false;
      }
      RawLayout layout;
      if (!VolumeReader::ParseRawLayout(this->Input.RawLayout, layout, error))
      {
        return false;
      }
    }
    else if (arg == "--endian")
    {
      if (!value(text))
      {
        return false;
      }
      if (text != "little" && text != "big")
      {
        error = "--endian: little or big, not '" + text + "'";
        return false;
      }
      this->Input.RawBigEndian = text == "big";
    }
    else if (arg == "--header-bytes")
    {
      if (!number(x))
      {
        return false;
      }
      if (x < 0 || x != static_cast<long long>(x))
      {
        error = "--header-bytes needs a whole number of bytes";
        return false;
      }
      this->Input.RawHeaderBytes = static_cast<long long>(x);
    }
    else if (arg == "--spacing" || arg == "--origin")
    {
      if (!value(text))
      {
        return false;
      }
      const bool spacing = arg == "--spacing";
      if (!ParseTriple(text, spacing ? this->Input.Spacing : this->Input.Origin))
      {
        error = arg + " needs X,Y,Z, not '" + text + "'";
        return false;
      }
      (spacing ? this->Input.HasSpacing : this->Input.HasOrigin) = true;
    }
    else if (arg == "--format")
    {
      if (!value(this->Input.Format))
      {
        return false;
      }
      const std::string formats = std::string(" ") + VolumeReader::Formats() + " ";
      if (formats.find(" " + this->Input.Format + " ") == std::string::npos)
      {
        error = "--format: one of " + std::string(VolumeReader::Formats());
        return false;
      }
    }
    else if (arg == "--demo")
    {
      if (!value(text))
      {
        return false;
      }
      if (!ParseDimensions(text, this->Input.DemoDimensions, 3))
      {
        error = "--demo needs WxHxD, not '" + text + "'";
        return false;
      }
    }
    else if (arg == "--phantom")
    {
      if (!value(this->Input.DemoPhantom))
      {
        return false;
      }
      if (this->Input.DemoPhantom != "engine" && this->Input.DemoPhantom != "blobs")
      {
        error = "--phantom: engine or blobs";
        return false;
      }
    }
    else if (arg == "--script")
    {
      if (!value(this->ScriptFile))
      {
        return false;
      }
    }
    else if (arg == "--commands")
    {
      if (!value(text))
      {
        return false;
      }
      this->Commands += (this->Commands.empty() ? "" : "\n") + text;
    }
    else if (arg == "--frames")
    {
      if (!number(x))
      {
        return false;
      }
      if (x < 1 || x > 1000000 || x != static_cast<int>(x))
      {
        error = "--frames needs a whole number >= 1";
        return false;
      }
      this->Frames = static_cast<int>(x);
    }
    else if (arg == "--out")
    {
      if (!value(this->OutFile))
      {
        return false;
      }
      if (!ImageWriter::IsEightBitFormat(this->OutFile) &&
        ImageWriter::Extension(this->OutFile) != ".exr")
      {
        error = "--out: images are .png, .tif or .tiff (or .exr from the entry/exit view)";
        return false;
      }
    }
    else if (arg == "--record")
    {
      if (!value(this->RecordFile))
      {
        return false;
      }
    }
    else if (arg == "--hidden")
    {
      this->Hidden = true;
    }
    else if (arg == "--size")
    {
      if (!value(text))
      {
        return false;
      }
      if (!ParseDimensions(text, this->WindowSize, 2))
      {
        error = "--size needs WxH, not '" + text + "'";
        return false;
      }
    }
    else if (arg == "--preset")
    {
      if (!value(this->Preset))
      {
        return false;
      }
      TransferFunctionWindow probe;
      if (!probe.SetPreset(this->Preset))
      {
        error = "--preset: unknown preset '" + this->Preset + "'";
        return false;
      }
    }
    else if (arg == "--brick-size")
    {
      if (!number(x))
      {
        return false;
      }
      if (x < 0 || x > 4096 || x != static_cast<int>(x))
      {
        error = "--brick-size needs 0 (automatic) or a whole number of cells";
        return false;
      }
      this->BrickSize = static_cast<int>(x);
    }
    else if (arg == "--no-skipping")
    {
      this->Skipping = false;
    }
    else if (arg == "--sample-distance")
    {
      if (!number(this->SampleDistance))
      {
        return false;
      }
      if (!(this->SampleDistance > 0))
      {
        error = "--sample-distance must be positive";
        return false;
      }
    }
    else if (arg == "--hud" || arg == "--no-hud")
    {
      this->HUD = arg == "--hud" ? 1 : 0;
    }
    else if (!arg.empty() && arg[0] == '-')
    {
      error = "unknown option '" + arg + "' (try --help)";
      return false;
    }
    else if (this->Input.Path.empty())
    {
      this->Input.Path = arg;
    }
    else
    {
      error = "one volume at a time ('" + this->Input.Path + "' and '" + arg + "')";
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
std::string ViewerOptions::Usage()
{
  std::ostringstream o;
  o << "usage: brickvertex-viewer [options] [FILE | FOLDER]\n"
       "\n"
       "Shows a volume with vtkBrickVertexVolumeMapper (brick-vertex empty-space\n"
       "skipping in VTK's GPU ray caster). FILE: .vti, .mha/.mhd, .nrrd/.nhdr,\n"
       ".nii/.nii.gz, .tif/.tiff (a stack of pages), a raw file with --raw; FOLDER:\n"
       "DICOM files or slice images (natural name order). No FILE: a generated volume.\n"
       "\n"
       "input:\n"
       "  --raw DIMSxTYPE        raw voxels, x fastest, e.g. 256x256x128xuint8\n"
       "                         (uint8 int8 uint16 int16 uint32 int32 float32 float64)\n"
       "  --endian little|big    byte order of raw voxels (default little)\n"
       "  --header-bytes N       bytes before the raw voxels (default 0)\n"
       "  --spacing X,Y,Z        voxel spacing (overrides the file's; default 1,1,1)\n"
       "  --origin X,Y,Z         origin (overrides the file's; default 0,0,0)\n"
       "  --format NAME          force a reader: vti mha nrrd nii dicom raw slices\n"
       "  --demo WxHxD           size of the generated volume (default 128x128x96)\n"
       "  --phantom engine|blobs the generated volume (default engine)\n"
       "  --info                 print format, dimensions, type, spacing, origin, range\n"
       "                         and a voxel checksum, and exit (no window)\n"
       "\n"
       "view:\n"
       "  --size WxH             window size (default 800x600)\n"
       "  --preset NAME          transfer-function preset (default auto, from the\n"
       "                         data's histogram):";
  for (const auto& preset : TransferFunctionWindow::Presets())
  {
    o << " " << preset.Name;
  }
  o << "\n"
       "  --brick-size N         brick edge in cells (default 0: automatic)\n"
       "  --no-skipping          start with empty-space skipping off\n"
       "  --sample-distance D    ray sample distance (default half the smallest spacing)\n"
       "  --hud, --no-hud        on-screen figures (default: on unless scripted)\n"
       "\n"
       "scripted (headless) mode, for tests and pictures: runs, then exits\n"
       "  --script FILE          run the commands in FILE\n"
       "  --commands \"C1; C2\"    run these commands (';' or newline between)\n"
       "  --frames N             then render N frames\n"
       "  --out IMAGE            then write the last frame (.png .tif; .exr: entry/exit)\n"
       "  --record FILE.csv      per-frame times and brick counts (any mode)\n"
       "  --hidden               no visible window (implied by the options above)\n"
       "\n"
       "The title bar (and the on-screen figures) show frames/s, the baseline's\n"
       "frames/s once skipping has been off, visible/total bricks and the last cull\n"
       "time. Exit status: 0 success, 1 an error (message on stderr), 2 bad usage.\n"
       "\n"
       "keys:\n"
    << KeyBindings::Help() << "\ncommands:\n"
    << CommandInterpreter::Help();
  return o.str();
}

} // namespace bvviewer

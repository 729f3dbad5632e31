// The viewer's models without a window: the opacity window, the command
// language, the key bindings, raw layouts and slice ordering.
#include "CameraFraming.h"
#include "CommandInterpreter.h"
#include "KeyBindings.h"
#include "SliceStackReader.h"
#include "TransferFunctionWindow.h"
#include "VolumeClassifier.h"
#include "VolumeReader.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkFloatArray.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkType.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace
{
int Failures = 0;

void Check(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::cout << "FAILED: " << what << "\n";
    ++Failures;
  }
}

void TestTransferFunctionWindow()
{
  using bvviewer::TransferFunctionWindow;
  TransferFunctionWindow window;
  window.SetDataRange(0.0, 1000.0);
  Check(window.GetPreset().Name == "auto", "the default preset is auto");
  Check(window.SetPreset("metal"), "metal selectable");
  Check(std::abs(window.GetCentre() - 800.0) < 1e-9 && std::abs(window.GetWidth() - 200.0) < 1e-9,
    "metal's window is [700, 900] on [0, 1000]");
  window.Move(-0.1);
  Check(std::abs(window.GetCentre() - 700.0) < 1e-9, "Move(-0.1) moves by 100");
  window.Widen(0.5);
  Check(std::abs(window.GetWidth() - 300.0) < 1e-9, "Widen(0.5) gives 1.5 x the width");
  window.Narrow(0.5);
  Check(std::abs(window.GetWidth() - 200.0) < 1e-9, "Narrow(0.5) undoes Widen(0.5)");
  window.Move(5.0);
  Check(window.GetCentre() == 1000.0, "the centre stays within the data range");
  for (int i = 0; i < 100; ++i)
  {
    window.Narrow(1.0);
  }
  Check(window.GetWidth() >= 2.0 - 1e-9, "the width stays at least range/500");
  Check(!window.SetPreset("no-such-preset"), "an unknown preset is refused");

  // Every preset: opacity 0 outside its window (so the mapper can cull),
  // non-zero inside.
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkNew<vtkColorTransferFunction> color;
  for (const auto& preset : TransferFunctionWindow::Presets())
  {
    Check(window.SetPreset(preset.Name), "preset " + preset.Name + " selectable");
    window.Apply(opacity, color);
    const double lower = window.GetLower(), upper = window.GetUpper();
    Check(opacity->GetValue(lower - 1.0) == 0.0 && opacity->GetValue(lower) == 0.0,
      preset.Name + ": opacity 0 below the window");
    Check(opacity->GetValue(0.5 * (lower + upper) + 0.2 * (upper - lower)) > 0.0,
      preset.Name + ": opacity > 0 inside the window");
    if (preset.WindowShape != TransferFunctionWindow::Shape::Ramp &&
      preset.WindowShape != TransferFunctionWindow::Shape::Classes)
    {
      Check(opacity->GetValue(upper + 1.0) == 0.0, preset.Name + ": opacity 0 above the window");
    }
    Check(color->GetSize() == static_cast<int>(preset.Colors.size()), preset.Name + ": colours");
  }
  Check(window.SetPreset("next") && window.GetPreset().Name == "auto", "next wraps around");

  // The auto window from classes: 0 up to the background, the soft opacity
  // in the soft material, the peak in the dense.
  window.SetPreset("auto");
  window.SetAutomatic(200.0, 600.0, 0.04);
  window.Apply(opacity, color);
  Check(opacity->GetValue(150.0) == 0.0 && opacity->GetValue(200.0) == 0.0,
    "auto: opacity 0 in the background");
  Check(std::abs(opacity->GetValue(400.0) - 0.04) < 1e-6, "auto: the soft opacity at 400");
  Check(opacity->GetValue(650.0) >= 0.79, "auto: the peak in the dense material");
  Check(window.SetPreset("previous") &&
      window.GetPreset().Name == TransferFunctionWindow::Presets().back().Name,
    "previous wraps around");
}

void TestVolumeClassifier()
{
  using bvviewer::VolumeClassifier;
  // Background at 0..9 (most voxels), soft at 100..119, dense at 200..209.
  vtkNew<vtkFloatArray> scalars;
  for (int i = 0; i < 6000; ++i)
  {
    scalars->InsertNextValue(static_cast<float>(i % 10));
  }
  for (int i = 0; i < 2000; ++i)
  {
    scalars->InsertNextValue(static_cast<float>(100 + i % 20));
  }
  for (int i = 0; i < 500; ++i)
  {
    scalars->InsertNextValue(static_cast<float>(200 + i % 10));
  }
  const bvviewer::VolumeClasses classes = VolumeClassifier::Classify(scalars);
  Check(classes.Valid, "three classes: valid");
  Check(classes.Background > 9.0 && classes.Background <= 100.0,
    "the background ends between the background and the soft values: " +
      std::to_string(classes.Background));
  Check(classes.Dense > 119.0 && classes.Dense <= 200.0,
    "the dense material starts between the soft and the dense values: " +
      std::to_string(classes.Dense));
  vtkNew<vtkFloatArray> constant;
  constant->InsertNextValue(5.0f);
  constant->InsertNextValue(5.0f);
  Check(!VolumeClassifier::Classify(constant).Valid, "a constant volume has no classes");
}

void TestCameraFraming()
{
  using bvviewer::CameraFraming;
  // Points around (10, 20, 30), seen from +z: the fit centres them.
  vtkNew<vtkCamera> camera;
  camera->SetViewAngle(30.0);
  const std::vector<double> points = { 8, 18, 30, 12, 22, 30, 8, 22, 30, 12, 18, 30 };
  const double direction[3] = { 0, 0, 1 }, up[3] = { 0, 1, 0 };
  Check(CameraFraming::Fit(camera, points, 0.0, direction, up, 4.0 / 3.0, 0.85), "Fit");
  const double* focal = camera->GetFocalPoint();
  Check(std::abs(focal[0] - 10.0) < 1e-6 && std::abs(focal[1] - 20.0) < 1e-6,
    "Fit centres the points");
  // The points span 4 in y: at 85 % of the height.
  const double halfHeight = camera->GetDistance() * std::tan(vtkMath::RadiansFromDegrees(15.0));
  Check(std::abs(2.0 / (halfHeight + 1e-12) - 0.85) < 0.05, "Fit fills 85 % of the height");

  // ImageBox on an image with a bright square at x 10..19, y 30..39 of 100x50.
  std::vector<unsigned char> rgb(3 * 100 * 50, 0);
  for (int y = 30; y < 40; ++y)
  {
    for (int x = 10; x < 20; ++x)
    {
      for (int c = 0; c < 3; ++c)
      {
        rgb[3 * (y * 100 + x) + c] = 200;
      }
    }
  }
  double box[4];
  Check(CameraFraming::ImageBox(rgb.data(), 100, 50, box), "ImageBox finds the square");
  Check(std::abs(box[0] + 0.8) < 1e-9 && std::abs(box[1] + 0.6) < 1e-9 &&
      std::abs(box[2] - 0.2) < 1e-9 && std::abs(box[3] - 0.6) < 1e-9,
    "ImageBox is the square's box in window coordinates");
  std::vector<unsigned char> black(3 * 100 * 50, 0);
  Check(!CameraFraming::ImageBox(black.data(), 100, 50, box), "ImageBox: nothing in black");
  const double before = camera->GetDistance();
  Check(CameraFraming::Refine(camera, box, 2.0, 0.85), "Refine moves the camera");
  Check(camera->GetDistance() < before, "Refine moves closer to a small box");
  const double centred[4] = { -0.85, 0.85, -0.5, 0.5 };
  Check(!CameraFraming::Refine(camera, centred, 2.0, 0.85), "Refine leaves a framed box");
  // The same trimmed box with a thin limb (a few bright pixels the trimmed
  // box leaves out) reaching the window's right edge: the camera moves back
  // until the limb is within FullFill.
  const double limb[4] = { -0.85, 1.0, -0.5, 0.5 };
  const double framed = camera->GetDistance();
  Check(CameraFraming::Refine(camera, centred, 2.0, 0.85, limb),
    "Refine ignores a limb at the edge");
  Check(std::abs(camera->GetDistance() / framed - 1.0 / CameraFraming::FullFill) < 1e-6,
    "Refine does not move back by 1 / FullFill for a limb at the edge");
  // ImageBox's full box: a block at x 10..59, y 10..39 and one bright pixel
  // at (95, 5), under the 0.5 % the trimmed box leaves out.
  std::vector<unsigned char> speck(3 * 100 * 50, 0);
  for (int y = 10; y < 40; ++y)
  {
    for (int x = 10; x < 60; ++x)
    {
      speck[3 * (y * 100 + x)] = speck[3 * (y * 100 + x) + 1] = speck[3 * (y * 100 + x) + 2] = 200;
    }
  }
  speck[3 * (5 * 100 + 95)] = speck[3 * (5 * 100 + 95) + 1] = speck[3 * (5 * 100 + 95) + 2] = 200;
  double trimmed[4], full[4];
  Check(CameraFraming::ImageBox(speck.data(), 100, 50, trimmed, full), "ImageBox with a speck");
  Check(std::abs(full[1] - 0.92) < 1e-9 && std::abs(full[2] + 0.8) < 1e-9 &&
      std::abs(trimmed[1] - 0.2) < 1e-9 && std::abs(trimmed[2] + 0.6) < 1e-9,
    "ImageBox's full box holds the speck, its trimmed box does not");
}

void TestCommandInterpreter()
{
  using bvviewer::Command;
  using bvviewer::CommandInterpreter;
  std::vector<Command> commands;
  std::string error;
  Check(CommandInterpreter::Parse("render 3; azimuth -30 # a comment; not a command\n"
                                  "\n  screenshot \"a b.png\"\nwindow\t1e2 50",
          "test.txt", commands, error),
    "a valid script parses: " + error);
  Check(commands.size() == 4, "four commands (the comment ends at the newline)");
  if (commands.size() == 4)
  {
    Check(commands[0].Name == "render" && commands[0].Arguments == std::vector<std::string>{ "3" },
      "render 3");
    Check(commands[1].Name == "azimuth" && commands[1].Arguments.at(0) == "-30", "azimuth -30");
    Check(commands[2].Name == "screenshot" && commands[2].Arguments.size() == 1 &&
        commands[2].Arguments[0] == "a b.png",
      "quotes keep blanks");
    Check(commands[2].Where == "test.txt:3", "the line is reported: " + commands[2].Where);
    Check(commands[3].Name == "window" && commands[3].Arguments.size() == 2, "a tab separates words");
  }
  commands.clear();
  Check(!CommandInterpreter::Parse("screenshot a b", "x", commands, error) &&
      error.find("usage: screenshot") != std::string::npos,
    "argument counts are checked: " + error);
  Check(!CommandInterpreter::Parse("render\nfrobnicate", "s.txt", commands, error) &&
      error.find("s.txt:2") != std::string::npos && error.find("frobnicate") != std::string::npos,
    "unknown commands are reported with their line: " + error);
  Check(!CommandInterpreter::Parse("screenshot \"open", "--commands", commands, error) &&
      error.find("unterminated") != std::string::npos,
    "unterminated quotes are reported: " + error);
  commands.clear();
  Check(CommandInterpreter::Parse("azimuth x", "--commands", commands, error) &&
      commands.size() == 1,
    "values are checked when run, not when parsed");
  double value = 0.0;
  Check(!CommandInterpreter::ToDouble(commands.at(0), 0, value, error) &&
      error.find("--commands #1") != std::string::npos,
    "a bad number names the command: " + error);
  bool on = false;
  Command toggle{ "skipping", { "toggle" }, "t" };
  Check(CommandInterpreter::ToSwitch(toggle, 0, true, on, error) && !on, "toggle flips");

  // Every key is bound to a command that parses.
  for (const auto& binding : bvviewer::KeyBindings::Bindings())
  {
    std::vector<Command> bound;
    Check(CommandInterpreter::Parse(binding.Command, "key", bound, error) && bound.size() == 1,
      "key " + binding.Key + ": '" + binding.Command + "' parses");
  }
  Check(bvviewer::KeyBindings::CommandFor("s") == "screenshot", "s takes a screenshot");
  Check(bvviewer::KeyBindings::CommandFor("F13").empty(), "unbound keys have no command");
  Check(CommandInterpreter::Help().find("window-move") != std::string::npos, "help lists commands");
}

void TestRawLayoutAndSlices()
{
  bvviewer::RawLayout layout;
  std::string error;
  Check(bvviewer::VolumeReader::ParseRawLayout("256x256x128xuint8", layout, error) &&
      layout.Dimensions[2] == 128 && layout.ScalarType == VTK_UNSIGNED_CHAR && layout.ValueSize == 1,
    "256x256x128xuint8");
  Check(bvviewer::VolumeReader::ParseRawLayout("4X5X6xFloat32", layout, error) &&
      layout.ScalarType == VTK_FLOAT && layout.ValueSize == 4,
    "case does not matter");
  Check(!bvviewer::VolumeReader::ParseRawLayout("256x256xuint8", layout, error), "2 dimensions");
  Check(!bvviewer::VolumeReader::ParseRawLayout("0x2x2xuint8", layout, error), "zero dimension");
  Check(!bvviewer::VolumeReader::ParseRawLayout("2x2x2xint64", layout, error), "unknown type");

  using bvviewer::SliceStackReader;
  Check(SliceStackReader::NaturalLess("slice2.png", "slice10.png"), "2 before 10");
  Check(!SliceStackReader::NaturalLess("slice10.png", "slice2.png"), "10 after 2");
  Check(SliceStackReader::NaturalLess("a007.tif", "a8.tif"), "leading zeros: 7 before 8");
  Check(SliceStackReader::NaturalLess("a.tif", "b.tif"), "plain text order");
  Check(SliceStackReader::IsSliceImage("x/Slice_001.TIFF") && !SliceStackReader::IsSliceImage("notes.txt"),
    "slice image extensions");

  std::string detectError;
  Check(bvviewer::VolumeReader::DetectFormat("head.nii.gz", detectError) == "nii", "nii.gz");
  Check(bvviewer::VolumeReader::DetectFormat("a.MHD", detectError) == "mha", "mhd");
  Check(bvviewer::VolumeReader::DetectFormat("a.xyz", detectError).empty() &&
      detectError.find("unknown file type") != std::string::npos,
    "unknown extensions are reported");
}
} // namespace

int main()
{
  TestTransferFunctionWindow();
  TestVolumeClassifier();
  TestCameraFraming();
  TestCommandInterpreter();
  TestRawLayoutAndSlices();
  if (Failures)
  {
    std::cout << Failures << " checks failed\n";
    return 1;
  }
  std::cout << "all checks passed\n";
  return 0;
}

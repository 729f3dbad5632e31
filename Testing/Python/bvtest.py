"""Helpers for BrickVertex's Python tests.

- render windows on a display opened with a short retry and handed to VTK
  (XOpenDisplay fails intermittently here and VTK aborts on its own failure);
- image capture and comparison through bv-image-compare, the project's single
  image comparison (OpenImageIO, the project's limits);
- VTK-style regression checks (-V baseline.png -T tempdir);
- skipping (exit code 125) for tests whose shared data is absent;
- a capture of VTK's warnings and errors, so tests fail on unexpected output.
"""

import ctypes
import json
import os
import subprocess
import sys
import time

import vtk  # noqa: F401  (loads the VTK modules the tests use)
from vtkmodules.vtkCommonCore import vtkLogger, vtkOutputWindow
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkWindowToImageFilter

SKIP = 125

_display = None


def display_id():
    """VTK's pointer string for this process's X display (opened once)."""
    global _display
    if _display is None:
        xlib = ctypes.CDLL("libX11.so.6")
        xlib.XOpenDisplay.restype = ctypes.c_void_p
        xlib.XOpenDisplay.argtypes = [ctypes.c_char_p]
        for _ in range(40):
            _display = xlib.XOpenDisplay(None)
            if _display:
                break
            time.sleep(0.025)
        if not _display:
            fail("cannot open X display %r" % os.environ.get("DISPLAY"))
    return "_%016x_p_void" % _display


def render_window(width=256, height=256):
    """An offscreen render window on this process's display, no MSAA."""
    window = vtkRenderWindow()
    window.SetDisplayId(display_id())
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(width, height)
    return window


def arguments(argv=None):
    """(baseline, tempdir) from VTK-style -V/-T arguments."""
    argv = sys.argv if argv is None else argv
    baseline = argv[argv.index("-V") + 1] if "-V" in argv else None
    temp = argv[argv.index("-T") + 1] if "-T" in argv else os.getcwd()
    return baseline, temp


def temp_path(name):
    return os.path.join(arguments()[1], name)


def capture(window, path, rerender=True):
    """Write the window's colour buffer to a PNG file; returns the path.
    Without `rerender`, the buffer of the last Render() (no frame of its own:
    for tests that count frames)."""
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetShouldRerender(bool(rerender))
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    return path


def compare(test_png, reference_png, diff_png=None, min_covered=1, background=(0, 0, 0)):
    """Compare two images with the project's limits. Returns a dict (see
    bvImageCompare.h: passed, covered, identical_fraction, major_fraction,
    max_difference, psnr, reason)."""
    tool = os.environ.get("BRICKVERTEX_IMAGE_COMPARE")
    if not tool:
        fail("BRICKVERTEX_IMAGE_COMPARE is not set (run the tests through ctest)")
    cmd = [tool, test_png, reference_png, "--json", "--min-covered", str(min_covered),
           "--background", ",".join(str(int(c)) for c in background)]
    if diff_png:
        cmd += ["--diff", diff_png]
    out = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if out.returncode not in (0, 1):
        fail("bv-image-compare failed: %s" % out.stderr.strip())
    result = json.loads(out.stdout.replace("Infinity", "1e999"))
    if (out.returncode == 0) != result["passed"]:
        fail("bv-image-compare exit status disagrees with its report")
    return result


def summary(result):
    return ("%s: covered %d px, identical %.3f%%, >2/255 %.4f%%, max %d/255, PSNR %s dB%s" % (
        "PASS" if result["passed"] else "FAIL", result["covered"],
        100.0 * result["identical_fraction"], 100.0 * result["major_fraction"],
        result["max_difference"], "inf" if result["psnr"] > 1e300 else "%.1f" % result["psnr"],
        "" if result["passed"] else " (%s)" % result["reason"]))


def regression(window, name, argv=None):
    """VTK-style regression check of the window against -V baseline. With
    BRICKVERTEX_UPDATE_BASELINES=1 rewrites the baseline instead."""
    baseline, temp = arguments(argv)
    if not baseline:
        fail("no baseline given (-V baseline.png)")
    test_png = capture(window, os.path.join(temp, name + ".png"))
    if os.environ.get("BRICKVERTEX_UPDATE_BASELINES") == "1":
        capture(window, baseline)
        print("baseline updated: %s" % baseline)
        return True
    if not os.path.exists(baseline):
        fail("baseline %s is missing (create it on purpose with "
             "BRICKVERTEX_UPDATE_BASELINES=1, see README)" % baseline)
    result = compare(test_png, baseline, os.path.join(temp, name + ".diff.png"))
    print("%s vs %s: %s" % (name, baseline, summary(result)))
    if not result["passed"]:
        fail("%s does not match its baseline" % name)
    return True


def shared_data(filename):
    """Path of a shared real data set; skips the test (exit 125) when absent,
    fails instead under BRICKVERTEX_REQUIRE_DATA=1 (CI)."""
    folder = os.environ.get("BRICKVERTEX_DATA_DIR", "")
    path = os.path.join(folder, filename)
    if folder and os.path.exists(path):
        return path
    if os.environ.get("BRICKVERTEX_REQUIRE_DATA") == "1":
        fail("data set %s is missing (BRICKVERTEX_REQUIRE_DATA=1)" % path)
    skip("data set %s is absent" % path)


def skip(message):
    print("skipped: %s" % message)
    sys.stdout.flush()
    sys.exit(SKIP)


def fail(message):
    print("ERROR: %s" % message)
    sys.stdout.flush()
    sys.exit(1)


def check(condition, message):
    """Fails the test with `message` unless `condition`."""
    if not condition:
        fail(message)


class VTKOutput(object):
    """Collects everything VTK prints while alive, so a test can fail on
    errors or warnings it did not expect.

        with VTKOutput() as out:
            ...
        out.errors, out.warnings: the messages; out.text: all of it
    """

    def __init__(self):
        self.errors, self.warnings, self.text = [], [], ""
        self._window = vtk.vtkStringOutputWindow()
        self._previous = None

    def __enter__(self):
        self._previous = vtkOutputWindow.GetInstance()
        self._previous.Register(None)
        vtkOutputWindow.SetInstance(self._window)
        # VTK also logs warnings and errors to stderr through vtkLogger.
        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
        return self

    def __exit__(self, *exc):
        self.text = self._window.GetOutput()
        vtkOutputWindow.SetInstance(self._previous)
        self._previous.UnRegister(None)
        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_INFO)
        messages = [m.strip() for m in self.text.split("\n\n") if m.strip()]
        self.errors = [m for m in messages if m.startswith("ERROR")]
        self.warnings = [m for m in messages if "Warning" in m.split(":")[0]]
        return False

"""Bad input: a clear message, a safe result, nothing left broken.

For each case the mapper renders (or refuses to) without crashing, leaves no
OpenGL error pending, prints no more than VTK's own mapper prints for the same
input (plus its own warning where one is expected), reports a fallback
reason, and the next valid render equals VTK's image:
no input, empty image data, no scalars, an empty opacity function (VTK adds
default points, the mapper falls back for that frame), negative and absurd
brick sizes (clamped with a warning), an unsupported scalar type (VTK_CHAR).
A context without transform feedback 2 (GL 3.3 core, the extension hidden
with Mesa's overrides) falls back with one warning in a subprocess."""
import ctypes
import os
import subprocess
import sys

import numpy as np
import vtk  # noqa: F401
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper
from vtkmodules.util.numpy_support import numpy_to_vtk

import bvscenes
import bvtest

gl = ctypes.CDLL("libGL.so.1")


def pending_gl_error(window):
    window.MakeCurrent()
    return gl.glGetError()


if "--no-transform-feedback" in sys.argv:
    # Child: the context reports GL 3.3 without ARB_transform_feedback2.
    scene = bvscenes.EqualityScene(bvscenes.phantom(dims=(64, 64, 48)), opacity="ramp", size=(96, 96))
    mapper = scene.configure(bvscenes.brick_mapper(8))
    reference_png = scene.render(scene.configure(vtkOpenGLGPUVolumeRayCastMapper()), "BadInput-no-tf-vtk")
    with bvtest.VTKOutput() as output:
        ours_png = scene.render(mapper, "BadInput-no-tf", frames=3)
    result = bvtest.compare(ours_png, reference_png)
    version = [l for l in scene.window.ReportCapabilities().split("\n") if "OpenGL version" in l]
    print("%s; fallback: %r; warnings: %d" % (version[0].strip() if version else "?",
                                             mapper.GetFallbackReason(), len(output.warnings)))
    bvtest.check("transform feedback" in mapper.GetFallbackReason(), "no fallback without TF2")
    bvtest.check(len([w for w in output.warnings if "transform feedback" in w]) == 1,
                 "expected exactly one warning, got: %s" % output.warnings)
    bvtest.check(result["passed"] and pending_gl_error(scene.window) == 0, "fallback image wrong")
    sys.exit(0)

image = bvscenes.phantom(dims=(64, 64, 48))


def empty_image():
    return vtkImageData()


def no_scalars():
    out = vtkImageData()
    out.SetDimensions(10, 10, 10)
    return out


def char_scalars():
    out = vtkImageData()
    out.SetDimensions(16, 16, 16)
    array = numpy_to_vtk(np.zeros(16 ** 3, np.int8), deep=1, array_type=vtk.VTK_CHAR)
    out.GetPointData().SetScalars(array)
    return out


CASES = [
    ("no-input", None, None, None),
    ("empty-image", empty_image, None, None),
    ("no-scalars", no_scalars, None, None),
    ("char-scalars", char_scalars, None, None),
    ("empty-opacity", None, "empty-opacity", None),
    ("negative-brick-size", None, None, -7),
    ("absurd-brick-size", None, None, 10 ** 9),
]
failures = []
for name, make_input, opacity, brick in CASES:
    scene = bvscenes.EqualityScene(image, opacity="ramp", size=(120, 120))
    mapper = scene.configure(bvscenes.brick_mapper(8))
    reference = scene.configure(vtkOpenGLGPUVolumeRayCastMapper())
    bad = make_input() if make_input else None
    with bvtest.VTKOutput() as ours:
        if brick is not None:
            mapper.SetBrickSize(brick)
        if name == "no-input":
            mapper.RemoveAllInputs()
        elif make_input:
            mapper.SetInputData(bad)
        if opacity:
            scene.opacity.RemoveAllPoints()
        scene.render(mapper, "BadInput-%s" % name)
    reason = mapper.GetFallbackReason()
    error = pending_gl_error(scene.window)
    with bvtest.VTKOutput() as theirs:
        if name == "no-input":
            reference.RemoveAllInputs()
        elif make_input:
            reference.SetInputData(bad)
        scene.render(reference, "BadInput-%s-vtk" % name)
    expected = set(bvscenes.message_text(m) for m in theirs.errors + theirs.warnings)
    extra = [m for m in ours.errors + ours.warnings if bvscenes.message_text(m) not in expected]
    own_warning = [m for m in extra if "BrickSize" in m]
    print("%-20s reason %-62r GL error %d, VTK printed %d, we %d (%d own warnings)" % (
        name, reason, error, len(theirs.errors + theirs.warnings), len(ours.errors + ours.warnings),
        len(own_warning)))
    ok = error == 0 and len(extra) == len(own_warning) and (brick is None) == (not own_warning)
    ok = ok and (brick is not None or not mapper.GetSkippingActive())
    # The next valid render equals VTK's.
    scene.opacity.DeepCopy(bvscenes.opacity_function(bvscenes.OPACITIES["ramp"]))
    mapper.SetInputData(image)
    reference.SetInputData(image)
    mapper.SetBrickSize(8)
    result = scene.compare(mapper, "BadInput-%s-recovered" % name, reference=reference)
    bvscenes.check_skipping(mapper, name + " recovered")
    ok = ok and result["passed"] and pending_gl_error(scene.window) == 0
    if not ok:
        failures.append(name)
bvtest.check(not failures, "bad input handled wrongly: %s" % ", ".join(failures))

# A context without transform feedback 2, in a child process.
env = dict(os.environ, MESA_GL_VERSION_OVERRIDE="3.3", MESA_GLSL_VERSION_OVERRIDE="330",
           MESA_EXTENSION_OVERRIDE="-GL_ARB_transform_feedback2")
child = subprocess.run([sys.executable, __file__, "--no-transform-feedback"] + sys.argv[1:], env=env,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
print(child.stdout.strip())
bvtest.check(child.returncode == 0, "the context without transform feedback was not handled")

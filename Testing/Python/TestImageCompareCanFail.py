"""The image comparison used by every image test can fail.

Renders a volume, then checks bv-image-compare against copies of that image:
identical passes; +3/255 in one region, 30 levels darker everywhere (which
VTK 9.2's own vtkRegressionTestImage lets through), +1/255 on every covered
pixel, a single pixel 9 levels off, and a blank image all fail; a difference
of 2/255 on a few pixels passes. Each failing comparison must also write its
difference image."""
import os

import numpy as np
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData

import bvtest
import scenes

window, _ = scenes.wavelet_scene(bvtest.render_window(200, 200))
window.Render()
reference = bvtest.capture(window, bvtest.temp_path("CompareReference.png"))


def save(pixels, name):
    h, w, _ = pixels.shape
    image = vtkImageData()
    image.SetDimensions(w, h, 1)
    image.GetPointData().SetScalars(numpy_to_vtk(pixels.reshape(-1, 3), deep=1))
    path = bvtest.temp_path(name)
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()
    return path


base = bvtest.read_png(reference)
covered = np.any(base != 0, axis=2)
bvtest.check(covered.sum() > 5000, "the volume covers only %d pixels" % covered.sum())


def variant(name, pixels, expect_pass):
    path = save(pixels, name + ".png")
    diff = bvtest.temp_path(name + ".diff.png")
    if os.path.exists(diff):
        os.remove(diff)
    result = bvtest.compare(path, reference, diff)
    print("%-16s %s" % (name, bvtest.summary(result)))
    bvtest.check(result["passed"] == expect_pass,
                 "%s: expected %s" % (name, "pass" if expect_pass else "failure"))
    if not expect_pass:
        bvtest.check(os.path.exists(diff), "%s: no difference image written" % name)
    return result


variant("identical", base, True)

region = base.copy()
ys, xs = np.nonzero(covered)
y0, x0 = int(np.median(ys)), int(np.median(xs))
patch = region[y0 - 20:y0 + 20, x0 - 20:x0 + 20].astype(int) + 3
region[y0 - 20:y0 + 20, x0 - 20:x0 + 20] = np.clip(patch, 0, 255)
variant("plus3-region", region, False)

darker = np.clip(base.astype(int) - 30, 0, 255).astype(np.uint8)
variant("darker30", darker, False)

plus1 = base.copy()
plus1[covered] = np.clip(plus1[covered].astype(int) + 1, 0, 255)
variant("plus1-everywhere", plus1, False)

one = base.copy()
one[y0, x0] = np.clip(one[y0, x0].astype(int) + 9, 0, 255)
variant("one-pixel-9", one, False)

variant("blank", np.zeros_like(base), False)

few = base.copy()
for k in range(5):
    few[ys[k * 97], xs[k * 97]] = np.clip(few[ys[k * 97], xs[k * 97]].astype(int) + 2, 0, 255)
variant("few-pixels-2", few, True)

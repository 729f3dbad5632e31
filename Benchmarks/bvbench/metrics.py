"""Image error and figures of merit.

compare() is the project's comparison (Testing/Support/bvImageCompare, README
"Image tests") restated in numpy, so that every timed frame can be compared
without writing files: per-channel absolute differences in 8-bit levels over
RGB, counted over the covered pixels (a pixel counts if it differs from the
background in either image). Two images are equal when >= 99.5 % of the
covered pixels are identical, at most 0.05 % differ by more than 2/255, and
none by more than 8/255. PSNR is over the covered pixels (infinite when
identical). The quick test checks this function against bv-image-compare.

Against the high-quality reference of the speed-accuracy sweep, PSNR is the
same covered-pixel PSNR and SSIM is skimage's structural similarity over the
whole RGB image (data range 255, 7x7 windows).

E = non-empty samples / samples taken; B = samples inside a surviving brick /
samples taken (both from separate counting frames, never timed).
"""
import json
import math
import os
import shutil
import subprocess
import tempfile

import numpy as np

LIMITS = {"min_identical_fraction": 0.995, "minor_level": 2, "max_major_fraction": 0.0005,
          "max_level": 8}


def compare(test, reference, background=(0, 0, 0), limits=LIMITS):
    """The project's comparison of two (h, w, 3) uint8 images: a dict with
    covered, identical_fraction, major_fraction, max_difference,
    mean_abs_difference, psnr and passed."""
    if test.shape != reference.shape:
        return {"passed": False, "covered": 0, "identical_fraction": 0.0, "major_fraction": 1.0,
                "max_difference": 255, "mean_abs_difference": 255.0, "psnr": 0.0,
                "reason": "image sizes differ"}
    bg = np.array(background, dtype=np.uint8)
    covered = ~(np.all(test == bg, axis=2) & np.all(reference == bg, axis=2))
    d = np.abs(test.astype(np.int16) - reference.astype(np.int16))[covered]
    n = int(covered.sum())
    per_pixel = d.max(axis=1) if n else np.zeros(0, dtype=np.int16)
    identical = int((per_pixel == 0).sum())
    major = int((per_pixel > limits["minor_level"]).sum())
    mse = float((d.astype(np.float64) ** 2).mean()) if n else 0.0
    result = {
        "covered": n,
        "identical_fraction": identical / n if n else 1.0,
        "major_fraction": major / n if n else 0.0,
        "max_difference": int(per_pixel.max()) if n else 0,
        "mean_abs_difference": float(d.mean()) if n else 0.0,
        "psnr": 10.0 * math.log10(255.0 ** 2 / mse) if mse > 0 else float("inf"),
    }
    result["passed"] = within_limits(result, limits)
    return result


def within_limits(result, limits=LIMITS):
    """Whether a comparison's figures are within the equality limits."""
    return (result["covered"] >= 1
            and result["identical_fraction"] >= limits["min_identical_fraction"]
            and result["major_fraction"] <= limits["max_major_fraction"]
            and result["max_difference"] <= limits["max_level"])


def worst(results):
    """The worst of several comparisons (one per view), as one comparison."""
    if not results:
        return None
    merged = {
        "views": len(results),
        "covered": min(r["covered"] for r in results),
        "identical_fraction": min(r["identical_fraction"] for r in results),
        "major_fraction": max(r["major_fraction"] for r in results),
        "max_difference": max(r["max_difference"] for r in results),
        "mean_abs_difference": max(r["mean_abs_difference"] for r in results),
        "psnr": min(r["psnr"] for r in results),
    }
    merged["passed"] = all(r["passed"] for r in results)
    return merged


def psnr_ssim(test, reference, background=(0, 0, 0)):
    """(covered-pixel PSNR, whole-image SSIM, max difference) of `test`
    against a reference image."""
    from skimage.metrics import structural_similarity
    c = compare(test, reference, background)
    ssim = float(structural_similarity(test, reference, channel_axis=2, data_range=255))
    return c["psnr"], ssim, c["max_difference"]


def pooled_psnr(results):
    """PSNR of the pooled squared error of several (psnr, covered) pairs."""
    total, weight = 0.0, 0
    for psnr, covered in results:
        mse = 0.0 if math.isinf(psnr) else 255.0 ** 2 / 10 ** (psnr / 10.0)
        total += mse * covered
        weight += covered
    mse = total / weight if weight else 0.0
    return 10.0 * math.log10(255.0 ** 2 / mse) if mse > 0 else float("inf")


def efficiency(taken, nonempty, in_visible):
    """(E, B) from summed counts; None where undefined (nonempty -1: MIP,
    MinIP; nothing taken)."""
    if not taken or taken <= 0:
        return None, None
    e = nonempty / taken if nonempty is not None and nonempty >= 0 else None
    b = in_visible / taken if in_visible is not None and in_visible >= 0 else None
    return e, b


def image_compare_tool():
    """Path of bv-image-compare, or None."""
    tool = os.environ.get("BRICKVERTEX_IMAGE_COMPARE")
    if tool and os.path.exists(tool):
        return tool
    build = os.environ.get("BRICKVERTEX_BUILD_DIR") or os.path.join(
        os.environ.get("BRICKVERTEX_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", "..")),
        "build")
    tool = os.path.join(build, "bin", "bv-image-compare")
    return tool if os.path.exists(tool) else shutil.which("bv-image-compare")


def write_png(path, pixels):
    """Write an (h, w, 3) uint8 array, top row first, as a PNG file."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkPNGWriter
    h, w, _ = pixels.shape
    image = vtkImageData()
    image.SetDimensions(w, h, 1)
    image.GetPointData().SetScalars(
        numpy_to_vtk(np.ascontiguousarray(pixels[::-1]).reshape(-1, 3), deep=True))
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()
    return path


def read_png(path):
    """A PNG file as an (h, w, 3) uint8 array, top row first."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    return pixels.reshape(h, w, -1)[::-1, :, :3].copy()


def compare_files_with_tool(test_png, reference_png, tool):
    """bv-image-compare's JSON report for two PNG files."""
    out = subprocess.run([tool, test_png, reference_png, "--json"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    if out.returncode not in (0, 1):
        raise RuntimeError("bv-image-compare failed: %s" % out.stderr.strip())
    return json.loads(out.stdout)


def compare_with_tool(test, reference, tool):
    """bv-image-compare's JSON report for two arrays (written to PNG files)."""
    folder = tempfile.mkdtemp(prefix="bvbench-compare-")
    try:
        paths = [write_png(os.path.join(folder, name + ".png"), pixels)
                 for name, pixels in (("test", test), ("reference", reference))]
        return compare_files_with_tool(paths[0], paths[1], tool)
    finally:
        shutil.rmtree(folder, ignore_errors=True)

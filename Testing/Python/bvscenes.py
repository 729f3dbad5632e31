"""Scenes for BrickVertex's image-equality tests.

EqualityScene renders one volume with two mappers at identical settings in the
same window (so that window resources such as VTK's jitter noise texture are
shared) and compares the images with the project's limits.
"""
import os

import vtk  # noqa: F401
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer, vtkVolume,
                                         vtkVolumeProperty)
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper

import brickvertex
import bvtest

# Value-space helpers: phantom values live in [0, 255] before the source's
# ValueScale/ValueShift; transfer functions are written in that space and
# mapped to the data's.
TYPES = {
    # name: (VTK type, scale, shift)
    "uint8": (vtk.VTK_UNSIGNED_CHAR, 1.0, 0.0),
    "int16": (vtk.VTK_SHORT, 100.0, -12000.0),
    "uint16": (vtk.VTK_UNSIGNED_SHORT, 250.0, 0.0),
    "float": (vtk.VTK_FLOAT, 0.01, -1.0),
}

# Opacity functions in phantom value space: lists of (value, opacity).
OPACITIES = {
    "step": [(0, 0.0), (150, 0.0), (151, 0.6), (255, 0.6)],
    "ramp": [(0, 0.0), (60, 0.0), (100, 0.04), (180, 0.1), (230, 0.8), (255, 0.9)],
    "interior": [(0, 0.0), (180, 0.0), (230, 0.6), (255, 0.9)],
    "band": [(0, 0.0), (92, 0.0), (100, 0.5), (108, 0.0), (255, 0.0)],
    "decreasing": [(0, 0.0), (60, 0.0), (80, 0.6), (150, 0.0), (255, 0.0)],
    "transparent": [(0, 0.0), (255, 0.0)],
    "opaque": [(0, 1.0), (255, 1.0)],
}

COLORS = [(0, 0.0, 0.0, 0.0), (90, 0.55, 0.55, 0.6), (215, 1.0, 0.7, 0.3), (250, 1.0, 1.0, 0.9)]


def phantom(kind="engine", dtype="uint8", dims=(128, 128, 96), blobs=40, seed=1):
    """A vtkSparseVolumeSource output (vtkImageData)."""
    vtk_type, scale, shift = TYPES[dtype]
    source = brickvertex.vtkSparseVolumeSource()
    source.SetPhantom({"engine": 0, "blobs": 1}[kind])
    source.SetDimensions(*dims)
    source.SetOutputScalarType(vtk_type)
    source.SetValueScale(scale)
    source.SetValueShift(shift)
    source.SetNumberOfBlobs(blobs)
    source.SetSeed(seed)
    source.Update()
    return source.GetOutput()


def message_text(message):
    """A VTK message without the object's class and address (which differ
    between two mappers printing the same thing)."""
    import re
    return re.sub(r"\w+ \(0x[0-9a-f]+\)", "", message.split(":", 1)[-1]).strip()


def opacity_function(points, dtype="uint8"):
    _, scale, shift = TYPES[dtype]
    function = vtkPiecewiseFunction()
    for value, alpha in points:
        function.AddPoint(value * scale + shift, alpha)
    return function


def color_function(dtype="uint8"):
    _, scale, shift = TYPES[dtype]
    function = vtkColorTransferFunction()
    for value, r, g, b in COLORS:
        function.AddRGBPoint(value * scale + shift, r, g, b)
    return function


CAMERAS = {
    # name: (position, focal point, view up) relative to the volume's bounds
    # (fractions of its size from its centre), parallel projection
    "outside": ((1.6, -1.1, 1.4), (0.0, 0.0, 0.0), (0, 0, 1), False),
    "front": ((0.0, -2.2, 0.2), (0.0, 0.0, 0.0), (0, 0, 1), False),
    "grazing": ((2.2, 0.05, 0.35), (0.0, 0.0, 0.33), (0, 0, 1), False),
    # inside the volume, in the air above the engine block
    "inside": ((0.05, -0.3, 0.38), (0.0, 0.5, -0.2), (0, 0, 1), False),
    # inside the engine block's aluminium (a visible brick under "ramp")
    "inside-brick": ((0.0, -0.16, -0.05), (0.0, 0.6, 0.0), (0, 0, 1), False),
    "parallel": ((1.2, -1.5, 1.0), (0.0, 0.0, 0.0), (0, 0, 1), True),
}


class EqualityScene(object):
    """One window, one volume, and the mappers to compare on it."""

    def __init__(self, image, opacity="ramp", dtype="uint8", camera="outside", size=(256, 256),
                 sample_distance=0.5, shade=True, interpolation="linear", jitter=False,
                 background=(0, 0, 0)):
        self.image = image
        self.dtype = dtype
        self.background = background
        self.window = bvtest.render_window(*size)
        self.renderer = vtkRenderer()
        self.renderer.SetBackground(*[c / 255.0 for c in background])
        self.window.AddRenderer(self.renderer)
        self.opacity = opacity_function(OPACITIES[opacity] if isinstance(opacity, str) else opacity,
                                        dtype)
        self.property = vtkVolumeProperty()
        self.property.SetColor(color_function(dtype))
        self.property.SetScalarOpacity(self.opacity)
        if interpolation == "linear":
            self.property.SetInterpolationTypeToLinear()
        else:
            self.property.SetInterpolationTypeToNearest()
        self.property.SetShade(shade)
        self.volume = vtkVolume()
        self.volume.SetProperty(self.property)
        self.renderer.AddVolume(self.volume)
        self.sample_distance = sample_distance
        self.jitter = jitter
        self.set_camera(camera)

    def set_camera(self, name):
        position, focal, up, parallel = CAMERAS[name]
        b = self.image.GetBounds()
        centre = [(b[2 * i] + b[2 * i + 1]) / 2.0 for i in range(3)]
        size = [b[2 * i + 1] - b[2 * i] for i in range(3)]
        camera = self.renderer.GetActiveCamera()
        camera.SetPosition(*[centre[i] + position[i] * size[i] for i in range(3)])
        camera.SetFocalPoint(*[centre[i] + focal[i] * size[i] for i in range(3)])
        camera.SetViewUp(*up)
        camera.SetParallelProjection(parallel)
        camera.SetViewAngle(40)
        if parallel:
            camera.SetParallelScale(0.7 * max(size))
        if name.startswith("inside"):
            self.renderer.ResetCameraClippingRange(*b)
            camera.SetClippingRange(0.5, 4.0 * max(size))
        else:
            self.renderer.ResetCameraClippingRange(*b)

    def configure(self, mapper, data=None):
        mapper.SetInputData(data if data is not None else self.image)
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetSampleDistance(self.sample_distance)
        mapper.SetUseJittering(1 if self.jitter else 0)
        return mapper

    def render(self, mapper, name, frames=1, rerender=True):
        """Render `frames` frames with `mapper` and write the last; returns
        its path. Without `rerender`, the capture renders no frame of its own
        (exactly `frames` frames)."""
        self.volume.SetMapper(mapper)
        for _ in range(frames):
            self.window.Render()
        return bvtest.capture(self.window, bvtest.temp_path(name + ".png"), rerender)

    def compare(self, mapper, name, reference=None, min_covered=1, frames=1):
        """Render VTK's mapper (or `reference`) and `mapper`, compare.
        Returns the comparison dict. Fails if `mapper` makes VTK print an
        error or warning that VTK's own mapper did not print for the scene."""
        reference = reference or self.configure(vtkOpenGLGPUVolumeRayCastMapper())
        with bvtest.VTKOutput() as vtk_output:
            ref_png = self.render(reference, name + ".vtk", frames)
        with bvtest.VTKOutput() as our_output:
            test_png = self.render(mapper, name + ".bv", frames)
        expected = set(message_text(m) for m in vtk_output.errors + vtk_output.warnings)
        extra = [m for m in our_output.errors + our_output.warnings if message_text(m) not in expected]
        bvtest.check(not extra, "%s: the mapper printed what VTK's did not:\n%s" % (name, "\n".join(extra)))
        return bvtest.compare(test_png, ref_png, bvtest.temp_path(name + ".diff.png"),
                              min_covered=min_covered, background=self.background)


# Case setups shared by the suites: setup(mapper, scene), applied to both
# mappers of a comparison.
def blend(name, extra=None):
    """Blend mode SetBlendModeTo<name>, then extra(mapper, scene)."""
    def setup(mapper, scene):
        getattr(mapper, "SetBlendModeTo" + name)()
        if extra:
            extra(mapper, scene)
    return setup


def contours(*values):
    """The volume property's isosurface values."""
    def setup(mapper, scene):
        scene.property.GetIsoSurfaceValues().SetNumberOfContours(len(values))
        for i, v in enumerate(values):
            scene.property.GetIsoSurfaceValues().SetValue(i, v)
    return setup


def equal(scene, name, setup=None, brick=8, expect="some", reason=None, min_covered=1, frames=1,
          identical=False):
    """Render `scene` with VTK's mapper and a BrickVertex mapper, both passed
    through setup(mapper, scene) first, and check: images equal (`identical`:
    every pixel, not only by the project's rule), and either skipping active
    as `expect` says, or (reason given) the fallback with that reason.
    Returns the comparison."""
    mapper = scene.configure(brick_mapper(brick))
    reference = scene.configure(vtkOpenGLGPUVolumeRayCastMapper())
    if setup:
        setup(reference, scene)
        setup(mapper, scene)
    result = scene.compare(mapper, name, reference=reference, min_covered=min_covered,
                           frames=frames)
    if reason is None:
        total, visible = check_skipping(mapper, name, expect, requested=brick)
        state = "skip %d/%d" % (visible, total)
    else:
        bvtest.check(not mapper.GetSkippingActive() and reason in mapper.GetFallbackReason(),
                     "%s: expected a fallback for %r, got skipping=%d reason=%r" % (
                         name, reason, mapper.GetSkippingActive(), mapper.GetFallbackReason()))
        state = "fallback: %s" % mapper.GetFallbackReason()
    print("%-44s %s  [%s]" % (name, bvtest.summary(result), state))
    if identical and result["max_difference"] != 0:
        result = dict(result, passed=False)
        print("%s: %d/255 off somewhere, expected every pixel identical" % (name, result["max_difference"]))
    return result, mapper


def run_cases(cases):
    """Run equal() over (name, scene factory, keyword arguments) cases;
    fails listing every case whose images differ."""
    failures = []
    for name, make_scene, kwargs in cases:
        result, _ = equal(make_scene(), name, **kwargs)
        if not result["passed"]:
            failures.append(name)
    bvtest.check(not failures, "images differ from VTK's: %s" % ", ".join(failures))
    print("%d cases equal to vtkOpenGLGPUVolumeRayCastMapper" % len(cases))


# BRICKVERTEX_TEST_VARIANT runs a suite again with leaping forced wherever a
# culled brick lies between visible ones ("leap") and/or the automatic brick
# size instead of the one a case names ("auto"; sizes above the automatic
# candidates, which cases use for a volume in one brick, are kept), e.g.
# "leap-auto".
VARIANT = os.environ.get("BRICKVERTEX_TEST_VARIANT", "")


def brick_mapper(brick_size=0):
    mapper = brickvertex.vtkBrickVertexVolumeMapper()
    automatic = "auto" in VARIANT and brick_size <= 32  # LargestAutomaticBrickSize
    mapper.SetBrickSize(0 if automatic else brick_size)
    if "leap" in VARIANT:
        mapper.SetInteriorLeapingThreshold(-1.0)
    return mapper


def check_skipping(mapper, name, expect_visible="some", requested=None):
    """The last frame of `mapper` really skipped: skipping active and (for
    expect_visible="some") 0 < visible bricks < bricks; "none": no brick
    visible; "all": every brick visible, so the mapper did no skipping work
    and said so."""
    total, visible = mapper.GetNumberOfBricks(), mapper.GetNumberOfVisibleBricks()
    if ("auto" in VARIANT and requested is not None and expect_visible in ("some", "all")
            and mapper.GetBrickSize() != requested):
        # The automatic size (fitted to this machine's frame times) is not the
        # case's: whether some or all bricks are visible depends on it. The
        # state must be consistent with the count at the size in use.
        expect_visible = "all" if visible == total else "some"
    if expect_visible == "all":
        bvtest.check(visible == total, "%s: %d of %d bricks visible, expected all" % (name, visible, total))
        bvtest.check(not mapper.GetSkippingActive() and "every brick is visible" in mapper.GetFallbackReason(),
                     "%s: all bricks visible, yet skipping=%d reason=%r" % (
                         name, mapper.GetSkippingActive(), mapper.GetFallbackReason()))
        return total, visible
    bvtest.check(mapper.GetSkippingActive(),
                 "%s: skipping was not active (%s)" % (name, mapper.GetFallbackReason()))
    if expect_visible == "some":
        bvtest.check(0 < visible < total, "%s: %d of %d bricks visible" % (name, visible, total))
    elif expect_visible == "none":
        bvtest.check(visible == 0, "%s: %d of %d bricks visible, expected none" % (name, visible, total))
    return total, visible

"""One window, renderer, volume and property per scene, shared by every
method rendered in it (so window resources such as VTK's jitter noise texture
are the same for all), and the frame primitives: a timed render, a read-back.

Timing: a frame is vtkRenderWindow::Render() followed by WaitForCompletion()
(glFinish), measured with the wall clock: on llvmpipe the work happens on the
CPU, and glFinish makes sure it has.
"""
import ctypes
import math
import os
import time

import vtk  # noqa: F401
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderWindow, vtkRenderer,
                                         vtkVolume, vtkVolumeProperty, vtkWindowToImageFilter)
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction

from . import scenes

_display = None


def display_id():
    """VTK's pointer string for this process's X display, opened once with a
    short retry (XOpenDisplay fails intermittently here, and VTK aborts the
    process when its own call fails)."""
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
            raise RuntimeError("cannot open X display %r" % os.environ.get("DISPLAY"))
    return "_%016x_p_void" % _display


def render_window(width, height):
    """An off-screen window without multisampling."""
    window = vtkRenderWindow()
    window.SetDisplayId(display_id())
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(width, height)
    return window


def set_function(function, points):
    function.RemoveAllPoints()
    for value, alpha in points:
        function.AddPoint(value, alpha)


class Stage(object):
    """The scene's window with one volume; methods are swapped in by mapper."""

    def __init__(self, image, scene, window=None, jitter=False, image_sample_distance=1.0):
        self.image = image
        self.scene = scene
        width, height = window or scene.window
        self.window = render_window(width, height)
        self.renderer = vtkRenderer()
        self.renderer.SetBackground(0, 0, 0)
        self.window.AddRenderer(self.renderer)
        self.opacity = vtkPiecewiseFunction()
        set_function(self.opacity, scene.opacity)
        colour = vtkColorTransferFunction()
        for value, r, g, b in scenes.ramp_colours(scene.opacity):
            colour.AddRGBPoint(value, r, g, b)
        self.property = vtkVolumeProperty()
        self.property.SetColor(colour)
        self.property.SetScalarOpacity(self.opacity)
        self.property.SetInterpolationTypeToLinear()
        self.property.SetShade(scene.shade)
        self.volume = vtkVolume()
        self.volume.SetProperty(self.property)
        self.renderer.AddVolume(self.volume)
        self.spacing = min(image.GetSpacing())
        self.sample_distance = scene.sample_distance * self.spacing
        self.jitter = jitter
        self.image_sample_distance = image_sample_distance
        self._grabber = None
        self.set_view(0)

    # -- camera -------------------------------------------------------------
    def set_view(self, index):
        """Orbit position `index` of scene.views: the scene's direction turned
        by index * 360 / views degrees about the z axis, the box fitted to the
        window (ResetCamera) and zoomed by scene.zoom."""
        b = self.image.GetBounds()
        centre = [(b[2 * i] + b[2 * i + 1]) / 2.0 for i in range(3)]
        size = [b[2 * i + 1] - b[2 * i] for i in range(3)]
        angle = 2.0 * math.pi * index / max(self.scene.views, 1)
        dx, dy, dz = self.scene.direction
        dx, dy = dx * math.cos(angle) - dy * math.sin(angle), dx * math.sin(angle) + dy * math.cos(angle)
        camera = self.renderer.GetActiveCamera()
        camera.SetFocalPoint(*centre)
        camera.SetPosition(centre[0] + dx * size[0], centre[1] + dy * size[1], centre[2] + dz * size[2])
        camera.SetViewUp(0, 0, 1)
        camera.SetViewAngle(30)
        camera.ParallelProjectionOff()
        self.renderer.ResetCamera(*b)
        camera.Zoom(self.scene.zoom)
        self.renderer.ResetCameraClippingRange(*b)

    # -- mappers ------------------------------------------------------------
    def configure(self, mapper, method):
        """Give `mapper` this stage's input and sampling settings."""
        mapper.SetInputData(self.image)
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetSampleDistance(self.sample_distance)
        if method.family in ("baseline", "brickvertex"):
            mapper.SetUseJittering(1 if self.jitter else 0)
            mapper.SetImageSampleDistance(self.image_sample_distance)
        elif method.family == "cpu":
            mapper.SetImageSampleDistance(self.image_sample_distance)
        return mapper

    def set_sampling(self, mappers, sample_distance_voxels=None, image_sample_distance=None,
                     jitter=None):
        """Change the sampling of the stage and of its GPU mappers [(method, mapper)]."""
        if sample_distance_voxels is not None:
            self.sample_distance = sample_distance_voxels * self.spacing
        if image_sample_distance is not None:
            self.image_sample_distance = image_sample_distance
        if jitter is not None:
            self.jitter = jitter
        for method, mapper in mappers:
            self.configure(mapper, method)

    def set_opacity(self, points):
        set_function(self.opacity, points)

    # -- frames -------------------------------------------------------------
    def render(self, mapper):
        """Render one frame with `mapper`; returns its wall time in ms
        (Render + glFinish)."""
        if self.volume.GetMapper() is not mapper:
            self.volume.SetMapper(mapper)
        start = time.perf_counter()
        self.window.Render()
        self.window.WaitForCompletion()
        return 1000.0 * (time.perf_counter() - start)

    def grab(self):
        """The last frame's colour buffer as an (h, w, 3) uint8 array, top row
        first (read back, not re-rendered)."""
        if self._grabber is None:
            self._grabber = vtkWindowToImageFilter()
            self._grabber.SetInput(self.window)
            self._grabber.SetInputBufferTypeToRGB()
            self._grabber.ReadFrontBufferOff()
            self._grabber.ShouldRerenderOff()
        self._grabber.Modified()
        self._grabber.Update()
        image = self._grabber.GetOutput()
        w, h, _ = image.GetDimensions()
        pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, 3)
        return pixels[::-1].copy()

    def capabilities(self):
        """The OpenGL vendor, renderer and version strings of this window."""
        report = self.window.ReportCapabilities() or ""
        facts = {}
        for line in report.splitlines():
            for key in ("vendor", "renderer", "version"):
                tag = "OpenGL %s string:" % key
                if line.strip().startswith(tag):
                    facts[key] = line.split(":", 1)[1].strip()
        return facts

    def close(self):
        self.volume.SetMapper(None)
        self.window.Finalize()

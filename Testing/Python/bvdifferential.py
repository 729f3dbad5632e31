"""Differential scenes: one scene rendered with VTK's GPU ray caster, with
vtkBrickVertexVolumeMapper constructed directly and with the one the
object-factory override makes, compared frame by frame by the project's
rule. A scene is a generator scene(ctx) as the fuzzer's scene programs are
(Testing/Fuzz/bvfuzz/runtime.py: ctx.mapper, ctx.new_mapper(),
ctx.renderer()), yielding once per step; every step is rendered twice."""
import os
import sys

import vtk  # noqa: F401

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Fuzz"))
import bvtest  # noqa: E402
from bvfuzz import runtime  # noqa: E402

MODES = ("vtk", "bv", "factory")


def registry(scenes, default_size=(160, 160)):
    """A decorator @scene(group, size) registering scene functions in the
    dict `scenes` (name -> (group, size, function))."""
    def scene(group, size=default_size):
        def register(function):
            scenes[function.__name__] = (group, size, function)
            return function
        return register
    return scene


def volume_property(opacity, colors, shade=False, linear=True, gradient=None):
    """A vtkVolumeProperty from opacity and colour points (bvfuzz.runtime's
    piecewise() and colors()), optionally shaded, linear, with a gradient
    opacity."""
    prop = vtk.vtkVolumeProperty()
    prop.SetScalarOpacity(runtime.piecewise(opacity))
    prop.SetColor(runtime.colors(colors))
    prop.SetShade(1 if shade else 0)
    if linear:
        prop.SetInterpolationTypeToLinear()
    if gradient:
        prop.SetGradientOpacity(runtime.piecewise(gradient))
    return prop


def sphere_actor(center, radius, color=(1, 1, 1), opacity=1.0):
    """A polygonal sphere actor (opaque, or translucent with opacity < 1)."""
    source = vtk.vtkSphereSource()
    source.SetCenter(*center)
    source.SetRadius(radius)
    source.SetThetaResolution(24)
    source.SetPhiResolution(24)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(source.GetOutputPort())
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*color)
    actor.GetProperty().SetOpacity(opacity)
    return actor


def peeled_renderer(ctx, viewport, background, camera_of, volume):
    """A renderer at `viewport` sharing `camera_of`'s camera, peeling depth
    for volumes too (as VTK's TestGPURayCastCellData sets it up), showing
    `volume`."""
    renderer = ctx.renderer(viewport, background=background)
    renderer.SetActiveCamera(camera_of.GetActiveCamera())
    renderer.SetUseDepthPeeling(1)
    renderer.SetOcclusionRatio(0.0)
    renderer.SetMaximumNumberOfPeels(5)
    renderer.SetUseDepthPeelingForVolumes(True)
    renderer.AddVolume(volume)
    return renderer


def state_text(state):
    if state.get("skipping"):
        return "skip %s/%s" % (state["visible"], state["bricks"])
    return "fallback: %s" % state.get("reason")


def run_scene(name, size, function, folder, modes=MODES, require_reason=True):
    """Render `function` with each of `modes` (the first is the reference)
    in one window; returns a list of failure descriptions (empty when every
    frame equals the reference's by bvtest.compare, nothing was printed or
    left in GL that the reference did not, and, with require_reason, every
    frame without skipping gave a fallback reason)."""
    window = bvtest.render_window(*size)
    result = {"modes": []}
    out = os.path.join(folder, name)
    os.makedirs(out, exist_ok=True)
    for mode in modes:
        runtime.render_mode(function, window, mode, out, result, lambda: None)
    failures = []
    reference = result["modes"][0]
    for other in result["modes"][1:]:
        comparisons = runtime.compare_modes(result, other["mode"], reference["mode"],
                                            reference.get("background", (0, 0, 0)))
        for k, c in enumerate(comparisons):
            frame = other["frames"][k]
            states = frame.get("mappers") or [frame]
            print("%-44s %-7s frame %d: %s  [%s]" % (name, other["mode"], k, bvtest.summary(c),
                                                     "; ".join(state_text(s) for s in states)))
            if not c["passed"]:
                failures.append("%s (%s, frame %d): %s" % (name, other["mode"], k, c["reason"]))
            extra_gl = set(frame["gl_errors"]) - set(reference["frames"][k]["gl_errors"])
            if extra_gl:
                failures.append("%s (%s, frame %d): GL errors left %s" % (name, other["mode"], k, sorted(extra_gl)))
            if require_reason and any(s and not s.get("skipping") and not s.get("reason") for s in states):
                failures.append("%s (%s, frame %d): no skipping and no fallback reason" % (name, other["mode"], k))
        extra = [m for m in other["messages"] if m not in reference["messages"]]
        if extra:
            failures.append("%s (%s): printed what %s did not: %s" % (name, other["mode"], reference["mode"], extra))
    window.Finalize()
    return failures, result

"""Runs one scene: every method in one window, interleaved over the orbit.

For a speed scene, in this order:
1. warm-up: two frames per method at the first view (shader compilation,
   brick build, first cull; the first frame's time is kept as first_frame_ms);
2. timing: the interleaved orbit (timing.orbit); every timed frame is read
   back and compared with the baseline's frame at the same view (the
   project's comparison, metrics.compare), and the worst view is kept;
3. memory of each method's bricks (memory.brick_memory);
4. counting: separate, untimed counting frames for this mapper's methods
   (and for a skipping-off instance, whose counts are VTK's ray caster's: the
   baseline's E and B) at scene.count_views orbit positions;
5. re-cull: for each of this mapper's skipping methods in turn, a fresh
   mapper rendered alone through scene.cull_edits opacity edits (alternating
   a slightly shifted opacity and the scene's own); the mapper's own cull
   timer (glFinish-bracketed) is read (recull() says why alone).

Rows are plain dicts (results.SPEED_FIELDS documents them).
"""
import os
import statistics
import time

import numpy as np
import vtk  # noqa: F401
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkLogger, vtkOutputWindow
from vtkmodules.vtkCommonDataModel import vtkImageData

from . import memory, methods as methods_, metrics, scenes, timing
from .stage import Stage


class VTKMessages(object):
    """Collects what VTK prints while alive (errors, warnings)."""

    def __init__(self):
        self.window = vtk.vtkStringOutputWindow()
        self.previous = None
        self.errors, self.warnings = [], []

    def __enter__(self):
        self.previous = vtkOutputWindow.GetInstance()
        self.previous.Register(None)
        vtkOutputWindow.SetInstance(self.window)
        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
        return self

    def __exit__(self, *exc):
        text = self.window.GetOutput()
        vtkOutputWindow.SetInstance(self.previous)
        self.previous.UnRegister(None)
        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_INFO)
        messages = [m.strip() for m in text.split("\n\n") if m.strip()]
        self.errors = [m for m in messages if m.startswith("ERROR")]
        self.warnings = [m for m in messages if "Warning" in m.split(":")[0]]
        return False


def frame_cost(scene, facts=None, window=None):
    """A rough relative cost of one frame of `scene` (1.0: 384^2 window,
    256-voxel-deep volume at half a voxel), for the progress bar's weights and
    the plan's time estimate."""
    w, h = window or scene.window
    depth = max(facts["dims"]) if facts else max(scene.dims or (256,))
    return (w * h) / (384.0 * 384.0) * (depth / 256.0) * (0.5 / scene.sample_distance) ** 0.8


def sampling_cost(sample_distance, image_sample_distance):
    """Relative cost of a frame at these sampling settings (1.0 at half a
    voxel and image sample distance 1)."""
    return (0.5 / sample_distance) ** 0.9 / image_sample_distance ** 2


def speed_frames(scene, methods):
    """Frames a speed scene renders: warm-up, timing, counting, re-cull."""
    bv = [m for m in methods if m.counts]
    skipping = [m for m in bv if m.skipping]
    timed = sum(len(range(0, scene.views, m.view_stride)) for m in methods)
    counter = 0 if any(not m.skipping for m in bv) else 1
    return (2 * len(methods) + timed + scene.count_views * (len(bv) + counter)
            + (scene.cull_edits + 1) * len(skipping) * (1 if scene.cull_edits else 0))


def count_views(scene):
    n = max(1, min(scene.count_views, scene.views))
    return sorted(set(int(round(i * scene.views / float(n))) % scene.views for i in range(n)))


def ray_grid(stage):
    w, h = stage.window.GetSize()
    isd = stage.image_sample_distance
    return int(w / isd), int(h / isd)


def mapper_state(method, mapper):
    """Brick and skipping state of a BrickVertex mapper after its last frame."""
    if method.family != "brickvertex":
        return {}
    state = {"brick_size": mapper.GetBrickSize(), "bricks": mapper.GetNumberOfBricks(),
             "skipping_active": bool(mapper.GetSkippingActive()),
             "fallback_reason": mapper.GetFallbackReason() or None,
             "build_ms": mapper.GetLastBrickBuildTime() if mapper.GetBrickBuildCount() else None,
             "build_count": mapper.GetBrickBuildCount()}
    state["visible_bricks"] = mapper.GetNumberOfVisibleBricks() if state["bricks"] else None
    if hasattr(mapper, "GetInteriorLeapingActive"):
        # whether the last frame leaped (the cost model decides per opacity)
        state["interior_leaping"] = bool(mapper.GetInteriorLeapingActive())
    elif hasattr(mapper, "GetInteriorLeaping"):
        state["interior_leaping"] = bool(mapper.GetInteriorLeaping())
    return state


def count_frame(stage, mapper, keep_pixels=False):
    """One counting frame (never timed): (taken, non-empty, in visible bricks,
    per-pixel array or None)."""
    mapper.SampleCountingOn()
    stage.render(mapper)
    taken = mapper.GetLastSampleCount()
    nonempty = mapper.GetLastNonEmptySampleCount()
    in_visible = mapper.GetLastInVisibleBrickSampleCount()
    pixels = None
    if keep_pixels:
        image = vtkImageData()
        if mapper.GetLastSamplesPerPixel(image):
            w, h, _ = image.GetDimensions()
            pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w)[::-1].copy()
    mapper.SampleCountingOff()
    return taken, nonempty, in_visible, pixels


def recull(stage, method, scene, mapper=None):
    """Times the re-cull after scene.cull_edits opacity edits (alternating a
    slightly shifted opacity and the scene's own) with a fresh mapper of
    `method` (or `mapper`), rendered alone: returns the mapper's cull times in
    ms (its own glFinish-bracketed timer) for the edits that re-culled.

    Alone, because with several BrickVertex mappers culling in turn in one
    window, VTK's shader cache re-links the shared cull program whenever
    another mapper's transform-feedback object is passed
    (vtkOpenGLShaderCache::ReadyShaderProgram): the re-link would be timed as
    part of the cull, and the other mapper's vertex-array object is left
    bound to the old program (VTK prints "attempt to add attribute when not
    ready"). The orbit's frames do not cull (the opacity does not change)."""
    fresh = mapper is None
    if fresh:
        mapper = stage.configure(method.create(), method)
    stage.set_view(0)
    stage.set_opacity(scene.opacity)
    stage.render(mapper)
    times = []
    edited = scenes.edited_opacity(scene.opacity)
    for edit in range(scene.cull_edits):
        stage.set_opacity(edited if edit % 2 == 0 else scene.opacity)
        before = mapper.GetCullCount()
        stage.render(mapper)
        if mapper.GetCullCount() > before:
            times.append(mapper.GetLastCullTime())
    stage.set_opacity(scene.opacity)
    if fresh:
        stage.volume.SetMapper(None)
        mapper.ReleaseGraphicsResources(stage.window)
    return times


SAVED_IMAGES = ("vtk-gpu", "bv-auto", "vtk-fixedpoint", "vtk-smart")


def run_speed_scene(scene, image, methods, progress, weight=1.0, images=None):
    """Measure `methods` on `scene`; returns (scene record, rows, heat maps).
    With `images` (a folder), the first orbit position's frames of the
    methods in SAVED_IMAGES are written there as <scene>.<method>.png."""
    started = time.time()
    load_start = os.getloadavg()
    facts = scenes.volume_facts(image)
    rows, heatmaps = [], {}
    with VTKMessages() as messages:
        stage = Stage(image, scene)
        entries = [(m, stage.configure(m.create(), m)) for m in methods]
        by_key = {m.key: (m, mp) for m, mp in entries}
        baseline_key = next((m.key for m in methods if m.family == "baseline"), None)

        # 1. warm-up
        first, warm_image = {}, {}
        stage.set_view(0)
        for method, mapper in entries:
            progress.set_task("%s warm-up" % method.key)
            first[method.key] = stage.render(mapper)
            stage.render(mapper)
            warm_image[method.key] = stage.grab()
            progress.advance(2 * weight)
        gl = stage.capabilities()

        # 2. timing, every frame compared with the baseline's at its view
        view_images, comparisons = {}, {m.key: [] for m in methods}

        def on_frame(method, view, ms):
            view_images[method.key] = stage.grab()
            progress.advance(weight, "%s view %d: %.0f ms" % (method.key, view, ms))

        def after_view(view):
            reference = view_images.get(baseline_key)
            for key, pixels in view_images.items():
                if key != baseline_key and reference is not None:
                    comparisons[key].append(metrics.compare(pixels, reference))
            if view == 0 and images:
                os.makedirs(images, exist_ok=True)
                for key in SAVED_IMAGES:
                    if key in view_images:
                        metrics.write_png(os.path.join(images, "%s.%s.png" % (scene.name, key)),
                                          view_images[key])
            if view == 0 and baseline_key in view_images:
                # the baseline against its own warm-up frame: repeatability
                comparisons[baseline_key].append(
                    metrics.compare(view_images[baseline_key], warm_image[baseline_key]))
            view_images.clear()

        times = timing.orbit(stage, entries, scene.views, on_frame, after_view)
        states = {m.key: mapper_state(m, mp) for m, mp in entries}
        # 3. memory
        mem = {}
        for method, mapper in entries:
            if method.family == "brickvertex" and method.skipping and mapper.GetNumberOfBricks():
                mem[method.key] = memory.brick_memory(mapper, facts, ray_grid(stage))

        # 4. counting frames
        counts = {}
        bv = [(m, mp) for m, mp in entries if m.counts]
        counter = next(((m, mp) for m, mp in bv if not m.skipping), None)
        extra_counter = None
        if bv and counter is None:
            noskip = methods_.catalogue()["bv-noskip"]
            extra_counter = (noskip, stage.configure(noskip.create(), noskip))
            counter = extra_counter
        counting = bv + ([extra_counter] if extra_counter else [])
        for view in count_views(scene) if counting else []:
            stage.set_view(view)
            for method, mapper in counting:
                progress.set_task("%s counting" % method.key)
                keep = scene.heatmap and view == 0 and method.key in ("bv-noskip", "bv-auto")
                taken, nonempty, in_visible, pixels = count_frame(stage, mapper, keep)
                c = counts.setdefault(method.key, {"views": [], "taken": 0, "nonempty": 0,
                                                   "in_visible": 0})
                c["views"].append(view)
                c["taken"] += taken
                c["nonempty"] = -1 if nonempty < 0 or c["nonempty"] < 0 else c["nonempty"] + nonempty
                c["in_visible"] += in_visible
                c["brick_size"] = mapper.GetBrickSize()
                if pixels is not None:
                    heatmaps["baseline" if method.key == "bv-noskip" else method.key] = pixels
                progress.advance(weight)
        if counter is not None and counter[0].key in counts:
            counts["__baseline__"] = dict(counts[counter[0].key])

        # 5. re-cull after opacity edits: a fresh mapper per method, one
        # method after the other (see recull()).
        culls = {}
        for method, _ in bv:
            if method.skipping and scene.cull_edits:
                progress.set_task("%s re-cull" % method.key)
                culls[method.key] = recull(stage, method, scene)
                progress.advance(weight * scene.cull_edits)
        stage.set_opacity(scene.opacity)

        for method, mapper in entries:
            frames = times[method.key]
            stats = timing.summary(frames, times.get(baseline_key))
            state = states[method.key]
            c = counts.get("__baseline__" if method.family == "baseline" else method.key)
            e, b = metrics.efficiency(c["taken"], c["nonempty"], c["in_visible"]) if c else (None, None)
            row = {
                "kind": "speed", "scene": scene.name, "group": scene.group, "method": method.key,
                "label": method.label, "family": method.family, "note": method.note,
                "brick_size_requested": method.brick_size, "skipping": method.skipping,
                "expect_equal": method.expect_equal,
                "window": list(stage.window.GetSize()), "sample_distance": stage.sample_distance,
                "sample_distance_voxels": scene.sample_distance,
                "views": sorted(frames), "frames_ms": [frames[v] for v in sorted(frames)],
                "first_frame_ms": first[method.key],
                "error": metrics.worst(comparisons[method.key]),
                "counts": c, "E": e, "B": b,
                "counted_by": (counter[0].key + " (skipping off: VTK's ray caster's samples)"
                               if method.family == "baseline" and c else (method.key if c else None)),
                "cull_ms": culls.get(method.key) or [],
                "cull_ms_median": statistics.median(culls[method.key]) if culls.get(method.key) else None,
                "memory": mem.get(method.key),
            }
            row.update(stats)
            for key in ("brick_size", "bricks", "visible_bricks", "skipping_active", "fallback_reason",
                        "build_ms", "build_count", "interior_leaping"):
                row[key] = state.get(key)
            if method.family == "baseline":
                row["ratio"] = 1.0
            rows.append(row)
        del entries, by_key
        counter = extra_counter = counting = bv = None
        stage.close()
    record = scene_record(scene, facts, methods, started, load_start)
    record["gl"] = gl
    record["vtk_errors"] = messages.errors
    record["vtk_warnings"] = messages.warnings
    return record, rows, heatmaps


def scene_record(scene, facts, methods, started, load_start):
    return {
        "name": scene.name, "title": scene.title, "group": scene.group,
        "source": scene.describe_source(), "file": scene.file, "lossy": scene.lossy,
        "paper": scene.paper, "opacity": [list(p) for p in scene.opacity], "why": scene.why,
        "window": list(scene.window), "sample_distance_voxels": scene.sample_distance,
        "views": scene.views, "zoom": scene.zoom, "direction": list(scene.direction),
        "shade": scene.shade, "volume": facts, "methods": [m.key for m in methods],
        "count_views": count_views(scene), "cull_edits": scene.cull_edits,
        "strides": {m.key: m.view_stride for m in methods if m.view_stride != 1},
        "notes": scene.notes, "seconds": time.time() - started,
        "load_average": [load_start[0], os.getloadavg()[0]],
    }


# -- speed-accuracy ----------------------------------------------------------

def reference_point(point, reference_sd):
    """Whether a sweep point is at the reference's settings (with the baseline)."""
    return (point["sample_distance"] == reference_sd and point["image_sample_distance"] == 1.0
            and not point["jitter"] and "vtk-gpu" in point["methods"])


def accuracy_frames(points, views, reference_sd):
    own = 0 if any(reference_point(p, reference_sd) for p in points) else 1 + views
    return own + sum(len(p["methods"]) * (1 + views) for p in points)


def run_accuracy(scene, image, points, reference_sd, progress, weight=1.0):
    """The speed-accuracy sweep on `scene`: a reference (baseline at
    reference_sd voxels, image sample distance 1, no jitter) at each view
    (the baseline's frames of the sweep point at those settings when there is
    one, run first; else rendered for the purpose), then each point {"sample_distance", "image_sample_distance", "jitter",
    "methods"} timed interleaved over the same views and compared with the
    reference (PSNR, SSIM) and, for this mapper, with the baseline at the same
    point (the project's comparison)."""
    started = time.time()
    load_start = os.getloadavg()
    facts = scenes.volume_facts(image)
    catalogue = methods_.catalogue()
    rows = []
    with VTKMessages() as messages:
        stage = Stage(image, scene)
        base = catalogue["vtk-gpu"]
        references, reference_ms = {}, {}
        # The point at the reference's own settings, if the sweep has one,
        # gives the reference: its baseline frames (timed like every point's).
        is_reference = [reference_point(p, reference_sd) for p in points]
        if not any(is_reference):
            reference_mapper = base.create()
            stage.set_sampling([], sample_distance_voxels=reference_sd, image_sample_distance=1.0,
                               jitter=False)
            stage.configure(reference_mapper, base)
            stage.set_view(0)
            stage.render(reference_mapper)
            for view in range(scene.views):
                stage.set_view(view)
                progress.set_task("reference view %d" % view)
                reference_ms[view] = stage.render(reference_mapper)
                references[view] = stage.grab()
                progress.advance(weight * sampling_cost(reference_sd, 1.0))
            stage.volume.SetMapper(None)
            reference_mapper = None
        else:
            index = is_reference.index(True)
            points = [points[index]] + points[:index] + points[index + 1:]
        mappers = {}
        for point in points:
            chosen = [catalogue[k] for k in point["methods"] if k in catalogue]
            entries = []
            for method in chosen:
                if method.key not in mappers:
                    mappers[method.key] = method.create()
                entries.append((method, mappers[method.key]))
            stage.set_sampling(entries, sample_distance_voxels=point["sample_distance"],
                               image_sample_distance=point["image_sample_distance"],
                               jitter=point["jitter"])
            stage.set_view(0)
            cost = weight * sampling_cost(point["sample_distance"], point["image_sample_distance"])
            for method, mapper in entries:
                progress.set_task("sd %g isd %g%s %s warm-up" % (
                    point["sample_distance"], point["image_sample_distance"],
                    " jitter" if point["jitter"] else "", method.key))
                stage.render(mapper)
                progress.advance(cost)
            view_images, quality, equality = {}, {m.key: [] for m in chosen}, {m.key: [] for m in chosen}

            def on_frame(method, view, ms):
                view_images[method.key] = stage.grab()
                progress.advance(cost, "sd %g %s view %d: %.0f ms" % (
                    point["sample_distance"], method.key, view, ms))

            def after_view(view):
                if view not in references:
                    references[view] = view_images[base.key]
                    reference_ms[view] = times_so_far[base.key][view]
                for key, pixels in view_images.items():
                    psnr, ssim, max_diff = metrics.psnr_ssim(pixels, references[view])
                    covered = metrics.compare(pixels, references[view])["covered"]
                    quality[key].append((psnr, ssim, max_diff, covered))
                    if key != base.key and base.key in view_images:
                        equality[key].append(metrics.compare(pixels, view_images[base.key]))
                view_images.clear()

            times_so_far = {m.key: {} for m in chosen}

            def on_timed(method, view, ms, record=on_frame):
                times_so_far[method.key][view] = ms
                record(method, view, ms)

            times = timing.orbit(stage, entries, scene.views, on_timed, after_view)
            for method, mapper in entries:
                stats = timing.summary(times[method.key], times[base.key])
                q = quality[method.key]
                row = {
                    "kind": "accuracy", "scene": scene.name, "method": method.key,
                    "label": method.label, "family": method.family,
                    "sample_distance_voxels": point["sample_distance"],
                    "image_sample_distance": point["image_sample_distance"],
                    "jitter": bool(point["jitter"]), "sweep": point["sweep"],
                    "brick_size": mapper.GetBrickSize() if method.family == "brickvertex" else None,
                    "window": list(stage.window.GetSize()),
                    "views": sorted(times[method.key]),
                    "frames_ms": [times[method.key][v] for v in sorted(times[method.key])],
                    "psnr_vs_reference": metrics.pooled_psnr([(x[0], x[3]) for x in q]),
                    "ssim_vs_reference": float(np.mean([x[1] for x in q])),
                    "max_vs_reference": max(x[2] for x in q),
                    "error": (metrics.worst(equality[method.key]) if method.key != base.key else None),
                    "expect_equal": method.expect_equal,
                }
                row.update(stats)
                if method.key == base.key:
                    row["ratio"] = 1.0
                rows.append(row)
        mappers.clear()
        gl = stage.capabilities()
        stage.close()
    record = scene_record(scene, facts, [], started, load_start)
    record["group"] = "accuracy"
    record["gl"] = gl
    record["reference"] = {"sample_distance_voxels": reference_sd, "image_sample_distance": 1.0,
                           "jitter": False, "method": "vtk-gpu",
                           "frames_ms": [reference_ms[v] for v in sorted(reference_ms)]}
    record["vtk_errors"] = messages.errors
    record["vtk_warnings"] = messages.warnings
    return record, rows


# -- re-cull only (the Table 2 point the orbit cannot afford) -----------------

def run_cull_only(scene, image, brick_size, progress, weight=1.0):
    """A BrickVertex mapper at `brick_size` on `scene`: first frame (brick
    build), then scene.cull_edits opacity edits; no orbit, no timing rows."""
    started = time.time()
    load_start = os.getloadavg()
    facts = scenes.volume_facts(image)
    catalogue = methods_.catalogue()
    method = catalogue["bv-%d" % brick_size]
    with VTKMessages() as messages:
        stage = Stage(image, scene)
        mapper = stage.configure(method.create(), method)
        progress.set_task("bv-%d first frame" % brick_size)
        first = stage.render(mapper)
        progress.advance(weight)
        state = mapper_state(method, mapper)
        mem = memory.brick_memory(mapper, facts, ray_grid(stage)) if mapper.GetNumberOfBricks() else None
        progress.set_task("bv-%d re-cull" % brick_size)
        culls = recull(stage, method, scene, mapper)
        progress.advance(weight * scene.cull_edits)
        mapper = None
        gl = stage.capabilities()
        stage.close()
    row = {"kind": "cull", "scene": scene.name, "method": method.key, "family": method.family,
           "brick_size_requested": brick_size, "first_frame_ms": first, "cull_ms": culls,
           "cull_ms_median": statistics.median(culls) if culls else None, "memory": mem}
    row.update(state)
    record = scene_record(scene, facts, [method], started, load_start)
    record["gl"] = gl
    record["vtk_errors"] = messages.errors
    record["vtk_warnings"] = messages.warnings
    return record, [row]

"""The regime grid (issue 12): does the automatic choice hold where the
balance between sample cost and rasterisation cost moves?

    ./run bench --grid                 the grid (hours on 2 cores; run it under flock)
    ./run bench --grid --quick         a minute or two: the same measurements, tiny
    ./run bench --grid --resume        finish an interrupted grid in OUT/
    ./run bench --grid --report        OUT/grid.md from OUT/results.json (no rendering)
    ./run bench --grid --only grid-blobs-128 --grid-windows 256 --grid-distances 0.5 \
        --grid-threads 2 --grid-shading on    a subset (any of these filters)
    ./run bench --grid --grid-views 8  more orbit positions per regime (default 3)
    ./run bench --grid --grid-repeats 2  rounds per orbit position (default 3, 1 with --quick)
    ./run bench --gpu-check            the short subset for a machine with a GPU (<= 8 min
                                       on 16 cores with a GPU), into Benchmarks/results-gpu/

A regime is a sample distance (voxels), a window, a number of llvmpipe
threads (LP_NUM_THREADS, per process: each (scene, threads) pair runs in a
process of its own) and shading on or off. In every regime of a scene, in one
window:

1. VTK's mapper renders the first orbit position once: the image reference
   (one frame per scene and regime);
2. every fixed configuration (brick size 2 to 32, leaping off and leaping
   forced: threshold -1) renders that position once (its first frame:
   shader, bricks, cull), compared with VTK's frame;
3. the automatic mapper (brick size 0, leaping at its default), fresh and
   with an empty cost cache of its own (a cold start), renders CAL_FRAMES
   frames along a slow orbit: each frame's time, the configuration it chose,
   whether it explored and whether its policy calls itself calibrated. The
   exploration cost is the slowest ratio of a frame to the frame before it
   among the frames that explored or switched, and the frames to calibrate
   the first frame after which it neither explores nor switches any more and
   says it is calibrated;
4. then every fixed configuration and the calibrated automatic mapper render
   VIEWS (--grid-views) orbit positions interleaved (rotated order; see timing.py),
   REPEATS (--grid-repeats) rounds at each (a method's time there: the median of
   its rounds), and at the first position the automatic mapper's frame is
   compared with VTK's.

The figure per regime: auto's pairwise ratio to the best fixed configuration
(the fixed configuration with the smallest median; median over positions of
t_best / t_auto, > 1 means auto is faster). Beside it, auto's ratio to the
fixed configuration it settled on (its own): the same configuration, so what
that ratio misses from 1 is auto's own overhead and the noise of the
measurement, and what the ratio to the best misses beyond it is the choice.
The best is the smallest of a dozen noisy medians, so it is biased fast (more
so with fewer rounds): a ratio to it a little below 1 where auto settled on
it is noise, not cost. Timings on this shared llvmpipe machine are only
meaningful as such ratios.

Besides the grid, per scene and number of threads: a warm start (a second
automatic mapper reading the cost cache the cold one wrote) in the first
regime; and the blob scene of issue 12 (128^3, 20 blobs, opacity ramp 60 to
255, 300^2), shaded from the start and with shading turned on after the first
frame, against the automatic size with leaping forced and with leaping off.
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
import traceback

from . import metrics, scenes as scenes_, timing

SIZES = (2, 4, 8, 16, 32)
CAL_FRAMES = 24
VIEWS = 3
REPEATS = 3  # rounds per orbit position (--grid-repeats)
FULL = {"sample_distances": [0.25, 0.5, 2.5], "windows": [256, 768], "threads": [1, 2],
        "shading": [True, False]}
QUICK = {"sample_distances": [0.5], "windows": [160], "threads": [2], "shading": [True, False]}
GPU = {"sample_distances": [0.25, 1.0], "windows": [1024], "threads": [None], "shading": [True, False]}
GPU_BUDGET_S = 7 * 60  # --gpu-check starts nothing after this (<= 8 minutes in all)
BLOB_OPACITY = [(0, 0.0), (60, 0.0), (157.5, 0.5), (255, 1.0)]  # a linear ramp from 60 to 255


def grid_scenes(quick=False, gpu=False):
    """The grid's scenes: generated blobs and a generated engine, and four
    real ones (sparse, dense, CT) with the opacity of scenes.REAL."""
    real = {s.name: s for s in scenes_.REAL}
    blobs = scenes_.phantom_scene("grid-blobs-128", (128, 128, 128), "grid", phantom="blobs",
                                  notes="issue 12's blob scene: 20 blobs, opacity ramp 60 to 255")
    blobs.opacity = list(BLOB_OPACITY)
    blobs.why = "issue 12's scene: 20 scattered blobs, opacity ramp from 0 at 60 to 1 at 255"
    blobs.blobs = 20
    if quick:
        small = scenes_.phantom_scene("q-grid-blobs", (64, 64, 64), "grid", phantom="blobs")
        small.opacity = list(BLOB_OPACITY)
        small.blobs = 20
        engine = scenes_.phantom_scene("q-grid-engine", (64, 64, 48), "grid")
        return [small, engine]
    engine = scenes_.phantom_scene("grid-engine-128", (128, 128, 128), "grid",
                                   notes="generated engine, whole-block ramp (dense)")
    chosen = [blobs, engine]
    for name in ("engine-interior", "tooth", "neghip", "ct_avm"):
        chosen.append(real[name].copy(group="grid"))
    if gpu:
        for name in ("mri_head", "ct_chest"):
            chosen.append(real[name].copy(group="grid"))
    return chosen


def configurations():
    """(key, brick size, leaping): every fixed size, leaping off and forced."""
    out = []
    for size in SIZES:
        out.append(("bv-%d" % size, size, False))
        out.append(("bv-%d-leap" % size, size, True))
    return out


def bricks_at(image, size):
    n = 1
    for d in image.GetDimensions():
        n *= max(1, -(-(d - 1) // size))
    return n


class _Family(object):
    def __init__(self, family):
        self.family = family


def _mapper(kind, size=0, leap=None, cache=None):
    import brickvertex
    from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper
    if kind == "vtk":
        return vtkOpenGLGPUVolumeRayCastMapper()
    mapper = brickvertex.vtkBrickVertexVolumeMapper()
    mapper.SetBrickSize(size)
    if leap is not None:
        mapper.SetInteriorLeaping(bool(leap))
        if leap:
            mapper.SetInteriorLeapingThreshold(-1.0)
    if cache is not None:
        mapper.GetCostCache().SetFileName(cache)
    return mapper


def _state(mapper):
    return {"brick_size": mapper.GetBrickSize(), "leap": bool(mapper.GetInteriorLeapingActive()),
            "explored": bool(mapper.GetLastFrameExplored()), "calibrated": bool(mapper.GetCostCalibrated()),
            "skipping": bool(mapper.GetSkippingActive()), "switches": mapper.GetBrickSwitchCount(),
            "predicted_ms": mapper.GetLastPredictedFrameTime()}


def calibration_summary(frames):
    """Exploration cost and frames to calibrate from a cold start's frames
    [{ms, brick_size, leap, explored, calibrated}, ...] (frame 0 first)."""
    changes = [i for i in range(1, len(frames))
               if (frames[i]["brick_size"], frames[i]["leap"]) != (frames[i - 1]["brick_size"],
                                                                   frames[i - 1]["leap"])]
    explored = [i for i, f in enumerate(frames) if f["explored"]]
    switched = [i for i in changes if i not in explored]

    def worst_of(indices):
        # frame 0 (shaders, volume, bricks) is slow anyway: no frame is
        # compared with it
        ratios = [(frames[i]["ms"] / frames[i - 1]["ms"], i) for i in indices
                  if i >= 2 and frames[i - 1]["ms"] > 0]
        return max(ratios) if ratios else (None, None)

    worst = worst_of(explored)
    worst_switch = worst_of(switched)
    # Calibrated: from the frame after the last exploration or switch on, the
    # configuration stays (None: it still changed in the last frame).
    last_change = max([0] + changes + explored)
    calibrated_from = last_change + 1 if last_change < len(frames) - 1 else None
    return {"explored_frames": len(explored), "configuration_changes": len(changes),
            "policy_calibrated_at_end": bool(frames[-1]["calibrated"]) if frames else None,
            "max_slowdown": worst[0], "max_slowdown_frame": worst[1],
            "switches": len(switched), "max_switch_slowdown": worst_switch[0],
            "frames_to_calibrate": calibrated_from,
            "final": {"brick_size": frames[-1]["brick_size"], "leap": frames[-1]["leap"]} if frames else None}


def slow_orbit(stage, mapper, cal_scene, n, after=None, before=None):
    """`n` frames of `mapper` along `cal_scene`'s slow orbit (its first `n`
    positions), each frame's time and the mapper's state after it; the
    stage's scene is left as it was. before(i) runs before frame i,
    after(i, frame) after it."""
    frames, views = [], stage.scene
    try:
        for i in range(n):
            stage.scene = cal_scene
            stage.set_view(i)
            if before:
                before(i)
            ms = stage.render(mapper)
            f = _state(mapper)
            f["ms"] = ms
            frames.append(f)
            if after:
                after(i, f)
    finally:
        stage.scene = views
    return frames


def run_regimes(scene, image, regimes, cal_frames, views, bar=None, warm=True, blob_toggle=False,
                vtk_timed=False, repeats=1):
    """Every regime [{window, sample_distance, shade}] of `scene` in this
    process (its LP_NUM_THREADS); returns rows (one per regime) and extras."""
    from .runner import VTKMessages
    from .stage import Stage
    rows, extras = [], []
    cache_dir = tempfile.mkdtemp(prefix="bv-grid-cache-")
    configs = configurations()
    # brick size 2 only where the benchmark affords it (runner's limit)
    configs = [c for c in configs if c[1] != 2 or bricks_at(image, 2) <= 2_200_000]
    by_window = {}
    for r in regimes:
        by_window.setdefault(r["window"], []).append(r)
    with VTKMessages() as messages:
        for window, group in sorted(by_window.items()):
            s = scene.copy(window=(window, window), views=views)
            stage = Stage(image, s)
            fixed = [(key, stage.configure(_mapper("bv", size, leap), _Family("brickvertex")), size, leap)
                     for key, size, leap in configs]
            vtk_mapper = stage.configure(_mapper("vtk"), _Family("baseline"))
            for regime_index, regime in enumerate(group):
                if _past_deadline():
                    extras.append({"kind": "left-out", "scene": scene.name, "window": window,
                                   "sample_distance_voxels": regime["sample_distance"],
                                   "shade": bool(regime["shade"]), "threads": os.environ.get("LP_NUM_THREADS"),
                                   "why": "past the run's time budget"})
                    continue
                started = time.time()
                stage.property.SetShade(1 if regime["shade"] else 0)
                stage.sample_distance = regime["sample_distance"] * stage.spacing
                for _, m, _, _ in fixed:
                    m.SetSampleDistance(stage.sample_distance)
                vtk_mapper.SetSampleDistance(stage.sample_distance)
                row = {"scene": scene.name, "window": window, "sample_distance_voxels": regime["sample_distance"],
                       "shade": bool(regime["shade"]), "threads": os.environ.get("LP_NUM_THREADS"),
                       "fixed": {}, "vtk": {}}
                # 1. the reference
                stage.set_view(0)
                row["vtk"]["first_frame_ms"] = stage.render(vtk_mapper)
                reference = stage.grab()
                # 2. every fixed configuration's first frame, checked
                for key, m, size, leap in fixed:
                    ms = stage.render(m)
                    row["fixed"][key] = {"brick_size": size, "leap_forced": leap, "first_frame_ms": ms,
                                         "error": metrics.compare(stage.grab(), reference),
                                         "leap_active": bool(m.GetInteriorLeapingActive()),
                                         "skipping": bool(m.GetSkippingActive())}
                # 3. the automatic mapper from a cold start, on a slow orbit
                cache = os.path.join(cache_dir, "%s-%d-%d.json" % (scene.name, window, regime_index))
                auto = stage.configure(_mapper("bv", 0, None, cache), _Family("brickvertex"))
                cal_scene = scene.copy(window=(window, window), views=cal_frames * 4)
                frames = slow_orbit(stage, auto, cal_scene, cal_frames,
                                    (lambda i, f: bar(scene.name, "auto cold frame %d: %.0f ms (%d%s%s)" % (
                                        i, f["ms"], f["brick_size"], " leap" if f["leap"] else "",
                                        " explored" if f["explored"] else ""))) if bar else None)
                row["auto_cold"] = {"frames": frames, "summary": calibration_summary(frames),
                                    "observations": auto.GetCostModel().GetNumberOfObservations(),
                                    "timer_trusted": [bool(auto.GetFrameTimer().GetPhaseTrusted(p)) for p in range(3)],
                                    "device": auto.GetDeviceKey()}
                # 4. interleaved orbit: fixed configurations and auto
                entries = [(_Key(key), m) for key, m, _, _ in fixed] + [(_Key("auto"), auto)]
                if vtk_timed:
                    entries.append((_Key("vtk-gpu"), vtk_mapper))
                grabbed = {}

                orbit_states = []

                def on_frame(method, view, ms):
                    if view == 0 and method.key in ("auto", "vtk-gpu"):
                        grabbed[method.key] = stage.grab()
                    if method.key == "auto":
                        orbit_states.append(_state(auto))
                    if bar:
                        bar(scene.name, "%s view %d: %.0f ms" % (method.key, view, ms))

                times = timing.orbit(stage, entries, views, on_frame, repeats=repeats)
                for key, m, _, _ in fixed:
                    row["fixed"][key]["frames_ms"] = [times[key][v] for v in sorted(times[key])]
                    row["fixed"][key]["median_ms"] = statistics.median(times[key].values())
                row["auto"] = {"frames_ms": [times["auto"][v] for v in sorted(times["auto"])],
                               "median_ms": statistics.median(times["auto"].values()),
                               "state": _state(auto),
                               "error": metrics.compare(grabbed["auto"], reference),
                               "explored_in_orbit": sum(1 for f in orbit_states if f["explored"]),
                               "orbit_configurations": [(f["brick_size"], f["leap"]) for f in orbit_states]}
                if vtk_timed:
                    row["vtk"]["frames_ms"] = [times["vtk-gpu"][v] for v in sorted(times["vtk-gpu"])]
                    row["vtk"]["median_ms"] = statistics.median(times["vtk-gpu"].values())
                    row["vtk"]["error_vs_reference"] = metrics.compare(grabbed["vtk-gpu"], reference)
                best = min(row["fixed"], key=lambda k: row["fixed"][k]["median_ms"])
                row["best_fixed"] = best
                row["auto"]["ratio_to_best"] = timing.summary(times["auto"], times[best])["ratio"]
                row["auto"]["ratio_to"] = {k: timing.summary(times["auto"], times[k])["ratio"] for k in row["fixed"]}
                own = own_configuration(row)
                row["auto"]["own_fixed"] = own
                row["auto"]["ratio_to_own"] = row["auto"]["ratio_to"].get(own) if own else None
                row["seconds"] = time.time() - started
                row["load_average"] = list(os.getloadavg())
                rows.append(row)
                # a warm start in the first regime of the window: a second
                # automatic mapper reads what the cold one remembered
                if warm and regime_index == 0:
                    auto.RememberCostsOn()
                    del auto
                    warm_mapper = stage.configure(_mapper("bv", 0, None, cache), _Family("brickvertex"))
                    wframes = slow_orbit(stage, warm_mapper, cal_scene, min(cal_frames, 12))
                    extras.append({"kind": "warm", "scene": scene.name, "window": window,
                                   "sample_distance_voxels": regime["sample_distance"],
                                   "shade": bool(regime["shade"]),
                                   "threads": os.environ.get("LP_NUM_THREADS"),
                                   "remembered": bool(warm_mapper.GetCostsRemembered()),
                                   "frames": wframes, "summary": calibration_summary(wframes)})
                    stage.volume.SetMapper(None)
                    del warm_mapper
                else:
                    stage.volume.SetMapper(None)
                    del auto
            if blob_toggle:
                extras.append(blob_toggle_run(stage, image, scene, fixed, cal_frames, views, bar, cache_dir,
                                              repeats))
            stage.volume.SetMapper(None)
            del fixed, vtk_mapper
            stage.close()
    return rows, extras, {"errors": messages.errors, "warnings": messages.warnings}


def _past_deadline():
    """Whether the run's time budget (--gpu-check: GPU_BUDGET_S from the
    start of the driver, passed on as BRICKVERTEX_GRID_DEADLINE) is spent:
    no regime or scene starts after it."""
    deadline = os.environ.get("BRICKVERTEX_GRID_DEADLINE")
    return bool(deadline) and time.time() > float(deadline)


def not_a_gpu(device):
    """A software rasteriser: what a headless machine's Xvfb gives even where
    a GPU is present (the GPU needs an X server on its driver, or EGL)."""
    d = (device or "").lower()
    return any(w in d for w in ("llvmpipe", "softpipe", "swrast", "software rasterizer"))


class _Key(object):
    def __init__(self, key):
        self.key = key
        self.view_stride = 1


def blob_toggle_run(stage, image, scene, fixed, cal_frames, views, bar, cache_dir, repeats=1):
    """Issue 12's blob case: the automatic mapper shaded from the start, and
    one whose first frame is unshaded (shading turned on after it), against
    the automatic size with leaping forced and with leaping off."""
    stage.property.SetShade(1)
    stage.sample_distance = 0.5 * stage.spacing
    for _, m, _, _ in fixed:
        m.SetSampleDistance(stage.sample_distance)
    stage.set_view(0)
    forced = stage.configure(_mapper("bv", 0, True, os.path.join(cache_dir, "forced.json")), _Family("brickvertex"))
    off = stage.configure(_mapper("bv", 0, False, os.path.join(cache_dir, "off.json")), _Family("brickvertex"))
    shaded = stage.configure(_mapper("bv", 0, None, os.path.join(cache_dir, "shaded.json")), _Family("brickvertex"))
    toggled = stage.configure(_mapper("bv", 0, None, os.path.join(cache_dir, "toggled.json")), _Family("brickvertex"))
    record = {"kind": "blob-toggle", "scene": scene.name, "window": stage.window.GetSize()[0],
              "threads": os.environ.get("LP_NUM_THREADS"), "sample_distance_voxels": 0.5}
    cal_scene = scene.copy(window=tuple(stage.window.GetSize()), views=cal_frames * 4)
    for name, mapper in (("forced", forced), ("off", off), ("shaded", shaded), ("toggled", toggled)):
        frames = slow_orbit(stage, mapper, cal_scene, cal_frames, before=lambda i, name=name: (
            stage.property.SetShade(0 if (name == "toggled" and i == 0) else 1)))
        record[name + "_cold"] = {"frames": frames, "summary": calibration_summary(frames)}
        if bar:
            bar(scene.name, "blob %s: %s" % (name, record[name + "_cold"]["summary"]))
    stage.property.SetShade(1)
    entries = [(_Key(k), m) for k, m in (("forced", forced), ("off", off), ("shaded", shaded),
                                        ("toggled", toggled))]
    times = timing.orbit(stage, entries, views, repeats=repeats)
    for key, _ in entries:
        record[key.key] = {"frames_ms": [times[key.key][v] for v in sorted(times[key.key])],
                           "median_ms": statistics.median(times[key.key].values())}
    faster = "forced" if record["forced"]["median_ms"] <= record["off"]["median_ms"] else "off"
    record["faster_fixed"] = faster
    for key in ("shaded", "toggled"):
        record[key]["ratio_to_faster"] = timing.summary(times[key], times[faster])["ratio"]
        record[key]["ratio_to_forced"] = timing.summary(times[key], times["forced"])["ratio"]
        record[key]["ratio_to_off"] = timing.summary(times[key], times["off"])["ratio"]
    record["toggled"]["state"] = _state(toggled)
    record["shaded"]["state"] = _state(shaded)
    stage.volume.SetMapper(None)
    return record


# -- the driver: one process per (scene, threads) ----------------------------

def plan(args):
    quick = args.quick
    gpu = args.gpu_check
    grid = QUICK if quick else (GPU if gpu else FULL)
    if gpu and quick:
        grid = dict(QUICK)
        grid["threads"] = [None]
    grid = dict(grid)
    # A subset (--grid-windows, --grid-distances, --grid-threads, --grid-shading)
    for key, arg in (("windows", "grid_windows"), ("sample_distances", "grid_distances"),
                     ("threads", "grid_threads")):
        if getattr(args, arg, None):
            grid[key] = list(getattr(args, arg))
    shading = getattr(args, "grid_shading", None)
    if shading and shading != "both":
        grid["shading"] = [shading == "on"]
    chosen = grid_scenes(quick, gpu and not quick)
    if args.only:
        import fnmatch
        chosen = [s for s in chosen if any(fnmatch.fnmatch(s.name, p) for p in args.only)]
    regimes = [{"window": w, "sample_distance": d, "shade": sh}
               for w in grid["windows"] for d in grid["sample_distances"] for sh in grid["shading"]]
    cal = 8 if quick else CAL_FRAMES
    views = 2 if quick else (getattr(args, "grid_views", None) or VIEWS)
    return chosen, grid["threads"], regimes, cal, views


def repeats_of(args):
    """Rounds per orbit position: --grid-repeats, else 3 (1 with --quick)."""
    asked = getattr(args, "grid_repeats", None)
    return max(1, asked) if asked else (1 if args.quick else REPEATS)


def runs_as(fixed, state):
    """Whether a fixed configuration's row runs as auto's state does (the
    same brick size, the leap running or not)."""
    return (fixed["brick_size"], bool(fixed["leap_active"])) == (state["brick_size"], bool(state["leap"]))


def own_configuration(row):
    """The fixed configuration auto settled on (its brick size and whether
    the leap ran), or None."""
    st = row["auto"]["state"]
    for key, f in sorted(row["fixed"].items()):
        if runs_as(f, st):
            return key
    return None


def worker(args):
    """One (scene, threads) pair: writes OUT/parts/<scene>-t<threads>.json."""
    from .scenes import DataCache
    chosen, _, regimes, cal, views = plan(args)
    scene = [s for s in chosen if s.name == args.grid_worker][0]
    # Every scene through the cache's loader: real data, or the generated
    # phantom the scene names (Scene.blobs has a default on every scene, so
    # it does not tell a blob phantom apart).
    image = DataCache(args.data).load(scene)
    started = time.time()

    def bar(name, text):
        print("[grid %s t%s %.0fs] %s" % (name, os.environ.get("LP_NUM_THREADS"), time.time() - started, text),
              file=sys.stderr, flush=True)

    record = {"scene": scene.name, "threads": os.environ.get("LP_NUM_THREADS"),
              "volume": scenes_.volume_facts(image), "opacity": [list(p) for p in scene.opacity],
              "why": scene.why, "source": scene.describe_source()}
    try:
        rows, extras, messages = run_regimes(scene, image, regimes, cal, views, bar,
                                             blob_toggle=scene.name in ("grid-blobs-128", "q-grid-blobs"),
                                             vtk_timed=args.gpu_check, repeats=repeats_of(args))
        record.update({"rows": rows, "extras": extras, "vtk_errors": messages["errors"],
                       "vtk_warnings": messages["warnings"]})
    except Exception:
        record["failure"] = traceback.format_exc()
    record["seconds"] = time.time() - started
    from .stage import Stage  # noqa: F401 (the GL facts come from the rows' device)
    path = os.path.join(args.out, "parts", "%s-t%s.json" % (scene.name, record["threads"] or "default"))
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path + ".tmp", "w") as f:
        json.dump(record, f, indent=1, sort_keys=True)
    os.replace(path + ".tmp", path)
    return 1 if "failure" in record or record.get("vtk_errors") else 0


def main(args, bench_script):
    out = os.path.abspath(args.out)
    if args.grid_worker:
        args.out = out
        return worker(args)
    if args.report:
        data = load(out)
        md = args.report_md or os.path.join(out, "grid.md")
        with open(md, "w") as f:
            f.write(report(data))
        print("wrote %s" % md)
        return 0
    chosen, threads, regimes, cal, views = plan(args)
    print("grid: %d scenes x %d thread settings x %d regimes (%d auto frames from a cold start, %d orbit "
          "positions) into %s" % (len(chosen), len(threads), len(regimes), cal, views, out), file=sys.stderr)
    if args.list:
        for s in chosen:
            print(s.name, s.describe_source())
        return 0
    failed = False
    from .scenes import DataCache
    cache = DataCache(args.data)
    env_base = dict(os.environ)
    if args.gpu_check and not args.quick:
        # At most 8 minutes on a machine with a GPU: nothing starts after
        # GPU_BUDGET_S (what was left out is listed in grid.md).
        env_base["BRICKVERTEX_GRID_DEADLINE"] = str(time.time() + GPU_BUDGET_S)
    for t in threads:
        for s in chosen:
            if "BRICKVERTEX_GRID_DEADLINE" in env_base and time.time() > float(env_base["BRICKVERTEX_GRID_DEADLINE"]):
                print("left out: %s (past the time budget)" % s.name, file=sys.stderr)
                continue
            if s.file and not cache.available(s):
                print("left out: %s (data set %s absent)" % (s.name, s.file), file=sys.stderr)
                continue
            part = os.path.join(out, "parts", "%s-t%s.json" % (s.name, t or "default"))
            if args.resume and os.path.exists(part):
                continue
            env = dict(env_base)
            if t is not None:
                env["LP_NUM_THREADS"] = str(t)
            argv = [sys.executable, bench_script, "--grid-worker", s.name, "--out", out, "--data", args.data]
            argv += ["--quick"] if args.quick else []
            argv += ["--gpu-check"] if args.gpu_check else []
            for flag, values in (("--grid-windows", args.grid_windows), ("--grid-distances", args.grid_distances),
                                 ("--grid-threads", args.grid_threads)):
                argv += [flag] + [str(v) for v in values] if values else []
            argv += ["--grid-shading", args.grid_shading] if args.grid_shading else []
            argv += ["--grid-views", str(args.grid_views)] if args.grid_views else []
            argv += ["--grid-repeats", str(args.grid_repeats)] if getattr(args, "grid_repeats", None) else []
            argv += sum([["--only", o] for o in args.only], []) if args.only else []
            status = subprocess.call(argv, env=env)
            failed = failed or status != 0
    data = merge(out, args)
    with open(os.path.join(out, "grid.md"), "w") as f:
        f.write(report(data))
    print("wrote %s and %s" % (os.path.join(out, "results.json"), os.path.join(out, "grid.md")), file=sys.stderr)
    unequal = image_failures(data)
    for u in unequal:
        print("image differs from VTK's: %s" % u, file=sys.stderr)
    if args.gpu_check and not_a_gpu(data["machine"].get("device")):
        print("WARNING: --gpu-check ran on %s, a software rasteriser, not a GPU (see BENCHMARKS.md: a "
              "headless GPU needs an X server on its driver)" % data["machine"].get("device"), file=sys.stderr)
    return 1 if failed or unequal else 0


def merge(out, args=None):
    from . import machine
    parts = []
    folder = os.path.join(out, "parts")
    for name in sorted(os.listdir(folder)) if os.path.isdir(folder) else []:
        if name.endswith(".json"):
            with open(os.path.join(folder, name)) as f:
                parts.append(json.load(f))
    device = next((r["auto_cold"]["device"] for p in parts for r in p.get("rows", [])), None)
    facts = machine.facts({}, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
    facts["device"] = device
    data = {"kind": "grid", "mode": "gpu-check" if args is not None and args.gpu_check else
            ("quick" if args is not None and args.quick else "full"),
            "machine": facts, "parts": parts, "cal_frames": None, "views": None}
    if args is not None:
        _, _, _, cal, views = plan(args)
        data["cal_frames"], data["views"] = cal, views
        data["repeats"] = repeats_of(args)
        # A subset of the grid says which (BENCHMARKS.md shows it).
        data["subset"] = {k: v for k, v in (("only", args.only), ("windows", args.grid_windows),
                                            ("sample_distances", args.grid_distances),
                                            ("threads", args.grid_threads), ("shading", args.grid_shading))
                          if v}
    with open(os.path.join(out, "results.json") + ".tmp", "w") as f:
        json.dump(data, f, indent=1, sort_keys=True)
    os.replace(os.path.join(out, "results.json") + ".tmp", os.path.join(out, "results.json"))
    return data


def load(out):
    with open(os.path.join(out, "results.json")) as f:
        return json.load(f)


def image_failures(data):
    bad = []
    for p in data["parts"]:
        for r in p.get("rows", []):
            where = "%s %d^2 d=%g shade=%s t=%s" % (r["scene"], r["window"], r["sample_distance_voxels"],
                                                  r["shade"], r["threads"])
            for key, f in r["fixed"].items():
                if not f["error"]["passed"]:
                    bad.append("%s %s" % (where, key))
            if not r["auto"]["error"]["passed"]:
                bad.append("%s auto" % where)
    return bad


def _median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def _fmt(v, f="%.2f"):
    return "-" if v is None else f % v


def report(data):
    """The grid's section of BENCHMARKS.md (markdown)."""
    rows = [r for p in data["parts"] for r in p.get("rows", [])]
    extras = [e for p in data["parts"] for e in p.get("extras", [])]
    lines = []
    m = data.get("machine", {})
    lines.append("Device: %s; %s CPUs (%s); load average at the start %s; %s auto frames from a cold "
                 "start, %s interleaved orbit positions per regime, %s round%s at each." % (
                     m.get("device"), m.get("cpu_count"), m.get("host_cpu"),
                     _fmt((m.get("load_average_start") or [None])[0], "%.1f"), data.get("cal_frames"),
                     data.get("views"), data.get("repeats", 1), "" if data.get("repeats", 1) == 1 else "s"))
    if data.get("mode") == "gpu-check" and not_a_gpu(m.get("device")):
        lines.append("")
        lines.append("**Not a GPU**: this --gpu-check ran on a software rasteriser (%s); its numbers are "
                     "llvmpipe's." % m.get("device"))
    left = [e for p in data["parts"] for e in p.get("extras", []) if e["kind"] == "left-out"]
    if left:
        lines.append("")
        lines.append("Left out (past the time budget): %d regimes." % len(left))
    lines.append("")
    ratios = [r["auto"]["ratio_to_best"] for r in rows if r["auto"].get("ratio_to_best")]
    bad_images = image_failures(data)
    worst = min(rows, key=lambda r: r["auto"]["ratio_to_best"] or 9) if rows else None
    slow = [r["auto_cold"]["summary"]["max_slowdown"] for r in rows
            if r["auto_cold"]["summary"]["max_slowdown"] is not None]
    cal = [r["auto_cold"]["summary"]["frames_to_calibrate"] for r in rows]
    lines.append("| figure | value |")
    lines.append("|---|---|")
    lines.append("| regimes | %d |" % len(rows))
    lines.append("| auto / best fixed (pairwise), median over regimes | %s |" % _fmt(_median(ratios)))
    lines.append("| auto / best fixed, worst regime | %s (%s) |" % (
        _fmt(min(ratios) if ratios else None),
        "%s %d^2 d=%g shade=%s t=%s" % (worst["scene"], worst["window"], worst["sample_distance_voxels"],
                                        worst["shade"], worst["threads"]) if worst else "-"))
    lines.append("| regimes with auto >= 0.93x best | %d of %d |" % (sum(1 for x in ratios if x >= 0.93), len(ratios)))
    own = [r["auto"].get("ratio_to_own") for r in rows if r["auto"].get("ratio_to_own")]
    lines.append("| auto / the fixed configuration it settled on (its overhead and the noise), median, "
                 "worst | %s, %s |" % (_fmt(_median(own)), _fmt(min(own) if own else None)))
    lines.append("| regimes with auto >= 0.97x best | %d of %d |" % (sum(1 for x in ratios if x >= 0.97), len(ratios)))

    def settled_on_best(r):
        return runs_as(r["fixed"][r["best_fixed"]], r["auto"]["state"])
    lines.append("| regimes where auto settled on the best fixed configuration (a ratio below 1 there is "
                 "noise or auto's own overhead) | %d of %d |" % (sum(1 for r in rows if settled_on_best(r)),
                                                                  len(rows)))
    lines.append("| slowest frame / frame before, while exploring (cold start), worst | %s |" % _fmt(
        max(slow) if slow else None))
    switch_slow = [r["auto_cold"]["summary"].get("max_switch_slowdown") for r in rows]
    switch_slow = [x for x in switch_slow if x is not None]
    lines.append("| slowest frame / frame before at a switch that was not an exploration (it promised to "
                 "repay its cost within 30 frames), worst; regimes with one > 1.5x | %s; %d of %d |" % (
                     _fmt(max(switch_slow) if switch_slow else None),
                     sum(1 for x in switch_slow if x > 1.5), len(switch_slow)))
    lines.append("| regimes whose exploration stayed <= 1.5x | %d of %d |" % (sum(1 for x in slow if x <= 1.5),
                                                                         len(slow)))
    lines.append("| frames to calibrate from a cold start: median, worst (None: not within the run) | %s, %s |" % (
        _fmt(_median([c for c in cal if c is not None]), "%.0f"),
        "None" if any(c is None for c in cal) else _fmt(max(cal) if cal else None, "%.0f")))
    lines.append("| frames explored in the cold-start frames, median | %s |" % _fmt(
        _median([r["auto_cold"]["summary"]["explored_frames"] for r in rows]), "%.0f"))
    lines.append("| frames (fixed and auto, every regime) not equal to VTK's | %d |" % len(bad_images))
    lines.append("")
    lines.append("Per regime: the best fixed configuration (median ms), auto's steady configuration and "
                 "median, auto's pairwise ratio to the best (> 1: faster) and to the fixed configuration "
                 "it settled on (own), and its cold start: frames explored, the slowest exploring frame "
                 "against the frame before, the slowest frame of a switch that was not an exploration, "
                 "frames to calibrate.")
    lines.append("")
    lines.append("| scene | window | d | threads | shade | best fixed | ms | auto config | auto ms | auto/best | "
                 "auto/own | explored | max slowdown | switch slowdown | calibrated at | images |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in sorted(rows, key=lambda r: (r["scene"], r["threads"] or "", r["window"], r["sample_distance_voxels"],
                                         not r["shade"])):
        best = r["best_fixed"]
        st = r["auto"]["state"]
        s = r["auto_cold"]["summary"]
        images = "ok" if all(f["error"]["passed"] for f in r["fixed"].values()) and r["auto"]["error"]["passed"] \
            else "DIFFERS"
        lines.append("| %s | %d | %g | %s | %s | %s | %.0f | %d%s | %.0f | %s | %s | %d | %s | %s | %s | %s |" % (
            r["scene"], r["window"], r["sample_distance_voxels"], r["threads"], "on" if r["shade"] else "off",
            best, r["fixed"][best]["median_ms"], st["brick_size"], " leap" if st["leap"] else "",
            r["auto"]["median_ms"], _fmt(r["auto"]["ratio_to_best"]), _fmt(r["auto"].get("ratio_to_own")),
            s["explored_frames"], _fmt(s["max_slowdown"]), _fmt(s.get("max_switch_slowdown")),
            s["frames_to_calibrate"], images))
    warm = [e for e in extras if e["kind"] == "warm"]
    if warm:
        lines.append("")
        lines.append("Warm starts (a second automatic mapper reading the cost cache the cold one wrote, "
                     "first regime of each window):")
        lines.append("")
        lines.append("| scene | window | threads | remembered | explored | max slowdown | calibrated at |")
        lines.append("|---|---|---|---|---|---|---|")
        for e in warm:
            s = e["summary"]
            lines.append("| %s | %d | %s | %s | %d | %s | %s |" % (
                e["scene"], e["window"], e["threads"], e["remembered"], s["explored_frames"],
                _fmt(s["max_slowdown"]), s["frames_to_calibrate"]))
    blobs = [e for e in extras if e["kind"] == "blob-toggle"]
    if blobs:
        lines.append("")
        lines.append("Issue 12's blob scene (shaded; half-voxel samples), the automatic mapper against the "
                     "automatic size with leaping forced and with leaping off (pairwise ratios, > 1: faster):")
        lines.append("")
        lines.append("| scene | window | threads | forced ms | off ms | shaded from the start: ms, / faster | "
                     "shading on after frame 0: ms, / faster | its configuration |")
        lines.append("|---|---|---|---|---|---|---|---|")
        for e in blobs:
            st = e["toggled"]["state"]
            lines.append("| %s | %d | %s | %.0f | %.0f | %.0f, %s | %.0f, %s | %d%s |" % (
                e["scene"], e["window"], e["threads"], e["forced"]["median_ms"], e["off"]["median_ms"],
                e["shaded"]["median_ms"], _fmt(e["shaded"]["ratio_to_faster"]), e["toggled"]["median_ms"],
                _fmt(e["toggled"]["ratio_to_faster"]), st["brick_size"], " leap" if st["leap"] else ""))
    fails = [p for p in data["parts"] if p.get("failure")]
    for p in fails:
        lines.append("")
        lines.append("FAILED: %s (threads %s): %s" % (p["scene"], p["threads"], p["failure"].splitlines()[-1]))
    return "\n".join(lines) + "\n"


GRID_RESULTS = "results-grid"  # Benchmarks/results-grid/: the grid run BENCHMARKS.md reports
# The grid's other regimes, each against the first's 256^2, half a voxel and
# two threads (one axis moved at a time: the whole product is hours here).
GRID_EXTREMES = (
    ("results-grid-768", "The grid at 768^2 (half a voxel, two threads; run on the code of the round before, "
     "71b706a, and not rerun since)",
     "--grid-windows 768 --grid-distances 0.5 --grid-threads 2 --grid-views 8 --grid-repeats 2"),
    ("results-grid-d025", "The grid at a quarter voxel (256^2, two threads)",
     "--grid-windows 256 --grid-distances 0.25 --grid-threads 2 --grid-views 8"),
    ("results-grid-t1", "The grid on one llvmpipe thread (256^2, half a voxel)",
     "--grid-windows 256 --grid-distances 0.5 --grid-threads 1 --grid-views 8"),
)
GPU_RESULTS = "results-gpu"    # Benchmarks/results-gpu/: --gpu-check's
BEFORE = "results-grid-before"  # the first part on the code before this round (71b706a), same session
AGAIN = "results-grid-again"    # the first part again on the same build, right after it (the noise)


def benchmarks_section(benchmarks_dir):
    """BENCHMARKS.md's section on the device-fitted cost model (issue 12):
    how to run the grid and the GPU check, and what the stored runs in
    Benchmarks/results-grid/ and Benchmarks/results-gpu/ found."""
    lines = [
        "Issue 12: the automatic brick size (2^3 where its memory fits, up to 32^3) and the leap are "
        "chosen every frame from a cost model fitted on the device while it renders (GL timer "
        "queries; `vtkBrickCostModel`, `vtkBrickCostExplorer`), remembered per device in "
        "`$XDG_CACHE_HOME/brickvertex/cost-model.json`.",
        "",
        "- `./run bench --grid` — the regime grid: sample distance 0.25, 0.5 and 2.5 voxels, windows "
        "256^2 and 768^2, `LP_NUM_THREADS` 1 and 2, shading on and off, on six scenes (generated "
        "blobs and engine, engine-interior, tooth, neghip, ct_avm); every fixed configuration (sizes "
        "2-32, leaping off and forced) timed side by side with auto from a cold start, every first "
        "frame and auto's frame compared with VTK's. Hours on two cores: run it on a quiet machine as "
        "`flock /tmp/bench.lock ./run bench --grid --out Benchmarks/%s` (`--resume` finishes an "
        "interrupted run; `--only PATTERN` one scene), then `./run bench --report --out "
        "Benchmarks/results` to regenerate this file." % GRID_RESULTS,
        "- `./run bench --grid --quick` — the same measurements, tiny (two 64^3 scenes, 160^2): "
        "minutes, a check that the grid runs.",
        "- `./run bench --gpu-check` — the short subset for a machine with a GPU (every fixed size, "
        "auto, leaping forced and off, VTK's mapper timed, image checks; eight scenes at 1024^2, "
        "sample distance 0.25 and 1): builds, runs, and writes `Benchmarks/%s/` (beside "
        "`Benchmarks/results/`); nothing starts after %d s, so it ends within 8 minutes. It needs "
        "the GPU's own GL (an X server on the GPU's driver): under this project's Xvfb it gets "
        "llvmpipe, and says so (`Not a GPU` in its grid.md). `--gpu-check --quick` is its dry run." % (
            GPU_RESULTS, GPU_BUDGET_S),
        "",
    ]
    extremes = [(folder, title) for folder, title, _ in GRID_EXTREMES]
    lines += ["The grid below is the 256^2, half- and 2.5-voxel, two-thread part (`--grid-windows 256 "
              "--grid-distances 0.5 2.5 --grid-threads 2 --grid-views 8`, %d rounds per orbit position); "
              "the other regimes were run one axis at a time:" % REPEATS] + \
             ["- `Benchmarks/%s/`: `./run bench --grid %s`" % (folder, args) for folder, _, args in GRID_EXTREMES] + \
             ["- `Benchmarks/%s/`: the first part again, run in the same session on the code before "
              "this round (71b706a: switches priced without the change's first frame, frames learned a "
              "frame later, a clamped term's uncertainty dropped), for comparison; not shown below"
              % BEFORE,
              "- `Benchmarks/%s/`: the first part once more on the same build, right after it: what "
              "this machine's noise does to the figures; not shown below" % AGAIN, ""]
    for folder, title in [(GRID_RESULTS, "The grid")] + extremes + [(GPU_RESULTS, "The GPU check")]:
        path = os.path.join(benchmarks_dir, folder, "results.json")
        if not os.path.exists(path):
            if folder in dict(extremes):
                continue
            if folder == GPU_RESULTS:
                lines += ["%s: not run — no machine with a GPU was available to this work; the "
                          "command above is ready for one." % title, ""]
            else:
                lines += ["%s: not run yet (the command above)." % title, ""]
            continue
        with open(path) as f:
            data = json.load(f)
        subset = data.get("subset")
        lines += ["%s (`Benchmarks/%s/`, mode %s%s):" % (
            title, folder, data.get("mode"),
            "; only a subset: %s — not the whole grid (the device line gives the load average at the "
            "start)" % ", ".join("%s %s" % (k, v) for k, v in sorted(subset.items()))
            if subset else ""), "", report(data), ""]
    return "\n".join(lines).rstrip() + "\n"

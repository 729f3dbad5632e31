"""BENCHMARKS.md from a results dict (nothing is rendered here).

write(results, heatmaps, md_path, plots_folder) draws the plots into
plots_folder and writes the Markdown file, linking the plots relative to it.
"""
import math
import json
import os
import statistics

from . import grid, methods as methods_, metrics, paper, plan, plots

SIZES = [2, 4, 8, 16, 32]


# -- formatting ----------------------------------------------------------------

def f(value, digits=2, none="–"):
    if value is None:
        return none
    if isinstance(value, float) and math.isinf(value):
        return "∞"
    return "%.*f" % (digits, value)


def fps(value):
    if value is None:
        return "–"
    return "%.2f" % value if value < 10 else "%.1f" % value if value < 100 else "%.0f" % value


def ms(value):
    if value is None:
        return "–"
    return "%.2f" % value if value < 10 else "%.1f" % value if value < 100 else "%.0f" % value


def bytes_(n):
    if n is None:
        return "–"
    for unit, size in (("GiB", 1 << 30), ("MiB", 1 << 20), ("KiB", 1 << 10)):
        if n >= size:
            return "%.1f %s" % (n / float(size), unit)
    return "%d B" % n


def pct(value, digits=1):
    return "–" if value is None else "%.*f %%" % (digits, 100.0 * value)


def table(header, rows, align=None):
    align = align or ["l"] + ["r"] * (len(header) - 1)
    marks = {"l": "---", "r": "---:", "c": ":---:"}
    out = ["| " + " | ".join(header) + " |", "|" + "|".join(marks[a] for a in align) + "|"]
    out += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(out)


def error_cell(err):
    if not err:
        return "–"
    return "%s: max %d/255, %s of pixels differ, PSNR %s dB" % (
        "equal" if err["passed"] else "differs", err["max_difference"],
        pct(1.0 - err["identical_fraction"], 2), f(err["psnr"], 1))


# -- selection -----------------------------------------------------------------

class Index(object):
    def __init__(self, results):
        self.results = results
        self.scenes = {s["name"]: s for s in results["scenes"]}
        self.rows = {}
        for r in results["rows"]:
            if r["kind"] == "speed":
                self.rows.setdefault(r["scene"], {})[r["method"]] = r

    def group(self, *groups):
        return [s for s in self.results["scenes"] if s["group"] in groups and s["name"] in self.rows]

    def row(self, scene, method):
        return self.rows.get(scene, {}).get(method)


def leap_rows(rows):
    """(entry/exit-only row, leaping row) among a scene's rows, or Nones."""
    auto = rows.get("bv-auto")
    entry = rows.get("bv-auto-entryexit") or (auto if auto and auto.get("interior_leaping") is False else None)
    leap = rows.get("bv-auto-leap") or (auto if auto and auto.get("interior_leaping") else None)
    return entry, leap


# -- sections --------------------------------------------------------------------

def banner(results):
    mode = results.get("mode", "?")
    problems = []
    if mode != "full":
        problems.append("`%s` run" % mode)
    if not results.get("finished"):
        problems.append("the run did not finish")
    if results.get("failures"):
        problems.append("%d scene(s) failed" % len(results["failures"]))
    missing = [l for l in results.get("left_out", [])]
    if missing:
        problems.append("%d scene(s) left out" % len(missing))
    if not problems:
        return ""
    return ("> **NOT the final full run.** These numbers come from a run that is not a complete "
            "full run (%s); they show what the report looks like and are not benchmark results. "
            "The full run is `./run bench` on an idle machine, then `./run bench --report`.\n"
            % ", ".join(problems))


def machine_section(results):
    m = results.get("machine", {})
    load = m.get("load_average_start"), m.get("load_average_end")
    rows = [
        ["CPU", "%s, %s logical cores" % (m.get("host_cpu", "?"), m.get("cpu_count", "?"))],
        ["OpenGL", "%s; %s" % (m.get("gl_renderer", "?"), m.get("gl_version", "?"))],
        ["Mesa", m.get("mesa") or "?"],
        ["VTK", "%s (ParaView 5.11's)" % m.get("vtk", "?")],
        ["OS", "%s, kernel %s, Python %s" % (m.get("os", "?"), m.get("kernel", "?"), m.get("python", "?"))],
        ["llvmpipe threads", m.get("lp_num_threads") or "default (all cores)"],
        ["load average", "%s at the start, %s at the end (1 min)" % (
            f(load[0][0] if load[0] else None), f(load[1][0] if load[1] else None))],
        ["date, commit", "%s, %s" % (m.get("date", "?"), m.get("commit", "?"))],
        ["run time", "%.0f min" % (results.get("seconds", 0) / 60.0)],
    ]
    text = table(["", ""], rows, ["l", "l"])
    text += ("\n\nNo GPU: Mesa's llvmpipe runs VTK's GLSL on the CPU cores. A frame time here is a "
             "CPU time, and other processes change it, so only **ratios measured side by side in "
             "the same run** mean anything; absolute frames/s are not comparable with the paper's "
             "GPU or with another machine.")
    return text


def method_section(results):
    cat = methods_.catalogue()
    lines = []
    for key in plan.ALL_METHODS:
        if key in cat:
            m = cat[key]
            lines.append("- `%s` — %s: %s." % (key, m.label, m.note))
    config = results.get("config", {})
    if not config.get("leaping_available"):
        lines.append("- interior leaping (issue 8) is not in this build of the mapper: the leaping "
                     "variants were not run.")
    return "\n".join(lines)


def how_section(results):
    limits = results.get("config", {}).get("limits", metrics.LIMITS)
    return "\n".join([
        "- **One process, one window per scene, interleaved.** Every method renders the same "
        "volume, property and camera orbit in the same window (so VTK's jitter noise texture and "
        "the window's resources are shared). At each orbit position every method renders one "
        "frame, in an order rotated by one method per position (A B C, B C A, …).",
        "- **A frame** is `vtkRenderWindow::Render()` plus `WaitForCompletion()` (glFinish), wall "
        "clock. Two untimed warm-up frames per method come first (shader compilation, brick "
        "build, first cull); the first one's time is kept as *first frame*.",
        "- **Figures**: the median frame time over the orbit and its frames/s; the *ratio* is the "
        "median over orbit positions of baseline time / method time at the same position "
        "(> 1: faster than VTK).",
        "- **Sampling**: sample distance half a voxel (× the smallest spacing), "
        "`AutoAdjustSampleDistances` off, image sample distance 1, no jittering, linear "
        "interpolation, shading on, early ray termination as VTK does it, unless a sweep says "
        "otherwise.",
        "- **E and B** come from separate counting frames (`SetSampleCounting`; counting "
        "serialises llvmpipe, so a counting frame is never a timed one): E = samples with "
        "non-zero classified opacity / samples taken, B = samples inside a visible brick / "
        "samples taken, summed over the counted orbit positions. The baseline's are counted by "
        "this mapper with skipping off (VTK's own ray caster; the images are identical), its B "
        "at the automatic brick size. Not defined for the CPU mapper, the smart mapper, MIP/MinIP.",
        "- **Image error**: every timed frame is compared with the baseline's frame at the same "
        "position, with the project's rules (README, *Image tests*; `bv-image-compare`, restated "
        "in numpy in `Benchmarks/bvbench/metrics.py` and checked against the tool by the quick "
        "test): over the covered pixels, equal means ≥ %s identical, ≤ %s above %d/255, none "
        "above %d/255. The worst position is reported. The baseline's own row compares its timed "
        "frame with its warm-up frame (repeatability)." % (
            pct(limits["min_identical_fraction"]), pct(limits["max_major_fraction"], 2),
            limits["minor_level"], limits["max_level"]),
        "- **Re-cull** after an opacity edit: the scene's opacity and a copy with its ramp moved "
        "up by 3 % of the value span, alternated; the mapper's own cull timer (CPU wall clock "
        "between two glFinish) on each edit that re-culled, median. Measured with a fresh mapper "
        "per brick size, rendered alone (several mappers culling in turn in one window make VTK's "
        "shader cache re-link the cull program; see `Benchmarks/bvbench/runner.py`, `recull`).",
        "- **Brick build**: the mapper's timer of its first (only) range build.",
        "- **Extra memory**: CPU = the cached brick-range array; GPU = in runs since issue 13 the mapper's own counters "
        "(`GetGPUMemorySize()`: every GL buffer and texture it allocated beyond VTK's mapper, "
        "counted where allocated; `GetBrickGPUMemorySize()`: the part that grows with the "
        "bricks: ranges, survivor indices, occupancy), as fractions of the volume texture VTK "
        "uploads anyway (`Benchmarks/bvbench/memory.py`); results recorded earlier computed it "
        "from the counts (the table says which).",
    ])


def summary_section(ix):
    scenes = ix.group("real", "real-like", "blobs")
    if not scenes:
        return "No real or real-like scene in this run."
    rows = []
    for s in scenes:
        r = ix.rows[s["name"]]
        base, auto = r.get("vtk-gpu"), r.get("bv-auto")
        series = [(row["ratio"], row["brick_size"]) for k, row in r.items()
                  if row["family"] == "brickvertex" and row["skipping"] and k[3:].isdigit()]
        best = max(series) if series else None
        bv = [row for row in r.values() if row["family"] == "brickvertex"]
        equal = all((row.get("error") or {}).get("passed") for row in bv)
        v = s["volume"]
        rows.append([
            "%s%s" % (s["name"], " (lossy)" if s.get("lossy") else ""),
            "%s %s" % ("×".join(map(str, v["dims"])), v["dtype"]),
            fps(base["fps"]) if base else "–",
            ("%s (%d³)" % (f(best[0]), best[1])) if best else "–",
            ("%s (%s³)" % (f(auto["ratio"]), auto["brick_size"])) if auto else "–",
            "%s → %s" % (f(base.get("E"), 3) if base else "–", f(auto.get("E"), 3) if auto else "–"),
            f(auto.get("B"), 3) if auto else "–",
            "%s/%s" % (auto.get("visible_bricks"), auto.get("bricks")) if auto else "–",
            "yes" if equal else "**no**",
        ])
    return table(["scene", "volume", "VTK fps", "best ratio (brick)", "auto ratio (brick)",
                  "E: VTK → auto", "B auto", "visible bricks (auto)", "images equal"], rows)


def table1_section(ix):
    rows = []
    for name in paper.TABLE1_ORDER:
        scene = next((s for s in ix.group("real") if s.get("paper") == name), None)
        if scene is None:
            rows.append([name, "not in this run"] + [""] * 7)
            continue
        r = ix.rows[scene["name"]]
        base = r.get("vtk-gpu")
        cells = []
        for size in SIZES:
            row = r.get("bv-%d" % size)
            cells.append("%s (%s)" % (fps(row["fps"]), f(row["ratio"])) if row else "–")
        auto = r.get("bv-auto")
        cells.append("%s (%s) [%s³]" % (fps(auto["fps"]), f(auto["ratio"]), auto["brick_size"]) if auto else "–")
        v = scene["volume"]
        rows.append(["%s — `%s`%s" % (name, scene["name"], " (lossy)" if scene.get("lossy") else ""),
                     "×".join(map(str, v["dims"])), fps(base["fps"]) if base else "–"] + cells)
    ours = table(["data set", "size", "A: VTK fps"] + ["%d³" % s for s in SIZES] + ["auto"], rows)
    ours += ("\n\n–: not run (brick size 2 only up to %.1f million bricks; see *What was run*)."
             % (plan.MAX_BRICKS_AT_SIZE_2 / 1e6))
    prow = []
    for name in paper.TABLE1_ORDER:
        size, base, sizes = paper.TABLE1[name]
        prow.append([name, size, base] + ["%d (%.2f)" % (sizes[s], sizes[s] / float(base)) for s in SIZES])
    theirs = table(["data set", "size", "A fps"] + ["%d³" % s for s in SIZES], prow)
    return ("**This run** (frames/s, ratio to VTK in parentheses; window %s):\n\n%s\n\n"
            "**The paper** (%s; its Table 1):\n\n%s" % (
                _window_of(ix, "real"), ours, paper.MACHINE, theirs))


def _window_of(ix, group):
    windows = sorted(set("%d×%d" % tuple(s["window"]) for s in ix.group(group)))
    return ", ".join(windows) or "–"


def table2_section(ix):
    rows = []
    candidates = [s for s in ix.group("real") if s.get("paper")] + \
        [s for s in ix.group("volume-size", "real-like")] + \
        [s for s in ix.results["scenes"] if s["group"] == "cull-only"]
    cull_only = {}
    for r in ix.results["rows"]:
        if r["kind"] == "cull":
            cull_only[(r["scene"], r["brick_size_requested"])] = r
    for s in candidates:
        cells, any_ = [], False
        for size in SIZES:
            row = ix.row(s["name"], "bv-%d" % size) or cull_only.get((s["name"], size))
            if row and row.get("cull_ms_median") is not None:
                cells.append("%s (%s bricks)" % (ms(row["cull_ms_median"]), _count(row.get("bricks"))))
                any_ = True
            else:
                cells.append("–")
        if any_:
            v = s["volume"]
            rows.append([s["name"], "×".join(map(str, v["dims"]))] + cells)
    ours = table(["scene", "size"] + ["%d³" % s for s in SIZES], rows) if rows else "No re-cull was measured."
    theirs = table(["", "size"] + ["%d³" % s for s in SIZES],
                   [["paper (GPU)", "512³"] + [("%g" % paper.TABLE2[s]) for s in SIZES]])
    return ("Re-cull time in ms after an opacity edit (median of the edits; bricks culled in "
            "parentheses):\n\n%s\n\n**The paper** (its Table 2, %s):\n\n%s" % (ours, paper.MACHINE, theirs))


def _count(n):
    if n is None:
        return "?"
    if n >= 1e6:
        return "%.1fM" % (n / 1e6)
    if n >= 1e3:
        return "%.0fk" % (n / 1e3)
    return str(n)


def efficiency_section(ix):
    scenes = ix.group("real", "real-like", "blobs", "volume-size")
    rows = []
    for s in scenes:
        r = ix.rows[s["name"]]
        base = r.get("vtk-gpu")
        if not base or base.get("E") is None:
            continue
        cells = []
        for size in SIZES:
            row = r.get("bv-%d" % size)
            cells.append("%s / %s" % (f(row["E"], 3), f(row["B"], 3)) if row and row.get("E") is not None else "–")
        auto = r.get("bv-auto")
        entry, leap = leap_rows(r)
        rows.append([s["name"], f(base["E"], 3), f(base["B"], 3)] + cells + [
            "%s / %s" % (f(auto["E"], 3), f(auto["B"], 3)) if auto else "–",
            "%s / %s" % (f(entry["E"], 3), f(entry["B"], 3)) if entry else "–",
            "%s / %s" % (f(leap["E"], 3), f(leap["B"], 3)) if leap else "–"])
    if not rows:
        return "No counting frames in this run."
    return table(["scene", "E VTK", "B VTK"] + ["E / B %d³" % s for s in SIZES] +
                 ["E / B auto", "E / B entry/exit only", "E / B leaping"], rows)


def memory_section(ix):
    rows = []
    for s in ix.group("real", "real-like", "blobs", "volume-size"):
        r = ix.rows[s["name"]]
        for key in ["bv-auto"] + ["bv-%d" % size for size in SIZES]:
            row = r.get(key)
            mem = row.get("memory") if row else None
            if not mem:
                continue
            if key == "bv-auto" and r.get("bv-%d" % row["brick_size"]):
                continue  # the same as its fixed size
            rows.append([s["name"], "%s³%s" % (row["brick_size"], " (auto)" if key == "bv-auto" else ""),
                         _count(mem["bricks"]), bytes_(mem["cpu_bytes"]), bytes_(mem["gpu_bytes"]),
                         bytes_(mem.get("brick_gpu_bytes")) if "brick_gpu_bytes" in mem else "–",
                         bytes_(mem["volume_texture_bytes"]), pct(mem["gpu_fraction"]),
                         pct(mem.get("brick_gpu_fraction")) if "brick_gpu_fraction" in mem else "–",
                         pct(mem["cpu_fraction"]), ms(row.get("build_ms"))])
    if not rows:
        return "No brick memory recorded."
    measured = any(row[5] != "–" for row in rows)
    note = "" if measured else (
        "Recorded before issue 13: GPU bytes computed from the counts of the layout of then "
        "(11 floats of brick vertex, 4 of survivor and two RGBA32F range texels per brick); see "
        "*Brick memory and build speed* below for the mapper's own counters on the compact "
        "layout.\n\n")
    return note + table(["scene", "brick", "bricks", "CPU (ranges)",
                         "GPU (mapper's counter)" if measured else "GPU (computed)",
                         "of which bricks", "volume texture", "GPU / volume", "bricks / volume",
                         "CPU / volume", "brick build ms"], rows)


def lean_section(results_dir):
    """Issue 13's measurements (Benchmarks/lean.py), if their JSON files lie
    beside results.json: brick GPU memory by the mapper's counters and range
    build speed."""
    out = []
    path = os.path.join(results_dir or ".", "lean-memory.json")
    if os.path.exists(path):
        with open(path) as f:
            rows = json.load(f)
        out.append("Brick GPU memory by the mapper's own counter (`GetBrickGPUMemorySize()`) after "
                   "a skipping frame at 256², against the volume texture (`./run python "
                   "Benchmarks/lean.py memory`):\n")
        out.append(table(["volume", "type", "brick", "bricks", "brick GPU bytes", "of the volume",
                          "all GPU bytes"],
                         [[r["volume"], r["dtype"], "%d³%s" % (r["brick size"], " (auto)" if r["auto"] else ""),
                           _count(r["bricks"]), bytes_(r["brick GPU bytes"]),
                           "%.2f %%" % r["brick GPU / volume %"], bytes_(r["GPU bytes"])] for r in rows]))
        out.append("")
    path = os.path.join(results_dir or ".", "lean-build.json")
    if os.path.exists(path):
        with open(path) as f:
            everything = json.load(f)
        rows = [r for r in everything if "ms" in r]
        load = [r["load_average"] for r in everything if "load_average" in r]
        out.append("Range build of the finest level (4³ bricks, one-voxel apron), best of three "
                   "(one run for the per-brick loop above 300 MB), side by side in one process "
                   "(`./run python Benchmarks/lean.py build --large`%s); every build gave identical "
                   "ranges:\n" % (", load average %.2f at the start" % load[0] if load else ""))
        out.append(table(["volume", "MB", "backend", "threads", "build", "ms", "MB/s"],
                         [[r["volume"], "%.0f" % r["MB"], r["backend"], str(r["threads"]), r["build"],
                           "%.0f" % r["ms"], "%.0f" % r["MB/s"]] for r in rows]))
        out.append("")
    return "\n".join(out)


def regression_section(results_dir):
    """Frame times of this build against the build before issues 11-15
    (Benchmarks/regression.py), if regression.json lies beside results.json."""
    path = os.path.join(results_dir or ".", "regression.json")
    if not os.path.exists(path):
        return ""
    with open(path) as f:
        data = json.load(f)
    rows = data["rows"]
    worst = min(rows, key=lambda r: r["ratio"] / r["vtk_ratio"])
    out = ["This build against the build before issues 11-15 (commit 6178201), side by side "
           "(`./run python Benchmarks/regression.py --before OLD/build`: one child process per build "
           "and round, alternating, %d rounds of %d timed frames at %d², methods interleaved frame "
           "by frame, camera turning). Ratio = before / after median frame (above 1: faster now); "
           "VTK's mapper is the same code in both, so its ratio is the noise. Images: the two "
           "builds' last frames.\n" % (data["rounds"], data["frames"], data["window"]),
           table(["scene", "method", "before ms", "after ms", "ratio", "VTK's ratio", "images"],
                 [[r["scene"], r["method"], "%.1f" % r["before_ms"], "%.1f" % r["after_ms"],
                   "%.3f" % r["ratio"], "%.3f" % r["vtk_ratio"],
                   "equal (max %d/255)" % r["max"] if r["equal"] else "**differ** (max %d/255)" % r["max"]]
                  for r in rows]),
           "",
           "Slowest against VTK's noise: %s %s, %.3f (VTK %.3f); %d of %d rows at or above 0.97; "
           "%d of %d image pairs equal." % (
               worst["scene"], worst["method"], worst["ratio"], worst["vtk_ratio"],
               sum(1 for r in rows if r["ratio"] >= 0.97), len(rows),
               sum(1 for r in rows if r["equal"]), len(rows)),
           ""]
    return "\n".join(out)


def criteria_section(ix):
    """Issue 8's done-when, per scene, from the rows as measured: B with
    leaping on (forced where the cost model decides against it), frames/s of
    the default (bv-auto) against entry/exit only and against VTK, and the
    automatic brick size against the best fixed size."""
    rows, misses = [], []
    for s in ix.group("real", "real-like", "blobs"):
        r = ix.rows[s["name"]]
        auto, base = r.get("bv-auto"), r.get("vtk-gpu")
        entry, _ = leap_rows(r)
        forced = r.get("bv-auto-leap")
        if not auto:
            continue
        leaped = forced or (auto if auto.get("interior_leaping") else None)
        b_leap = leaped.get("B") if leaped else None
        vs_entry = pairwise(auto, entry) if entry and entry is not auto else None
        # The default without a leap at the entry/exit-only mode's size is that
        # configuration: the pairwise ratio then differs from 1 only by noise.
        same_as_entry = bool(entry) and entry is not auto and not auto.get("interior_leaping") and \
            entry.get("brick_size") == auto.get("brick_size")
        fixed = [row for k, row in r.items()
                 if row["family"] == "brickvertex" and row["skipping"] and k[3:].isdigit()]
        best = max(fixed, key=lambda row: row["fps"]) if fixed else None
        candidates = [row for row in fixed if row["brick_size"] >= 4]
        best_candidate = max(candidates, key=lambda row: row["fps"]) if candidates else None
        # The automatic choice of the best size is that configuration itself:
        # its frames/s then differ from the fixed row's only by noise.
        vs_best = auto["fps"] / best["fps"] if best else None
        same_size = best is not None and best["brick_size"] == auto.get("brick_size")
        checks = [("B", b_leap is None or b_leap >= 0.9),
                  ("vs entry/exit", vs_entry is None or vs_entry >= 0.97 or same_as_entry),
                  ("vs VTK", auto.get("ratio") is not None and auto["ratio"] >= 0.97),
                  ("vs best fixed", vs_best is None or vs_best >= 0.9 or same_size)]
        failed = [name for name, ok in checks if not ok]
        if failed:
            misses.append("`%s` (%s)" % (s["name"], ", ".join(failed)))
        rows.append([s["name"], f(b_leap, 3), f(auto.get("B"), 3),
                     "on" if auto.get("interior_leaping") else "off",
                     f(vs_entry) + (" (the same configuration)" if same_as_entry else ""), f(auto.get("ratio")),
                     ("%s (%s³ vs %s³)" % (f(vs_best), auto.get("brick_size"), best["brick_size"]) +
                      (", the same size" if same_size else "")) if best else "–",
                     ("%s (%s³)" % (f(auto["fps"] / best_candidate["fps"]), best_candidate["brick_size"])
                      if best_candidate else "–"),
                     "yes" if not failed else "**no**: " + ", ".join(failed)])
    if not rows:
        return "No real, real-like or blob scene in this run."
    text = table(["scene", "B, leaping on", "B, default", "default leaps", "default vs entry/exit only",
                  "default vs VTK", "auto vs best fixed size (fps)", "auto vs best of 4³–32³", "all met"], rows)
    text += ("\n\nThresholds (issue 8): B ≥ 0.9 with leaping on (`bv-auto-leap`, forced wherever a "
             "culled brick lies between visible ones); the default (`bv-auto`: automatic size, "
             "leaping where the cost model predicts it pays) at ≥ 0.97× the entry/exit-only mode "
             "and ≥ 0.97× VTK (pairwise medians over the orbit); the automatic size within 10 % of "
             "the fastest fixed size (met where the automatic choice is the fastest size). "
             "–: not run (B, leaping on: no leaping row). The automatic size chooses among 4³ to 32³ "
             "(brick size 2 is not a candidate: eight times the bricks and the memory of 4³); the "
             "last column compares it with those candidates alone. ")
    text += ("Missed: " + "; ".join(misses) + "." if misses else "Every scene meets all four.")
    return text


def pairwise(faster, slower):
    """Median over shared orbit positions of slower's time / faster's time."""
    a = dict(zip(faster["views"], faster["frames_ms"]))
    b = dict(zip(slower["views"], slower["frames_ms"]))
    ratios = sorted(b[v] / a[v] for v in a if v in b and a[v] > 0)
    return statistics.median(ratios) if ratios else None


def others_section(ix):
    rows = []
    for s in ix.group("real", "real-like", "blobs"):
        r = ix.rows[s["name"]]
        entry, leap = leap_rows(r)
        for key in ("bv-noskip", "vtk-fixedpoint", "vtk-smart", "bv-auto-entryexit", "bv-auto-leap"):
            row = r.get(key)
            if row:
                versus = pairwise(leap, entry) if key == "bv-auto-leap" and entry else None
                rows.append([s["name"], "`%s`" % key, fps(row["fps"]), f(row["ratio"]),
                             "%s–%s" % (f(row.get("ratio_min")), f(row.get("ratio_max"))),
                             f(versus), error_cell(row.get("error"))])
        if leap is not None and leap is r.get("bv-auto") and entry is not None:
            rows.append([s["name"], "`bv-auto` (leaping, the default)", fps(leap["fps"]), f(leap["ratio"]),
                         "%s–%s" % (f(leap.get("ratio_min")), f(leap.get("ratio_max"))),
                         f(pairwise(leap, entry)), error_cell(leap.get("error"))])
    if not rows:
        return "No other mapper in this run."
    return table(["scene", "method", "fps", "ratio to VTK", "ratio range",
                  "leaping vs entry/exit only", "image vs VTK"], rows)


def scaling_section(ix, group):
    rows = []
    for s in ix.group(group):
        r = ix.rows[s["name"]]
        base = r.get("vtk-gpu")
        cells = []
        for key in ("bv-auto", "bv-4", "bv-8", "bv-16", "bv-32", "bv-2"):
            row = r.get(key)
            cells.append("%s (%s)" % (ms(row["median_ms"]), f(row["ratio"])) if row else "–")
        v = s["volume"]
        rows.append([s["name"], "×".join(map(str, v["dims"])), "%d×%d" % tuple(s["window"]),
                     ms(base["median_ms"]) if base else "–"] + cells)
    if not rows:
        return None
    return table(["scene", "volume", "window", "VTK ms", "auto ms (ratio)", "4³", "8³", "16³", "32³", "2³"], rows)


def accuracy_section(results):
    rows = [r for r in results["rows"] if r["kind"] == "accuracy"]
    if not rows:
        return None
    scene = next((s for s in results["scenes"] if s["group"] == "accuracy"), {})
    ref = scene.get("reference", {})
    out = []
    for r in rows:
        out.append([r["sweep"], f(r["sample_distance_voxels"], 3), f(r["image_sample_distance"], 1),
                    "on" if r["jitter"] else "off", "`%s`" % r["method"] +
                    (" (%s³)" % r["brick_size"] if r.get("brick_size") else ""),
                    ms(r["median_ms"]), f(r["ratio"]), f(r["psnr_vs_reference"], 1),
                    f(r["ssim_vs_reference"], 4), r["max_vs_reference"],
                    ("equal" if r["error"]["passed"] else "**differs**") if r.get("error") else "–"])
    return ("Scene `%s` (%s, window %s, %d orbit positions). Reference: VTK's mapper at %s voxel, "
            "image sample distance 1, no jitter (%s ms per frame). PSNR over the covered pixels, "
            "SSIM (scikit-image, RGB, whole image) averaged over the positions; *vs VTK*: this "
            "mapper's image against the baseline's at the same settings.\n\n" % (
                scene.get("name"), scene.get("source"), "×".join(map(str, scene.get("window", []))),
                scene.get("views", 0), ref.get("sample_distance_voxels"),
                ms(statistics.median(ref["frames_ms"])) if ref.get("frames_ms") else "?")
            + table(["sweep", "sample dist. (voxels)", "image sample dist.", "jitter", "method", "ms",
                     "ratio", "PSNR dB", "SSIM", "max diff", "vs VTK"], out))


def scene_details(ix):
    parts = []
    for s in ix.results["scenes"]:
        if s["name"] not in ix.rows:
            continue
        v = s["volume"]
        opacity = ", ".join("(%g, %g)" % tuple(p) for p in s["opacity"])
        head = ("### `%s` — %s\n\n%s, %s %s, spacing %s, values %g..%g. Window %d×%d, %d orbit "
                "positions, zoom %g, sample distance %g voxel. Opacity (value, alpha): %s — %s%s\n" % (
                    s["name"], s["title"], s["source"], "×".join(map(str, v["dims"])), v["dtype"],
                    "×".join("%g" % x for x in v["spacing"]), v["value_range"][0], v["value_range"][1],
                    s["window"][0], s["window"][1], s["views"], s["zoom"], s["sample_distance_voxels"],
                    opacity, s["why"], " **Lossy data set** (a ZFP preview): label results on it as such."
                    if s.get("lossy") else ""))
        rows = []
        for key, row in ix.rows[s["name"]].items():
            mem = row.get("memory") or {}
            rows.append(["`%s`%s" % (key, " (%s³)" % row["brick_size"] if key == "bv-auto" else ""),
                         ms(row["median_ms"]), fps(row["fps"]), f(row["ratio"]),
                         "%d" % len(row["frames_ms"]), ms(row["first_frame_ms"]),
                         f(row.get("E"), 3), f(row.get("B"), 3),
                         "%s/%s" % (row.get("visible_bricks"), row.get("bricks")) if row.get("bricks") else "–",
                         ms(row.get("build_ms")), ms(row.get("cull_ms_median")),
                         pct(mem.get("gpu_fraction")) if mem else "–", error_cell(row.get("error"))])
        fallback = [(k, r["fallback_reason"]) for k, r in ix.rows[s["name"]].items()
                    if r.get("fallback_reason") and r.get("skipping")]
        text = head + "\n" + table(["method", "median ms", "fps", "ratio", "frames", "first frame ms",
                                    "E", "B", "visible/bricks", "build ms", "re-cull ms", "GPU extra",
                                    "image vs VTK"], rows)
        if fallback:
            text += "\n\nFell back to the plain ray caster: " + "; ".join(
                "`%s`: %s" % kv for kv in fallback) + "."
        parts.append(text)
    return "\n\n".join(parts)


def budget_section(results):
    rows = []
    for s in results["scenes"]:
        strides = s.get("strides") or {}
        rows.append([s["name"], s["group"], "%d×%d" % tuple(s["window"]), s["views"],
                     len(s.get("methods", [])) or "–",
                     ", ".join("%s every %d" % kv for kv in strides.items()) or "–",
                     "%.0f" % s["seconds"], "%.1f → %.1f" % tuple(s.get("load_average", [0, 0])),
                     s.get("notes") or ""])
    text = table(["scene", "group", "window", "orbit positions", "methods", "subsampled",
                  "seconds", "load avg", "notes"], rows)
    left = results.get("left_out", [])
    if left:
        text += "\n\nLeft out: " + "; ".join("`%s` (%s)" % (l["scene"], l["reason"]) for l in left) + "."
    if results.get("failures"):
        text += "\n\nFailed: " + "; ".join("`%s`" % x["scene"] for x in results["failures"]) + \
            " (tracebacks in results.json)."
    return text


def comparison_section(ix):
    ours = []
    for name in paper.TABLE1_ORDER:
        scene = next((s for s in ix.group("real") if s.get("paper") == name), None)
        if scene is None:
            continue
        r = ix.rows[scene["name"]]
        best = max(((row["ratio"], row["brick_size"]) for k, row in r.items()
                    if row["family"] == "brickvertex" and row["skipping"] and k[3:].isdigit()), default=None)
        _, _, sizes = paper.TABLE1[name]
        pbest = max((paper.ratio(name, s), s) for s in sizes)
        if best:
            ours.append("%s: best %.2f× at %d³ here, %.2f× at %d³ in the paper" % (
                name, best[0], best[1], pbest[0], pbest[1]))
    lines = [
        "- **Hardware.** The paper measured a 2009 desktop GPU (Radeon HD 5870) under DirectX 11; "
        "here Mesa's llvmpipe runs the same kind of GLSL on two shared CPU cores. On a GPU "
        "thousands of rays run in lock-step and a rasterised cube is almost free; on llvmpipe "
        "every fragment and every sample is CPU work, so rasterising many small bricks (2³, "
        "4³) costs relatively more, and the frame has fixed costs (VTK's passes, the copy to the "
        "window) that a GPU hides. Absolute frames/s differ by two orders of magnitude; compare "
        "ratios only.",
        "- **Data sizes.** The shared engine is 256×256×128 (its usual size); the paper quotes "
        "512³ for Engine and Foot, most likely resampled. The foot here is the 256³ lossy "
        "preview, and the paper's Head is stood in for by a 256³ T1 MRI (`mri_head`), not the "
        "paper's scan. Fewer voxels per ray means less empty space to skip per ray, so the "
        "speed-ups here are expected to be smaller than the paper's at the same opacity.",
        "- **Window.** 384×384 here (the paper: 1024×1024): fewer rays per rasterised brick face.",
        "- **Opacity and view.** The paper does not publish its transfer functions or cameras; "
        "ours are fixed in `Benchmarks/bvbench/scenes.py` (listed per scene below) and the "
        "figures are medians over an orbit, not one view.",
        "- **Exactness.** This mapper keeps VTK's image: per-brick min and max with a one-voxel "
        "apron (the apron keeps bricks next to visible ones that the paper's D_max test would "
        "drop; the min/max test drops bricks above an opacity band that D_max keeps), and rays "
        "snapped to VTK's sample lattice. Every row above carries its image error.",
    ]
    if ours:
        lines.append("- **Best brick size.** " + "; ".join(ours) + ".")
    return "\n".join(lines)


def plot_link(plots_rel, made, key, caption):
    if key not in made:
        return ""
    return "![%s](%s/%s)\n\n" % (caption, plots_rel, made[key])


def write(results, heatmaps, md_path, plots_folder, results_dir=None):
    made = plots.all_plots(results, heatmaps, plots_folder)
    rel = os.path.relpath(plots_folder, os.path.dirname(os.path.abspath(md_path)))
    ix = Index(results)
    source = os.path.relpath(os.path.join(results_dir, "results.json"), os.path.dirname(
        os.path.abspath(md_path))) if results_dir else "results.json"
    sections = [
        "# BrickVertex benchmarks\n",
        banner(results),
        "Generated by `./run bench` (`Benchmarks/bench.py`) from `%s`; regenerate this file and its "
        "plots with `./run bench --report` (no rendering). This mapper "
        "(`vtkBrickVertexVolumeMapper`) against VTK's GPU ray caster and the other mappers a VTK "
        "user would pick, on the shared real data sets and generated volumes.\n" % source,
        "## Machine\n", machine_section(results) + "\n",
        "## Methods\n", method_section(results) + "\n",
        "## How it is measured\n", how_section(results) + "\n",
        "## Summary\n", summary_section(ix) + "\n",
        plot_link(rel, made, "brick", "speed against brick size"),
        "## Table 1 analogue: frames/s per brick size\n", table1_section(ix) + "\n",
        "## Table 2 analogue: re-cull after an opacity edit\n", table2_section(ix) + "\n",
        "## Figures of merit: E and B\n",
        "E = non-empty / taken samples (bounded well below 1 by brick granularity), B = samples "
        "inside a visible brick / taken (1.0: no sample outside a visible brick). Cells: E / B.\n",
        efficiency_section(ix) + "\n",
        plot_link(rel, made, "efficiency", "E and B per scene"),
        plot_link(rel, made, "heatmap", "samples per pixel"),
        "## Extra memory\n", memory_section(ix) + "\n",
        "## Brick memory and build speed (issue 13)\n",
        (lean_section(results_dir) or "Not measured in this run.") + "\n",
        "## No frame slower than before (issue 13)\n",
        (regression_section(results_dir) or "Not measured in this run.") + "\n",
        "## Beyond the paper: interior leaping and the automatic brick size (issue 8)\n",
        criteria_section(ix) + "\n",
        "## Overhead and the other mappers\n",
        "`bv-noskip` is this mapper with skipping off (its ratio is the overhead check: it should be "
        "about 1). `vtk-fixedpoint` renders a different image by design and `vtk-smart` one "
        "sampled at its own distance (see *Methods*); their image error is reported, not held to "
        "the limits.\n",
        others_section(ix) + "\n",
        "## The cost model fitted on the device (issue 12)\n",
        grid.benchmarks_section(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))) + "\n",
    ]
    volume = scaling_section(ix, "volume-size")
    if volume:
        sections += ["## Cost against volume size\n", plot_link(rel, made, "volume", "volume size"),
                     "Median ms (ratio to VTK):\n", volume + "\n"]
    window = scaling_section(ix, "window-size")
    if window:
        sections += ["## Cost against window size\n", plot_link(rel, made, "window", "window size"),
                     "Median ms (ratio to VTK):\n", window + "\n"]
    accuracy = accuracy_section(results)
    if accuracy:
        sections += ["## Speed–accuracy trade\n",
                     "Frame time against error for the baseline and this mapper: at equal error "
                     "(the same sample distance gives the same image) this mapper's curve should "
                     "lie to the left.\n", plot_link(rel, made, "accuracy", "speed-accuracy"),
                     accuracy + "\n"]
    sections += [
        "## The paper's numbers beside ours\n", comparison_section(ix) + "\n",
        "## What was run, and what was subsampled\n",
        (plan.__doc__.split("\n\n", 1)[1].strip() + "\n") if results.get("mode", "").startswith("full")
        else "The quick run (`--quick`): tiny volumes and windows, two or three orbit positions.\n",
        budget_section(results) + "\n",
        "## Per-scene details\n", scene_details(ix) + "\n",
    ]
    # The front (issue 14) is its own run (./run bench --front): keep its block.
    from . import front
    sections.append(front.block(md_path))
    os.makedirs(os.path.dirname(os.path.abspath(md_path)), exist_ok=True)
    with open(md_path, "w") as out:
        out.write("\n".join(s for s in sections if s).rstrip() + "\n")
    return md_path, made

"""The speed-accuracy front (issue 14): every mapper a VTK user would pick,
frame time against error, on scenes with and without faint tails.

    ./run bench --front              the full front (--list estimates its time)
    ./run bench --front --quick      one small scene: proves the mode works
    ./run bench --front --report     BENCHMARKS.md's front section from bench-out-front/

Each scene renders, interleaved over one camera orbit, VTK's GPU mapper
(vtk-gpu), VTK's CPU mapper (vtk-fixedpoint) and this mapper exact (bv-auto)
at the same sample distances and image sample distances, and this mapper with
SetSkippingTolerance 1, 2, 4, 8 /255 (bv-tol-N); every frame is compared with
a reference, VTK's GPU mapper at 1/8 voxel (PSNR over the covered pixels,
SSIM), and this mapper's frames with VTK's at the same settings (maximum
difference: at most N/255 for bv-tol-N, 0 for the exact mapper).

The report: per scene a Pareto plot (frame time against PSNR and SSIM) and a
table "at the CPU mapper's error, this mapper's best time": for each CPU
point, the fastest frame of this mapper (exact or with a tolerance) whose
PSNR and SSIM are both at least the CPU mapper's.
"""
import os
import statistics

from . import scenes
from .plan import Item

TOLERANCES = (1, 2, 4, 8)  # grey levels
TOLERANCE_METHODS = ["bv-tol-%d" % n for n in TOLERANCES]
FRONT_METHODS = ["vtk-gpu", "bv-auto", "vtk-fixedpoint"]

# Editor-style functions: the material of interest, and a long faint tail
# (opacity 0.001-0.01) over most of the data range, as ParaView's editor or a
# script leaves it. In the data's own values.
_TAILS = {
    "engine": [(0, 0.0), (15, 0.0), (20, 0.002), (150, 0.006), (200, 0.05), (230, 0.7), (255, 0.9)],
    "mri_head": [(0, 0.0), (10, 0.0), (15, 0.002), (60, 0.008), (110, 0.3), (242, 0.6)],
    "foot_lossy": [(0, 0.0), (20, 0.0), (25, 0.003), (100, 0.01), (170, 0.6), (255, 0.9)],
    "ct_chest": [(0, 0.0), (600, 0.0), (700, 0.001), (1250, 0.004), (1400, 0.15), (2000, 0.6),
                 (2979, 0.9)],
}


def tail_scene_arguments(parser):
    """--scenes (the faint-tail scenes by default), --views and
    --sample-distance, for the scripts that study the tolerance on them
    (Benchmarks/tolerance.py, Benchmarks/tolerance_ceiling.py)."""
    parser.add_argument("--scenes", nargs="*", default=[name + "-tail" for name in _TAILS])
    parser.add_argument("--views", type=int, default=3)
    parser.add_argument("--sample-distance", type=float, default=0.5, help="voxels")


def front_scenes():
    """The scenes of the front: three of the shared data sets as the speed
    runs render them, ct_chest, and faint-tail versions of four."""
    real = {s.name: s for s in scenes.REAL}
    chosen = [real[n].copy(window=(384, 384), views=3, count_views=0, cull_edits=0)
              for n in ("engine", "mri_head", "foot_lossy", "ct_chest")]
    for name, opacity in _TAILS.items():
        base = real[name]
        chosen.append(base.copy(name=name + "-tail", title=base.title + ", faint tail",
                                opacity=list(opacity), window=(384, 384), views=3, count_views=0, cull_edits=0,
                                why="an editor-style function: %s's material and a faint tail "
                                    "(0.001-0.01) over most of its range" % name))
    return chosen


# Image sample distances and the sample distances each is swept at: the
# coarse end reaches the CPU mapper's cheapest settings (2 voxels at every
# second pixel, and beyond: 3 voxels, every third pixel).
COARSE = {2.0: (0.5, 1.0, 2.0, 3.0), 3.0: (1.0, 2.0, 3.0)}


def points(sample_distances=(0.5, 1.0, 1.5, 2.0, 3.0), image_sample_distances=(2.0, 3.0),
           coarse_distances=None, tolerance_distances=(0.5, 1.0), tolerances=TOLERANCE_METHODS):
    """Sweep points, the same for the three mappers: every sample distance at
    full resolution, and each image sample distance at `coarse_distances`
    (default: COARSE's for it); the tolerances at `tolerance_distances`.
    Every point has vtk-gpu (the timing baseline)."""
    out = []
    for sd in sample_distances:
        extra = list(tolerances) if sd in tolerance_distances else []
        out.append({"sweep": "sample distance", "sample_distance": sd, "image_sample_distance": 1.0,
                    "jitter": False, "methods": FRONT_METHODS + extra})
    for isd in image_sample_distances:
        for sd in (coarse_distances if coarse_distances is not None else COARSE.get(isd, (0.5, 1.0, 2.0))):
            out.append({"sweep": "image sample distance", "sample_distance": sd,
                        "image_sample_distance": isd, "jitter": False, "methods": FRONT_METHODS})
    return out


def full_plan():
    return [Item("front", s, points=points(), reference_sd=0.125) for s in front_scenes()]


def quick_plan():
    """One small scene, two sample distances: proves the mode works."""
    s = [x for x in front_scenes() if x.name == "engine-tail"][0].copy(window=(160, 160), views=2)
    return [Item("front", s, points=points(sample_distances=(0.5, 1.0), image_sample_distances=(),
                                           tolerance_distances=(0.5,),
                                           tolerances=["bv-tol-2", "bv-tol-8"]),
                 reference_sd=0.125)]


# -- report -------------------------------------------------------------------
def _label(row):
    isd = row["image_sample_distance"]
    return "%s sd %g%s" % (row["method"], row["sample_distance_voxels"], "" if isd == 1.0 else " isd %g" % isd)


def _ours(row):
    return row["family"] == "brickvertex"


def pareto(rows):
    """Rows not beaten: no other row is at most as slow with at least the
    PSNR and SSIM (strictly better in one)."""
    front = []
    for r in rows:
        beaten = any(o is not r and o["median_ms"] <= r["median_ms"] and
                     o["psnr_vs_reference"] >= r["psnr_vs_reference"] and
                     o["ssim_vs_reference"] >= r["ssim_vs_reference"] and
                     (o["median_ms"] < r["median_ms"] or o["psnr_vs_reference"] > r["psnr_vs_reference"]
                      or o["ssim_vs_reference"] > r["ssim_vs_reference"]) for o in rows)
        if not beaten:
            front.append(r)
    return sorted(front, key=lambda r: r["median_ms"])


def best_at(rows, psnr, ssim):
    """This mapper's fastest row with PSNR >= psnr and SSIM >= ssim."""
    ok = [r for r in rows if _ours(r) and r["psnr_vs_reference"] >= psnr and r["ssim_vs_reference"] >= ssim]
    return min(ok, key=lambda r: r["median_ms"]) if ok else None


def dominance(rows):
    """For each VTK point (CPU and GPU mapper) of one scene: this mapper's
    fastest row at least as accurate, and the speed-up (> 1: this mapper
    strictly faster at equal or better PSNR and SSIM). Returns
    {family: [(vtk row, best row or None, speed-up or None)]}."""
    out = {}
    for r in sorted((r for r in rows if not _ours(r)), key=lambda r: r["median_ms"]):
        best = best_at(rows, r["psnr_vs_reference"], r["ssim_vs_reference"])
        out.setdefault(r["family"], []).append(
            (r, best, r["median_ms"] / best["median_ms"] if best else None))
    return out


def summary(results):
    """The issue's goal per scene: at every error level a VTK mapper reaches,
    is this mapper strictly faster (markdown table, or None)."""
    from .report import f, table
    rows = [r for r in results["rows"] if r.get("kind") == "front"]
    body = []
    for scene in [s for s in results["scenes"] if s.get("group") == "front"]:
        d = dominance([r for r in rows if r["scene"] == scene["name"]])
        cells = [scene["name"]]
        for family in ("cpu", "baseline"):
            pts = d.get(family, [])
            won = [x for x in pts if x[2] is not None and x[2] > 1.0]
            lost = [x for x in pts if x[2] is None or x[2] <= 1.0]
            worst = min((x for x in pts), key=lambda x: x[2] or 0.0) if pts else None
            cells.append("%d of %d" % (len(won), len(pts)))
            cells.append("%s (%s)" % (f(worst[2]) if worst and worst[2] else "none as accurate",
                                      _label(worst[0])) if lost else "–")
        body.append(cells)
    if not body:
        return None
    return table(["scene", "CPU mapper points beaten", "worst CPU point (this mapper's speed-up there)",
                  "GPU mapper points beaten", "worst GPU point"], body)


def _plot(rows, scene, folder):
    from .plots import _plt, _save, _finite
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.6))
    families = [("vtk-gpu", "VTK GPU", "tab:blue", "o"), ("vtk-fixedpoint", "VTK CPU (fixed point)",
                                                          "tab:red", "s"),
                ("bv-auto", "BrickVertex exact", "tab:green", "^"),
                ("bv-tol", "BrickVertex, tolerance", "tab:olive", "v")]
    for ax, key, label in ((axes[0], "psnr_vs_reference", "PSNR vs reference (dB)"),
                           (axes[1], "ssim_vs_reference", "SSIM vs reference")):
        for prefix, name, colour, marker in families:
            pts = [r for r in rows if r["method"].startswith(prefix)]
            if not pts:
                continue
            ax.plot([r["median_ms"] for r in pts], [_finite(r[key], 80.0) for r in pts], marker,
                    color=colour, label=name, linestyle="none")
            for r in pts:
                ax.annotate(_label(r).split(" ", 1)[1] + ("" if prefix != "bv-tol" else " " + r["method"][3:]),
                            (r["median_ms"], _finite(r[key], 80.0)), fontsize=5, xytext=(2, 2),
                            textcoords="offset points")
        for group, colour in (([r for r in rows if _ours(r)], "tab:green"),
                              ([r for r in rows if r["family"] == "cpu"], "tab:red"),
                              ([r for r in rows if r["family"] == "baseline"], "tab:blue")):
            front = pareto(group)
            ax.step([r["median_ms"] for r in front], [_finite(r[key], 80.0) for r in front], where="post",
                    color=colour, alpha=0.5)
        ax.set_xscale("log")
        ax.set_xlabel("median frame time (ms, log)")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle("Speed-accuracy front on %s (reference: VTK GPU at 1/8 voxel; lines: each mapper's "
                 "Pareto front; identical images plot at 80 dB)" % scene, fontsize=9)
    fig.tight_layout()
    return _save(fig, folder, "front-%s.png" % scene)


def tolerance_tables(folder):
    """The tolerance by brick size (Benchmarks/tolerance.py --json
    tolerance-sizes.json) and its ceiling (Benchmarks/tolerance_ceiling.py
    --json tolerance-ceiling.json), where `folder` holds them (markdown or
    None)."""
    import json
    from .report import f, table
    sizes_path = os.path.join(folder or "", "tolerance-sizes.json")
    ceiling_path = os.path.join(folder or "", "tolerance-ceiling.json")
    if not folder or not (os.path.exists(sizes_path) or os.path.exists(ceiling_path)):
        return None
    sizes = json.load(open(sizes_path)) if os.path.exists(sizes_path) else []
    ceiling = {c["scene"]: c for c in json.load(open(ceiling_path))} if os.path.exists(ceiling_path) else {}
    out = ["### The tolerance by brick size, and its ceiling\n",
           "`./run python Benchmarks/tolerance.py --json tolerance-sizes.json`: each faint-tail scene at "
           "384², 3 orbit positions, half-voxel steps, shading on; every fixed brick size and the "
           "automatic one at tolerances 0, 2/255 and 8/255; samples from counting frames (no timing "
           "noise), frame times the median of 2 interleaved rounds per orbit position; every frame with "
           "a tolerance within it of the exact frame of its size, every exact frame equal to VTK's. "
           "*Best size*: the fewest samples and the fastest median over the sizes (the automatic one "
           "included), against the same over the exact frames. `./run python Benchmarks/tolerance_ceiling.py --json "
           "tolerance-ceiling.json`: an oracle that sees every sample of 96 × 96 rays per orbit position "
           "drops the faintest non-transparent samples (transmittance times opacity) while their sum stays "
           "within e; its ceiling is the non-transparent samples over those left. A rule with a per-pixel "
           "guarantee cannot drop more of the samples that carry opacity; the brick rule also drops the "
           "transparent samples of the faint bricks it leaps, which is how it can pass the ceiling against "
           "an exact size whose visible bricks hold transparent samples. *Auto vs auto exact* mixes the "
           "tolerance with the automatic choice, which may pick another configuration at each tolerance "
           "(and a slower one at the exact frame).\n"]
    body = []
    for r in sizes:
        name = r["scene"]
        summ = r["summary"]
        for level in ("2", "8"):
            if level not in summ:
                continue
            lv = summ[level]
            c = ceiling.get(name, {}).get("ceiling", {}).get(level)
            body.append([name, "%s/255" % level, f(lv["fewest_samples_gain"]), f(lv["fastest_gain"]),
                         f(lv.get("auto_vs_auto_exact_samples")), f(lv.get("auto_vs_auto_exact_ms")),
                         f(c) if c else "–", str(len(r["violations"]))])
    if body:
        out.append(table(["scene", "tolerance", "best size: fewer samples", "best size: faster",
                          "auto vs auto exact: fewer samples", "auto: faster", "ceiling (samples)",
                          "frames over the tolerance"], body) + "\n")
    elif ceiling:
        out.append(table(["scene", "ceiling 2/255", "ceiling 8/255"],
                         [[n, f(c["ceiling"].get("2")), f(c["ceiling"].get("8"))] for n, c in ceiling.items()])
                   + "\n")
    return "\n".join(out)


def section(results, plots_folder, rel, folder=None):
    """BENCHMARKS.md's front section (markdown) and its plots; with the
    tolerance tables where `folder` (the results' folder) holds them."""
    from .report import f, ms, table
    rows = [r for r in results["rows"] if r.get("kind") == "front"]
    if not rows:
        return None
    out = ["Generated by `./run bench --front` (`Benchmarks/bvbench/front.py`; the full run: "
           "`./run bench --front`, its time estimated by `--front --list`; `--front --quick` proves the mode on "
           "one small scene). Mode of these results: `%s`; machine load at the start: %s.\n" % (
               results.get("mode"), results.get("machine", {}).get("load_average_start", "?")),
           __doc__.split("\n\n")[2].replace("\n", " ") + "\n"]
    if "subset" in results.get("mode", "") or "quick" in results.get("mode", ""):
        out.append("**A subset, on a loaded machine**: %s, windows of %s pixels; timings taken while "
                   "other users loaded the two cores (load average %s at the end), so ratios between "
                   "rows carry noise of tens of per cent (bv-tol-1 renders with bv-auto's shader "
                   "wherever 1/255 is within VTK's ray termination, so its difference from bv-auto is "
                   "that noise). The full front: `./run bench --front` on an idle machine, then "
                   "`./run bench --front --report`.\n" % (
                       ", ".join(s["name"] for s in results["scenes"] if s.get("group") == "front"),
                       ", ".join(sorted(set("×".join(map(str, s.get("window", []))) for s in results["scenes"]))),
                       ", ".join("%.1f" % x for x in results.get("machine", {}).get("load_average_end", []))))
    goal = summary(results)
    if goal:
        out.append("**The goal, per scene** (issue 14: at every error level a VTK mapper reaches, this "
                   "mapper, exact or with a tolerance, strictly faster at equal or better PSNR and SSIM). "
                   "A VTK point is beaten where this mapper's fastest row at least as accurate is faster; "
                   "the worst point not beaten is named with this mapper's speed-up there (below 1: "
                   "slower).\n")
        out.append(goal + "\n")
    for scene in [s for s in results["scenes"] if s.get("group") == "front"]:
        name = scene["name"]
        srows = [r for r in rows if r["scene"] == name]
        made = _plot(srows, name, plots_folder) if plots_folder else None
        out.append("### %s\n" % name)
        reference_ms = scene.get("reference", {}).get("frames_ms") or [0.0]
        out.append("%s, window %s, %d orbit positions; the reference takes %s ms per frame.\n" % (
            scene.get("source", ""), "×".join(map(str, scene.get("window", []))), scene.get("views", 0),
            ms(statistics.median(reference_ms))))
        if made:
            out.append("![front %s](%s/%s)\n" % (name, rel, os.path.basename(made)))
        body = []
        for r in sorted(srows, key=lambda r: r["median_ms"]):
            err = r.get("error") or {}
            body.append(["`%s`" % r["method"], f(r["sample_distance_voxels"], 3),
                         f(r["image_sample_distance"], 1), ms(r["median_ms"]), f(r["ratio"]),
                         f(r["psnr_vs_reference"], 1), f(r["ssim_vs_reference"], 4),
                         err.get("max_difference", "–") if err else "–",
                         "yes" if r in pareto(srows) else ""])
        out.append(table(["method", "sample dist.", "image sample dist.", "ms", "vs VTK GPU", "PSNR dB",
                          "SSIM", "max diff vs VTK (same settings)", "on the front"], body) + "\n")
        cpu = [r for r in srows if r["family"] == "cpu"]
        at = []
        for c in sorted(cpu, key=lambda r: r["median_ms"]):
            best = best_at(srows, c["psnr_vs_reference"], c["ssim_vs_reference"])
            at.append([_label(c), ms(c["median_ms"]), f(c["psnr_vs_reference"], 1),
                       f(c["ssim_vs_reference"], 4),
                       _label(best) if best else "none as accurate",
                       ms(best["median_ms"]) if best else "–",
                       f(c["median_ms"] / best["median_ms"]) if best else "–"])
        if at:
            out.append("At the CPU mapper's error, this mapper's best time (PSNR and SSIM both at "
                       "least the CPU mapper's):\n")
            out.append(table(["CPU mapper point", "ms", "PSNR dB", "SSIM", "this mapper's fastest as "
                              "accurate", "ms", "speed-up"], at) + "\n")
    extra = tolerance_tables(folder)
    if extra:
        out.append(extra)
    return "\n".join(out)


def tolerance_violations(results):
    """bv-tol-N rows whose image differs from VTK's at the same settings by
    more than N/255, or exact rows that differ at all."""
    bad = []
    for r in results["rows"]:
        if r.get("kind") != "front" or r.get("family") != "brickvertex":
            continue
        allowed = int(r["method"][len("bv-tol-"):]) if r["method"].startswith("bv-tol-") else 0
        err = r.get("error") or {}
        if not err or err.get("max_difference", 999) > allowed:
            bad.append("%s/%s sd %g isd %g: max %s/255, allowed %d/255" % (
                r["scene"], r["method"], r["sample_distance_voxels"], r["image_sample_distance"],
                err.get("max_difference"), allowed))
    return bad


BEGIN = "<!-- front: ./run bench --front --report writes from here -->"
END = "<!-- front: end -->"


def block(md_path):
    """The front block of an existing BENCHMARKS.md ("" if none)."""
    if not os.path.exists(md_path):
        return ""
    text = open(md_path).read()
    if BEGIN not in text or END not in text:
        return ""
    return text[text.index(BEGIN):text.index(END) + len(END)] + "\n"


def splice(md_path, markdown):
    """Put `markdown` as the front block of BENCHMARKS.md (replacing the old
    block, or appended); the main report keeps the block (report.write)."""
    new = "%s\n## Speed–accuracy front: every mapper, and the skipping tolerance (issue 14)\n\n%s\n%s\n" % (
        BEGIN, markdown.rstrip(), END)
    text = open(md_path).read() if os.path.exists(md_path) else ""
    old = block(md_path)
    text = text.replace(old, new) if old else text.rstrip() + "\n\n" + new
    with open(md_path, "w") as out:
        out.write(text)
    return md_path

"""The report's plots (matplotlib, PNG). Each function draws one figure from
a results dict, writes it into `folder` and returns its file name, or None
when the results hold nothing to draw."""
import math
import os

import numpy as np

from . import paper

COLOURS = {"vtk-gpu": "#444444", "bv-auto": "#d62728", "bv-noskip": "#8c564b",
           "bv-auto-entryexit": "#ff7f0e", "bv-auto-leap": "#9467bd", "vtk-fixedpoint": "#1f77b4",
           "vtk-smart": "#17becf", "bv-2": "#fdd0a2", "bv-4": "#fdae6b", "bv-8": "#fd8d3c",
           "bv-16": "#e6550d", "bv-32": "#a63603"}


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _save(fig, folder, name):
    os.makedirs(folder, exist_ok=True)
    fig.savefig(os.path.join(folder, name), dpi=96)
    _plt().close(fig)
    return name


def speed_rows(results, scene=None):
    return [r for r in results["rows"] if r["kind"] == "speed" and (scene is None or r["scene"] == scene)]


def scenes_of(results, groups):
    return [s for s in results["scenes"] if s["group"] in groups]


def brick_series(rows):
    """[(brick size, ratio, row)] of the fixed-size rows, sorted."""
    out = []
    for r in rows:
        if r["family"] == "brickvertex" and r["skipping"] and r.get("brick_size_requested"):
            if r["method"].startswith("bv-") and r["method"][3:].isdigit():
                out.append((r["brick_size_requested"], r["ratio"], r))
    return sorted(out, key=lambda x: x[0])


def speed_vs_brick_size(results, folder):
    """Ratio to the baseline against brick size, one panel per scene."""
    scenes = [s for s in scenes_of(results, ("real", "real-like", "blobs", "volume-size"))
              if brick_series(speed_rows(results, s["name"]))]
    if not scenes:
        return None
    plt = _plt()
    cols = min(4, len(scenes))
    rows_n = int(math.ceil(len(scenes) / float(cols)))
    fig, axes = plt.subplots(rows_n, cols, figsize=(3.3 * cols, 2.7 * rows_n), squeeze=False)
    for ax in axes.ravel()[len(scenes):]:
        ax.axis("off")
    for ax, scene in zip(axes.ravel(), scenes):
        rows = speed_rows(results, scene["name"])
        series = brick_series(rows)
        ax.plot([s for s, _, _ in series], [r for _, r, _ in series], "o-", color=COLOURS["bv-auto"],
                label="BrickVertex")
        auto = next((r for r in rows if r["method"] == "bv-auto"), None)
        if auto:
            ax.plot([auto["brick_size"]], [auto["ratio"]], "*", ms=13, color="black",
                    label="auto (%d)" % auto["brick_size"])
        if scene.get("paper") in paper.TABLE1:
            sizes = sorted(paper.TABLE1[scene["paper"]][2])
            ax.plot(sizes, [paper.ratio(scene["paper"], s) for s in sizes], "s--", color="#999999",
                    ms=4, label="paper (GPU)")
        ax.axhline(1.0, color="#444444", lw=0.8)
        ax.set_xscale("log", base=2)
        ax.set_xticks([2, 4, 8, 16, 32])
        ax.set_xticklabels(["2", "4", "8", "16", "32"])
        ax.set_title(scene["name"] + (" (lossy)" if scene.get("lossy") else ""), fontsize=9)
        ax.set_xlabel("brick size", fontsize=8)
        ax.set_ylabel("speed-up vs VTK", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.set_ylim(bottom=0)
        ax.legend(fontsize=6, loc="best")
    fig.suptitle("Speed-up over vtkOpenGLGPUVolumeRayCastMapper against brick size "
                 "(median of pairwise ratios; paper: its Table 1)", fontsize=10)
    fig.tight_layout()
    return _save(fig, folder, "speed-vs-brick-size.png")


def speed_accuracy(results, folder):
    rows = [r for r in results["rows"] if r["kind"] == "accuracy"]
    if not rows:
        return None
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    styles = {"sample distance": "o-", "image sample distance": "s--", "jitter": "^:"}
    for ax, key, label in ((axes[0], "psnr_vs_reference", "PSNR vs reference (dB)"),
                           (axes[1], "ssim_vs_reference", "SSIM vs reference")):
        for method in ("vtk-gpu", "bv-auto"):
            for sweep, style in styles.items():
                pts = sorted([r for r in rows if r["method"] == method and r["sweep"] == sweep],
                             key=lambda r: (r["sample_distance_voxels"], r["image_sample_distance"]))
                if not pts:
                    continue
                values = [_finite(r[key], 80.0) for r in pts]
                ax.plot([r["median_ms"] for r in pts], values, style, color=COLOURS[method],
                        label="%s, %s" % ("VTK" if method == "vtk-gpu" else "BrickVertex auto", sweep))
                if sweep == "sample distance" and method == "vtk-gpu":
                    for r, v in zip(pts, values):
                        ax.annotate("%g" % r["sample_distance_voxels"], (r["median_ms"], v), fontsize=7,
                                    xytext=(3, 3), textcoords="offset points")
                if sweep == "image sample distance" and method == "vtk-gpu":
                    for r, v in zip(pts, values):
                        ax.annotate("isd %g" % r["image_sample_distance"], (r["median_ms"], v),
                                    fontsize=6, xytext=(3, -9), textcoords="offset points")
        bricks = [r for r in rows if r["family"] == "brickvertex" and r["method"] != "bv-auto"]
        for r in bricks:
            ax.plot([r["median_ms"]], [_finite(r[key], 80.0)], "x", color=COLOURS.get(r["method"], "k"))
            ax.annotate(r["method"][3:], (r["median_ms"], _finite(r[key], 80.0)), fontsize=6,
                        xytext=(2, -8), textcoords="offset points")
        ax.set_xscale("log")
        ax.set_xlabel("median frame time (ms, log)")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    ref = next((s for s in results["scenes"] if s["group"] == "accuracy"), {})
    fig.suptitle("Speed-accuracy trade on %s (reference: VTK at %s voxel; numbers: sample distance "
                 "in voxels; x: BrickVertex at fixed brick sizes; identical images plot at 80 dB)" % (
                     ref.get("name", "?"), ref.get("reference", {}).get("sample_distance_voxels", "?")),
                 fontsize=9)
    fig.tight_layout()
    return _save(fig, folder, "speed-accuracy.png")


def _finite(value, cap):
    return cap if value is None or math.isinf(value) or value > cap else value


def samples_heatmap(heatmaps, folder):
    scenes = sorted(set(k[0] for k in heatmaps if k[1] == "baseline") &
                    set(k[0] for k in heatmaps if k[1] == "bv-auto"))
    if not scenes:
        return None
    scene = scenes[0]
    base = heatmaps[(scene, "baseline")].astype(float)
    ours = heatmaps[(scene, "bv-auto")].astype(float)
    plt = _plt()
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.4))
    top = max(base.max(), ours.max(), 1)
    for ax, data, title in ((axes[0], base, "VTK's ray caster: %.3g samples" % base.sum()),
                            (axes[1], ours, "BrickVertex (auto): %.3g samples" % ours.sum())):
        im = ax.imshow(data, cmap="inferno", vmin=0, vmax=top)
        ax.set_title(title, fontsize=9)
        ax.axis("off")
    fig.colorbar(im, ax=axes[:2].tolist(), shrink=0.8, label="samples taken per pixel")
    saved = base - ours
    im = axes[2].imshow(saved, cmap="viridis", vmin=0, vmax=max(saved.max(), 1))
    axes[2].set_title("samples saved per pixel (%.1f%% of all)" % (
        100.0 * saved.sum() / max(base.sum(), 1)), fontsize=9)
    axes[2].axis("off")
    fig.colorbar(im, ax=axes[2], shrink=0.8)
    fig.suptitle("Samples taken per pixel, %s, first orbit position (counting frames)" % scene, fontsize=10)
    return _save(fig, folder, "samples-heatmap.png")


def scaling(results, folder, group, xkey, xlabel, name, title, split=False):
    scenes = scenes_of(results, (group,))
    if len(scenes) < 2:
        return None
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    methods = []
    for s in scenes:
        for r in speed_rows(results, s["name"]):
            if r["method"] not in methods:
                methods.append(r["method"])
    # One line per kind of scene (source, window, type): frame times of a
    # different phantom or window are not points of the same curve.
    def series_of(s):
        if not split:
            return ("", (), None)
        words = (s.get("source") or s["name"]).split()
        return (" ".join(words[:2]), tuple(s.get("window") or ()), (s.get("volume") or {}).get("dtype"))

    series = []
    for s in scenes:
        if series_of(s) not in series:
            series.append(series_of(s))
    markers = ["o-", "s--", "^:", "d-."]
    for k, key in enumerate(series):
        members = [s for s in scenes if series_of(s) == key]
        suffix = "" if k == 0 else " (%s, %s, %s)" % (
            key[0].replace("generated ", ""), "x".join(str(v) for v in key[1]), key[2])
        for method in methods:
            pts = []
            for s in members:
                r = next((r for r in speed_rows(results, s["name"]) if r["method"] == method), None)
                if r:
                    pts.append((xkey(s), r["median_ms"], r["ratio"]))
            pts.sort()
            if not pts:
                continue
            colour = COLOURS.get(method, None)
            style = markers[k % len(markers)]
            axes[0].plot([p[0] for p in pts], [p[1] for p in pts], style, label=method + suffix, color=colour)
            if method != "vtk-gpu":
                axes[1].plot([p[0] for p in pts], [p[2] for p in pts], style, label=method + suffix,
                             color=colour)
    for ax in axes:
        ax.set_xscale("log")
        ax.set_xlabel(xlabel)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[0].set_yscale("log")
    axes[0].set_ylabel("median frame time (ms, log)")
    axes[1].axhline(1.0, color="#444444", lw=0.8)
    axes[1].set_ylabel("speed-up vs VTK")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return _save(fig, folder, name)


def efficiency(results, folder):
    scenes = [s for s in scenes_of(results, ("real", "real-like", "blobs"))]
    data = []
    for s in scenes:
        rows = {r["method"]: r for r in speed_rows(results, s["name"])}
        base, auto = rows.get("vtk-gpu"), rows.get("bv-auto")
        if base and auto and auto.get("E") is not None and base.get("E") is not None:
            leap = rows.get("bv-auto-leap") or (auto if auto.get("interior_leaping") else None)
            entry = rows.get("bv-auto-entryexit")
            data.append((s["name"], base["E"], auto["E"], auto["B"], base["B"],
                         entry["B"] if entry else None, leap["B"] if leap else None))
    if not data:
        return None
    plt = _plt()
    fig, ax = plt.subplots(figsize=(max(6, 0.9 * len(data) + 2), 4.2))
    x = np.arange(len(data))
    width = 0.2
    ax.bar(x - 1.5 * width, [d[1] for d in data], width, label="E, VTK (all samples in the box)",
           color=COLOURS["vtk-gpu"])
    ax.bar(x - 0.5 * width, [d[2] for d in data], width, label="E, BrickVertex auto", color=COLOURS["bv-auto"])
    ax.bar(x + 0.5 * width, [d[4] for d in data], width, label="B, VTK", color="#bbbbbb")
    ax.bar(x + 1.5 * width, [d[3] for d in data], width, label="B, BrickVertex auto", color="#f7b6b6")
    ax.set_xticks(x)
    ax.set_xticklabels([d[0] for d in data], rotation=30, ha="right", fontsize=8)
    ax.set_ylim(0, 1)
    ax.set_ylabel("fraction of samples taken")
    ax.legend(fontsize=7, ncol=2)
    ax.set_title("E = non-empty / taken, B = inside a visible brick / taken (counting frames)", fontsize=9)
    fig.tight_layout()
    return _save(fig, folder, "efficiency.png")


def all_plots(results, heatmaps, folder):
    """Draw every plot there is data for; returns {key: file name}."""
    made = {
        "brick": speed_vs_brick_size(results, folder),
        "accuracy": speed_accuracy(results, folder),
        "heatmap": samples_heatmap(heatmaps, folder),
        "volume": scaling(results, folder, "volume-size", lambda s: s["volume"]["voxels"], "voxels (log)",
                          "scaling-volume-size.png", "Cost against volume size (generated engine, one "
                          "window; issue 13's large blobs at 512^2 as their own lines)", split=True),
        "window": scaling(results, folder, "window-size", lambda s: s["window"][0] * s["window"][1],
                          "window pixels (log)", "scaling-window-size.png",
                          "Cost against window size (generated engine 192^3)"),
        "efficiency": efficiency(results, folder),
    }
    return {k: v for k, v in made.items() if v}

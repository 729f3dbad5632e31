"""The results of a run: OUT/results.json (everything), OUT/rows.csv (one line
per speed, accuracy or re-cull row, for spreadsheets), OUT/heatmaps.npz
(per-pixel sample counts), and the schema check used by the quick test and by
--report.

results.json: {"schema": SCHEMA_VERSION, "mode": "full"|"quick"|"subset",
"machine": {...}, "config": {...}, "scenes": [scene records],
"rows": [rows], "left_out": [{"scene", "reason"}], "failures": [...],
"finished": bool, "seconds": float}. Infinite PSNR (identical images) is
written as JSON's non-standard Infinity, which Python reads back.
"""
import csv
import json
import math
import os

import numpy as np

SCHEMA_VERSION = 1

# field: (types, required for which rows) -- the schema of a row.
NUMBER = (int, float)
SPEED_FIELDS = {
    "kind": (str,), "scene": (str,), "group": (str,), "method": (str,), "label": (str,),
    "family": (str,), "window": (list,), "sample_distance": NUMBER, "views": (list,),
    "frames_ms": (list,), "median_ms": NUMBER, "fps": NUMBER, "ratio": NUMBER,
    "first_frame_ms": NUMBER, "error": (dict,), "expect_equal": (bool,),
    "cull_ms": (list,),
}
BV_FIELDS = {"brick_size": (int,), "bricks": (int,), "skipping_active": (bool,),
             "build_count": (int,)}
COUNT_FIELDS = {"counts": (dict,), "E": NUMBER, "B": NUMBER}
ACCURACY_FIELDS = {
    "kind": (str,), "scene": (str,), "method": (str,), "family": (str,),
    "sample_distance_voxels": NUMBER, "image_sample_distance": NUMBER, "jitter": (bool,),
    "sweep": (str,), "median_ms": NUMBER, "fps": NUMBER, "ratio": NUMBER,
    "psnr_vs_reference": NUMBER, "ssim_vs_reference": NUMBER, "frames_ms": (list,),
}
CULL_FIELDS = {"kind": (str,), "scene": (str,), "method": (str,), "brick_size": (int,),
               "bricks": (int,), "cull_ms": (list,), "first_frame_ms": NUMBER}
ERROR_FIELDS = {"covered": (int,), "identical_fraction": NUMBER, "major_fraction": NUMBER,
                "max_difference": (int,), "psnr": NUMBER, "passed": (bool,)}
SCENE_FIELDS = {"name": (str,), "title": (str,), "group": (str,), "source": (str,),
                "opacity": (list,), "why": (str,), "window": (list,), "volume": (dict,),
                "seconds": NUMBER, "vtk_errors": (list,)}


def save(out, results, heatmaps=None):
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, "results.json")
    with open(path + ".tmp", "w") as f:
        json.dump(results, f, indent=1, sort_keys=True)
    os.replace(path + ".tmp", path)
    write_csv(os.path.join(out, "rows.csv"), results["rows"])
    if heatmaps:
        np.savez_compressed(os.path.join(out, "heatmaps.npz"),
                            **{"%s|%s" % key: value for key, value in heatmaps.items()})
    return path


def load(out):
    with open(os.path.join(out, "results.json")) as f:
        return json.load(f)


def load_heatmaps(out):
    path = os.path.join(out, "heatmaps.npz")
    if not os.path.exists(path):
        return {}
    with np.load(path) as data:
        return {tuple(k.split("|", 1)): data[k] for k in data.files}


CSV_COLUMNS = ["kind", "scene", "group", "method", "family", "brick_size_requested", "brick_size",
               "skipping", "interior_leaping", "window", "sample_distance_voxels",
               "image_sample_distance", "jitter", "median_ms", "fps", "ratio", "ratio_min", "ratio_max",
               "first_frame_ms", "E", "B", "bricks", "visible_bricks", "skipping_active",
               "fallback_reason", "build_ms", "cull_ms_median", "cpu_bytes", "gpu_bytes",
               "gpu_fraction", "brick_gpu_bytes", "brick_gpu_fraction", "error_max", "error_identical_fraction", "error_major_fraction",
               "error_psnr", "error_passed", "psnr_vs_reference", "ssim_vs_reference"]


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, CSV_COLUMNS, extrasaction="ignore")
        writer.writeheader()
        for row in rows:
            flat = dict(row)
            if isinstance(row.get("window"), list):
                flat["window"] = "x".join(str(v) for v in row["window"])
            mem = row.get("memory") or {}
            flat["cpu_bytes"] = mem.get("cpu_bytes")
            flat["gpu_bytes"] = mem.get("gpu_bytes")
            flat["gpu_fraction"] = mem.get("gpu_fraction")
            flat["brick_gpu_bytes"] = mem.get("brick_gpu_bytes")
            flat["brick_gpu_fraction"] = mem.get("brick_gpu_fraction")
            err = row.get("error") or {}
            flat["error_max"] = err.get("max_difference")
            flat["error_identical_fraction"] = err.get("identical_fraction")
            flat["error_major_fraction"] = err.get("major_fraction")
            flat["error_psnr"] = err.get("psnr")
            flat["error_passed"] = err.get("passed")
            writer.writerow(flat)


def _check_fields(obj, fields, where, problems, nullable=()):
    for name, types in fields.items():
        if name not in obj:
            problems.append("%s: no field %r" % (where, name))
        elif obj[name] is None:
            if name not in nullable:
                problems.append("%s: %r is null" % (where, name))
        elif not isinstance(obj[name], types) or (isinstance(obj[name], bool) and bool not in types):
            problems.append("%s: %r is %s, expected %s" % (
                where, name, type(obj[name]).__name__, "/".join(t.__name__ for t in types)))


def validate(results):
    """Schema problems of a results dict (an empty list when it is sound)."""
    problems = []
    for key in ("schema", "mode", "machine", "config", "scenes", "rows", "left_out", "finished"):
        if key not in results:
            problems.append("results: no %r" % key)
    if problems:
        return problems
    if results["schema"] != SCHEMA_VERSION:
        problems.append("results: schema %r, expected %d" % (results["schema"], SCHEMA_VERSION))
    scene_names = set()
    for scene in results["scenes"]:
        where = "scene %s" % scene.get("name")
        _check_fields(scene, SCENE_FIELDS, where, problems)
        scene_names.add(scene.get("name"))
    for i, row in enumerate(results["rows"]):
        where = "row %d (%s/%s)" % (i, row.get("scene"), row.get("method"))
        if row.get("scene") not in scene_names:
            problems.append("%s: no scene record" % where)
        kind = row.get("kind")
        if kind == "speed":
            _check_fields(row, SPEED_FIELDS, where, problems)
            if row.get("family") == "brickvertex":
                _check_fields(row, BV_FIELDS, where, problems)
                _check_fields(row, COUNT_FIELDS, where, problems)
            if row.get("family") == "baseline":
                _check_fields(row, COUNT_FIELDS, where, problems, nullable=("counts", "E", "B"))
            if isinstance(row.get("error"), dict):
                _check_fields(row["error"], ERROR_FIELDS, where + " error", problems)
            if isinstance(row.get("frames_ms"), list) and len(row["frames_ms"]) != len(row.get("views", [])):
                problems.append("%s: %d frames for %d views" % (where, len(row["frames_ms"]),
                                                                len(row.get("views", []))))
            if row.get("frames_ms") == []:
                problems.append("%s: no timed frames" % where)
            for value in (row.get("E"), row.get("B")):
                if isinstance(value, NUMBER) and not 0.0 <= value <= 1.0:
                    problems.append("%s: E or B %r outside [0, 1]" % (where, value))
        elif kind in ("accuracy", "front"):
            _check_fields(row, ACCURACY_FIELDS, where, problems)
            if row.get("family") == "brickvertex":
                if not isinstance(row.get("error"), dict):
                    problems.append("%s: no error against the baseline" % where)
                else:
                    _check_fields(row["error"], ERROR_FIELDS, where + " error", problems)
            ssim = row.get("ssim_vs_reference")
            if isinstance(ssim, NUMBER) and not -1.0 <= ssim <= 1.0:
                problems.append("%s: SSIM %r outside [-1, 1]" % (where, ssim))
        elif kind == "cull":
            _check_fields(row, CULL_FIELDS, where, problems)
        else:
            problems.append("%s: unknown kind %r" % (where, kind))
        for name in ("median_ms", "fps", "ratio"):
            value = row.get(name)
            if isinstance(value, NUMBER) and not (value > 0 and math.isfinite(value)):
                problems.append("%s: %s = %r" % (where, name, value))
    return problems


def equality_failures(results):
    """Rows of this mapper whose image error against the baseline is outside
    the project's limits (figures re-checked here, not taken from 'passed'),
    or that carry no error figure."""
    from .metrics import LIMITS, within_limits
    bad = []
    for row in results["rows"]:
        if row.get("kind") not in ("speed", "accuracy") or row.get("family") not in ("brickvertex",):
            continue
        err = row.get("error")
        where = "%s/%s%s" % (row["scene"], row["method"], (
            " sd %g isd %g%s" % (row["sample_distance_voxels"], row["image_sample_distance"],
                                 " jitter" if row["jitter"] else "")) if row["kind"] == "accuracy" else "")
        if not isinstance(err, dict):
            bad.append("%s: no image-error figure" % where)
        elif not within_limits(err, LIMITS) or not err.get("passed"):
            bad.append("%s: identical %.3f%%, >2/255 %.4f%%, max %d/255" % (
                where, 100 * err["identical_fraction"], 100 * err["major_fraction"],
                err["max_difference"]))
    return bad

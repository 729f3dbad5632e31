"""The benchmark tool's quick run (Benchmarks/bench.py --quick), checked for
its content, never its timings:

- it exits 0 and writes results.json, rows.csv, heatmaps.npz, the saved
  frames and a preview report whose plots exist;
- results.json passes the schema check; every planned scene and method has
  its record and row, with the planned number of timed frames;
- every speed row carries its image-error figure, and every row of this
  mapper (speed and speed-accuracy) is within the project's equality limits
  (>= 99.5 % identical covered pixels, <= 0.05 % above 2/255, none above
  8/255), the figures re-checked here; the baseline repeats itself exactly;
- the bench's numpy comparison agrees with bv-image-compare on saved frames
  (an equal pair and a different pair);
- the sample counts are consistent: the non-empty count is the same for
  every method of a scene (skipping on and off), the in-visible-brick count
  the same with skipping on and off at one brick size, skipping takes no
  more samples, E <= B <= 1; the per-pixel heat map sums to the count;
- every opacity edit re-culled; memory figures are present;
- --report regenerates the report from the results alone.

Usage: TestBenchQuick.py generated|real -T TEMPDIR. "real" runs only the
scenes that need ../shared/data and skips (exit 125) when it is absent
(fails under BRICKVERTEX_REQUIRE_DATA=1)."""
import math
import os
import re
import shutil
import subprocess
import sys

import bvtest

SOURCE = os.environ.get("BRICKVERTEX_SOURCE_DIR") or os.path.abspath(
    os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(SOURCE, "Benchmarks"))

from bvbench import methods as methods_, metrics, plan, results  # noqa: E402

part = sys.argv[1] if len(sys.argv) > 1 and sys.argv[1] in ("generated", "real") else "generated"
_, temp = bvtest.arguments()
out = os.path.join(temp, "bench-quick-" + part)
shutil.rmtree(out, ignore_errors=True)

if part == "real":
    for item in plan.quick_plan():
        if item.needs_data:
            bvtest.shared_data(item.scene.file)  # skips (125) or fails when absent

command = [sys.executable, os.path.join(SOURCE, "Benchmarks", "bench.py"), "--quick", "--out", out,
           "--no-progress", "--generated-only" if part == "generated" else "--data-only"]
print("running: %s" % " ".join(command))
sys.stdout.flush()
run = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
print(run.stdout)
bvtest.check(run.returncode == 0, "bench.py --quick exited with %d" % run.returncode)

for name in ("results.json", "rows.csv", "BENCHMARKS.md"):
    bvtest.check(os.path.exists(os.path.join(out, name)), "no %s" % name)
data = results.load(out)
problems = results.validate(data)
bvtest.check(not problems, "schema problems:\n  " + "\n  ".join(problems[:30]))
bvtest.check(data["finished"] and not data["failures"], "the run did not finish cleanly: %s" % data["failures"])
bvtest.check(data["mode"] == "quick-subset", "mode %r" % data["mode"])
for scene in data["scenes"]:
    bvtest.check(not scene["vtk_errors"], "%s: VTK errors:\n%s" % (scene["name"], "\n".join(scene["vtk_errors"])))

# Every planned scene and method is there, with its frames.
items = [i for i in plan.quick_plan() if i.needs_data == (part == "real")]
bvtest.check(items, "nothing planned")
records = {s["name"]: s for s in data["scenes"]}
rows_by_scene = {}
for row in data["rows"]:
    rows_by_scene.setdefault(row["scene"], []).append(row)
for item in items:
    name = item.scene.name
    bvtest.check(name in records, "scene %s missing" % name)
    rows = rows_by_scene.get(name, [])
    if item.kind == "speed":
        expected = methods_.resolve(item.methods)
        got = {r["method"]: r for r in rows}
        for method in expected:
            bvtest.check(method.key in got, "%s: no row for %s" % (name, method.key))
            stride = item.strides.get(method.key, 1)
            views = list(range(0, item.scene.views, stride))
            bvtest.check(got[method.key]["views"] == views, "%s/%s: views %s, planned %s" % (
                name, method.key, got[method.key]["views"], views))
            bvtest.check(isinstance(got[method.key]["error"], dict),
                         "%s/%s: no image-error figure" % (name, method.key))
    elif item.kind == "accuracy":
        planned = sum(len([k for k in p["methods"]]) for p in item.points)
        bvtest.check(len(rows) == planned, "%s: %d accuracy rows, planned %d" % (name, len(rows), planned))
    else:
        bvtest.check(len(rows) == 1 and len(rows[0]["cull_ms"]) == item.scene.cull_edits,
                     "%s: re-cull row %s" % (name, rows))
print("%d scenes, %d rows, all planned" % (len(data["scenes"]), len(data["rows"])))

# Image error: this mapper within the limits everywhere, the baseline exact.
unequal = results.equality_failures(data)
bvtest.check(not unequal, "images differ from the baseline:\n  " + "\n  ".join(unequal))
for row in data["rows"]:
    if row["kind"] == "speed" and row["family"] == "baseline":
        bvtest.check(row["error"]["max_difference"] == 0, "%s: the baseline does not repeat itself: %s" % (
            row["scene"], row["error"]))
    if row["kind"] == "speed" and row["family"] == "brickvertex" and not row["skipping"]:
        bvtest.check(row["error"]["identical_fraction"] == 1.0, "%s: skipping off is not VTK's image" % row["scene"])
n_bv = sum(1 for r in data["rows"] if r["family"] == "brickvertex" and r["kind"] != "cull")
print("%d rows of this mapper within the equality limits" % n_bv)

# The numpy comparison is the project's: against bv-image-compare.
tool = os.environ.get("BRICKVERTEX_IMAGE_COMPARE") or metrics.image_compare_tool()
bvtest.check(tool and os.path.exists(tool), "bv-image-compare not found")
images = os.path.join(out, "images")
pairs = []
for scene in data["scenes"]:
    base = os.path.join(images, "%s.vtk-gpu.png" % scene["name"])
    for other in ("bv-auto", "vtk-fixedpoint", "vtk-smart"):
        path = os.path.join(images, "%s.%s.png" % (scene["name"], other))
        if os.path.exists(base) and os.path.exists(path):
            pairs.append((path, base))
bvtest.check(pairs, "no saved frames to compare")
differing = 0
for test_png, ref_png in pairs:
    ours = metrics.compare(metrics.read_png(test_png), metrics.read_png(ref_png))
    theirs = metrics.compare_files_with_tool(test_png, ref_png, tool)
    for key in ("covered", "max_difference", "passed"):
        bvtest.check(ours[key] == theirs[key], "%s: %s %r (bench) != %r (bv-image-compare)" % (
            os.path.basename(test_png), key, ours[key], theirs[key]))
    for key in ("identical_fraction", "major_fraction", "mean_abs_difference", "psnr"):
        a, b = ours[key], theirs[key]
        bvtest.check(a == b or abs(a - b) <= 1e-6 * max(1.0, abs(b)), "%s: %s %r != %r" % (
            os.path.basename(test_png), key, a, b))
    differing += not theirs["passed"]
if part == "generated":
    bvtest.check(differing > 0, "no differing pair was compared (the CPU mapper's frame should differ)")
print("bench comparison == bv-image-compare on %d pairs (%d differing)" % (len(pairs), differing))

# Sample counts.
for name, rows in rows_by_scene.items():
    speed = [r for r in rows if r["kind"] == "speed"]
    counted = [r for r in speed if r.get("counts")]
    if not counted:
        continue
    nonempty = set(r["counts"]["nonempty"] for r in counted)
    bvtest.check(len(nonempty) == 1 and min(nonempty) > 0,
                 "%s: non-empty counts differ between methods: %s" % (
                     name, {r["method"]: r["counts"]["nonempty"] for r in counted}))
    base = next(r for r in speed if r["family"] == "baseline")
    for r in counted:
        bvtest.check(r["E"] <= r["B"] + 1e-12 <= 1.0 + 1e-12, "%s/%s: E %r B %r" % (name, r["method"], r["E"], r["B"]))
        if r["family"] == "brickvertex" and r["skipping"]:
            bvtest.check(r["counts"]["taken"] <= base["counts"]["taken"],
                         "%s/%s took more samples than VTK" % (name, r["method"]))
            for o in counted:
                if (o["family"] == "baseline" or not o["skipping"]) and \
                        o["counts"]["brick_size"] == r["counts"]["brick_size"]:
                    bvtest.check(o["counts"]["in_visible"] == r["counts"]["in_visible"],
                                 "%s: in-visible-brick counts differ, skipping on (%s) and off (%s) at %d^3" % (
                                     name, r["method"], o["method"], r["counts"]["brick_size"]))
    bvtest.check(base.get("E") is not None and 0 < base["E"] <= 1, "%s: no baseline E" % name)
heatmaps = results.load_heatmaps(out)
if part == "generated":
    bvtest.check(heatmaps, "no heat maps")
for (scene, which), pixels in heatmaps.items():
    row = next(r for r in rows_by_scene[scene] if r["kind"] == "speed" and
               r["method"] == ("vtk-gpu" if which == "baseline" else which))
    bvtest.check(int(pixels.astype("int64").sum()) == row["counts"]["taken"],
                 "%s %s: per-pixel counts sum to %d, not %d" % (scene, which, pixels.sum(), row["counts"]["taken"]))
print("sample counts consistent; %d heat maps sum to their counts" % len(heatmaps))

# Re-cull and memory.
for row in data["rows"]:
    if row["kind"] == "speed" and row["family"] == "brickvertex" and row["skipping"]:
        edits = records[row["scene"]]["cull_edits"]
        bvtest.check(len(row["cull_ms"]) == edits and all(t > 0 for t in row["cull_ms"]),
                     "%s/%s: %d edits, re-cull times %s" % (row["scene"], row["method"], edits, row["cull_ms"]))
        mem = row["memory"]
        bvtest.check(mem and mem["gpu_bytes"] > 0 and mem["volume_texture_bytes"] > 0 and mem["cpu_bytes"] > 0,
                     "%s/%s: memory %s" % (row["scene"], row["method"], mem))
        bvtest.check(row["build_ms"] is not None and row["build_count"] == 1,
                     "%s/%s: brick build %s x%s" % (row["scene"], row["method"], row["build_ms"], row["build_count"]))

# Accuracy: PSNR/SSIM sane, this mapper's error against the reference the baseline's.
acc = [r for r in data["rows"] if r["kind"] == "accuracy"]
for r in acc:
    bvtest.check(0 < r["ssim_vs_reference"] <= 1 and r["psnr_vs_reference"] > 0,
                 "%s: PSNR %r SSIM %r" % (r["method"], r["psnr_vs_reference"], r["ssim_vs_reference"]))
    if r["family"] == "brickvertex":
        twin = next(b for b in acc if b["family"] == "baseline" and b["sweep"] == r["sweep"]
                    and b["sample_distance_voxels"] == r["sample_distance_voxels"]
                    and b["image_sample_distance"] == r["image_sample_distance"] and b["jitter"] == r["jitter"])
        a, b = r["psnr_vs_reference"], twin["psnr_vs_reference"]
        bvtest.check((math.isinf(a) and math.isinf(b)) or abs(a - b) < 0.5,
                     "%s sd %g: PSNR %r vs the baseline's %r" % (r["method"], r["sample_distance_voxels"], a, b))
if part == "generated":
    bvtest.check(acc and len(set(r["sample_distance_voxels"] for r in acc)) >= 3
                 and any(r["jitter"] for r in acc) and any(r["image_sample_distance"] > 1 for r in acc),
                 "the speed-accuracy sweep lacks sample distances, jitter or image sample distance")
    bvtest.check(any(r["method"] not in ("vtk-gpu", "bv-auto") for r in acc),
                 "the speed-accuracy sweep has no fixed brick sizes")
    record = next(s for s in data["scenes"] if s["group"] == "accuracy")
    bvtest.check(len(record["reference"]["frames_ms"]) == record["views"], "no reference frames")
    coarse = [r for r in acc if r["family"] == "baseline" and r["sweep"] == "sample distance"]
    coarse.sort(key=lambda r: r["sample_distance_voxels"])
    bvtest.check(coarse[0]["psnr_vs_reference"] > coarse[-1]["psnr_vs_reference"],
                 "a larger sample distance did not lose accuracy")

# The preview report and --report.
with open(os.path.join(out, "BENCHMARKS.md")) as f:
    preview = f.read()
bvtest.check("NOT the final full run" in preview, "the quick run's report is not marked as such")
links = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", preview)
bvtest.check(links, "the report links no plot")
for link in links:
    bvtest.check(os.path.exists(os.path.join(out, link)), "plot %s missing" % link)
report_md = os.path.join(out, "regenerated", "BENCHMARKS.md")
regen = subprocess.run([sys.executable, os.path.join(SOURCE, "Benchmarks", "bench.py"), "--report", "--out", out,
                        "--report-md", report_md, "--plots", os.path.join(out, "regenerated", "plots")],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
print(regen.stdout)
bvtest.check(regen.returncode == 0, "--report exited with %d" % regen.returncode)
with open(report_md) as f:
    text = f.read()
for heading in ("## Machine", "## Summary", "## Table 1 analogue", "## Table 2 analogue",
                "## Figures of merit", "## Extra memory", "## Per-scene details"):
    bvtest.check(heading in text, "the report has no %r" % heading)
for link in re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text):
    bvtest.check(os.path.exists(os.path.join(os.path.dirname(report_md), link)), "plot %s missing" % link)
with open(os.path.join(out, "rows.csv")) as f:
    bvtest.check(sum(1 for _ in f) == len(data["rows"]) + 1, "rows.csv does not hold every row")
print("quick bench (%s): content checked" % part)

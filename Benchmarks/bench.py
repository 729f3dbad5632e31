"""BrickVertex benchmarks: this mapper against VTK's mappers, side by side.

    ./run bench                 the full run (about 90 min on 2 idle cores)
    ./run bench --quick         a minute or two: every kind of measurement, tiny
    ./run bench --list          the plan: scenes, methods, frames, estimated time
    ./run bench --report        BENCHMARKS.md and Benchmarks/plots/ from bench-out/
    ./run bench --grid          the regime grid of issue 12 (Benchmarks/bvbench/grid.py) into bench-grid/
    ./run bench --gpu-check     the short subset for a machine with a GPU into Benchmarks/results-gpu/
    ./run bench --front         the speed-accuracy front (issue 14; bench-out-front/,
                                with --quick one small scene, with --report
                                BENCHMARKS.md's front section)

Every run writes OUT/results.json (everything), OUT/rows.csv, OUT/heatmaps.npz
and a preview of the report (OUT/BENCHMARKS.md, OUT/plots/). --report turns a
run's results into the repository's BENCHMARKS.md and its plots; it renders
nothing, so the report can be regenerated at any time.

Methods render in one process, in one window per scene, interleaved over the
same camera orbit (Benchmarks/bvbench/timing.py); see BENCHMARKS.md for what
is measured and how.
"""
import argparse
import os
import sys
import time
import traceback

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)

from bvbench import machine, methods, plan, progress as progress_, results, runner  # noqa: E402
from bvbench.scenes import DataCache  # noqa: E402

# Seconds per frame of cost 1.0 (runner.frame_cost) on 2 idle cores, about; with
# the load seen while this was written (other users, load average about 2.5)
# whole scenes took LOADED_FACTOR times longer.
SECONDS_PER_UNIT = 0.9
LOADED_FACTOR = 1.6


def parse(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog=__doc__.split("\n\n", 1)[1])
    p.add_argument("--quick", action="store_true", help="the quick run (a minute or two)")
    p.add_argument("--data", default=os.environ.get("BRICKVERTEX_DATA_DIR", os.path.join(ROOT, "..", "shared", "data")),
                   help="folder of the real data sets (default $BRICKVERTEX_DATA_DIR)")
    p.add_argument("--out", default="bench-out", help="output folder (default bench-out/)")
    p.add_argument("--only", action="append", metavar="PATTERN",
                   help="run only scenes whose name matches (fnmatch; repeatable)")
    p.add_argument("--generated-only", action="store_true", help="leave out scenes that need real data")
    p.add_argument("--data-only", action="store_true", help="only the scenes that need real data")
    p.add_argument("--resume", action="store_true",
                   help="keep the scenes OUT/results.json already holds, run the rest")
    p.add_argument("--window", type=int, metavar="N",
                   help="render every chosen scene in an N x N window instead of its own (a subset "
                        "run, e.g. the 512x512 frames/s of a few scenes)")
    p.add_argument("--front", action="store_true",
                   help="the speed-accuracy front of every mapper and the skipping tolerance "
                        "(bvbench/front.py; default output bench-out-front/)")
    p.add_argument("--list", action="store_true", help="print the plan and its estimated time")
    p.add_argument("--report", action="store_true",
                   help="write BENCHMARKS.md and Benchmarks/plots/ from OUT/results.json (no rendering)")
    p.add_argument("--report-md", default=None, help="with --report: where BENCHMARKS.md goes")
    p.add_argument("--plots", default=None, help="with --report: the plots folder")
    p.add_argument("--no-preview", action="store_true", help="no preview report in OUT after a run")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--grid", action="store_true",
                   help="the regime grid: every fixed configuration and the automatic choice from a cold "
                        "start, per sample distance, window, llvmpipe threads and shading (default OUT "
                        "bench-grid/)")
    p.add_argument("--gpu-check", action="store_true",
                   help="the short subset for a machine with a GPU (every fixed size, auto, leaping forced "
                        "and off, VTK's mapper, image checks; default OUT Benchmarks/results-gpu/); with "
                        "--quick, a tiny dry run (default OUT bench-gpu-check-quick/)")
    p.add_argument("--grid-windows", type=int, nargs="+", metavar="N",
                   help="with --grid: only these windows (N^2)")
    p.add_argument("--grid-distances", type=float, nargs="+", metavar="D",
                   help="with --grid: only these sample distances (voxels)")
    p.add_argument("--grid-threads", type=int, nargs="+", metavar="T",
                   help="with --grid: only these LP_NUM_THREADS")
    p.add_argument("--grid-views", type=int, default=None, metavar="N",
                   help="with --grid: N interleaved orbit positions per regime (default 3; more "
                        "positions, less noise in the ratios, longer runs)")
    p.add_argument("--grid-repeats", type=int, default=None, metavar="R",
                   help="with --grid: R rounds at each orbit position, a method's time there the median "
                        "of its rounds (default 3, 1 with --quick)")
    p.add_argument("--grid-shading", choices=("on", "off", "both"), default=None,
                   help="with --grid: shading on, off or both (default both)")
    p.add_argument("--grid-worker", metavar="SCENE", help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if (args.grid or args.gpu_check or args.grid_worker) and args.out == "bench-out":
        # --gpu-check's results go beside the llvmpipe ones; its dry run
        # (--quick) does not take their place.
        if args.gpu_check:
            args.out = "bench-gpu-check-quick" if args.quick else os.path.join(HERE, "results-gpu")
        else:
            args.out = "bench-grid"
    return args


def item_weight(item):
    scene = item.scene
    dims = scene.dims or plan.real_dims(scene)
    unit = runner.frame_cost(scene, {"dims": dims})
    if item.kind == "speed":
        ms = methods.resolve(item.methods)
        for m in ms:
            m.view_stride = item.strides.get(m.key, 1)
        frames = runner.speed_frames(scene, ms)
        # the CPU mapper and brick size 2 cost about two frames
        frames += sum(len(range(0, scene.views, m.view_stride)) for m in ms
                      if m.family == "cpu" or m.brick_size == 2)
        return frames * unit, frames
    if item.kind in ("accuracy", "front"):
        frames = runner.accuracy_frames(item.points, scene.views, item.reference_sd)
        cost = sum(len(p["methods"]) * (1 + scene.views)
                   * runner.sampling_cost(p["sample_distance"], p["image_sample_distance"])
                   for p in item.points)
        if not any(runner.reference_point(p, item.reference_sd) for p in item.points):
            cost += (1 + scene.views) * runner.sampling_cost(item.reference_sd, 1.0)
        return cost * unit, frames
    return (1 + scene.cull_edits) * unit * 3, 1 + scene.cull_edits


def print_plan(items, left):
    total = 0.0
    print("%-26s %-9s %7s %8s  %s" % ("scene", "kind", "frames", "est. s", "methods / points"))
    for item in items:
        weight, frames = item_weight(item)
        seconds = weight * SECONDS_PER_UNIT
        total += seconds
        what = (", ".join(m.key for m in methods.resolve(item.methods)) if item.kind == "speed" else
                "%d points" % len(item.points) if item.kind in ("accuracy", "front") else "bv-%d" % item.brick_size)
        print("%-26s %-9s %7d %8.0f  %s" % (item.scene.name, item.kind, frames, seconds, what))
    for item, reason in left:
        print("%-26s left out: %s" % (item.scene.name, reason))
    print("estimated total: %.0f min on 2 idle cores, about %.0f min with other users' load "
          "(load average ~2.5)" % (total / 60, LOADED_FACTOR * total / 60))


def run_item(item, cache, bar, heatmaps, images):
    scene = item.scene
    image = cache.load(scene)
    weight = runner.frame_cost(scene, {"dims": image.GetDimensions()})
    if item.kind == "speed":
        ms = methods.resolve(item.methods)
        for m in ms:
            m.view_stride = item.strides.get(m.key, 1)
        record, rows, maps = runner.run_speed_scene(scene, image, ms, bar, weight, images)
        for key, value in maps.items():
            heatmaps[(scene.name, key)] = value
    elif item.kind in ("accuracy", "front"):
        record, rows = runner.run_accuracy(scene, image, item.points, item.reference_sd, bar, weight)
        if item.kind == "front":
            record["group"] = "front"
            for row in rows:
                row["kind"] = "front"
    else:
        record, rows = runner.run_cull_only(scene, image, item.brick_size, bar, weight)
    return record, rows


def summary_line(record, rows):
    base = next((r for r in rows if r.get("family") == "baseline"), None)
    auto = next((r for r in rows if r.get("method") == "bv-auto"), None)
    parts = ["%-24s %5.0f s" % (record["name"], record["seconds"])]
    if base and auto and base.get("kind") == "speed":
        parts.append("baseline %.2f fps, bv-auto %.2f fps (x%.2f, brick %s), E %s -> %s, B %s" % (
            base["fps"], auto["fps"], auto["ratio"], auto.get("brick_size"),
            _f(base.get("E")), _f(auto.get("E")), _f(auto.get("B"))))
    bad = [r["method"] for r in rows if r.get("family") == "brickvertex" and r.get("kind") != "cull"
           and not (r.get("error") or {}).get("passed", False)]
    if bad:
        parts.append("IMAGE DIFFERS: %s" % ", ".join(bad))
    if record.get("vtk_errors"):
        parts.append("%d VTK error(s)" % len(record["vtk_errors"]))
    return "  ".join(parts)


def _f(value):
    return "-" if value is None else "%.3f" % value


def main(argv=None):
    args = parse(argv)
    if args.front and args.out == "bench-out":
        args.out = "bench-out-front"
    out = os.path.abspath(args.out)
    if args.grid or args.gpu_check or args.grid_worker:
        from bvbench import grid
        return grid.main(args, os.path.abspath(__file__))
    if args.report and args.front:
        from bvbench import front
        data = results.load(out)
        md = args.report_md or os.path.join(ROOT, "BENCHMARKS.md")
        plots = args.plots or os.path.join(HERE, "plots")
        rel = os.path.relpath(plots, os.path.dirname(os.path.abspath(md)))
        front.splice(md, front.section(data, plots, rel, out) or "No front rows in %s." % out)
        print("wrote the front section of %s (plots in %s/)" % (md, plots))
        return 0
    if args.report:
        from bvbench import report
        data = results.load(out)
        problems = results.validate(data)
        for p in problems:
            print("schema: %s" % p, file=sys.stderr)
        md = args.report_md or os.path.join(ROOT, "BENCHMARKS.md")
        plots = args.plots or os.path.join(HERE, "plots")
        report.write(data, results.load_heatmaps(out), md, plots, results_dir=out)
        print("wrote %s and %s/" % (md, plots))
        return 1 if problems else 0

    if args.front:
        from bvbench import front
        items = front.quick_plan() if args.quick else front.full_plan()
    else:
        items = plan.quick_plan() if args.quick else plan.full_plan()
    cache = DataCache(args.data)
    chosen, left = plan.select(items, cache.available, args.only, args.generated_only, args.data_only)
    if args.window:
        for item in chosen:
            item.scene = item.scene.copy(window=(args.window, args.window))
    if args.list:
        print_plan(chosen, left)
        return 0
    mode = ("front-" if args.front else "") + ("quick" if args.quick else "full")
    if args.only or args.generated_only or args.data_only or args.window:
        mode += "-subset"

    data = {"schema": results.SCHEMA_VERSION, "mode": mode, "machine": {}, "scenes": [], "rows": [],
            "left_out": [{"scene": i.scene.name, "reason": r} for i, r in left], "failures": [],
            "finished": False, "seconds": 0.0,
            "config": {"argv": sys.argv[1:] if argv is None else argv, "data": os.path.abspath(args.data),
                       "plan": [{"scene": i.scene.name, "kind": i.kind} for i in chosen],
                       "leaping_available": methods.has_leaping(),
                       "leaping_default": methods.default_leaping(),
                       "limits": __import__("bvbench.metrics", fromlist=["LIMITS"]).LIMITS}}
    heatmaps = {}
    previous = 0.0
    if args.resume and os.path.exists(os.path.join(out, "results.json")):
        old = results.load(out)
        done = set(s["name"] for s in old["scenes"])
        data["scenes"], data["rows"] = old["scenes"], old["rows"]
        data["machine"] = old.get("machine", {})
        heatmaps = results.load_heatmaps(out)
        previous = old.get("seconds", 0.0)
        chosen = [i for i in chosen if i.scene.name not in done]
        print("resuming: %d scenes done, %d to run" % (len(done), len(chosen)), file=sys.stderr)

    total = sum(item_weight(i)[0] for i in chosen)
    bar = progress_.Progress(total, enabled=not args.no_progress)
    for item, reason in left:
        bar.message("left out: %s (%s)" % (item.scene.name, reason))
    started = time.time()
    failed = False
    for index, item in enumerate(chosen):
        bar.set_scene("%s (%d/%d)" % (item.scene.name, index + 1, len(chosen)))
        planned = item_weight(item)[0]
        before = bar.done
        try:
            record, rows = run_item(item, cache, bar, heatmaps, os.path.join(out, "images"))
            if not data["machine"]:
                data["machine"] = machine.facts(record.get("gl"), ROOT)
            data["scenes"].append(record)
            data["rows"].extend(rows)
            bar.message(summary_line(record, rows))
            if record.get("vtk_errors"):
                failed = True
        except Exception:
            failed = True
            data["failures"].append({"scene": item.scene.name, "traceback": traceback.format_exc()})
            bar.message("FAILED: %s\n%s" % (item.scene.name, traceback.format_exc()))
        bar.done = before + planned
        bar.draw(force=True)
        cache.keep_only([i.scene for i in chosen[index + 1:]])
        data["seconds"] = previous + time.time() - started
        results.save(out, data, heatmaps)
    bar.finish()
    data["finished"] = True
    data["seconds"] = previous + time.time() - started
    data["machine"]["load_average_end"] = list(os.getloadavg())
    path = results.save(out, data, heatmaps)
    print("wrote %s (%d scenes, %d rows, %.0f s)" % (path, len(data["scenes"]), len(data["rows"]),
                                                     data["seconds"]))
    problems = results.validate(data)
    unequal = results.equality_failures(data)
    if args.front:
        from bvbench import front
        unequal += front.tolerance_violations(data)
    for p in problems:
        print("schema: %s" % p, file=sys.stderr)
    for u in unequal:
        print("image differs from the baseline: %s" % u, file=sys.stderr)
    if not args.no_preview and args.front:
        from bvbench import front
        preview = os.path.join(out, "BENCHMARKS.md")
        front.splice(preview, front.section(data, os.path.join(out, "plots"), "plots", out) or "no rows")
        print("preview of the front section: %s" % preview)
    elif not args.no_preview:
        try:
            from bvbench import report
            report.write(data, heatmaps, os.path.join(out, "BENCHMARKS.md"), os.path.join(out, "plots"),
                         results_dir=out)
            print("preview report: %s" % os.path.join(out, "BENCHMARKS.md"))
        except Exception:
            failed = True
            print("report failed:\n%s" % traceback.format_exc(), file=sys.stderr)
    return 1 if failed or problems or unequal else 0


if __name__ == "__main__":
    sys.exit(main())

"""What the skipping tolerance (issue 14) can give, by brick size: sample
counts and frame times at tolerances 0, 2/255 and 8/255 for every fixed brick
size and the automatic one, on the front's faint-tail scenes.

  ./run python Benchmarks/tolerance.py [--scenes engine-tail ...] [--views 3]
      [--window 384] [--sizes 2 4 8 16 0] [--levels 0 2 8] [--rounds 2]
      [--json out.json]

For each scene and view: one counting frame per (size, level) (samples taken,
never timed), then `rounds` timed frames per (size, level), interleaved; every
frame with a tolerance is compared with the exact frame of the same size
(maximum channel difference, in grey levels, must be <= the level), and every
exact frame with VTK's. Reported per scene: for each level, the fewest samples
and the fastest median over the sizes, against the best exact size: the
tolerance's gain where the brick size is chosen for it, not only the gain at
the size chosen for the exact frame.
"""
import argparse
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402
import vtk  # noqa: E402,F401
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper  # noqa: E402

import brickvertex  # noqa: E402
from bvbench import front, scenes, stage as stages  # noqa: E402
from bvbench.methods import Method  # noqa: E402

DATA = os.environ.get("BRICKVERTEX_DATA_DIR",
                      os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "shared", "data"))
BV = Method("bv", "BrickVertex", "brickvertex")
VTK = Method("vtk-gpu", "VTK", "baseline")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    front.tail_scene_arguments(p)
    p.add_argument("--window", type=int, default=384)
    p.add_argument("--sizes", type=int, nargs="*", default=[2, 4, 8, 16, 0])
    p.add_argument("--levels", type=int, nargs="*", default=[0, 2, 8], help="grey levels (n/255)")
    p.add_argument("--rounds", type=int, default=2)
    p.add_argument("--json")
    args = p.parse_args()
    if 0 not in args.levels:
        args.levels = [0] + args.levels
    by_name = {s.name: s for s in front.front_scenes()}
    cache = scenes.DataCache(DATA)
    out = []
    for name in args.scenes:
        scene = by_name[name].copy(window=(args.window, args.window), views=args.views,
                                   sample_distance=args.sample_distance)
        if not cache.available(scene):
            print("%s: data absent, skipped" % name)
            continue
        out.append(run_scene(scene, cache.load(scene), args))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(out, f, indent=1)
    return 0 if all(not r["violations"] for r in out) else 1


def run_scene(scene, image, args):
    st = stages.Stage(image, scene)
    vtk_mapper = st.configure(vtkOpenGLGPUVolumeRayCastMapper(), VTK)
    mappers = {}
    for size in args.sizes:
        for level in args.levels:
            m = st.configure(brickvertex.vtkBrickVertexVolumeMapper(), BV)
            m.SetBrickSize(size)
            m.SetSkippingTolerance(level / 255.0)
            mappers[(size, level)] = m
    samples = {k: 0 for k in mappers}
    counted_sizes = {k: set() for k in mappers}
    times = {k: [] for k in mappers}
    violations = []
    for view in range(scene.views):
        st.set_view(view)
        st.render(vtk_mapper)
        reference = st.grab().astype(int)
        exact = {}
        for key in sorted(mappers, key=lambda k: k[1]):  # exact frames first
            size, level = key
            m = mappers[key]
            st.render(m)  # warm: bricks, cull, compile
            m.SampleCountingOn()
            st.render(m)
            samples[key] += m.GetLastSampleCount()
            counted_sizes[key].add(m.GetBrickSize())
            m.SampleCountingOff()
            st.render(m)
            frame = st.grab().astype(int)
            against = reference if level == 0 else exact[size]
            diff = int(np.abs(frame - against).max())
            if level == 0:
                exact[size] = frame
            if diff > level:
                violations.append("%s view %d size %d level %d: max %d" % (scene.name, view, size, level, diff))
        for _ in range(args.rounds):
            for key, m in mappers.items():
                times[key].append(st.render(m))
    st.close()
    rows = []
    for (size, level), m in mappers.items():
        rows.append({"size": size, "chosen_size": sorted(counted_sizes[(size, level)]), "level": level,
                     "samples": samples[(size, level)], "ms": statistics.median(times[(size, level)])})
    exact_rows = [r for r in rows if r["level"] == 0]
    best_samples = min(r["samples"] for r in exact_rows)
    best_ms = min(r["ms"] for r in exact_rows)
    auto_exact = [r for r in exact_rows if r["size"] == 0][0] if 0 in args.sizes else None
    print("\n%s (%s, window %d, %d views, sample distance %g voxel)" % (
        scene.name, scene.title, args.window, scene.views, args.sample_distance))
    print("%6s %6s %12s %8s %10s %10s" % ("size", "level", "samples", "ms", "fewer/best", "faster/best"))
    for r in sorted(rows, key=lambda r: (r["level"], r["size"])):
        r["sample_gain"] = best_samples / max(r["samples"], 1)
        r["speed_gain"] = best_ms / r["ms"]
        label = ("auto=" + "/".join(map(str, r["chosen_size"]))) if r["size"] == 0 else str(r["size"])
        print("%6s %6d %12d %8.1f %10.3f %10.3f" % (label, r["level"], r["samples"], r["ms"],
                                                    r["sample_gain"], r["speed_gain"]))
    summary = {}
    for level in args.levels:
        at = [r for r in rows if r["level"] == level]
        summary[level] = {"fewest_samples_gain": max(r["sample_gain"] for r in at),
                          "fastest_gain": max(r["speed_gain"] for r in at)}
        if auto_exact is not None:
            auto = [r for r in at if r["size"] == 0][0]
            summary[level]["auto_vs_auto_exact_samples"] = auto_exact["samples"] / max(auto["samples"], 1)
            summary[level]["auto_vs_auto_exact_ms"] = auto_exact["ms"] / auto["ms"]
        print("level %d: best over sizes %.3fx fewer samples, %.3fx faster than the best exact size; "
              "auto %s" % (level, summary[level]["fewest_samples_gain"], summary[level]["fastest_gain"],
                           "%.3fx fewer samples, %.3fx faster than auto exact" % (
                               summary[level]["auto_vs_auto_exact_samples"],
                               summary[level]["auto_vs_auto_exact_ms"]) if auto_exact else "-"))
    for v in violations:
        print("VIOLATION: " + v)
    return {"scene": scene.name, "window": args.window, "views": scene.views,
            "sample_distance": args.sample_distance, "rows": rows, "summary": summary,
            "violations": violations}


if __name__ == "__main__":
    sys.exit(main())

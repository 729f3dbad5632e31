"""How well the ray census predicts the samples a frame takes (issue 12): for
every configuration the automatic choice ranks (brick sizes 2-32, interior
leaping off and forced), the samples the census predicts
(GetConfigurationPredictedSamples) against the samples sample counting takes
at that configuration, on the grid's scenes.

  ./run python Benchmarks/census_check.py [--scenes grid-blobs-128 ct_avm ...]
      [--views 3] [--window 256] [--sample-distance 0.5] [--unshaded] [--json out.json]

Per scene and view: one frame of an automatic mapper (its census predicts
every configuration for that view), then one counting frame per fixed
configuration (never timed). Reported: predicted / counted per configuration,
and the leap-off / leap-forced ratio per size, predicted and counted (what the
leap decision rests on). Nothing is timed: this measures the census alone.
"""
import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import vtk  # noqa: E402,F401

import brickvertex  # noqa: E402
from bvbench import grid, scenes, stage as stages  # noqa: E402
from bvbench.methods import Method  # noqa: E402

DATA = os.environ.get("BRICKVERTEX_DATA_DIR",
                      os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "shared", "data"))
BV = Method("bv", "BrickVertex", "brickvertex")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    names = [s.name for s in grid.grid_scenes()]
    p.add_argument("--scenes", nargs="*", default=names, choices=names)
    p.add_argument("--views", type=int, default=3)
    p.add_argument("--window", type=int, default=256)
    p.add_argument("--sample-distance", type=float, default=0.5, help="voxels")
    p.add_argument("--unshaded", action="store_true")
    p.add_argument("--json")
    args = p.parse_args()
    by_name = {s.name: s for s in grid.grid_scenes()}
    cache = scenes.DataCache(DATA)
    out = []
    for name in args.scenes:
        scene = by_name[name].copy(window=(args.window, args.window), views=args.views,
                                   sample_distance=args.sample_distance, shade=not args.unshaded)
        if not cache.available(scene):
            print("%s: data absent, skipped" % name)
            continue
        out.append(run_scene(scene, cache.load(scene)))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(out, f, indent=1)
    errors = [abs(math.log(r["leap_ratio_predicted"] / r["leap_ratio_counted"]))
              for s in out for r in s["sizes"] if r["leap_ratio_counted"] > 0 and r["leap_ratio_predicted"] > 0]
    if errors:
        print("\nleap-off/leap-on ratio, predicted against counted: mean |log| error %.3f, worst %.3f "
              "(%d sizes x scenes)" % (sum(errors) / len(errors), max(errors), len(errors)))
    return 0


def run_scene(scene, image):
    st = stages.Stage(image, scene)
    auto = st.configure(brickvertex.vtkBrickVertexVolumeMapper(), BV)
    auto.SetBrickSize(0)
    fixed = {}
    for size in grid.SIZES:
        for leap in (False, True):
            m = st.configure(brickvertex.vtkBrickVertexVolumeMapper(), BV)
            m.SetBrickSize(size)
            m.SetInteriorLeaping(leap)
            if leap:
                m.SetInteriorLeapingThreshold(-1.0)
            fixed[(size, leap)] = m
    predicted = {k: 0.0 for k in fixed}
    counted = {k: 0 for k in fixed}
    in_visible = {k: 0 for k in fixed}
    usable = {k: True for k in fixed}
    for view in range(scene.views):
        st.set_view(view)
        st.render(auto)
        by_config = {}
        for index in range(auto.GetNumberOfConfigurations()):
            size = auto.GetConfigurationBrickSize(index)
            samples = auto.GetConfigurationPredictedSamples(index)
            if size > 0:
                by_config[(size, bool(index % 2))] = samples
        for key, m in fixed.items():
            if by_config.get(key, -1.0) < 0:
                usable[key] = False  # not a candidate here (memory, or nothing to leap)
                continue
            st.render(m)
            m.SampleCountingOn()
            st.render(m)
            m.SampleCountingOff()
            predicted[key] += by_config[key]
            counted[key] += m.GetLastSampleCount()
            in_visible[key] += m.GetLastInVisibleBrickSampleCount()
    st.close()
    print("\n%s (%s, window %d, %d views, sample distance %g voxel, %s)" % (
        scene.name, scene.title, scene.window[0], scene.views, scene.sample_distance,
        "shaded" if scene.shade else "unshaded"))
    print("%5s %5s %14s %14s %8s %12s" % ("size", "leap", "predicted", "counted", "pred/cnt", "in visible"))
    rows = []
    for key in sorted(fixed):
        if not usable[key]:
            continue
        size, leap = key
        ratio = predicted[key] / counted[key] if counted[key] else float("nan")
        print("%5d %5s %14.0f %14d %8.3f %12d" % (size, "on" if leap else "off", predicted[key], counted[key],
                                                 ratio, in_visible[key]))
        rows.append({"size": size, "leap": leap, "predicted": predicted[key], "counted": counted[key],
                     "in_visible": in_visible[key]})
    sizes = []
    for size in grid.SIZES:
        off, on = (size, False), (size, True)
        if usable[off] and usable[on] and counted[on] and predicted[on] > 0:
            sizes.append({"size": size, "leap_ratio_predicted": predicted[off] / predicted[on],
                          "leap_ratio_counted": counted[off] / counted[on]})
            print("size %2d: leap off / on, predicted %.3f, counted %.3f" % (
                size, sizes[-1]["leap_ratio_predicted"], sizes[-1]["leap_ratio_counted"]))
    return {"scene": scene.name, "window": scene.window[0], "views": scene.views,
            "sample_distance": scene.sample_distance, "shade": scene.shade, "rows": rows, "sizes": sizes}


if __name__ == "__main__":
    sys.exit(main())

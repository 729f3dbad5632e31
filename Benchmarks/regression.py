"""Frame times of this build against an earlier build of the mapper, side by
side (issue 13's "no frame slower than before the change").

  ./run python Benchmarks/regression.py --before OLD_BUILD_DIR [--after BUILD_DIR]
      [--scenes engine,ct_chest,...] [--window N] [--frames N] [--rounds R] [--json FILE]

OLD_BUILD_DIR is the build folder of a checkout of the earlier commit (e.g.
`git worktree add ../old 6178201 && (cd ../old && ./run build)` and then
`--before ../old/build`). The two builds cannot share a process (one Python
module name), so each round runs one child process per build, alternating
which goes first; every child renders the same scenes, methods and views:

- `vtk-gpu`: VTK's own mapper, the same code in both builds (its before/after
  ratio is the noise of the comparison);
- BrickVertex at fixed brick sizes 4 and 8 with interior leaping forced, and
  at 8 with entry/exit skipping only (the automatic choices of the two builds
  come from different cost models, so they are not compared).

Each child renders two warm-up frames per method (the first builds the
bricks), then `frames` timed frames (Render + glFinish), turning the camera by
one orbit step per frame, methods interleaved frame by frame. Reported per
scene and method: the median frame of each build over all rounds, their ratio
(after / before; above 1 is faster), VTK's ratio beside it, and whether the
two builds' last frames are equal by the project's image rule (they must be:
the change is not allowed to change a pixel).
"""
import argparse
import glob
import json
import os
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
METHODS = [("vtk-gpu", None, None), ("bv-4-leap", 4, True), ("bv-8-leap", 8, True),
           ("bv-8-entryexit", 8, False)]
DEFAULT_SCENES = "engine,foot_lossy,mri_head,stag_beetle_lossy,ct_chest,gen-blobs-192"


def site_packages(build):
    found = glob.glob(os.path.join(build, "lib", "python3*", "site-packages"))
    if not found:
        raise SystemExit("%s: no lib/python3*/site-packages (is it a build folder?)" % build)
    return found[0]


def child(args):
    """Renders every scene with this process's build; writes times and the
    last frames."""
    sys.path.insert(0, HERE)
    import numpy as np
    import brickvertex
    from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper
    from bvbench import scenes, stage
    from bvbench.methods import Method

    catalogue = {s.name: s for s in scenes.REAL}
    catalogue["gen-blobs-192"] = scenes.phantom_scene("gen-blobs-192", (192, 192, 192), "blobs",
                                                      phantom="blobs", blobs=60)
    cache = scenes.DataCache(os.environ.get("BRICKVERTEX_DATA_DIR", ""))
    out = {}
    for name in args.scenes.split(","):
        scene = catalogue[name].copy(window=(args.window, args.window), views=8)
        if not cache.available(scene):
            out[name] = {"skipped": "data file %s not found" % scene.file}
            continue
        image = cache.load(scene)
        st = stage.Stage(image, scene)
        mappers = []
        for key, size, leap in METHODS:
            if size is None:
                mapper = vtkOpenGLGPUVolumeRayCastMapper()
                family = "baseline"
            else:
                mapper = brickvertex.vtkBrickVertexVolumeMapper()
                mapper.SetBrickSize(size)
                mapper.SetInteriorLeaping(leap)
                if leap:
                    mapper.SetInteriorLeapingThreshold(-1.0)
                family = "brickvertex"
            st.configure(mapper, Method(key, key, family))
            mappers.append((key, mapper))
        times = {key: [] for key, _ in mappers}
        for key, mapper in mappers:
            for _ in range(2):
                st.render(mapper)
        for frame in range(args.frames):
            st.set_view(frame + 1)
            for key, mapper in mappers:
                times[key].append(st.render(mapper))
        frames = {}
        for key, mapper in mappers:
            st.render(mapper)
            path = os.path.join(args.out, "%s-%s.npy" % (name, key))
            np.save(path, st.grab())
            frames[key] = path
        state = {key: {"skipping": bool(m.GetSkippingActive()), "leaping": bool(m.GetInteriorLeapingActive()),
                       "reason": m.GetFallbackReason()}
                 for key, m in mappers if key != "vtk-gpu"}
        st.close()
        out[name] = {"times": times, "frames": frames, "state": state}
        cache.keep_only([])
    with open(os.path.join(args.out, "result.json"), "w") as f:
        json.dump({"module": brickvertex.__file__, "scenes": out}, f)


def run_child(build, args, folder):
    os.makedirs(folder, exist_ok=True)
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([site_packages(build), HERE] +
                                        [p for p in env.get("PYTHONPATH", "").split(os.pathsep)
                                         if p and "site-packages" not in p])
    command = [sys.executable, os.path.abspath(__file__), "--child", "--out", folder, "--scenes", args.scenes,
               "--window", str(args.window), "--frames", str(args.frames)]
    subprocess.run(command, env=env, check=True)
    with open(os.path.join(folder, "result.json")) as f:
        result = json.load(f)
    # The child must have imported the build it was given, not another one.
    module = os.path.realpath(result["module"])
    if not module.startswith(os.path.realpath(build) + os.sep):
        raise SystemExit("the child imported %s, not the module of %s" % (module, build))
    return result["scenes"]


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--before", help="build folder of the earlier commit")
    p.add_argument("--after", default=os.path.join(ROOT, "build"), help="build folder to test (default build/)")
    p.add_argument("--scenes", default=DEFAULT_SCENES)
    p.add_argument("--window", type=int, default=256)
    p.add_argument("--frames", type=int, default=4)
    p.add_argument("--rounds", type=int, default=2)
    p.add_argument("--json", help="write the report rows here")
    p.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    p.add_argument("--out", help=argparse.SUPPRESS)
    args = p.parse_args()
    if args.child:
        return child(args)
    if not args.before:
        p.error("--before is required")
    import numpy as np
    sys.path.insert(0, HERE)
    from bvbench import metrics

    work = tempfile.mkdtemp(prefix="bv-regression-")
    builds = {"before": os.path.abspath(args.before), "after": os.path.abspath(args.after)}
    results = {"before": [], "after": []}
    for r in range(args.rounds):
        order = ["before", "after"] if r % 2 == 0 else ["after", "before"]
        for which in order:
            print("round %d: %s (%s)" % (r + 1, which, builds[which]), flush=True)
            results[which].append(run_child(builds[which], args, os.path.join(work, "%s-%d" % (which, r))))
    rows = []
    print("\n%-18s %-15s %10s %10s %7s %7s  %s" % ("scene", "method", "before ms", "after ms", "ratio",
                                                   "VTK", "image (after vs before)"))
    for name in args.scenes.split(","):
        first = results["after"][0][name]
        if "skipped" in first:
            print("%-18s skipped: %s" % (name, first["skipped"]))
            continue
        medians = {}
        for which in ("before", "after"):
            medians[which] = {key: statistics.median(t for run in results[which] for t in run[name]["times"][key])
                              for key, _, _ in METHODS}
        vtk_ratio = medians["before"]["vtk-gpu"] / medians["after"]["vtk-gpu"]
        for key, _, _ in METHODS:
            before = np.load(results["before"][-1][name]["frames"][key])
            after = np.load(results["after"][-1][name]["frames"][key])
            cmp = metrics.compare(after, before)
            ratio = medians["before"][key] / medians["after"][key]
            row = {"scene": name, "method": key, "before_ms": round(medians["before"][key], 1),
                   "after_ms": round(medians["after"][key], 1), "ratio": round(ratio, 3),
                   "vtk_ratio": round(vtk_ratio, 3), "identical": cmp["identical_fraction"],
                   "max": cmp["max_difference"], "equal": cmp["passed"],
                   "state_after": results["after"][-1][name]["state"].get(key),
                   "state_before": results["before"][-1][name]["state"].get(key)}
            rows.append(row)
            print("%-18s %-15s %10.1f %10.1f %7.3f %7.3f  %s, max %d/255, %.3f %% identical" % (
                name, key, row["before_ms"], row["after_ms"], ratio, vtk_ratio,
                "equal" if cmp["passed"] else "DIFFERS", cmp["max_difference"], 100 * cmp["identical_fraction"]),
                flush=True)
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"builds": builds, "rounds": args.rounds, "frames": args.frames, "window": args.window,
                       "rows": rows}, f, indent=1)
    return 0 if all(r["equal"] for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())

"""Cost learning (issue 12) with the mapper, on llvmpipe (not timed):

1. every configuration the automatic mode visits while it explores renders
   VTK's image, frame by frame (composite shaded and unshaded, maximum
   intensity, an isosurface, cropping), with a policy made eager to explore;
2. what changes a sample's cost refreshes the policy (shading, gradient
   opacity, blend mode, sample distance, window size,
   AutoAdjustSampleDistances, volume scale), what does not (a camera move, a
   colour edit) does not;
3. shading turned on after the first frame is decided like shading from the
   start (the stale decision of issue 12);
4. the exploration stays within its budget in the mapper too;
5. the device's constants are remembered between processes (a second
   process starts from them), a corrupt file is ignored and rewritten,
   BRICKVERTEX_COST_CACHE=off and RememberCostsOff write nothing; pinned
   constants stay pinned; the frame timer reports (what llvmpipe's timer
   queries give per phase is printed);
6. what a change of configuration costs beyond the frame after it is
   measured and priced into the switch (a frame calibrated from its middle
   on)."""
import json
import os
import subprocess
import sys
import tempfile

import vtk  # noqa: F401
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction

import brickvertex
import bvscenes
import bvtest

PHASES = ("cull", "entry/exit", "ray cast")


def auto_mapper(scene, eager=False):
    mapper = scene.configure(brickvertex.vtkBrickVertexVolumeMapper())
    mapper.SetBrickSize(0)
    if eager:
        # Everything might win and nothing is too risky: explore one
        # configuration after the other.
        explorer = mapper.GetCostExplorer()
        explorer.SetConfidence(10.0)
        explorer.SetMaximumSlowdown(1e6)
        explorer.SetInitialExplorationFrames(1000)
        explorer.SetExplorationRate(1.0)
        explorer.SetFramesPerExploration(1)
    return mapper


def configuration(mapper):
    return (mapper.GetBrickSize(), bool(mapper.GetInteriorLeapingActive()))


def child(kind):
    """Runs in a subprocess: a few learning frames; prints what it found."""
    blobs = bvscenes.phantom("blobs", dims=(64, 64, 64), blobs=20)
    scene = bvscenes.EqualityScene(blobs, opacity="band", size=(96, 96))
    mapper = auto_mapper(scene)
    if kind == "no-remember":
        mapper.RememberCostsOff()
    with bvtest.VTKOutput() as output:
        for i in range(14):
            scene.renderer.GetActiveCamera().Azimuth(5)
            scene.render(mapper, "child-%s" % kind)
        remembered = bool(mapper.GetCostsRemembered())
        observations = mapper.GetCostModel().GetNumberOfObservations()
        device = mapper.GetDeviceKey()
        file_name = mapper.GetCostCache().GetFileName()
        del mapper
    print("RESULT " + json.dumps({"remembered": remembered, "observations": observations, "device": device,
                                  "file": file_name, "errors": output.errors + output.warnings}))


def run_child(kind, env):
    out = subprocess.run([sys.executable, __file__, "--child", kind] + sys.argv[1:], env=env,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    line = [l for l in out.stdout.splitlines() if l.startswith("RESULT ")]
    bvtest.check(out.returncode == 0 and line, "child %s failed:\n%s" % (kind, out.stdout[-3000:]))
    return json.loads(line[-1][len("RESULT "):])


def visits():
    blobs = bvscenes.phantom("blobs", dims=(96, 96, 80), blobs=30)
    engine = bvscenes.phantom()

    def mip(mapper, scene):
        mapper.SetBlendModeToMaximumIntensity()

    def iso(mapper, scene):
        mapper.SetBlendModeToIsoSurface()
        scene.property.GetIsoSurfaceValues().SetNumberOfContours(1)
        scene.property.GetIsoSurfaceValues().SetValue(0, 120)

    def cropping(mapper, scene):
        mapper.SetCropping(1)
        mapper.SetCroppingRegionPlanes(10, 80, 15, 90, 5, 70)
        mapper.SetCroppingRegionFlagsToCross()

    cases = [("Visit-composite-shaded", blobs, "band", True, None),
             ("Visit-composite-unshaded", engine, "interior", False, None),
             ("Visit-mip", blobs, "ramp", False, mip),
             ("Visit-iso", blobs, "ramp", True, iso),
             ("Visit-cropping", blobs, "band", True, cropping)]
    failures, everything, returns_checked = [], set(), []
    for name, image, opacity, shade, setup in cases:
        scene = bvscenes.EqualityScene(image, opacity=opacity, size=(112, 112), shade=shade)
        mapper = auto_mapper(scene, eager=True)
        reference = scene.configure(vtkOpenGLGPUVolumeRayCastMapper())
        if setup:
            setup(mapper, scene)
            setup(reference, scene)
        seen = []
        for frame in range(18):  # an exploration and its way back: two frames each
            scene.renderer.GetActiveCamera().Azimuth(9)
            # One frame each (the capture renders none): every frame the
            # automatic mapper renders is compared.
            ref_png = scene.render(reference, "%s-%d.vtk" % (name, frame), rerender=False)
            test_png = scene.render(mapper, "%s-%d.bv" % (name, frame), rerender=False)
            result = bvtest.compare(test_png, ref_png, bvtest.temp_path("%s-%d.diff.png" % (name, frame)))
            seen.append(configuration(mapper))
            # A switch must never leave a frame without its cull or entry/exit
            # (the frame would fall back to VTK's own).
            if "unavailable" in mapper.GetFallbackReason():
                failures.append("%s frame %d %s: %s" % (name, frame, seen[-1], mapper.GetFallbackReason()))
            if not result["passed"]:
                failures.append("%s frame %d %s: %s" % (name, frame, seen[-1], bvtest.summary(result)))
        bvtest.check(mapper.GetSkippingActive(), "%s: not skipping (%s)" % (name, mapper.GetFallbackReason()))
        everything |= set(seen)
        switches, uploads = mapper.GetBrickSwitchCount(), mapper.GetBrickUploadCount()
        print("%-28s visited %s; %d size switches, %d brick uploads" % (name, sorted(set(seen)), switches,
                                                                        uploads))
        # A way back to the size just left finds its bricks on the GPU: fewer
        # uploads than switches (the first frame's upload included).
        if switches >= 2:
            bvtest.check(uploads <= switches, "%s: every one of %d switches uploaded (%d uploads)" % (
                name, switches, uploads))
            returns_checked.append(name)
        bvtest.check(len(set(seen)) >= 4, "%s visited only %s" % (name, sorted(set(seen))))
    bvtest.check(not failures, "frames differ from VTK's:\n" + "\n".join(failures))
    sizes = set(s for s, _ in everything)
    bvtest.check({2, 4, 8}.issubset(sizes) and any(l for _, l in everything) and any(not l for _, l in everything),
                 "the configurations visited miss sizes or leap states: %s" % sorted(everything))
    bvtest.check(returns_checked, "no case switched sizes twice: the way back was not tested")
    print("every frame of %d configurations equal to VTK's" % len(everything))


def refreshes():
    blobs = bvscenes.phantom("blobs", dims=(64, 64, 64), blobs=20)
    scene = bvscenes.EqualityScene(blobs, opacity="band", size=(96, 96), shade=False)
    mapper = auto_mapper(scene)
    scene.render(mapper, "refresh-start")
    scene.render(mapper, "refresh-start")
    explorer = mapper.GetCostExplorer()
    gradient = vtkPiecewiseFunction()
    gradient.AddPoint(0, 0.2)
    gradient.AddPoint(40, 1.0)
    volume = scene.volume

    triggers = [
        ("shading", lambda: scene.property.ShadeOn()),
        ("gradient opacity", lambda: scene.property.SetGradientOpacity(gradient)),
        ("blend mode", lambda: mapper.SetBlendModeToMaximumIntensity()),
        ("blend mode back", lambda: mapper.SetBlendModeToComposite()),
        ("sample distance", lambda: mapper.SetSampleDistance(0.25)),
        ("window size", lambda: scene.window.SetSize(112, 96)),
        ("auto-adjusted sample distances", lambda: mapper.SetAutoAdjustSampleDistances(1)),
        ("volume scale", lambda: volume.SetScale(1.0, 1.0, 1.5)),
    ]
    neutral = [
        ("camera move", lambda: scene.renderer.GetActiveCamera().Azimuth(20)),
        ("colour edit", lambda: scene.property.GetRGBTransferFunction().AddRGBPoint(128, 0.2, 0.9, 0.1)),
    ]
    failures = []
    for name, change in triggers + neutral:
        before = explorer.GetNumberOfRefreshes()
        kind = mapper.GetCostModel().GetSampleKind()
        change()
        scene.render(mapper, "refresh-%s" % name)
        after = explorer.GetNumberOfRefreshes()
        scene.render(mapper, "refresh-%s-again" % name)
        expected = 1 if (name, change) in triggers else 0
        if after - before != expected or explorer.GetNumberOfRefreshes() != after:
            failures.append("%s: %d refreshes (expected %d), then %d more" % (
                name, after - before, expected, explorer.GetNumberOfRefreshes() - after))
        print("%-32s refreshes %d, sample kind %s -> %s" % (name, after - before, kind,
                                                           mapper.GetCostModel().GetSampleKind()))
    bvtest.check(not failures, "refresh triggers: " + "; ".join(failures))


def stale_decision():
    """Issue 12's scene: 128^3, 20 blobs, an opacity ramp from 60 to 255,
    300^2. The prior model alone (learning off, so that the decision is
    deterministic): shading turned on after the first frame must be decided
    as shading from the start."""
    source = brickvertex.vtkSparseVolumeSource()
    source.SetPhantomToBlobs()
    source.SetNumberOfBlobs(20)
    source.SetSeed(3)
    source.SetDimensions(128, 128, 128)
    source.Update()
    ramp = [(0, 0.0), (60, 0.0), (255, 1.0)]
    decided = {}
    for name, first_shade in (("toggled", False), ("shaded", True)):
        scene = bvscenes.EqualityScene(source.GetOutput(), opacity=ramp, size=(300, 300), shade=first_shade)
        mapper = auto_mapper(scene)
        mapper.CostLearningOff()
        scene.render(mapper, "stale-%s-0" % name)
        first = configuration(mapper)
        scene.property.ShadeOn()
        scene.render(mapper, "stale-%s-1" % name)
        scene.render(mapper, "stale-%s-2" % name)
        decided[name] = (first, configuration(mapper), mapper.GetCostModel().GetSampleKind())
    print("unshaded first frame %s, then shaded %s; shaded from the start %s" % (
        decided["toggled"][0], decided["toggled"][1], decided["shaded"][1]))
    # The leap decision and the kind of sample must be the shaded ones; the
    # brick size may stay where the prior predicts the shaded sizes within
    # the hysteresis and switch cost of the size in use (2^3 and 4^3 here).
    bvtest.check(decided["toggled"][1][1] == decided["shaded"][1][1] and decided["toggled"][2] == decided["shaded"][2],
                 "shading turned on after the first frame keeps another decision: %s" % decided)


def budget():
    blobs = bvscenes.phantom("blobs", dims=(64, 64, 64), blobs=20)
    scene = bvscenes.EqualityScene(blobs, opacity="band", size=(96, 96))
    mapper = auto_mapper(scene)
    explorer = mapper.GetCostExplorer()
    explorer.SetConfidence(10.0)       # everything might win...
    explorer.SetMaximumSlowdown(1e6)   # ...and may be tried: only the budget limits
    frames, explored = 60, 0
    for i in range(frames):
        scene.renderer.GetActiveCamera().Azimuth(3)
        if i % 10 == 5:
            scene.property.SetShade(1 - scene.property.GetShade())  # a refresh now and then
        scene.render(mapper, "budget", rerender=False)  # one frame: every frame is counted
        explored += 1 if mapper.GetLastFrameExplored() else 0
    bound = ((explorer.GetInitialExplorationFrames() + explorer.GetExplorationRate() * frames)
             * (explorer.GetFramesPerExploration() + 1.0) / explorer.GetFramesPerExploration())
    print("budget: %d of %d frames explored (bound %.1f), %d explorations, %d refreshes" % (
        explored, frames, bound, explorer.GetNumberOfExplorations(), explorer.GetNumberOfRefreshes()))
    bvtest.check(0 < explored <= bound, "explored %d frames, bound %.1f" % (explored, bound))


def timer_and_pins():
    blobs = bvscenes.phantom("blobs", dims=(64, 64, 64), blobs=20)
    scene = bvscenes.EqualityScene(blobs, opacity="band", size=(128, 128))
    mapper = auto_mapper(scene)
    model = mapper.GetCostModel()
    model.SetLeapCost(0.5)
    for i in range(10):
        scene.renderer.GetActiveCamera().Azimuth(4)
        scene.render(mapper, "timer")
        timer = mapper.GetFrameTimer()
        if i < 4:
            print("frame %d: GPU %s ms, CPU %s ms (timer queries %s)" % (
                i, ["%.2f" % timer.GetLastGPUTime(p) for p in range(3)],
                ["%.2f" % timer.GetLastCPUTime(p) for p in range(3)],
                "supported" if timer.GetQueriesSupported() else "not supported"))
    timer = mapper.GetFrameTimer()
    print("phases trusted: %s; %d frames completed, %d dropped; %d observations learned" % (
        dict((PHASES[p], bool(timer.GetPhaseTrusted(p))) for p in range(3)),
        timer.GetNumberOfCompletedFrames(), timer.GetNumberOfDroppedFrames(), model.GetNumberOfObservations()))
    bvtest.check(timer.GetNumberOfCompletedFrames() >= 8, "frames did not complete")
    if timer.GetQueriesSupported():
        bvtest.check(timer.GetNumberOfCalibrations(2) >= 1 and timer.GetLastGPUTime(2) > 0,
                     "the ray cast has no timer query result")
    bvtest.check(model.GetNumberOfObservations() >= 5, "learned from %d frames" % model.GetNumberOfObservations())
    bvtest.check(model.GetLeapCostPinned() and model.GetLeapCost() == 0.5,
                 "the pinned leap cost changed: %s" % model.GetLeapCost())
    bvtest.check(mapper.GetLastPredictedFrameTime() > 0 and mapper.GetLastMeasuredFrameTime() > 0,
                 "no prediction or measurement")
    model.UnpinConstants()
    scene.render(mapper, "timer")
    bvtest.check(not model.GetLeapCostPinned(), "unpinned constant still pinned")
    print("learned: leap %.3f, face %.3f, brick %.3f (unshaded samples); sample weight %.2f" % (
        model.GetLeapCost(), model.GetFaceCost(), model.GetBrickCost(), model.GetLearnedSampleWeight()))


def change_costs():
    """What a change of configuration costs beyond the frame after it is
    measured (the change's frame and the next on the calibrating clock) and
    priced into the switch; the frame timer calibrates a frame from its
    middle on."""
    blobs = bvscenes.phantom("blobs", dims=(64, 64, 64), blobs=20)
    scene = bvscenes.EqualityScene(blobs, opacity="band", size=(112, 112))
    mapper = auto_mapper(scene, eager=True)
    mapper.GetCostExplorer().SetFramesPerExploration(2)  # a second frame in the explored one
    model = mapper.GetCostModel()
    costs = []
    for i in range(16):
        scene.renderer.GetActiveCamera().Azimuth(4)
        scene.render(mapper, "change", rerender=False)
        current = mapper.GetConfiguration()
        for c in range(mapper.GetNumberOfConfigurations()):
            cost = mapper.GetConfigurationSwitchCost(c)
            if c == current:
                bvtest.check(cost == 0.0, "the configuration in use costs %s to switch to" % cost)
            elif mapper.GetConfigurationAdmissible(c):
                bvtest.check(cost >= 0.0, "configuration %d's switch costs %s" % (c, cost))
                costs.append(cost)
            else:
                bvtest.check(cost == -1.0, "inadmissible configuration %d's switch costs %s" % (c, cost))
    measured = [model.GetNumberOfChangeMeasurements(k) for k in (model.CHANGE_BRICKS, model.CHANGE_LEAP)]
    explorer = mapper.GetCostExplorer()
    print("changes: %d explorations; measured %d new-brick and %d leap changes: %.2f and %.2f ms; "
          "switch costs up to %.1f ms" % (explorer.GetNumberOfExplorations(), measured[0], measured[1],
                                          model.PredictChange(model.CHANGE_BRICKS, 0),
                                          model.PredictChange(model.CHANGE_LEAP, 0), max(costs or [0])))
    bvtest.check(explorer.GetNumberOfExplorations() >= 2, "the eager policy explored %d times" %
                 explorer.GetNumberOfExplorations())
    bvtest.check(sum(measured) >= 1, "no change's cost was measured in %d explorations" %
                 explorer.GetNumberOfExplorations())
    # The frame timer calibrates the rest of a frame when asked in it.
    timer = brickvertex.vtkBrickFrameTimer()
    timer.BeginFrame(scene.window, False)
    bvtest.check(timer.CalibrateRest(), "CalibrateRest refused between phases")
    timer.BeginPhase(timer.RAY_CAST)
    bvtest.check(not timer.CalibrateRest(), "CalibrateRest accepted within a phase")
    scene.window.Render()
    timer.EndPhase(timer.RAY_CAST)
    timer.EndFrame()
    scene.window.WaitForCompletion()
    timer.BeginFrame(scene.window, False)  # collects the frame before
    bvtest.check(timer.GetNumberOfCompletedFrames() == 1, "the calibrated frame did not complete")
    bvtest.check(timer.GetLastCPUTime(timer.RAY_CAST) > 0.0,
                 "a frame calibrated from its middle has no clock: %s ms" % timer.GetLastCPUTime(timer.RAY_CAST))
    timer.EndFrame()
    timer.ReleaseGraphicsResources(scene.window)


def persistence():
    home = tempfile.mkdtemp(prefix="bv-cost-", dir=bvtest.arguments()[1])
    env = dict(os.environ)
    env["XDG_CACHE_HOME"] = home
    env.pop("BRICKVERTEX_COST_CACHE", None)
    path = os.path.join(home, "brickvertex", "cost-model.json")
    first = run_child("first", env)
    bvtest.check(not first["remembered"] and first["file"] == path and os.path.exists(path),
                 "the first process did not write %s: %s" % (path, first))
    with open(path) as f:
        stored = json.load(f)
    bvtest.check(first["device"] in stored["devices"], "the device's entry is missing")
    second = run_child("second", env)
    bvtest.check(second["remembered"], "the second process did not start from the remembered constants")
    with open(path, "w") as f:
        f.write('{"format": "brickvertex-cost-model", "version": 4, "devices": {"%s": [garbage' % first["device"])
    corrupt = run_child("corrupt", env)
    with open(path) as f:
        rewritten = json.load(f)
    bvtest.check(not corrupt["remembered"] and not corrupt["errors"] and first["device"] in rewritten["devices"],
                 "a corrupt file: %s" % corrupt)
    off_home = tempfile.mkdtemp(prefix="bv-cost-off-", dir=bvtest.arguments()[1])
    env_off = dict(env, XDG_CACHE_HOME=off_home, BRICKVERTEX_COST_CACHE="off")
    off = run_child("off", env_off)
    bvtest.check(not off["remembered"] and not off["file"] and not os.listdir(off_home),
                 "BRICKVERTEX_COST_CACHE=off wrote something: %s" % os.listdir(off_home))
    env_no = dict(env, XDG_CACHE_HOME=off_home)
    env_no.pop("BRICKVERTEX_COST_CACHE", None)
    no = run_child("no-remember", env_no)
    bvtest.check(not os.listdir(off_home), "RememberCostsOff wrote something: %s" % os.listdir(off_home))
    print("remembered per device: first %d observations, second started remembered; corrupt file rewritten; "
          "off and RememberCostsOff wrote nothing (%s)" % (first["observations"], no["observations"]))


if __name__ == "__main__":
    if "--child" in sys.argv:
        child(sys.argv[sys.argv.index("--child") + 1])
        sys.exit(0)
    with bvtest.VTKOutput() as output:
        # The range warning of VTK's own lookup tables is not ours (none here).
        visits()
        refreshes()
        stale_decision()
        budget()
        timer_and_pins()
        change_costs()
    bvtest.check(not output.errors and not output.warnings,
                 "VTK printed:\n%s" % "\n".join(output.errors + output.warnings))
    persistence()
    print("cost learning: all checks passed")

"""pvbatch: "Brick Vertex Volume" renders the image of ParaView's own "Volume"
on a generated volume (Wavelet, 81^3), with the opacity edited between
renders, and skips empty space while doing so:

- the images of both representations are equal (the project's limits) before
  and after an opacity edit, with shading, from two cameras, and with skipping
  switched off;
- the opacity edit re-culls exactly once however many frames follow; camera
  moves, colour edits and interactive frames never re-cull;
- interactive frames (ParaView's InteractiveRender: vtkSmartVolumeMapper's
  AutoAdjustSampleDistances) go through BrickVertex too;
- the GPU memory information properties are the mappers' own counters;
- the last image matches Testing/Data/Baseline/TestBrickVertexRepresentation.png.
"""
import os
import shutil

from paraview.simple import Render

import bvtest
import pvtest

NAME = "TestBrickVertexRepresentation"
pvtest.ensure_plugin()

view, _, display = pvtest.wavelet_scene()

failures = []


def both(name):
    """Images of Volume and Brick Vertex Volume; returns (result, stats)."""
    name = NAME + "-" + name
    result, test, _ = pvtest.against_volume(view, display, name)
    if not result["passed"]:
        failures.append(name)
    return result, pvtest.statistics(display), test


def check_skipping(stats, name):
    print("%-40s %d of %d bricks visible, cull %.2f ms, %d culls" % (
        name, stats["NumberOfVisibleBricks"], stats["NumberOfBricks"], stats["LastCullTime"],
        stats["CullCount"]))
    bvtest.check(stats["SkippingActive"] == 1, "%s: not skipping (%s)" % (name, stats["FallbackReason"]))
    bvtest.check(0 < stats["NumberOfVisibleBricks"] < stats["NumberOfBricks"],
                 "%s: %d of %d bricks visible" % (name, stats["NumberOfVisibleBricks"],
                                                  stats["NumberOfBricks"]))


# 1. First opacity function.
_, stats, _ = both("first")
check_skipping(stats, "first")
# BrickSize 0 (the default) lets the cost model choose among 4, 8, 16, 32.
bvtest.check(stats["BrickSizeInUse"] in (2, 4, 8, 16, 32) and stats["NumberOfPieces"] == 1,
             "unexpected brick size %d / pieces %d" % (stats["BrickSizeInUse"], stats["NumberOfPieces"]))
visible_first = stats["NumberOfVisibleBricks"]
# As a fraction: the automatic brick size may change with the edit.
visible_fraction = stats["NumberOfVisibleBricks"] / float(stats["NumberOfBricks"])
culls = stats["CullCount"]
# The information properties carry the mappers' own GPU memory counters.
smart = pvtest.smart_mapper(display)
counted = (smart.GetGPUMemorySize(), smart.GetBrickGPUMemorySize())
print("GPU memory: %d bytes, %d of them bricks" % (stats["GPUMemorySize"], stats["BrickGPUMemorySize"]))
bvtest.check((stats["GPUMemorySize"], stats["BrickGPUMemorySize"]) == counted and
             0 < counted[1] < counted[0],
             "GPU memory properties %s, the mappers count %s" % (
                 (stats["GPUMemorySize"], stats["BrickGPUMemorySize"]), counted))

# 2. Camera moves: frames, never a cull.
mapper = pvtest.smart_mapper(display)
for azimuth in (20.0, 45.0, 70.0):
    position, focal = pvtest.CAMERA_FIRST
    pvtest.camera(view, (position[0], position[1] + azimuth, position[2] - azimuth), focal)
    Render(view)
bvtest.check(mapper.GetCullCount() == culls,
             "camera moves re-culled: %d culls, expected %d" % (mapper.GetCullCount(), culls))

# 3. Opacity edit: exactly one cull, however many frames follow.
pvtest.set_opacity("RTData", pvtest.OPACITY_EDITED)
for _ in range(3):
    Render(view)
bvtest.check(mapper.GetCullCount() == culls + 1,
             "the opacity edit culled %d times, expected once" % (mapper.GetCullCount() - culls))
_, stats, _ = both("opacity-edited")
check_skipping(stats, "opacity-edited")
bvtest.check(stats["NumberOfVisibleBricks"] / float(stats["NumberOfBricks"]) < visible_fraction,
             "a narrower opacity range left %d of %d bricks visible (before: %d, %.3f)" % (
                 stats["NumberOfVisibleBricks"], stats["NumberOfBricks"], visible_first,
                 visible_fraction))
culls = stats["CullCount"]

# 4. A colour edit changes the image, not the cull.
pvtest.set_colors("RTData", pvtest.COLORS_EDITED)
Render(view)
bvtest.check(mapper.GetCullCount() == culls, "a colour edit re-culled")

# 5. Interactive frames go through BrickVertex (AutoAdjustSampleDistances on,
#    still skipping), and cull nothing.
view.SMProxy.InteractiveRender()
gpu = mapper.GetLastUsedBrickVertexMapper()
bvtest.check(gpu is not None, "the interactive frame did not use a BrickVertex mapper: %s" %
             mapper.GetFallbackReason())
bvtest.check(gpu.GetAutoAdjustSampleDistances() == 1,
             "the interactive frame was not an interactive frame for vtkSmartVolumeMapper")
bvtest.check(mapper.GetSkippingActive(), "interactive frame without skipping: %s" %
             mapper.GetFallbackReason())
bvtest.check(mapper.GetCullCount() == culls, "an interactive frame re-culled")
Render(view)
bvtest.check(gpu.GetAutoAdjustSampleDistances() == 0, "the still frame kept AutoAdjustSampleDistances")

# 6. Another camera, shading off (the scene of the baseline and of the MPI
#    test: COLORS_EDITED, OPACITY_EDITED, CAMERA_SECOND, unit distance 3).
display.Shade = 0
pvtest.camera(view, *pvtest.CAMERA_SECOND)
_, stats, last = both("second-camera")
check_skipping(stats, "second-camera")

# 7. Skipping off: ParaView's image, and the mapper says why it did not skip.
display.EmptySpaceSkipping = 0
result, stats, _ = both("skipping-off")
bvtest.check(stats["SkippingActive"] == 0 and "off" in stats["FallbackReason"],
             "skipping off, yet SkippingActive=%d reason=%r" % (stats["SkippingActive"],
                                                                stats["FallbackReason"]))
display.EmptySpaceSkipping = 1

bvtest.check(not failures, "Brick Vertex Volume differs from Volume: %s" % ", ".join(failures))

# 8. Baseline (created on purpose with BRICKVERTEX_UPDATE_BASELINES=1).
baseline, _ = bvtest.arguments()
if baseline:
    if os.environ.get("BRICKVERTEX_UPDATE_BASELINES") == "1":
        shutil.copyfile(last, baseline)
        print("baseline updated: %s" % baseline)
    else:
        bvtest.check(os.path.exists(baseline), "baseline %s is missing (create it with "
                     "BRICKVERTEX_UPDATE_BASELINES=1, see README)" % baseline)
        result = pvtest.compare(last, baseline, NAME + ".baseline")
        bvtest.check(result["passed"], "the image does not match %s" % baseline)
print("passed")

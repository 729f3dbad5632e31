"""mpiexec -n 2 pvbatch: "Brick Vertex Volume" on ParaView's distributed
engine (IceT, ordered compositing for volumes). Each rank bricks and renders
its own piece of the Wavelet; the composited image equals ParaView's own
"Volume" at 2 ranks (the project's limits), before and after an opacity edit.

ParaView's own Volume differs between 1 and 2 ranks (each piece restarts its
sample lattice), so against the 1-rank baseline of the same scene
(TestBrickVertexRepresentation.png, BRICKVERTEX_MPI_BASELINE) Brick Vertex
Volume at 2 ranks is only required to stay within the difference ParaView's
Volume itself shows."""
import os

from paraview.modules.vtkRemotingCore import vtkProcessModule
from paraview.simple import Render

import bvtest
import pvtest

NAME = "TestBrickVertexRepresentationMPI"
ranks = vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
bvtest.check(ranks == 2, "run with mpiexec -n 2 (got %d rank(s))" % ranks)
pvtest.ensure_plugin()

view, _, display = pvtest.wavelet_scene()

failures = []


def both(name):
    name = NAME + "-" + name
    result, test, reference = pvtest.against_volume(view, display, name)
    if not result["passed"]:
        failures.append(name)
    stats = pvtest.statistics(display)
    print("%-40s %d of %d bricks visible over %d pieces (%d skipping), cull %.2f ms" % (
        name, stats["NumberOfVisibleBricks"], stats["NumberOfBricks"], stats["NumberOfPieces"],
        stats["SkippingActive"], stats["LastCullTime"]))
    bvtest.check(stats["NumberOfPieces"] == 2, "%d pieces rendered, expected 2" % stats["NumberOfPieces"])
    bvtest.check(stats["SkippingActive"] == 1, "%s: not every rank skipped (%s)" % (
        name, stats["FallbackReason"]))
    bvtest.check(0 < stats["NumberOfVisibleBricks"] < stats["NumberOfBricks"],
                 "%s: %d of %d bricks visible" % (name, stats["NumberOfVisibleBricks"],
                                                  stats["NumberOfBricks"]))
    return reference, test, stats


both("first")
# Each rank bricks its own piece: this rank's mapper holds part of the bricks.
mapper = pvtest.smart_mapper(display)
local = mapper.GetNumberOfBricks()
stats = pvtest.statistics(display)
bvtest.check(0 < local < stats["NumberOfBricks"],
             "rank 0 holds %d of %d bricks: not its own piece" % (local, stats["NumberOfBricks"]))
image = mapper.GetBrickVertexMapper().GetInput()
print("rank 0: piece of %s points, %d of %d bricks" % (image.GetDimensions(), local,
                                                      stats["NumberOfBricks"]))

# Opacity edit: one cull per piece, not one per frame.
culls = stats["CullCount"]
pvtest.set_opacity("RTData", pvtest.OPACITY_EDITED)
for _ in range(2):
    Render(view)
stats = pvtest.statistics(display)
bvtest.check(stats["CullCount"] == culls + 1,
             "the opacity edit culled %d times per piece" % (stats["CullCount"] - culls))
both("opacity-edited")

# The baseline's scene (see TestBrickVertexRepresentation.py).
pvtest.set_colors("RTData", pvtest.COLORS_EDITED)
display.Shade = 0
pvtest.camera(view, *pvtest.CAMERA_SECOND)
volume_png, brick_png, _ = both("second-camera")

baseline = os.environ.get("BRICKVERTEX_MPI_BASELINE")
if baseline and os.path.exists(baseline):
    paraview = bvtest.compare(volume_png, baseline)
    ours = bvtest.compare(brick_png, baseline)
    # Informative: these two differ by design (ParaView's own 1- vs 2-rank margin).
    for label, result in (("Volume", paraview), ("Brick Vertex Volume", ours)):
        print("2 ranks vs the 1-rank baseline, %-20s max %d/255, %.3f%% identical, PSNR %.1f dB" % (
            label + ":", result["max_difference"], 100.0 * result["identical_fraction"],
            result["psnr"]))
    bvtest.check(ours["max_difference"] <= paraview["max_difference"] and
                 ours["psnr"] >= paraview["psnr"] - 0.5,
                 "Brick Vertex Volume departs from the 1-rank image more than ParaView's Volume")

bvtest.check(not failures, "Brick Vertex Volume differs from Volume at 2 ranks: %s" % ", ".join(failures))
print("passed")

"""pvbatch on a real scan from ../shared/data (skipped when absent, a failure
under BRICKVERTEX_REQUIRE_DATA=1): the very sparse CT angiogram ct_avm.vti
(256x242x154 uint8, anisotropic spacing) read with ParaView's XML image
reader, shown as "Brick Vertex Volume" and as ParaView's "Volume", with the
opacity edited between renders. The images are equal (the project's
limits), the representation skips empty bricks and re-culls once per edit."""
from paraview.simple import Render, XMLImageDataReader

import bvtest
import pvtest

NAME = "TestBrickVertexRepresentationRealData"
path = bvtest.shared_data("ct_avm.vti")
pvtest.ensure_plugin()

view = pvtest.make_view((256, 256))
reader = XMLImageDataReader(FileName=[path])
reader.PointArrayStatus = ["density"]
reader.UpdatePipeline()
display = pvtest.show_volume(reader, view, "density", representation="Volume")
pvtest.set_colors("density", [(0.0, 0.0, 0.0, 0.0), (90.0, 0.55, 0.55, 0.6), (180.0, 1.0, 0.7, 0.3),
                              (255.0, 1.0, 1.0, 0.9)])
bounds = reader.GetDataInformation().GetBounds()
centre = [(bounds[2 * i] + bounds[2 * i + 1]) / 2.0 for i in range(3)]
size = [bounds[2 * i + 1] - bounds[2 * i] for i in range(3)]
pvtest.camera(view, [centre[0], centre[1] - 2.2 * size[1], centre[2] + 0.2 * size[2]], centre, angle=40.0)

OPACITIES = [
    ("vessels", [(0.0, 0.0), (90.0, 0.0), (140.0, 0.3), (255.0, 0.8)]),
    ("dense", [(0.0, 0.0), (150.0, 0.0), (200.0, 0.5), (255.0, 0.9)]),
]
failures = []
culls = None
for name, points in OPACITIES:
    pvtest.set_opacity("density", points)
    display.SetRepresentationType(pvtest.REPRESENTATION)
    for _ in range(2):
        Render(view)  # frames after the edit: one cull, not one per frame
    test = pvtest.screenshot(view, "%s-%s.brickvertex" % (NAME, name))
    stats = pvtest.statistics(display)
    display.SetRepresentationType("Volume")
    reference = pvtest.screenshot(view, "%s-%s.volume" % (NAME, name))
    result = pvtest.compare(test, reference, "%s-%s" % (NAME, name))
    if not result["passed"]:
        failures.append(name)
    print("%-40s %d of %d bricks visible, cull %.2f ms, %d culls" % (
        "", stats["NumberOfVisibleBricks"], stats["NumberOfBricks"], stats["LastCullTime"],
        stats["CullCount"]))
    bvtest.check(stats["SkippingActive"] == 1, "%s: not skipping (%s)" % (name, stats["FallbackReason"]))
    bvtest.check(0 < stats["NumberOfVisibleBricks"] < stats["NumberOfBricks"],
                 "%s: %d of %d bricks visible" % (name, stats["NumberOfVisibleBricks"],
                                                  stats["NumberOfBricks"]))
    if culls is not None:
        bvtest.check(stats["CullCount"] == culls + 1, "the opacity edit culled %d times" % (
            stats["CullCount"] - culls))
    culls = stats["CullCount"]
bvtest.check(not failures, "Brick Vertex Volume differs from Volume on ct_avm: %s" % ", ".join(failures))
print("passed")

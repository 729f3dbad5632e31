"""The client of TestBrickVertexClientServer.py (pvpython --url=cs://...).

- LoadPlugin(path, remote=True) and LoadPlugin(path, remote=False): the
  plugin is required on both sides (rendering on the server, the proxy
  definitions and the proxy class on the client);
- "Brick Vertex Volume" renders on the server: the image the client receives
  equals ParaView's "Volume";
- the information properties, read from the client, hold the server's
  statistics (bricks, visible bricks, last cull time), gathered over its ranks
  (one piece each), while the client's own representation object holds no
  piece of the volume.
"""
import os

from paraview import servermanager
from paraview.simple import LoadPlugin, Render, Wavelet

import bvtest
import pvtest

NAME = "TestBrickVertexClientServer"
pvtest.connect_from_url()
bvtest.check(servermanager.ActiveConnection and servermanager.ActiveConnection.IsRemote(),
             "not connected to a server")
path = os.environ["BRICKVERTEX_PLUGIN"]
LoadPlugin(path, remote=True, ns=globals())
LoadPlugin(path, remote=False, ns=globals())
for remote in (True, False):
    info = pvtest.plugin_information(remote=remote)
    bvtest.check(info and info["loaded"], "plugin not loaded on the %s" % ("server" if remote else "client"))
    print("%s: %s %s loaded" % ("server" if remote else "client", info["name"], info["version"]))

view = pvtest.make_view((200, 200))
source = Wavelet(WholeExtent=[-30, 30, -30, 30, -30, 30])
display = pvtest.show_volume(source, view, "RTData", representation="Volume")
pvtest.set_colors("RTData", pvtest.COLORS)
pvtest.set_opacity("RTData", pvtest.OPACITY_FIRST)
pvtest.camera(view, (110.0, -85.0, 90.0), (0.0, 0.0, 0.0))
reference = pvtest.screenshot(view, NAME + ".volume")
display.SetRepresentationType(pvtest.REPRESENTATION)
display.BrickSize = 6
test = pvtest.screenshot(view, NAME + ".brickvertex")
result = pvtest.compare(test, reference, NAME)

stats = pvtest.statistics(display)
print("read from the client: %s" % stats)
ranks = int(os.environ.get("BRICKVERTEX_SERVER_RANKS", "1"))
bvtest.check(stats["NumberOfPieces"] == ranks, "the server reports %d pieces, expected %d" % (
    stats["NumberOfPieces"], ranks))
bvtest.check(stats["BrickSizeInUse"] == 6, "the server bricks with %d, expected 6" % stats["BrickSizeInUse"])
bvtest.check(stats["NumberOfBricks"] == 10 * 10 * 10, "%d bricks, expected 1000" % stats["NumberOfBricks"])
bvtest.check(0 < stats["NumberOfVisibleBricks"] < stats["NumberOfBricks"],
             "%d of %d bricks visible" % (stats["NumberOfVisibleBricks"], stats["NumberOfBricks"]))
bvtest.check(0 < stats["BrickGPUMemorySize"] < stats["GPUMemorySize"],
             "the server's GPU memory: %d bytes, %d of them bricks" % (stats["GPUMemorySize"],
                                                                     stats["BrickGPUMemorySize"]))
bvtest.check(stats["SkippingActive"] == 1 and stats["LastCullTime"] > 0.0,
             "skipping %d, cull time %g (%s)" % (stats["SkippingActive"], stats["LastCullTime"],
                                                 stats["FallbackReason"]))

# The client's own representation object has no data: what a plain
# information property would have read.
import brickvertex  # noqa: E402,F401  (wraps the mapper class)
local = display.GetClientSideObject().GetActiveRepresentation().GetActor().GetMapper()
print("client-side mapper: %s, %d bricks" % (local.GetClassName(), local.GetNumberOfBricks()))
bvtest.check(local.GetNumberOfBricks() == 0, "the client's mapper holds bricks")

# An opacity edit, read back from the client: one more cull on the server.
culls = stats["CullCount"]
pvtest.set_opacity("RTData", pvtest.OPACITY_EDITED)
Render(view)
Render(view)
stats = pvtest.statistics(display)
bvtest.check(stats["CullCount"] == culls + 1, "%d culls after one opacity edit" % (stats["CullCount"] - culls))
bvtest.check(result["passed"], "Brick Vertex Volume differs from Volume in client-server mode")
print("passed")

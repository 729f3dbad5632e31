"""pvbatch loads the BrickVertex plugin with LoadPlugin(path); ParaView's
plugin manager (what Tools > Manage Plugins shows) then lists it as loaded,
with its name, version and description, required on client and server; and
image data gains the representation type "Brick Vertex Volume"."""
import os

from paraview.simple import LoadPlugin, Show, Wavelet

import bvtest
import pvtest

path = os.environ["BRICKVERTEX_PLUGIN"]
LoadPlugin(path, remote=False, ns=globals())

info = pvtest.plugin_information()
bvtest.check(info is not None, "BrickVertex is not in the plugin manager's list")
print("plugin %(name)s %(version)s loaded=%(loaded)s from %(file)s" % info)
print("description: %(description)s" % info)
bvtest.check(info["loaded"], "BrickVertex is listed but not loaded")
bvtest.check(info["version"] and info["version"][0].isdigit(), "no version: %r" % info["version"])
bvtest.check("Brick Vertex Volume" in (info["description"] or ""),
             "the description does not name the representation: %r" % info["description"])
bvtest.check(info["required_on_server"] and info["required_on_client"],
             "the plugin must be required on client and server")
bvtest.check(os.path.realpath(info["file"]) == os.path.realpath(path),
             "loaded from %s, not %s" % (info["file"], path))

display = Show(Wavelet())
types = display.GetProperty("Representation").Available
bvtest.check(pvtest.REPRESENTATION in types and "Volume" in types,
             "representation types of image data: %s" % types)
print("passed")

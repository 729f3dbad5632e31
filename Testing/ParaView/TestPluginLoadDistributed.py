"""LoadDistributedPlugin('BrickVertex') finds the plugin by name through its
plugins XML (brickvertex.plugins.xml, written by the build from
PLUGINS_FILE_NAME). Run with PV_PLUGIN_PATH and PV_PLUGIN_CONFIG_FILE empty,
so that nothing loads it at start-up. The XML is registered the way ParaView
registers its own distributed plugins (listed, not loaded: what Tools >
Manage Plugins shows as available), then LoadDistributedPlugin loads it."""
import os

from paraview.modules.vtkRemotingCore import vtkPVPluginTracker
from paraview.simple import LoadDistributedPlugin, Show, Wavelet

import bvtest
import pvtest

for variable in ("PV_PLUGIN_PATH", "PV_PLUGIN_CONFIG_FILE"):
    bvtest.check(not os.environ.get(variable), "%s must be empty for this test" % variable)
bvtest.check(pvtest.plugin_information() is None, "BrickVertex is known before its XML is read")

xml = os.path.join(os.environ["BRICKVERTEX_BINARY_DIR"], "lib", "paraview-plugins",
                   "brickvertex.plugins.xml")
bvtest.check(os.path.exists(xml), "the build wrote no plugins XML at %s" % xml)
print(open(xml).read().strip())
vtkPVPluginTracker.GetInstance().LoadPluginConfigurationXML(xml, False)

info = pvtest.plugin_information()
bvtest.check(info is not None, "the plugins XML did not make BrickVertex available")
bvtest.check(not info["loaded"], "reading the plugins XML loaded BrickVertex (auto_load should be 0)")
print("available: %(name)s at %(file)s" % info)
types = Show(Wavelet()).GetProperty("Representation").Available
bvtest.check(pvtest.REPRESENTATION not in types, "representation present before loading")

LoadDistributedPlugin(pvtest.PLUGIN, remote=False, ns=globals())
info = pvtest.plugin_information()
bvtest.check(info and info["loaded"], "LoadDistributedPlugin did not load BrickVertex")
print("loaded: %(name)s %(version)s" % info)
types = Show(Wavelet()).GetProperty("Representation").Available
bvtest.check(pvtest.REPRESENTATION in types, "representation types after loading: %s" % types)
print("passed")

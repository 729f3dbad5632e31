"""pvbatch loads the BrickVertex plugin with LoadPlugin(path), and ParaView's
plugin manager then lists it as loaded, with its version."""
import os
import sys

from paraview.simple import LoadPlugin
from paraview import servermanager

path = os.environ["BRICKVERTEX_PLUGIN"]
LoadPlugin(path, remote=False, ns=globals())

plugins = servermanager.vtkSMProxyManager.GetProxyManager().GetPluginManager()
info = plugins.GetLocalInformation()
found = None
for i in range(info.GetNumberOfPlugins()):
    if info.GetPluginName(i) == "BrickVertex":
        found = i
if found is None:
    print("ERROR: BrickVertex is not in the plugin manager's list")
    sys.exit(1)
print("plugin %s %s loaded=%s from %s" % (info.GetPluginName(found), info.GetPluginVersion(found),
                                          info.GetPluginLoaded(found), info.GetPluginFileName(found)))
if not info.GetPluginLoaded(found):
    print("ERROR: BrickVertex is listed but not loaded")
    sys.exit(1)

"""ParaView loads the plugin at start-up, without a LoadPlugin call, when it
is on PV_PLUGIN_PATH (a folder of plugins) or listed in a plugins XML named
by PV_PLUGIN_CONFIG_FILE (ParaView 5.11 loads every plugin such a file
lists). Registered twice, once with each variable (the other empty).
(Loading it again would be an error: ParaView 5.11 reports "Plugin load
failed" for a plugin it has already loaded.)"""
import os

from paraview.simple import Show, Wavelet

import bvtest
import pvtest

path, config = os.environ.get("PV_PLUGIN_PATH", ""), os.environ.get("PV_PLUGIN_CONFIG_FILE", "")
bvtest.check(bool(path) != bool(config), "set exactly one of PV_PLUGIN_PATH and PV_PLUGIN_CONFIG_FILE")
if path:
    bvtest.check(os.path.exists(os.path.join(path, "BrickVertex.so")),
                 "PV_PLUGIN_PATH=%r does not hold BrickVertex.so" % path)
else:
    bvtest.check(os.path.exists(config), "PV_PLUGIN_CONFIG_FILE=%r does not exist" % config)
info = pvtest.plugin_information()
bvtest.check(info and info["loaded"], "BrickVertex was not loaded at start-up: %s" % info)
print("auto-loaded through %s from %s" % ("PV_PLUGIN_PATH" if path else "PV_PLUGIN_CONFIG_FILE",
                                          info["file"]))
types = Show(Wavelet()).GetProperty("Representation").Available
bvtest.check(pvtest.REPRESENTATION in types, "representation types: %s" % types)
print("passed")

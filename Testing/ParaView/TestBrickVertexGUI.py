"""The ParaView GUI (`paraview` under Xvfb) with the plugin, twice:

1. auto-loaded through PV_PLUGIN_PATH (how ./run and most users load it);
2. nothing auto-loaded, then loaded the way Tools > Manage Plugins does it
   (the plugins XML makes it available, "Load Selected" loads it).

Each run executes TestBrickVertexGUIScript.py inside the GUI (--script, then
--exit): it creates a "Brick Vertex Volume" representation, renders it,
compares it with ParaView's "Volume" and writes a marker (JSON) with the
skipping state, which this driver checks. A smoke test that fails if the
plugin breaks the GUI or never engages. Run with /usr/bin/python3."""
import json
import os
import subprocess
import sys

import bvtest

HERE = os.path.dirname(os.path.abspath(__file__))
_, temp = bvtest.arguments()


def run_gui(mode):
    marker = os.path.join(temp, "TestBrickVertexGUI-%s.json" % mode)
    if os.path.exists(marker):
        os.remove(marker)
    env = dict(os.environ, BRICKVERTEX_GUI_MODE=mode, BRICKVERTEX_GUI_MARKER=marker,
               BRICKVERTEX_GUI_TEMP=temp)
    if mode == "manage-plugins":
        env["PV_PLUGIN_PATH"] = ""
        env["PV_PLUGIN_CONFIG_FILE"] = ""
    command = ["paraview", "--dr", "--script=%s" % os.path.join(HERE, "TestBrickVertexGUIScript.py"),
               "--exit"]
    try:
        out = subprocess.run(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             text=True, timeout=180)
    except subprocess.TimeoutExpired as e:
        bvtest.fail("%s: the GUI did not exit within 180 s:\n%s" % (mode, e.output))
    print("--- paraview (%s) exited with %d" % (mode, out.returncode))
    print(out.stdout.strip())
    bvtest.check(out.returncode == 0, "%s: paraview exited with %d" % (mode, out.returncode))
    bvtest.check(os.path.exists(marker), "%s: the GUI script wrote no marker" % mode)
    with open(marker) as f:
        state = json.load(f)
    print("marker: %s" % json.dumps(state, sort_keys=True))
    bvtest.check(not state.get("errors"), "%s: %s" % (mode, state.get("errors")))
    bvtest.check(state["plugin_loaded"], "%s: the plugin is not loaded in the GUI" % mode)
    bvtest.check(state["representation"] == "Brick Vertex Volume",
                 "%s: the representation is %r" % (mode, state["representation"]))
    bvtest.check(state["skipping_active"] == 1, "%s: not skipping in the GUI (%s)" % (
        mode, state["fallback_reason"]))
    bvtest.check(0 < state["visible_bricks"] < state["bricks"],
                 "%s: %d of %d bricks visible" % (mode, state["visible_bricks"], state["bricks"]))
    bvtest.check(state["image_equal"], "%s: the GUI's image differs from Volume's" % mode)
    bvtest.check(state["panel_groups_ok"], "%s: properties panel groups: %s" % (mode, state["panel_groups"]))
    return state


run_gui("auto-load")
run_gui("manage-plugins")
print("passed")

"""Runs inside the ParaView GUI (paraview --script=... --exit), driven by
TestBrickVertexGUI.py, which reads the marker this writes."""
import json
import os
import sys
import traceback

from paraview import servermanager
from paraview.modules.vtkRemotingCore import vtkPVPluginTracker
from paraview.simple import GetActiveViewOrCreate, GetLayout, Render, Wavelet

import bvtest
import pvtest

mode = os.environ["BRICKVERTEX_GUI_MODE"]
state = {"mode": mode, "errors": []}


def panel_groups(display):
    """For the properties the Volume panel shows: the label of the group the
    properties panel uses for each (the last group holding it) and whether
    that group's visibility decorator names "Brick Vertex Volume"."""
    proxy = display.SMProxy
    groups = {}
    for i in range(proxy.GetNumberOfPropertyGroups()):
        group = proxy.GetPropertyGroup(i)
        for j in range(group.GetNumberOfProperties()):
            groups[group.GetProperty(j).GetXMLName()] = group  # last one wins, as in the panel
    result = {}
    for name in ("ScalarOpacityFunction", "Shade", "ScalarOpacityUnitDistance", "BlendMode",
                 "UseCropping", "CroppingOrigin", "BrickSize", "EmptySpaceSkipping"):
        group = groups.get(display.GetProperty(name).SMProperty.GetXMLName())
        hints = group.GetHints() if group else None
        result[name] = (group.GetXMLLabel() if group else None,
                        "Brick Vertex Volume" in _values(hints) if hints else False)
    return result


def _values(element):
    values = []
    if element is None:
        return values
    value = element.GetAttribute("value")
    if value:
        values.append(value)
    for i in range(element.GetNumberOfNestedElements()):
        values += _values(element.GetNestedElement(i))
    return values


try:
    if mode == "manage-plugins":
        # Tools > Manage Plugins lists the plugins ParaView knows from the
        # plugins XML files; "Load Selected" loads one with the plugin manager.
        state["loaded_at_start"] = bool((pvtest.plugin_information() or {}).get("loaded"))
        xml = os.path.join(os.environ["BRICKVERTEX_BINARY_DIR"], "lib", "paraview-plugins",
                           "brickvertex.plugins.xml")
        vtkPVPluginTracker.GetInstance().LoadPluginConfigurationXML(xml, False)
        listed = pvtest.plugin_information()
        state["listed"] = bool(listed)
        manager = servermanager.vtkSMProxyManager.GetProxyManager().GetPluginManager()
        manager.LoadLocalPlugin(listed["file"])
        if state["loaded_at_start"]:
            state["errors"].append("the plugin was loaded before Manage Plugins loaded it")
    info = pvtest.plugin_information() or {}
    state["plugin_loaded"] = bool(info.get("loaded"))
    state["plugin"] = {k: info.get(k) for k in ("name", "version", "description")}

    view = GetActiveViewOrCreate("RenderView")
    GetLayout(view).PreviewMode = [300, 240]  # View > Preview: a small view, as in every test
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    source = Wavelet(WholeExtent=[-25, 25, -25, 25, -25, 25])
    display = pvtest.show_volume(source, view, "RTData")
    pvtest.set_opacity("RTData", [(37.0, 0.0), (180.0, 0.0), (277.0, 0.8)])
    pvtest.camera(view, (95.0, -70.0, 60.0), (0.0, 0.0, 0.0))
    Render(view)
    stats = pvtest.statistics(display)
    state["representation"] = display.GetProperty("Representation").GetData()
    state["skipping_active"] = stats["SkippingActive"]
    state["fallback_reason"] = stats["FallbackReason"]
    state["bricks"] = stats["NumberOfBricks"]
    state["visible_bricks"] = stats["NumberOfVisibleBricks"]
    state["last_cull_time_ms"] = stats["LastCullTime"]

    sys.argv += ["-T", os.environ["BRICKVERTEX_GUI_TEMP"]]  # bvtest's temporary folder
    state["view_size"] = list(view.ViewSize)
    test = pvtest.screenshot(view, "TestBrickVertexGUI-%s.brickvertex" % mode, (200, 200))
    display.SetRepresentationType("Volume")
    reference = pvtest.screenshot(view, "TestBrickVertexGUI-%s.volume" % mode, (200, 200))
    display.SetRepresentationType(pvtest.REPRESENTATION)
    Render(view)
    result = pvtest.compare(test, reference, "TestBrickVertexGUI-%s" % mode)
    state["image_equal"] = bool(result["passed"])
    state["image"] = bvtest.summary(result)

    groups = panel_groups(display)
    state["panel_groups"] = groups
    state["panel_groups_ok"] = all(ok for ok in (v[1] for v in groups.values()))
except Exception:
    state["errors"].append(traceback.format_exc())
with open(os.environ["BRICKVERTEX_GUI_MARKER"], "w") as f:
    json.dump(state, f, indent=1, sort_keys=True)

"""Helpers for BrickVertex's ParaView tests (pvbatch, pvpython, paraview).

Image comparison, skipping and failing go through Testing/Python/bvtest.py
(the project's single image comparison, bv-image-compare). On top of it:

- the plugin loaded (it normally is already: ctest and ./run put it on
  PV_PLUGIN_PATH, which ParaView loads at start-up);
- a render view of fixed size on a black background, without orientation
  axes, so that images compare pixel by pixel;
- the test scene: a volume shown as "Volume" or "Brick Vertex Volume" with a
  colour map and an opacity function that makes part of it transparent;
- the representation's BrickVertex statistics, gathered over all ranks.
"""
import os

from paraview import servermanager
from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction,
                             GetOpacityTransferFunction, LoadPlugin, SaveScreenshot, Show,
                             Wavelet)

import bvtest

PLUGIN = "BrickVertex"
REPRESENTATION = "Brick Vertex Volume"
STATISTICS = ("NumberOfBricks", "NumberOfVisibleBricks", "LastCullTime", "CullCount",
              "BrickSizeInUse", "SkippingActive", "NumberOfPieces", "FallbackReason",
              "GPUMemorySize", "BrickGPUMemorySize")


# The generated test scene (shared by the serial and the MPI tests): ParaView's
# Wavelet (parallel-aware: each rank produces its own piece), 81^3 points,
# RTData in about [37, 277]; a colour map; two opacity functions that leave
# the outer bricks transparent; two cameras.
WAVELET_EXTENT = [-40, 40, -40, 40, -40, 40]
COLORS = [(37.0, 0.1, 0.1, 0.4), (150.0, 0.2, 0.6, 0.9), (200.0, 1.0, 0.8, 0.3), (277.0, 1.0, 1.0, 0.9)]
COLORS_EDITED = [(37.0, 0.0, 0.1, 0.3), (150.0, 0.3, 0.5, 0.9), (220.0, 1.0, 0.6, 0.2),
                 (277.0, 1.0, 1.0, 1.0)]
OPACITY_FIRST = [(37.0, 0.0), (175.0, 0.0), (210.0, 0.15), (277.0, 0.8)]
OPACITY_EDITED = [(37.0, 0.0), (215.0, 0.0), (240.0, 0.3), (277.0, 0.9)]
CAMERA_FIRST = ((150.0, -115.0, 120.0), (0.0, 0.0, 0.0))
CAMERA_SECOND = ((-45.0, -125.0, 30.0), (0.0, 0.0, 5.0))


def plugin_information(remote=False):
    """(name, loaded, version, description, file) of the plugin as ParaView's
    plugin manager lists it, or None."""
    manager = servermanager.vtkSMProxyManager.GetProxyManager().GetPluginManager()
    info = (manager.GetRemoteInformation(servermanager.ActiveConnection.Session) if remote
            else manager.GetLocalInformation())
    for i in range(info.GetNumberOfPlugins()):
        if info.GetPluginName(i) == PLUGIN:
            return dict(name=info.GetPluginName(i), loaded=bool(info.GetPluginLoaded(i)),
                        version=info.GetPluginVersion(i), description=info.GetDescription(i),
                        file=info.GetPluginFileName(i),
                        required_on_server=bool(info.GetRequiredOnServer(i)),
                        required_on_client=bool(info.GetRequiredOnClient(i)))
    return None


def ensure_plugin():
    """Load the plugin from BRICKVERTEX_PLUGIN unless already loaded."""
    info = plugin_information()
    if not (info and info["loaded"]):
        LoadPlugin(os.environ["BRICKVERTEX_PLUGIN"], remote=False, ns=globals())
        info = plugin_information()
    bvtest.check(info and info["loaded"], "the BrickVertex plugin is not loaded")
    return info


def make_view(size=(256, 256)):
    view = CreateView("RenderView")
    view.ViewSize = list(size)
    view.OrientationAxesVisibility = 0
    if view.GetProperty("UseColorPaletteForBackground") is not None:
        view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    return view


def set_opacity(array, points):
    """Opacity function of `array`: [(value, opacity), ...]."""
    pwf = GetOpacityTransferFunction(array)
    flat = []
    for value, alpha in points:
        flat += [value, alpha, 0.5, 0.0]
    pwf.Points = flat
    return pwf


def set_colors(array, points):
    """Colour map of `array`: [(value, r, g, b), ...], no automatic rescale."""
    lut = GetColorTransferFunction(array)
    if lut.GetProperty("AutomaticRescaleRangeMode") is not None:
        lut.AutomaticRescaleRangeMode = "Never"
    flat = []
    for point in points:
        flat += list(point)
    lut.RGBPoints = flat
    return lut


def show_volume(source, view, array, representation=REPRESENTATION):
    """Show `source` in `view` as a volume coloured by point array `array`.
    ParaView picks a colour array by itself only for its own Volume/Slice
    types, so colour first, then switch the representation type."""
    display = Show(source, view)
    ColorBy(display, ("POINTS", array))
    display.SetRepresentationType(representation)
    return display


def wavelet_scene(size=(256, 256)):
    """The generated test scene: a Wavelet (WAVELET_EXTENT) shown as ParaView's
    Volume with COLORS, OPACITY_FIRST, shading, unit distance 3 and
    CAMERA_FIRST. Returns (view, source, display)."""
    view = make_view(size)
    source = Wavelet(WholeExtent=WAVELET_EXTENT)
    display = show_volume(source, view, "RTData", representation="Volume")
    set_colors("RTData", COLORS)
    set_opacity("RTData", OPACITY_FIRST)
    display.Shade = 1
    display.ScalarOpacityUnitDistance = 3.0
    camera(view, *CAMERA_FIRST)
    return view, source, display


def camera(view, position, focal, up=(0, 0, 1), angle=30.0):
    view.CameraPosition = list(position)
    view.CameraFocalPoint = list(focal)
    view.CameraViewUp = list(up)
    view.CameraViewAngle = angle
    view.CameraParallelProjection = 0


def screenshot(view, name, resolution=None):
    """Still render of `view` (at `resolution`, default the view's size),
    written to the test's temporary folder."""
    path = bvtest.temp_path(name + ".png")
    SaveScreenshot(path, view, ImageResolution=list(resolution or view.ViewSize),
                   TransparentBackground=0)
    return path


def compare(test_png, reference_png, name, min_covered=1):
    result = bvtest.compare(test_png, reference_png, bvtest.temp_path(name + ".diff.png"),
                            min_covered=min_covered)
    print("%-40s %s" % (name, bvtest.summary(result)))
    return result


def against_volume(view, display, name, min_covered=1):
    """Screenshots of `display` as ParaView's "Volume", then as "Brick Vertex
    Volume" (left so), compared. Returns (comparison, Brick Vertex png,
    Volume png)."""
    display.SetRepresentationType("Volume")
    reference = screenshot(view, name + ".volume")
    display.SetRepresentationType(REPRESENTATION)
    test = screenshot(view, name + ".brickvertex")
    return compare(test, reference, name, min_covered=min_covered), test, reference


def statistics(display):
    """The representation's BrickVertex statistics (information properties,
    gathered over every rank that holds a piece)."""
    display.UpdatePropertyInformation()
    return dict((name, display.GetPropertyValue(name)) for name in STATISTICS)


def active_vtk_representation(display):
    """The active representation's VTK object in this process (pvbatch, or
    the built-in session)."""
    return display.GetClientSideObject().GetActiveRepresentation()


def smart_mapper(display):
    """This process's vtkBrickVertexSmartVolumeMapper of a "Brick Vertex
    Volume" display (Python-wrapped: `import brickvertex` first)."""
    import brickvertex  # noqa: F401  (wraps the mapper classes)
    mapper = active_vtk_representation(display).GetActor().GetMapper()
    bvtest.check(mapper is not None and mapper.IsA("vtkBrickVertexSmartVolumeMapper"),
                 "the active representation's mapper is %s, not the BrickVertex front" % (
                     mapper.GetClassName() if mapper else None))
    return mapper


def _plain(value):
    """A property value in comparable form (proxies by global id)."""
    if isinstance(value, servermanager.Proxy):
        return value.GetGlobalIDAsString()
    if isinstance(value, str) or value is None:
        return value
    try:
        return [_plain(v) for v in value]
    except TypeError:
        return value


def shared_property_differences(display):
    """Properties of ParaView's Volume representation whose values differ in
    the Brick Vertex Volume representation of the same display: [] when the
    sharing works. Returns (number compared, differences)."""
    mine = display.GetProperty("BrickSize").SMProperty.GetParent()
    volume = display.GetProperty("ScalarOpacityUnitDistance").SMProperty.GetParent()
    differences, compared = [], 0
    iterator = volume.NewPropertyIterator()
    iterator.Begin()
    while not iterator.IsAtEnd():
        key, prop = iterator.GetKey(), iterator.GetProperty()
        iterator.Next()
        if prop.GetInformationOnly() or key in ("Input", "Visibility"):
            continue
        other = mine.GetProperty(key)
        if other is None:
            differences.append((key, "missing"))
            continue
        compared += 1
        a = _plain(servermanager._wrap_property(volume, prop).GetData())
        b = _plain(servermanager._wrap_property(mine, other).GetData())
        if a != b:
            differences.append((key, a, b))
    return compared, differences


def connect_from_url():
    """Connect to the server given with pvpython's --url (ParaView 5.11's
    pvpython parses --url but leaves connecting to the script). Returns the
    connection, or None when no --url was given."""
    from paraview.simple import Connect
    url = servermanager.vtkRemotingCoreConfiguration.GetInstance().GetServerURL()
    if not url:
        return None
    import re
    match = re.match(r"^(?:cs://)?([^:/]+)(?::([0-9]+))?$", url)
    bvtest.check(match is not None, "cannot connect to %r (expected cs://host:port)" % url)
    return Connect(match.group(1), int(match.group(2) or 11111))

"""What the benchmark renders: the scenes.

A scene is a volume (a real data set from the shared data folder or a
generated phantom), an opacity function written in the data's own values, a
colour ramp, a camera orbit and a window. The opacity of every real scene is
fixed here, with the reason, before any measurement: the figures of merit
(E, B) and the speed-ups depend on it, and issue 8 measures against these same
functions, so they must not be tuned after the fact.

The data sets are those of ../shared/data (README there: provenance, lossy
flags). They are never copied into the project; a scene whose file is absent
is skipped (and the run says so).
"""
import copy
import os
from dataclasses import dataclass, field
from typing import List, Optional, Tuple

import vtk  # noqa: F401
from vtkmodules.vtkIOXML import vtkXMLImageDataReader

# Opacity functions, (value, opacity) points in the data's own values.
# The generated phantoms (vtkSparseVolumeSource) hold values in [0, 255]:
# air 0-12, cast aluminium 90-110, steel liners ~215, bolts/crank ~240.
PHANTOM_WHOLE = [(0, 0.0), (60, 0.0), (100, 0.03), (180, 0.08), (230, 0.7), (255, 0.9)]
PHANTOM_INTERIOR = [(0, 0.0), (180, 0.0), (230, 0.6), (255, 0.9)]


@dataclass
class Scene:
    """One benchmark scene. Sizes are in pixels, sample distances in voxels
    (multiplied by the smallest spacing to give VTK's world-space value)."""
    name: str
    title: str
    group: str                       # real | volume-size | window-size | blobs | cull-only
    file: Optional[str] = None       # a file of the data folder, or
    phantom: Optional[str] = None    # "engine" / "blobs" (vtkSparseVolumeSource)
    dims: Optional[Tuple[int, int, int]] = None
    blobs: int = 60                  # blobs phantom: number of blobs
    dtype: Optional[str] = None      # generated: "unsigned short" (default unsigned char)
    opacity: List[Tuple[float, float]] = field(default_factory=lambda: list(PHANTOM_WHOLE))
    why: str = ""                    # why this opacity (documented in BENCHMARKS.md)
    window: Tuple[int, int] = (384, 384)
    sample_distance: float = 0.5     # voxels
    views: int = 6                   # camera positions on the orbit
    direction: Tuple[float, float, float] = (1.6, -1.1, 1.4)  # from the centre, in box sizes
    zoom: float = 1.15
    shade: bool = True
    lossy: bool = False
    paper: Optional[str] = None      # the paper's data set this stands for (Table 1)
    methods: List[str] = field(default_factory=list)
    count_views: int = 1             # counting frames (E, B) at this many orbit positions
    cull_edits: int = 3              # opacity edits after which the re-cull is timed
    heatmap: bool = False            # keep per-pixel sample counts (report's heat map)
    notes: str = ""

    def copy(self, **changes):
        scene = copy.deepcopy(self)
        for key, value in changes.items():
            setattr(scene, key, value)
        return scene

    def describe_source(self):
        if self.file:
            return self.file
        return "generated %s %s%s" % (self.phantom, "x".join(str(d) for d in self.dims),
                                      " " + self.dtype if self.dtype else "")


def ramp_colours(opacity):
    """A colour ramp over the opacity function's support: dark red-brown where
    opacity starts, orange in the middle, ivory at the top."""
    visible = [v for v, a in opacity if a > 0]
    lo = min(v for v, _ in opacity)
    hi = max(v for v, _ in opacity)
    start = min(visible) if visible else lo
    span = max(hi - start, 1e-6)
    return [(lo, 0.0, 0.0, 0.0), (start, 0.45, 0.18, 0.10), (start + 0.35 * span, 0.85, 0.45, 0.20),
            (start + 0.7 * span, 1.0, 0.78, 0.45), (hi, 1.0, 0.97, 0.90)]


def edited_opacity(opacity, fraction=0.03):
    """The opacity function with its interior points moved up by `fraction` of
    its value span: the "opacity edit" after which the re-cull is timed."""
    lo = min(v for v, _ in opacity)
    hi = max(v for v, _ in opacity)
    shift = fraction * (hi - lo)
    return [(v if v in (lo, hi) else min(v + shift, hi - 1e-3 * (hi - lo)), a) for v, a in opacity]


# The real data sets (../shared/data), each with its opacity and why.
REAL = [
    Scene("engine", "Engine (whole)", "real", file="engine.vti", paper="Engine",
          opacity=[(0, 0.0), (60, 0.0), (100, 0.03), (180, 0.08), (230, 0.7), (255, 0.9)],
          why="cast aluminium (about 130-150) faint, the steel parts (above 200) nearly opaque: "
              "the whole block as in the paper's Engine; air (0-60) transparent."),
    Scene("engine-interior", "Engine (interior: metal only)", "real", file="engine.vti",
          paper="Engine (interior)", zoom=1.4,
          opacity=[(0, 0.0), (170, 0.0), (210, 0.5), (255, 0.9)],
          why="only the dense metal (above 170), as the paper's sparse 'Engine (interior)'; the "
              "camera is closer (zoom 1.4) so the inner parts fill the view."),
    Scene("foot_lossy", "Foot (lossy preview)", "real", file="foot_lossy.vti", paper="Foot", lossy=True,
          opacity=[(0, 0.0), (70, 0.0), (110, 0.15), (170, 0.6), (255, 0.9)],
          why="bone (above about 100); soft tissue (40-70) transparent."),
    Scene("mri_head", "MRI head (the paper's Head)", "real", file="mri_head.vti", paper="Head",
          opacity=[(0, 0.0), (40, 0.0), (70, 0.05), (110, 0.3), (242, 0.6)],
          why="skin, scalp and brain tissue (T1 values above about 50) translucent; the air and "
              "the dark background (below 40) transparent."),
    Scene("bonsai", "Bonsai", "real", file="bonsai.vti",
          opacity=[(0, 0.0), (40, 0.0), (60, 0.05), (120, 0.3), (255, 0.8)],
          why="trunk, leaves and pot (above 40); the air transparent."),
    Scene("tooth", "Tooth", "real", file="tooth.vti",
          opacity=[(0, 0.0), (90, 0.0), (120, 0.1), (200, 0.5), (255, 0.8)],
          why="dentine and enamel (above 90); the 70-80 background that fills the box "
              "(the file is 100% non-zero) transparent."),
    Scene("neghip", "Neghip (simulation)", "real", file="neghip.vti",
          opacity=[(0, 0.0), (30, 0.0), (60, 0.1), (150, 0.4), (255, 0.8)],
          why="the probability lobes above 30; the low tail transparent."),
    Scene("ct_avm", "CT angiogram (ct_avm, very sparse)", "real", file="ct_avm.vti",
          direction=(0.0, -2.2, 0.2),
          opacity=[(0, 0.0), (90, 0.0), (140, 0.3), (255, 0.8)],
          why="contrast-filled vessels and bone (above 90), about 1% of the voxels; viewed from "
              "the front."),
    Scene("stent", "Stent CTA (int16)", "real", file="stent.vti",
          opacity=[(0, 0.0), (250, 0.0), (400, 0.1), (1000, 0.4), (2000, 0.9)],
          why="contrast-filled aorta and the stent (above 250 of 0..2000); tissue transparent."),
    Scene("cthead", "CT head (uint16, 2x slice spacing)", "real", file="cthead.vti",
          opacity=[(0, 0.0), (1200, 0.0), (1500, 0.2), (2500, 0.8), (3272, 0.9)],
          why="bone (above about 1200 of 0..3272); skin and brain transparent."),
    Scene("stag_beetle_lossy", "Stag beetle (uint16, lossy preview)", "real",
          file="stag_beetle_lossy.vti", lossy=True,
          opacity=[(0, 0.0), (800, 0.0), (1600, 0.2), (4095, 0.7)],
          why="the beetle's shell and inner parts (above 800); the same function as "
              "TestBrickVertexRealData."),
    Scene("ct_chest", "Chest CT (512x512x275 uint16)", "real", file="ct_chest.vti",
          opacity=[(0, 0.0), (1250, 0.0), (1400, 0.15), (2000, 0.6), (2979, 0.9)],
          why="bone and contrast (HU above about 250; stored value = HU + 1000); lungs and "
              "soft tissue transparent."),
]

PHANTOM_WHY = ("generated engine phantom, whole-block ramp: aluminium (90-110) faint, steel "
               "(above 200) nearly opaque, noisy air (0-12) transparent.")


def phantom_scene(name, dims, group, phantom="engine", **changes):
    opacity = PHANTOM_WHOLE if phantom == "engine" else [(0, 0.0), (40, 0.0), (90, 0.15), (255, 0.8)]
    why = PHANTOM_WHY if phantom == "engine" else (
        "generated blobs phantom: soft spheres above 40 visible, the noisy air transparent; "
        "many empty gaps between visible blobs along a ray (interior leaping's case).")
    title = "Generated %s %s" % (phantom, "x".join(str(d) for d in dims))
    scene = Scene(name, title, group, phantom=phantom, dims=tuple(dims), opacity=list(opacity), why=why)
    for key, value in changes.items():
        setattr(scene, key, value)
    return scene


class DataCache(object):
    """Loads each volume once per run (the engine serves two scenes); drops
    what the remaining scenes do not need."""

    def __init__(self, folder):
        self.folder = folder
        self.images = {}

    def available(self, scene):
        if scene.file is None:
            return True
        return bool(self.folder) and os.path.exists(os.path.join(self.folder, scene.file))

    def load(self, scene):
        key = scene.file or (scene.phantom, tuple(scene.dims), scene.blobs, scene.dtype)
        if key not in self.images:
            self.images[key] = self._read(scene)
        return self.images[key]

    def keep_only(self, scenes):
        needed = set(s.file or (s.phantom, tuple(s.dims), s.blobs, s.dtype) for s in scenes)
        for key in list(self.images):
            if key not in needed:
                del self.images[key]

    def _read(self, scene):
        if scene.file:
            reader = vtkXMLImageDataReader()
            reader.SetFileName(os.path.join(self.folder, scene.file))
            reader.Update()
            image = reader.GetOutput()
            if image.GetPointData().GetScalars() is None:
                raise RuntimeError("%s has no point scalars" % scene.file)
            return image
        import brickvertex
        source = brickvertex.vtkSparseVolumeSource()
        if scene.phantom == "blobs":
            source.SetPhantomToBlobs()
            source.SetNumberOfBlobs(scene.blobs)
            source.SetSeed(3)
        else:
            source.SetPhantomToEngine()
        if scene.dtype == "unsigned short":
            from vtkmodules.vtkCommonCore import VTK_UNSIGNED_SHORT
            source.SetOutputScalarType(VTK_UNSIGNED_SHORT)
            source.SetValueScale(256.0)  # the 16-bit range; the scene's opacity is scaled alike
        source.SetDimensions(*scene.dims)
        source.Update()
        return source.GetOutput()


def volume_facts(image):
    """Dimensions, scalar type, spacing, components and voxel count."""
    scalars = image.GetPointData().GetScalars()
    dims = image.GetDimensions()
    return {"dims": list(dims), "dtype": scalars.GetDataTypeAsString(),
            "spacing": [round(s, 6) for s in image.GetSpacing()],
            "components": scalars.GetNumberOfComponents(),
            "voxels": dims[0] * dims[1] * dims[2],
            "value_range": list(scalars.GetRange(0))}

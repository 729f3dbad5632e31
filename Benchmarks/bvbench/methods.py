"""The mappers compared, and how each is configured.

Every GPU method gets the scene's sample distance, no automatic sample
distance adjustment, image sample distance 1 (unless a sweep says otherwise)
and the scene's jitter setting; the differences that remain are stated in
each method's note:

- vtk-gpu: vtkOpenGLGPUVolumeRayCastMapper, the baseline every ratio is taken
  against.
- bv-auto, bv-N: vtkBrickVertexVolumeMapper at brick size 0 (automatic) or N.
  Interior leaping (issue 8) at the mapper's default where the mapper has it.
- bv-noskip: this mapper with skipping off: renders as the superclass; its
  cost against the baseline is the mapper's overhead.
- bv-auto-entryexit / bv-auto-leap: interior leaping off (the paper's method:
  entry/exit only), and forced on wherever a culled brick lies between
  visible ones (InteriorLeapingThreshold -1: what leaping achieves where the
  cost model, in bv-auto, may decide it does not pay), when the mapper has
  SetInteriorLeaping.
- bv-tol-N: bv-auto with SetSkippingTolerance(N/255) (issue 14): not VTK's
  image, but within N/255 of it per pixel channel.
- vtk-fixedpoint: vtkFixedPointVolumeRayCastMapper, VTK's CPU mapper with its
  own space leaping (what a user without a GPU picks). Its image is not VTK's
  GPU image (different sampling and compositing), so it is not held to the
  equality limits; E and B are not defined for it.
- vtk-smart: vtkSmartVolumeMapper in GPU mode: its GPU mapper locks the sample
  distance to the input spacing whatever the smart mapper is told, so it
  samples at the scene's distance only where the two happen to agree (half a
  voxel of unit spacing); elsewhere its image differs. Not held to the limits.
"""
from dataclasses import dataclass
from typing import Optional

import vtk  # noqa: F401
from vtkmodules.vtkRenderingVolume import vtkFixedPointVolumeRayCastMapper
from vtkmodules.vtkRenderingVolumeOpenGL2 import (vtkOpenGLGPUVolumeRayCastMapper,
                                                  vtkSmartVolumeMapper)

import brickvertex

BRICK_SIZES = (2, 4, 8, 16, 32)


@dataclass
class Method:
    key: str
    label: str
    family: str                      # baseline | brickvertex | cpu | smart
    brick_size: Optional[int] = None  # requested (0 = automatic)
    skipping: bool = True
    leaping: Optional[bool] = None   # None: the mapper's default (or not available)
    leap_threshold: Optional[float] = None  # None: the mapper's default
    expect_equal: bool = True        # held to the project's image-equality limits
    view_stride: int = 1             # timed at every view_stride-th orbit position
    tolerance: float = 0.0           # SetSkippingTolerance (issue 14), 0: exact
    note: str = ""

    @property
    def counts(self):
        """Whether counting frames apply (this mapper only)."""
        return self.family == "brickvertex"

    def create(self):
        if self.family == "baseline":
            return vtkOpenGLGPUVolumeRayCastMapper()
        if self.family == "brickvertex":
            mapper = brickvertex.vtkBrickVertexVolumeMapper()
            mapper.SetBrickSize(self.brick_size or 0)
            mapper.SetEmptySpaceSkipping(self.skipping)
            if self.leaping is not None:
                mapper.SetInteriorLeaping(self.leaping)
            if self.leap_threshold is not None:
                mapper.SetInteriorLeapingThreshold(self.leap_threshold)
            if self.tolerance:
                mapper.SetSkippingTolerance(self.tolerance)
            return mapper
        if self.family == "cpu":
            mapper = vtkFixedPointVolumeRayCastMapper()
            mapper.LockSampleDistanceToInputSpacingOff()
            return mapper
        if self.family == "smart":
            mapper = vtkSmartVolumeMapper()
            mapper.SetRequestedRenderModeToGPU()
            mapper.InteractiveAdjustSampleDistancesOff()
            return mapper
        raise ValueError(self.family)


def has_leaping():
    return hasattr(brickvertex.vtkBrickVertexVolumeMapper(), "SetInteriorLeaping")


def default_leaping():
    """The mapper's default interior-leaping state, or None without it."""
    mapper = brickvertex.vtkBrickVertexVolumeMapper()
    return bool(mapper.GetInteriorLeaping()) if hasattr(mapper, "GetInteriorLeaping") else None


def catalogue():
    """Every method by key, as this build of the mapper offers them."""
    leap_default = default_leaping()
    leap_note = "" if leap_default is None else " (interior leaping %s: the mapper's default)" % (
        "on" if leap_default else "off")
    auto = "brick size 0 (automatic): the size the mapper chose is recorded per row"
    methods = [
        Method("vtk-gpu", "vtkOpenGLGPUVolumeRayCastMapper (baseline)", "baseline",
               note="VTK's GPU ray caster; every ratio is taken against it"),
        Method("bv-auto", "BrickVertex, brick size auto", "brickvertex", brick_size=0,
               note=auto + leap_note),
    ]
    for size in BRICK_SIZES:
        methods.append(Method("bv-%d" % size, "BrickVertex, brick %d^3" % size, "brickvertex",
                              brick_size=size, note="fixed brick size" + leap_note))
    methods.append(Method("bv-noskip", "BrickVertex, skipping off", "brickvertex", brick_size=0,
                          skipping=False, note="renders as the superclass: the overhead check; "
                          "its sample counts are those of VTK's ray caster"))
    if has_leaping():
        methods.append(Method("bv-auto-entryexit", "BrickVertex auto, entry/exit only (paper)",
                              "brickvertex", brick_size=0, leaping=False,
                              note="interior leaping off: the paper's method; not run separately "
                                   "when leaping is off by default (bv-auto is then this "
                                   "configuration)"))
        forced = hasattr(brickvertex.vtkBrickVertexVolumeMapper(), "SetInteriorLeapingThreshold")
        methods.append(Method("bv-auto-leap", "BrickVertex auto, interior leaping forced", "brickvertex",
                              brick_size=0, leaping=True, leap_threshold=-1.0 if forced else None,
                              note="interior leaping on wherever a culled brick lies between visible "
                                   "ones (threshold -1), whether or not the cost model predicts it "
                                   "pays (issue 8)" if forced else
                                   "interior leaping on (issue 8); not run separately when leaping is "
                                   "the mapper's default (bv-auto is then this configuration)"))
    if hasattr(brickvertex.vtkBrickVertexVolumeMapper(), "SetSkippingTolerance"):
        for level in (1, 2, 4, 8):
            methods.append(Method("bv-tol-%d" % level, "BrickVertex auto, skipping tolerance %d/255" % level,
                                  "brickvertex", brick_size=0, tolerance=level / 255.0,
                                  expect_equal=False,
                                  note="SetSkippingTolerance(%d/255): faint bricks skipped within a "
                                       "per-pixel error of %d/255 (checked against VTK's frame at the "
                                       "same settings)" % (level, level)))
    methods.append(Method("vtk-fixedpoint", "vtkFixedPointVolumeRayCastMapper (CPU)", "cpu",
                          expect_equal=False,
                          note="VTK's CPU ray caster with its own space leaping; a different "
                               "image (sampling, compositing), E and B not defined"))
    methods.append(Method("vtk-smart", "vtkSmartVolumeMapper (GPU mode)", "smart", expect_equal=False,
                          note="its GPU mapper locks the sample distance to the input spacing, "
                               "whatever it is told: where that is not the scene's distance its "
                               "image differs (reported, not held to the limits)"))
    return {m.key: m for m in methods}


def resolve(keys, catalogue_=None):
    """The methods named by `keys` that this build offers (unknown keys are
    an error; leaping variants are dropped without SetInteriorLeaping, and a
    variant identical to bv-auto (leaping at its default) is dropped too)."""
    catalogue_ = catalogue_ or catalogue()
    known = set(catalogue_) | {"bv-auto-entryexit", "bv-auto-leap"}
    unknown = [k for k in keys if k not in known]
    if unknown:
        raise ValueError("unknown methods: %s (known: %s)" % (", ".join(unknown), ", ".join(sorted(known))))
    leap_default = default_leaping()
    chosen = []
    for key in keys:
        if key not in catalogue_:
            continue  # a leaping variant without leaping in this build
        method = catalogue_[key]
        if (method.leaping is not None and leap_default is not None and method.leaping == leap_default
                and method.leap_threshold is None and "bv-auto" in keys):
            continue  # the same configuration as bv-auto
        chosen.append(method)
    return chosen

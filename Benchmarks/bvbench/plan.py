"""The full run and the quick run: which scenes, which methods, how many frames.

The full run is budgeted to about 90 minutes on this 2-core llvmpipe machine
when it is otherwise idle. What is subsampled to fit (also written into
BENCHMARKS.md):

- windows are 384x384 (the paper: 1024x1024); eight orbit positions for the
  paper's four data sets, six for the other real scenes; E and B counted at
  two of them;
- brick size 2 (millions of cubes to cull and rasterise) only where it
  makes at most about 2.2 million bricks (volumes up to 256^3);
- the volume-size series (generated engine 64^3 .. 512^3) uses fewer methods,
  and fewer orbit positions at 384^3 (4) and 512^3 (3); brick size 4 up to
  256^3, brick size 2 up to 128^3;
- the window-size series uses one 192^3 volume and four methods, no re-cull;
- the re-cull at brick size 2 on 512^3 (16.8 million bricks, the paper's
  Table 2 first column) is one first frame and three edits, no orbit, last in
  the run.
"""
from dataclasses import dataclass, field
from typing import List, Optional

from . import scenes
from .scenes import Scene, phantom_scene

ALL_METHODS = ["vtk-gpu", "bv-auto", "bv-2", "bv-4", "bv-8", "bv-16", "bv-32", "bv-noskip",
               "bv-auto-entryexit", "bv-auto-leap", "vtk-fixedpoint", "vtk-smart"]
MAX_BRICKS_AT_SIZE_2 = 2_200_000


@dataclass
class Item:
    kind: str                        # speed | accuracy | cull
    scene: Scene
    methods: List[str] = field(default_factory=list)
    points: List[dict] = field(default_factory=list)   # accuracy
    reference_sd: float = 0.125                         # accuracy
    brick_size: Optional[int] = None                    # cull
    strides: dict = field(default_factory=dict)         # method key: view stride

    @property
    def needs_data(self):
        return self.scene.file is not None


def bricks_at(dims, size):
    n = 1
    for d in dims:
        n *= max(1, -(-(d - 1) // size))
    return n


def real_dims(scene):
    """Dimensions of the real data sets (../shared/data/README.md), for
    planning before anything is read."""
    return {"engine.vti": (256, 256, 128), "foot_lossy.vti": (256, 256, 256),
            "mri_head.vti": (256, 256, 256), "bonsai.vti": (256, 256, 256),
            "tooth.vti": (103, 94, 161), "neghip.vti": (64, 64, 64),
            "ct_avm.vti": (256, 242, 154), "stent.vti": (128, 128, 256),
            "cthead.vti": (256, 256, 113), "stag_beetle_lossy.vti": (416, 208, 124),
            "ct_chest.vti": (512, 512, 275)}.get(scene.file, (256, 256, 256))


def speed_item(scene, methods, size2_stride=1):
    """A speed item; brick size 2 is dropped where it makes too many bricks,
    else timed at every size2_stride-th view (a pairwise ratio stays
    meaningful on a subset of views, a median frame time does not)."""
    dims = scene.dims or real_dims(scene)
    keys = [k for k in methods if k != "bv-2" or bricks_at(dims, 2) <= MAX_BRICKS_AT_SIZE_2]
    if "bv-2" in methods and "bv-2" not in keys:
        scene.notes = (scene.notes + "; " if scene.notes else "") + (
            "brick size 2 not run: %.1f million bricks (limit %.1f million)" % (
                bricks_at(dims, 2) / 1e6, MAX_BRICKS_AT_SIZE_2 / 1e6))
    strides = {"bv-2": size2_stride} if "bv-2" in keys else {}
    return Item("speed", scene, keys, strides=strides)


def accuracy_points(sample_distances, image_sample_distances, jitter_distances, brick_methods):
    pair = ["vtk-gpu", "bv-auto"]
    points = [{"sweep": "sample distance", "sample_distance": sd, "image_sample_distance": 1.0,
               "jitter": False, "methods": pair + (brick_methods if sd == 0.5 else [])}
              for sd in sample_distances]
    points += [{"sweep": "image sample distance", "sample_distance": 0.5, "image_sample_distance": isd,
                "jitter": False, "methods": pair} for isd in image_sample_distances]
    points += [{"sweep": "jitter", "sample_distance": sd, "image_sample_distance": 1.0, "jitter": True,
                "methods": pair} for sd in jitter_distances]
    return points


def full_plan():
    items = []
    for scene in scenes.REAL:
        s = scene.copy(window=(384, 384), views=8 if scene.paper else 6, count_views=2, cull_edits=3,
                       heatmap=scene.name == "engine-interior")
        items.append(speed_item(s, ALL_METHODS))
    blobs = phantom_scene("gen-blobs-256", (256, 256, 256), "blobs", phantom="blobs", views=6,
                          count_views=2)
    items.append(speed_item(blobs, ["vtk-gpu", "bv-auto", "bv-4", "bv-8", "bv-16", "bv-32",
                                    "bv-noskip", "bv-auto-entryexit", "bv-auto-leap"]))
    for n in (64, 128, 256, 384, 512):
        keys = ["vtk-gpu", "bv-auto", "bv-8", "bv-16", "bv-32"]
        keys += ["bv-4"] if n <= 256 else []
        keys += ["bv-2"] if n <= 128 else []
        views = {384: 4, 512: 3}.get(n, 6)
        s = phantom_scene("gen-engine-%d" % n, (n, n, n), "volume-size", views=views, count_views=1,
                          cull_edits=3)
        items.append(speed_item(s, keys))
    for w in (128, 256, 384, 512, 768):
        s = phantom_scene("window-%d" % w, (192, 192, 192), "window-size", window=(w, w), views=4,
                          count_views=1, cull_edits=0)
        items.append(speed_item(s, ["vtk-gpu", "bv-auto", "bv-8", "bv-16"]))
    accuracy = [s for s in scenes.REAL if s.name == "engine"][0].copy(
        name="accuracy-engine", title="Engine (whole), speed-accuracy sweep", window=(384, 384), views=3)
    fallback = phantom_scene("accuracy-gen-engine-192", (192, 192, 192), "accuracy", views=3)
    points = accuracy_points([0.125, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0], [1.5, 2.0, 3.0, 4.0],
                             [0.5, 1.0, 2.0, 4.0], ["bv-4", "bv-8", "bv-16", "bv-32"])
    items.append(Item("accuracy", accuracy, points=points, reference_sd=0.125))
    items.append(Item("accuracy", fallback, points=points, reference_sd=0.125))
    items += large_items()
    cull = phantom_scene("cull-gen-engine-512", (512, 512, 512), "cull-only", cull_edits=3)
    items.append(Item("cull", cull, brick_size=2))
    return items


def large_items():
    """Issue 13's large volumes at 512x512 (generated blobs, 40 of them):
    1024x1024x512 and 1024^3 uint8, 1024x1024x512 uint16; VTK's mapper and the
    automatic brick size only, two views, no re-cull. They extend the
    volume-size series (its plot's x axis is voxels). Run one at a time
    (`--only 'large-*'`): each needs several GiB of memory."""
    items = []
    for dims, dtype in (((1024, 1024, 512), None), ((1024, 1024, 1024), None),
                        ((1024, 1024, 512), "unsigned short")):
        name = "large-blobs-%s-%s" % ("x".join(str(d) for d in dims), "uint16" if dtype else "uint8")
        s = phantom_scene(name, dims, "volume-size", phantom="blobs", window=(512, 512), views=2,
                          count_views=1, cull_edits=0, blobs=40, dtype=dtype)
        if dtype:
            s.opacity = [(v * 256.0, a) for v, a in s.opacity]
            s.why += " Values scaled by 256 to the 16-bit range (the opacity alike)."
        items.append(speed_item(s, ["vtk-gpu", "bv-auto"]))
    return items


def quick_plan():
    items = []
    s = phantom_scene("q-gen-engine", (96, 96, 72), "real-like", window=(160, 160), views=3,
                      count_views=1, cull_edits=2, heatmap=True,
                      notes="the quick run's stand-in for a real scene (every method)")
    items.append(speed_item(s, ALL_METHODS))
    blobs = phantom_scene("q-gen-blobs", (64, 64, 64), "blobs", phantom="blobs", window=(128, 128),
                          views=2, count_views=1, cull_edits=1)
    items.append(speed_item(blobs, ["vtk-gpu", "bv-auto", "bv-8", "bv-noskip", "bv-auto-entryexit",
                                    "bv-auto-leap"]))
    for n in (48, 80):
        s = phantom_scene("q-gen-engine-%d" % n, (n, n, n), "volume-size", window=(128, 128), views=2,
                          count_views=1, cull_edits=1)
        items.append(speed_item(s, ["vtk-gpu", "bv-auto", "bv-8"]))
    for w in (96, 160):
        s = phantom_scene("q-window-%d" % w, (64, 64, 64), "window-size", window=(w, w), views=2,
                          count_views=1, cull_edits=0)
        items.append(speed_item(s, ["vtk-gpu", "bv-auto"]))
    acc = phantom_scene("q-accuracy-gen-engine", (64, 64, 64), "accuracy", window=(128, 128), views=2)
    points = accuracy_points([0.125, 0.5, 1.0, 4.0], [2.0], [1.0], ["bv-4", "bv-16"])
    items.append(Item("accuracy", acc, points=points, reference_sd=0.125))
    cull = phantom_scene("q-cull-gen-engine", (48, 48, 48), "cull-only", cull_edits=2)
    items.append(Item("cull", cull, brick_size=2))
    real = {s.name: s for s in scenes.REAL}
    items.append(speed_item(real["engine-interior"].copy(window=(160, 160), views=2, count_views=1,
                                                          cull_edits=1),
                            ["vtk-gpu", "bv-auto", "bv-8", "bv-16", "bv-noskip", "vtk-fixedpoint"]))
    items.append(speed_item(real["neghip"].copy(window=(160, 160), views=2, count_views=1, cull_edits=1),
                            ["vtk-gpu", "bv-auto", "bv-4", "bv-noskip", "vtk-smart"]))
    return items


def select(items, data_available, only=None, generated_only=False, data_only=False):
    """The items to run and the ones left out [(item, reason)]. Of the two
    accuracy items of the full plan, the real engine is used when present, the
    generated one otherwise."""
    import fnmatch
    chosen, left = [], []
    has_real_accuracy = any(i.kind == "accuracy" and i.needs_data and data_available(i.scene)
                            for i in items)
    for item in items:
        name = item.scene.name
        if only and not any(fnmatch.fnmatch(name, p) for p in only):
            continue
        if generated_only and item.needs_data:
            left.append((item, "generated data only (--generated-only)"))
        elif data_only and not item.needs_data:
            continue
        elif item.needs_data and not data_available(item.scene):
            left.append((item, "data set %s absent" % item.scene.file))
        elif (item.kind == "accuracy" and not item.needs_data and has_real_accuracy
              and not generated_only and not only):
            continue
        else:
            chosen.append(item)
    return chosen, left

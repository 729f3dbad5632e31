"""Hypothesis strategies drawing one differential scene as plain data (a
JSON-able dict, the "spec"); bvfuzz.program turns a spec into the scene
program both mappers render.

Every choice is drawn so that Hypothesis shrinks towards the simplest scene:
the first element of each sampled_from list, the lower end of each integer,
False for optional features, no edits. Fractions are integers over 1000 so
shrunk reproducers stay readable. The space (README of issue 11 and more):
every scalar type VTK's mapper takes, 1-200 cells per axis (a bound on the
total keeps cases cheap), point or cell data, 1-4 components, independent or
dependent, value ranges from the type's natural one to its extremes, narrow
ranges far from zero, tiny and huge floats, NaN/+-Inf; unit, anisotropic,
tiny, huge and negative spacing; origins near and far; direction matrices;
random opacity shapes (steps, bands, faint tails, zero, non-zero last
point, no clamping, midpoints/sharpness), colours, gradient opacity, 2D
transfer functions, shading, nearest/linear interpolation, unit distances;
every blend mode (isosurface with 1-3 contour values, at the data's
minimum and maximum too; average with its range), cropping (named and random
region flags), clipping planes, sample distances (fixed, automatic,
locked to the spacing), image sample distance, jittering, partitions, final
colour window/level; cameras outside, inside, parallel, rolled; volume
transforms (user matrix, scale, orientation, position); a second viewport
showing the same volume (with or without depth peeling for volumes),
opaque or translucent geometry; BrickVertex's brick size (1-32, automatic)
and leaping (on, off, forced); and a sequence of edits with a frame after
each: transfer functions, colours, camera, blend mode, shading,
interpolation, gradient opacity, 2D mode, independent components, data
values, a new input, cropping, clipping, sample distance, partitions,
volume transform, brick size, leaping."""
from hypothesis import strategies as st

TYPES = ["uint8", "int16", "uint16", "float32", "int8", "int32", "uint32", "float64", "int64",
         "uint64"]
INT_LIMITS = {"int8": (-128, 127), "uint8": (0, 255), "int16": (-32768, 32767),
              "uint16": (0, 65535), "int32": (-2 ** 31, 2 ** 31 - 1), "uint32": (0, 2 ** 32 - 1),
              "int64": (-2 ** 63, 2 ** 63 - 1), "uint64": (0, 2 ** 64 - 1)}
PATTERNS = ["blobs", "noise", "ramp", "steps", "shell", "single", "constant", "checker"]
BLENDS = ["composite", "mip", "minip", "additive", "average", "isosurface", "slice"]
CROP_FLAGS = ["SubVolume", "Cross", "InvertedCross", "Fence", "InvertedFence", "random"]
EDITS = ["opacity", "color", "camera", "blend", "shade", "interpolation", "gradient", "mode2d",
         "independent", "data-values", "data-replace", "cropping", "clipping", "sample-distance",
         "partitions", "volume-transform", "brick-size", "leaping", "opacity-point", "unit-distance"]

# Bound on the cells of one case (200^3 would take minutes on llvmpipe).
MAX_CELLS = 200000


def weighted(common, weight, rare):
    """`common` `weight` times as likely as each of `rare` (and what
    Hypothesis shrinks to)."""
    return st.sampled_from([common] * weight + list(rare))


def rarely(draw):
    """True one time in four."""
    return draw(st.booleans()) and draw(st.booleans())


def fraction(low=0, high=1000):
    """An integer in [low, high] over 1000 (shrinks to low/1000)."""
    return st.integers(low, high).map(lambda k: k / 1000.0)


@st.composite
def dimensions(draw):
    dims = []
    for _ in range(3):
        bucket = draw(weighted("small", 4, ["medium", "tiny", "large"]))
        low, high = {"small": (2, 24), "medium": (25, 64), "tiny": (1, 3), "large": (65, 200)}[bucket]
        dims.append(draw(st.integers(low, high)))
    while dims[0] * dims[1] * dims[2] > MAX_CELLS:
        axis = dims.index(max(dims))
        dims[axis] = max(1, dims[axis] * 2 // 3)
    return dims


@st.composite
def value_range(draw, dtype):
    """(lo, hi, kind) of one component's values for `dtype`."""
    if dtype in INT_LIMITS:
        tmin, tmax = INT_LIMITS[dtype]
        kind = draw(weighted("natural", 4, ["full", "narrow-far", "negative", "narrow"]))
        if kind == "natural":
            lo, hi = max(tmin, 0), min(tmax, 255)
        elif kind == "full":
            lo, hi = tmin, tmax
        elif kind == "narrow-far":
            width = draw(st.integers(1, 40))
            at = draw(fraction(500, 1000))
            lo = int(tmin + at * (tmax - tmin - width))
            lo = max(tmin, min(lo, tmax - width))
            hi = lo + width
        elif kind == "negative":
            lo, hi = tmin, min(tmax, tmin + draw(st.integers(1, 1000)))
        else:
            lo = max(tmin, min(tmax - 1, draw(st.integers(-300, 300))))
            hi = min(tmax, lo + draw(st.integers(1, 60)))
        return lo, hi, kind
    kind = draw(weighted("unit", 3, ["wide", "offset", "tiny", "huge", "negative"] +
                         (["beyond32"] if dtype == "float64" else [])))
    if kind == "unit":
        lo, hi = 0.0, 1.0
    elif kind == "wide":
        lo, hi = -draw(st.integers(0, 10 ** 6)) * 1.0, draw(st.integers(1, 10 ** 6)) * 1.0
    elif kind == "offset":
        lo = float(10 ** draw(st.integers(3, 9)))
        hi = lo + draw(st.sampled_from([0.5, 1.0, 0.01, 10.0]))
    elif kind == "tiny":
        exponent = draw(st.integers(-38, -20))
        lo, hi = 1.0 * 10 ** exponent, 9.0 * 10 ** exponent
    elif kind == "huge":
        exponent = draw(st.integers(20, 38 if dtype == "float32" else 300))
        lo, hi = -3.0 * 10 ** (exponent - 1), 3.0 * 10 ** exponent
    elif kind == "negative":
        lo, hi = -draw(st.integers(1, 5000)) * 1.0, -0.0 + 0.0
    else:  # float64 beyond float32's range
        exponent = draw(st.integers(39, 300))
        lo, hi = -(10.0 ** exponent), 10.0 ** exponent
    return lo, hi, kind


@st.composite
def data(draw):
    dtype = draw(st.sampled_from(TYPES))
    ncomp = draw(weighted(1, 4, [2, 4, 3]))
    comps = []
    for c in range(ncomp):
        lo, hi, kind = draw(value_range(dtype))
        specials = []
        if dtype.startswith("float") and draw(st.booleans()):
            for special in draw(st.lists(st.sampled_from(["inf", "nan", "-inf"]), min_size=1, max_size=3,
                                         unique=True)):
                specials.append([special, draw(st.integers(1, 20))])
        comps.append({"pattern": draw(st.sampled_from(PATTERNS)), "seed": draw(st.integers(0, 999)),
                      "lo": lo, "hi": hi, "range": kind, "specials": specials})
    spacing_kind = draw(weighted("unit", 4, ["aniso", "aniso", "tiny", "huge", "mixed", "negative"]))
    if spacing_kind == "unit":
        spacing = [1.0, 1.0, 1.0]
    elif spacing_kind == "aniso":
        spacing = [draw(st.integers(200, 4000)) / 1000.0 for _ in range(3)]
    elif spacing_kind == "tiny":
        s = 10.0 ** -draw(st.integers(3, 7))
        spacing = [s * draw(st.integers(1, 4)) for _ in range(3)]
    elif spacing_kind == "huge":
        s = 10.0 ** draw(st.integers(2, 6))
        spacing = [s * draw(st.integers(1, 4)) for _ in range(3)]
    elif spacing_kind == "mixed":
        spacing = [10.0 ** draw(st.integers(-4, 4)) for _ in range(3)]
    else:
        spacing = [1.0, 1.0, 1.0]
        spacing[draw(st.integers(0, 2))] = -1.0
    origin_kind = draw(weighted("zero", 4, ["small", "far", "far-axis"]))
    if origin_kind == "zero":
        origin = [0.0, 0.0, 0.0]
    elif origin_kind == "small":
        origin = [draw(st.integers(-100, 100)) * 1.0 for _ in range(3)]
    else:
        # In spacings: beyond 2^24 of them float32 positions lose the cell.
        far = 10.0 ** draw(st.integers(3, 8)) * draw(st.sampled_from([1, -1, 5]))
        origin = [far * abs(spacing[i]) * (1 if origin_kind == "far" or i == 0 else 0)
                  for i in range(3)]
    direction = None
    direction_kind = draw(weighted("identity", 6, ["rotation", "permutation"]))
    if direction_kind == "rotation":
        direction = ["rotation"] + [draw(st.integers(-180, 180)) for _ in range(3)]
    elif direction_kind == "permutation":
        direction = ["permutation", draw(st.integers(0, 5)), draw(st.integers(0, 7))]
    return {"type": dtype, "dims": draw(dimensions()), "cells": draw(st.booleans()),
            "components": comps, "independent": draw(st.booleans()) if ncomp > 1 else True,
            "spacing": spacing, "spacing_kind": spacing_kind, "origin": origin,
            "origin_kind": origin_kind, "direction": direction}


@st.composite
def opacity(draw):
    """Opacity points in t (0 = component's lo, 1 = its hi)."""
    shape = draw(st.sampled_from(["ramp", "step", "band", "random", "faint-tail", "zero", "one",
                                  "last-nonzero", "first-nonzero"]))
    a = draw(fraction(1, 1000))
    t0 = draw(fraction(-200, 1200))
    if shape == "ramp":
        points = [[0.0, 0.0], [t0, 0.0], [1.0, a]]
    elif shape == "step":
        points = [[0.0, 0.0], [t0, 0.0], [t0 + 1e-6, a], [1.0, a]]
    elif shape == "band":
        w = draw(fraction(1, 300))
        points = [[t0 - w, 0.0], [t0, a], [t0 + w, 0.0]]
    elif shape == "random":
        points = [[draw(fraction(-200, 1200)), draw(st.sampled_from([0.0, a, 1.0, 0.5, 1e-4]))]
                  for _ in range(draw(st.integers(2, 7)))]
    elif shape == "faint-tail":
        tail = 10.0 ** -draw(st.integers(2, 6))
        points = [[0.0, 0.0], [t0, a], [min(t0 + 0.3, 2.0), tail], [1.5, tail]]
    elif shape == "zero":
        points = [[0.0, 0.0], [1.0, 0.0]]
    elif shape == "one":
        points = [[0.0, a], [1.0, a]]
    elif shape == "last-nonzero":
        points = [[0.0, 0.0], [0.999, 0.0], [1.0, a]]
    else:
        points = [[0.0, a], [0.001, 0.0], [1.0, 0.0]]
    if draw(st.booleans()) and len(points) > 1:
        # midpoint and sharpness on every point
        m, s = draw(fraction(0, 1000)), draw(fraction(0, 1000))
        points = [p + [m, s] for p in points]
    return {"shape": shape, "points": points, "clamping": not draw(st.booleans())}


@st.composite
def component_property(draw):
    out = {"opacity": draw(opacity()),
           "color": [[draw(fraction(-100, 1100)), draw(fraction()), draw(fraction()), draw(fraction())]
                     for _ in range(draw(st.integers(1, 4)))],
           "gradient": None, "weight": 1.0}
    if draw(st.booleans()):
        out["gradient"] = [[draw(fraction(0, 2000)), draw(st.sampled_from([0.0, 1.0, 0.5, 0.05]))]
                           for _ in range(draw(st.integers(1, 4)))]
    if draw(st.booleans()):
        out["weight"] = draw(fraction(0, 1000))
    return out


@st.composite
def properties(draw, ncomp, independent):
    count = ncomp if independent else 1
    prop = {"components": [draw(component_property()) for _ in range(count)],
            "interpolation": draw(st.sampled_from(["linear", "nearest"])),
            "shade": draw(st.booleans()),
            "lighting": [draw(fraction()), draw(fraction()), draw(fraction()), draw(st.integers(1, 100))],
            "unit_distance": draw(st.sampled_from([1.0, 0.1, 10.0, 1e-3, 1e3])),
            "disable_gradient": draw(st.booleans()) if draw(st.booleans()) else False,
            "tf2d": None}
    if (ncomp == 1 or independent) and rarely(draw):
        prop["tf2d"] = {"size": [draw(st.sampled_from([32, 256, 8, 1])), draw(st.sampled_from([16, 128, 1]))],
                        "boxes": [[draw(fraction()), draw(fraction()), draw(fraction()), draw(fraction()),
                                   draw(fraction()), draw(fraction()), draw(fraction()),
                                   draw(st.sampled_from([0.5, 1.0, 0.02]))]
                                  for _ in range(draw(st.integers(0, 3)))]}
    return prop


@st.composite
def mapper_settings(draw):
    blend = draw(weighted(BLENDS[0], 3, BLENDS[1:]))
    out = {"blend": blend, "contours": [], "average": None, "cropping": None, "clipping": [],
           "sample": ["default"], "image_sample_distance": 1.0, "jitter": False, "partitions": None,
           "final_color": None}
    if blend == "isosurface":
        out["contours"] = [draw(st.sampled_from([0.0, 1.0, 0.5]) | fraction(-100, 1100))
                           for _ in range(draw(st.integers(1, 3)))]
    if blend == "average":
        a, b = sorted([draw(fraction(-100, 1100)), draw(fraction(-100, 1100))])
        out["average"] = [a, b]
    if draw(st.booleans()):
        planes = []
        for _ in range(3):
            a, b = sorted([draw(fraction(-100, 1100)), draw(fraction(-100, 1100))])
            planes += [a, b]
        flags = draw(st.sampled_from(CROP_FLAGS))
        out["cropping"] = {"planes": planes, "flags": flags if flags != "random" else
                           draw(st.integers(1, 2 ** 27 - 1))}
    out["clipping"] = [[[draw(fraction()) for _ in range(3)], [draw(st.integers(-10, 10)) for _ in range(3)]]
                       for _ in range(draw(st.integers(0, 3)) if draw(st.booleans()) else 0)]
    kind = draw(st.sampled_from(["default", "fixed", "lock", "auto"]))
    out["sample"] = [kind, draw(st.sampled_from([0.5, 1.0, 0.25, 2.0, 0.1, 0.333]))]
    if rarely(draw):
        out["image_sample_distance"] = draw(st.sampled_from([2.0, 1.5, 3.0, 0.5]))
    out["jitter"] = draw(st.booleans())
    if rarely(draw):
        out["partitions"] = [draw(st.integers(1, 3)) for _ in range(3)]
    if rarely(draw):
        out["final_color"] = [draw(fraction(1, 3000)), draw(fraction(-1000, 1000))]
    return out


@st.composite
def camera(draw):
    direction = [draw(st.integers(-10, 10)) for _ in range(3)]
    if direction == [0, 0, 0]:
        direction = [1, -1, 1]
    inside = draw(st.booleans()) and draw(st.booleans())
    return {"direction": direction, "distance": draw(st.sampled_from([2.0, 1.2, 3.0, 0.8])),
            "parallel": draw(st.booleans()), "angle": draw(st.sampled_from([30.0, 20.0, 60.0])),
            "roll": draw(st.integers(-180, 180)) if draw(st.booleans()) else 0,
            "inside": [draw(fraction(50, 950)) for _ in range(3)] if inside else None}


@st.composite
def volume_transform(draw):
    kind = draw(weighted("none", 6, ["matrix", "scale", "orientation", "position"]))
    if kind == "none":
        return None
    if kind == "matrix":
        return {"kind": kind, "rotate": [draw(st.integers(-180, 180)) for _ in range(3)],
                "scale": [draw(st.sampled_from([1.0, 0.5, 2.0, -1.0, 0.01, 100.0])) for _ in range(3)],
                "translate": [draw(st.integers(-100, 100)) for _ in range(3)]}
    if kind == "scale":
        return {"kind": kind, "scale": [draw(st.sampled_from([1.0, 0.5, 2.0, -1.0, 3.0])) for _ in range(3)]}
    if kind == "orientation":
        return {"kind": kind, "rotate": [draw(st.integers(-180, 180)) for _ in range(3)]}
    return {"kind": kind, "translate": [draw(st.integers(-1000, 1000)) for _ in range(3)]}


@st.composite
def edit(draw, spec):
    kind = draw(st.sampled_from(EDITS))
    ncomp = len(spec["data"]["components"])
    out = {"kind": kind}
    if kind in ("opacity", "opacity-point"):
        out["component"] = draw(st.integers(0, len(spec["property"]["components"]) - 1))
        out["opacity"] = draw(opacity())
        out["point"] = [draw(fraction(-100, 1100)), draw(fraction())]
    elif kind == "color":
        out["color"] = [[draw(fraction()), draw(fraction()), draw(fraction()), draw(fraction())]
                        for _ in range(draw(st.integers(1, 3)))]
    elif kind == "camera":
        out["move"] = [draw(st.sampled_from(["Azimuth", "Elevation", "Zoom", "Dolly", "Roll"])),
                       draw(st.sampled_from([30.0, 1.5, 90.0, 0.7, -45.0, 3.0]))]
    elif kind == "blend":
        out["blend"] = draw(st.sampled_from(BLENDS))
        out["contours"] = [draw(st.sampled_from([0.0, 1.0, 0.5]) | fraction(-100, 1100))
                           for _ in range(draw(st.integers(1, 3)))]
    elif kind == "data-values":
        out["region"] = [draw(fraction()) for _ in range(6)]
        out["t"] = draw(st.sampled_from([1.0, 0.0, 0.5]))
    elif kind == "data-replace":
        out["seed"] = draw(st.integers(0, 999))
        out["pattern"] = draw(st.sampled_from(["blobs", "noise", "single", "constant"]))
    elif kind == "cropping":
        out["planes"] = [draw(fraction(-100, 1100)) for _ in range(6)]
    elif kind == "clipping":
        out["plane"] = [[draw(fraction()) for _ in range(3)], [draw(st.integers(-10, 10)) for _ in range(3)]]
        out["clear"] = draw(st.booleans())
    elif kind == "sample-distance":
        out["value"] = draw(st.sampled_from([0.25, 1.0, 2.0, 0.05]))
    elif kind == "partitions":
        out["partitions"] = [draw(st.integers(1, 3)) for _ in range(3)]
    elif kind == "volume-transform":
        out["transform"] = draw(volume_transform())
    elif kind == "brick-size":
        out["size"] = draw(st.sampled_from([0, 2, 4, 8, 16, 32, 1, 5]))
    elif kind == "leaping":
        out["leaping"] = draw(st.sampled_from(["forced", "off", "on"]))
    elif kind == "unit-distance":
        out["value"] = draw(st.sampled_from([0.1, 10.0, 1.0]))
    if kind == "independent" and ncomp == 1:
        out["kind"] = "shade"
    return out


@st.composite
def specs(draw, max_edits=4):
    spec = {"data": draw(data())}
    ncomp = len(spec["data"]["components"])
    spec["property"] = draw(properties(ncomp, spec["data"]["independent"]))
    spec["mapper"] = draw(mapper_settings())
    spec["bv"] = {"brick": draw(st.sampled_from([0, 4, 8, 2, 16, 32, 1, 3, 5, 7])),
                  "leaping": draw(st.sampled_from(["on", "off", "forced"]))}
    spec["volume"] = draw(volume_transform())
    spec["camera"] = draw(camera())
    spec["window"] = [draw(st.sampled_from([64, 96, 48, 128])), draw(st.sampled_from([64, 96, 48, 128]))]
    spec["background"] = draw(st.sampled_from([[0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [0.2, 0.3, 0.4]]))
    spec["viewports"] = draw(weighted("one", 6, ["two", "two-peeled"]))
    spec["geometry"] = draw(weighted("none", 4, ["opaque", "translucent"]))
    spec["edits"] = [draw(edit(spec)) for _ in range(draw(st.integers(0, max_edits)))]
    # BrickVertex's mapper made by the object-factory override instead of directly.
    spec["via_factory"] = rarely(draw)
    return spec

# ---- bvfuzz runtime: inlined verbatim into every generated scene program ----
# A scene program defines `scene(ctx)`, a generator that builds one scene on
# ctx.window with ctx.mapper and yields once per frame (edits between the
# yields). main() renders it once per mapper mode, all modes in one process
# and one window, and writes each frame's image, the mapper's state, VTK's
# messages and pending GL errors to OUT/result.json (rewritten after every
# frame, so a crash leaves what came before it).
import ctypes
import json
import os
import sys
import time

import numpy as np
import vtk  # noqa: F401  (every VTK module the scenes use, before brickvertex)
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

sys.path[:0] = [os.path.join(os.environ.get("BRICKVERTEX_SOURCE_DIR", "."), "Testing", "Python"),
                os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Python")]
import brickvertex  # noqa: E402
import bvscenes  # noqa: E402
import bvtest  # noqa: E402

VTK_TYPES = {
    "int8": vtk.VTK_SIGNED_CHAR, "uint8": vtk.VTK_UNSIGNED_CHAR, "int16": vtk.VTK_SHORT,
    "uint16": vtk.VTK_UNSIGNED_SHORT, "int32": vtk.VTK_INT, "uint32": vtk.VTK_UNSIGNED_INT,
    "int64": vtk.VTK_LONG_LONG, "uint64": vtk.VTK_UNSIGNED_LONG_LONG, "float32": vtk.VTK_FLOAT,
    "float64": vtk.VTK_DOUBLE,
}
MODES = ("vtk", "vtk2", "bv", "bv-noskip", "factory")
RENDERS_PER_STEP = 2
_gl = None


def pattern01(shape, pattern, seed):
    """Values in [0, 1] on a (z, y, x) grid: 'blobs' (a few Gaussian blobs on
    an exact-zero background), 'noise', 'ramp', 'constant' (all 0), 'steps'
    (four levels in slabs), 'shell' (a spherical shell), 'single' (one
    voxel at 1, the rest 0), 'checker' (alternating 0/1 bricks of 3)."""
    rng = np.random.default_rng(seed)
    z, y, x = np.meshgrid(*[np.linspace(0.0, 1.0, n) if n > 1 else np.zeros(1) for n in shape],
                          indexing="ij")
    if pattern == "blobs":
        out = np.zeros(shape)
        for _ in range(int(rng.integers(1, 5))):
            c = rng.random(3)
            r = 0.04 + 0.25 * rng.random()
            d2 = ((z - c[0]) ** 2 + (y - c[1]) ** 2 + (x - c[2]) ** 2) / (r * r)
            out = np.maximum(out, np.where(d2 < 1.0, 1.0 - d2, 0.0))
        return out
    if pattern == "noise":
        return rng.random(shape)
    if pattern == "ramp":
        return [x, y, z][int(rng.integers(0, 3))] + 0.0
    if pattern == "constant":
        return np.zeros(shape)
    if pattern == "steps":
        return np.floor(4 * [x, y, z][int(rng.integers(0, 3))].clip(0, 0.999)) / 3.0
    if pattern == "shell":
        c = rng.random(3)
        d = np.sqrt((z - c[0]) ** 2 + (y - c[1]) ** 2 + (x - c[2]) ** 2)
        return np.clip(1.0 - np.abs(d - 0.35) * 8.0, 0.0, 1.0)
    if pattern == "single":
        out = np.zeros(shape)
        out[tuple(int(rng.integers(0, n)) for n in shape)] = 1.0
        return out
    if pattern == "checker":
        zi, yi, xi = np.meshgrid(*[np.arange(n) // 3 for n in shape], indexing="ij")
        return ((zi + yi + xi) % 2).astype(float)
    raise ValueError("unknown pattern %r" % pattern)


def component(shape, pattern, seed, lo, hi, dtype, specials=()):
    """One component: pattern01 mapped affinely onto [lo, hi], rounded and
    clipped for integer types, with (kind, count) specials (nan, inf, -inf)
    written at seeded positions."""
    t = pattern01(shape, pattern, seed)
    kind = np.dtype(dtype)
    if kind.kind in "iu":
        # Exact integer arithmetic: lo + round(t * (hi - lo)), the sum taken
        # modulo 2^64 (lo and hi are within the type, so the result is).
        lo, hi = int(lo), int(hi)
        steps = np.minimum(np.round(t * float(hi - lo)), np.nextafter(2.0 ** 64, 0)).astype(np.uint64)
        steps = np.minimum(steps, np.uint64(hi - lo))
        wrapped = (np.uint64(lo % 2 ** 64) + steps).view(np.int64 if kind.kind == "i" else np.uint64)
        values = wrapped.astype(kind)
    else:
        values = (lo + t * (hi - lo)).astype(kind)
    rng = np.random.default_rng(seed + 7919)
    flat = values.reshape(-1)
    for special, count in specials:
        value = {"nan": np.nan, "inf": np.inf, "-inf": -np.inf}[special]
        flat[rng.integers(0, flat.size, size=count)] = value
    return values


def make_image(components, cells=False, spacing=(1, 1, 1), origin=(0, 0, 0), direction=None,
               name="v"):
    """vtkImageData from a list of (z, y, x) arrays of one dtype; the values
    are point data, or cell data of an image one point larger per axis."""
    image = vtk.vtkImageData()
    z, y, x = components[0].shape
    image.SetDimensions(*((x + 1, y + 1, z + 1) if cells else (x, y, z)))
    image.SetSpacing(*spacing)
    image.SetOrigin(*origin)
    if direction is not None:
        image.SetDirectionMatrix(*direction)
    values = np.stack([np.ascontiguousarray(c).ravel() for c in components], axis=1)
    array_type = VTK_TYPES[values.dtype.name]
    array = numpy_to_vtk(values if values.shape[1] > 1 else values[:, 0], deep=1,
                         array_type=array_type)
    array.SetName(name)
    (image.GetCellData() if cells else image.GetPointData()).SetScalars(array)
    return image


def array_view(image):
    """A writable numpy view of the image's scalars (point or cell data)."""
    scalars = image.GetPointData().GetScalars() or image.GetCellData().GetScalars()
    return scalars, vtk_to_numpy(scalars)


def piecewise(points, clamping=True, function=None):
    """(x, y[, midpoint, sharpness]) points into a (new) vtkPiecewiseFunction."""
    function = function or vtk.vtkPiecewiseFunction()
    function.RemoveAllPoints()
    for p in points:
        function.AddPoint(*p)
    function.SetClamping(1 if clamping else 0)
    return function


def colors(points, function=None):
    function = function or vtk.vtkColorTransferFunction()
    function.RemoveAllPoints()
    for p in points:
        function.AddRGBPoint(*p)
    return function


def transfer2d(width, height, boxes):
    """A 2D transfer function (RGBA float image, scalar along x, gradient
    magnitude along y): zero except the given boxes (fractions of the axes
    and their RGBA)."""
    image = vtk.vtkImageData()
    image.SetDimensions(width, height, 1)
    rgba = np.zeros((height, width, 4), np.float32)
    for x0, x1, y0, y1, r, g, b, a in boxes:
        rgba[int(y0 * height):max(int(y1 * height), int(y0 * height) + 1),
             int(x0 * width):max(int(x1 * width), int(x0 * width) + 1)] = (r, g, b, a)
    array = numpy_to_vtk(rgba.reshape(-1, 4), deep=1, array_type=vtk.VTK_FLOAT)
    image.GetPointData().SetScalars(array)
    return image


def direction_matrix(kind, a, b, c=0):
    """A direction matrix (9 values, row-major): 'rotation' by a, b, c
    degrees about x, y, z; 'permutation' number a (of 6) of the axes with
    sign pattern b (of 8)."""
    if kind == "rotation":
        t = vtk.vtkTransform()
        t.RotateX(a)
        t.RotateY(b)
        t.RotateZ(c)
        m = t.GetMatrix()
        return [m.GetElement(i, j) for i in range(3) for j in range(3)]
    import itertools
    order = list(itertools.permutations(range(3)))[a % 6]
    out = [0.0] * 9
    for i in range(3):
        out[3 * i + order[i]] = -1.0 if (b >> i) & 1 else 1.0
    return out


def transform(volume, kind, rotate=(0, 0, 0), scale=(1, 1, 1), translate=(0, 0, 0), size=1.0):
    """The volume's own transform: a user matrix (translate, rotate, scale),
    or vtkProp3D's scale, orientation or position (translations in
    hundredths of `size`)."""
    offset = [v * size / 100.0 for v in translate]
    if kind == "matrix":
        t = vtk.vtkTransform()
        t.Translate(*offset)
        t.RotateX(rotate[0])
        t.RotateY(rotate[1])
        t.RotateZ(rotate[2])
        t.Scale(*scale)
        volume.SetUserMatrix(t.GetMatrix())
    elif kind == "scale":
        volume.SetScale(*scale)
    elif kind == "orientation":
        volume.SetOrientation(*rotate)
    elif kind == "position":
        volume.SetPosition(*offset)


def plane(origin, normal):
    p = vtk.vtkPlane()
    p.SetOrigin(*origin)
    p.SetNormal(*normal)
    return p


def place_camera(renderer, bounds, direction, distance, parallel=False, angle=30.0, roll=0.0,
                 inside=None):
    """Camera looking at the centre of `bounds` from `direction` at
    `distance` times the bounds' diagonal; `inside` (fractions of the bounds)
    puts it inside the volume instead, looking along -direction."""
    camera = renderer.GetActiveCamera()
    centre = np.array([(bounds[2 * i] + bounds[2 * i + 1]) / 2.0 for i in range(3)])
    size = np.array([bounds[2 * i + 1] - bounds[2 * i] for i in range(3)])
    diagonal = max(float(np.linalg.norm(size)), 1e-300)
    d = np.array(direction, float)
    d /= np.linalg.norm(d)
    up = (0.0, 0.0, 1.0) if abs(d[2]) < 0.9 else (0.0, 1.0, 0.0)
    if inside is not None:
        position = np.array([bounds[2 * i] + inside[i] * size[i] for i in range(3)])
        focal = position - d * diagonal * 0.5
    else:
        position, focal = centre + d * distance * diagonal, centre
    camera.SetFocalPoint(*focal)
    camera.SetPosition(*position)
    camera.SetViewUp(*up)
    camera.SetViewAngle(angle)
    camera.SetParallelProjection(1 if parallel else 0)
    camera.SetParallelScale(0.6 * diagonal)
    camera.Roll(roll)
    if inside is not None:
        camera.SetClippingRange(diagonal * 1e-3, diagonal * 4.0)
    else:
        renderer.ResetCameraClippingRange(*bounds)
    return camera


class Context(object):
    """What a scene builds on: the window, the mapper of this mode, and
    whether it is BrickVertex's (settings only that mapper has)."""

    def __init__(self, window, mode):
        self.window, self.mode = window, mode
        self.ours = mode in ("bv", "bv-noskip", "factory")
        self.mappers = []
        self.mapper = self.new_mapper()
        self.renderers = []

    def new_mapper(self):
        """Another mapper of this mode (scenes with several volumes)."""
        if self.mode in ("vtk", "vtk2"):
            mapper = vtk.vtkOpenGLGPUVolumeRayCastMapper()
        elif self.mode == "factory":
            factory = brickvertex.vtkBrickVertexObjectFactory
            factory.EnableGPUMapperOverride()
            mapper = vtk.vtkGPUVolumeRayCastMapper()
            factory.DisableGPUMapperOverride()
            if mapper.GetClassName() != "vtkBrickVertexVolumeMapper":
                raise RuntimeError("the factory override made a %s" % mapper.GetClassName())
        else:
            mapper = brickvertex.vtkBrickVertexVolumeMapper()
            if self.mode == "bv-noskip":
                mapper.SetEmptySpaceSkipping(False)
        self.mappers.append(mapper)
        return mapper

    def renderer(self, viewport=(0, 0, 1, 1), background=(0, 0, 0)):
        r = vtk.vtkRenderer()
        r.SetViewport(*viewport)
        r.SetBackground(*background)
        self.window.AddRenderer(r)
        self.renderers.append(r)
        return r

    def skip_setting(self, name, *args):
        """A BrickVertex-only setting (brick size, leaping), on our mapper."""
        if self.ours:
            getattr(self.mapper, name)(*args)

    def done(self):
        for mapper in self.mappers:
            mapper.ReleaseGraphicsResources(self.window)
        for r in self.renderers:
            self.window.RemoveRenderer(r)
        self.renderers = []


def gl_errors(window):
    """Pending OpenGL errors of the window's context (and clears them)."""
    global _gl
    _gl = _gl or ctypes.CDLL("libGL.so.1")
    window.MakeCurrent()
    errors = []
    for _ in range(16):
        error = _gl.glGetError()
        if not error:
            break
        errors.append(int(error))
    return errors


def grab(window, path, background=(0, 0, 0)):
    """The frame just rendered (no re-render) as a PNG file. Returns (path,
    SHA-1 of its RGB pixels, pixels that differ from `background`)."""
    import hashlib
    capture = vtk.vtkWindowToImageFilter()
    capture.SetInput(window)
    capture.SetInputBufferTypeToRGB()
    capture.ReadFrontBufferOff()
    capture.ShouldRerenderOff()
    capture.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(capture.GetOutputPort())
    writer.Write()
    rgb = vtk_to_numpy(capture.GetOutput().GetPointData().GetScalars())
    covered = int(np.count_nonzero((rgb != np.array(background, rgb.dtype)).any(axis=1)))
    return path, hashlib.sha1(rgb.tobytes()).hexdigest(), covered


def mapper_state(mapper):
    if not mapper.IsA("vtkBrickVertexVolumeMapper"):
        return {}
    return {"skipping": bool(mapper.GetSkippingActive()), "reason": mapper.GetFallbackReason(),
            "bricks": mapper.GetNumberOfBricks(), "visible": mapper.GetNumberOfVisibleBricks(),
            "brick_size": mapper.GetBrickSize(), "leaping": bool(mapper.GetInteriorLeapingActive())}


def message_key(message):
    """A VTK message reduced to what two mappers printing the same thing
    share: no object address, no line numbers (neither VTK's nor the GLSL
    compiler's "0:278(2)", which move where this mapper inserts its code), no
    shader listing (VTK prints a failed shader's whole source, which differs
    where this mapper edits the program)."""
    import re
    text = bvscenes.message_text(message)
    text = text.split("\n: 1: ")[0]
    text = re.sub(r"\b\d+:\d+\(\d+\)", "N:N(N)", text)
    return re.sub(r"line \d+", "line N", " ".join(text.split())).rstrip(" :")[:300]


def render_step(ctx, entry, out, step, label, again):
    window = ctx.window
    t0 = time.time()
    window.Render()
    name = "%s-%d%s" % (ctx.mode, step, "abcdefgh"[again])
    entry["background"] = [int(round(255 * c)) for c in ctx.renderers[0].GetBackground()] \
        if ctx.renderers else [0, 0, 0]
    png, sha1, covered = grab(window, os.path.join(out, name + ".png"), entry["background"])
    frame = {"png": png, "sha1": sha1, "covered": covered, "step": step, "label": label,
             "ms": round(1000.0 * (time.time() - t0), 1), "gl_errors": gl_errors(window)}
    frame.update(mapper_state(ctx.mapper))
    if len(ctx.mappers) > 1:
        frame["mappers"] = [mapper_state(m) for m in ctx.mappers]
    entry["frames"].append(frame)


def render_mode(scene, window, mode, out, result, write):
    """Run `scene` with a mapper of `mode`. Every step (yield) is rendered
    twice and both frames are kept: the first after an edit, the second with
    whatever the mapper cached from the first (VTK's regression tests capture
    by rendering again)."""
    entry = {"mode": mode, "frames": [], "messages": [], "finished": False}
    result["modes"].append(entry)
    start = time.time()
    with bvtest.VTKOutput() as output:
        ctx = Context(window, mode)
        for step, label in enumerate(scene(ctx)):
            for again in range(RENDERS_PER_STEP):
                render_step(ctx, entry, out, step, label, again)
                write()
        ctx.done()
    entry["messages"] = sorted(set(message_key(m) for m in output.errors + output.warnings))
    entry["seconds"] = round(time.time() - start, 2)
    entry["finished"] = True
    write()


def compare_frame(test, reference, background):
    """The project's comparison (bvtest.compare: bv-image-compare) of two
    frames. Frames whose RGB pixels are bit-identical (same SHA-1) pass
    without starting the tool (about a second each on a loaded machine):
    every limit of the rule holds trivially for them."""
    if test.get("sha1") and test.get("sha1") == reference.get("sha1"):
        return {"passed": True, "covered": test["covered"], "identical_fraction": 1.0, "major_fraction": 0.0,
                "max_difference": 0, "psnr": 1e999, "reason": "", "bit_identical": True}
    return bvtest.compare(test["png"], reference["png"], test["png"][:-4] + ".diff.png", min_covered=0,
                          background=background)


def compare_modes(result, test_mode, reference_mode, background):
    """Per frame, compare_frame of test_mode against reference_mode."""
    modes = {m["mode"]: m for m in result["modes"]}
    return [compare_frame(a, b, background)
            for a, b in zip(modes[test_mode]["frames"], modes[reference_mode]["frames"])]


def image_compare_tool():
    """bv-image-compare of the build that `brickvertex` comes from."""
    if not os.environ.get("BRICKVERTEX_IMAGE_COMPARE"):
        build = os.path.dirname(brickvertex.__file__)
        for _ in range(6):
            build = os.path.dirname(build)
            if os.path.exists(os.path.join(build, "bin", "bv-image-compare")):
                os.environ["BRICKVERTEX_IMAGE_COMPARE"] = os.path.join(build, "bin", "bv-image-compare")
                break


def main(scene, background=(0, 0, 0), size=(96, 96)):
    """scene.py [--modes vtk,bv] [--out DIR]: render, write OUT/result.json.
    Without --out (a reproducer run by hand) it also compares every other
    mode's frames with the first's and exits 1 if any differ, or if a mode
    printed VTK messages or left GL errors the first did not."""
    args = sys.argv[1:]
    modes = (args[args.index("--modes") + 1] if "--modes" in args else "vtk,bv").split(",")
    by_hand = "--out" not in args
    out = args[args.index("--out") + 1] if not by_hand else os.path.splitext(
        os.path.abspath(sys.argv[0]))[0] + "-out"
    os.makedirs(out, exist_ok=True)
    window = bvtest.render_window(*size)
    result = {"modes": [], "size": list(size)}
    path = os.path.join(out, "result.json")

    def write():
        with open(path + ".tmp", "w") as f:
            json.dump(result, f)
        os.replace(path + ".tmp", path)

    for mode in modes:
        render_mode(scene, window, mode, out, result, write)
    if not by_hand:
        return
    image_compare_tool()
    background = [int(round(255 * c)) for c in background]
    failed = False
    reference = result["modes"][0]
    for other in result["modes"][1:]:
        for k, c in enumerate(compare_modes(result, other["mode"], reference["mode"], background)):
            state = {key: other["frames"][k].get(key) for key in ("skipping", "reason", "visible",
                                                                   "bricks")}
            print("frame %d %s vs %s: %s %s" % (k, other["mode"], reference["mode"],
                                                 bvtest.summary(c), state))
            failed |= not c["passed"]
            extra = set(other["frames"][k]["gl_errors"]) - set(reference["frames"][k]["gl_errors"])
            if extra:
                print("frame %d %s: GL errors left %s" % (k, other["mode"], sorted(extra)))
                failed = True
        extra = [m for m in other["messages"] if m not in reference["messages"]]
        if extra:
            print("%s printed what %s did not:\n  %s" % (other["mode"], reference["mode"],
                                                       "\n  ".join(extra)))
            failed = True
    print("images and state in %s" % out)
    sys.exit(1 if failed else 0)
# ---- end of the bvfuzz runtime ----

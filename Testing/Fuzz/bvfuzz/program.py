"""A spec (bvfuzz.strategies) as a standalone scene program: the runtime
(runtime.py, inlined) followed by explicit VTK calls, so the program the
fuzzer runs in a child process and the reproducer it writes for a failing
case are the same text. Run one by hand with `./run python scene.py`
(renders VTK's mapper and BrickVertex's, compares, exit 1 on a difference)
or `--modes vtk,vtk2,bv-noskip,factory`."""
import json
import os

RUNTIME = os.path.join(os.path.dirname(os.path.abspath(__file__)), "runtime.py")

BLEND_METHODS = {"composite": "Composite", "mip": "MaximumIntensity", "minip": "MinimumIntensity",
                 "additive": "Additive", "average": "AverageIntensity", "isosurface": "IsoSurface",
                 "slice": "Slice"}


def r(value):
    """A literal that reads back exactly."""
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (list, tuple)):
        return "(" + ", ".join(r(v) for v in value) + ("," if len(value) == 1 else "") + ")"
    return repr(value)


class Emitter(object):
    def __init__(self, spec):
        self.spec = spec
        self.lines = []
        d = spec["data"]
        self.ncomp = len(d["components"])
        self.independent = d["independent"] or self.ncomp == 1
        # The component VTK's opacity function reads when components are
        # dependent: the second of two, the fourth of four.
        self.opacity_component = 0 if self.independent else {2: 1, 4: 3}.get(self.ncomp, 0)

    def line(self, text, indent=1):
        self.lines.append("    " * indent + text)

    def value(self, t, component=None):
        """t (0 = lo, 1 = hi of the component) in the data's value space."""
        c = self.spec["data"]["components"][self.opacity_component if component is None else component]
        lo, hi = float(c["lo"]), float(c["hi"])
        return lo + t * (hi - lo)

    def gradient_scale(self, component):
        c = self.spec["data"]["components"][component]
        spacing = min(abs(s) for s in self.spec["data"]["spacing"])
        return (float(c["hi"]) - float(c["lo"])) / spacing

    def opacity_points(self, opacity, component):
        return [[self.value(p[0], component)] + p[1:] for p in opacity["points"]]

    def data(self, pattern=None, seed=None, name="image"):
        d = self.spec["data"]
        shape = tuple(reversed(d["dims"]))
        comps = []
        for i, c in enumerate(d["components"]):
            comps.append("component(%s, %r, %d, %s, %s, %r, %s)" % (
                r(shape), pattern or c["pattern"], (seed if seed is not None else c["seed"]) + i,
                r(c["lo"]), r(c["hi"]), d["type"], r([tuple(s) for s in c["specials"]])))
        direction = "None"
        if d["direction"]:
            direction = "direction_matrix(%s)" % ", ".join(r(v) for v in d["direction"])
        self.line("%s = make_image([%s],\n        cells=%r, spacing=%s, origin=%s, direction=%s)" % (
            name, ",\n        ".join(comps), d["cells"], r(d["spacing"]), r(d["origin"]), direction))

    def blend(self, blend, contours, average=None):
        self.line("mapper.SetBlendModeTo%s()" % BLEND_METHODS[blend])
        if blend == "isosurface":
            values = [self.value(t) for t in contours]
            self.line("prop.GetIsoSurfaceValues().SetNumberOfContours(%d)" % len(values))
            for i, v in enumerate(values):
                self.line("prop.GetIsoSurfaceValues().SetValue(%d, %s)" % (i, r(v)))
        if blend == "average" and average:
            self.line("mapper.SetAverageIPScalarRange(%s, %s)" % (r(self.value(average[0])),
                                                                 r(self.value(average[1]))))
        if blend == "slice":
            self.line("prop.SetSliceFunction(plane(centre, (1, 2, 3)))")

    def transform(self, t):
        if t:
            self.line("transform(volume, %r, rotate=%s, scale=%s, translate=%s, size=diagonal)" % (
                t["kind"], r(t.get("rotate", [0, 0, 0])), r(t.get("scale", [1.0, 1.0, 1.0])),
                r(t.get("translate", [0, 0, 0]))))

    def property(self):
        p = self.spec["property"]
        self.line("prop = vtk.vtkVolumeProperty()")
        self.line("prop.SetIndependentComponents(%d)" % (1 if self.spec["data"]["independent"] else 0))
        self.line("prop.SetInterpolationTypeTo%s()" % p["interpolation"].capitalize())
        self.line("otf, ctf, gtf = [], [], []")
        for i, c in enumerate(p["components"]):
            comp = i if self.independent else self.opacity_component
            o = c["opacity"]
            self.line("otf.append(piecewise(%s, clamping=%r))  # %s" % (
                r([tuple(q) for q in self.opacity_points(o, comp)]), o["clamping"], o["shape"]))
            color_comp = i if self.independent else 0
            self.line("ctf.append(colors(%s))" % r([(self.value(q[0], color_comp),) + tuple(q[1:])
                                                    for q in c["color"]]))
            self.line("prop.SetScalarOpacity(%d, otf[-1])" % i)
            self.line("prop.SetColor(%d, ctf[-1])" % i)
            if c["gradient"]:
                scale = self.gradient_scale(comp)
                self.line("gtf.append(piecewise(%s))" % r([(g * scale, a) for g, a in c["gradient"]]))
                self.line("prop.SetGradientOpacity(%d, gtf[-1])" % i)
            if p["disable_gradient"]:
                self.line("prop.SetDisableGradientOpacity(%d, 1)" % i)
            if c["weight"] != 1.0:
                self.line("prop.SetComponentWeight(%d, %s)" % (i, r(c["weight"])))
            self.line("prop.SetShade(%d, %d)" % (i, 1 if p["shade"] else 0))
            if p["shade"]:
                a, dif, s, power = p["lighting"]
                self.line("prop.SetAmbient(%d, %s); prop.SetDiffuse(%d, %s); prop.SetSpecular(%d, %s); "
                          "prop.SetSpecularPower(%d, %s)" % (i, r(a), i, r(dif), i, r(s), i, r(float(power))))
            if p["unit_distance"] != 1.0:
                self.line("prop.SetScalarOpacityUnitDistance(%d, %s)" % (
                    i, r(p["unit_distance"] * min(abs(v) for v in self.spec["data"]["spacing"]))))
            if p["tf2d"]:
                self.line("prop.SetTransferFunction2D(%d, transfer2d(%d, %d, %s))" % (
                    i, p["tf2d"]["size"][0], p["tf2d"]["size"][1], r([tuple(b) for b in p["tf2d"]["boxes"]])))
        if p["tf2d"]:
            self.line("prop.SetTransferFunctionModeTo2D()")

    def mapper(self):
        m = self.spec["mapper"]
        self.blend(m["blend"], m["contours"], m["average"])
        kind, value = m["sample"]
        spacing = min(abs(v) for v in self.spec["data"]["spacing"])
        if kind == "fixed":
            self.line("mapper.SetAutoAdjustSampleDistances(0)")
            self.line("mapper.SetSampleDistance(%s)" % r(value * spacing))
        elif kind == "lock":
            self.line("mapper.SetAutoAdjustSampleDistances(0)")
            self.line("mapper.SetLockSampleDistanceToInputSpacing(1)")
        elif kind == "auto":
            self.line("mapper.SetAutoAdjustSampleDistances(1)")
            self.line("mapper.SetSampleDistance(%s)" % r(value * spacing))
        if m["image_sample_distance"] != 1.0:
            self.line("mapper.SetImageSampleDistance(%s)" % r(m["image_sample_distance"]))
        if m["jitter"]:
            self.line("mapper.SetUseJittering(1)")
        if m["cropping"]:
            self.line("mapper.SetCropping(1)")
            self.line("mapper.SetCroppingRegionPlanes(*fractions_of(image.GetBounds(), %s))" % r(
                m["cropping"]["planes"]))
            flags = m["cropping"]["flags"]
            if isinstance(flags, int):
                self.line("mapper.SetCroppingRegionFlags(%d)" % flags)
            else:
                self.line("mapper.SetCroppingRegionFlagsTo%s()" % flags)
        for origin, normal in m["clipping"]:
            if normal == [0, 0, 0]:
                normal = [0, 0, 1]
            self.line("mapper.AddClippingPlane(plane(point_in(bounds, %s), %s))" % (r(origin), r(normal)))
        if m["partitions"]:
            self.line("mapper.SetPartitions(%d, %d, %d)" % tuple(m["partitions"]))
        if m["final_color"]:
            self.line("mapper.SetFinalColorWindow(%s); mapper.SetFinalColorLevel(%s)" % (
                r(m["final_color"][0]), r(m["final_color"][1])))
        bv = self.spec["bv"]
        self.line("ctx.skip_setting('SetBrickSize', %d)" % bv["brick"])
        self.leaping(bv["leaping"])

    def leaping(self, mode):
        if mode == "off":
            self.line("ctx.skip_setting('SetInteriorLeaping', False)")
        elif mode == "forced":
            self.line("ctx.skip_setting('SetInteriorLeaping', True)")
            self.line("ctx.skip_setting('SetInteriorLeapingThreshold', -1.0)")
        else:
            self.line("ctx.skip_setting('SetInteriorLeaping', True)")
            self.line("ctx.skip_setting('SetInteriorLeapingThreshold', 0.05)")

    def scene(self):
        s = self.spec
        bg = s["background"]
        self.line("window = ctx.window")
        self.line("mapper = ctx.mapper")
        self.data()
        self.property()
        self.line("volume = vtk.vtkVolume()")
        self.line("volume.SetMapper(mapper)")
        self.line("volume.SetProperty(prop)")
        self.line("mapper.SetInputData(image)")
        self.line("bounds = image.GetBounds()")
        self.line("diagonal = max(1e-300, float(np.linalg.norm(np.subtract(bounds[1::2], bounds[0::2]))))")
        self.line("centre = [(bounds[2 * i] + bounds[2 * i + 1]) / 2.0 for i in range(3)]")
        self.transform(s["volume"])
        self.line("bounds = volume.GetBounds()  # after the volume's transform")
        self.mapper()
        viewports = {"one": [(0, 0, 1, 1)], "two": [(0, 0, 0.5, 1), (0.5, 0, 1, 1)],
                     "two-peeled": [(0, 0, 0.5, 1), (0.5, 0, 1, 1)]}[s["viewports"]]
        c = s["camera"]
        if s["viewports"] == "two-peeled" or s["geometry"] == "translucent":
            self.line("window.SetAlphaBitPlanes(1)")
        self.line("renderers = []")
        for k, viewport in enumerate(viewports):
            self.line("renderers.append(ctx.renderer(%s, background=%s))" % (r(viewport), r(bg)))
            self.line("renderers[-1].AddVolume(volume)")
            direction = c["direction"] if k == 0 else [-v for v in c["direction"]]
            self.line("place_camera(renderers[-1], bounds, %s, %s, parallel=%r, angle=%s, roll=%s, inside=%s)" % (
                r(direction), r(c["distance"]), c["parallel"], r(c["angle"]), r(float(c["roll"])),
                r(c["inside"]) if c["inside"] else "None"))
        peeled = s["viewports"] == "two-peeled"
        if s["geometry"] != "none" or peeled:
            self.line("sphere = vtk.vtkSphereSource()")
            self.line("sphere.SetCenter(*point_in(bounds, (0.4, 0.5, 0.6)))")
            self.line("sphere.SetRadius(0.2 * diagonal)")
            self.line("actor = vtk.vtkActor()")
            self.line("actor.SetMapper(vtk.vtkPolyDataMapper())")
            self.line("actor.GetMapper().SetInputConnection(sphere.GetOutputPort())")
            self.line("actor.GetProperty().SetColor(0.2, 0.8, 0.4)")
            translucent = s["geometry"] == "translucent" or (peeled and s["geometry"] == "none")
            if translucent:
                self.line("actor.GetProperty().SetOpacity(0.4)")
            self.line("renderers[-1].AddActor(actor)")
            if translucent:
                self.line("renderers[-1].SetUseDepthPeeling(1)")
            if peeled:
                self.line("renderers[-1].SetUseDepthPeeling(1)")
                self.line("renderers[-1].SetUseDepthPeelingForVolumes(1)")
        self.line("yield 'initial'")
        for k, e in enumerate(s["edits"]):
            self.edit(e)
            self.line("yield %r" % ("edit %d: %s" % (k + 1, e["kind"])))

    def edit(self, e):
        kind = e["kind"]
        self.line("# edit: %s" % kind)
        if kind == "opacity":
            comp = e["component"] if self.independent else self.opacity_component
            self.line("piecewise(%s, clamping=%r, function=otf[%d])" % (
                r([tuple(q) for q in self.opacity_points(e["opacity"], comp)]), e["opacity"]["clamping"],
                e["component"]))
        elif kind == "opacity-point":
            comp = e["component"] if self.independent else self.opacity_component
            self.line("otf[%d].AddPoint(%s, %s)" % (e["component"], r(self.value(e["point"][0], comp)),
                                                   r(e["point"][1])))
        elif kind == "color":
            self.line("colors(%s, function=ctf[0])" % r([(self.value(q[0], 0),) + tuple(q[1:])
                                                          for q in e["color"]]))
        elif kind == "camera":
            self.line("for r_ in renderers:")
            self.line("r_.GetActiveCamera().%s(%s)" % tuple(e["move"]), 2)
            if not self.spec["camera"]["inside"]:
                self.line("r_.ResetCameraClippingRange(*bounds)", 2)
        elif kind == "blend":
            self.blend(e["blend"], e["contours"], [0.2, 0.8])
        elif kind == "shade":
            for i in range(len(self.spec["property"]["components"])):
                self.line("prop.SetShade(%d, 1 - prop.GetShade(%d))" % (i, i))
        elif kind == "interpolation":
            self.line("prop.SetInterpolationType(1 - prop.GetInterpolationType())")
        elif kind == "gradient":
            self.line("if not gtf:")
            self.line("gtf.append(piecewise(%s))" % r([(0.0, 0.0), (0.3 * self.gradient_scale(0), 1.0)]), 2)
            self.line("prop.SetGradientOpacity(0, gtf[-1])", 2)
            self.line("else:")
            self.line("prop.SetDisableGradientOpacity(0, 1 - prop.GetDisableGradientOpacity(0))", 2)
        elif kind == "mode2d":
            self.line("if prop.GetTransferFunction2D(0) is None:")
            self.line("prop.SetTransferFunction2D(0, transfer2d(32, 16, ((0.3, 1.0, 0.0, 1.0, 1.0, 0.5, 0.2, 0.8),)))", 2)
            self.line("prop.SetTransferFunctionMode(1 - prop.GetTransferFunctionMode())")
        elif kind == "independent":
            self.line("prop.SetIndependentComponents(1 - prop.GetIndependentComponents())")
        elif kind == "data-values":
            self.line("scalars, values = array_view(mapper.GetInput())")
            self.line("set_region(mapper.GetInput(), values, %s, %s)" % (r(e["region"]), r(self.value(e["t"], 0))))
            self.line("scalars.Modified()")
        elif kind == "data-replace":
            self.data(pattern=e["pattern"], seed=e["seed"], name="replacement")
            self.line("mapper.SetInputData(replacement)")
        elif kind == "cropping":
            self.line("mapper.SetCropping(1 - mapper.GetCropping())")
            self.line("mapper.SetCroppingRegionPlanes(*fractions_of(image.GetBounds(), %s))" % r(e["planes"]))
        elif kind == "clipping":
            if e["clear"]:
                self.line("mapper.RemoveAllClippingPlanes()")
            else:
                normal = e["plane"][1] if e["plane"][1] != [0, 0, 0] else [1, 0, 0]
                self.line("mapper.AddClippingPlane(plane(point_in(bounds, %s), %s))" % (
                    r(e["plane"][0]), r(normal)))
        elif kind == "sample-distance":
            self.line("mapper.SetAutoAdjustSampleDistances(0)")
            self.line("mapper.SetSampleDistance(%s)" % r(e["value"] * min(abs(v) for v in self.spec["data"]["spacing"])))
        elif kind == "partitions":
            self.line("mapper.SetPartitions(%d, %d, %d)" % tuple(e["partitions"]))
        elif kind == "volume-transform":
            self.transform(e["transform"] or {"kind": "position", "translate": [0, 0, 0]})
        elif kind == "brick-size":
            self.line("ctx.skip_setting('SetBrickSize', %d)" % e["size"])
        elif kind == "leaping":
            self.leaping(e["leaping"])
        elif kind == "unit-distance":
            self.line("prop.SetScalarOpacityUnitDistance(0, %s)" % r(
                e["value"] * min(abs(v) for v in self.spec["data"]["spacing"])))
        else:
            raise ValueError("unknown edit %r" % kind)


def features(spec):
    """The features of a spec, as short tags (the summary's rows)."""
    d, p, m = spec["data"], spec["property"], spec["mapper"]
    tags = ["type:" + d["type"], "components:%d%s" % (len(d["components"]),
                                                      "" if len(d["components"]) == 1 else
                                                      (" independent" if d["independent"] else " dependent")),
            "blend:" + m["blend"], "interpolation:" + p["interpolation"], "brick:%d" % spec["bv"]["brick"],
            "leaping:" + spec["bv"]["leaping"], "spacing:" + d["spacing_kind"], "origin:" + d["origin_kind"],
            "viewports:" + spec["viewports"], "geometry:" + spec["geometry"], "sample:" + m["sample"][0]]
    tags += ["range:%s" % c["range"] for c in d["components"]]
    tags += ["opacity:%s" % c["opacity"]["shape"] for c in p["components"]]
    flags = [("cell-data", d["cells"]), ("specials", any(c["specials"] for c in d["components"])),
             ("direction", d["direction"]), ("gradient-opacity", any(c["gradient"] for c in p["components"])),
             ("tf2d", p["tf2d"]), ("shade", p["shade"]), ("cropping", m["cropping"]),
             ("clipping", m["clipping"]), ("jitter", m["jitter"]), ("partitions", m["partitions"]),
             ("image-sample-distance", m["image_sample_distance"] != 1.0), ("final-color", m["final_color"]),
             ("volume-transform", spec["volume"]), ("camera-inside", spec["camera"]["inside"]),
             ("parallel", spec["camera"]["parallel"]), ("no-clamping", any(not c["opacity"]["clamping"]
                                                                          for c in p["components"])),
             ("edits", spec["edits"])]
    tags += [name for name, on in flags if on]
    tags += sorted(set("edit:" + e["kind"] for e in spec["edits"]))
    tags.append("dims:%s" % ("tiny" if min(d["dims"]) <= 3 else "large" if max(d["dims"]) > 64 else "small"))
    return sorted(set(tags))


def program(spec, title="bvfuzz scene", filename="scene.py"):
    """The scene program's full text."""
    emitter = Emitter(spec)
    emitter.scene()
    with open(RUNTIME) as f:
        runtime = f.read()
    return "\n".join([
        "#!/usr/bin/env python3",
        '"""%s. Generated by Testing/Fuzz (bvfuzz); run it with' % title,
        "`./run python %s` (VTK's mapper, then BrickVertex's;" % filename,
        "compares every frame by the project's rule, exit 1 on a difference), or with",
        "`--modes vtk,vtk2,bv,bv-noskip,factory` to choose the mappers.",
        "",
        "Spec: %s" % json.dumps(spec, sort_keys=True).replace("\\", "\\\\"),
        "Features: %s" % ", ".join(features(spec)),
        '"""',
        runtime,
        "",
        "def fractions_of(bounds, f):",
        "    return [bounds[2 * (i // 2)] + f[i] * (bounds[2 * (i // 2) + 1] - bounds[2 * (i // 2)]) for i in range(6)]",
        "",
        "",
        "def point_in(bounds, f):",
        "    return [bounds[2 * i] + f[i] * (bounds[2 * i + 1] - bounds[2 * i]) for i in range(3)]",
        "",
        "",
        "def set_region(image, values, region, value):",
        '    """Set a box of the scalars (fractions of each axis) to value."""',
        "    dims = [max(1, n - 1) for n in image.GetDimensions()] if image.GetCellData().GetScalars() \\",
        "        else list(image.GetDimensions())",
        "    grid = values.reshape(dims[2], dims[1], dims[0], -1)",
        "    lo = [int(min(region[2 * i], region[2 * i + 1]) * dims[i]) for i in range(3)]",
        "    hi = [max(lo[i] + 1, int(max(region[2 * i], region[2 * i + 1]) * dims[i])) for i in range(3)]",
        "    if np.issubdtype(grid.dtype, np.integer):",
        "        # A float at the end of a 64-bit range rounds past it (2^64 for uint64).",
        "        info = np.iinfo(grid.dtype)",
        "        value = min(max(int(value), int(info.min)), int(info.max))",
        "    grid[lo[2]:hi[2], lo[1]:hi[1], lo[0]:hi[0]] = value",
        "",
        "",
        "def scene(ctx):",
        "\n".join(emitter.lines),
        "",
        "",
        'if __name__ == "__main__":',
        "    main(scene, background=%s, size=%s)" % (r(spec["background"]), r(spec["window"])),
        "",
    ])

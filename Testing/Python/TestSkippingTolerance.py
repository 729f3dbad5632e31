"""SetSkippingTolerance (issue 14): skipping faint bricks within a guaranteed
per-pixel error.

Scenes with faint tails (opacities of 0.001-0.02 over much of the data range,
as editors leave them): generated phantoms, randomized ones (transfer
function, camera, shading, sample distance drawn from a seed) and, with the
"data" argument, the shared data sets. For each, VTK's
vtkOpenGLGPUVolumeRayCastMapper renders the exact frame and this mapper
renders at tolerances 0, 1, 2, 4 and 8 /255; checked:
- tolerance 0 renders VTK's image (the project's comparison) and reports
  GetLastSkippingError() == 0;
- at every tolerance e, no pixel channel differs from VTK's by more than e
  (max difference in grey levels <= e * 255) and GetLastSkippingError() <= e;
- the tolerance does something: at 8/255 the mapper takes fewer samples than
  at 0 (sample counting) on every faint-tail scene.
Every other blend mode (and composite with gradient opacity, and a volume
split into texture blocks, where VTK casts one ray per block) stays exact at
8/255 with GetLastSkippingError() == 0.
"""
import random
import sys

import vtk  # noqa: F401
from vtkmodules.vtkIOXML import vtkXMLImageDataReader
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper

import bvscenes
import bvtest

TOLERANCES = [0, 1, 2, 4, 8]  # grey levels: tolerance = level / 255

# Editor-style functions in phantom value space: a long faint tail, then the
# material of interest.
TAIL = [(0, 0.0), (20, 0.0), (24, 0.004), (150, 0.008), (190, 0.02), (215, 0.6), (255, 0.9)]
TAIL_LOW = [(0, 0.0), (10, 0.0), (12, 0.001), (200, 0.002), (230, 0.5), (255, 0.8)]


def count_samples(scene, mapper):
    """Samples the mapper takes for the scene's current frame (a counting
    frame, never timed)."""
    mapper.SampleCountingOn()
    scene.volume.SetMapper(mapper)
    scene.window.Render()
    count = mapper.GetLastSampleCount()
    mapper.SampleCountingOff()
    return count


def run_scene(name, scene, setup=None):
    """Tolerances 0..8/255 against VTK's frame; returns failures."""
    failures = []
    reference = scene.configure(vtkOpenGLGPUVolumeRayCastMapper())
    if setup:
        setup(reference, scene)
    ref_png = scene.render(reference, name + ".vtk")
    samples = {}
    for level in TOLERANCES:
        tolerance = level / 255.0
        mapper = scene.configure(bvscenes.brick_mapper(0))
        # The prior decides the configuration: with cost learning it hangs
        # on this machine's timings, and the sample counts below compare
        # tolerances, not configurations (one switched to another leap
        # state under a loaded suite and took more samples at 8/255).
        mapper.CostLearningOff()
        if setup:
            setup(mapper, scene)
        mapper.SetSkippingTolerance(tolerance)
        test_png = scene.render(mapper, "%s.tol%d" % (name, level))
        result = bvtest.compare(test_png, ref_png, bvtest.temp_path("%s.tol%d.diff.png" % (name, level)),
                                background=scene.background)
        bound = mapper.GetLastSkippingError()
        print("%-28s tolerance %d/255: max %d/255, PSNR %s, bound %.5f (%.2f/255)%s" % (
            name, level, result["max_difference"],
            "inf" if result["psnr"] > 1e300 else "%.1f dB" % result["psnr"], bound, bound * 255,
            "" if not mapper.GetSkippingToleranceReason() else
            " [exact: %s]" % mapper.GetSkippingToleranceReason()))
        if level == 0 and not (result["passed"] and bound == 0.0):
            failures.append("%s: tolerance 0 differs from VTK's (%s, bound %g)" % (
                name, bvtest.summary(result), bound))
        if result["max_difference"] > level:
            failures.append("%s: tolerance %d/255, a pixel is off by %d/255" % (
                name, level, result["max_difference"]))
        if bound > tolerance:
            failures.append("%s: tolerance %d/255, GetLastSkippingError %g above it" % (
                name, level, bound))
        if level in (0, TOLERANCES[-1]):
            samples[level] = count_samples(scene, mapper)
    print("%-28s samples: %d exact, %d at %d/255 (%.2fx fewer)" % (
        name, samples[0], samples[TOLERANCES[-1]], TOLERANCES[-1],
        samples[0] / float(max(samples[TOLERANCES[-1]], 1))))
    if not samples[TOLERANCES[-1]] < samples[0]:
        failures.append("%s: the tolerance skipped nothing (%d samples at 0, %d at %d/255)" % (
            name, samples[0], samples[TOLERANCES[-1]], TOLERANCES[-1]))
    return failures


def random_scene(seed):
    """A phantom with a random faint tail, camera, shading and step."""
    rng = random.Random(seed)
    tail = rng.choice([0.0005, 0.001, 0.003, 0.006, 0.012])
    start = rng.randint(5, 60)
    peak = rng.randint(170, 235)
    points = [(0, 0.0), (start, 0.0), (start + 2, tail), (peak - 25, tail * rng.uniform(1, 3)),
              (peak, rng.uniform(0.3, 0.9)), (255, rng.uniform(0.5, 1.0))]
    image = bvscenes.phantom(rng.choice(["engine", "blobs"]), dims=(72, 64, 56), seed=seed)
    scene = bvscenes.EqualityScene(image, opacity=points, size=(144, 144),
                                   sample_distance=rng.uniform(0.35, 1.2), shade=rng.random() < 0.6,
                                   interpolation=rng.choice(["linear", "linear", "nearest"]),
                                   camera=rng.choice(["outside", "front", "grazing", "parallel"]))
    camera = scene.renderer.GetActiveCamera()
    camera.Azimuth(rng.uniform(-40, 40))
    camera.Elevation(rng.uniform(-30, 30))
    camera.OrthogonalizeViewUp()
    scene.renderer.ResetCameraClippingRange()
    if rng.random() < 0.3:
        scene.property.SetScalarOpacityUnitDistance(rng.uniform(0.5, 3.0))
    return "random-%d" % seed, scene


def data_scene(filename, points):
    """A shared data set with an editor-style faint tail over its range."""
    reader = vtkXMLImageDataReader()
    reader.SetFileName(bvtest.shared_data(filename))
    reader.Update()
    image = reader.GetOutput()
    low, high = image.GetPointData().GetScalars().GetRange()
    scaled = [(low + (high - low) * v / 255.0, a) for v, a in points]
    scene = bvscenes.EqualityScene(image, opacity=[(0, 0.0)], size=(160, 160), sample_distance=0.0)
    scene.opacity.RemoveAllPoints()
    for value, alpha in scaled:
        scene.opacity.AddPoint(value, alpha)
    colour = scene.property.GetRGBTransferFunction()
    colour.RemoveAllPoints()
    for v, r, g, b in bvscenes.COLORS:
        colour.AddRGBPoint(low + (high - low) * v / 255.0, r, g, b)
    spacing = image.GetSpacing()
    scene.sample_distance = 0.5 * min(spacing)
    return filename.split(".")[0], scene


def exact_modes():
    """Every other blend mode, and composite with gradient opacity, ignore
    the tolerance: VTK's image, bound 0."""
    failures = []
    image = bvscenes.phantom("engine", dims=(72, 64, 56))

    def gradient_opacity(mapper, scene):
        gradient = vtk.vtkPiecewiseFunction()
        gradient.AddPoint(0, 0.2)
        gradient.AddPoint(40, 1.0)
        scene.property.SetGradientOpacity(gradient)

    def partitioned(mapper, scene):
        mapper.SetPartitions(2, 1, 2)

    def minimum(mapper, scene):
        # Air (the minimum of most rays) gets some opacity, so pixels are lit.
        mapper.SetBlendModeToMinimumIntensity()
        scene.opacity.AddPoint(0, 0.3)

    cases = [
        ("mip", bvscenes.blend("MaximumIntensity")),
        ("minip", minimum),
        ("additive", bvscenes.blend("Additive")),
        ("average", bvscenes.blend("AverageIntensity")),
        ("iso", bvscenes.blend("IsoSurface", bvscenes.contours(200))),
        ("composite-gradient-opacity", gradient_opacity),
        ("composite-partitioned", partitioned),
    ]
    for name, setup in cases:
        scene = bvscenes.EqualityScene(image, opacity=TAIL, size=(128, 128))
        mapper = scene.configure(bvscenes.brick_mapper(0))
        reference = scene.configure(vtkOpenGLGPUVolumeRayCastMapper())
        setup(reference, scene)
        setup(mapper, scene)
        mapper.SetSkippingTolerance(8 / 255.0)
        result = scene.compare(mapper, "exact-" + name, reference=reference)
        bound = mapper.GetLastSkippingError()
        print("%-28s tolerance 8/255: %s, bound %g [%s]" % (
            name, bvtest.summary(result), bound, mapper.GetSkippingToleranceReason()))
        if name == "composite-partitioned" and "texture blocks" not in mapper.GetSkippingToleranceReason():
            failures.append("partitioned: reason %r" % mapper.GetSkippingToleranceReason())
        if not result["passed"] or bound != 0.0:
            failures.append("%s: not exact at tolerance 8/255 (%s, bound %g)" % (
                name, bvtest.summary(result), bound))
    return failures


def main():
    failures = []
    if "data" in sys.argv[1:]:
        for filename, points in [("engine.vti", TAIL), ("ct_chest.vti", TAIL_LOW),
                                 ("mri_head.vti", TAIL)]:
            failures += run_scene(*data_scene(filename, points))
    else:
        failures += run_scene("engine-tail", bvscenes.EqualityScene(
            bvscenes.phantom("engine", dims=(96, 80, 64)), opacity=TAIL, size=(160, 160)))
        failures += run_scene("blobs-tail-unshaded", bvscenes.EqualityScene(
            bvscenes.phantom("blobs", dims=(80, 80, 64), blobs=25), opacity=TAIL_LOW, size=(160, 160),
            shade=False, sample_distance=0.7))
        for seed in (3, 11, 27):
            failures += run_scene(*random_scene(seed))
        failures += exact_modes()
    bvtest.check(not failures, "\n".join(failures))
    print("every pixel within the tolerance; tolerance 0 and the other modes exact")


if __name__ == "__main__":
    main()

"""vtkBrickVertexVolumeMapper renders what vtkOpenGLGPUVolumeRayCastMapper
renders, at identical settings (same window, camera, sample distance, jitter;
AutoAdjustSampleDistances off), within the project's limits, while really
skipping: skipping active and 0 < visible bricks < bricks (none for the
all-transparent function, all for the all-opaque one).

One case per line, covering cameras (outside, grazing, inside the volume in
air and inside a visible brick, parallel), opacity functions (step, ramp,
narrow band, decreasing, all transparent, all opaque), brick sizes (1 is left
to the unit tests: millions of cubes), data types (uint8, int16, uint16,
float), shading, nearest interpolation, jittering and ImageSampleDistance > 1.
"""
import bvscenes
import bvtest

# (data type, opacity, camera, brick size, options)
CASES = [
    ("uint8", "ramp", "outside", 8, {}),
    ("uint8", "step", "grazing", 16, {}),
    ("uint8", "interior", "front", 4, {}),
    ("uint8", "step", "parallel", 32, {}),
    ("uint8", "decreasing", "outside", 0, {}),
    ("uint8", "ramp", "inside", 8, {}),
    ("uint8", "ramp", "inside-brick", 8, {}),
    ("uint8", "transparent", "outside", 8, {"expect": "none"}),
    ("uint8", "opaque", "outside", 8, {"expect": "all"}),
    ("int16", "ramp", "outside", 8, {}),
    ("int16", "band", "inside", 16, {}),
    ("uint16", "interior", "grazing", 8, {}),
    ("uint16", "decreasing", "parallel", 4, {}),
    ("float", "step", "outside", 8, {}),
    ("float", "ramp", "inside-brick", 16, {}),
    ("uint8", "ramp", "outside", 8, {"shade": False}),
    ("uint8", "band", "outside", 8, {"interpolation": "nearest"}),
    ("uint8", "ramp", "outside", 8, {"jitter": True}),
    ("uint8", "interior", "inside", 8, {"jitter": True}),
    ("uint8", "ramp", "outside", 8, {"image_sample_distance": 2.0}),
    ("float", "band", "parallel", 8, {"image_sample_distance": 3.0, "size": (250, 190)}),
    ("uint8", "ramp", "grazing", 8, {"sample_distance": 2.5}),
]

images = {}
failures = []
for dtype, opacity, camera, brick, options in CASES:
    options = dict(options)
    expect = options.pop("expect", "some")
    isd = options.pop("image_sample_distance", 1.0)
    if dtype not in images:
        images[dtype] = bvscenes.phantom(dtype=dtype)
    scene = bvscenes.EqualityScene(images[dtype], opacity=opacity, dtype=dtype, camera=camera,
                                   **options)
    mapper = scene.configure(bvscenes.brick_mapper(brick))
    mapper.SetImageSampleDistance(isd)
    name = "Equality-%s-%s-%s-%d%s" % (dtype, opacity, camera, brick,
                                       "".join("-%s" % k for k in options) + ("-isd" if isd != 1 else ""))
    reference = scene.configure(bvscenes.vtkOpenGLGPUVolumeRayCastMapper())
    reference.SetImageSampleDistance(isd)
    result = scene.compare(mapper, name, reference=reference,
                           min_covered=0 if expect == "none" else 1)
    total, visible = bvscenes.check_skipping(mapper, name, expect)
    print("%-52s %s  [%d/%d bricks]" % (name, bvtest.summary(result), visible, total))
    if not result["passed"]:
        failures.append(name)
bvtest.check(not failures, "images differ from VTK's: %s" % ", ".join(failures))
print("%d cases equal to vtkOpenGLGPUVolumeRayCastMapper" % len(CASES))

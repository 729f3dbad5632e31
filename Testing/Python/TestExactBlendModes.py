"""Each blend mode with its own exact skipping rule, equal to VTK 9.2's ray
caster (quirks included), on a grey background (additive and independent
average intensity write opaque pixels for every ray: a discarded ray would
show the background):

- composite and additive: bricks with some non-zero opacity;
- maximum intensity: VTK keeps the raw maximum whatever its opacity, so with
  a band around the aluminium the steel (above the band) must not be
  skipped: rays through steel are black in VTK's image;
- minimum intensity: bricks with a non-zero opacity from their minimum up
  (with the air's noise near 0 and a band above it, every brick stays);
- average intensity: bricks meeting AverageIPScalarRange (every in-range
  sample counts, whatever its opacity); the default range skips nothing;
- isosurface: bricks holding a contour value (one and three contours);
- slice: no rule, falls back."""
import bvscenes

image = bvscenes.phantom()
GREY = (40, 44, 52)


def scene(opacity="ramp", **kwargs):
    return lambda: bvscenes.EqualityScene(image, opacity=opacity, camera="outside",
                                          background=GREY, size=(200, 200), **kwargs)


def average_range(low, high):
    return lambda mapper, scene: mapper.SetAverageIPScalarRange(low, high)


def slice_plane(mapper, scene):
    from vtkmodules.vtkCommonDataModel import vtkPlane
    plane = vtkPlane()
    plane.SetOrigin(64, 64, 40)
    plane.SetNormal(0.3, 1, 0.2)
    scene.property.SetSliceFunction(plane)


bvscenes.run_cases([
    ("Blend-composite", scene(), {"setup": bvscenes.blend("Composite")}),
    ("Blend-additive", scene("band"), {"setup": bvscenes.blend("Additive")}),
    ("Blend-additive-interior", scene("interior"), {"setup": bvscenes.blend("Additive")}),
    ("Blend-mip-band", scene("band"), {"setup": bvscenes.blend("MaximumIntensity")}),
    ("Blend-mip-interior", scene("interior"), {"setup": bvscenes.blend("MaximumIntensity")}),
    ("Blend-minip-low", scene([(0, 0.0), (3, 0.05), (60, 0.05), (61, 0.0), (255, 0.0)]),
     {"setup": bvscenes.blend("MinimumIntensity")}),
    ("Blend-minip-decreasing", scene("decreasing"),
     {"setup": bvscenes.blend("MinimumIntensity"), "expect": "all", "min_covered": 0}),
    ("Blend-average-range", scene("ramp"),
     {"setup": bvscenes.blend("AverageIntensity", average_range(150, 255))}),
    ("Blend-average-default", scene("ramp"),
     {"setup": bvscenes.blend("AverageIntensity"), "expect": "all"}),
    ("Blend-iso-one", scene("ramp", shade=True),
     {"setup": bvscenes.blend("IsoSurface", bvscenes.contours(200))}),
    ("Blend-iso-three", scene("ramp", shade=True),
     {"setup": bvscenes.blend("IsoSurface", bvscenes.contours(60, 150, 230))}),
    ("Blend-slice", scene("ramp"),
     {"setup": bvscenes.blend("Slice", slice_plane), "reason": "slice"}),
])

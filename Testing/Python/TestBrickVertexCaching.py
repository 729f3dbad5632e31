"""What re-runs when: brick ranges only on data or scalar changes, or a
brick size outside the range pyramid (4 * 2^k sizes share one build); the cull only when the opacity function (or what changes VTK's
opacity table) changes; neither on camera moves or colour/shading edits. And
after an opacity edit that moves the visible band onto bricks culled before,
the image still equals VTK's."""
import bvscenes
import bvtest

image = bvscenes.phantom()
scene = bvscenes.EqualityScene(image, opacity="interior", camera="outside")
mapper = scene.configure(bvscenes.brick_mapper(8))
scene.render(mapper, "Caching-first")
counts = lambda: (mapper.GetBrickBuildCount(), mapper.GetCullCount())
bvtest.check(counts() == (1, 1), "first frame: builds/culls %s, expected (1, 1)" % (counts(),))
visible_interior = mapper.GetNumberOfVisibleBricks()


def expect(what, builds, culls):
    got = counts()
    print("%-40s builds %d culls %d" % (what, got[0], got[1]))
    bvtest.check(got == (builds, culls), "%s: builds/culls %s, expected %s" % (what, got, (builds, culls)))


camera = scene.renderer.GetActiveCamera()
for step in range(4):
    camera.Azimuth(15)
    camera.Elevation(5)
    scene.renderer.ResetCameraClippingRange()
    scene.render(mapper, "Caching-camera")
expect("4 camera moves", 1, 1)

scene.property.GetRGBTransferFunction(0).AddRGBPoint(150, 0.2, 0.9, 0.3)
scene.property.SetShade(0)
scene.property.SetAmbient(0.3)
scene.render(mapper, "Caching-color")
expect("colour and shading edits", 1, 1)

scene.property.SetScalarOpacityUnitDistance(2.0)
scene.render(mapper, "Caching-unit-distance")
expect("scalar opacity unit distance", 1, 1)

scene.render(mapper, "Caching-again")
expect("a frame with no change", 1, 1)

# Move the band from the steel (interior) to the aluminium: bricks culled so
# far become visible.
opacity = scene.opacity
opacity.RemoveAllPoints()
for value, alpha in bvscenes.OPACITIES["band"]:
    opacity.AddPoint(value, alpha)
result = scene.compare(mapper, "Caching-band")
expect("opacity edit (and a VTK frame)", 1, 2)
print("band after the edit: %s" % bvtest.summary(result))
bvtest.check(result["passed"], "after moving the opacity band the image differs from VTK's")
bvtest.check(mapper.GetNumberOfVisibleBricks() > visible_interior,
             "the band moved onto culled bricks, yet no more bricks are visible")

scene.property.SetInterpolationTypeToNearest()
scene.render(mapper, "Caching-nearest")
expect("interpolation change", 1, 3)

mapper.SetBrickSize(16)
scene.render(mapper, "Caching-bricksize")
expect("brick size 8 -> 16 (one pyramid)", 1, 4)
bvtest.check(mapper.GetBrickSize() == 16 and mapper.GetNumberOfBricks() == 8 * 8 * 6,
             "size 16: %d bricks" % mapper.GetNumberOfBricks())

mapper.SetBrickSize(6)
scene.render(mapper, "Caching-bricksize-6")
expect("brick size 16 -> 6 (a new pyramid)", 2, 5)

mapper.SetBrickSize(0)
scene.render(mapper, "Caching-bricksize-auto")
expect("automatic size (a new pyramid)", 3, 6)
scene.render(mapper, "Caching-bricksize-auto-again")
expect("automatic size, next frame", 3, 6)

image.GetPointData().GetScalars().Modified()
scene.render(mapper, "Caching-data")
expect("data modified", 4, 7)
bvtest.check(mapper.GetLastCullTime() > 0 and mapper.GetLastBrickBuildTime() > 0,
             "no cull/build time recorded")
print("last cull %.2f ms, last brick build %.2f ms" % (mapper.GetLastCullTime(),
                                                       mapper.GetLastBrickBuildTime()))

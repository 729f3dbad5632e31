"""A regression image of the mapper itself (Python): the blob phantom with a
band-shaped opacity, skipping active."""
import bvscenes
import bvtest

image = bvscenes.phantom("blobs", dims=(96, 96, 96))
scene = bvscenes.EqualityScene(image, opacity=[(0, 0.0), (130, 0.0), (170, 0.4), (210, 0.0), (255, 0.0)],
                               camera="outside", size=(256, 256))
mapper = scene.configure(bvscenes.brick_mapper(8))
scene.volume.SetMapper(mapper)
scene.window.Render()
bvscenes.check_skipping(mapper, "baseline")
bvtest.regression(scene.window, "BrickVertexBaseline")

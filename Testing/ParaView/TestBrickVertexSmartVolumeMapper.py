"""vtkBrickVertexSmartVolumeMapper on its own, in a plain VTK application
(/usr/bin/python3, no ParaView): the vtkSmartVolumeMapper front renders the
image of VTK's vtkSmartVolumeMapper with the same settings, and

- its GPU mappers, full and low resolution, are vtkBrickVertexVolumeMappers;
- BrickSize / EmptySpaceSkipping reach both;
- the sample distance vtkSmartVolumeMapper derives from the input spacing
  (locked to it) reaches the BrickVertex mapper, and images stay equal;
- interactive frames (desired update rate above InteractiveUpdateRate:
  AutoAdjustSampleDistances) render through BrickVertex, still skipping;
- the low-resolution path (LowResModeResample, a volume above
  MaxMemoryInBytes) renders through the low-resolution BrickVertex mapper,
  skipping, with vtkSmartVolumeMapper's image;
- the CPU ray-cast render mode is reported as not using BrickVertex.
"""
import vtk
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkSmartVolumeMapper

import brickvertex
import bvscenes
import bvtest

NAME = "TestBrickVertexSmartVolumeMapper"
image = bvscenes.phantom("engine", "uint8", dims=(96, 96, 64))
scene = bvscenes.EqualityScene(image, opacity="interior", camera="outside", size=(192, 192))
failures = []


def configure(mapper, jitter=True):
    mapper.SetInputData(image)
    mapper.SetRequestedRenderModeToGPU()
    mapper.SetUseJittering(1 if jitter else 0)
    return mapper


def compare(name, test, reference):
    ref_png = scene.render(reference, NAME + "-" + name + ".vtk")
    test_png = scene.render(test, NAME + "-" + name + ".bv")
    result = bvtest.compare(test_png, ref_png, bvtest.temp_path(NAME + "-" + name + ".diff.png"))
    print("%-28s %s | %s" % (name, bvtest.summary(result), test.GetFallbackReason() or "skipping"))
    if not result["passed"]:
        failures.append(name)
    return result


front = configure(brickvertex.vtkBrickVertexSmartVolumeMapper())
reference = configure(vtkSmartVolumeMapper())
gpu, lowres = front.GetBrickVertexMapper(), front.GetBrickVertexLowResMapper()
bvtest.check(gpu.IsA("vtkBrickVertexVolumeMapper") and lowres.IsA("vtkBrickVertexVolumeMapper") and
             gpu is not lowres, "the GPU mappers are not two vtkBrickVertexVolumeMappers")
bvtest.check(gpu.GetLockSampleDistanceToInputSpacing() == 1,
             "the GPU mapper's sample distance is not locked to the input spacing")
bvtest.check(front.GetFallbackReason() == "not rendered yet", "reason before any frame: %r" %
             front.GetFallbackReason())

# Still frames, default settings of vtkSmartVolumeMapper (plus jittering).
compare("still", front, reference)
bvtest.check(front.GetSkippingActive() and front.GetLastUsedBrickVertexMapper() is gpu,
             "still frame: skipping %d, mapper %s" % (front.GetSkippingActive(),
                                                     front.GetLastUsedBrickVertexMapper()))
bvtest.check(front.GetSampleDistance() > 0 and abs(gpu.GetSampleDistance() - front.GetSampleDistance()) < 1e-6,
             "sample distance %g not passed on (%g)" % (gpu.GetSampleDistance(), front.GetSampleDistance()))
total, visible = front.GetNumberOfBricks(), front.GetNumberOfVisibleBricks()
bvtest.check(0 < visible < total, "%d of %d bricks visible" % (visible, total))
culls = front.GetCullCount()

# Brick size on both GPU mappers.
front.SetBrickSize(16)
bvtest.check(front.GetBrickSize() == 16 and lowres.GetBrickSize() == 16 and front.GetRequestedBrickSize() == 16,
             "BrickSize 16 not on both mappers")
compare("bricks-16", front, reference)
bvtest.check(front.GetSkippingActive() and front.GetNumberOfBricks() < total,
             "16-cell bricks: %d bricks (8-cell: %d)" % (front.GetNumberOfBricks(), total))
front.SetBrickSize(0)
bvtest.check(front.GetRequestedBrickSize() == 0 and lowres.GetAutomaticBrickSize(), "automatic brick size not set")
compare("bricks-automatic", front, reference)
bvtest.check(front.GetBrickSize() in (2, 4, 8, 16, 32) and front.GetBrickSize() == gpu.GetBrickSize(),
             "automatic brick size in use: %d" % front.GetBrickSize())

# Interactive frames: vtkSmartVolumeMapper turns AutoAdjustSampleDistances
# on; the frame still goes through BrickVertex (images are not compared: the
# automatic sample distance depends on measured render times).
scene.volume.SetMapper(front)
scene.window.SetDesiredUpdateRate(5.0)
scene.window.Render()
bvtest.check(gpu.GetAutoAdjustSampleDistances() == 1, "not an interactive frame")
bvtest.check(front.GetLastUsedBrickVertexMapper() is gpu and front.GetSkippingActive(),
             "interactive frame without BrickVertex skipping: %s" % front.GetFallbackReason())
scene.window.SetDesiredUpdateRate(0.0001)
compare("still-again", front, reference)
bvtest.check(gpu.GetAutoAdjustSampleDistances() == 0, "the still frame kept AutoAdjustSampleDistances")

# Skipping off: vtkSmartVolumeMapper's image, and the reason.
front.EmptySpaceSkippingOff()
bvtest.check(not lowres.GetEmptySpaceSkipping(), "EmptySpaceSkipping not on the low-resolution mapper")
compare("skipping-off", front, reference)
bvtest.check(not front.GetSkippingActive() and "off" in front.GetFallbackReason(),
             "skipping off: %s" % front.GetFallbackReason())
front.EmptySpaceSkippingOn()

# The low-resolution path: a volume above MaxMemoryInBytes is resampled and
# rendered by the low-resolution mapper.
memory = {mapper: mapper.GetMaxMemoryInBytes() for mapper in (front, reference)}
for mapper in (front, reference):
    mapper.SetLowResMode(vtkSmartVolumeMapper.LowResModeResample)
    mapper.SetMaxMemoryInBytes(200000)
    mapper.SetMaxMemoryFraction(1.0)
compare("low-resolution", front, reference)
bvtest.check(front.GetLastUsedBrickVertexMapper() is lowres,
             "the low-resolution frame used %s" % front.GetLastUsedBrickVertexMapper())
bvtest.check(front.GetSkippingActive(), "low-resolution frame without skipping: %s" % front.GetFallbackReason())
dims = lowres.GetInput().GetDimensions()
bvtest.check(dims[0] < 96, "the low-resolution mapper rendered %s points" % (dims,))
print("low resolution: %s points, %d of %d bricks visible" % (dims, front.GetNumberOfVisibleBricks(),
                                                              front.GetNumberOfBricks()))
for mapper in (front, reference):
    mapper.SetLowResMode(vtkSmartVolumeMapper.LowResModeDisabled)
    mapper.SetMaxMemoryInBytes(memory[mapper])

# CPU ray casting: rendered, not by BrickVertex, and said so.
front.SetRequestedRenderModeToRayCast()
reference.SetRequestedRenderModeToRayCast()
compare("ray-cast", front, reference)
bvtest.check(front.GetLastUsedBrickVertexMapper() is None and "ray cast" in front.GetFallbackReason(),
             "ray-cast frame: %s" % front.GetFallbackReason())

bvtest.check(front.GetBrickVertexMapper().GetCullCount() >= culls, "cull count went back")
bvtest.check(not failures, "images differ from vtkSmartVolumeMapper's: %s" % ", ".join(failures))
print("passed")

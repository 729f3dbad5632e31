"""The opt-in object-factory override of vtkGPUVolumeRayCastMapper, in a
plain VTK application (/usr/bin/python3):

- off by default: vtkGPUVolumeRayCastMapper() is VTK's OpenGL mapper, even
  with the module imported;
- EnableGPUMapperOverride(): vtkGPUVolumeRayCastMapper() is a
  vtkBrickVertexVolumeMapper, and an unchanged vtkSmartVolumeMapper renders
  through BrickVertex mappers (two per smart mapper: full and low
  resolution), with the image it renders without the override;
- DisableGPUMapperOverride() restores VTK's mapper;
- BRICKVERTEX_GPU_MAPPER_OVERRIDE=1 enables it when the library loads.
"""
import os
import subprocess
import sys

import vtk
from vtkmodules.vtkRenderingVolume import vtkGPUVolumeRayCastMapper
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkSmartVolumeMapper

import brickvertex
import bvscenes
import bvtest

NAME = "TestBrickVertexObjectFactory"
Factory = brickvertex.vtkBrickVertexObjectFactory

if len(sys.argv) > 1 and sys.argv[1] == "--environment":
    # Child process: enabled by the environment at load time.
    print("%s %s" % (Factory.IsGPUMapperOverrideEnabled(), vtkGPUVolumeRayCastMapper().GetClassName()))
    sys.exit(0)

bvtest.check(os.environ.get(Factory.GetEnvironmentVariableName()) in (None, "", "0"),
             "run without %s" % Factory.GetEnvironmentVariableName())
bvtest.check(not Factory.IsGPUMapperOverrideEnabled(), "the override is on by default")
name = vtkGPUVolumeRayCastMapper().GetClassName()
bvtest.check(name == "vtkOpenGLGPUVolumeRayCastMapper", "default vtkGPUVolumeRayCastMapper is %s" % name)

image = bvscenes.phantom("engine", "uint8", dims=(80, 80, 56))
scene = bvscenes.EqualityScene(image, opacity="interior", camera="outside", size=(160, 160))


def smart():
    mapper = vtkSmartVolumeMapper()
    mapper.SetInputData(image)
    mapper.SetRequestedRenderModeToGPU()
    return mapper


reference = scene.render(smart(), NAME + ".plain")

Factory.EnableGPUMapperOverride()
Factory.EnableGPUMapperOverride()  # idempotent
bvtest.check(Factory.IsGPUMapperOverrideEnabled(), "enabling failed")
created = Factory.GetNumberOfOverridingInstances()
mapper = vtkGPUVolumeRayCastMapper()
bvtest.check(mapper.GetClassName() == "vtkBrickVertexVolumeMapper",
             "with the override vtkGPUVolumeRayCastMapper() is %s" % mapper.GetClassName())
mapper.SetInputData(image)
mapper.SetAutoAdjustSampleDistances(0)
scene.render(mapper, NAME + ".direct")
bvtest.check(mapper.GetSkippingActive(), "the overriding mapper did not skip: %s" % mapper.GetFallbackReason())

overridden = smart()  # an unchanged vtkSmartVolumeMapper
bvtest.check(Factory.GetNumberOfOverridingInstances() == created + 3,
             "a vtkSmartVolumeMapper created %d BrickVertex mappers, expected 2" % (
                 Factory.GetNumberOfOverridingInstances() - created - 1))
test = scene.render(overridden, NAME + ".overridden")
result = bvtest.compare(test, reference, bvtest.temp_path(NAME + ".diff.png"))
print("vtkSmartVolumeMapper, override vs none: %s" % bvtest.summary(result))
bvtest.check(result["passed"], "the override changed vtkSmartVolumeMapper's image")

Factory.DisableGPUMapperOverride()
bvtest.check(not Factory.IsGPUMapperOverrideEnabled(), "disabling failed")
name = vtkGPUVolumeRayCastMapper().GetClassName()
bvtest.check(name == "vtkOpenGLGPUVolumeRayCastMapper", "after disabling: %s" % name)

env = dict(os.environ)
env[Factory.GetEnvironmentVariableName()] = "1"
out = subprocess.run([sys.executable, os.path.abspath(__file__), "--environment"], env=env,
                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
print("with %s=1: %s" % (Factory.GetEnvironmentVariableName(), out.stdout.strip()))
bvtest.check(out.returncode == 0 and out.stdout.strip().endswith("True vtkBrickVertexVolumeMapper"),
             "the environment variable did not enable the override: %s" % out.stdout)
print("passed")

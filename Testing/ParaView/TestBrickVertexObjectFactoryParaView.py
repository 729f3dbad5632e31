"""pvbatch and the opt-in override of vtkGPUVolumeRayCastMapper, registered
twice:

- without BRICKVERTEX_GPU_MAPPER_OVERRIDE (the default): loading the plugin
  leaves the override off, so ParaView's own "Volume" keeps VTK's mapper and
  stays the reference "Brick Vertex Volume" is compared with;
- with BRICKVERTEX_GPU_MAPPER_OVERRIDE=1: ParaView's own "Volume" renders
  through BrickVertex mappers (created by the override inside its
  vtkMultiBlockVolumeMapper's vtkSmartVolumeMapper), with the image VTK's
  mapper gives once the override is switched off again.
"""
import os

from paraview.simple import Render, Wavelet

import bvtest
import pvtest

NAME = "TestBrickVertexObjectFactoryParaView"
pvtest.ensure_plugin()
import brickvertex  # noqa: E402

Factory = brickvertex.vtkBrickVertexObjectFactory
enabled = os.environ.get(Factory.GetEnvironmentVariableName()) == "1"
mode = "on" if enabled else "off"
bvtest.check(Factory.IsGPUMapperOverrideEnabled() == enabled,
             "override %s, expected %s" % (Factory.IsGPUMapperOverrideEnabled(), mode))


def volume_image(name):
    view = pvtest.make_view((160, 160))
    source = Wavelet(WholeExtent=[-25, 25, -25, 25, -25, 25])
    display = pvtest.show_volume(source, view, "RTData", representation="Volume")
    pvtest.set_opacity("RTData", [(37.0, 0.0), (180.0, 0.0), (277.0, 0.8)])
    pvtest.camera(view, (95.0, -70.0, 60.0), (0.0, 0.0, 0.0))
    return pvtest.screenshot(view, "%s-%s-%s" % (NAME, mode, name)), display, view


before = Factory.GetNumberOfOverridingInstances()
image, display, view = volume_image("volume")
created = Factory.GetNumberOfOverridingInstances() - before
print("override %s: ParaView's Volume created %d BrickVertex mappers" % (mode, created))
if not enabled:
    bvtest.check(created == 0, "with the override off ParaView's Volume got %d BrickVertex mappers" % created)
    # Brick Vertex Volume does not use the factory either.
    display.SetRepresentationType(pvtest.REPRESENTATION)
    Render(view)
    bvtest.check(Factory.GetNumberOfOverridingInstances() == before, "the representation used the override")
    bvtest.check(pvtest.statistics(display)["SkippingActive"] == 1, "Brick Vertex Volume does not skip")
else:
    bvtest.check(created >= 2, "with the override on ParaView's Volume got %d BrickVertex mappers" % created)
    Factory.DisableGPUMapperOverride()
    reference, _, _ = volume_image("volume-plain")
    bvtest.check(Factory.GetNumberOfOverridingInstances() == before + created,
                 "the override kept creating mappers after DisableGPUMapperOverride()")
    result = pvtest.compare(image, reference, "%s-%s" % (NAME, mode))
    bvtest.check(result["passed"], "the override changed the image of ParaView's Volume")
print("passed")

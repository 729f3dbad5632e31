"""Image equality with VTK's ray caster on real scans from ../shared/data
(skipped when absent): the engine CT with its metal only (the paper's
"engine interior"), the very sparse CT angiogram (ct_avm) and the unsigned
16-bit stag beetle (lossy preview). Each skips (0 < visible < bricks)."""
from vtkmodules.vtkIOXML import vtkXMLImageDataReader

import bvscenes
import bvtest

# file: (opacity points in data values, camera, brick size)
SCENES = {
    "engine.vti": ([(0, 0.0), (170, 0.0), (210, 0.5), (255, 0.9)], "outside", 8),
    "ct_avm.vti": ([(0, 0.0), (90, 0.0), (140, 0.3), (255, 0.8)], "front", 8),
    "stag_beetle_lossy.vti": ([(0, 0.0), (800, 0.0), (1600, 0.2), (4095, 0.7)], "outside", 16),
}
for name, (points, camera, brick) in sorted(SCENES.items()):
    reader = vtkXMLImageDataReader()
    reader.SetFileName(bvtest.shared_data(name))
    reader.Update()
    scene = bvscenes.EqualityScene(reader.GetOutput(), opacity=points, camera=camera, size=(256, 256),
                                   sample_distance=1.0)
    mapper = scene.configure(bvscenes.brick_mapper(brick))
    result = scene.compare(mapper, "RealData-" + name.split(".")[0])
    total, visible = bvscenes.check_skipping(mapper, name)
    print("%-24s %s [%d/%d bricks]" % (name, bvtest.summary(result), visible, total))
    bvtest.check(result["passed"], "%s differs from VTK's image" % name)

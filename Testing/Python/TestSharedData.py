"""The shared real data sets are present and intact, and VTK's GPU ray caster
renders one of them. Skips (exit 125) when ../shared/data is absent, fails
instead under BRICKVERTEX_REQUIRE_DATA=1.

The checksums are those published with the data (../shared/data/README.md:
sha256 of the raw voxel bytes, x fastest, little-endian)."""
import hashlib

from vtkmodules.vtkIOXML import vtkXMLImageDataReader
from vtkmodules.util.numpy_support import vtk_to_numpy

import bvtest

DATA = {
    "engine.vti": ((256, 256, 128), "15cf29cdde69cd6c8b5ab9eeef4d1bb21f276056da4111cb5069ebfbe5b6ff90"),
    "foot_lossy.vti": ((256, 256, 256), "9f8e0a576d171a876b4b970088355c12de7b958130a30e51661b95519f3c4918"),
    "mri_head.vti": ((256, 256, 256), "772f4379f558967fd32656e9b2bdc4e25c81327d5d842c698c2c4ac1f1dba8d8"),
    "bonsai.vti": ((256, 256, 256), "288d2818cffb50d2e2c9e3b5b0a2520d09b0f5051bb63cca315f3fc7a894af80"),
    "tooth.vti": ((103, 94, 161), "1ae7d4681ad9b58c3778af0742f3c585354625a6aed232a181c93c669522172e"),
    "neghip.vti": ((64, 64, 64), "72cfeacbc7e5d6612198a169a3f2d6df09d78f67506ffa83b0f34498d9d85872"),
    "ct_avm.vti": ((256, 242, 154), "a629f906cde0ff1916e62fb487e3975f6bbbc4c190fa329e306bf8fc5d11b71e"),
    "stent.vti": ((128, 128, 256), "8431cfdc59600c1a6e2b68adeac61a8535d01cfdba236150b92101f984454da1"),
    "cthead.vti": ((256, 256, 113), "8a378356d37fc55a977032375b1bd34298c0b137167dd0f05e025d66e0ae5d94"),
    "stag_beetle_lossy.vti": ((416, 208, 124), "0be4cbc9c11dfa3ca519646edcb6ba9e7f57448ead4b2d0d95313e60f31d50d3"),
    "ct_chest.vti": ((512, 512, 275), "3e9f1b497d1d486a407549fbecd12b94680cb4ecb1ed8dba723c4013b6eb9d61"),
}

images = {}
for name, (dims, digest) in sorted(DATA.items()):
    reader = vtkXMLImageDataReader()
    reader.SetFileName(bvtest.shared_data(name))
    reader.Update()
    image = reader.GetOutput()
    scalars = image.GetPointData().GetScalars()
    bvtest.check(scalars is not None, "%s has no point scalars" % name)
    bvtest.check(image.GetDimensions() == dims,
                 "%s: dimensions %s, expected %s" % (name, image.GetDimensions(), dims))
    voxels = vtk_to_numpy(scalars)
    actual = hashlib.sha256(voxels.astype(voxels.dtype.newbyteorder("<")).tobytes()).hexdigest()
    bvtest.check(actual == digest, "%s: voxel checksum %s, expected %s" % (name, actual, digest))
    print("%-22s %-15s %-8s ok" % (name, "x".join(map(str, dims)), scalars.GetDataTypeAsString()))
    if name == "engine.vti":
        images[name] = image

from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkRenderer, vtkVolume, vtkVolumeProperty
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper
import numpy as np

mapper = vtkOpenGLGPUVolumeRayCastMapper()
mapper.SetInputData(images["engine.vti"])
mapper.SetAutoAdjustSampleDistances(0)
opacity = vtkPiecewiseFunction()
opacity.AddPoint(0, 0)
opacity.AddPoint(80, 0)
opacity.AddPoint(255, 0.4)
color = vtkColorTransferFunction()
color.AddRGBPoint(0, 0.2, 0.2, 0.9)
color.AddRGBPoint(255, 1.0, 0.9, 0.6)
prop = vtkVolumeProperty()
prop.SetScalarOpacity(opacity)
prop.SetColor(color)
prop.SetInterpolationTypeToLinear()
volume = vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)
renderer = vtkRenderer()
renderer.AddVolume(volume)
renderer.ResetCamera()
window = bvtest.render_window(160, 160)
window.AddRenderer(renderer)
window.Render()
path = bvtest.capture(window, bvtest.temp_path("SharedDataEngine.png"))
from vtkmodules.vtkIOImage import vtkPNGReader
reader = vtkPNGReader()
reader.SetFileName(path)
reader.Update()
pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
lit = int(np.count_nonzero(pixels.reshape(-1, pixels.shape[-1])[:, :3].max(axis=1) > 10))
print("engine rendered: %d lit pixels of %d" % (lit, 160 * 160))
bvtest.check(lit > 2000, "the engine rendering is (nearly) empty: %d lit pixels" % lit)

"""Every reader path of brickvertex-viewer: generate a small volume, write it
(VTK writers; by hand for NRRD, raw and DICOM; OpenImageIO for TIFF and PNG
slices),
read it back with `brickvertex-viewer --info` and compare the voxel checksum,
dimensions, type, spacing and origin."""
import gzip
import os
import struct

import numpy
import OpenImageIO as oiio
import vtk  # noqa: F401
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkMetaImageWriter, vtkNIFTIImageWriter
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

import brickvertex
import bvtest
import viewertest

work = viewertest.temp_dir("ViewerReaders")
DIMS = (40, 36, 28)
SPACING = (0.5, 0.75, 1.25)  # exact in float32 too (NIfTI stores floats)
ORIGIN = (-3.0, 4.5, 10.0)


def phantom(vtk_type, scale):
    source = brickvertex.vtkSparseVolumeSource()
    source.SetPhantomToBlobs()
    source.SetDimensions(*DIMS)
    source.SetSpacing(*SPACING)
    source.SetOrigin(*ORIGIN)
    source.SetOutputScalarType(vtk_type)
    source.SetValueScale(scale)
    source.Update()
    return source.GetOutput()


def voxels(image):
    """The scalars as a numpy array indexed [z, y, x]."""
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(DIMS[::-1])


def check(label, args, expected_voxels, type_name, spacing=SPACING, origin=ORIGIN, pose=None):
    report = viewertest.info(args)
    problems = []
    if report.get("dimensions") != " ".join(map(str, DIMS)):
        problems.append("dimensions %s" % report.get("dimensions"))
    if report.get("type") != type_name:
        problems.append("type %s, expected %s" % (report.get("type"), type_name))
    for key, want in (("spacing", spacing), ("origin", origin)):
        got = [float(v) for v in report.get(key, "nan nan nan").split()]
        if not numpy.allclose(got, want, rtol=0, atol=1e-6):
            problems.append("%s %s, expected %s" % (key, got, list(want)))
    checksum = viewertest.fnv1a64(numpy.ascontiguousarray(expected_voxels).tobytes())
    if report.get("checksum") != checksum:
        problems.append("checksum %s, expected %s" % (report.get("checksum"), checksum))
    if pose is None and report.get("pose") != "none":
        problems.append("pose %s, expected none" % report.get("pose"))
    if pose is not None and (report.get("pose") == "none" or not numpy.allclose(
            [float(v) for v in report.get("pose", "").split()], pose, rtol=0, atol=1e-6)):
        problems.append("pose %s, expected %s" % (report.get("pose"), pose))
    print("%-22s %-7s %s %s" % (label, report.get("format"), report.get("checksum"),
                                "ok" if not problems else "; ".join(problems)))
    return problems


failures = []
u16 = phantom(vtk.VTK_UNSIGNED_SHORT, 250.0)
f32 = phantom(vtk.VTK_FLOAT, 0.01)
u8 = phantom(vtk.VTK_UNSIGNED_CHAR, 1.0)
v16, vf32, v8 = voxels(u16), voxels(f32), voxels(u8)
bvtest.check(v16.max() > 1000 and numpy.count_nonzero(v16) > 0.1 * v16.size, "the phantom is empty")

# .vti (XML, zlib-compressed)
path = os.path.join(work, "volume.vti")
writer = vtkXMLImageDataWriter()
writer.SetInputData(u16)
writer.SetFileName(path)
writer.Write()
failures += check("vti", [path], v16, "uint16")

# .mha (one file, compressed) and .mhd + .raw (uncompressed), float voxels
for name, compress in (("volume.mha", True), ("volume.mhd", False)):
    path = os.path.join(work, name)
    writer = vtkMetaImageWriter()
    writer.SetInputData(f32)
    writer.SetFileName(path)
    if not compress:
        writer.SetRAWFileName(os.path.join(work, "volume-mhd.raw"))
    writer.SetCompression(compress)
    writer.Write()
    failures += check(name, [path], vf32, "float32")

# .nrrd: VTK has no NRRD writer; a header and raw (or gzip) little-endian data.
for name, encoding in (("volume.nrrd", "raw"), ("volume-gz.nrrd", "gzip")):
    path = os.path.join(work, name)
    data = v16.astype("<u2").tobytes()
    with open(path, "wb") as f:
        f.write(("NRRD0004\n# brickvertex-viewer test\ntype: uint16\ndimension: 3\n"
                 "sizes: %d %d %d\nspacings: %r %r %r\nspace origin: (%r,%r,%r)\n"
                 "encoding: %s\nendian: little\n\n" % (DIMS + SPACING + ORIGIN + (encoding,))).encode())
        f.write(gzip.compress(data) if encoding == "gzip" else data)
    failures += check(name, [path], v16, "uint16")

# .nii and .nii.gz: the origin travels in the qform.
for name in ("volume.nii", "volume.nii.gz"):
    path = os.path.join(work, name)
    writer = vtkNIFTIImageWriter()
    writer.SetInputData(u16)
    writer.SetFileName(path)
    writer.Write()
    failures += check(name, [path], v16, "uint16")

# A NIfTI qform with a rotation (90 degrees about z) places the volume with a
# pose matrix (the image origin stays 0).
from vtkmodules.vtkCommonMath import vtkMatrix4x4  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkImageData  # noqa: E402
rotated = vtkImageData()
rotated.ShallowCopy(u16)
rotated.SetOrigin(0, 0, 0)
pose = [0, -1, 0, ORIGIN[0], 1, 0, 0, ORIGIN[1], 0, 0, 1, ORIGIN[2], 0, 0, 0, 1]
matrix = vtkMatrix4x4()
matrix.DeepCopy(pose)
path = os.path.join(work, "rotated.nii")
writer = vtkNIFTIImageWriter()
writer.SetInputData(rotated)
writer.SetQFormMatrix(matrix)
writer.SetFileName(path)
writer.Write()
failures += check("rotated.nii", [path], v16, "uint16", origin=(0, 0, 0), pose=pose)

# raw: little-endian uint16, and big-endian float32 after a 16-byte header.
path = os.path.join(work, "volume.raw")
with open(path, "wb") as f:
    f.write(v16.astype("<u2").tobytes())
args = ["--raw", "%dx%dx%dxuint16" % DIMS, "--spacing", "%r,%r,%r" % SPACING,
        "--origin", "%r,%r,%r" % ORIGIN, path]
failures += check("raw uint16", args, v16, "uint16")
path = os.path.join(work, "volume-be.bin")
with open(path, "wb") as f:
    f.write(b"sixteen byte hdr")
    f.write(vf32.astype(">f4").tobytes())
args = ["--raw", "%dx%dx%dxfloat32" % DIMS, "--endian", "big", "--header-bytes", "16",
        "--spacing", "%r,%r,%r" % SPACING, "--origin", "%r,%r,%r" % ORIGIN, path]
failures += check("raw float32 big", args, vf32, "float32")

# A TIFF stack (one page per slice, OpenImageIO), uint16. The top row of a
# page is the highest y, as VTK's image readers have it.
path = os.path.join(work, "stack.tif")
out = oiio.ImageOutput.create(path)
spec = oiio.ImageSpec(DIMS[0], DIMS[1], 1, oiio.UINT16)
bvtest.check(out.supports("multiimage"), "this OpenImageIO cannot write multi-page TIFF")
for z in range(DIMS[2]):
    mode = "Create" if z == 0 else "AppendSubimage"
    bvtest.check(out.open(path, spec, mode), "cannot write %s: %s" % (path, out.geterror()))
    # (OpenImageIO's Python binding wants height x width x channels.)
    page = numpy.ascontiguousarray(v16[z, ::-1, :]).reshape(DIMS[1], DIMS[0], 1)
    bvtest.check(out.write_image(page),
                 "cannot write page %d: %s" % (z, out.geterror()))
out.close()
args = ["--spacing", "%r,%r,%r" % SPACING, "--origin", "%r,%r,%r" % ORIGIN, path]
failures += check("TIFF stack", args, v16, "uint16")

# A folder of PNG slices, uint8, named slice1.png .. slice28.png (natural
# order: slice10 after slice9), with a file that is not a slice.
folder = os.path.join(work, "slices")
os.makedirs(folder)
for z in range(DIMS[2]):
    image = oiio.ImageBuf(oiio.ImageSpec(DIMS[0], DIMS[1], 1, oiio.UINT8))
    image.set_pixels(oiio.ROI(), numpy.ascontiguousarray(v8[z, ::-1, :]).reshape(DIMS[1], DIMS[0], 1))
    bvtest.check(image.write(os.path.join(folder, "slice%d.png" % (z + 1))), image.geterror())
with open(os.path.join(folder, "README.txt"), "w") as f:
    f.write("not a slice\n")
args = ["--spacing", "%r,%r,%r" % SPACING, "--origin", "%r,%r,%r" % ORIGIN, folder]
failures += check("PNG slice folder", args, v8, "uint8")

# A DICOM folder (minimal files written here: explicit VR little endian,
# 16-bit MONOCHROME2, one file per slice), read by vtkDICOMImageReader with
# its conventions, which are ParaView's: rows bottom to top, slices in
# decreasing position, no origin (--origin gives one).


def dicom_element(group, number, vr, value):
    if isinstance(value, str):
        value = value.encode()
        if len(value) % 2:
            value += b"\0" if vr == "UI" else b" "
    if vr in ("OB", "OW"):
        return struct.pack("<HH2sHI", group, number, vr.encode(), 0, len(value)) + value
    return struct.pack("<HH2sH", group, number, vr.encode(), len(value)) + value


def write_dicom_slice(path, pixels, z, spacing, instance):
    rows, columns = pixels.shape
    sop = "1.2.840.10008.5.1.4.1.1.7"  # secondary capture
    us = lambda v: struct.pack("<H", v)  # noqa: E731
    meta = (dicom_element(0x0002, 0x0001, "OB", b"\0\1") + dicom_element(0x0002, 0x0002, "UI", sop)
            + dicom_element(0x0002, 0x0003, "UI", "1.2.826.0.1.3680043.2.1125.%d" % instance)
            + dicom_element(0x0002, 0x0010, "UI", "1.2.840.10008.1.2.1"))
    data = [
        (0x0008, 0x0016, "UI", sop), (0x0008, 0x0060, "CS", "OT"),
        (0x0018, 0x0050, "DS", "%g" % spacing[2]),
        (0x0020, 0x000D, "UI", "1.2.826.0.1.3680043.2.1125.1"),
        (0x0020, 0x000E, "UI", "1.2.826.0.1.3680043.2.1125.2"),
        (0x0020, 0x0013, "IS", str(instance)),
        (0x0020, 0x0032, "DS", "0\\0\\%g" % (z * spacing[2])),
        (0x0020, 0x0037, "DS", "1\\0\\0\\0\\1\\0"),
        (0x0028, 0x0002, "US", us(1)), (0x0028, 0x0004, "CS", "MONOCHROME2"),
        (0x0028, 0x0010, "US", us(rows)), (0x0028, 0x0011, "US", us(columns)),
        (0x0028, 0x0030, "DS", "%g\\%g" % (spacing[1], spacing[0])),
        (0x0028, 0x0100, "US", us(16)), (0x0028, 0x0101, "US", us(16)),
        (0x0028, 0x0102, "US", us(15)), (0x0028, 0x0103, "US", us(0)),
        (0x7FE0, 0x0010, "OW", pixels.astype("<u2").tobytes()),
    ]
    with open(path, "wb") as f:
        f.write(b"\0" * 128 + b"DICM")
        f.write(dicom_element(0x0002, 0x0000, "UL", struct.pack("<I", len(meta))) + meta)
        f.write(b"".join(dicom_element(*e) for e in data))


folder = os.path.join(work, "dicom")
os.makedirs(folder)
dicom_spacing = (0.5, 0.5, 1.25)  # equal in-plane spacing (the row/column order is moot)
for z in range(DIMS[2]):
    write_dicom_slice(os.path.join(folder, "IM%04d" % (z + 1)), v16[z], z, dicom_spacing, z + 1)
args = ["--origin", "%r,%r,%r" % ORIGIN, folder]
failures += check("DICOM folder", args, v16[::-1, ::-1, :], "uint16", spacing=dicom_spacing)

# A forced format (--format) on a file without a telling extension.
path = os.path.join(work, "volume.data")
os.rename(os.path.join(work, "volume.vti"), path)
failures += check("--format vti", ["--format", "vti", path], v16, "uint16")

bvtest.check(not failures, "%d reader checks failed" % len(failures))

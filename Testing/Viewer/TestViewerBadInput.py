"""brickvertex-viewer on bad input: each case must end with a message and an
exit status != 0 (1 for errors, 2 for bad usage), and never with a crash or
VTK's raw error output."""
import gzip
import os
import shutil

import bvtest
import viewertest

work = viewertest.temp_dir("ViewerBadInput")


def write(name, data):
    path = os.path.join(work, name)
    with open(path, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())
    return path


# Valid files to damage: a small .vti, .mha, .nii and a raw file.
good = os.path.join(work, "good")
os.makedirs(good)
viewertest.run_ok(["--demo", "20x18x16", "--info"])  # the demo volume itself reads
raw = write("volume.raw", bytes(20 * 18 * 16 * 2))

cases = [
    # (label, arguments, expected exit status, text the message must contain, environment)
    ("missing file", [os.path.join(work, "missing.vti")], 1, "no such file", None),
    ("missing folder", [os.path.join(work, "nothing", "")], 1, "no such file", None),
    ("raw without layout", [raw], 1, "--raw DIMSxTYPE", None),
    ("raw too small for dims", ["--raw", "20x18x17xuint16", raw], 1, "wrong raw size", None),
    ("raw too large for dims", ["--raw", "20x18x15xuint16", raw], 1, "wrong raw size", None),
    ("raw wrong type size", ["--raw", "20x18x16xfloat32", raw], 1, "wrong raw size", None),
    ("raw header too large", ["--raw", "20x18x16xuint16", "--header-bytes", "8", raw], 1,
     "wrong raw size", None),
    ("raw bad layout", ["--raw", "20x18xuint16", raw], 2, "bad raw layout", None),
    ("raw unknown type", ["--raw", "20x18x16xint64", raw], 2, "unknown raw voxel type", None),
    ("raw 2-D", ["--raw", "20x288x1xuint16", raw], 1, "at least 2 points", None),
    ("corrupt mha header", [write("bad.mha", "ObjectType = Image\nNDims = 3\nDimSize = 10 10\n"
                                             "ElementType = MET_BANANA\nElementDataFile = LOCAL\n")],
     1, "MetaImage", None),
    ("truncated mha data", [write("short.mha", "ObjectType = Image\nNDims = 3\nDimSize = 10 10 10\n"
                                               "ElementType = MET_USHORT\nElementDataFile = LOCAL\n"
                                               + "x" * 100)], 1, "not read completely", None),
    ("corrupt nrrd header", [write("bad.nrrd", "NRRD0004\ntype: banana\ndimension: 3\n"
                                               "sizes: 4 4 4\nencoding: raw\n\n")], 1, "banana", None),
    ("truncated nrrd data", [write("short.nrrd", "NRRD0004\ntype: uint16\ndimension: 3\n"
                                                 "sizes: 10 10 10\nencoding: raw\nendian: little\n\n"
                                                 + "x" * 100)], 1, "File operation failed", None),
    ("corrupt vti", [write("bad.vti", "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\">"
                                      "<ImageData WholeExtent=\"0 3 0 3")], 1, "XML", None),
    ("not a nii", [write("bad.nii", "this is not a NIfTI header" * 20)], 1, "not a NIfTI", None),
    ("not a nii.gz", [write("bad.nii.gz", gzip.compress(b"not NIfTI" * 50))], 1, "NIfTI", None),
    ("not a tiff", [write("bad.tif", "no TIFF here")], 1, "bad.tif", None),
    ("empty slice folder", [os.path.join(work, "good")], 1, "neither DICOM files nor slice images", None),
    ("unknown extension", [write("volume.xyz", "?")], 1, "unknown file type", None),
    ("unknown option", ["--frobnicate"], 2, "unknown option", None),
    ("two volumes", [raw, raw], 2, "one volume at a time", None),
    ("bad --spacing", ["--spacing", "1,2", raw], 2, "--spacing needs X,Y,Z", None),
    ("unknown command", ["--commands", "render; frobnicate 3"], 2, "--commands #2: unknown command", None),
    ("wrong argument count", ["--commands", "azimuth"], 2, "usage: azimuth DEGREES", None),
    ("missing script", ["--script", os.path.join(work, "missing.txt")], 2, "cannot read the script", None),
    ("bad argument value", ["--demo", "16x16x16", "--commands", "render; dolly -2"], 1,
     "FACTOR must be positive", None),
    ("EXR of the 8-bit framebuffer", ["--demo", "16x16x16", "--commands", "screenshot a.exr"], 1,
     "float read-back", None),
    ("unknown --out format", ["--demo", "16x16x16", "--out", os.path.join(work, "a.gif")], 2,
     "images are .png", None),
    ("unknown screenshot format", ["--demo", "16x16x16", "--commands", "screenshot a.gif"], 1,
     "screenshots are .png", None),
    ("no OpenGL 3.2 context", ["--demo", "16x16x16", "--frames", "1"], 1,
     "no OpenGL 3.2+ core-profile context", {"MESA_GL_VERSION_OVERRIDE": "3.1"}),
    ("no X display", ["--demo", "16x16x16", "--frames", "1"], 1, "cannot open the X display",
     {"DISPLAY": ":999"}),
]

failures = 0
for label, args, status, text, env in cases:
    out = viewertest.run(args, cwd=work, env=env, timeout=60)
    message = (out.stderr + out.stdout).strip().replace("ERROR:", "error:")
    problems = []
    if out.returncode != status:
        problems.append("exit status %d, expected %d" % (out.returncode, status))
    if text not in message:
        problems.append("no '%s' in the message" % text)
    if "brickvertex-viewer: " not in out.stderr:
        problems.append("no brickvertex-viewer message on stderr")
    if "ERROR: In" in out.stderr or "ERR|" in out.stderr:
        problems.append("VTK's raw error output leaked")
    print("%-30s exit %d  %s%s" % (label, out.returncode, message.splitlines()[-1][:110] if message else "",
                                   "" if not problems else "\n    FAILED: " + "; ".join(problems)))
    failures += bool(problems)

shutil.rmtree(good, ignore_errors=True)
bvtest.check(failures == 0, "%d bad-input cases misbehaved" % failures)

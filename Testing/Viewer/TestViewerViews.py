"""brickvertex-viewer's views and output paths, scripted: the entry/exit view
(the paper's Fig. 4) as colours (PNG, against baselines) and as floats (EXR
from the mapper's read-back), the surviving bricks as wireframe (baseline),
key presses through the key bindings, and --frames N --out IMAGE."""
import os

import numpy
import OpenImageIO as oiio

import bvtest
import viewertest

work = viewertest.temp_dir("ViewerViews")
record = os.path.join(work, "frames.csv")
# A fixed brick size: the baselines show the bricks.
common = ["--demo", "64x64x48", "--size", "160x144", "--brick-size", "8"]
out = viewertest.run_ok(common + ["--record", record, "--commands", """
    entry-exit entry; screenshot entry.png; screenshot entry.exr
    entry-exit exit;  screenshot exit.png;  screenshot exit.exr
    entry-exit off; bricks on; screenshot bricks.png
    bricks off; key Right; key k; key s; key k; render; key b; key p; render"""], cwd=work)
print(out.stdout.strip())

for shot in ("entry", "exit", "bricks"):
    viewertest.regression_file(os.path.join(work, shot + ".png"), "TestViewerViews-" + shot)


def read(path):
    image = oiio.ImageBuf(path)
    bvtest.check(not image.has_error, "cannot read %s: %s" % (path, image.geterror()))
    return image.spec(), image.get_pixels(oiio.FLOAT)


# The EXR files hold the float positions behind the colours.
bounds = numpy.array([[0, 63], [0, 63], [0, 47]], dtype=float)  # the volume's world bounds
masks = []
for name in ("entry", "exit"):
    spec, pixels = read(os.path.join(work, name + ".exr"))
    bvtest.check(tuple(spec.channelnames) == ("R", "G", "B", "A") and spec.format == oiio.FLOAT,
                 "%s.exr: channels %s, format %s" % (name, spec.channelnames, spec.format))
    bvtest.check((spec.width, spec.height) == (160, 144), "%s.exr: size %dx%d" % (name, spec.width, spec.height))
    alpha = pixels[:, :, 3]
    bvtest.check(numpy.all((alpha == 0) | (alpha == 1)), "%s.exr: alpha is not a mask" % name)
    covered = alpha == 1
    xyz = pixels[covered][:, :3]
    bvtest.check(covered.sum() > 500, "%s.exr: only %d covered pixels" % (name, covered.sum()))
    bvtest.check(numpy.all(numpy.isnan(pixels[~covered][:, :3])), "%s.exr: uncovered pixels are not NaN" % name)
    # Within the volume, give or take the one-voxel apron of the bricks.
    inside = (xyz >= bounds[:, 0] - 1.001) & (xyz <= bounds[:, 1] + 1.001)
    bvtest.check(numpy.all(inside), "%s.exr: positions outside the volume" % name)
    # The PNG shows the same pixels (colour = position over the bounds).
    _, png = read(os.path.join(work, name + ".png"))
    shown = png[:, :, :3].max(axis=2) > 0
    mismatch = numpy.count_nonzero(shown != covered)
    bvtest.check(mismatch <= 0.005 * covered.sum(),
                 "%s: %d pixels differ between the PNG and the EXR coverage" % (name, mismatch))
    masks.append((covered, pixels[:, :, :3]))
    print("%s.exr: %d covered pixels, positions in [%s] .. [%s]" % (
        name, covered.sum(), xyz.min(axis=0).round(2), xyz.max(axis=0).round(2)))
bvtest.check(numpy.array_equal(masks[0][0], masks[1][0]), "entry and exit cover different pixels")
both = masks[0][0]
apart = numpy.linalg.norm(masks[0][1][both] - masks[1][1][both], axis=1)
bvtest.check(numpy.median(apart) > 1.0, "entry and exit positions coincide (median %.3f)" % numpy.median(apart))

# Keys: Right moved the window (a new cull), k toggled skipping off and on,
# s wrote brickvertex-001.png, b went from brick size 8 to 16,
# p to the next preset (a new cull).
bvtest.check(os.path.exists(os.path.join(work, "brickvertex-001.png")), "key s wrote no screenshot")
rows = viewertest.read_csv(record)
print("frames: " + ", ".join("%s:%s/%s%s" % (r["label"], r["visible"], r["total"],
                                              "" if r["skipping"] == "1" else " (no skipping)") for r in rows))
bvtest.check(rows[3]["skipping"] == "0" and rows[4]["skipping"] == "1", "key k did not toggle skipping")
bvtest.check(int(rows[4]["culls"]) > int(rows[2]["culls"]), "key Right did not re-cull")
bvtest.check(rows[4]["brick_size"] == "8" and rows[5]["brick_size"] == "16", "key b did not cycle the brick size")
bvtest.check(int(rows[5]["culls"]) > int(rows[4]["culls"]) and rows[5]["total"] != rows[4]["total"],
             "key b/p did not rebuild and re-cull")

# --frames N --out IMAGE renders N frames and writes the last one.
record2 = os.path.join(work, "frames2.csv")
viewertest.run_ok(common + ["--frames", "3", "--out", os.path.join(work, "out.png"), "--record", record2])
rows = viewertest.read_csv(record2)
bvtest.check(len(rows) == 3 and all(r["label"] == "frames" for r in rows), "--frames 3 recorded %s" % rows)
viewertest.regression_file(os.path.join(work, "out.png"), "TestViewerViews-out")

# --out with an .exr name in the entry view writes the floats.
viewertest.run_ok(common + ["--commands", "entry-exit exit", "--out", os.path.join(work, "out.exr")])
spec, pixels = read(os.path.join(work, "out.exr"))
bvtest.check(numpy.array_equal(pixels[:, :, 3] == 1, masks[1][0]), "--out out.exr differs from exit.exr")

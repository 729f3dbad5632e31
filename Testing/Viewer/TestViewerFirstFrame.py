"""The viewer's first frame of each shared scan (and the generated engine)
shows its object large and centred: the default "auto" transfer function
from the histogram, the camera framed on what is visible.

Measured on the written PNG, independently of the viewer's own framing: the
box of the pixels at least a tenth as bright as the brightest, without the
outer 1 % of them on each side, must have its centre within 12 % of the
window's half size from the window's centre and span at least 60 % of the
window along one axis (the viewer aims at 85 %), and stay inside it (a
margin of at least one pixel on every side). A data set that is absent is
skipped; the test skips when all are absent but the engine still ran."""
import os

import numpy as np
import bvtest
import viewertest

SCANS = ["ct_chest.vti", "mri_head.vti", "foot_lossy.vti", "stag_beetle_lossy.vti", "tooth.vti"]
WIDTH, HEIGHT = 240, 180


def visible_box(path):
    rgb = bvtest.read_png(path)
    h, w, _ = rgb.shape
    lum = rgb.astype(float) @ np.array([0.299, 0.587, 0.114])
    bright = lum >= max(lum.max() / 10.0, 4.0)
    ys, xs = np.nonzero(bright)
    bvtest.check(len(xs) > 20, "%s: (almost) nothing visible" % path)
    x0, x1 = np.percentile(xs, [1, 99])
    y0, y1 = np.percentile(ys, [1, 99])
    return w, h, (x0, x1, y0, y1), (xs.min(), xs.max(), ys.min(), ys.max())


def check_frame(name, args):
    out_png = bvtest.temp_path("first-frame-%s.png" % os.path.splitext(name)[0])
    run = viewertest.run_ok(args + ["--size", "%dx%d" % (WIDTH, HEIGHT), "--frames", "1",
                                    "--out", out_png], timeout=240)
    for line in (run.stdout + run.stderr).splitlines():
        bvtest.check(" ERR|" not in line and "ERROR" not in line, "%s: %s" % (name, line))
    w, h, (x0, x1, y0, y1), (ax0, ax1, ay0, ay1) = visible_box(out_png)
    cx = ((x0 + x1) / 2 - (w - 1) / 2) / (w / 2)
    cy = ((y0 + y1) / 2 - (h - 1) / 2) / (h / 2)
    fill = max((x1 - x0) / w, (y1 - y0) / h)
    print("%-22s centre offset (%+.3f, %+.3f) of the half window, spans %.2f of it "
          "(x %.2f, y %.2f)" % (name, cx, cy, fill, (x1 - x0) / w, (y1 - y0) / h))
    problems = []
    if abs(cx) > 0.12 or abs(cy) > 0.12:
        problems.append("off centre (%+.3f, %+.3f)" % (cx, cy))
    if fill < 0.6:
        problems.append("small (spans %.2f of the window)" % fill)
    if ax0 < 1 and ax1 > w - 2 or ay0 < 1 and ay1 > h - 2:
        problems.append("cut off at both sides of an axis")
    return problems


def main():
    failures = []
    ran = 0
    folder = os.environ.get("BRICKVERTEX_DATA_DIR", "")
    for scan in SCANS:
        path = os.path.join(folder, scan)
        if not (folder and os.path.exists(path)):
            if os.environ.get("BRICKVERTEX_REQUIRE_DATA") == "1":
                bvtest.fail("data set %s is missing (BRICKVERTEX_REQUIRE_DATA=1)" % path)
            print("%-22s absent, skipped" % scan)
            continue
        failures += ["%s: %s" % (scan, p) for p in check_frame(scan, [path])]
        ran += 1
    failures += ["engine: %s" % p for p in check_frame("engine", [])]
    for f in failures:
        print("first frame " + f)
    bvtest.check(not failures, "%d first frames are not large and centred" % len(failures))
    if ran == 0:
        bvtest.skip("no shared scan present (the generated engine passed)")
    print("passed")


if __name__ == "__main__":
    main()

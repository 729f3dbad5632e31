"""brickvertex-viewer's scripted mode on a generated volume (the blob phantom,
whose visible bricks change with every edit): two opacity edits
and a skipping toggle, screenshots against baselines, skipping-on and
skipping-off screenshots equal under the project's limits, and a --record CSV
with frames that skipped (visible < total bricks)."""
import os

import bvtest
import viewertest

work = viewertest.temp_dir("ViewerScripted")
record = os.path.join(work, "frames.csv")
script = os.path.join(work, "edits.txt")
with open(script, "w") as f:
    f.write("""# two opacity edits, then the same view without skipping
render 2
screenshot start.png
window-move -0.1       # edit 1: the window down by 10 % of the data range
screenshot edit1.png
window-narrow 0.6      # edit 2: 1.6 times narrower
azimuth 30
screenshot edit2.png
skipping off
screenshot edit2-noskip.png
skipping on
render
stats
""")

# A fixed brick size: the automatic one is fitted to this machine's frame
# times, and the first frame is framed on the surviving bricks.
out = viewertest.run_ok(["--demo", "64x64x48", "--phantom", "blobs", "--size", "192x176", "--brick-size", "4",
                         "--script", script,
                         "--record", record], cwd=work)
print(out.stdout.strip())

# Screenshots against their baselines.
for shot in ("edit1", "edit2"):
    viewertest.regression_file(os.path.join(work, shot + ".png"), "TestViewerScripted-" + shot)

# Skipping on and off render the same image.
same = bvtest.compare(os.path.join(work, "edit2-noskip.png"), os.path.join(work, "edit2.png"),
                      bvtest.temp_path("ViewerScripted-noskip.diff.png"))
print("skipping off vs on: %s" % bvtest.summary(same))
bvtest.check(same["passed"], "the skipping-off screenshot differs from the skipping-on one")

# Each edit changed the picture (the comparison is not blind to them).
for a, b in (("start", "edit1"), ("edit1", "edit2")):
    differ = bvtest.compare(os.path.join(work, b + ".png"), os.path.join(work, a + ".png"))
    bvtest.check(not differ["passed"], "%s and %s are equal: the edit had no effect" % (a, b))

# The record: every frame (render 2, three screenshots after changes, render),
# skipping on with visible < total bricks, and a new cull, with a different
# number of visible bricks, after each opacity edit.
rows = viewertest.read_csv(record)
bvtest.check(len(rows) == 6, "expected 6 recorded frames, got %d" % len(rows))
for row in rows:
    bvtest.check(float(row["ms"]) > 0 and float(row["fps"]) > 0, "bad frame time in %s" % row)
skipped = [r for r in rows if r["skipping"] == "1" and r["active"] == "1"
           and 0 < int(r["visible"]) < int(r["total"])]
bvtest.check(len(skipped) == 5, "only %d frames skipped with visible < total bricks" % len(skipped))
baseline = [r for r in rows if r["skipping"] == "0"]
bvtest.check(len(baseline) == 1 and baseline[0]["active"] == "0",
             "expected exactly one frame without skipping: %s" % baseline)
culls = [int(r["culls"]) for r in rows]
visible = [int(r["visible"]) for r in rows]
bvtest.check(culls[2] > culls[1] and culls[3] > culls[2],
             "an opacity edit did not re-cull: culls per frame %s" % culls)
bvtest.check(visible[2] != visible[1] and visible[3] != visible[2],
             "an opacity edit did not change the visible bricks: %s" % visible)
print("frames: %d, %d skipped; visible bricks per frame %s of %s; culls %s" % (
    len(rows), len(skipped), visible, rows[0]["total"], culls))

"""The census's own check (Benchmarks/census_check.py, issue 12), run small on
the generated blob scene (no shared data): for every configuration the
automatic choice ranks, the samples the census predicts against the samples
sample counting takes there. Checked for content and accuracy, never for
timings:
- every configuration of the blob scene was predicted and counted;
- each prediction within 25 % of the count (the blob scene is translucent,
  seen whole: the census models what its rays cross; before the entry/exit
  margin and the hops were modelled, 2^3 with the leap was 1.44x its count);
- the leap-off / leap-forced ratio, what the leap decision rests on, within
  15 % of the counted ratio at every size (it was 0.56x of it at 2^3, at
  256^2 over two views)."""
import json
import os
import subprocess
import sys

import bvtest

SOURCE = os.environ.get("BRICKVERTEX_SOURCE_DIR") or os.path.abspath(
    os.path.join(os.path.dirname(__file__), "..", ".."))
_, temp = bvtest.arguments()
out = os.path.join(temp, "census-check-small.json")
command = [sys.executable, os.path.join(SOURCE, "Benchmarks", "census_check.py"), "--scenes", "grid-blobs-128",
           "--views", "1", "--window", "160", "--json", out]
print("running: %s" % " ".join(command))
sys.stdout.flush()
p = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
print(p.stdout[-4000:])
bvtest.check(p.returncode == 0, "census_check.py exited with %d" % p.returncode)
with open(out) as f:
    result = json.load(f)
bvtest.check(len(result) == 1, "no result for the blob scene")
rows, sizes = result[0]["rows"], result[0]["sizes"]
# Sizes 2-32 each with the leap off and forced: all ten are candidates here.
present = sorted((r["size"], r["leap"]) for r in rows)
bvtest.check(present == sorted((s, leap) for s in (2, 4, 8, 16, 32) for leap in (False, True)) and len(sizes) == 5,
             "configurations missing: %s" % present)
failures = []
for r in rows:
    ratio = r["predicted"] / max(r["counted"], 1)
    if not 0.8 <= ratio <= 1.25:
        failures.append("size %d leap %s: predicted %.0f, counted %d (%.2fx)" % (
            r["size"], r["leap"], r["predicted"], r["counted"], ratio))
for s in sizes:
    error = s["leap_ratio_predicted"] / s["leap_ratio_counted"]
    if not 1 / 1.15 <= error <= 1.15:
        failures.append("size %d: leap-off / leap-on predicted %.3f, counted %.3f" % (
            s["size"], s["leap_ratio_predicted"], s["leap_ratio_counted"]))
for f in failures:
    print("FAILED: " + f)
bvtest.check(not failures, "%d census predictions off" % len(failures))
print("the census predicted every configuration's samples within 25 %% and the leap ratio within 15 %% "
      "(%d configurations)" % len(rows))

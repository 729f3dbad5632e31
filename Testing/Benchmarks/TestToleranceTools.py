"""The skipping tolerance's study tools (issue 14), run small on one faint-tail
scene (engine-tail; label data: skipped when engine.vti is absent, a failure
under BRICKVERTEX_REQUIRE_DATA=1), checked for content, never for timings:
- Benchmarks/tolerance_ceiling.py: a ceiling for every level, at least 1 and
  not falling as the level rises;
- Benchmarks/tolerance.py: no frame off by more than its tolerance (the
  script's own image checks: exact frames against VTK's, the others against
  the exact frame of their size), and at a fixed brick size no more samples
  at 8/255 than at 0 (a leap never adds samples; the automatic size may pick
  another configuration at each tolerance)."""
import json
import os
import subprocess
import sys

import bvtest

SOURCE = os.environ.get("BRICKVERTEX_SOURCE_DIR") or os.path.abspath(
    os.path.join(os.path.dirname(__file__), "..", ".."))
bvtest.shared_data("engine.vti")  # skips (125) or fails when absent
_, temp = bvtest.arguments()


def run(script, *args):
    out = os.path.join(temp, os.path.splitext(script)[0] + "-small.json")
    command = [sys.executable, os.path.join(SOURCE, "Benchmarks", script), "--scenes", "engine-tail",
               "--views", "1", "--json", out] + list(args)
    print("running: %s" % " ".join(command))
    sys.stdout.flush()
    p = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(p.stdout[-3000:])
    bvtest.check(p.returncode == 0, "%s exited with %d" % (script, p.returncode))
    with open(out) as f:
        return json.load(f)


ceiling = run("tolerance_ceiling.py", "--rays", "32")
bvtest.check(len(ceiling) == 1 and ceiling[0]["rays"] > 0, "no rays met the volume: %s" % ceiling)
levels = sorted(ceiling[0]["ceiling"], key=int)
values = [ceiling[0]["ceiling"][k] for k in levels]
bvtest.check(all(v >= 1.0 for v in values) and values == sorted(values),
             "ceilings below 1 or falling with the level: %s" % dict(zip(levels, values)))

sizes = run("tolerance.py", "--window", "128", "--sizes", "4", "0", "--levels", "0", "8", "--rounds", "1")
bvtest.check(len(sizes) == 1 and not sizes[0]["violations"], "frames off by more than their tolerance: %s" %
             (sizes[0]["violations"] if sizes else "no result"))
rows = {(r["size"], r["level"]): r for r in sizes[0]["rows"]}
bvtest.check(rows[(4, 8)]["samples"] <= rows[(4, 0)]["samples"],
             "size 4: %d samples at 8/255, %d exact" % (rows[(4, 8)]["samples"], rows[(4, 0)]["samples"]))
print("the tolerance tools ran: ceilings %s; samples at size 4: %d exact, %d at 8/255" % (
    dict(zip(levels, ["%.3f" % v for v in values])), rows[(4, 0)]["samples"], rows[(4, 8)]["samples"]))

"""The regime grid (`./run bench --grid`, issue 12), run tiny (--quick, two
64^3 generated scenes at 160^2) with two rounds per orbit position. Checked
for content, never for timings:
- the interleaved orbit (bvbench.timing.orbit) renders every method once per
  position and round, in a rotated order, and a method's time at a position
  is the median of its rounds (a stub stage with known frame times);
- every regime's row holds every fixed configuration's frames (one per
  position), auto's ratio to the best fixed configuration and to the fixed
  configuration it settled on (its own: same brick size, same leap), and
  every frame checked against VTK's passed;
- the report (grid.md) shows the rounds, the ratio to auto's own
  configuration, and the slowest frame of an exploration and of a switch
  that was not one apart."""
import json
import os
import statistics
import subprocess
import sys

import bvtest

SOURCE = os.environ.get("BRICKVERTEX_SOURCE_DIR") or os.path.abspath(
    os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(SOURCE, "Benchmarks"))
from bvbench import timing  # noqa: E402

failures = []


# 1. The orbit's rounds, on a stub stage: method m's frame at position v,
# round r takes 10 * (m + 1) + v + (30 if r == 1 else 0) ms (a hiccup in
# the second round), so the median of three rounds is the plain time.
class Key(object):
    def __init__(self, key):
        self.key = key
        self.view_stride = 1


class StubStage(object):
    def __init__(self):
        self.view = None
        self.order = []
        self.rounds = {}

    def set_view(self, view):
        self.view = view

    def render(self, mapper):
        r = self.rounds.get((mapper, self.view), 0)
        self.rounds[(mapper, self.view)] = r + 1
        self.order.append((self.view, mapper))
        return 10.0 * (mapper + 1) + self.view + (30.0 if r == 1 else 0.0)


stage = StubStage()
entries = [(Key("m%d" % m), m) for m in range(3)]
times = timing.orbit(stage, entries, 2, repeats=3)
for m in range(3):
    for v in range(2):
        expected = 10.0 * (m + 1) + v
        if times["m%d" % m][v] != expected or stage.rounds[(m, v)] != 3:
            failures.append("orbit: m%d at %d took %s (expected %s) in %d rounds" % (
                m, v, times["m%d" % m][v], expected, stage.rounds[(m, v)]))
# Each round rotated once more than the one before.
first = [stage.order[3 * r][1] for r in range(6)]
if first != [0, 1, 2, 0, 1, 2]:
    failures.append("orbit: the rounds start with %s (expected rotations 0 1 2 0 1 2)" % first)
single = timing.orbit(StubStage(), entries, 2)
if single["m1"] != {0: 20.0, 1: 21.0}:
    failures.append("orbit without rounds: %s" % single["m1"])

# 2. The grid itself, tiny.
_, temp = bvtest.arguments()
out = os.path.join(temp, "grid-quick")
command = [sys.executable, os.path.join(SOURCE, "Benchmarks", "bench.py"), "--grid", "--quick",
           "--grid-repeats", "2", "--out", out]
print("running: %s" % " ".join(command))
sys.stdout.flush()
p = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
print(p.stdout[-3000:])
bvtest.check(p.returncode == 0, "bench.py --grid --quick exited with %d" % p.returncode)
with open(os.path.join(out, "results.json")) as f:
    data = json.load(f)
rows = [r for part in data["parts"] for r in part.get("rows", [])]
bvtest.check(data.get("repeats") == 2 and data.get("views") == 2, "rounds %s, positions %s" % (
    data.get("repeats"), data.get("views")))
bvtest.check(len(rows) == 4, "%d regimes (expected 2 scenes x shading on and off)" % len(rows))
for r in rows:
    name = "%s shade=%s" % (r["scene"], r["shade"])
    auto = r["auto"]
    for key, fixed in r["fixed"].items():
        if len(fixed.get("frames_ms", [])) != 2 or not fixed["error"]["passed"]:
            failures.append("%s: %s has %s frames, image passed %s" % (
                name, key, len(fixed.get("frames_ms", [])), fixed["error"]["passed"]))
    own = auto.get("own_fixed")
    st = auto["state"]
    if own is None or r["fixed"][own]["brick_size"] != st["brick_size"] or \
            bool(r["fixed"][own]["leap_active"]) != bool(st["leap"]):
        failures.append("%s: auto at %s, its own configuration %s" % (name, st, own))
    for figure in ("ratio_to_best", "ratio_to_own"):
        if not (auto.get(figure) or 0) > 0:
            failures.append("%s: no %s (%s)" % (name, figure, auto.get(figure)))
    if own is not None and auto.get("ratio_to_own") != auto["ratio_to"][own]:
        failures.append("%s: ratio to its own %s, to %s %s" % (
            name, auto.get("ratio_to_own"), own, auto["ratio_to"][own]))
    if not auto["error"]["passed"]:
        failures.append("%s: auto's frame differs from VTK's" % name)
with open(os.path.join(out, "grid.md")) as f:
    report = f.read()
for text in ("2 rounds at each", "auto/own", "the fixed configuration it settled on", "while exploring (cold start)",
             "a switch that was not an exploration", "switch slowdown"):
    if text not in report:
        failures.append("the report lacks %r" % text)
print("auto / its own configuration, median over the regimes: %.2f" % statistics.median(
    [r["auto"]["ratio_to_own"] or 0 for r in rows]))
for f in failures:
    print("FAILED: " + f)
bvtest.check(not failures, "%d grid checks failed" % len(failures))
print("the grid's rows, rounds and report hold what they should (%d regimes)" % len(rows))

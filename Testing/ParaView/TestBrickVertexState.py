"""BrickSize, EmptySpaceSkipping and SkippingTolerance are ordinary ParaView
properties:

- a state file (.pvsm) saved with a non-default BrickSize (and skipping off)
  loads back with them, into a fresh session, and the mapper uses them
  (SkippingTolerance 4/255: both GPU mappers of the smart mapper get it);
- Python trace records them (traced as ParaView's properties panel traces an
  Apply: a PropertiesModified trace item), and running the trace in a fresh
  session reproduces them.
"""
import os

from paraview import smtrace
from paraview.simple import (CreateView, FindSource, GetActiveViewOrCreate, GetDisplayProperties,
                             GetRenderViews, GetRepresentation, LoadState, Render, ResetSession,
                             SaveState, SetActiveView, Wavelet)

import bvtest
import pvtest

NAME = "TestBrickVertexState"
OPACITY = [(37.0, 0.0), (180.0, 0.0), (277.0, 0.8)]
TOLERANCE = 4 / 255.0
pvtest.ensure_plugin()


def scene():
    view = CreateView("RenderView")
    SetActiveView(view)
    view.ViewSize = [160, 160]
    source = Wavelet(registrationName="BVWavelet", WholeExtent=[-20, 20, -20, 20, -20, 20])
    display = pvtest.show_volume(source, view, "RTData")
    pvtest.set_opacity("RTData", OPACITY)
    return view, display


def check_loaded(view, display, what):
    bvtest.check(display.GetProperty("Representation").GetData() == pvtest.REPRESENTATION,
                 "%s: representation is %r" % (what, display.GetProperty("Representation").GetData()))
    bvtest.check(display.BrickSize == 16, "%s: BrickSize is %r, expected 16" % (what, display.BrickSize))
    bvtest.check(display.EmptySpaceSkipping == 0,
                 "%s: EmptySpaceSkipping is %r, expected 0" % (what, display.EmptySpaceSkipping))
    bvtest.check(abs(display.SkippingTolerance - TOLERANCE) < 1e-12,
                 "%s: SkippingTolerance is %r, expected %r" % (what, display.SkippingTolerance, TOLERANCE))
    Render(view)
    mapper = pvtest.smart_mapper(display)
    bvtest.check(abs(mapper.GetSkippingTolerance() - TOLERANCE) < 1e-12 and
                 abs(mapper.GetBrickVertexLowResMapper().GetSkippingTolerance() - TOLERANCE) < 1e-12,
                 "%s: the mappers have SkippingTolerance %r" % (what, mapper.GetSkippingTolerance()))
    bvtest.check(mapper.GetBrickSize() == 16 and not mapper.GetEmptySpaceSkipping(),
                 "%s: the mapper has BrickSize %d, skipping %d" % (
                     what, mapper.GetBrickSize(), mapper.GetEmptySpaceSkipping()))
    # Skipping back on: the loaded brick size is the one the mapper bricks with.
    # (The trace does not hold the opacity set from Python: set it again.)
    pvtest.set_opacity("RTData", OPACITY)
    display.EmptySpaceSkipping = 1
    Render(view)
    stats = pvtest.statistics(display)
    bvtest.check(stats["BrickSizeInUse"] == 16 and stats["SkippingActive"] == 1,
                 "%s: bricks of %d, skipping %d (%s)" % (what, stats["BrickSizeInUse"],
                                                        stats["SkippingActive"], stats["FallbackReason"]))
    print("%s: BrickSize 16, EmptySpaceSkipping 0 restored; %d bricks of 16" % (
        what, stats["NumberOfBricks"]))


# 1. Python trace (first: tracing starts in a session of its own).
tracer = smtrace.start_trace()
view, display = scene()
item = smtrace.PropertiesModified(display)  # what the properties panel's Apply traces
display.BrickSize = 16
display.EmptySpaceSkipping = 0
display.SkippingTolerance = TOLERANCE
item.finalize()
del item
trace = smtrace.stop_trace()
with open(bvtest.temp_path(NAME + ".trace.py"), "w") as f:
    f.write(trace)
lines = [line.strip() for line in trace.splitlines()]
for expected in ("BrickSize = 16", "EmptySpaceSkipping = 0", "SetRepresentationType('%s')" %
                 pvtest.REPRESENTATION):
    bvtest.check(any(line.endswith(expected) for line in lines),
                 "the trace does not record %r:\n%s" % (expected, trace))
traced = [line.split("=", 1)[1] for line in lines if "SkippingTolerance =" in line]
bvtest.check(len(traced) == 1 and abs(float(traced[0]) - TOLERANCE) < 1e-9,
             "the trace does not record SkippingTolerance = %r:\n%s" % (TOLERANCE, trace))
print("trace records: %s" % [line for line in lines if "BrickSize" in line or
                             "EmptySpaceSkipping" in line or "SkippingTolerance" in line])

ResetSession()
exec(compile(trace, "trace", "exec"), {"__name__": "__trace__"})
view = GetActiveViewOrCreate("RenderView")
display = GetDisplayProperties(FindSource("BVWavelet"), view)
check_loaded(view, display, "trace replay")

# 2. State file.
ResetSession()
view, display = scene()
bvtest.check(display.BrickSize == 0 and display.EmptySpaceSkipping == 1 and display.SkippingTolerance == 0,
             "defaults are BrickSize %r, EmptySpaceSkipping %r, SkippingTolerance %r" % (
                 display.BrickSize, display.EmptySpaceSkipping, display.SkippingTolerance))
display.BrickSize = 16
display.EmptySpaceSkipping = 0
display.SkippingTolerance = TOLERANCE
Render(view)
state = bvtest.temp_path(NAME + ".pvsm")
SaveState(state)
text = open(state).read()
bvtest.check('name="BrickSize"' in text, "the state file has no BrickSize")
bvtest.check('name="SkippingTolerance"' in text, "the state file has no SkippingTolerance")
ResetSession()
bvtest.check(FindSource("BVWavelet") is None, "ResetSession left the source")
LoadState(state)
views = GetRenderViews()
bvtest.check(len(views) == 1, "the state file loaded %d render views" % len(views))
view = views[0]
SetActiveView(view)
display = GetRepresentation(FindSource("BVWavelet"), view)
check_loaded(view, display, "state file")

print("passed")

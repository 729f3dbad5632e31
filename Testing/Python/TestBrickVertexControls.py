"""Controls for the equality tests (and what rounding alone does).

- Null injection (the same injected lookups, nothing applied): must equal VTK.
- Ray start half a step off VTK's sample lattice: must FAIL the comparison,
  so the equality tests can tell a shifted lattice from a correct one.
- Ray start computed as origin + k * step instead of k accumulated steps:
  reported (the rounding the exact mode avoids), not asserted.
On a perspective and a parallel camera, with and without jittering."""
import bvscenes
import bvtest

image = bvscenes.phantom()
M = bvscenes.brick_mapper
for camera in ("outside", "parallel"):
    for jitter in (False, True):
        tag = "%s%s" % (camera, "-jitter" if jitter else "")
        results = {}
        for control, label in ((M().RAY_CAST_EXACT, "exact"),
                               (M().RAY_CAST_NULL_INJECTION, "null-injection"),
                               (M().RAY_CAST_OFF_LATTICE, "off-lattice"),
                               (M().RAY_CAST_MULTIPLIED_START, "multiplied-start")):
            scene = bvscenes.EqualityScene(image, opacity="ramp", camera=camera, jitter=jitter,
                                           sample_distance=0.7)
            mapper = scene.configure(M(8))
            mapper.SetRayCastControl(control)
            results[label] = scene.compare(mapper, "Control-%s-%s" % (tag, label))
            bvscenes.check_skipping(mapper, label)
            print("%-22s %-17s %s" % (tag, label, bvtest.summary(results[label])))
        bvtest.check(results["exact"]["passed"], "%s: exact mode differs from VTK" % tag)
        bvtest.check(results["null-injection"]["passed"], "%s: null injection changed the image" % tag)
        bvtest.check(results["null-injection"]["identical_fraction"] == 1.0,
                     "%s: null injection is not bit-identical" % tag)
        bvtest.check(not results["off-lattice"]["passed"],
                     "%s: a start off the lattice went unnoticed" % tag)

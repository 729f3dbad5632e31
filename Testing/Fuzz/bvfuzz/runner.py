"""One case: its scene program run in child processes, classified.

The first child renders VTK's mapper and BrickVertex's (directly, or
through the factory override when the spec says so) in one process and one
window. Every frame is compared by the project's rule (bvtest.compare, i.e.
bv-image-compare: >= 99.5 % of the covered pixels identical, <= 0.05 % above
2/255, none above 8/255; an empty frame in both is equal). Then:

- a frame that differs: a second child renders VTK's mapper twice (two
  instances) and BrickVertex's with skipping off; VTK against itself tells
  VTK's own nondeterminism apart ("vtk-nondeterministic": only when ours
  equals VTK's on every frame on which VTK's two mappers, and VTK's mapper in
  both children, agree, and one of VTK's frames on every other frame that
  skipped (a fallback frame is the superclass's own); a difference
  on such a frame stays ours; or when every frame of ours fell back, since
  VTK's agreeing frames then agree by chance), skipping off tells a difference of skipping
  ("diff") from one the mapper makes even without skipping ("diff-noskip");
- a difference only on frames of ours that fell back (the superclass's own
  frames) that VTK reproduces and that does not come back when the first
  child runs again: "fallback-flaky" (not ours, counted apart);
- a child that crashes, hangs or raises: each mapper again on its own; if
  VTK's alone fails too, "vtk-crash" / "vtk-hang" (BrickVertex's own run is
  recorded: it must do no worse), if only ours fails "crash" / "hang" /
  "exception", if neither alone fails VTK's mapper twice in one process: if
  that fails too, "vtk-crash" / "vtk-hang", else "crash-sequence";
- messages (VTK errors and warnings) BrickVertex's run printed and VTK's did
  not: "messages"; GL errors left after one of our frames and not after
  VTK's: "gl-error"; a frame without skipping and without a fallback reason:
  "no-reason".
"""
import json
import os
import signal
import subprocess
import sys
import time

from . import program, runtime

# Children of VTK's mapper alone that ask whether VTK reproduces a frame
# that differs only where ours fell back (the superclass's own frame); with
# VTK unstable in half its children, 4 miss it 1 time in 16.
VTK_REPRODUCE_CHILDREN = 4
OURS = {"diff", "diff-noskip", "crash", "hang", "exception", "messages", "gl-error", "no-reason",
        "crash-sequence"}
NOT_OURS = {"pass", "vtk-crash", "vtk-hang", "vtk-nondeterministic", "fallback-flaky"}
# A case the generator could not build (a bug of the generator, not of a mapper).
GENERATOR = {"spec-error"}


def run_child(script, modes, out, timeout):
    """Runs the scene program with `modes`. Returns (status, result, log):
    status ok | crash (signal or exit code) | hang | exception (a Python
    exception in the program)."""
    os.makedirs(out, exist_ok=True)
    start = time.time()
    with open(os.path.join(out, "child.log"), "w") as log:
        child = subprocess.Popen([sys.executable, script, "--modes", ",".join(modes), "--out", out],
                                 stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        try:
            rc = child.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(child.pid, signal.SIGKILL)
            child.wait()
            rc = None
    with open(os.path.join(out, "child.log"), errors="replace") as f:
        text = f.read()
    result = None
    path = os.path.join(out, "result.json")
    if os.path.exists(path):
        with open(path) as f:
            result = json.load(f)
    if rc is None:
        status = "hang"
    elif rc == 0 and result and all(m["finished"] for m in result["modes"]) and \
            len(result["modes"]) == len(modes):
        status = "ok"
    elif rc == 1 and "Traceback" in text:
        status = "exception"
    else:
        status = "crash"
    return status, result, {"rc": rc, "seconds": round(time.time() - start, 2), "tail": text[-1500:]}


def frames(result, mode):
    return [m for m in result["modes"] if m["mode"] == mode][0]


def compare_frames(test, reference, background):
    return [runtime.compare_frame(a, b, background) for a, b in zip(test["frames"], reference["frames"])]


def stats(comparison):
    return {"covered": comparison["covered"], "identical": round(comparison["identical_fraction"], 5),
            "max": comparison["max_difference"], "major": round(comparison["major_fraction"], 5),
            "psnr": None if comparison["psnr"] > 1e300 else round(comparison["psnr"], 2)}


def first_error_line(text):
    lines = [l for l in text.strip().split("\n") if l.strip()]
    return lines[-1][:300] if lines else ""


class Runner(object):
    def __init__(self, workdir, timeout=120.0):
        self.workdir = workdir
        self.timeout = timeout
        self.count = 0

    def evaluate(self, spec, name=None):
        """Classify one spec. Returns the record (see module docstring)."""
        self.count += 1
        name = name or "eval-%d" % self.count
        folder = os.path.join(self.workdir, name)
        os.makedirs(folder, exist_ok=True)
        script = os.path.join(folder, "scene.py")
        with open(script, "w") as f:
            f.write(program.program(spec, filename="scene.py"))
        background = [int(round(255 * c)) for c in spec["background"]]
        ours = "factory" if spec.get("via_factory") else "bv"
        start = time.time()
        record = {"folder": folder, "ours": ours}
        status, result, log = run_child(script, ["vtk", ours], os.path.join(folder, "a"), self.timeout)
        record["child_seconds"] = [log["seconds"]]
        if status != "ok":
            self.isolate(record, script, folder, status, log)
        else:
            self.check(record, script, folder, result, ours, background)
        record["seconds"] = round(time.time() - start, 2)
        return record

    def isolate(self, record, script, folder, status, log):
        """A crash, hang or exception: each mapper on its own."""
        vtk_status, _, vtk_log = run_child(script, ["vtk"], os.path.join(folder, "vtk-alone"), self.timeout)
        bv_status, bv_result, bv_log = run_child(script, [record["ours"]], os.path.join(folder, "bv-alone"),
                                                 self.timeout)
        record["child_seconds"] += [vtk_log["seconds"], bv_log["seconds"]]
        record["detail"] = {"together": status, "vtk_alone": vtk_status, "bv_alone": bv_status,
                            "rc": log["rc"], "vtk_rc": vtk_log["rc"], "bv_rc": bv_log["rc"],
                            "error": first_error_line(log["tail"]),
                            "vtk_error": first_error_line(vtk_log["tail"]),
                            "bv_error": first_error_line(bv_log["tail"])}
        if vtk_status == "exception":
            # A Python exception in the scene program with VTK's mapper.
            record["result"] = "spec-error"
        elif vtk_status in ("crash", "exception"):
            record["result"] = "vtk-crash"
        elif vtk_status == "hang":
            record["result"] = "vtk-hang"
        elif bv_status != "ok":
            record["result"] = bv_status
        else:
            # Neither alone fails: does VTK's mapper fail after VTK's own in
            # one process? (Seed 21 cases 1301 and 1512: two of VTK's mappers
            # crash, or hang, just as VTK's and ours do.)
            vv_status, _, vv_log = run_child(script, ["vtk", "vtk2"], os.path.join(folder, "vtk-twice"),
                                             self.timeout)
            record["child_seconds"].append(vv_log["seconds"])
            record["detail"]["vtk_twice"] = vv_status
            if vv_status in ("crash", "hang"):
                record["result"] = "vtk-" + vv_status
            else:
                record["result"] = "crash-sequence"
        if bv_result:
            record["frames"] = [self.state(f) for f in bv_result["modes"][0]["frames"]]

    @staticmethod
    def state(frame):
        return {k: frame.get(k) for k in ("skipping", "reason", "bricks", "visible", "brick_size", "leaping")}

    def check(self, record, script, folder, result, ours, background):
        vtk_run, bv_run = frames(result, "vtk"), frames(result, ours)
        comparisons = compare_frames(bv_run, vtk_run, background)
        record["stats"] = [stats(c) for c in comparisons]
        record["frames"] = [self.state(f) for f in bv_run["frames"]]
        problems = []
        if not all(c["passed"] for c in comparisons):
            problems.append(self.explain_difference(record, script, folder, background, comparisons,
                                                    bv_run, vtk_run, ours))
        extra = [m for m in bv_run["messages"] if m not in vtk_run["messages"]]
        if extra:
            problems.append("messages")
            record["messages"] = extra[:5]
        gl = [sorted(set(b["gl_errors"]) - set(v["gl_errors"])) for b, v in zip(bv_run["frames"], vtk_run["frames"])]
        if any(gl):
            problems.append("gl-error")
            record["gl_errors"] = gl
        if any(not f["skipping"] and not f["reason"] for f in bv_run["frames"]):
            problems.append("no-reason")
        record["vtk_messages"] = vtk_run["messages"][:5]
        record["result"] = problems[0] if problems else "pass"
        record["problems"] = problems

    def explain_difference(self, record, script, folder, background, comparisons, bv_run, vtk_run, ours):
        status, result, log = run_child(script, ["vtk", "vtk2", "bv-noskip"], os.path.join(folder, "b"),
                                        self.timeout)
        record["child_seconds"].append(log["seconds"])
        if status != "ok":
            record["detail"] = {"second_run": status, "error": first_error_line(log["tail"])}
            return "diff"
        vtk_b = frames(result, "vtk")
        vtk_again = compare_frames(frames(result, "vtk2"), vtk_b, background)
        # VTK's mapper in the first child against itself in the second (VTK
        # 9.2 is not always reproducible from process to process, e.g. after
        # data edits of a partitioned volume).
        vtk_across = compare_frames(vtk_b, vtk_run, background)
        noskip = compare_frames(frames(result, "bv-noskip"), vtk_b, background)
        record["vtk_vs_vtk"] = [stats(c) for c in vtk_again]
        record["vtk_across_runs"] = [stats(c) for c in vtk_across]
        record["noskip_stats"] = [stats(c) for c in noskip]
        # Where VTK's mapper does not agree with itself, only the frames it
        # agrees on can judge ours: a difference there is ours. On the others
        # ours must still equal one of VTK's own frames.
        stable = [k for k in range(len(vtk_again))
                  if vtk_again[k]["passed"] and (k >= len(vtk_across) or vtk_across[k]["passed"])]
        if len(stable) < len(vtk_again):
            unstable = [k for k in range(len(vtk_again)) if k not in stable]
            record["vtk_unstable_frames"] = unstable
            ours_b = compare_frames(bv_run, vtk_b, background)
            ours_vtk2 = compare_frames(bv_run, frames(result, "vtk2"), background)
            # (A frame of ours that fell back is the superclass's own frame:
            # where VTK's differs from run to run, so may it.)
            like_some_vtk = all(
                (k < len(bv_run["frames"]) and not bv_run["frames"][k].get("skipping")) or
                any(c[k]["passed"] for c in (comparisons, ours_b, ours_vtk2) if k < len(c))
                for k in unstable)
            if like_some_vtk and all(comparisons[k]["passed"] for k in stable if k < len(comparisons)):
                return "vtk-nondeterministic"
            # Every frame of ours fell back (the superclass's own frames) in a
            # scene VTK does not render the same way twice: its "stable" frames
            # agree by chance (seed 26 case 1093: partitioned cell data, negative
            # spacing; VTK's two mappers differ on every frame in one run and
            # on one in the next), so they cannot tell ours apart.
            if bv_run["frames"] and all(not f.get("skipping") for f in bv_run["frames"]):
                record["all_fallback_vtk_unstable"] = True
                return "vtk-nondeterministic"
        # Every differing frame of ours fell back (the superclass's own
        # frame): a third child asks whether VTK reproduces those frames at
        # all (VTK 9.2 renders some scenes, e.g. partitioned cell data with
        # blocks one cell thick, from memory it never filled). If it does
        # not, the difference is VTK's; if it does, it stays ours. VTK may
        # agree with itself by chance in one child (seed 35 case 53:
        # partitioned cell data with jitter, VTK's two mappers differ in 3
        # of 6 children of their own), so up to VTK_REPRODUCE_CHILDREN
        # children ask, stopping at the first that shows VTK unstable.
        differing = [k for k, c in enumerate(comparisons) if not c["passed"]]
        if differing and all(k < len(bv_run["frames"]) and not bv_run["frames"][k].get("skipping")
                             for k in differing):
            record["vtk_unstable_frames_third_run"] = []
            for attempt in range(VTK_REPRODUCE_CHILDREN):
                status, third, log = run_child(script, ["vtk", "vtk2"],
                                               os.path.join(folder, "c%s" % (attempt or "")), self.timeout)
                record["child_seconds"].append(log["seconds"])
                if status != "ok":
                    break
                vtk_c = frames(third, "vtk")
                again_c = compare_frames(frames(third, "vtk2"), vtk_c, background)
                across_c = compare_frames(vtk_c, vtk_run, background)
                unstable_c = [k for k in differing if k < len(again_c) and
                              not (again_c[k]["passed"] and across_c[k]["passed"])]
                record["vtk_unstable_frames_third_run"] = unstable_c
                record["vtk_reproduce_children"] = attempt + 1
                if unstable_c:
                    return "vtk-nondeterministic"
            # VTK reproduces its frames: does ours, the superclass's own
            # frames, differ again when the first child runs again? (Seed 25
            # case 193: partitioned cell data with jitter, under a campaign's
            # load, once 3/255 off; alone and four at a time, equal.) A
            # difference that does not come back is counted apart, as
            # "fallback-flaky", never as a pass.
            status, again, log = run_child(script, ["vtk", ours], os.path.join(folder, "d"), self.timeout)
            record["child_seconds"].append(log["seconds"])
            if status == "ok":
                rerun = compare_frames(frames(again, ours), frames(again, "vtk"), background)
                record["fallback_rerun_stats"] = [stats(c) for c in rerun]
                if len(rerun) == len(comparisons) and all(c["passed"] for c in rerun):
                    return "fallback-flaky"
        if not all(noskip[k]["passed"] for k in stable if k < len(noskip)):
            return "diff-noskip"
        return "diff"


def is_ours(result):
    return result in OURS

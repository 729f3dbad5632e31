"""The summary of a fuzzing log: results, per feature, per fallback reason."""
import collections
import json
import re
import statistics

from . import runner


def reason_key(frame):
    if frame.get("skipping"):
        return "(skipping)"
    # Numbers in a reason (counts, sizes, ranges) would split one reason into
    # many; names with digits ("VTK 9.2", "2D") stay.
    return re.sub(r"(?<![A-Za-z\d.])(?!9\.2\b)-?\d+(?:\.\d+)?(?:e[+-]?\d+)?(?![\dA-Za-z])", "N",
                  frame.get("reason") or "(none)")


def summarise(records):
    results = collections.Counter(r["result"] for r in records)
    features = collections.defaultdict(collections.Counter)
    for r in records:
        for tag in r.get("features", []):
            features[tag]["cases"] += 1
            features[tag][r["result"]] += 1
    frame_reasons, case_reasons = collections.Counter(), collections.Counter()
    for r in records:
        frames = r.get("frames") or []
        for f in frames:
            frame_reasons[reason_key(f)] += 1
        if frames:
            case_reasons[reason_key(frames[0])] += 1
    seconds = [r["seconds"] for r in records if "seconds" in r]
    visible = sum(1 for r in records if any(s["covered"] > 0 for s in r.get("stats", [])))
    failures = [{"index": r.get("index"), "seed": r.get("seed"), "result": r["result"],
                 "problems": r.get("problems"), "stats": r.get("stats"), "detail": r.get("detail"),
                 "noskip_stats": r.get("noskip_stats"), "reproducer": r.get("reproducer"),
                 "folder": r.get("folder"), "features": r.get("features")}
                for r in records if runner.is_ours(r["result"]) or r["result"] in runner.GENERATOR]
    return {"cases": len(records), "results": dict(results), "ours": sum(results[c] for c in runner.OURS),
            "visible_cases": visible, "frames": sum(len(r.get("frames") or []) for r in records),
            "seconds_per_case": {"mean": round(statistics.mean(seconds), 2) if seconds else None,
                                 "median": round(statistics.median(seconds), 2) if seconds else None,
                                 "max": max(seconds) if seconds else None, "total": round(sum(seconds), 1)},
            "features": {k: dict(v) for k, v in sorted(features.items())},
            "fallback_reasons_frames": dict(frame_reasons.most_common()),
            "fallback_reasons_first_frame": dict(case_reasons.most_common()),
            "failures": failures}


def markdown(summary, title):
    s = summary
    lines = ["# %s" % title, "",
             "%d cases (%d frames of this mapper), %d with a difference or crash of ours; %d cases "
             "showed something (a covered pixel)." % (s["cases"], s["frames"], s["ours"], s["visible_cases"]),
             "Seconds per case (all child processes, 2 renders of each frame per mapper run): mean %s, "
             "median %s, max %s; total %s s." % (s["seconds_per_case"]["mean"], s["seconds_per_case"]["median"],
                                                 s["seconds_per_case"]["max"], s["seconds_per_case"]["total"]),
             "", "## Results", "", "| result | cases |", "|---|---|"]
    lines += ["| %s | %d |" % kv for kv in sorted(s["results"].items(), key=lambda kv: -kv[1])]
    lines += ["", "## Fallback reasons (frames of this mapper)", "", "| reason | frames | share |", "|---|---|---|"]
    total = max(1, sum(s["fallback_reasons_frames"].values()))
    lines += ["| %s | %d | %.1f %% |" % (k, v, 100.0 * v / total) for k, v in s["fallback_reasons_frames"].items()]
    lines += ["", "## By feature", "", "| feature | cases | pass | not ours | ours |", "|---|---|---|---|---|"]
    for tag, counts in s["features"].items():
        ours = {k: v for k, v in counts.items() if k in runner.OURS}
        other = {k: v for k, v in counts.items() if k not in runner.OURS and k not in ("cases", "pass")}
        lines.append("| %s | %d | %d | %s | %s |" % (
            tag, counts["cases"], counts.get("pass", 0), ", ".join("%s %d" % kv for kv in sorted(other.items())),
            ", ".join("%s %d" % kv for kv in sorted(ours.items()))))
    if s["failures"]:
        lines += ["", "## Failures", ""]
        for f in s["failures"]:
            lines.append("- case %s (seed %s): **%s** %s%s" % (
                f["index"], f["seed"], f["result"],
                json.dumps([{k: v for k, v in st.items() if k in ("max", "identical")} for st in (f["stats"] or [])]),
                " reproducer: %s" % f["reproducer"] if f["reproducer"] else " scene: %s/scene.py" % f["folder"]))
    return "\n".join(lines) + "\n"

"""Interleaved timing over a camera orbit, and its statistics.

At every orbit position every method renders one frame, in an order rotated
by one method per position (A B C, B C A, C A B, ...), so that no method
always follows the same neighbour and a slow drift of the machine (other
processes, thermal state) touches every method alike. Each method's figure is
the median of its frames; its ratio to the baseline is the median of the
per-position ratios baseline / method (pairwise: both frames at the same
camera, moments apart). Timings on this shared llvmpipe machine are only
meaningful as such ratios.
"""
import statistics


def rotated(items, shift):
    if not items:
        return []
    shift %= len(items)
    return items[shift:] + items[:shift]


def orbit(stage, entries, views, on_frame=None, after_view=None, repeats=1):
    """Render every entry (method, mapper) once per orbit position, in rotated
    order; entries with view_stride k render at every k-th position only.
    With `repeats` > 1 every position is rendered that many rounds (each
    round in an order rotated once more) and a method's time there is the
    median of its rounds: one frame's hiccup (llvmpipe's threads, the
    machine) no longer decides a position's ratio.
    Calls on_frame(method, view, ms) after each timed frame (the frame is
    still in the window for read-back) and after_view(view) when every
    method has rendered that position. Returns {method key: {view: ms}}."""
    times = {method.key: {} for method, _ in entries}
    repeats = max(1, int(repeats))
    for view in range(views):
        stage.set_view(view)
        rounds = {}
        for r in range(repeats):
            for method, mapper in rotated(list(entries), view * repeats + r):
                if view % method.view_stride:
                    continue
                ms = stage.render(mapper)
                rounds.setdefault(method.key, []).append(ms)
                if on_frame:
                    on_frame(method, view, ms)
        for key, frames in rounds.items():
            times[key][view] = statistics.median(frames)
        if after_view:
            after_view(view)
    return times


def summary(frames, baseline_frames=None):
    """Median, quartiles and frames/s of {view: ms}; with the baseline's
    frames, the pairwise ratio (median over shared views of baseline/method:
    > 1 means faster than the baseline)."""
    values = sorted(frames.values())
    if not values:
        return {"median_ms": None, "fps": None, "ratio": None}
    median = statistics.median(values)
    out = {"median_ms": median, "fps": 1000.0 / median if median > 0 else None,
           "min_ms": values[0], "max_ms": values[-1],
           "p25_ms": quantile(values, 0.25), "p75_ms": quantile(values, 0.75)}
    if baseline_frames is not None:
        shared = [v for v in frames if v in baseline_frames]
        ratios = sorted(baseline_frames[v] / frames[v] for v in shared if frames[v] > 0)
        out["ratio"] = statistics.median(ratios) if ratios else None
        out["ratio_min"] = ratios[0] if ratios else None
        out["ratio_max"] = ratios[-1] if ratios else None
    return out


def quantile(sorted_values, q):
    if len(sorted_values) == 1:
        return sorted_values[0]
    position = q * (len(sorted_values) - 1)
    lo = int(position)
    hi = min(lo + 1, len(sorted_values) - 1)
    return sorted_values[lo] + (sorted_values[hi] - sorted_values[lo]) * (position - lo)

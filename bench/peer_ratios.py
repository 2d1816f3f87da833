"""Frame-rate ratios at equal error between two renderers (bench/vtk_peer.py).

Each renderer's rows of one image size are points (median ms, RMSE). A
renderer's time at an RMSE is read off its Pareto front (the rows no other row
of it beats in both time and error): the front sorted by RMSE, interpolated
linearly in log time against log RMSE between the two front points that
bracket it, that is the fastest of its methods that reaches that RMSE, with
settings between the ones measured assumed to lie on the line between them.

Outside the front's RMSE range there is no interpolation:
- an RMSE above the front's largest (coarser than its fastest row): its
  fastest row already does better, so its time there is at most that row's
  (an upper bound, "at_most");
- an RMSE below the front's smallest: it does not reach it.
"""
import math

REACHED, AT_MOST, NOT_REACHED = "reached", "at_most", "not_reached"


def pareto_front(points):
    """The points (ms, rmse, ...) no other point beats: no slower and no worse,
    and better in one. Sorted by RMSE, smallest first (so slowest first)."""
    front = [p for p in points
             if not any(q[0] <= p[0] and q[1] <= p[1] and (q[0] < p[0] or q[1] < p[1]) for q in points)]
    return sorted(front, key=lambda p: (p[1], p[0]))


def time_at(front, rmse):
    """(kind, ms, between) on a front from pareto_front at `rmse`: REACHED with
    the interpolated time, AT_MOST with the fastest row's time, or NOT_REACHED
    (ms None); `between`: the labels (a point's third item) of the front
    points the time comes from."""
    if not front:
        return NOT_REACHED, None, []
    if rmse < front[0][1]:
        return NOT_REACHED, None, []
    if rmse > front[-1][1]:
        return AT_MOST, front[-1][0], [front[-1][2]]
    for (t0, e0, label0), (t1, e1, label1) in zip(front, front[1:]):
        if e0 <= rmse <= e1:
            if rmse == e0:
                return REACHED, t0, [label0]
            if rmse == e1:
                return REACHED, t1, [label1]
            # e0 > 0 here: a zero RMSE equal to rmse returned above
            w = (math.log(rmse) - math.log(e0)) / (math.log(e1) - math.log(e0))
            return REACHED, math.exp(math.log(t0) + w * (math.log(t1) - math.log(t0))), [label0, label1]
    return REACHED, front[0][0], [front[0][2]]  # a front of one point, at exactly that RMSE


def at_equal_error(rows, first, second):
    """For each row of renderer `first` (dicts with renderer, setting, width,
    height, median_ms, rmse), the time of renderer `second` at the row's RMSE
    on second's front of the same size: the row's fields and other_kind,
    other_ms (None when not reached), other_between (the front settings
    interpolated between)."""
    result = []
    sizes = sorted({(r["width"], r["height"]) for r in rows}, key=lambda s: s[0] * s[1])
    for size in sizes:
        of_size = [r for r in rows if (r["width"], r["height"]) == size]
        front = pareto_front([(r["median_ms"], r["rmse"], r["setting"]) for r in of_size if r["renderer"] == second])
        for row in (r for r in of_size if r["renderer"] == first):
            kind, ms, between = time_at(front, row["rmse"])
            result.append({**row, "other": second, "other_kind": kind, "other_ms": ms,
                           "other_between": " .. ".join(between)})
    return result


def frame_rate_ratio(entry):
    """Dovetail's frame rate over VTK's at the entry's RMSE, from an
    at_equal_error entry: (ratio, bound) with bound "=" (both measured or
    interpolated), ">=" or "<=" (the other side's time is an upper bound), or
    (None, who) when `who` ("VTK" or "Dovetail") does not reach that RMSE."""
    if entry["other_kind"] == NOT_REACHED:
        return None, "VTK" if entry["other"] == "vtk" else "Dovetail"
    if entry["renderer"] == "vtk":
        ratio = entry["median_ms"] / entry["other_ms"]
        bound = ">=" if entry["other_kind"] == AT_MOST else "="  # our time at most: the ratio at least
    else:
        ratio = entry["other_ms"] / entry["median_ms"]
        bound = "<=" if entry["other_kind"] == AT_MOST else "="
    return ratio, bound


def ratio_text(entry):
    ratio, bound = frame_rate_ratio(entry)
    if ratio is None:
        return f"{bound} does not reach it"
    return {"=": "", ">=": "at least ", "<=": "at most "}[bound] + f"{ratio:.2f}x"


def other_text(entry):
    if entry["other_kind"] == NOT_REACHED:
        return "not reached"
    prefix = "at most " if entry["other_kind"] == AT_MOST else ""
    return f"{prefix}{entry['other_ms']:.1f} ({entry['other_between']})"


def summary(entries, target):
    """Per size, over VTK's rows: the ratios at VTK's RMSE, and how many reach
    `target` (a bound counts only if it is itself at least the target)."""
    lines = []
    for size in sorted({(e["width"], e["height"]) for e in entries}, key=lambda s: s[0] * s[1]):
        ratios = [frame_rate_ratio(e) for e in entries if (e["width"], e["height"]) == size and e["renderer"] == "vtk"]
        reached = [(r, b) for r, b in ratios if r is not None]
        met = sum(1 for r, b in reached if r >= target and b in ("=", ">="))
        text = ", ".join(("at least " if b == ">=" else "") + f"{r:.2f}x" for r, b in reached)
        missing = len(ratios) - len(reached)
        lines.append(f"{size[0]}x{size[1]}: at VTK's {len(ratios)} settings, Dovetail's frame rate over VTK's: "
                     f"{text or 'none'}" + (f" ({missing} at an RMSE Dovetail does not reach)" if missing else "") +
                     f"; {target:g}x or more at {met} of {len(ratios)}")
    return lines


def markdown(vtk_entries, our_entries, preamble, target):
    """The tables the docs quote: at each VTK row's RMSE, and at each of ours."""
    out = list(preamble) + [""]
    out.append("At VTK's RMSE: Dovetail's time on its Pareto front (log-log interpolation between the front "
               "settings named), ratio = VTK ms / Dovetail ms (Dovetail's frame rate over VTK's).")
    out.append("")
    out.append("| size | VTK setting | VTK ms | RMSE | > 4/255 | Dovetail ms at that RMSE (front settings) | ratio |")
    out.append("|---|---|---|---|---|---|---|")
    for e in vtk_entries:
        out.append(f"| {e['width']}x{e['height']} | {e['setting']} | {e['median_ms']:.1f} | {e['rmse']:.4g} | "
                   f"{100 * e['share_over_4']:.1f}% | {other_text(e)} | {ratio_text(e)} |")
    out.append("")
    out.append("The converse, at each of Dovetail's RMSE: VTK's time on its front; ratio = VTK ms / Dovetail ms.")
    out.append("")
    out.append("| size | Dovetail setting | Dovetail ms | RMSE | > 4/255 | front | VTK ms at that RMSE | ratio |")
    out.append("|---|---|---|---|---|---|---|---|")
    for e in our_entries:
        out.append(f"| {e['width']}x{e['height']} | {e['setting']} | {e['median_ms']:.1f} | {e['rmse']:.4g} | "
                   f"{100 * e['share_over_4']:.1f}% | {'*' if e.get('pareto') else ''} | {other_text(e)} | "
                   f"{ratio_text(e)} |")
    out.append("")
    out.extend(f"- {line}" for line in summary(vtk_entries, target))
    return "\n".join(out) + "\n"

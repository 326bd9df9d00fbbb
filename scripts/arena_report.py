#!/usr/bin/python3
"""Report of a garcia-arena sweep or episode directory: report.html (self-contained: the plots
are embedded, it opens from disk), one PNG per plot beside it, and report-data.json with the
numbers every plot was drawn from. Run by `arena report DIR`; needs python3-matplotlib.

Sweep (DIR/summary.csv): each metric (robots on their target, valid assignments and agreement
as shares of the episodes, and the rest; for missions, makespan, latency, wasted travel too)
against each varied axis (replan, planner, arena, robots, targets, loss, radio range), one line per allocator (or per planner when only one allocator was swept), mean over
the episodes of each point with its 95% confidence interval (Student t over seeds and the
other axes; an axis that varies with another, as targets set to "robots", is plotted once); with no varied axis, one bar per series. Means cover every episode that ran to an
outcome, failed ones included; a table per condition counts failures by outcome.
Episode (DIR/result.json): the outcome (for a mission: the targets served), a table per robot,
paths.png, and each robot's distance to the target it was driving to over time
(trajectories.csv; the arena's grid, which turns target cells into world points, comes from
`arena report` as --grid).
"""
import base64
import csv
import html
import json
import math
import os
import sys

T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
        2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
        2.060, 2.056, 2.052, 2.048, 2.045, 2.042]

# Metrics of summary.csv: column, label, unit.
METRICS = [
    ("reached_pct", "robots on their target", "%"),
    ("valid_pct", "valid assignments (no target twice)", "%"),
    ("agreement_pct", "agreement (every robot's view the same)", "%"),
    ("cost_gap_m", "cost gap to the optimum", "m"),
    ("decision_sim_s", "decision time (simulated)", "s"),
    ("messages", "messages per episode", ""),
    ("collisions", "collisions per episode", ""),
    ("path_m", "metres driven per robot", "m"),
    ("reach_s", "time to reach", "s"),
]
# Plotted too when the sweep ran missions (some episode took more than one round).
MISSION_METRICS = [
    ("makespan_s", "mission makespan", "s"),
    ("latency_mean_s", "task latency, appear to served (mean)", "s"),
    ("wasted_m", "wasted travel (team)", "m"),
]
# Every metric is a count, a length, a time or a share: none is below 0, and a share is at
# most 100%. A mean's symmetric interval can cross those bounds; the plots clip it there.
BOUNDS = {"reached_pct": (0.0, 100.0), "valid_pct": (0.0, 100.0), "agreement_pct": (0.0, 100.0)}
DEFAULT_BOUNDS = (0.0, None)
NUMERIC_AXES = {"robots", "targets", "loss", "radio_range"}
AXES = ["replan", "planner", "arena", "robots", "targets", "loss", "radio_range"]
# summary.csv's flag columns: "true", "false", or "n/a" (no decision: counted as neither).
FLAG_METRICS = {"valid_pct": "valid", "agreement_pct": "agreement"}


def stat(values):
    """n, mean, sd, 95% half-width of a list of numbers."""
    n = len(values)
    if n == 0:
        return {"n": 0, "mean": None, "sd": None, "ci95": None}
    mean = sum(values) / n
    if n < 2:
        return {"n": 1, "mean": mean, "sd": 0.0, "ci95": 0.0}
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
    t = T975[n - 2] if n - 1 <= 30 else 1.96
    return {"n": n, "mean": mean, "sd": sd, "ci95": t * sd / math.sqrt(n)}


def number(text):
    try:
        v = float(text)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def episode_metrics(row):
    """The metrics of one summary.csv row (None where the episode gives none)."""
    out = {}
    reached, of = number(row.get("reached")), number(row.get("with_target"))
    out["reached_pct"] = 100.0 * reached / of if reached is not None and of else None
    for metric, col in FLAG_METRICS.items():
        v = row.get(col, "")
        out[metric] = 100.0 if v == "true" else 0.0 if v in ("false", "n/a") else None
    for col, _, _ in METRICS + MISSION_METRICS:
        if col != "reached_pct" and col not in FLAG_METRICS:
            out[col] = number(row.get(col))
    return out


def ran_to_outcome(row):
    """Did the episode run to an outcome? "failed" (exited without a result) and "crashed"
    (did not exit by itself) are the sweep's words for the rows that did not."""
    return (row.get("outcome") not in (None, "", "failed", "crashed")
            and (number(row.get("exit_code")) or 0) >= 0)


def axis_value(row, axis):
    v = row.get(axis, "")
    if axis in NUMERIC_AXES:
        f = number(v)
        return f if f is not None else v
    return v


def embed(path):
    with open(path, "rb") as f:
        return "data:image/png;base64," + base64.b64encode(f.read()).decode("ascii")


def interval(metric, mean, ci):
    """The 95% interval (low, high) of a mean, clipped to what the metric can be."""
    if mean is None:
        return None, None
    lo_bound, hi_bound = BOUNDS.get(metric, DEFAULT_BOUNDS)
    lo, hi = mean - (ci or 0.0), mean + (ci or 0.0)
    # Clipped to the bounds, never past the mean itself: a cost gap below 0 is possible when
    # the assignment is invalid (two robots on one target cost less than the optimum).
    if lo_bound is not None:
        lo = min(max(lo, lo_bound), mean)
    if hi_bound is not None:
        hi = max(min(hi, hi_bound), mean)
    return lo, hi


def clip_axis(ax, metric, data):
    """Keeps the value axis inside what the metric can be (a share within 0..100%, nothing
    below 0), at least a tenth of the range wide, and records the limits in `data`."""
    lo_bound, hi_bound = BOUNDS.get(metric, DEFAULT_BOUNDS)
    lo, hi = ax.get_ylim()
    if lo_bound is not None:
        lo = max(lo, lo_bound)
    if hi_bound is not None:
        hi = min(hi, hi_bound)
        if lo_bound is not None and hi - lo < (hi_bound - lo_bound) / 10:
            lo = max(lo_bound, hi - (hi_bound - lo_bound) / 10)
    if hi <= lo:
        hi = lo + 1.0
    ax.set_ylim(lo, hi)
    data["ylim"] = [lo, hi]


def errorbars(ax, xs, means, los, his, **kw):
    """Points with their (asymmetric, clipped) intervals; clip_on off so that a point on the
    axis's limit (100%, 0) is drawn whole."""
    have = [(x, m, lo, hi) for x, m, lo, hi in zip(xs, means, los, his) if m is not None]
    if not have:
        return
    ax.errorbar([h[0] for h in have], [h[1] for h in have],
                yerr=[[h[1] - h[2] for h in have], [h[3] - h[1] for h in have]],
                capsize=kw.pop("capsize", 3), clip_on=False, **kw)


def fmt(v, digits=3):
    if v is None:
        return "&ndash;"
    return f"{v:.{digits}f}"


def plot_lines(plt, out_dir, metric, label, unit, axis, series_axis, rows):
    """One plot of `metric` against `axis` with a line per series; returns its data."""
    series_names = sorted({r[series_axis] for r in rows})
    xs = sorted({axis_value(r, axis) for r in rows}, key=lambda v: (isinstance(v, str), v))
    data = {"file": f"report-{metric}-vs-{axis}.png", "metric": metric, "axis": axis,
            "series_axis": series_axis, "series": []}
    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=100)
    numeric = axis in NUMERIC_AXES and all(not isinstance(x, str) for x in xs)
    for k, name in enumerate(series_names):
        s = {"name": name, "x": [], "n": [], "mean": [], "sd": [], "ci95": [], "low": [],
             "high": []}
        for i, x in enumerate(xs):
            vals = [episode_metrics(r)[metric] for r in rows
                    if r[series_axis] == name and axis_value(r, axis) == x and ran_to_outcome(r)]
            st = stat([v for v in vals if v is not None])
            s["x"].append(x)
            for key in ("n", "mean", "sd", "ci95"):
                s[key].append(st[key])
            lo, hi = interval(metric, st["mean"], st["ci95"])
            s["low"].append(lo)
            s["high"].append(hi)
        data["series"].append(s)
        # Series side by side (a small dodge), so that equal values do not hide each other.
        span = (max(xs) - min(xs)) if numeric and len(xs) > 1 else 1.0
        dodge = (k - (len(series_names) - 1) / 2) * 0.015 * span
        pos = [x + dodge for x in s["x"]] if numeric else [i + dodge * 5 for i in range(len(xs))]
        errorbars(ax, pos, s["mean"], s["low"], s["high"], marker="o", label=name)
    if not numeric:
        ax.set_xticks(range(len(xs)))
        ax.set_xticklabels([str(x) for x in xs])
    elif len(xs) <= 12:  # ticks at the values the sweep ran (robots 3 and 5, not 3.5)
        ax.set_xticks(xs)
        ax.set_xticklabels([f"{x:g}" for x in xs])
    ax.set_xlabel(axis)
    ax.set_ylabel(label + (f" ({unit})" if unit else ""))
    clip_axis(ax, metric, data)
    ax.set_title(f"{label} by {axis} (mean, 95% CI)")
    ax.grid(True, alpha=0.3)
    ax.legend(title=series_axis, fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, data["file"]))
    plt.close(fig)
    return data


def plot_bars(plt, out_dir, metric, label, unit, series_axis, rows):
    """One bar per series when no axis but the series varies."""
    names = sorted({r[series_axis] for r in rows})
    data = {"file": f"report-{metric}.png", "metric": metric, "axis": None,
            "series_axis": series_axis, "series": []}
    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=100)
    for i, name in enumerate(names):
        vals = [episode_metrics(r)[metric] for r in rows if r[series_axis] == name and ran_to_outcome(r)]
        st = stat([v for v in vals if v is not None])
        lo, hi = interval(metric, st["mean"], st["ci95"])
        data["series"].append({"name": name, "x": [None], "n": [st["n"]], "mean": [st["mean"]],
                               "sd": [st["sd"]], "ci95": [st["ci95"]], "low": [lo],
                               "high": [hi]})
        if st["mean"] is not None:
            ax.bar(i, st["mean"], label=name)
            errorbars(ax, [i], [st["mean"]], [lo], [hi], capsize=4, fmt="none", ecolor="black")
    ax.set_xticks(range(len(names)))
    ax.set_xticklabels(names, rotation=15, fontsize=8)
    ax.set_ylabel(label + (f" ({unit})" if unit else ""))
    clip_axis(ax, metric, data)
    ax.set_title(f"{label} (mean, 95% CI)")
    ax.grid(True, axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, data["file"]))
    plt.close(fig)
    return data


def conditions_table(rows, keys):
    """HTML table: one row per combination of the varied axes."""
    groups = {}
    for r in rows:
        groups.setdefault(tuple(r[k] for k in keys), []).append(r)
    head = "".join(f"<th>{html.escape(k)}</th>" for k in keys)
    head += ("<th>episodes</th><th>completed</th><th>failures by outcome</th><th>reached %</th>"
             "<th>cost gap m</th><th>decision s</th><th>messages</th><th>collisions</th>"
             "<th>path m</th><th>reach s</th>")
    body = []
    for key in sorted(groups, key=lambda t: [(isinstance(number(v), float), number(v) or 0, v) for v in t]):
        g = groups[key]
        done = [r for r in g if ran_to_outcome(r)]
        fails = {}
        for r in g:
            if r.get("outcome") != "completed":
                o = r.get("outcome") or "no outcome"
                fails[o] = fails.get(o, 0) + 1
        reached = sum(number(r.get("reached")) or 0 for r in done)
        of = sum(number(r.get("with_target")) or 0 for r in done)
        cells = "".join(f"<td>{html.escape(str(v))}</td>" for v in key)
        cells += f"<td>{len(g)}</td><td>{sum(r.get('outcome') == 'completed' for r in g)}</td>"
        cells += "<td>" + (html.escape(", ".join(f"{k} {v}" for k, v in sorted(fails.items()))) or "none") + "</td>"
        cells += f"<td>{fmt(100.0 * reached / of if of else None, 1)}</td>"
        for col in ("cost_gap_m", "decision_sim_s", "messages", "collisions", "path_m", "reach_s"):
            st = stat([v for v in (episode_metrics(r)[col] for r in done) if v is not None])
            cells += f"<td>{fmt(st['mean'], 2)} &plusmn; {fmt(st['ci95'], 2)}</td>" if st["n"] else "<td>&ndash;</td>"
        body.append(f"<tr>{cells}</tr>")
    return f"<table><tr>{head}</tr>{''.join(body)}</table>"


STYLE = """body{font-family:sans-serif;margin:2em;max-width:1400px;color:#222}
table{border-collapse:collapse;font-size:0.85em;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 7px;text-align:right}
th{background:#eee}.plots img{width:560px;margin:4px;border:1px solid #ddd}.bad{color:#a00}"""


def write_html(out_dir, title, parts):
    path = os.path.join(out_dir, "report.html")
    with open(path, "w") as f:
        f.write(f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>"
                f"<style>{STYLE}</style></head><body><h1>{html.escape(title)}</h1>{''.join(parts)}</body></html>\n")
    return path


def sweep_report(plt, d):
    with open(os.path.join(d, "summary.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"arena report: {d}/summary.csv has no episodes")
    missing = [c for c in ("episode", "allocator", "outcome", "exit_code", "reached", "with_target")
               if c not in rows[0]]
    if missing:
        raise SystemExit(f"arena report: {d}/summary.csv is not a sweep summary (no column "
                         f"{', '.join(missing)}); write it with `arena sweep` or `arena sweep collect`")
    for r in rows:
        for a in ["allocator"] + AXES:
            r.setdefault(a, "")
    varied = [a for a in AXES if len({r[a] for r in rows}) > 1]
    series_axis = "allocator"
    if len({r["allocator"] for r in rows}) == 1:
        cats = [a for a in varied if a in ("replan", "planner", "arena")]
        if cats:
            series_axis = cats[0]
    x_axes = []
    together = {}  # axis -> the axis plotted for it (same grouping of episodes: e.g. targets
    for a in varied:  # set to "robots" vary with them, so their plots would be copies)
        if a == series_axis:
            continue
        twin = next((b for b in x_axes if len({(r[a], r[b]) for r in rows}) ==
                     len({r[a] for r in rows}) == len({r[b] for r in rows})), None)
        if twin:
            together[a] = twin
        else:
            x_axes.append(a)
    plots = []
    missions = any((number(r.get("rounds")) or 0) > 1 for r in rows)
    for metric, label, unit in METRICS + (MISSION_METRICS if missions else []):
        if x_axes:
            for axis in x_axes:
                plots.append(plot_lines(plt, d, metric, label, unit, axis, series_axis, rows))
        else:
            plots.append(plot_bars(plt, d, metric, label, unit, series_axis, rows))
    with open(os.path.join(d, "report-data.json"), "w") as f:
        json.dump({"kind": "sweep", "episodes": len(rows), "series_axis": series_axis,
                   "varied_axes": varied, "plotted_axes": x_axes, "varies_with": together,
                   "plots": plots}, f, indent=1)
    done = sum(ran_to_outcome(r) for r in rows)
    completed = sum(r.get("outcome") == "completed" for r in rows)
    parts = [f"<p>{len(rows)} episodes, {completed} completed, {done} ran to an outcome "
             f"({len(rows) - done} did not). Series: {html.escape(series_axis)}; varied axes: "
             f"{html.escape(', '.join(varied) or 'none')}"
             + "".join(f" ({html.escape(a)} varies with {html.escape(b)}: plotted against "
                       f"{html.escape(b)} only)" for a, b in together.items())
             + ". Points are means over the episodes of a "
             "condition with 95% confidence intervals (Student t); failed episodes are in the means "
             "and counted in the table below the plots.</p>",
             "<h2>Plots</h2><div class='plots'>"]
    for p in plots:
        parts.append(f"<img alt='{html.escape(p['file'])}' src='{embed(os.path.join(d, p['file']))}'>")
    parts.append("</div>")
    parts += ["<h2>Conditions</h2>", conditions_table(rows, [series_axis] + x_axes)]
    return write_html(d, f"Sweep report: {os.path.basename(os.path.abspath(d))}", parts), len(plots)


# How the robot table prints what result.json leaves null or boolean, per column.
ROBOT_COLUMNS = [
    ("address", "address", None),
    ("target", "target", "none"),
    ("reached", "reached", "no target"),
    ("stopped_by", "stopped by", "nothing ran"),
    ("path_length_m", "path m", None),
    ("arrival_s", "arrival s", "not reached"),
    ("distance_to_target_m", "distance to target m", "no target"),
    ("replans", "replans", None),
    ("min_robot_distance_m", "closest robot m", "no other robot"),
]


def robot_cell(value, when_null):
    """A robot table cell: yes/no for booleans, the column's meaning of null, numbers to 2
    decimals; never Python's None, True or False."""
    if value is None:
        return html.escape(when_null) if when_null else "&ndash;"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return fmt(value, 2)
    return html.escape(str(value))


def is_mission(res):
    mission = res.get("scenario", {}).get("mission") or {}
    return mission.get("replan", "none") != "none"


def headline(res):
    """The outcome line: for a mission the targets served (what it is judged by), else the
    robots that reached their target."""
    outcome = html.escape(str(res.get("outcome")))
    tail = (f"{len(res.get('collisions', []))} collisions, "
            f"{res.get('sim_time_s', 0):.1f} s simulated. {html.escape(str(res.get('reason') or ''))}")
    if is_mission(res):
        m = res.get("mission") or {}
        targets = m.get("targets", [])
        served = sum(t.get("served_s") is not None for t in targets)
        cancelled = {e.get("target") for e in res.get("scenario", {}).get("events", [])
                     if e.get("kind") == "cancel"}
        extra = f" ({len(cancelled)} cancelled)" if cancelled else ""
        makespan = m.get("makespan_s")
        span = f", makespan {makespan:.1f} s" if isinstance(makespan, (int, float)) else ""
        return (f"<b>{outcome}</b>: served {served} of {len(targets)} targets{extra} in "
                f"{m.get('rounds', 0)} rounds{span}; {tail}")
    reached = res.get("reached", {})
    return (f"<b>{outcome}</b>: reached {reached.get('robots', 0)} of {reached.get('of', 0)} "
            f"robots with a target; {tail}")


def cell_xy(grid, cell):
    """World (x, y) of a cell's centre on grid (rows, cols, square, x0, y0)."""
    _, _, square, x0, y0 = grid
    return x0 + (cell["col"] + 0.5) * square, y0 - (cell["row"] + 0.5) * square


def robot_segments(res, i, end_s):
    """The targets robot i drove to, as (target index, from s, to s): in a one-shot run its
    target for the whole run; in a mission each task of its sequence from when it was first
    assigned (or the previous task was served) until this robot served it, failed, or the run
    ended."""
    robot = res.get("robots", [])[i]
    if not is_mission(res):
        t = robot.get("target")
        return [] if t is None else [(t, 0.0, end_s)]
    m = res.get("mission") or {}
    targets = m.get("targets", [])
    mr = next((r for r in m.get("robots", []) if r.get("index") == i), {})
    stop = mr.get("failed_s")
    stop = end_s if stop is None else min(stop, end_s)
    out, begin = [], 0.0
    for t in mr.get("tasks", []):
        info = targets[t] if 0 <= t < len(targets) else {}
        first = info.get("first_assigned_s")
        start = max(begin, first if first is not None else begin)
        served = info.get("served_s") if info.get("served_by") == i else None
        finish = min(served, stop) if served is not None else stop
        if finish > start:
            out.append((t, start, finish))
        begin = max(begin, finish)
        if begin >= stop:
            break
    return out


def distance_plot(plt, d, res, grid):
    """Each robot's ground-truth distance to the target it was driving to, over time."""
    series = {}
    with open(os.path.join(d, "trajectories.csv"), newline="") as f:
        for row in csv.DictReader(f):
            series.setdefault(int(row["robot"]), []).append(
                (float(row["t"]), float(row["x"]), float(row["y"])))
    cells = res.get("scenario", {}).get("targets", [])
    end_s = max((p[0] for pts in series.values() for p in pts), default=0.0)
    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=100)
    data = {"file": "report-distance.png", "metric": "distance_to_target_m", "axis": "t",
            "series": []}
    for i, r in enumerate(res.get("robots", [])):
        ts, ds, goals = [], [], []
        for target, start, finish in robot_segments(res, i, end_s):
            if not 0 <= target < len(cells):
                continue
            gx, gy = cell_xy(grid, cells[target])
            points = [(t, math.hypot(x - gx, y - gy), target)
                      for t, x, y in series.get(i, []) if start <= t <= finish]
            if ts and points:
                points.insert(0, (None, None, None))  # a break between two targets' lines
            for t, dist, goal in points:
                ts.append(t)
                ds.append(dist)
                goals.append(goal)
        if not any(t is not None for t in ts):
            continue
        # Every 10th sample and the last, so the data ends where the run did.
        keep = sorted(set(range(0, len(ts), 10)) | {len(ts) - 1})
        data["series"].append({"name": r.get("address"), "x": [ts[k] for k in keep],
                               "mean": [ds[k] for k in keep],
                               "target": [goals[k] for k in keep]})
        ax.plot([t if t is not None else math.nan for t in ts],
                [v if v is not None else math.nan for v in ds], label=str(r.get("address")))
    ax.set_xlabel("simulated time (s)")
    ax.set_ylabel("distance to its target (m)")
    ax.set_title("distance to target over time")
    ax.grid(True, alpha=0.3)
    if data["series"]:
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(d, data["file"]))
    plt.close(fig)
    return data


def episode_report(plt, d, grid=None):
    with open(os.path.join(d, "result.json")) as f:
        res = json.load(f)
    robots = res.get("robots", [])
    name = res.get("scenario", {}).get("name", os.path.basename(os.path.abspath(d)))
    cls = "" if res.get("outcome") == "completed" else " class='bad'"
    parts = [f"<p{cls}>{headline(res)}</p>"]
    rows = "".join("<tr>" + "".join(f"<td>{robot_cell(r.get(key), null)}</td>"
                                    for key, _, null in ROBOT_COLUMNS) + "</tr>" for r in robots)
    parts.append("<h2>Robots</h2><table><tr>" +
                 "".join(f"<th>{html.escape(label)}</th>" for _, label, _ in ROBOT_COLUMNS) +
                 f"</tr>{rows}</table>")
    plots = []
    traj = os.path.join(d, "trajectories.csv")
    if os.path.exists(traj) and robots and grid:
        plots.append(distance_plot(plt, d, res, grid))
    elif os.path.exists(traj) and robots:
        parts.append("<p>No distance plot: the arena's grid is unknown here (run the report "
                     "with <code>arena report</code>, which passes it).</p>")
    parts.append("<h2>Plots</h2><div class='plots'>")
    png = os.path.join(d, "paths.png")
    if os.path.exists(png):
        parts.append(f"<img alt='paths.png' src='{embed(png)}'>")
    for p in plots:
        parts.append(f"<img alt='{p['file']}' src='{embed(os.path.join(d, p['file']))}'>")
    parts.append("</div>")
    with open(os.path.join(d, "report-data.json"), "w") as f:
        json.dump({"kind": "episode", "plots": plots}, f, indent=1)
    return write_html(d, f"Episode report: {name}", parts), len(plots)


def parse_grid(text):
    """--grid "rows cols square_m x0 y0" (what `arena report` passes for an episode)."""
    try:
        rows, cols, square, x0, y0 = text.split()
        return int(rows), int(cols), float(square), float(x0), float(y0)
    except ValueError:
        raise SystemExit(f"arena report: --grid '{text}' is not 'rows cols square_m x0 y0'")


def main():
    args = sys.argv[1:]
    grid = None
    if len(args) == 3 and args[1] == "--grid":
        grid = parse_grid(args[2])
        args = args[:1]
    if len(args) != 1:
        raise SystemExit("usage: arena_report.py DIR [--grid 'rows cols square_m x0 y0']")
    d = args[0]
    if os.path.exists(os.path.join(d, "summary.csv")):
        kind = sweep_report
    elif os.path.exists(os.path.join(d, "result.json")):
        kind = episode_report
    else:
        raise SystemExit(f"arena report: {d} holds neither summary.csv (a sweep: run `arena sweep "
                         "SPEC` first) nor result.json (an episode: run `arena run` first)")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    try:
        path, n = kind(plt, d, grid) if kind is episode_report else kind(plt, d)
    except (OSError, ValueError, KeyError, csv.Error) as e:
        raise SystemExit(f"arena report: cannot read {d}: {e}")
    print(f"report: {path} ({n} plots)")


if __name__ == "__main__":
    main()

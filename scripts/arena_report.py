#!/usr/bin/python3
"""Report of a garcia-arena sweep or episode directory: report.html (self-contained: the plots
are embedded, it opens from disk), one PNG per plot beside it, and report-data.json with the
numbers every plot was drawn from. Run by `arena report DIR`; needs python3-matplotlib.

Sweep (DIR/summary.csv): each metric (and, for missions, makespan, latency, wasted travel) against each varied axis (replan, planner, arena, robots, targets,
loss), one line per allocator (or per planner when only one allocator was swept), mean over
the episodes of each point with its 95% confidence interval (Student t over seeds and the
other axes; an axis that varies with another, as targets set to "robots", is plotted once); with no varied axis, one bar per series. Means cover every episode that ran to an
outcome, failed ones included; a table per condition counts failures by outcome.
Episode (DIR/result.json): the outcome, a table per robot, paths.png, and each robot's distance
to its target over time (trajectories.csv).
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
NUMERIC_AXES = {"robots", "targets", "loss"}
AXES = ["replan", "planner", "arena", "robots", "targets", "loss"]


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
    for col, _, _ in METRICS + MISSION_METRICS:
        if col != "reached_pct":
            out[col] = number(row.get(col))
    return out


def ran_to_outcome(row):
    return row.get("outcome") not in (None, "", "failed") and (number(row.get("exit_code")) or 0) >= 0


def axis_value(row, axis):
    v = row.get(axis, "")
    if axis in NUMERIC_AXES:
        f = number(v)
        return f if f is not None else v
    return v


def embed(path):
    with open(path, "rb") as f:
        return "data:image/png;base64," + base64.b64encode(f.read()).decode("ascii")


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
        s = {"name": name, "x": [], "n": [], "mean": [], "sd": [], "ci95": []}
        for i, x in enumerate(xs):
            vals = [episode_metrics(r)[metric] for r in rows
                    if r[series_axis] == name and axis_value(r, axis) == x and ran_to_outcome(r)]
            st = stat([v for v in vals if v is not None])
            s["x"].append(x)
            for key in ("n", "mean", "sd", "ci95"):
                s[key].append(st[key])
        data["series"].append(s)
        # Series side by side (a small dodge), so that equal values do not hide each other.
        span = (max(xs) - min(xs)) if numeric and len(xs) > 1 else 1.0
        dodge = (k - (len(series_names) - 1) / 2) * 0.015 * span
        pos = [x + dodge for x in s["x"]] if numeric else [i + dodge * 5 for i in range(len(xs))]
        have = [(p, m, c) for p, m, c in zip(pos, s["mean"], s["ci95"]) if m is not None]
        if have:
            ax.errorbar([h[0] for h in have], [h[1] for h in have], yerr=[h[2] for h in have],
                        marker="o", capsize=3, label=name)
    if not numeric:
        ax.set_xticks(range(len(xs)))
        ax.set_xticklabels([str(x) for x in xs])
    elif len(xs) <= 12:  # ticks at the values the sweep ran (robots 3 and 5, not 3.5)
        ax.set_xticks(xs)
        ax.set_xticklabels([f"{x:g}" for x in xs])
    ax.set_xlabel(axis)
    ax.set_ylabel(label + (f" ({unit})" if unit else ""))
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
        data["series"].append({"name": name, "x": [None], "n": [st["n"]], "mean": [st["mean"]],
                               "sd": [st["sd"]], "ci95": [st["ci95"]]})
        if st["mean"] is not None:
            ax.bar(i, st["mean"], yerr=st["ci95"], capsize=4, label=name)
    ax.set_xticks(range(len(names)))
    ax.set_xticklabels(names, rotation=15, fontsize=8)
    ax.set_ylabel(label + (f" ({unit})" if unit else ""))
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


def episode_report(plt, d):
    with open(os.path.join(d, "result.json")) as f:
        res = json.load(f)
    robots = res.get("robots", [])
    name = res.get("scenario", {}).get("name", os.path.basename(os.path.abspath(d)))
    reached = res.get("reached", {})
    cls = "" if res.get("outcome") == "completed" else " class='bad'"
    parts = [f"<p{cls}><b>{html.escape(str(res.get('outcome')))}</b>: reached "
             f"{reached.get('robots', 0)} of {reached.get('of', 0)}, "
             f"{len(res.get('collisions', []))} collisions, {res.get('sim_time_s', 0):.1f} s simulated. "
             f"{html.escape(str(res.get('reason') or ''))}</p>"]
    cols = ["address", "target", "reached", "stopped_by", "path_length_m", "arrival_s",
            "distance_to_target_m", "replans", "min_robot_distance_m"]
    rows = "".join("<tr>" + "".join(
        f"<td>{fmt(r.get(c), 2) if isinstance(r.get(c), float) else html.escape(str(r.get(c)))}</td>"
        for c in cols) + "</tr>" for r in robots)
    parts.append("<h2>Robots</h2><table><tr>" + "".join(f"<th>{c}</th>" for c in cols) +
                 f"</tr>{rows}</table>")
    plots = []
    traj = os.path.join(d, "trajectories.csv")
    if os.path.exists(traj) and robots:
        series = {}
        with open(traj, newline="") as f:
            for row in csv.DictReader(f):
                series.setdefault(int(row["robot"]), []).append(
                    (float(row["t"]), float(row["x"]), float(row["y"])))
        fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=100)
        data = {"file": "report-distance.png", "metric": "distance_to_target_m", "axis": "t",
                "series": []}
        for i, r in enumerate(robots):
            pts = series.get(i, [])
            if not pts or not isinstance(r.get("target_xy"), dict):
                continue  # no target
            gx, gy = r["target_xy"]["x"], r["target_xy"]["y"]
            ts = [p[0] for p in pts]
            ds = [math.hypot(p[1] - gx, p[2] - gy) for p in pts]
            data["series"].append({"name": r.get("address"), "x": ts[::10], "mean": ds[::10]})
            ax.plot(ts, ds, label=str(r.get("address")))
        ax.set_xlabel("simulated time (s)")
        ax.set_ylabel("distance to its target (m)")
        ax.set_title("distance to target over time")
        ax.grid(True, alpha=0.3)
        if data["series"]:
            ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(d, data["file"]))
        plt.close(fig)
        plots.append(data)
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


def main():
    if len(sys.argv) != 2:
        raise SystemExit("usage: arena_report.py DIR")
    d = sys.argv[1]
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
        path, n = kind(plt, d)
    except (OSError, ValueError, KeyError, csv.Error) as e:
        raise SystemExit(f"arena report: cannot read {d}: {e}")
    print(f"report: {path} ({n} plots)")


if __name__ == "__main__":
    main()

"""Draw the trajectory picture of one run from its run log (run.csv of the run_log output plugin).

Two panels, the top view (x-y) and the side view (x-z): each agent's flown path, each obstacle's
true path (one colour each), a subsample of the agents' forecasts of the obstacles (dashed, in
the obstacle's colour) with their 1-sigma uncertainty (sqrt of the covariance's diagonal for the
panel's two axes) as thin unfilled ellipses at a few points along each, drawn under the true paths
so that they never hide them, the start, end and goal of each agent, and the closest approach: the
smallest centre distance between an agent and an obstacle at a logged step.

The title names the run: its algorithm (--label, the bench's algorithm for a run under a bench's
logs/ folder, or the agents' predictor and planner instances), the pipeline file, the seed and
the outcome, from run_info.json and summary.json beside run.csv when they are there. Goals come
from run_info.json too (--goal adds others).

Usage: /usr/bin/python3 scripts/plot_run.py RUN.csv [--out FILE.png] [--time-window T0 T1]
           [--every N] [--goal X Y Z] [--label TEXT]
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Ellipse  # noqa: E402

REQUIRED = ["record", "t", "agent", "object", "k", "x", "y", "z", "cov_xx", "cov_yy", "cov_zz"]
PANELS = [("x", "y", "top view"), ("x", "z", "side view")]
AXIS = {"x": 0, "y": 1, "z": 2}
FORECASTS_PER_OBSTACLE = 20
ELLIPSES_PER_FORECAST = 3
# Drawing order: uncertainty at the bottom, then forecasts, the true paths, and the markers.
Z_UNCERTAINTY, Z_FORECAST, Z_TRUTH, Z_MARKS = 1, 2, 3, 5


class BadInput(Exception):
    """A problem with the input or the options, reported to the user without a traceback."""


def number(row, column, where, required=True):
    """The float in `column` of `row`; NaN when empty and not required; BadInput otherwise."""
    text = (row[column] or "").strip()
    if text == "" and not required:
        return math.nan
    try:
        return float(text)
    except ValueError:
        raise BadInput(f"{where}: {column} is {text!r}, not a number") from None


def read_log(path):
    """The run log's truth paths and forecasts:
    {"agents": {name: [(t, x, y, z)]}, "obstacles": {id: [(t, x, y, z)]},
     "forecasts": [{"agent", "object", "t0", "points": [(t, x, y, z, var_x, var_y, var_z)]}]}."""
    log = {"agents": {}, "obstacles": {}, "forecasts": []}
    open_forecasts = {}  # (agent, object) -> the forecast whose rows are being read
    try:
        with open(path, newline="", encoding="utf-8-sig") as file:
            reader = csv.DictReader(file)
            if reader.fieldnames is None:
                raise BadInput(f"{path} is empty (no header, no rows)")
            missing = [name for name in REQUIRED if name not in reader.fieldnames]
            if missing:
                raise BadInput(f"{path}: missing column(s) {', '.join(missing)} in the header")
            for row in reader:
                add_row(log, open_forecasts, row, f"{path} line {reader.line_num}")
    except OSError as error:
        raise BadInput(f"cannot read {path}: {error.strerror}") from None
    except (csv.Error, UnicodeDecodeError) as error:
        raise BadInput(f"{path} is not a readable CSV file: {error}") from None
    if not log["agents"]:
        raise BadInput(f"{path} has no agent rows (is it a run_log run.csv?)")
    return log


def add_row(log, open_forecasts, row, where):
    """Files one CSV row of the log; measurement, plan and unknown records are ignored."""
    if None in row.values():
        raise BadInput(f"{where}: fewer fields than the header has")
    record = row["record"].strip()
    if record not in ("agent", "obstacle", "forecast"):
        return
    point = tuple(number(row, c, where) for c in ("t", "x", "y", "z"))
    if record == "agent":
        log["agents"].setdefault(row["agent"].strip(), []).append(point)
    elif record == "obstacle":
        log["obstacles"].setdefault(row["object"].strip(), []).append(point)
    else:
        key = (row["agent"].strip(), row["object"].strip())
        k = number(row, "k", where)
        variances = tuple(number(row, c, where, required=False)
                          for c in ("cov_xx", "cov_yy", "cov_zz"))
        if k == 0:
            open_forecasts[key] = {"agent": key[0], "object": key[1], "t0": point[0],
                                   "points": []}
            log["forecasts"].append(open_forecasts[key])
        elif key not in open_forecasts:
            raise BadInput(f"{where}: forecast row with k = {k:g} before any k = 0 row of "
                           f"agent {key[0]}, obstacle {key[1]}")
        open_forecasts[key]["points"].append(point + variances)


def restrict(log, t0, t1):
    """The log with truth rows, and forecasts made, outside [t0, t1] left out."""
    inside = lambda t: t0 <= t <= t1  # noqa: E731
    paths = lambda d: {k: [p for p in v if inside(p[0])] for k, v in d.items()}  # noqa: E731
    agents = {k: v for k, v in paths(log["agents"]).items() if v}
    obstacles = {k: v for k, v in paths(log["obstacles"]).items() if v}
    if not agents:
        raise BadInput(f"no agent rows between t = {t0:g} and t = {t1:g} s")
    forecasts = [f for f in log["forecasts"] if inside(f["t0"])]
    return {"agents": agents, "obstacles": obstacles, "forecasts": forecasts}


def subsample(forecasts, every):
    """Every `every`-th forecast of each (agent, obstacle) pair, and the `every` used: by
    default the one that leaves about FORECASTS_PER_OBSTACLE per pair."""
    by_pair = {}
    for forecast in forecasts:
        by_pair.setdefault((forecast["agent"], forecast["object"]), []).append(forecast)
    if every is None:
        most = max((len(v) for v in by_pair.values()), default=0)
        every = max(1, math.ceil(most / FORECASTS_PER_OBSTACLE))
    return [f for pair in by_pair.values() for f in pair[::every]], every


def closest_approach(log):
    """(distance, t, agent, obstacle, agent position, obstacle position) of the smallest
    agent-obstacle centre distance at a step where both are logged; None without obstacles."""
    obstacles_at = {}
    for ident, path in log["obstacles"].items():
        for t, *position in path:
            obstacles_at.setdefault(t, []).append((ident, position))
    best = None
    for name, path in log["agents"].items():
        for t, *position in path:
            for ident, other in obstacles_at.get(t, []):
                d = math.dist(position, other)
                if best is None or d < best[0]:
                    best = (d, t, name, ident, position, other)
    return best


def limits(log, axis):
    """Panel limits on one axis from the truth paths, padded; forecasts may leave them."""
    values = [p[1 + AXIS[axis]] for d in ("agents", "obstacles") for path in log[d].values()
              for p in path if math.isfinite(p[1 + AXIS[axis]])]
    if not values:
        return -1.0, 1.0
    low, high = min(values), max(values)
    pad = max(1.0, 0.1 * (high - low))
    return low - pad, high + pad


def draw_forecast(ax, forecast, a, b, colour):
    """One forecast: its mean as a dashed line, and 1-sigma ellipses at a few grid points."""
    points = forecast["points"]
    ax.plot([p[1 + AXIS[a]] for p in points], [p[1 + AXIS[b]] for p in points], "--",
            color=colour, lw=0.7, alpha=0.7, zorder=Z_FORECAST)
    last = len(points) - 1
    picks = {last * (i + 1) // ELLIPSES_PER_FORECAST for i in range(ELLIPSES_PER_FORECAST)}
    for i in sorted(picks):
        p = points[i]
        var_a, var_b = p[4 + AXIS[a]], p[4 + AXIS[b]]
        if math.isfinite(var_a) and math.isfinite(var_b) and var_a >= 0 and var_b >= 0:
            ax.add_patch(Ellipse((p[1 + AXIS[a]], p[1 + AXIS[b]]), 2 * math.sqrt(var_a),
                                 2 * math.sqrt(var_b), fill=False, ec=colour, alpha=0.35,
                                 lw=0.5, zorder=Z_UNCERTAINTY))


def draw_panel(ax, log, forecasts, closest, goals, a, b, colours):
    """One view (axes a, b): truth paths, forecasts, start/end/goal markers, closest approach."""
    for ident, path in log["obstacles"].items():
        ax.plot([p[1 + AXIS[a]] for p in path], [p[1 + AXIS[b]] for p in path], "-",
                color=colours[ident], lw=1.1, label=f"obstacle {ident}", zorder=Z_TRUTH)
    for forecast in forecasts:
        draw_forecast(ax, forecast, a, b, colours.get(forecast["object"], "grey"))
    for i, (name, path) in enumerate(log["agents"].items()):
        style = ["-", "-.", ":"][i % 3]
        ax.plot([p[1 + AXIS[a]] for p in path], [p[1 + AXIS[b]] for p in path], style,
                color="black", lw=1.8, label=f"agent {name}", zorder=Z_TRUTH + 1)
        ax.plot(path[0][1 + AXIS[a]], path[0][1 + AXIS[b]], "o", color="green", ms=8,
                label="start" if i == 0 else None, zorder=Z_MARKS)
        ax.plot(path[-1][1 + AXIS[a]], path[-1][1 + AXIS[b]], "s", color="red", ms=7,
                mfc="none", label="end" if i == 0 else None, zorder=Z_MARKS)
    for i, goal in enumerate(goals):
        ax.plot(goal[AXIS[a]], goal[AXIS[b]], "*", color="red", ms=14,
                label="goal" if i == 0 else None, zorder=Z_MARKS)
    if closest:
        d, t, name, ident, p, q = closest
        ax.plot([p[AXIS[a]], q[AXIS[a]]], [p[AXIS[b]], q[AXIS[b]]], "-x", color="magenta",
                ms=10, mew=2, lw=1.5, zorder=Z_MARKS,
                label=f"closest: {d:.2f} m, t = {t:.2f} s ({name}, obstacle {ident})")
    ax.set_xlim(*limits(log, a))
    ax.set_ylim(*limits(log, b))
    ax.set_xlabel(f"{a} (m)")
    ax.set_ylabel(f"{b} (m)")
    ax.grid(alpha=0.3)


def plot(log, every, goals, out, title):
    """Draws the two panels and saves the picture to `out`."""
    forecasts, every = subsample(log["forecasts"], every)
    closest = closest_approach(log)
    colours = {ident: f"C{i % 10}" for i, ident in enumerate(log["obstacles"])}
    fig, axes = plt.subplots(2, 1, figsize=(14, 9))
    for ax, (a, b, name) in zip(axes, PANELS):
        draw_panel(ax, log, forecasts, closest, goals, a, b, colours)
        ax.set_title(name)
    handles, labels = axes[0].get_legend_handles_labels()
    handles.append(plt.Line2D([], [], ls="--", color="grey", lw=0.8))
    which = "all" if every == 1 else f"1 in {every} per obstacle"
    labels.append(f"forecasts ({which}: {len(forecasts)}), 1-sigma ellipses (outlines)")
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=8, frameon=False)
    fig.suptitle(title)
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    fig.savefig(out, dpi=130)
    plt.close(fig)


def run_description(run_csv, label=None):
    """(title, goals) of the run whose log is `run_csv`: its label, pipeline file, seed and
    outcome from run_info.json and summary.json beside it, when they are there."""
    folder = os.path.dirname(os.path.abspath(run_csv))
    info = read_json_beside(folder, "run_info.json")
    summary = read_json_beside(folder, "summary.json")
    parts = folder.split(os.sep)
    if label is None and "logs" in parts[:-1]:  # a bench's logs/<algorithm>/<motion>/...
        at = len(parts) - 1 - parts[::-1].index("logs")
        label = " / ".join(p.replace("_", " ") for p in parts[at + 1:-1])  # not seed-N
    if label is None and info:
        pairs = dict.fromkeys(f"{a['predictor']}/{a['planner']}" for a in info.get("agents", []))
        label = ", ".join(pairs)
    title = label or os.path.basename(folder)
    if info:
        title += f" · {os.path.basename(info.get('config', '?'))} · seed {info.get('seed', '?')}"
    elif summary and "seed" in summary:
        title += f" · seed {summary['seed']}"
    if summary and "success" in summary:
        title += " · " + ("success" if summary["success"] else "failure")
    goals = [tuple(a["goal"]) for a in info.get("agents", [])] if info else []
    return title, goals


def read_json_beside(folder, name):
    """The JSON file `name` in `folder`, or None when it is not there or not JSON."""
    try:
        with open(os.path.join(folder, name), encoding="utf-8") as file:
            return json.load(file)
    except (OSError, ValueError):
        return None


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", metavar="RUN.csv", help="the run log's run.csv")
    parser.add_argument("--out", metavar="FILE.png",
                        help="the picture to write (default: run.png next to the csv)")
    parser.add_argument("--time-window", nargs=2, type=float, metavar=("T0", "T1"),
                        help="draw only truth rows, and forecasts made, in [T0, T1] s")
    parser.add_argument("--every", type=int, metavar="N",
                        help="draw every N-th forecast of each obstacle (default: about "
                             f"{FORECASTS_PER_OBSTACLE} per obstacle)")
    parser.add_argument("--goal", nargs=3, type=float, action="append", default=[],
                        metavar=("X", "Y", "Z"), help="mark a goal (repeat for several agents)")
    parser.add_argument("--label", metavar="TEXT",
                        help="the algorithm's name for the title (default: from the run's files)")
    args = parser.parse_args(argv)
    if args.every is not None and args.every < 1:
        parser.error("--every must be at least 1")
    if args.time_window and not args.time_window[0] <= args.time_window[1]:
        parser.error("--time-window needs T0 <= T1")
    out = args.out or os.path.join(os.path.dirname(os.path.abspath(args.run)), "run.png")
    title, goals = run_description(args.run, args.label)
    try:
        log = read_log(args.run)
        if args.time_window:
            log = restrict(log, *args.time_window)
            title += " (t = {:g} to {:g} s)".format(*args.time_window)
        plot(log, args.every, goals + [tuple(g) for g in args.goal], out, title)
    except BadInput as error:
        print(f"{parser.prog}: error: {error}", file=sys.stderr)
        return 2
    except OSError as error:
        print(f"{parser.prog}: error: cannot write {out}: {error.strerror}", file=sys.stderr)
        return 2
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Draw the RMADER delay benchmark (configs/bench/rmader_delay.yaml) from its summary.csv.

The bench's algorithms are named "METHOD D ms" (a method at an introduced delay of D ms). Two
panels against the delay, one colour, marker and line style per method: the agent-agent
collision-free rate and the success rate (every agent arrived without contact), each with its 95%
Wilson interval; and the mean travel time (navigation_duration) of the agents that arrived. Where
several methods have the same value (all of them at 100% at small delays) their points would hide
one another, so each method is drawn a little to the side of the delay (the axis still reads in
ms) and the first method in the file on top. A method whose success rate equals its collision-free
rate at every delay (no obstacles: the rates are the same thing) has one curve, labelled so.
Methods keep the order of their first appearance in the file.

Usage: /usr/bin/python3 scripts/plot_delay_bench.py SUMMARY.csv [--out FILE.png] [--title TEXT]
"""
import argparse
import csv
import math
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

NAME = re.compile(r"^(?P<method>.+) (?P<delay>\d+) ms$")
REQUIRED = ["algorithm", "completed", "runs", "successes", "agent_collision_free_rate",
            "navigation_duration"]
MARKERS = ["o", "s", "^", "D", "v", "P"]
LINES = ["-", "--", "-.", ":"]
DODGE = 0.018  # of the delay axis' span between neighbouring methods
DEFAULT_TITLE = "RMADER delay benchmark: agents swapping places with every message delayed"


class BadInput(Exception):
    """A problem with the input file, reported to the user without a traceback."""


def read_cells(path):
    """{method: {delay_ms: row}}, methods in file order."""
    with open(path, newline="") as handle:
        reader = csv.DictReader(handle)
        missing = [c for c in REQUIRED if c not in (reader.fieldnames or [])]
        if missing:
            raise BadInput(f"{path}: missing columns {', '.join(missing)}")
        cells = {}
        for line, row in enumerate(reader, start=2):
            match = NAME.match(row["algorithm"])
            if not match:
                raise BadInput(f"{path}:{line}: algorithm '{row['algorithm']}' is not 'METHOD D ms'")
            cells.setdefault(match["method"], {})[int(match["delay"])] = row
    if not cells:
        raise BadInput(f"{path}: no rows")
    return cells


def wilson(successes, n, z=1.959963984540054):
    """The 95% Wilson score interval of successes / n, as (low, high); (nan, nan) for n = 0."""
    if n == 0:
        return math.nan, math.nan
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return centre - half, centre + half


def number(text):
    return float(text) if text not in ("", "nan") else math.nan


def rate_line(axes, delays, counts, style, label, zorder):
    """Percentages with Wilson error bars; counts are (successes, n) per delay."""
    rate = [100 * k / n if n else math.nan for k, n in counts]
    bounds = [wilson(k, n) for k, n in counts]
    low = [r - 100 * b[0] for r, b in zip(rate, bounds)]
    high = [100 * b[1] - r for r, b in zip(rate, bounds)]
    axes.errorbar(delays, rate, yerr=[low, high], capsize=3, label=label, zorder=zorder, **style)


def series(cells):
    """Per method: its style, the delays shifted to its side, and its counts and times."""
    delays = sorted({d for by_delay in cells.values() for d in by_delay})
    span = (max(delays) - min(delays)) or 1.0
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    out = []
    for index, (method, by_delay) in enumerate(cells.items()):
        shift = (index - (len(cells) - 1) / 2) * DODGE * span
        own = sorted(by_delay)
        rows = [by_delay[d] for d in own]
        out.append({
            "method": method,
            "x": [d + shift for d in own],
            "style": {"color": colours[index % len(colours)], "marker": MARKERS[index % len(MARKERS)],
                      "linestyle": LINES[index % len(LINES)], "markersize": 6},
            "zorder": 10 + len(cells) - index,  # the first method on top
            "free": [(round(number(r["agent_collision_free_rate"]) * int(r["completed"])),
                      int(r["completed"])) for r in rows],
            "success": [(int(r["successes"]), int(r["runs"])) for r in rows],
            "time": [number(r["navigation_duration"]) for r in rows],
        })
    return out


def draw(cells, out, title):
    """Draws both panels into `out`, titled; returns the series drawn and the title shown."""
    figure, (rates, times) = plt.subplots(1, 2, figsize=(11, 4.4))
    drawn = series(cells)
    for s in drawn:
        same = [k / n if n else None for k, n in s["free"]] == [k / n if n else None for k, n in s["success"]]
        if same:
            rate_line(rates, s["x"], s["free"], s["style"], f"{s['method']}: collision-free = success", s["zorder"])
        else:
            rate_line(rates, s["x"], s["free"], s["style"], f"{s['method']}: collision-free", s["zorder"])
            dashed = dict(s["style"], linestyle=":", markerfacecolor="none")
            rate_line(rates, s["x"], s["success"], dashed, f"{s['method']}: success", s["zorder"])
        times.plot(s["x"], s["time"], label=s["method"], zorder=s["zorder"], **s["style"])
    rates.set(xlabel="introduced delay (ms)", ylabel="runs (%)", ylim=(-5, 108),
              title="collision-free and successful runs")
    times.set(xlabel="introduced delay (ms)", ylabel="mean travel time (s)",
              title="travel time of the agents that arrived")
    for axes in (rates, times):
        axes.grid(alpha=0.3)
        axes.legend(fontsize=8)
    shown = figure.suptitle(title).get_text()
    figure.tight_layout()
    figure.savefig(out, dpi=120)
    plt.close(figure)
    return drawn, shown


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("summary")
    parser.add_argument("--out", default="rmader_delay.png")
    parser.add_argument("--title", default=DEFAULT_TITLE)
    args = parser.parse_args(argv)
    try:
        draw(read_cells(args.summary), args.out, args.title)
    except (BadInput, OSError, ValueError) as error:
        print(f"plot_delay_bench: {error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

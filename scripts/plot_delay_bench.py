"""Draw the RMADER delay benchmark (configs/bench/rmader_delay.yaml) from its summary.csv.

The bench's algorithms are named "METHOD D ms" (a method at an introduced delay of D ms). Two
panels against the delay, one colour per method: the agent-agent collision-free rate (solid) and
the success rate (every agent arrived without contact; dashed), each with its 95% Wilson
interval; and the mean travel time (navigation_duration) of the agents that arrived. Methods keep
the order of their first appearance in the file.

Usage: /usr/bin/python3 scripts/plot_delay_bench.py SUMMARY.csv [--out FILE.png]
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
REQUIRED = ["algorithm", "completed", "runs", "successes", "agent_collision_free_rate", "navigation_duration"]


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


def rate_line(axes, delays, counts, style, label, colour):
    """Percentages with Wilson error bars; counts are (successes, n) per delay."""
    rate = [100 * k / n if n else math.nan for k, n in counts]
    bounds = [wilson(k, n) for k, n in counts]
    low = [r - 100 * b[0] for r, b in zip(rate, bounds)]
    high = [100 * b[1] - r for r, b in zip(rate, bounds)]
    return axes.errorbar(delays, rate, yerr=[low, high], fmt=style, marker="o", capsize=3, label=label,
                         color=colour)


def number(text):
    return float(text) if text not in ("", "nan") else math.nan


def draw(cells, out):
    figure, (rates, times) = plt.subplots(1, 2, figsize=(10, 4))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for index, (method, by_delay) in enumerate(cells.items()):
        colour = colours[index % len(colours)]
        delays = sorted(by_delay)
        rows = [by_delay[d] for d in delays]
        free = [(round(number(r["agent_collision_free_rate"]) * int(r["completed"])), int(r["completed"])) for r in rows]
        rate_line(rates, delays, free, "-", f"{method}: collision-free", colour)
        rate_line(rates, delays, [(int(r["successes"]), int(r["runs"])) for r in rows], "--", f"{method}: success", colour)
        times.plot(delays, [number(r["navigation_duration"]) for r in rows], marker="o", label=method, color=colour)
    rates.set(xlabel="introduced delay (ms)", ylabel="runs (%)", ylim=(-5, 105))
    times.set(xlabel="introduced delay (ms)", ylabel="mean travel time (s)")
    for axes in (rates, times):
        axes.grid(alpha=0.3)
        axes.legend()
    figure.tight_layout()
    figure.savefig(out, dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("summary")
    parser.add_argument("--out", default="rmader_delay.png")
    args = parser.parse_args()
    try:
        draw(read_cells(args.summary), args.out)
    except (BadInput, OSError, ValueError) as error:
        print(f"plot_delay_bench: {error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Draw the RMADER delay benchmark (configs/bench/rmader_delay.yaml) from its summary.csv.

The bench's algorithms are named "METHOD D ms" (a method at an introduced delay of D ms). Two
panels against the delay, one line per method: the success rate, which in that bench is the
agent-agent collision-free rate, with its 95% Wilson interval; and the mean travel time
(navigation_duration) of the runs whose agents arrived. Methods keep the order of their first
appearance in the file.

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
REQUIRED = ["algorithm", "success_rate", "success_low", "success_high", "navigation_duration"]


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


def number(text):
    return float(text) if text not in ("", "nan") else math.nan


def draw(cells, out):
    figure, (rates, times) = plt.subplots(1, 2, figsize=(10, 4))
    for method, by_delay in cells.items():
        delays = sorted(by_delay)
        rate = [100 * number(by_delay[d]["success_rate"]) for d in delays]
        low = [r - 100 * number(by_delay[d]["success_low"]) for d, r in zip(delays, rate)]
        high = [100 * number(by_delay[d]["success_high"]) - r for d, r in zip(delays, rate)]
        rates.errorbar(delays, rate, yerr=[low, high], marker="o", capsize=3, label=method)
        times.plot(delays, [number(by_delay[d]["navigation_duration"]) for d in delays], marker="o", label=method)
    rates.set(xlabel="introduced delay (ms)", ylabel="collision-free runs (%)", ylim=(-5, 105))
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

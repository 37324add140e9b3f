"""Draw the success-rate bar charts of the paper's Figures 5 and 6 from a bench summary.csv.

One subplot per obstacle speed; in each, one group of bars per motion (per noise value when the
noise varies instead, per (motion, noise) when both vary) and one bar per algorithm: the success
rate in percent with its 95% Wilson interval as error bars. Algorithms, motions, noise values and
speeds keep the order of their first appearance in the file.

Usage: /usr/bin/python3 scripts/plot_bench.py SUMMARY.csv [--out FILE.png] [--title TEXT]
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

REQUIRED = ["motion", "noise", "algorithm", "speed", "success_rate", "success_low",
            "success_high"]


class BadInput(Exception):
    """A problem with the input file, reported to the user without a traceback."""


def parse_number(text, column, where):
    """The value of a numeric field ("nan" and empty are NaN); BadInput when it is not a number."""
    text = text.strip()
    if text == "":
        return math.nan
    try:
        return float(text)
    except ValueError:
        raise BadInput(f"{where}: {column} is {text!r}, not a number") from None


def read_summary(path):
    """The rows of summary.csv as dicts with the rates as floats, checked; BadInput if unusable."""
    try:
        with open(path, newline="", encoding="utf-8-sig") as file:
            reader = csv.DictReader(file)
            if reader.fieldnames is None:
                raise BadInput(f"{path} is empty (no header, no rows)")
            header = [name.strip() for name in reader.fieldnames]
            missing = [name for name in REQUIRED if name not in header]
            if missing:
                raise BadInput(f"{path}: missing column(s) {', '.join(missing)} in the header")
            reader.fieldnames = header
            rows = [check_row(row, f"{path} line {reader.line_num}") for row in reader]
    except OSError as error:
        raise BadInput(f"cannot read {path}: {error.strerror}") from None
    except (csv.Error, UnicodeDecodeError) as error:
        raise BadInput(f"{path} is not a readable CSV file: {error}") from None
    if not rows:
        raise BadInput(f"{path} has a header but no rows")
    return rows


def check_row(row, where):
    """One row with its text fields stripped and the rates parsed and range-checked."""
    if None in row.values():
        raise BadInput(f"{where}: fewer fields than the header has")
    cell = {name: row[name].strip() for name in ("motion", "noise", "algorithm", "speed")}
    for name in ("success_rate", "success_low", "success_high"):
        value = parse_number(row[name], name, where)
        if not math.isnan(value) and not 0.0 <= value <= 1.0:
            raise BadInput(f"{where}: {name} is {value}, outside [0, 1]")
        cell[name] = value
    return cell


def first_seen(rows, key):
    """The distinct values of `key` in the order they first appear."""
    return list(dict.fromkeys(key(row) for row in rows))


def group_key(rows):
    """How bars are grouped on the x axis: (function row -> group, axis label)."""
    several_motions = len(first_seen(rows, lambda r: r["motion"])) > 1
    several_noises = len(first_seen(rows, lambda r: r["noise"])) > 1
    if several_motions and several_noises:
        return (lambda r: f"{r['motion']}\nnoise {r['noise']}"), "motion, noise"
    if several_noises:
        return (lambda r: r["noise"]), "noise"
    return (lambda r: r["motion"]), "motion"


def speed_title(speed):
    """'obstacles at 5 m/s' for the speed field's text."""
    try:
        return f"obstacles at {float(speed):g} m/s"
    except ValueError:
        return f"obstacles at {speed} m/s"


def index_cells(rows, group_of):
    """{(speed, group, algorithm): row}; BadInput when a cell appears twice."""
    cells = {}
    for row in rows:
        key = (row["speed"], group_of(row), row["algorithm"])
        if key in cells:
            raise BadInput("two rows for the cell motion={motion}, noise={noise}, "
                           "algorithm={algorithm}, speed={speed}".format(**row))
        cells[key] = row
    return cells


def draw_speed(ax, cells, speed, groups, algorithms, colours):
    """The bars of one speed: a group per x position, a bar per algorithm, Wilson error bars."""
    width = 0.8 / len(algorithms)
    for a, algorithm in enumerate(algorithms):
        xs, rates, below, above = [], [], [], []
        for g, group in enumerate(groups):
            row = cells.get((speed, group, algorithm))
            x = g - 0.4 + width * (a + 0.5)
            if row is None:
                continue
            rate = row["success_rate"]
            if math.isnan(rate):
                ax.text(x, 1, "n/a", ha="center", va="bottom", fontsize=8)
                continue
            xs.append(x)
            rates.append(100 * rate)
            low, high = row["success_low"], row["success_high"]
            below.append(0.0 if math.isnan(low) else max(0.0, 100 * (rate - low)))
            above.append(0.0 if math.isnan(high) else max(0.0, 100 * (high - rate)))
        ax.bar(xs, rates, width, color=colours[a], label=algorithm,
               yerr=[below, above], capsize=3, error_kw={"elinewidth": 1})
    ax.set_title(speed_title(speed))
    ax.set_xticks(range(len(groups)))
    ax.set_xticklabels(groups)
    ax.set_xlim(-0.5, len(groups) - 0.5)
    ax.set_ylim(0, 105)
    ax.grid(axis="y", alpha=0.3)


def plot(rows, out, title):
    """Draws the grid of subplots, one per speed, and saves it to `out`."""
    group_of, group_label = group_key(rows)
    cells = index_cells(rows, group_of)
    speeds = first_seen(rows, lambda r: r["speed"])
    groups = first_seen(rows, group_of)
    algorithms = first_seen(rows, lambda r: r["algorithm"])
    colours = [f"C{i % 10}" for i in range(len(algorithms))]

    ncols = math.ceil(math.sqrt(len(speeds)))
    nrows = math.ceil(len(speeds) / ncols)
    width = max(5.0, 0.5 * len(groups) * len(algorithms) + 1.5)
    fig, axes = plt.subplots(nrows, ncols, figsize=(width * ncols, 3.6 * nrows + 1.0),
                             sharey=True, squeeze=False)
    for i, speed in enumerate(speeds):
        ax = axes[i // ncols][i % ncols]
        draw_speed(ax, cells, speed, groups, algorithms, colours)
        if i % ncols == 0:
            ax.set_ylabel("success rate (%)")
        if i + ncols >= len(speeds):  # the lowest subplot of its column
            ax.set_xlabel(group_label)
    for i in range(len(speeds), nrows * ncols):
        axes[i // ncols][i % ncols].set_visible(False)
    handles = [Patch(color=colour, label=name) for name, colour in zip(algorithms, colours)]
    height = fig.get_figheight()  # the top 0.7 inch holds the title and, under it, the legend
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.7 / height))
    fig.suptitle(title, y=1 - 0.05 / height, va="top")
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 1 - 0.3 / height),
               ncol=len(algorithms), frameon=False)
    fig.savefig(out, dpi=150)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("summary", metavar="SUMMARY.csv", help="the bench's summary.csv")
    parser.add_argument("--out", metavar="FILE.png",
                        help="the picture to write (default: success.png next to the csv)")
    parser.add_argument("--title", metavar="TEXT", default="Success rate (95% Wilson interval)",
                        help="the figure's title")
    args = parser.parse_args(argv)
    out = args.out or os.path.join(os.path.dirname(os.path.abspath(args.summary)), "success.png")
    try:
        rows = read_summary(args.summary)
        plot(rows, out, args.title)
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

"""Draw a bench's success rates (summary.csv) as a heat map: the paper's Table 1 at a glance.

A row per algorithm and a column per cell of the bench (motion, noise setting, obstacle speed),
the columns grouped by motion and noise setting with the speeds inside each group. Each cell shows
the success rate in percent, coloured from red (0%) to green (100%), and under it its 95% Wilson
interval. A combination the summary has no row for (the bench did not run it) is grey, hatched and
marked "no runs", so a 0% cell and a missing one cannot be taken for each other; a cell whose
rate is not a number (no recorded run) is marked "n/a". Algorithms, motions, noise settings and
speeds keep the order of their first appearance in the file. Table 1 (10 algorithms, 4 motions,
4 speeds) comes out at about 1400 x 650 pixels.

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
from matplotlib.patches import Rectangle  # noqa: E402

REQUIRED = ["motion", "noise", "algorithm", "speed", "success_rate", "success_low",
            "success_high"]
CELL_WIDTH = 0.62  # inches
CELL_HEIGHT = 0.44
DPI = 110
MISSING = "no runs"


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


def speed_text(speed):
    """'5 m/s' for the speed field's text ('configured' and 'nan' as such)."""
    try:
        value = float(speed)
    except ValueError:
        return speed
    return "configured" if math.isnan(value) else f"{value:g} m/s"


class Layout:
    """Where each cell goes: rows are algorithms; columns are (group, speed), a group being a
    (motion, noise) pair, labelled by the parts that vary in the file."""

    def __init__(self, rows):
        self.algorithms = first_seen(rows, lambda r: r["algorithm"])
        self.groups = first_seen(rows, lambda r: (r["motion"], r["noise"]))
        self.speeds = first_seen(rows, lambda r: r["speed"])
        self.columns = [(g, s) for g in self.groups for s in self.speeds]
        self.several_motions = len(first_seen(rows, lambda r: r["motion"])) > 1
        self.several_noises = len(first_seen(rows, lambda r: r["noise"])) > 1
        self.cells = {}
        for row in rows:
            key = (row["algorithm"], (row["motion"], row["noise"]), row["speed"])
            if key in self.cells:
                raise BadInput("two rows for the cell motion={motion}, noise={noise}, "
                               "algorithm={algorithm}, speed={speed}".format(**row))
            self.cells[key] = row

    def group_label(self, group):
        motion, noise = group
        parts = ([motion] if self.several_motions or not self.several_noises else []) + \
                ([f"noise {noise}"] if self.several_noises else [])
        return "\n".join(parts)

    def cell(self, algorithm, column):
        """(rate or None, main text, interval text): None for a missing cell."""
        group, speed = column
        row = self.cells.get((algorithm, group, speed))
        if row is None:
            return None, MISSING, ""
        rate = row["success_rate"]
        if math.isnan(rate):
            return None, "n/a", ""
        low, high = row["success_low"], row["success_high"]
        interval = "" if math.isnan(low) or math.isnan(high) else \
            f"[{100 * low:.0f}, {100 * high:.0f}]"
        return rate, f"{100 * rate:.0f}%", interval


def text_colour(rgba):
    """Black on light cells, white on dark ones."""
    r, g, b = rgba[:3]
    return "black" if 0.299 * r + 0.587 * g + 0.114 * b > 0.5 else "white"


def plot(rows, out, title):
    """Draws the heat map and saves it to `out`; returns the figure's size in pixels."""
    layout = Layout(rows)
    n_rows, n_columns = len(layout.algorithms), len(layout.columns)
    label_width = 0.09 * max(len(a) for a in layout.algorithms) + 0.5
    width = label_width + CELL_WIDTH * n_columns + 0.4
    height = CELL_HEIGHT * n_rows + 1.5
    fig = plt.figure(figsize=(width, height), dpi=DPI)
    ax = fig.add_axes([label_width / width, 0.62 / height, CELL_WIDTH * n_columns / width,
                       CELL_HEIGHT * n_rows / height])
    colours = plt.get_cmap("RdYlGn")
    for i, algorithm in enumerate(layout.algorithms):
        for j, column in enumerate(layout.columns):
            rate, text, interval = layout.cell(algorithm, column)
            y = n_rows - 1 - i
            if rate is None:
                ax.add_patch(Rectangle((j, y), 1, 1, facecolor="#e4e4e4", edgecolor="#b0b0b0",
                                       hatch="///", lw=0))
                ax.text(j + 0.5, y + 0.5, text, ha="center", va="center", fontsize=6.5,
                        color="#555555")
                continue
            face = colours(rate)
            ax.add_patch(Rectangle((j, y), 1, 1, facecolor=face, lw=0))
            ax.text(j + 0.5, y + 0.6, text, ha="center", va="center", fontsize=8.5,
                    fontweight="bold", color=text_colour(face))
            ax.text(j + 0.5, y + 0.24, interval, ha="center", va="center", fontsize=6,
                    color=text_colour(face))
    per_group = len(layout.speeds)
    for g, group in enumerate(layout.groups):
        if g:
            ax.axvline(g * per_group, color="white", lw=3)
        ax.text((g + 0.5) * per_group, n_rows + 0.15, layout.group_label(group), ha="center",
                va="bottom", fontsize=9, fontweight="bold")
    ax.set_xlim(0, n_columns)
    ax.set_ylim(0, n_rows)
    ax.set_xticks([j + 0.5 for j in range(n_columns)])
    ax.set_xticklabels([speed_text(s) for _, s in layout.columns], fontsize=7.5)
    ax.set_yticks([n_rows - 0.5 - i for i in range(n_rows)])
    ax.set_yticklabels(layout.algorithms, fontsize=8.5)
    ax.tick_params(length=0)
    for side in ax.spines.values():
        side.set_visible(False)
    ax.set_xlabel("obstacle speed", fontsize=8.5)
    fig.suptitle(title, fontsize=11, y=1 - 0.12 / height, va="top")
    fig.text(0.5, 0.04 / height, "success rate, 95% Wilson interval below; hatched: no runs in "
             "the bench for that cell", ha="center", va="bottom", fontsize=7.5, color="#444444")
    fig.savefig(out, dpi=DPI)
    size = fig.get_size_inches() * DPI
    plt.close(fig)
    return int(round(size[0])), int(round(size[1]))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("summary", metavar="SUMMARY.csv", help="the bench's summary.csv")
    parser.add_argument("--out", metavar="FILE.png",
                        help="the picture to write (default: success.png next to the csv)")
    parser.add_argument("--title", metavar="TEXT",
                        help="the figure's title (default: 'Success rate: ' and the bench "
                             "folder's name)")
    args = parser.parse_args(argv)
    folder = os.path.dirname(os.path.abspath(args.summary))
    out = args.out or os.path.join(folder, "success.png")
    title = args.title or f"Success rate: {os.path.basename(folder)}"
    try:
        rows = read_summary(args.summary)
        plot(rows, out, title)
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

"""The plot scripts (scripts/plot_*.py) on small fixtures: what their pictures must show.

Run by CTest (plot_scripts) with Debian's /usr/bin/python3 and python3-matplotlib.
"""
import csv
import json
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import matplotlib.pyplot as plt  # noqa: E402

import plot_bench  # noqa: E402
import plot_delay_bench  # noqa: E402
import plot_run  # noqa: E402
from PIL import Image  # noqa: E402


def write_csv(path, header, rows):
    with open(path, "w", newline="") as file:
        writer = csv.writer(file)
        writer.writerow(header)
        writer.writerows(rows)


class PlotBench(unittest.TestCase):
    """Table 1's shape: 10 algorithms, 4 motions, 4 speeds."""

    def setUp(self):
        self.folder = tempfile.mkdtemp()
        self.summary = os.path.join(self.folder, "summary.csv")
        rows = []
        for motion in ("straight", "sinusoid", "vertical_wave", "trefoil"):
            for a in range(10):
                for speed in ("1", "3", "5", "10"):
                    if (motion, a, speed) == ("trefoil", 3, "5"):
                        continue  # a cell the bench did not run
                    rate = 0.0 if (motion, a, speed) == ("sinusoid", 2, "10") else 0.7
                    rows.append([motion, "configured", f"algorithm {a}", speed, rate,
                                 0.0 if rate == 0 else 0.4, 0.28 if rate == 0 else 0.89])
        write_csv(self.summary, ["motion", "noise", "algorithm", "speed", "success_rate",
                                 "success_low", "success_high"], rows)

    def test_zero_and_missing_are_told_apart(self):
        layout = plot_bench.Layout(plot_bench.read_summary(self.summary))
        zero = layout.cell("algorithm 2", (("sinusoid", "configured"), "10"))
        missing = layout.cell("algorithm 3", (("trefoil", "configured"), "5"))
        self.assertEqual(zero, (0.0, "0%", "[0, 28]"))
        self.assertEqual(missing, (None, "no runs", ""))
        self.assertEqual(layout.cell("algorithm 3", (("trefoil", "configured"), "3"))[1], "70%")

    def test_table_one_fits_a_laptop_screen(self):
        out = os.path.join(self.folder, "success.png")
        width, height = plot_bench.plot(plot_bench.read_summary(self.summary), out, "Table 1")
        self.assertLessEqual(width, 1600)
        self.assertLessEqual(height, 900)
        self.assertEqual(Image.open(out).size, (width, height))

    def test_groups_name_only_what_varies(self):
        layout = plot_bench.Layout(plot_bench.read_summary(self.summary))
        self.assertEqual(layout.group_label(("sinusoid", "configured")), "sinusoid")
        self.assertEqual(len(layout.columns), 16)


class PlotDelayBench(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp()
        self.summary = os.path.join(self.folder, "summary.csv")
        rows = []
        for delay in (0, 100, 300):
            for method in ("MADER", "RMADER", "EGO"):
                free = 0.75 if method == "MADER" and delay == 300 else 1.0
                rows.append([f"{method} {delay} ms", 20, 20, round(20 * free), free, 9.0 + delay / 100])
        write_csv(self.summary, ["algorithm", "completed", "runs", "successes",
                                 "agent_collision_free_rate", "navigation_duration"], rows)

    def test_every_curve_is_visible(self):
        drawn = plot_delay_bench.series(plot_delay_bench.read_cells(self.summary))
        self.assertEqual([s["method"] for s in drawn], ["MADER", "RMADER", "EGO"])
        # Equal values (100% everywhere for two methods) at one delay are drawn apart, with a
        # marker each, and the first method on top.
        xs = [s["x"][0] for s in drawn]
        self.assertEqual(len(set(xs)), 3)
        self.assertEqual(len({s["style"]["marker"] for s in drawn}), 3)
        self.assertGreater(drawn[1]["zorder"], drawn[2]["zorder"])
        self.assertTrue(all(abs(x) < 10 for x in xs))  # still at the 0 ms delay

    def test_draws_with_a_title(self):
        out = os.path.join(self.folder, "delay.png")
        _, title = plot_delay_bench.draw(plot_delay_bench.read_cells(self.summary), out,
                                         plot_delay_bench.DEFAULT_TITLE)
        self.assertEqual(title, plot_delay_bench.DEFAULT_TITLE)
        self.assertEqual(plot_delay_bench.main([self.summary, "--out", out]), 0)
        self.assertGreater(os.path.getsize(out), 0)


class PlotRun(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp()

    def run_folder(self, folder):
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, "run_info.json"), "w") as file:
            json.dump({"seed": 4, "config": "configs/default.yaml", "step": 0.01, "agents": [
                {"name": "uav0", "radius": 0.15, "start": [0, 0, 1], "goal": [90, 0, 1],
                 "predictor": "pof", "planner": "mader"}], "obstacles": []}, file)
        with open(os.path.join(folder, "summary.json"), "w") as file:
            json.dump({"seed": 4, "success": False}, file)
        return os.path.join(folder, "run.csv")

    def test_title_names_the_algorithm_the_config_and_the_seed(self):
        title, goals = plot_run.run_description(self.run_folder(os.path.join(self.folder, "run")))
        self.assertEqual(title, "pof/mader · default.yaml · seed 4 · failure")
        self.assertEqual(goals, [(90, 0, 1)])
        bench_run = self.run_folder(os.path.join(self.folder, "logs", "POF+MADER", "sinusoid",
                                                 "5ms", "sigma_0.2", "seed-4"))
        title, _ = plot_run.run_description(bench_run)
        self.assertTrue(title.startswith("POF+MADER / sinusoid / 5ms / sigma 0.2 · default.yaml"), title)
        self.assertTrue(plot_run.run_description(bench_run, "mine")[0].startswith("mine · "))

    def test_forecast_ellipses_lie_under_the_paths_and_are_not_filled(self):
        figure, ax = plt.subplots()
        forecast = {"points": [(0.1 * k, k, 0.0, 1.0, 0.25, 0.25, 0.01) for k in range(9)]}
        plot_run.draw_forecast(ax, forecast, "x", "y", "C1")
        path = ax.plot([0, 1], [0, 1], zorder=plot_run.Z_TRUTH)[0]
        self.assertEqual(len(ax.patches), plot_run.ELLIPSES_PER_FORECAST)
        for ellipse in ax.patches:
            self.assertFalse(ellipse.get_fill())
            self.assertLess(ellipse.get_zorder(), path.get_zorder())
        plt.close(figure)


if __name__ == "__main__":
    unittest.main()

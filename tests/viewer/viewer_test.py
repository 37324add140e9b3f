"""The replay page of `foresight view`, checked in headless Chromium (CTest: viewer_browser).

It makes two pages as a user would and opens each from the file system, with no server and no
network:
  1. the main job: `foresight run configs/default.yaml`, then `foresight view RUN_DIR`;
  2. an A/B pair from a bench folder: `foresight bench tests/viewer/configs/ab_pair.yaml
     --keep-logs`, then `foresight view BENCH_DIR --cell sinusoid/5 --seed 4 --algorithms MADER
     POF+MADER`.
A third page is the main job's with its planner's record_geometry on: the hulls and planes layer,
switched on, shows for every agent the hulls and planes the run log recorded for the committed
plan at the slider's time. For each page it checks that no console error, uncaught exception or failed load occurs and that
the page requests nothing but itself; that the scene holds the run's agents and obstacles (the
page exposes them as data: window.foresightView.scene()); that moving the time slider puts every
agent and obstacle at the run log's position for that time within 1 mm, at logged times between
the page's own samples too (it interpolates); and that a screenshot is not blank. It also checks
that inputs the command cannot use are refused with exit code 3 and a message naming them.

With --screenshots DIR it also writes the two screenshots the docs show (docs/images/), and with
--measure RUN_DIR it only times how long the page of RUN_DIR takes to load (the 60 s, 32-agent
run of docs/viewer.md). Load times are printed, never asserted.

Usage: /usr/bin/python3 tests/viewer/viewer_test.py --foresight build/bin/foresight
           --source-dir . --work DIR [--screenshots docs/images] [--measure RUN_DIR]
"""
import argparse
import base64
import csv
import io
import json
import math
import os
import shutil
import subprocess
import sys
import time

from PIL import Image

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from chromium import Chromium  # noqa: E402

TOLERANCE = 1e-3  # m: the page against the run log
BACKGROUND = (247, 248, 250)  # the page's clear colour, #f7f8fa


class Failure(Exception):
    """A check that did not hold."""


def check(condition, message):
    if not condition:
        raise Failure(message)


def run(command, cwd):
    """Runs a foresight command; its output is shown only when it fails."""
    started = time.monotonic()
    result = subprocess.run(command, cwd=cwd, capture_output=True, text=True)
    if result.returncode != 0:
        raise Failure(f"{' '.join(command)} exited with {result.returncode}:\n{result.stdout}{result.stderr}")
    print(f"  {' '.join(os.path.basename(c) if i == 0 else c for i, c in enumerate(command))}"
          f"  ({time.monotonic() - started:.1f} s)")
    return result.stdout


def check_refusals(foresight, work, source):
    """Inputs foresight view cannot use are refused with exit code 3 and a message naming them."""
    empty = os.path.join(work, "not-a-run")
    os.makedirs(empty)
    cases = [([empty], "holds no run.csv"),
             ([os.path.join(work, "bench"), "--cell", "sinusoid/7", "--seed", "4", "--algorithms", "MADER"],
              "'7' is none of the bench's motions (sinusoid), speeds (5 m/s)"),
             ([os.path.join(work, "bench"), "--cell", "sinusoid", "--seed", "9", "--algorithms", "MADER"],
              "--seed 9 is not one of the bench's seeds (4 to 4)")]
    for arguments, expected in cases:
        result = subprocess.run([foresight, "view", *arguments], cwd=source, capture_output=True, text=True)
        check(result.returncode == 3 and expected in result.stderr,
              f"foresight view {' '.join(arguments)}: exit {result.returncode}, {result.stderr.strip()!r}; "
              f"expected exit 3 and {expected!r}")


def truth_rows(run_csv):
    """{t: {"agents": {name: (x, y, z)}, "obstacles": {id: (x, y, z)}}} from a run log."""
    rows = {}
    with open(run_csv, newline="") as file:
        for row in csv.DictReader(file):
            if row["record"] not in ("agent", "obstacle"):
                continue
            at = rows.setdefault(float(row["t"]), {"agents": {}, "obstacles": {}})
            position = tuple(float(row[c]) for c in ("x", "y", "z"))
            if row["record"] == "agent":
                at["agents"][row["agent"]] = position
            else:
                at["obstacles"][int(row["object"])] = position
    return rows


def closest_approach_time(rows):
    """The logged time at which an agent comes closest to an obstacle (for the screenshots)."""
    best = (math.inf, None)
    for t, at in rows.items():
        for a in at["agents"].values():
            for o in at["obstacles"].values():
                best = min(best, (math.dist(a, o), t))
    return best[1]


class PageCheck:
    """One page open in the browser, with what it must show."""

    def __init__(self, browser, path, run_dirs):
        self.browser = browser
        self.url = "file://" + os.path.abspath(path)
        self.run_dirs = run_dirs
        self.logs = [truth_rows(os.path.join(d, "run.csv")) for d in run_dirs]
        self.infos = [json.load(open(os.path.join(d, "run_info.json"))) for d in run_dirs]

    def load(self):
        self.first_event = len(self.browser.events)
        cpu_before = cpu_seconds(self.browser.process.pid)
        self.browser.command("Page.navigate", {"url": self.url})
        self.browser.wait_for_event("Page.loadEventFired", timeout=60)
        deadline = time.monotonic() + 60
        while not self.browser.evaluate("!!(window.foresightView && window.foresightView.ready)"):
            check(time.monotonic() < deadline, f"{self.url} never became ready")
            time.sleep(0.05)
        self.cpu = cpu_seconds(self.browser.process.pid) - cpu_before
        return self.browser.evaluate("window.foresightView.loadMilliseconds")

    def check_console_and_network(self):
        problems = []
        for session, method, params in self.browser.events[self.first_event:]:
            if session != self.browser.session:
                continue
            if method == "Runtime.exceptionThrown":
                details = params["exceptionDetails"]
                problems.append("uncaught: " + (details.get("exception", {}).get("description") or details.get("text")))
            elif method == "Runtime.consoleAPICalled" and params["type"] in ("error", "assert"):
                problems.append("console." + params["type"] + ": " + " ".join(str(a.get("value", a.get("description"))) for a in params["args"]))
            elif method == "Log.entryAdded" and params["entry"]["level"] == "error":
                problems.append("log: " + params["entry"]["text"])
            elif method == "Network.requestWillBeSent":
                url = params["request"]["url"]
                if url != self.url and not url.startswith("data:"):
                    problems.append("the page requested " + url)
            elif method == "Network.loadingFailed":
                problems.append("a load failed: " + params.get("errorText", "?"))
        check(not problems, f"{self.url}:\n  " + "\n  ".join(problems))
        errors = self.browser.evaluate("window.foresightView.errors")
        check(not errors, f"{self.url}: errors {errors}")

    def check_scene(self):
        scene = self.browser.evaluate("window.foresightView.scene()")
        check(len(scene["runs"]) == len(self.run_dirs), f"{len(scene['runs'])} runs in the scene, not {len(self.run_dirs)}")
        for shown, info in zip(scene["runs"], self.infos):
            names = [a["name"] for a in shown["agents"]]
            ids = [o["id"] for o in shown["obstacles"]]
            check(names == [a["name"] for a in info["agents"]], f"agents {names} shown, the run has {info['agents']}")
            check(ids == [o["id"] for o in info["obstacles"]], f"obstacles {ids} shown, the run has {info['obstacles']}")
            check(len(ids) > 0, "no obstacle in the scene")
        return scene

    def check_positions_at(self, t):
        """Moves the slider to t and compares every agent and obstacle with the run log."""
        shown_time = self.browser.evaluate(f"window.foresightView.setTime({t!r})")
        check(abs(shown_time - t) < 1e-9, f"the slider went to {shown_time}, not {t}")
        scene = self.browser.evaluate("window.foresightView.scene()")
        worst = 0.0
        for shown, log in zip(scene["runs"], self.logs):
            at = log.get(t)
            check(at is not None, f"no logged row at t = {t}")
            for agent in shown["agents"]:
                error = math.dist(agent["position"], at["agents"][agent["name"]])
                check(error <= TOLERANCE, f"t = {t}: agent {agent['name']} is shown at {agent['position']}, "
                                          f"the log has {at['agents'][agent['name']]} ({1000 * error:.2f} mm off)")
                worst = max(worst, error)
            for obstacle in shown["obstacles"]:
                error = math.dist(obstacle["position"], at["obstacles"][obstacle["id"]])
                check(error <= TOLERANCE, f"t = {t}: obstacle {obstacle['id']} is {1000 * error:.2f} mm off the log")
                worst = max(worst, error)
        return worst, scene

    def screenshot(self, path=None):
        """A screenshot; checks that its 3D view is not blank (not all the clear colour)."""
        self.browser.evaluate("window.foresightView.rendered()")
        shot = base64.b64decode(self.browser.command("Page.captureScreenshot", {"format": "png"})["data"])
        image = Image.open(io.BytesIO(shot)).convert("RGB")
        left, top, width, height = self.browser.evaluate("window.foresightView.canvasRect()")
        canvas = image.crop((int(left), int(top), int(left + width), int(top + height)))
        pixels = list(canvas.getdata())
        drawn = sum(1 for p in pixels if max(abs(p[i] - BACKGROUND[i]) for i in range(3)) > 12)
        colours = len(canvas.getcolors(maxcolors=1 << 20) or [])
        check(drawn > 0.01 * len(pixels) and colours > 20,
              f"the 3D view looks blank: {drawn} of {len(pixels)} pixels drawn, {colours} colours")
        if path:
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "wb") as file:
                file.write(shot)
        return drawn / len(pixels)


def cpu_seconds(root_pid):
    """CPU time (user + system) used so far by process root_pid and its descendants: what the
    browser spent, which, unlike the time on the clock, does not grow with a busy machine's load."""
    parents, times = {}, {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as file:
                fields = file.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        parents[int(entry)] = int(fields[1])
        times[int(entry)] = (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    def descends(pid):
        while pid > 1:
            if pid == root_pid:
                return True
            pid = parents.get(pid, 0)
        return False
    return sum(t for pid, t in times.items() if descends(pid))


def pick_times(log, page_step=0.05):
    """Logged times to move the slider to: one on the page's own samples, one between them (the
    page interpolates there), and one late in the run."""
    times = sorted(log)
    span = times[-1] - times[0]
    def nearest(target, between):
        candidates = [t for t in times if (abs(round(t / page_step) * page_step - t) > 1e-6) == between] or times
        return min(candidates, key=lambda t: abs(t - target))
    return sorted({nearest(times[0] + 0.35 * span, False), nearest(times[0] + 0.55 * span, True),
                   nearest(times[0] + 0.9 * span, False)})


def check_page(browser, page, run_dirs, screenshot_path=None, follow=None):
    check_ = PageCheck(browser, page, run_dirs)
    load_ms = check_.load()
    check_.check_scene()
    worst = 0.0
    times = pick_times(check_.logs[0])
    for t in times:
        error, scene = check_.check_positions_at(t)
        worst = max(worst, error)
    moved = [a["position"] for a in scene["runs"][0]["agents"]]
    check_.check_positions_at(times[0])
    back = [a["position"] for a in browser.evaluate("window.foresightView.scene()")["runs"][0]["agents"]]
    check(moved != back, "the slider did not move the agents")
    committed = scene["runs"][0]["committedShown"]
    check(committed > 0, f"no committed trajectory is shown at t = {times[-1]}")
    if follow is not None:
        browser.evaluate(f"window.foresightView.follow(0, {follow})")
    shot_time = closest_approach_time(check_.logs[0])
    check_.check_positions_at(min(check_.logs[0], key=lambda t: abs(t - shot_time)))
    drawn = check_.screenshot(screenshot_path)
    if len(run_dirs) == 2:  # the pair in one scene too
        browser.evaluate("window.foresightView.setMode('overlay')")
        check(browser.evaluate("window.foresightView.scene().mode") == "overlay", "the page did not switch to one scene")
        check_.check_positions_at(times[1])
        check_.screenshot()
    check_.check_console_and_network()
    size = os.path.getsize(page) / 1e6
    print(f"  {os.path.basename(page)}: {size:.1f} MB, ready {load_ms:.0f} ms after navigation "
          f"(Chromium used {check_.cpu:.2f} s of CPU; load average {os.getloadavg()[0]:.1f}), "
          f"positions within {1000 * worst:.3f} mm of the log at t = {', '.join(f'{t:g}' for t in times)}; "
          f"{100 * drawn:.0f}% of the 3D view drawn")


def with_recorded_geometry(source, work):
    """configs/default.yaml with its mader planner's record_geometry on, written into work."""
    with open(os.path.join(source, "configs", "default.yaml")) as file:
        text = file.read()
    anchor = "    plugin: mader\n"
    check(text.count(anchor) == 1, "configs/default.yaml no longer has one mader planner block")
    path = os.path.join(work, "default_with_geometry.yaml")
    with open(path, "w") as file:
        file.write(text.replace(anchor, anchor + "    record_geometry: true\n"))
    return path


def logged_geometry(run_dir):
    """Per plan time of the run log: the number of hull rows and of plane rows after it."""
    counts = {}
    with open(os.path.join(run_dir, "run.csv")) as file:
        plan_time = None
        for row in csv.DictReader(file):
            if row["record"] == "plan":
                plan_time = float(row["t"])
            elif row["record"] in ("hull", "plane"):
                hulls, planes = counts.get(plan_time, (set(), 0))
                if row["record"] == "hull":
                    hulls.add(row["object"])
                else:
                    planes += 1
                counts[plan_time] = (hulls, planes)
    return {t: (len(h), p) for t, (h, p) in counts.items()}


def check_geometry_layer(browser, page, run_dir):
    """The hulls and planes layer of a run logged with record_geometry: off at first; switched on,
    it shows at mid-run the hulls and planes the log recorded for the plan it names (the committed
    one)."""
    logged = logged_geometry(run_dir)
    check(logged, f"{run_dir}/run.csv has no hull rows although record_geometry is on")
    check_ = PageCheck(browser, page, [run_dir])
    check_.load()
    check(not browser.evaluate("window.foresightView.scene().runs[0].hullsLayerShown"),
          "the hulls and planes layer is on before it is asked for")
    check(browser.evaluate("window.foresightView.setLayer('hulls', true)"), "the hulls and planes layer is disabled")
    times = sorted(check_.logs[0])
    browser.evaluate(f"window.foresightView.setTime({times[len(times) // 2]})")
    scene = browser.evaluate("window.foresightView.scene()")["runs"][0]
    check(scene["hullsLayerShown"], "the hulls and planes layer did not switch on")
    shown = scene["hulls"][0]
    check(shown["hulls"] > 0, f"no hull is drawn at mid-run: {shown}")
    recorded = [counts for t, counts in logged.items() if abs(t - shown["planTime"]) < 1e-4]
    check(recorded == [(shown["hulls"], shown["planes"])],
          f"the page draws {shown['hulls']} hulls and {shown['planes']} planes of the plan at t = "
          f"{shown['planTime']}; the log recorded {recorded or 'none'} for it")
    check_.check_console_and_network()
    print(f"  {os.path.basename(page)}: the hulls and planes layer draws {shown['hulls']} hulls and "
          f"{shown['planes']} planes at mid-run, as the log recorded them")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--foresight", required=True, help="the foresight program")
    parser.add_argument("--source-dir", required=True, help="the repository")
    parser.add_argument("--work", required=True, help="a scratch directory (emptied first)")
    parser.add_argument("--screenshots", help="write viewer-default.png and viewer-ab.png here")
    parser.add_argument("--measure", metavar="RUN_DIR", help="only time the page of this run")
    parser.add_argument("--chromium", default="/usr/bin/chromium", help="the browser")
    args = parser.parse_args()
    foresight = os.path.abspath(args.foresight)
    source = os.path.abspath(args.source_dir)
    work = os.path.abspath(args.work)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    shots = os.path.abspath(args.screenshots) if args.screenshots else None
    try:
        if args.measure:
            page = os.path.join(work, "measure.html")
            run([foresight, "view", os.path.abspath(args.measure), "--out", page], source)
            with Chromium(args.chromium) as browser:
                browser.open_page()
                check_page(browser, page, [os.path.abspath(args.measure)])
            return 0
        main_run = os.path.join(work, "default")
        run([foresight, "run", "configs/default.yaml", "--out", main_run, "--quiet"], source)
        main_page = os.path.join(work, "default.html")
        run([foresight, "view", main_run, "--out", main_page], source)
        bench = os.path.join(work, "bench")
        run([foresight, "bench", "tests/viewer/configs/ab_pair.yaml", "--keep-logs", "--jobs", "2",
             "--out", bench], source)
        ab_page = os.path.join(work, "ab.html")
        run([foresight, "view", bench, "--cell", "sinusoid/5", "--seed", "4", "--algorithms",
             "MADER", "POF+MADER", "--out", ab_page], source)
        ab_runs = [os.path.join(bench, "logs", name, "sinusoid", "5ms", "configured", "seed-4")
                   for name in ("MADER", "POF+MADER")]
        geometry_run = os.path.join(work, "geometry")
        run([foresight, "run", with_recorded_geometry(source, work), "--out", geometry_run, "--quiet"], source)
        geometry_page = os.path.join(work, "geometry.html")
        run([foresight, "view", geometry_run, "--out", geometry_page], source)
        check_refusals(foresight, work, source)
        started = time.monotonic()
        with Chromium(args.chromium) as browser:
            browser.open_page()
            print(f"  chromium started ({time.monotonic() - started:.1f} s)")
            check_page(browser, main_page, [main_run],
                       shots and os.path.join(shots, "viewer-default.png"), follow=0)
            check_page(browser, ab_page, ab_runs, shots and os.path.join(shots, "viewer-ab.png"), follow=0)
            check_geometry_layer(browser, geometry_page, geometry_run)
    except Failure as failure:
        print(f"FAILED: {failure}", file=sys.stderr)
        return 1
    print("viewer pages: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Seeded mutation fuzzer of the shipped configuration files (docs/config-reference.md, "Limits").

Each mutant is one shipped pipeline or bench file with one change: a line deleted, duplicated or
re-indented; a number replaced by 0, -1, 1e308, -1e308, nan or a huge integer; a string replaced
(by an empty one, a long one, another word or a number). A pipeline mutant is validated with
`foresight validate` and, when it validates, run with `foresight run` (a real-time pipeline is only
validated: it would wait for the wall clock and a motion-capture bridge); a bench mutant runs as
`foresight bench` on one shard holding at most its first run. Every command runs under a time
limit, an address-space limit and a file-size limit (setrlimit in the child). The fuzzer asserts,
for every command:
  - its exit code is 0, 3 (configuration error) or 4 (the run failed): no crash, no signal;
  - it ends within its time limit (a run that hangs or works without bound is a finding);
  - a refusal (exit 3) names a file and line ("x.yaml:12:");
  - a bench records none of its runs as crashed or overran.
Mutants are drawn from --seed alone, so a finding is reproduced by the same command; each finding
is also kept in --keep (the mutant, the command and its output).

  tests/fuzz/config_fuzz.py --foresight build/bin/foresight --mutants 300 --seed 1
  tests/fuzz/config_fuzz.py --foresight build/bin/foresight --mutants 20000 --seed 7 --jobs 2 \\
      --keep out/fuzz     # a long local fuzz (about an hour per 2000 mutants and job)
"""

import argparse
import concurrent.futures
import csv
import os
import random
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

EXIT_CODES = {0, 3, 4}
NUMBERS = ["0", "-1", "1e308", "-1e308", "nan", "99999999999999999999"]
STRINGS = ["", "x", "sim_mocap", "0.5", "x" * 5000, "../missing", "[1, 2]"]
NUMBER = re.compile(r"(?<![\w.])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?(?![\w.])")
# A plain scalar value after "key: " or inside a flow list or mapping, not a number.
STRING = re.compile(r"(?<=[:\[,{]\s)(?![-+\d.\[{\"'#&*])([A-Za-z_][\w./+-]*)")
REFUSAL_PLACE = re.compile(r"\S+\.(?:yaml|csv):\d+[:\s]")


def shipped_configs(source: Path):
    """The pipeline and bench files the project ships, relative to `source`."""
    files = sorted((source / "configs").rglob("*.yaml"))
    files += sorted((source / "examples").rglob("*.yaml"))
    chosen = []
    for path in files:
        text = path.read_text()
        if re.search(r"^(sensing|algorithms):", text, re.MULTILINE):
            chosen.append(path.relative_to(source))
    return chosen


def mutate(text: str, rng: random.Random):
    """One mutation of `text`: (new text, description)."""
    lines = text.split("\n")
    content = [i for i, line in enumerate(lines) if line.strip() and not line.lstrip().startswith("#")]
    index = rng.choice(content)
    line = lines[index]
    kinds = ["delete", "duplicate", "indent"]
    if NUMBER.search(line):
        kinds += ["number"] * 4
    if STRING.search(line):
        kinds += ["string"] * 2
    kind = rng.choice(kinds)
    if kind == "delete":
        del lines[index]
        what = "deleted"
    elif kind == "duplicate":
        lines.insert(index, line)
        what = "duplicated"
    elif kind == "indent":
        shift = rng.choice([-4, -2, -1, 1, 2, 4])
        indent = len(line) - len(line.lstrip())
        lines[index] = " " * max(0, indent + shift) + line.lstrip()
        what = f"re-indented by {shift}"
    else:
        pattern = NUMBER if kind == "number" else STRING
        matches = list(pattern.finditer(line))
        match = rng.choice(matches)
        new = rng.choice(NUMBERS if kind == "number" else STRINGS)
        lines[index] = line[: match.start()] + new + line[match.end():]
        what = f"{match.group(0)!r} -> {new[:20]!r}{'...' if len(new) > 20 else ''}"
    return "\n".join(lines), f"line {index + 1} {what}"


def bench_run_problems(runs_csv: Path):
    """A bench exits 0 when a run crashes or overruns (it records the run as such): those are
    findings too."""
    if not runs_csv.exists():
        return []
    with runs_csv.open(newline="") as rows:
        return [f"bench run {row['algorithm']} / seed {row['seed']} {row['status']}: "
                f"{row['detail'][:200]}"
                for row in csv.DictReader(rows) if row["status"] in ("crashed", "overran")]


def limits(memory_bytes: int, file_bytes: int):
    def apply():
        if memory_bytes > 0:
            resource.setrlimit(resource.RLIMIT_AS, (memory_bytes, memory_bytes))
        resource.setrlimit(resource.RLIMIT_FSIZE, (file_bytes, file_bytes))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    return apply


class Fuzzer:
    def __init__(self, options):
        self.options = options
        self.source = Path(options.source).resolve()
        self.program = str(Path(options.foresight).resolve())
        self.configs = shipped_configs(self.source)

    def command(self, arguments, work: Path, timeout: float):
        """(exit code, or what stopped it: a signal or the time limit; its output; seconds)."""
        started = time.monotonic()
        try:
            done = subprocess.run(
                [self.program] + arguments, cwd=work, capture_output=True, text=True,
                errors="replace", timeout=timeout,
                preexec_fn=limits(self.options.memory_mb << 20, self.options.file_mb << 20))
        except subprocess.TimeoutExpired as expired:
            output = (expired.stdout or b"") + (expired.stderr or b"")
            if isinstance(output, bytes):
                output = output.decode(errors="replace")
            return f"still running after {timeout:.0f} s", output, time.monotonic() - started
        output = done.stdout + done.stderr
        code = done.returncode
        if code < 0:
            code = f"killed by signal {-code}"
        return code, output, time.monotonic() - started

    @staticmethod
    def problems_of(code, output):
        if not isinstance(code, int):
            return [code]
        found = []
        if code not in EXIT_CODES:
            found.append(f"exit code {code}")
        if code == 3 and not REFUSAL_PLACE.search(output):
            found.append("a refusal that names no file:line")
        return found

    def run_mutant(self, number: int, tree: Path):
        rng = random.Random(f"{self.options.seed}/{number}")
        relative = rng.choice(self.configs)
        original = (self.source / relative).read_text()
        text, description = mutate(original, rng)
        target = tree / relative
        target.write_text(text)
        out = tree / "out"
        shutil.rmtree(out, ignore_errors=True)
        steps = []
        try:
            if re.search(r"^algorithms:", original, re.MULTILINE):
                steps.append(["bench", str(target), "--jobs", "1", "--shard", "1/1000000000",
                              "--out", str(out / "bench")])
            else:
                steps.append(["validate", str(target)])
                if not re.search(r"mode:\s*realtime", text):
                    steps.append(["run", str(target), "--quiet", "--out", str(out / "run")])
            record = {"number": number, "file": str(relative), "mutation": description,
                      "codes": [], "problems": [], "ran": False}
            for arguments in steps:
                code, output, _ = self.command(arguments, tree, self.options.time_limit)
                record["codes"].append(code)
                record["ran"] = record["ran"] or (arguments[0] in ("run", "bench") and code == 0)
                problems = self.problems_of(code, output)
                if arguments[0] == "bench" and code == 0:
                    problems += bench_run_problems(out / "bench" / "runs.csv")
                if problems:
                    record["problems"] = problems
                    self.keep(record, arguments, text, output)
                    break
                if code == 4:
                    # Allowed (the run failed and said why), and worth a look.
                    record["failure"] = output.strip().splitlines()[-1][:300] if output.strip() else ""
                if code != 0:
                    break
            return record
        finally:
            target.write_text(original)

    def keep(self, record, arguments, text, output):
        if not self.options.keep:
            return
        folder = Path(self.options.keep) / f"mutant-{record['number']}"
        folder.mkdir(parents=True, exist_ok=True)
        (folder / Path(record["file"]).name).write_text(text)
        (folder / "finding.txt").write_text(
            f"{record['file']}: {record['mutation']}\n{' '.join(arguments)}\n"
            f"{'; '.join(record['problems'])}\n\n{output}")

    def copy_tree(self, root: Path):
        for folder in ("configs", "examples"):
            shutil.copytree(self.source / folder, root / folder)
        return root


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--foresight", required=True, help="the foresight program")
    parser.add_argument("--source", default=str(Path(__file__).resolve().parents[2]),
                        help="the source tree whose configs/ and examples/ are mutated")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--mutants", type=int, default=300)
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--time-limit", type=float, default=120.0,
                        help="seconds one command may take")
    parser.add_argument("--memory-mb", type=int, default=4096,
                        help="address space of one command, MiB (0: no limit, for sanitizers)")
    parser.add_argument("--file-mb", type=int, default=1024, help="largest file one command writes")
    parser.add_argument("--keep", help="directory for the mutants that found something")
    options = parser.parse_args()

    fuzzer = Fuzzer(options)
    started = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="foresight-fuzz-") as scratch:
        trees = [fuzzer.copy_tree(Path(scratch) / f"job-{j}") for j in range(options.jobs)]
        free = list(trees)
        records = []
        with concurrent.futures.ThreadPoolExecutor(max_workers=options.jobs) as pool:
            def one(number):
                tree = free.pop()
                try:
                    return fuzzer.run_mutant(number, tree)
                finally:
                    free.append(tree)
            for record in pool.map(one, range(options.mutants)):
                records.append(record)
                if record["problems"]:
                    print(f"FINDING mutant {record['number']}: {record['file']} "
                          f"{record['mutation']}: {'; '.join(record['problems'])}", flush=True)
                if record.get("failure") is not None:
                    print(f"run failed (exit 4), mutant {record['number']}: {record['file']} "
                          f"{record['mutation']}: {record['failure']}", flush=True)
                if len(records) % 100 == 0:
                    print(f"config_fuzz: {len(records)} of {options.mutants} mutants, "
                          f"{time.monotonic() - started:.0f} s", file=sys.stderr, flush=True)
    codes = {}
    for record in records:
        for code in record["codes"]:
            codes[str(code)] = codes.get(str(code), 0) + 1
    findings = [r for r in records if r["problems"]]
    ran = sum(1 for r in records if r["ran"])
    print(f"config_fuzz: seed {options.seed}, {len(records)} mutants of {len(fuzzer.configs)} "
          f"files, {ran} ran to their end, exit codes {dict(sorted(codes.items()))}, "
          f"{time.monotonic() - started:.0f} s")
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())

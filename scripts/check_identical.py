#!/usr/bin/env python3
"""Runs every shipped experiment through two trispace binaries and checks that their outputs agree.

    scripts/check_identical.py OLD_CLI NEW_CLI [--out DIR] [--only NAME ...]

For each experiment under experiments/ (recursively): `simulate` and `run --robot sim` (not paced),
each with both binaries. The log.csv, summary.json and model.yaml of the two must be the same byte
for byte, except what measures time or memory on this machine: the log's step_us column, and the
summary's controller_time_us, wall_time_s, memory and the loop's jitter and feedback-age figures
(zero or equal when not paced, but kept out so that a paced run can be compared too). A refactoring
that changes no arithmetic passes; anything else names the experiment, the file and the first
difference. Exit status 0 when every pair agrees, 1 otherwise.
"""
import argparse
import csv
import io
import json
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
TIMING_COLUMNS = {"step_us"}
TIMING_KEYS = {"controller_time_us", "wall_time_s", "memory"}
LOOP_TIMING_KEYS = {"jitter_p50_us", "jitter_p99_us", "jitter_max_us", "feedback_age_p50_us", "feedback_age_max_us"}


def without_timing_columns(text):
    rows = list(csv.reader(io.StringIO(text)))
    if not rows:
        return rows
    keep = [i for i, name in enumerate(rows[0]) if name not in TIMING_COLUMNS]
    return [[row[i] for i in keep if i < len(row)] for row in rows]


def without_timing_keys(summary):
    out = {k: v for k, v in summary.items() if k not in TIMING_KEYS}
    if isinstance(out.get("loop"), dict):
        out["loop"] = {k: v for k, v in out["loop"].items() if k not in LOOP_TIMING_KEYS}
    return out


def first_difference(a, b):
    for i, (x, y) in enumerate(zip(a, b)):
        if x != y:
            return f"row {i}: {x} != {y}"
    return f"{len(a)} rows against {len(b)}"


def compare(old_dir, new_dir):
    """The differences between two output directories, as lines."""
    problems = []
    for name in ("log.csv", "summary.json", "model.yaml"):
        old, new = old_dir / name, new_dir / name
        if old.exists() != new.exists():
            problems.append(f"{name}: written by one binary only")
            continue
        if not old.exists():
            continue
        if name == "log.csv":
            a, b = without_timing_columns(old.read_text()), without_timing_columns(new.read_text())
            if a != b:
                problems.append(f"{name}: {first_difference(a, b)}")
        elif name == "summary.json":
            a = without_timing_keys(json.loads(old.read_text()))
            b = without_timing_keys(json.loads(new.read_text()))
            if a != b:
                keys = sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))
                problems.append(f"{name}: differs in {', '.join(keys)}")
        elif old.read_bytes() != new.read_bytes():
            problems.append(f"{name}: differs")
    return problems


def commands(experiment, out):
    return {
        "simulate": ["simulate", str(experiment), "-o", str(out), "-q"],
        "run-sim": ["run", str(experiment), "--robot", "sim", "-o", str(out), "-q"],
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--out", default="/tmp/trispace-identical")
    parser.add_argument("--only", nargs="*", help="experiment names (file stems) to run")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    experiments = sorted((ROOT / "experiments").rglob("*.yaml"))
    if args.only:
        experiments = [e for e in experiments if e.stem in args.only]
    failed = 0
    for experiment in experiments:
        name = str(experiment.relative_to(ROOT / "experiments").with_suffix("")).replace("/", "_")
        for mode in ("simulate", "run-sim"):
            dirs = {}
            codes = {}
            for which, cli in (("old", args.old), ("new", args.new)):
                d = out / which / mode / name
                dirs[which] = d
                codes[which] = subprocess.run([cli] + commands(experiment, d)[mode], cwd=ROOT,
                                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True).returncode
            problems = compare(dirs["old"], dirs["new"])
            if codes["old"] != codes["new"]:
                problems.insert(0, f"exit codes {codes['old']} and {codes['new']}")
            status = "same" if not problems else "DIFFERENT"
            print(f"{status:9} {mode:8} {name} (exit {codes['new']})")
            for p in problems:
                print(f"          {p}")
            failed += bool(problems)
    print(f"{failed} of {2 * len(experiments)} pairs differ")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

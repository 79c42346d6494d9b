#!/usr/bin/env python3
"""Compares two sweep folders run from the same combinations (ctest ci/sweep_parallel and
ci/sweep_slurm): sweep.csv and sweep.html byte for byte (neither holds a timing), and
each run's summary.json and attempts.csv with their timings left out (keys `timing`
and `*_ms`, columns `*_ms`). Prints each difference; exit 1 when there is one.

    compare_sweeps.py LOCAL_DIR OTHER_DIR [RUN_FOLDER ...]

Without RUN_FOLDERs, every run named in LOCAL_DIR/sweep.csv is compared; with them,
sweep.csv is compared only on those runs' rows (a sweep with missing runs)."""
import csv
import io
import json
import sys
from pathlib import Path


def without_timing(value):
    if isinstance(value, dict):
        return {k: without_timing(v) for k, v in value.items()
                if k != "timing" and not k.endswith("_ms") and "_ms_" not in k}
    if isinstance(value, list):
        return [without_timing(v) for v in value]
    return value


def attempts_without_timing(path):
    rows = list(csv.reader(io.StringIO(path.read_text())))
    keep = [i for i, name in enumerate(rows[0]) if not name.endswith("_ms")]
    return [[row[i] for i in keep] for row in rows]


def csv_rows(path, runs):
    lines = path.read_text().splitlines()
    return [lines[0]] + [line for line in lines[1:] if line.split(",")[0] in runs]


def main():
    local, other = Path(sys.argv[1]), Path(sys.argv[2])
    runs = sys.argv[3:]
    problems = []
    if runs:
        if csv_rows(local / "sweep.csv", runs) != csv_rows(other / "sweep.csv", runs):
            problems.append(f"sweep.csv rows of {runs} differ")
    else:
        for name in ("sweep.csv", "sweep.html"):
            if (local / name).read_bytes() != (other / name).read_bytes():
                problems.append(f"{name} differs")
        runs = [line.split(",")[0] for line in (local / "sweep.csv").read_text().splitlines()[1:]]
    if not runs:
        problems.append(f"{local}/sweep.csv lists no run")
    for run in runs:
        a, b = local / run, other / run
        if without_timing(json.loads((a / "summary.json").read_text())) != \
                without_timing(json.loads((b / "summary.json").read_text())):
            problems.append(f"{run}/summary.json differs (timing aside)")
        if attempts_without_timing(a / "attempts.csv") != attempts_without_timing(b / "attempts.csv"):
            problems.append(f"{run}/attempts.csv differs (timing columns aside)")
    for problem in problems:
        print(f"compare_sweeps: {local} vs {other}: {problem}", file=sys.stderr)
    if problems:
        for name in ("sweep.csv",):
            print(f"--- {local / name}\n{(local / name).read_text()}--- {other / name}\n"
                  f"{(other / name).read_text()}", file=sys.stderr)
        return 1
    print(f"compare_sweeps: {len(runs)} runs identical (timing aside)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

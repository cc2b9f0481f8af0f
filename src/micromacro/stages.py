"""``micromacro stages [RESULTS]``: wall time and speed of every stage of a finished study.

Reads Snakemake's benchmark files (``RESULTS/benchmarks/**/*.tsv``: wall seconds, CPU
seconds, peak memory of each job) and the runs' perf records (``*.perf.json``:
steps, particles, particle-steps/s, threads), and prints one line per rule: jobs, wall
time, CPU time, and for simulation rules the particle-steps per second, then the totals.
The README's cost figures come from this output.
"""
import argparse
import csv
import sys
from collections import defaultdict
from pathlib import Path

from .io.artifact import read_json


def _key(parts, suffix):
    """``stage/scene`` of a path below ``results`` (or ``benchmarks``): its first two components."""
    return "/".join(p.removesuffix(suffix) for p in parts[:2])


def collect(results):
    """Per-rule sums: {rule: {"jobs", "wall", "cpu", "particle_steps", "sim_wall"}}."""
    results = Path(results)
    table = defaultdict(lambda: dict(jobs=0, wall=0.0, cpu=0.0, particle_steps=0.0, sim_wall=0.0))
    for tsv in sorted((results / "benchmarks").rglob("*.tsv")):
        key = _key(tsv.relative_to(results / "benchmarks").parts, ".tsv")
        with open(tsv) as fh:
            row = next(csv.DictReader(fh, delimiter="\t"))
        entry = table[key]
        entry["jobs"] += 1
        entry["wall"] += float(row["s"])
        entry["cpu"] += float(row.get("cpu_time") or 0.0)
    for perf in sorted(results.rglob("*.perf.json")):
        key = _key(perf.relative_to(results).parts, ".perf.json")
        record = read_json(perf)
        entry = table[key]
        entry["particle_steps"] += record["steps"] * record["particles"]
        entry["sim_wall"] += record["wall_time_s"]
    return dict(table)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="micromacro stages", description=__doc__.splitlines()[0])
    parser.add_argument("results", nargs="?", default="results", help="results folder of a finished study")
    args = parser.parse_args(argv)
    if not (Path(args.results) / "benchmarks").is_dir():
        print(f"micromacro stages: no {args.results}/benchmarks: run the study first", file=sys.stderr)
        return 2
    table = collect(args.results)
    print(f"{'stage/scene':36s} {'jobs':>5s} {'wall s':>9s} {'CPU s':>9s} {'particle-steps/s':>17s}")
    total_wall = total_cpu = 0.0
    for key in sorted(table):
        e = table[key]
        rate = f"{e['particle_steps'] / e['sim_wall']:.3g}" if e["sim_wall"] > 0 else ""
        print(f"{key:36s} {e['jobs']:5d} {e['wall']:9.1f} {e['cpu']:9.1f} {rate:>17s}")
        total_wall += e["wall"]
        total_cpu += e["cpu"]
    print(f"{'sum over jobs':36s} {'':5s} {total_wall:9.1f} {total_cpu:9.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

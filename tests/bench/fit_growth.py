#!/usr/bin/env python3
"""Fits time = c * (edges x options)^k over bench_plan's growth benchmarks.

    build/release/tests/bench/bench_plan --benchmark_filter='Stages|LateralAndStep|RpmStep' \
        --benchmark_repetitions=3 --benchmark_format=json | python3 tests/bench/fit_growth.py

Reads Google Benchmark's JSON on stdin; uses the median of each benchmark
(or its only run) and prints the least-squares exponent k in log-log space,
for each family and over all of them.
"""
import json
import math
import sys


def medians(doc):
    rows = {}
    for b in doc["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        name = b.get("run_name", b["name"])
        if "edges_x_options" in b:
            rows[name] = (b["edges_x_options"], b["real_time"])
    return rows


def exponent(points):
    xs = [math.log(x) for x, _ in points]
    ys = [math.log(y) for _, y in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else float("nan")


def main():
    rows = medians(json.load(sys.stdin))
    families = {}
    for name, point in rows.items():
        families.setdefault(name.split("/")[0], []).append(point)
        print(f"{name:55s} edges x options {point[0]:12.0f}   {point[1]:10.1f} ms")
    for family, points in sorted(families.items()):
        if len(points) > 1:
            print(f"{family}: exponent {exponent(points):.2f} over {len(points)} grids")
    everything = list(rows.values())
    if len(everything) > 1:
        print(f"all: exponent {exponent(everything):.2f} over {len(everything)} grids")


if __name__ == "__main__":
    main()

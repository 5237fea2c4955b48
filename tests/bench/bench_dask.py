#!/usr/bin/env python3
"""Plans of a fleet batch run serially in one process and on Dask with 1 and
2 workers: medians over repeats, speed-up, overhead per job, memory per worker.

Timed with time.perf_counter around whole batches: Google Benchmark (the
other programs of tests/bench) measures C++ functions and does not apply to
a Python driver of worker processes. Each repeat starts cold: a new cache in
the serial run, a new LocalCluster for Dask (its start is not timed), so
every run reads the forecast once per process and prepares its passage once
per process, as a fresh batch does.

The jobs are tests/bench/bench_batch.cpp's (the batch helper's Google
Benchmark of the same batch in one process and through passage-cli batch
--shard): the paper voyage over the shipped GFS 10 m wind
(tests/data/forecast, one step, held; weather direction from the data,
cform_k 22 as the README's real-forecast case) x D departures 6 h apart from
2011-01-15T12:00Z x S time limits 240, 244, ... h; D = 25 and S = 8 make the
200 plans. They are written as a manifest (one line per time limit crossing
the departures), and expanded by passage.dask.expand_manifest as the CLI
expands it, so the jobs and their ids ("t240/d0", ...) are the same.

    PYTHONPATH=build/release/app/python python3 tests/bench/bench_dask.py --departures 25 --settings 8 --repeats 3
"""

import argparse
import datetime
import json
import os
import pathlib
import statistics
import tempfile
import time

HERE = pathlib.Path(__file__).resolve().parent

import passage  # noqa: E402
import passage.dask  # noqa: E402

GFS = HERE.parent / "data" / "forecast" / "gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2"
FIRST_DEPARTURE = datetime.datetime(2011, 1, 15, 12, tzinfo=datetime.timezone.utc)


def paper_over_gfs():
    """bench_batch.cpp's paperOverGfs()."""
    voyage = passage.preset("paper")
    voyage["environment"] = {"source": "files", "files": [str(GFS)], "outside_forecast": "hold"}
    voyage["speed_loss"]["weather_direction"] = "data"
    voyage["speed_loss"]["cform_k"] = 22
    voyage["departure_time"] = "2011-01-15T12:00:00Z"
    return voyage


def manifest_lines(departures, settings):
    """bench_batch.cpp's manifestLines(): one line a time limit, each crossing the departures."""
    times = [(FIRST_DEPARTURE + datetime.timedelta(hours=6 * d)).strftime("%Y-%m-%dT%H:%M:%SZ")
             for d in range(departures)]
    return [{"id": f"t{240 + 4 * s}", "voyage": dict(paper_over_gfs(), time_limit_h=240.0 + 4.0 * s),
             "departures": times} for s in range(settings)]


def write_manifest(path, departures, settings):
    with open(path, "w") as out:
        for line in manifest_lines(departures, settings):
            out.write(json.dumps(line) + "\n")


def rss_mb():
    """This process's resident memory now, MB (psutil when installed, else /proc)."""
    try:
        import psutil
        return psutil.Process().memory_info().rss / 1e6
    except ImportError:
        with open("/proc/self/status") as status:
            for line in status:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1e3
    return float("nan")


def time_serial(jobs):
    start = time.perf_counter()
    results = passage.dask.run_serially(jobs)
    return time.perf_counter() - start, results, {"serial": rss_mb()}


def time_dask(jobs, workers):
    import distributed
    with distributed.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                                  silence_logs=40) as cluster, distributed.Client(cluster) as client:
        client.wait_for_workers(workers)
        start = time.perf_counter()
        results = passage.dask.plan_many(client, jobs)
        seconds = time.perf_counter() - start
        memory = client.run(rss_mb)
        reads = client.run(passage.dask.worker_cache_counts)
    return seconds, results, memory, reads


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--departures", type=int, default=25)
    parser.add_argument("--settings", type=int, default=8)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--write-manifest", metavar="PATH", help="write the manifest and stop")
    args = parser.parse_args()
    if args.write_manifest:
        write_manifest(args.write_manifest, args.departures, args.settings)
        return
    with tempfile.TemporaryDirectory() as folder:
        manifest = pathlib.Path(folder) / "fleet.jsonl"
        write_manifest(manifest, args.departures, args.settings)
        jobs = passage.dask.expand_manifest(manifest)
    times = {"serial": [], "dask-1": [], "dask-2": []}
    memory = {}
    reference = None
    for repeat in range(args.repeats):
        seconds, reference, memory["serial"] = time_serial(jobs)
        times["serial"].append(seconds)
        print(f"repeat {repeat}: serial {seconds:.1f} s", flush=True)
        for workers in (1, 2):
            seconds, results, memory[f"dask-{workers}"], reads = time_dask(jobs, workers)
            assert results == reference, f"dask-{workers} differs from the serial run"
            times[f"dask-{workers}"].append(seconds)
            print(f"repeat {repeat}: dask-{workers} {seconds:.1f} s, cache counts per worker "
                  f"{sorted(reads.values(), key=str)}", flush=True)
    report(jobs, times, memory, reference)


def report(jobs, times, memory, results):
    n = len(jobs)
    median = {k: statistics.median(v) for k, v in times.items()}
    statuses = {}
    for r in results:
        status = r["status"] if r["status"] == "ok" else f"exit {r['exit']}"
        statuses[status] = statuses.get(status, 0) + 1
    print(f"\n{n} plans ({statuses}), {len(times['serial'])} repeats, os.cpu_count() = {os.cpu_count()}")
    for k in ("serial", "dask-1", "dask-2"):
        runs = ", ".join(f"{s:.1f}" for s in times[k])
        print(f"{k:7s} median {median[k]:7.1f} s  ({median[k] / n * 1000:6.0f} ms/plan)  runs: {runs}")
    print(f"speed-up dask-2 over serial: {median['serial'] / median['dask-2']:.2f}x; "
          f"over dask-1: {median['dask-1'] / median['dask-2']:.2f}x")
    print(f"overhead per job, dask-1 - serial: {(median['dask-1'] - median['serial']) / n * 1000:.0f} ms")
    for k, per_worker in memory.items():
        print(f"RSS {k}: " + ", ".join(f"{mb:.0f} MB" for mb in per_worker.values()))


if __name__ == "__main__":
    main()

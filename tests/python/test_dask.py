"""passage.dask.plan_many on a LocalCluster of 2 worker processes: the
results of a serial run, bit for bit; bad jobs and dead workers cost only
their own job."""

import json
import os

import dask
import distributed
import pytest

import passage
import passage.dask
from conftest import GFS, run_cli
from fleet import QUICK, fleet_jobs, paper_over_gfs


@pytest.fixture(scope="module")
def client():
    # "Retried once": a job whose worker dies runs again once, then is given up; and a worker
    # holds only the job it runs, so its death counts against that job alone.
    with dask.config.set({"distributed.scheduler.allowed-failures": 1,
                          "distributed.scheduler.worker-saturation": 1.0}):
        cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                           dashboard_address=None, silence_logs=40)
        with distributed.Client(cluster) as c:
            yield c
        cluster.close()


def bad_job():
    voyage = dict(paper_over_gfs(GFS), **QUICK)
    voyage["bogus_key"] = 1
    return {"id": "bad", "voyage": voyage}


def test_plan_many_equals_a_serial_run_and_reads_the_forecast_once_per_worker(client):
    jobs = fleet_jobs(GFS, departures=3, time_limits_h=[240, 250], changes=QUICK)
    jobs.insert(2, bad_job())
    jobs.append({"id": "not-a-voyage", "voyage": "tokyo.json"})
    results = passage.dask.plan_many(client, jobs)
    assert results == passage.dask.run_serially(jobs)
    assert [r["id"] for r in results] == [j["id"] for j in jobs]
    by_id = {r["id"]: r for r in results}
    assert by_id["bad"] == {"id": "bad", "status": "error", "exit": 2,
                            "error": "job 'bad': voyage: bogus_key: unknown key"}
    assert by_id["not-a-voyage"]["exit"] == 2 and "expected {\"id\": str, \"voyage\": dict}" in \
        by_id["not-a-voyage"]["error"]
    planned = by_id["paper/d1/t250"]
    assert planned["status"] == "ok" and [r["strategy"] for r in planned["plan"]["results"]] == QUICK["strategies"]
    assert planned["plan"]["voyage"]["departure_time"] == "2011-01-15T18:00:00Z"
    assert planned["plan"]["voyage"]["time_limit_h"] == 250.0
    counts = client.run(passage.dask.worker_cache_counts)
    assert len(counts) == 2
    # Each worker read the GFS file at most once and built its grid at most once for all its jobs.
    assert all(c["forecast_reads"] <= 1 and c["passages_prepared"] <= 1 for c in counts.values()), counts
    assert sum(c["forecast_reads"] for c in counts.values()) >= 1


def test_a_manifest_runs_as_passage_cli_batch_expands_it(client, tmp_path):
    # A relative forecast name is read from the manifest's folder.
    voyage = dict(paper_over_gfs(os.path.relpath(GFS, tmp_path)), **QUICK)
    lines = [{"id": "fleet", "voyage": voyage, "departures": ["2011-01-15T12:00:00Z", "2011-01-16T12:00:00Z"]},
             {"id": "broken", "voyage": voyage, "departures": []},
             {"id": "solo", "voyage": dict(paper_over_gfs(GFS), **QUICK)}]
    manifest = tmp_path / "fleet.jsonl"
    manifest.write_text("\n".join(line if isinstance(line, str) else json.dumps(line) for line in lines) + "\n")
    results = passage.dask.plan_many(client, manifest)
    assert results == passage.dask.run_serially(manifest)
    assert [r["id"] for r in results] == ["fleet/d0", "fleet/d1", "broken", "solo"]
    assert results[2]["exit"] == 2 and "line 2: departures: expected a non-empty array" in results[2]["error"]
    assert results[0]["plan"]["results"] and results[1]["plan"]["voyage"]["departure_time"] == "2011-01-16T12:00:00Z"
    # The lines passage-cli batch writes for the same manifest.
    out = tmp_path / "results.jsonl"
    run_cli("batch", manifest, "--out", out)
    by_cli = {line["id"]: line for line in map(json.loads, out.read_text().splitlines())}
    assert by_cli == {r["id"]: r for r in results}


def test_a_dead_worker_loses_only_its_job_which_is_retried_once(client, tmp_path):
    marker = str(tmp_path / "died-once")

    def dying_runner(job):  # pickled by value: a test-only wrapper of run_job
        import os as worker_os
        import passage.dask as worker_dask
        if job["id"] == "dies-once" and not worker_os.path.exists(marker):
            open(marker, "w").close()
            worker_os._exit(1)
        if job["id"] == "dies-always":
            worker_os._exit(1)
        return worker_dask.run_job(job)

    # More jobs than twice the threads: the scheduler queues them (a worker holds one at a time).
    jobs = fleet_jobs(GFS, departures=4, time_limits_h=[240], changes=QUICK)
    jobs.insert(1, dict(jobs[0], id="dies-once"))
    jobs.append(dict(jobs[0], id="dies-always"))
    results = passage.dask.plan_many(client, jobs, runner=dying_runner)
    assert os.path.exists(marker)
    assert results[:5] == passage.dask.run_serially(jobs[:5])
    assert results[1]["plan"] == results[0]["plan"]
    assert results[5]["id"] == "dies-always" and results[5]["exit"] == 1
    assert "KilledWorker" in results[5]["error"], results[5]

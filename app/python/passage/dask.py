"""Plans of many voyages on a Dask distributed cluster.

    from distributed import Client
    import passage.dask
    client = Client("tcp://scheduler:8786")          # or Client(LocalCluster(...))
    results = passage.dask.plan_many(client, "fleet.jsonl")

Each job is one plan: {"id": str, "voyage": {voyage document}} (what one
line of a ``passage-cli batch`` manifest expands to; "base_dir" names the
folder its relative file names are read from). Each result is the object
``passage-cli batch`` writes for the job: {"id", "status": "ok", "plan"} or
{"id", "status": "error", "exit": 2|3|1, "error"} (2 bad input, 3 no route,
1 the job's worker failed).

Every worker process keeps one cache (the C++ BatchCache) for all the jobs
it runs: a forecast is read once per worker, a passage prepared once per
worker for every departure, time limit and strategy set. A job's result
does not depend on which worker ran it or what it ran before, so the results
are those of run_serially, bit for bit.

A job whose worker dies is run again on another worker by the scheduler, and
given up (an error result, exit 1, KilledWorker) once its workers died more
than ``distributed.scheduler.allowed-failures`` times. A death counts against
every job the worker held, so for "a dead worker loses only its job, which is
retried once" start the scheduler with

    distributed.scheduler.allowed-failures: 1
    distributed.scheduler.worker-saturation: 1.0   # a worker holds only the job it runs

(dask.config.set before LocalCluster, or the scheduler's dask config). An
exception raised by a job is retried ``retries`` times (default 1).
"""

import os as _os
import threading as _threading
import uuid as _uuid

from . import _passage

__all__ = ["plan_many", "run_serially", "run_job", "expand_manifest", "worker_cache_counts"]

_worker_cache = None
_worker_cache_lock = _threading.Lock()


def _cache():
    """This process's BatchCache, made at its first job."""
    global _worker_cache
    with _worker_cache_lock:
        if _worker_cache is None:
            _worker_cache = _passage.BatchCache()
        return _worker_cache


def run_job(job):
    """One job through this process's cache: its result object. What
    plan_many runs on each worker."""
    return _cache().run(job)


def worker_cache_counts():
    """{"forecast_reads", "passages_prepared"} of this process's cache: how
    often forecast files were read and passages built (client.run(...) shows
    them per worker)."""
    cache = _cache()
    return {"forecast_reads": cache.forecast_reads(), "passages_prepared": cache.passages_prepared()}


def expand_manifest(path):
    """The entries of a JSON Lines manifest, in order: jobs {"id", "voyage",
    "line", "base_dir"}, and for a malformed line its error result {"id",
    "status": "error", "exit": 2, "error": "line N: ..."}. Raises
    passage.InputError when the file cannot be read or two jobs share an id."""
    return _passage.read_manifest(_os.fspath(path))


def _bad_job(index, job):
    """The error result of a job that is not {"id": str, "voyage": dict}, None for a good one."""
    if isinstance(job, dict) and isinstance(job.get("id"), str) and isinstance(job.get("voyage"), dict):
        return None
    job_id = job.get("id") if isinstance(job, dict) and isinstance(job.get("id"), str) else f"#{index}"
    return {"id": job_id, "status": "error", "exit": 2,
            "error": f"jobs[{index}]: expected {{\"id\": str, \"voyage\": dict}}, got {type(job).__name__}"
                     + (f" with keys {sorted(job)}" if isinstance(job, dict) else "")}


def _entries(jobs):
    """Jobs and ready error results, in order; refuses two jobs with one id."""
    entries = expand_manifest(jobs) if isinstance(jobs, (str, _os.PathLike)) else list(jobs)
    seen = {}
    for index, entry in enumerate(entries):
        if _bad_job(index, entry) is None and "status" not in entry:
            if entry["id"] in seen:
                raise _passage.InputError(f"jobs[{seen[entry['id']]}] and jobs[{index}]: the same id "
                                          f"'{entry['id']}'; expected one id per job (results are keyed by id)")
            seen[entry["id"]] = index
    return entries


def _ready_result(index, entry):
    """The result known without running: a malformed manifest line's or a bad job's."""
    if isinstance(entry, dict) and "status" in entry:
        return entry
    return _bad_job(index, entry)


def run_serially(jobs):
    """The jobs (a list or a manifest path) run one after the other in this
    process through one cache: the reference plan_many equals."""
    cache = _passage.BatchCache()
    return [_ready_result(i, e) or cache.run(e) for i, e in enumerate(_entries(jobs))]


def _worker_failure(job, error):
    return {"id": job["id"], "status": "error", "exit": 1,
            "error": f"the job's worker failed: {type(error).__name__}: {error}"}


def plan_many(client, jobs, *, retries=1, runner=run_job):
    """The results of ``jobs`` (a list of job dicts, or a manifest's path) in
    their order, run on the workers of ``client`` (a distributed.Client).

    A bad job, or one that finds no route, is an error result with its
    reason; so is one whose worker died too often; none stops the others.
    retries: how often a job that raised is run again. runner: the function
    each worker runs per job (default run_job; a wrapper must call it).
    """
    import distributed

    entries = _entries(jobs)
    results = [_ready_result(i, e) for i, e in enumerate(entries)]
    batch = _uuid.uuid4().hex
    index_of = {}
    for i, entry in enumerate(entries):
        if results[i] is None:
            # One task group ("passage-plan", the key up to its first number) for all the jobs, so
            # that the scheduler queues them as it does a map rather than sending them all at once.
            future = client.submit(runner, entry, key=f"passage-plan-{i}-{batch}-{entry['id']}", pure=False,
                                   retries=retries)
            index_of[future] = i
    for future in distributed.as_completed(list(index_of)):
        i = index_of[future]
        try:
            results[i] = future.result()
        except Exception as error:  # a dead worker (KilledWorker) or a job that raised: that job's result only
            results[i] = _worker_failure(entries[i], error)
        future.release()
    return results

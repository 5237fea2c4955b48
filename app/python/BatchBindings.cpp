// The batch of passage-cli batch for Python (passage.dask): the manifest's
// jobs (read_manifest), and a BatchCache that runs them reusing forecasts and passages.
#include "Bindings.h"

#include "Interruptible.h"
#include "JsonObjects.h"

#include "batch/BatchCache.h"
#include "batch/BatchJob.h"
#include "util/Error.h"

#include <pybind11/pybind11.h>

namespace py = pybind11;

namespace passage::python {

using namespace passage::core;

namespace {

/// A job dict {"id": str, "voyage": dict, "line": int (optional), "base_dir": str (optional)}.
BatchJob jobOf(const py::dict& job)
{
    if (!job.contains("id") || !py::isinstance<py::str>(job["id"]))
        throw InputError("job: \"id\": missing or not a string; expected {\"id\": str, \"voyage\": dict}");
    BatchJob j;
    j.id = job["id"].cast<std::string>();
    if (!job.contains("voyage") || !py::isinstance<py::dict>(job["voyage"]))
        throw InputError("job '" + j.id + "': \"voyage\": missing or not a dict; expected a voyage document");
    j.voyage = toJson(job["voyage"], "job '" + j.id + "': voyage");
    if (job.contains("line") && !job["line"].is_none())
        j.line = job["line"].cast<int>();
    if (job.contains("base_dir") && !job["base_dir"].is_none())
        j.baseDirectory = py::str(job["base_dir"]).cast<std::string>();
    return j;
}

py::dict jobDict(const BatchJob& job)
{
    py::dict d;
    d["id"] = job.id;
    d["voyage"] = toPython(job.voyage);
    d["line"] = job.line;
    d["base_dir"] = job.baseDirectory;
    return d;
}

/// The result of a job: the cache's, an error result for a job dict that is
/// not one; KeyboardInterrupt when interrupted.
py::object runJob(BatchCache& cache, const py::dict& job)
{
    BatchJob j;
    try {
        j = jobOf(job);
    } catch (const InputError& e) {
        const std::string id = job.contains("id") ? py::str(job["id"]).cast<std::string>() : std::string();
        return toPython({{"id", id}, {"status", "error"}, {"exit", 2}, {"error", e.what()}});
    }
    const nlohmann::json result = runInterruptibly(
        [&](const ProgressCallback& keepGoing) { return cache.run(j, [&keepGoing] { return keepGoing(0.0, ""); }); });
    return toPython(result);
}

/// readManifest's entries: job dicts, and the error result of each malformed line.
py::list manifestEntries(const std::string& path)
{
    py::list entries;
    for (const ManifestEntry& e : readManifest(path)) {
        if (e.isJob())
            entries.append(jobDict(e.job));
        else
            entries.append(toPython(
                {{"id", e.error.id}, {"status", "error"}, {"exit", 2}, {"error", e.error.message}}));
    }
    return entries;
}

} // namespace

void bindBatch(py::module_& m)
{
    py::class_<BatchCache>(m, "BatchCache")
        .def(py::init<>())
        .def("run", &runJob, py::arg("job"))
        .def("forecast_reads", &BatchCache::forecastReads)
        .def("passages_prepared", &BatchCache::passagesPrepared);
    m.def("read_manifest", &manifestEntries, py::arg("path"));
}

} // namespace passage::python

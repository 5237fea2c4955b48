#pragma once

#include "batch/BatchJob.h"
#include "environment/Environment.h"
#include "plan/PreparedPassage.h"
#include "voyage/Voyage.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <functional>
#include <list>
#include <mutex>
#include <string>
#include <utility>

namespace passage::core {

/// Runs the jobs of a batch in one process, keeping what later jobs can use:
///
/// - forecasts: a voyage's forecast files are read (GriddedEnvironment) once
///   for every job that names the same files with the same reading settings
///   (variables, bn_from, beaufort_scale, outside_forecast), keyed by the
///   resolved file paths; each job sees the fields from its own departure
///   (Environment::atDeparture) without reading them again. The cached
///   environment is always read without a departure and then seen from the
///   job's, so a job's sea does not depend on which job read it. The last
///   kMaxForecasts distinct forecasts are kept, since each holds its
///   fields in memory and a batch over a season may name hundreds; one used
///   again after that is read again.
/// - prepared passages: a job whose voyage differs from an earlier one at
///   most in departure time, time limit and strategies reuses its grid and
///   graphs (PreparedPassage::reuseOrPrepare / withDepartureTime). The last
///   kMaxPassages distinct passages are kept.
///
/// A job's result line does not depend on what ran before it (the tests
/// compare the bytes of a cold and a warm run). Thread-safe: the caches are
/// locked; solves of different jobs may run at once.
class BatchCache {
public:
    static constexpr std::size_t kMaxPassages = 8;
    static constexpr std::size_t kMaxForecasts = 4;

    /// The job's result line:
    ///   {"id", "status": "ok", "plan": planToJson(plan)} when every strategy found a route,
    ///    the plan as `passage-cli plan --json` writes it without results[].solve_ms: a
    ///    wall-clock time is no result, and the same job must give the same bytes in any
    ///    run, shard or order;
    ///   {"id", "status": "error", "exit": 3, "error": "no route meets the constraints for N of M
    ///    strategies: <strategy>: <reason>; ...", "plan": ...} when some did not (the CLI's exit 3);
    ///   {"id", "status": "error", "exit": 2, "error": "<InputError message>"} for a bad input;
    ///   {"id", "status": "error", "exit": 1, "error": "internal error: ..."} for anything else;
    ///   {"id", "status": "cancelled"} when keepGoing returned false.
    /// Never throws for a job's own failure.
    nlohmann::json run(const BatchJob& job, const std::function<bool()>& keepGoing = {});

    /// The plan of a job, through the caches; throws InputError as the CLI's plan does.
    Plan plan(const BatchJob& job, const std::function<bool()>& keepGoing = {});

    /// How many times forecast files were read (GriddedEnvironment built)
    /// since this cache was made: one per distinct forecast, however many
    /// jobs used it while it was among the last kMaxForecasts used.
    int forecastReads() const;
    /// How many passages were prepared anew (grid and graphs built).
    int passagesPrepared() const;

private:
    EnvironmentPtr environmentFor(const Voyage& voyage);
    PreparedPassagePtr passageFor(const Voyage& voyage, const ProgressCallback& progress);

    mutable std::mutex mutex_;
    /// (forecastKey(), the forecast read), most recently used first.
    std::list<std::pair<std::string, EnvironmentPtr>> forecasts_;
    std::list<PreparedPassagePtr> passages_;          ///< most recently used first
    int forecastReads_ = 0;
    int passagesPrepared_ = 0;
};

/// The voyage of a job, validated as voyageFromJson does ("line N: job 'id':
/// voyage: ..." in messages), relative names against the job's folder.
Voyage jobVoyage(const BatchJob& job);

/// The text of a result line as written to a results file: compact JSON, no newline.
std::string resultLineText(const nlohmann::json& result);

} // namespace passage::core

#include "batch/BatchCache.h"

#include "environment/GriddedEnvironment.h"
#include "plan/PlanJson.h"
#include "util/Error.h"

#include <algorithm>

namespace passage::core {
namespace {

/// What makes two voyages' forecasts the same read: the resolved file paths
/// and the settings GriddedEnvironment reads them with, not the departure.
std::string forecastKey(const GriddedEnvironmentOptions& o)
{
    nlohmann::json variables = nlohmann::json::object();
    for (const auto& [role, name] : o.variables)
        variables[std::to_string(static_cast<int>(role))] = name;
    return nlohmann::json{{"files", o.files},
                          {"variables", variables},
                          {"bn_from", static_cast<int>(o.bnFrom)},
                          {"scale", static_cast<int>(o.beaufortScale)},
                          {"outside", static_cast<int>(o.outsideForecast)}}
        .dump();
}

/// The CLI's message for a plan some strategies could not solve.
std::string infeasibleMessage(const Plan& plan)
{
    std::string reasons;
    int count = 0;
    for (const auto& r : plan.results)
        if (!r.feasible) {
            reasons += (count++ ? "; " : "") + r.name() + ": " + r.infeasibleReason;
        }
    if (count == 0)
        return {};
    return "no route meets the constraints for " + std::to_string(count) + " of " +
           std::to_string(plan.results.size()) + " strategies: " + reasons;
}

/// planToJson without results[].solve_ms, the one wall-clock figure.
nlohmann::json timelessPlanJson(const Plan& plan)
{
    nlohmann::json j = planToJson(plan);
    for (auto& result : j["results"])
        result.erase("solve_ms");
    return j;
}

nlohmann::json errorLine(const std::string& id, int exit, const std::string& message)
{
    return {{"id", id}, {"status", "error"}, {"exit", exit}, {"error", message}};
}

} // namespace

Voyage jobVoyage(const BatchJob& job)
{
    const std::string where =
        (job.line > 0 ? "line " + std::to_string(job.line) + ": " : std::string()) + "job '" + job.id + "': voyage";
    Voyage v = voyageFromJson(job.voyage, where);
    v.baseDirectory = job.baseDirectory;
    return v;
}

std::string resultLineText(const nlohmann::json& result)
{
    return result.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

EnvironmentPtr BatchCache::environmentFor(const Voyage& voyage)
{
    const ForecastFilesSettings* files = voyage.environment.files();
    if (!files)
        return makeEnvironment(voyage); // analytic: nothing to read
    GriddedEnvironmentOptions options = griddedOptions(*files, voyage);
    const std::optional<UtcSeconds> departure = options.departureTime_utc;
    options.departureTime_utc.reset(); // read once for every departure
    const std::string key = forecastKey(options);
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = std::find_if(forecasts_.begin(), forecasts_.end(), [&](const auto& f) { return f.first == key; });
    if (it != forecasts_.end()) {
        forecasts_.splice(forecasts_.begin(), forecasts_, it);
    } else {
        forecasts_.emplace_front(key, std::make_shared<const GriddedEnvironment>(options));
        ++forecastReads_;
        if (forecasts_.size() > kMaxForecasts)
            forecasts_.pop_back();
    }
    const EnvironmentPtr& read = forecasts_.front().second;
    return departure ? environmentAtDeparture(read, *departure) : read;
}

PreparedPassagePtr BatchCache::passageFor(const Voyage& voyage, const ProgressCallback& progress)
{
    {
        std::lock_guard<std::mutex> lock(mutex_);
        for (auto it = passages_.begin(); it != passages_.end(); ++it)
            if ((*it)->preparedAlike(voyage)) {
                passages_.splice(passages_.begin(), passages_, it);
                return PreparedPassage::reuseOrPrepare(voyage, passages_.front(), progress);
            }
    }
    PreparedPassagePtr passage = PreparedPassage::prepare(voyage, environmentFor(voyage), progress);
    if (!passage)
        return nullptr;
    std::lock_guard<std::mutex> lock(mutex_);
    ++passagesPrepared_;
    passages_.push_front(passage);
    if (passages_.size() > kMaxPassages)
        passages_.pop_back();
    return passage;
}

Plan BatchCache::plan(const BatchJob& job, const std::function<bool()>& keepGoing)
{
    const Voyage voyage = jobVoyage(job);
    ProgressCallback progress;
    if (keepGoing)
        progress = [&keepGoing](double, const std::string&) { return keepGoing(); };
    const PreparedPassagePtr passage = passageFor(voyage, progress);
    if (!passage) {
        Plan cancelled;
        cancelled.voyage = voyage;
        cancelled.cancelled = true;
        return cancelled;
    }
    return passage->solve(voyage.strategies, voyage.timeLimit_h, progress);
}

nlohmann::json BatchCache::run(const BatchJob& job, const std::function<bool()>& keepGoing)
{
    try {
        const Plan p = plan(job, keepGoing);
        if (p.cancelled)
            return {{"id", job.id}, {"status", "cancelled"}};
        nlohmann::json line = {{"id", job.id}, {"status", "ok"}, {"plan", timelessPlanJson(p)}};
        if (const std::string infeasible = infeasibleMessage(p); !infeasible.empty()) {
            line["status"] = "error";
            line["exit"] = 3;
            line["error"] = infeasible;
        }
        return line;
    } catch (const InputError& e) {
        return errorLine(job.id, 2, e.what());
    } catch (const InfeasibleError& e) {
        return errorLine(job.id, 3, e.what());
    } catch (const std::exception& e) {
        return errorLine(job.id, 1, std::string("internal error: ") + e.what());
    }
}

int BatchCache::forecastReads() const
{
    std::lock_guard<std::mutex> lock(mutex_);
    return forecastReads_;
}

int BatchCache::passagesPrepared() const
{
    std::lock_guard<std::mutex> lock(mutex_);
    return passagesPrepared_;
}

} // namespace passage::core

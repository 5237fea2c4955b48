#include "plan/Sweep.h"

#include "plan/PlanJson.h"
#include "util/Error.h"
#include "util/NumberFormat.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace passage::core {
namespace {

/// Runs `step`, naming the departure in the InputError it may throw.
template <typename Step>
auto atDeparture(UtcSeconds departure_utc, Step step)
{
    try {
        return step();
    } catch (const InputError& e) {
        throw InputError("departure " + formatIsoUtc(departure_utc) + ": " + e.what());
    }
}

/// The passage at every departure, all checked before any is solved.
std::vector<PreparedPassagePtr> passagesAt(const PreparedPassage& passage, const std::vector<UtcSeconds>& departures)
{
    std::vector<PreparedPassagePtr> passages;
    for (const UtcSeconds t : departures)
        passages.push_back(atDeparture(t, [&] { return passage.withDepartureTime(t); }));
    return passages;
}

nlohmann::json resultJson(const SweepRow& row, Strategy strategy)
{
    const StrategyResult* r = row.plan.find(strategy);
    nlohmann::json x = {{"strategy", strategyName(strategy)}, {"feasible", r && r->feasible}};
    if (r && r->feasible) {
        x["fuel_t"] = r->fuel_t;
        x["eta_h"] = r->eta_h;
        x["arrival_time"] = formatIsoUtc(row.departure_utc + static_cast<UtcSeconds>(std::llround(r->eta_h * 3600.0)));
        x["distance_nm"] = r->distance_nm;
        x["gap_pct"] = r->gap_pct;
    } else if (r) {
        x["infeasible_reason"] = r->infeasibleReason;
    }
    return x;
}

nlohmann::json rowJson(const SweepRow& row, const std::vector<Strategy>& strategies)
{
    nlohmann::json results = nlohmann::json::array();
    for (Strategy s : strategies)
        results.push_back(resultJson(row, s));
    // Where and when the hard limits close legs differs with the departure.
    nlohmann::json limits = nlohmann::json::array();
    for (const LimitReport& l : row.plan.limits)
        limits.push_back(limitToJson(l));
    return {{"departure_time", formatIsoUtc(row.departure_utc)},
            {"results", results},
            {"limits", limits},
            {"notes", row.plan.notes}};
}

nlohmann::json bestJson(const Sweep& sweep)
{
    nlohmann::json best = nlohmann::json::object();
    for (Strategy s : sweep.strategies) {
        const std::string name(strategyName(s));
        const int i = bestRow(sweep, s);
        if (i < 0) {
            best[name] = nullptr;
            continue;
        }
        const SweepRow& row = sweep.rows[static_cast<size_t>(i)];
        const StrategyResult* r = row.plan.find(s);
        best[name] = {{"departure_time", formatIsoUtc(row.departure_utc)}, {"fuel_t", r->fuel_t}, {"eta_h", r->eta_h}};
    }
    return best;
}

} // namespace

long sweepDepartureCount(UtcSeconds from, UtcSeconds to, double step_h)
{
    const double span_h = static_cast<double>(to - from) / 3600.0;
    return static_cast<long>(std::floor(span_h / step_h + 1e-9)) + 1;
}

std::vector<UtcSeconds> sweepDepartureTimes(UtcSeconds from, double step_h, long count)
{
    std::vector<UtcSeconds> times;
    for (long i = 0; i < count; ++i)
        times.push_back(from + static_cast<UtcSeconds>(std::llround(static_cast<double>(i) * step_h * 3600.0)));
    return times;
}

Sweep sweepDepartures(Voyage voyage, const std::vector<UtcSeconds>& departures, const SweepRowCallback& beforeRow)
{
    if (voyage.strategies.empty())
        voyage.strategies = {Strategy::VariableRpm};
    if (departures.empty())
        return Sweep{voyage.strategies, {}};
    // The files are read once; the passage is prepared at the first
    // departure and each later one sees the same fields from its own time.
    const EnvironmentPtr environment = makeEnvironment(voyage);
    const UtcSeconds first = departures.front();
    voyage.departureTime = UtcTime::fromEpochSeconds(static_cast<double>(first));
    const PreparedPassagePtr passage =
        atDeparture(first, [&] { return PreparedPassage::prepare(voyage, environmentAtDeparture(environment, first)); });
    return sweepDepartures(*passage, departures, beforeRow);
}

Sweep sweepDepartures(const PreparedPassage& passage, const std::vector<UtcSeconds>& departures,
                      const SweepRowCallback& beforeRow)
{
    Sweep sweep;
    sweep.strategies = passage.voyage().strategies.empty() ? std::vector<Strategy>{Strategy::VariableRpm}
                                                           : passage.voyage().strategies;
    const std::vector<PreparedPassagePtr> passages = passagesAt(passage, departures);
    for (size_t i = 0; i < passages.size(); ++i) {
        if (beforeRow)
            beforeRow(i, passages.size(), departures[i]);
        sweep.rows.push_back({departures[i], passages[i]->solve(sweep.strategies, passage.voyage().timeLimit_h)});
    }
    return sweep;
}

int bestRow(const Sweep& sweep, Strategy strategy)
{
    int best = -1;
    double bestFuel = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < sweep.rows.size(); ++i) {
        const StrategyResult* r = sweep.rows[i].plan.find(strategy);
        if (r && r->feasible && r->fuel_t < bestFuel) {
            bestFuel = r->fuel_t;
            best = static_cast<int>(i);
        }
    }
    return best;
}

std::string sweepTable(const Sweep& sweep)
{
    const std::vector<Strategy>& strategies = sweep.strategies;
    std::ostringstream out;
    out << "departure (UTC)       ";
    for (Strategy s : strategies)
        out << " | " << strategyName(s) << ": fuel t, ETA h";
    out << "\n";
    std::vector<int> best;
    for (Strategy s : strategies)
        best.push_back(bestRow(sweep, s));
    for (size_t i = 0; i < sweep.rows.size(); ++i) {
        out << formatIsoUtc(sweep.rows[i].departure_utc);
        for (size_t k = 0; k < strategies.size(); ++k) {
            const StrategyResult* r = sweep.rows[i].plan.find(strategies[k]);
            out << " | ";
            if (!r || !r->feasible)
                out << "infeasible";
            else
                out << fixedTextOr(r->fuel_t, 1, "-") << " t, " << fixedTextOr(r->eta_h, 1, "-") << " h"
                    << (best[k] == static_cast<int>(i) ? "  <- best" : "");
        }
        out << "\n";
    }
    for (size_t k = 0; k < strategies.size(); ++k)
        out << strategyName(strategies[k]) << ": "
            << (best[k] < 0 ? "no departure in the window meets the constraints"
                            : "best departure " + formatIsoUtc(sweep.rows[static_cast<size_t>(best[k])].departure_utc))
            << "\n";
    return out.str();
}

nlohmann::json sweepToJson(const Sweep& sweep)
{
    nlohmann::json j;
    nlohmann::json names = nlohmann::json::array();
    for (Strategy s : sweep.strategies)
        names.push_back(strategyName(s));
    j["strategies"] = names;
    nlohmann::json departures = nlohmann::json::array();
    for (const auto& row : sweep.rows)
        departures.push_back(rowJson(row, sweep.strategies));
    j["departures"] = departures;
    j["best"] = bestJson(sweep);
    j["environment"] = sweep.rows.empty() ? environmentToJson(Plan{}) : environmentToJson(sweep.rows.front().plan);
    return j;
}

} // namespace passage::core

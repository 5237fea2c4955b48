// passage-cli sweep: plans the same voyage for a row of departure times and
// marks the departure that burns least, per strategy.
#include "cli/Commands.h"

#include "environment/GriddedEnvironment.h"
#include "util/UtcTime.h"
#include "plan/PlanJson.h"
#include "plan/Planner.h"
#include "util/AtomicFile.h"
#include "util/Error.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <sstream>

namespace passage::cli {

using namespace passage::core;

namespace {

// A sweep is a planning run per row; more rows than this is a typo in
// --step rather than a wish.
constexpr int kMaxDepartures = 1000;

struct SweepRow {
    UtcSeconds departure_utc = 0;
    Plan plan;
};

std::string fixed(double v, int decimals)
{
    if (!std::isfinite(v))
        return "-";
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, v);
    return text;
}

std::vector<std::string> namesOf(const std::vector<Strategy>& strategies)
{
    std::vector<std::string> names;
    for (Strategy s : strategies)
        names.emplace_back(strategyName(s));
    return names;
}

/// Index of the feasible row with least fuel for a strategy, -1 if none.
int bestRow(const std::vector<SweepRow>& rows, const std::string& strategy)
{
    int best = -1;
    double bestFuel = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < rows.size(); ++i) {
        const StrategyResult* r = rows[i].plan.find(strategy);
        if (r && r->feasible && r->fuel_t < bestFuel) {
            bestFuel = r->fuel_t;
            best = static_cast<int>(i);
        }
    }
    return best;
}

std::string sweepTable(const std::vector<SweepRow>& rows, const std::vector<std::string>& strategies)
{
    std::ostringstream out;
    out << "departure (UTC)       ";
    for (const auto& s : strategies)
        out << " | " << s << ": fuel t, ETA h";
    out << "\n";
    std::vector<int> best;
    for (const auto& s : strategies)
        best.push_back(bestRow(rows, s));
    for (size_t i = 0; i < rows.size(); ++i) {
        out << formatIsoUtc(rows[i].departure_utc);
        for (size_t k = 0; k < strategies.size(); ++k) {
            const StrategyResult* r = rows[i].plan.find(strategies[k]);
            out << " | ";
            if (!r || !r->feasible)
                out << "infeasible";
            else
                out << fixed(r->fuel_t, 1) << " t, " << fixed(r->eta_h, 1) << " h"
                    << (best[k] == static_cast<int>(i) ? "  <- best" : "");
        }
        out << "\n";
    }
    for (size_t k = 0; k < strategies.size(); ++k)
        out << strategies[k] << ": "
            << (best[k] < 0 ? "no departure in the window meets the constraints"
                            : "best departure " + formatIsoUtc(rows[static_cast<size_t>(best[k])].departure_utc))
            << "\n";
    return out.str();
}

nlohmann::json sweepJson(const std::vector<SweepRow>& rows, const std::vector<std::string>& strategies)
{
    nlohmann::json j;
    j["strategies"] = strategies;
    nlohmann::json departures = nlohmann::json::array();
    for (const auto& row : rows) {
        nlohmann::json results = nlohmann::json::array();
        for (const auto& s : strategies) {
            const StrategyResult* r = row.plan.find(s);
            nlohmann::json x = {{"strategy", s}, {"feasible", r && r->feasible}};
            if (r && r->feasible) {
                x["fuel_t"] = r->fuel_t;
                x["eta_h"] = r->eta_h;
                x["arrival_time"] = formatIsoUtc(row.departure_utc + static_cast<UtcSeconds>(std::llround(r->eta_h * 3600.0)));
                x["distance_nm"] = r->distance_nm;
                x["gap_pct"] = r->gap_pct;
            } else if (r) {
                x["infeasible_reason"] = r->infeasibleReason;
            }
            results.push_back(x);
        }
        // Where and when the hard limits close legs differs with the departure.
        nlohmann::json limits = nlohmann::json::array();
        for (const LimitReport& l : row.plan.limits)
            limits.push_back(limitToJson(l));
        departures.push_back({{"departure_time", formatIsoUtc(row.departure_utc)},
                              {"results", results},
                              {"limits", limits},
                              {"notes", row.plan.notes}});
    }
    j["departures"] = departures;
    nlohmann::json best = nlohmann::json::object();
    for (const auto& s : strategies) {
        const int i = bestRow(rows, s);
        if (i < 0) {
            best[s] = nullptr;
            continue;
        }
        const StrategyResult* r = rows[static_cast<size_t>(i)].plan.find(s);
        best[s] = {{"departure_time", formatIsoUtc(rows[static_cast<size_t>(i)].departure_utc)},
                   {"fuel_t", r->fuel_t},
                   {"eta_h", r->eta_h}};
    }
    j["best"] = best;
    j["environment"] = rows.empty() ? environmentToJson(Plan{}) : environmentToJson(rows.front().plan);
    return j;
}

} // namespace

int runSweep(std::vector<std::string> args)
{
    VoyageArgs va = takeVoyageArgs(args);
    std::string fromText, toText, stepText, jsonOut;
    bool quiet = false;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& s = args[i];
        if (s == "--from")
            fromText = optionValue(args, i);
        else if (s == "--to")
            toText = optionValue(args, i);
        else if (s == "--step")
            stepText = optionValue(args, i);
        else if (s == "--json")
            jsonOut = optionValue(args, i);
        else if (s == "--quiet" || s == "-q")
            quiet = true;
        else
            refuseVoyageCommandArgument(s);
    }
    if (fromText.empty() || toText.empty() || stepText.empty())
        throw InputError("sweep: expected --from TIME --to TIME --step HOURS (times in ISO 8601 UTC, e.g. "
                         "2026-06-01T00:00:00Z)");
    const UtcSeconds from = requireIsoUtc(fromText, "--from");
    const UtcSeconds to = requireIsoUtc(toText, "--to");
    double step_h = 0.0;
    try {
        size_t used = 0;
        step_h = std::stod(stepText, &used);
        if (used != stepText.size())
            step_h = kNaN;
    } catch (const std::exception&) {
        step_h = kNaN;
    }
    if (!(step_h > 0.0))
        throw InputError("--step '" + stepText + "': expected a positive number of hours");
    if (to < from)
        throw InputError("--to " + toText + " is before --from " + fromText + "; expected --from ≤ --to");
    const double span_h = static_cast<double>(to - from) / 3600.0;
    const long count = static_cast<long>(std::floor(span_h / step_h + 1e-9)) + 1;
    if (count > kMaxDepartures)
        throw InputError("sweep: " + std::to_string(count) + " departures from --from, --to and --step; expected at most " +
                         std::to_string(kMaxDepartures));

    if (va.strategies.empty())
        va.strategies = {"variable-rpm"};
    Voyage voyage = loadVoyage(va);
    // The files are read once; each departure sees the same fields from
    // another starting time.
    const EnvironmentPtr base = makeEnvironment(voyage);
    const auto* gridded = dynamic_cast<const GriddedEnvironment*>(base.get());

    // Every departure is checked (coverage, land) before any is solved, so a
    // window the data do not cover fails at once and writes nothing.
    std::vector<std::unique_ptr<Planner>> planners;
    std::vector<UtcSeconds> departures;
    for (long i = 0; i < count; ++i) {
        const UtcSeconds t = from + static_cast<UtcSeconds>(std::llround(static_cast<double>(i) * step_h * 3600.0));
        Voyage v = voyage;
        v.departureTime = UtcTime::fromEpochSeconds(static_cast<double>(t));
        EnvironmentPtr env = gridded ? EnvironmentPtr(gridded->withDepartureTime(t)) : base;
        try {
            planners.push_back(std::make_unique<Planner>(std::move(v), std::move(env)));
        } catch (const InputError& e) {
            throw InputError("departure " + formatIsoUtc(t) + ": " + e.what());
        }
        departures.push_back(t);
    }
    std::vector<SweepRow> rows;
    for (size_t i = 0; i < planners.size(); ++i) {
        if (!quiet)
            std::cerr << "sweep: departure " << formatIsoUtc(departures[i]) << " (" << i + 1 << " of "
                      << planners.size() << ")\n";
        rows.push_back({departures[i], planners[i]->run()});
    }
    if (!quiet)
        std::cout << sweepTable(rows, namesOf(voyage.strategies));
    if (!jsonOut.empty())
        writeFileAtomically(jsonOut, sweepJson(rows, namesOf(voyage.strategies)).dump(2) + "\n");
    for (const auto& s : namesOf(voyage.strategies))
        if (bestRow(rows, s) < 0) {
            std::cerr << "passage-cli: no departure in the window meets the constraints for " << s << "\n";
            return kExitInfeasible;
        }
    return kExitOk;
}

} // namespace passage::cli

#include "cli/Commands.h"

#include "plan/PlanJson.h"
#include "plan/Planner.h"
#include "plan/RouteEvaluation.h"
#include "routefiles/RouteReader.h"
#include "util/AtomicFile.h"
#include "util/Error.h"

#include <cmath>
#include <iostream>

namespace passage::cli {

using namespace passage::core;

namespace {

double positiveNumber(const std::string& flag, const std::string& text)
{
    try {
        size_t used = 0;
        const double v = std::stod(text, &used);
        if (used == text.size() && v > 0.0)
            return v;
    } catch (const std::exception&) {
    }
    throw InputError(flag + " '" + text + "': expected a positive number");
}

} // namespace

// Fuel, ETA and legs of a route planned elsewhere, sailed one of three ways:
// a fixed rpm, a fixed speed, or the least fuel within the voyage's time
// limit (variable rpm along the given track).
int runEvaluate(std::vector<std::string> args)
{
    std::string routePath, voyageFile, jsonOut, strategy = "variable-rpm";
    double rpm = 0.0, speed_kn = 0.0;
    bool quiet = false;
    std::vector<std::string> rest;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& s = args[i];
        if (s == "--voyage")
            voyageFile = optionValue(args, i);
        else if (s == "--strategy")
            strategy = optionValue(args, i);
        else if (s == "--rpm")
            rpm = positiveNumber("--rpm", optionValue(args, i));
        else if (s == "--speed-kn")
            speed_kn = positiveNumber("--speed-kn", optionValue(args, i));
        else if (s == "--json")
            jsonOut = optionValue(args, i);
        else if (s == "--quiet" || s == "-q")
            quiet = true;
        else if (s == "--set" || s == "--preset") {
            rest.push_back(s);
            rest.push_back(optionValue(args, i));
        } else if (!s.empty() && s[0] == '-')
            throw InputError("unknown option '" + s + "'; see passage-cli --help");
        else if (routePath.empty())
            routePath = s;
        else
            throw InputError("unexpected argument '" + s + "': evaluate takes one route file");
    }
    if (routePath.empty())
        throw InputError("evaluate: missing ROUTE (an RTZ, GPX, GeoJSON or CSV route file)");
    const std::optional<Strategy> chosen = strategyFromName(strategy);
    if (!chosen || isGreatCircle(*chosen))
        throw InputError("evaluate --strategy '" + strategy + "': expected fixed-rpm, fixed-speed or variable-rpm");
    if (*chosen == Strategy::FixedRpm && rpm <= 0.0)
        throw InputError("evaluate --strategy fixed-rpm: missing --rpm N");
    if (*chosen == Strategy::FixedSpeed && speed_kn <= 0.0)
        throw InputError("evaluate --strategy fixed-speed: missing --speed-kn V");
    if (!voyageFile.empty())
        rest.insert(rest.begin(), voyageFile);
    VoyageArgs va = takeVoyageArgs(rest);
    if (!rest.empty())
        throw InputError("unexpected argument '" + rest.front() + "'");

    const Route route = readRoute(routePath);
    std::vector<LatLon> track;
    for (const auto& w : route.waypoints)
        track.push_back(w.position);

    // The voyage gives the ship, the sea and the model settings; the route
    // replaces departure, arrival and the grid.
    if (*chosen == Strategy::FixedRpm)
        va.settings.push_back("rpm={\"min\":" + std::to_string(rpm) + ",\"max\":" + std::to_string(rpm) + ",\"step\":1}");
    if (*chosen == Strategy::FixedSpeed)
        va.settings.push_back("speed_kn={\"min\":" + std::to_string(speed_kn) + ",\"max\":" + std::to_string(speed_kn) +
                              ",\"step\":1}");
    Voyage voyage = loadVoyage(va);
    voyage.departure = {route.waypoints.front().name.empty() ? "start" : route.waypoints.front().name, track.front()};
    voyage.arrival = {route.waypoints.back().name.empty() ? "end" : route.waypoints.back().name, track.back()};
    voyage.strategies = {*chosen};
    const EnvironmentPtr env = makeEnvironment(voyage);
    const StrategyResult r = evaluateRoute(voyage, track, *chosen, env);
    const double limit_h = voyage.timeLimit_h;

    Plan plan;
    plan.voyage = voyage;
    plan.environmentDescription = env->describe();
    plan.sources = env->sources();
    plan.notes = env->notes();
    plan.notes.push_back("evaluated route: " + routePath + " (" + std::to_string(track.size()) + " waypoints)");
    if (r.feasible && r.eta_h > limit_h)
        plan.notes.push_back("the ETA " + std::to_string(static_cast<int>(std::ceil(r.eta_h))) +
                             " h exceeds the voyage's time limit of " + std::to_string(static_cast<int>(limit_h)) + " h");
    plan.results.push_back(r);
    if (!quiet)
        std::cout << planTable(plan);
    if (!jsonOut.empty())
        writeFileAtomically(jsonOut, planToJson(plan).dump(2) + "\n");
    if (!r.feasible) {
        std::cerr << "passage-cli: the route cannot be sailed so: " << r.infeasibleReason << "\n";
        return kExitInfeasible;
    }
    return kExitOk;
}

} // namespace passage::cli

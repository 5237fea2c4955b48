#include "cli/Commands.h"

#include "plan/PlanJson.h"
#include "plan/RouteEvaluation.h"
#include "plan/TrackAtSea.h"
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
        if (used == text.size() && v > 0.0 && std::isfinite(v))
            return v;
    } catch (const std::exception&) {
    }
    throw InputError(flag + " '" + text + "': expected a positive number");
}

TrackToEvaluate trackOf(const Route& route, const std::string& path)
{
    TrackToEvaluate track;
    for (const auto& w : route.waypoints)
        track.points.push_back(w.position);
    if (!route.waypoints.empty()) {
        track.firstName = route.waypoints.front().name;
        track.lastName = route.waypoints.back().name;
    }
    track.source = path;
    return track;
}

/// evaluate's arguments, checked.
struct EvaluateArgs {
    std::string routePath;
    std::string jsonOut;
    std::string strategyText = "variable-rpm";
    Strategy strategy = Strategy::VariableRpm;
    double rpm = 0.0;
    double speed_kn = 0.0;
    bool quiet = false;
    VoyageArgs voyage;
};

/// The voyage gives the ship, the sea and the model settings; the route
/// replaces departure, arrival and the grid. A fixed rpm or speed becomes the
/// voyage's single level.
void addFixedLevel(EvaluateArgs& a)
{
    if (a.strategy == Strategy::FixedRpm)
        a.voyage.settings.push_back("rpm={\"min\":" + std::to_string(a.rpm) + ",\"max\":" + std::to_string(a.rpm) +
                                    ",\"step\":1}");
    if (a.strategy == Strategy::FixedSpeed)
        a.voyage.settings.push_back("speed_kn={\"min\":" + std::to_string(a.speed_kn) +
                                    ",\"max\":" + std::to_string(a.speed_kn) + ",\"step\":1}");
}

void checkStrategy(EvaluateArgs& a)
{
    if (a.routePath.empty())
        throw InputError("evaluate: missing ROUTE (an RTZ, GPX, GeoJSON or CSV route file)");
    const std::optional<Strategy> chosen = strategyFromName(a.strategyText);
    if (!chosen || isGreatCircle(*chosen))
        throw InputError("evaluate --strategy '" + a.strategyText + "': expected fixed-rpm, fixed-speed or variable-rpm");
    a.strategy = *chosen;
    if (a.strategy == Strategy::FixedRpm && a.rpm <= 0.0)
        throw InputError("evaluate --strategy fixed-rpm: missing --rpm N");
    if (a.strategy == Strategy::FixedSpeed && a.speed_kn <= 0.0)
        throw InputError("evaluate --strategy fixed-speed: missing --speed-kn V");
    // A flag the chosen strategy does not read would be ignored in silence.
    if (a.strategy != Strategy::FixedRpm && a.rpm > 0.0)
        throw InputError("evaluate --rpm: read by --strategy fixed-rpm only, but the strategy is " + a.strategyText +
                         "; expected --strategy fixed-rpm with --rpm");
    if (a.strategy != Strategy::FixedSpeed && a.speed_kn > 0.0)
        throw InputError("evaluate --speed-kn: read by --strategy fixed-speed only, but the strategy is " +
                         a.strategyText + "; expected --strategy fixed-speed with --speed-kn");
}

EvaluateArgs parseEvaluateArgs(const std::vector<std::string>& args)
{
    EvaluateArgs a;
    std::string voyageFile;
    std::vector<std::string> rest;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& s = args[i];
        if (s == "--voyage")
            voyageFile = optionValue(args, i);
        else if (s == "--strategy")
            a.strategyText = optionValue(args, i);
        else if (s == "--rpm")
            a.rpm = positiveNumber("--rpm", optionValue(args, i));
        else if (s == "--speed-kn")
            a.speed_kn = positiveNumber("--speed-kn", optionValue(args, i));
        else if (s == "--json")
            a.jsonOut = optionValue(args, i);
        else if (s == "--quiet" || s == "-q")
            a.quiet = true;
        else if (s == "--set" || s == "--preset") {
            rest.push_back(s);
            rest.push_back(optionValue(args, i));
        } else if (!s.empty() && s[0] == '-')
            throw InputError("unknown option '" + s + "'; see passage-cli --help");
        else if (a.routePath.empty())
            a.routePath = s;
        else
            throw InputError("unexpected argument '" + s + "': evaluate takes one route file");
    }
    checkStrategy(a);
    if (!voyageFile.empty())
        rest.insert(rest.begin(), voyageFile);
    a.voyage = takeVoyageArgs(rest);
    if (!rest.empty())
        throw InputError("unexpected argument '" + rest.front() + "'");
    addFixedLevel(a);
    return a;
}

} // namespace

// Fuel, ETA and legs of a route planned elsewhere, sailed one of three ways:
// a fixed rpm, a fixed speed, or the least fuel within the voyage's time
// limit (variable rpm along the given track; core's evaluateTrack).
int runEvaluate(std::vector<std::string> args)
{
    const EvaluateArgs a = parseEvaluateArgs(args);
    const TrackToEvaluate track = trackOf(readRoute(a.routePath), a.routePath);
    const Voyage voyage = loadVoyage(a.voyage);
    requireTrackAtSea(voyage, track.points, "route file '" + a.routePath + "'");
    const Plan plan = evaluateTrack(voyage, track, a.strategy);
    const StrategyResult& r = plan.results.front();
    if (!a.quiet)
        std::cout << planTable(plan);
    if (!a.jsonOut.empty())
        writeFileAtomically(a.jsonOut, planToJson(plan).dump(2) + "\n");
    if (!r.feasible) {
        std::cerr << "passage-cli: the route cannot be sailed so: " << r.infeasibleReason << "\n";
        printNoDataCause(plan);
        return kExitInfeasible;
    }
    return kExitOk;
}

} // namespace passage::cli

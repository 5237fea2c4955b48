#include "plan/Planner.h"

#include "environment/GriddedEnvironment.h"
#include "environment/PaperEnvironment.h"
#include "geo/Geodesy.h"
#include "land/LandMask.h"
#include "search/RouteGraph.h"
#include "sailing/LegModel.h"
#include "strategy/StrategySolver.h"
#include "util/Error.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <tuple>

#include <nlohmann/json.hpp>

namespace passage::core {
namespace {

std::string fixed(double v, int decimals)
{
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, v);
    return text;
}

std::string describePosition(const LatLon& p)
{
    return fixed(std::fabs(p.lat_deg), 3) + (p.lat_deg < 0 ? "S " : "N ") + fixed(std::fabs(p.lon_deg), 3) +
           (p.lon_deg < 0 ? "W" : "E");
}

/// The land file a voyage names, resolved against its folder; empty for none.
std::string landPath(const Voyage& v)
{
    if (v.land == "none")
        return {};
    if (v.land == "default")
        return defaultLandPath();
    std::filesystem::path p(v.land);
    if (p.is_relative() && !v.baseDirectory.empty())
        p = std::filesystem::path(v.baseDirectory) / p;
    return p.lexically_normal().string();
}

/// Land polygons are read once per file per process: the window plans again
/// on every change, and reading and indexing the 1:50m coast takes longer
/// than a whole static solve. A failed read is not cached, so a file fixed
/// on disk is read again.
LandMaskPtr landFor(const Voyage& v)
{
    const std::string path = landPath(v);
    if (path.empty())
        return nullptr;
    static std::mutex mutex;
    static std::map<std::string, LandMaskPtr> cache;
    std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = cache.find(path); it != cache.end())
        return it->second;
    auto mask = std::make_shared<const LandMask>(LandMask::load(path));
    cache.emplace(path, mask);
    return mask;
}

void requirePortAtSea(const LandMask& land, const Port& port, const char* which)
{
    if (land.isLand(port.position))
        throw InputError(std::string(which) + " " + (port.name.empty() ? "" : "'" + port.name + "' ") + "at " +
                         describePosition(port.position) + " is on land (" + land.sourceName() +
                         "); expected a position at sea, e.g. off the port's entrance");
}

bool samePlace(const LatLon& a, const LatLon& b)
{
    return std::fabs(a.lat_deg - b.lat_deg) < 1e-9 && std::fabs(longitudeDifference(a.lon_deg, b.lon_deg)) < 1e-9;
}

/// A leg is usable when it crosses no land and keeps the safety distance;
/// within the safety distance of the departure or arrival the leg need only
/// stay off the land, since the ports themselves lie closer to the coast
/// than any useful safety distance (Tokyo's departure point is 14.7 nm off).
bool legAtSea(const LandMask& land, const Voyage& v, const LatLon& a, const LatLon& b)
{
    const double safety_nm = v.landSafetyDistance_nm;
    if (safety_nm <= 0.0)
        return !land.segmentCrossesLand(a, b, 0.0);
    const bool fromPort = samePlace(a, v.departure.position);
    const bool toPort = samePlace(b, v.arrival.position);
    if (!fromPort && !toPort)
        return !land.segmentCrossesLand(a, b, safety_nm);
    if (land.segmentCrossesLand(a, b, 0.0))
        return false;
    const double length_nm = geodesicInverse(a, b).distance_m / kMetresPerNauticalMile;
    double f0 = fromPort ? safety_nm / length_nm : 0.0;
    double f1 = toPort ? 1.0 - safety_nm / length_nm : 1.0;
    if (f0 >= f1)
        return true;
    return !land.segmentCrossesLand(geodesicInterpolate(a, b, f0), geodesicInterpolate(a, b, f1), safety_nm);
}

bool nodeAtSea(const LandMask& land, const Voyage& v, const LatLon& p)
{
    if (land.isLand(p))
        return false;
    if (v.landSafetyDistance_nm <= 0.0 || samePlace(p, v.departure.position) || samePlace(p, v.arrival.position))
        return true;
    return land.distanceToLand_nm(p, v.landSafetyDistance_nm + 1.0) > v.landSafetyDistance_nm;
}

/// True when some path joins the departure to the arrival.
bool connected(const RouteGraph& g)
{
    std::vector<char> seen(static_cast<size_t>(g.nodeCount()), 0);
    std::vector<int> stack{g.source()};
    seen[static_cast<size_t>(g.source())] = 1;
    while (!stack.empty()) {
        const int v = stack.back();
        stack.pop_back();
        if (v == g.target())
            return true;
        for (int e = g.outBegin(v); e < g.outEnd(v); ++e) {
            const int w = g.edge(e).to;
            if (!seen[static_cast<size_t>(w)]) {
                seen[static_cast<size_t>(w)] = 1;
                stack.push_back(w);
            }
        }
    }
    return false;
}

std::string latitudeText(double lat_deg) { return fixed(std::fabs(lat_deg), 1) + "°" + (lat_deg < 0.0 ? "S" : "N"); }

std::string longitudeText(double lon_deg)
{
    const double lon = normaliseLongitude(lon_deg);
    return fixed(std::fabs(lon), 1) + "°" + (lon < 0.0 ? "W" : "E");
}

/// The narrowest span running eastwards from west to east that holds every
/// longitude: the whole circle less the widest gap between neighbours. Min
/// and max would put closed legs either side of 180° (Tokyo → San
/// Francisco) on a span round the other side of the globe.
std::pair<double, double> eastwardSpan(std::vector<double> lons)
{
    for (double& l : lons)
        l = normaliseLongitude(l);
    std::sort(lons.begin(), lons.end());
    const size_t n = lons.size();
    double widest = lons.front() + 360.0 - lons.back(); // from the easternmost round to the westernmost
    size_t west = 0;
    for (size_t i = 1; i < n; ++i) {
        if (lons[i] - lons[i - 1] > widest) {
            widest = lons[i] - lons[i - 1];
            west = i;
        }
    }
    return {lons[west], lons[(west + n - 1) % n]};
}

/// Which hard limits are set, how many legs of the grid they close and
/// where: at all departure times considered, or only at some. A leg is
/// closed at a time when LegModel::limitsBroken holds at one of its sample
/// points, as in the solve; a time-dependent sea is checked every 3 h from
/// departure to the time limit, whenever the ship would get there, so the
/// report says where and when the limit can bind, not that a route met it.
std::vector<LimitReport> limitReports(const Voyage& v, const LegModel& legs, const RouteGraph& g, const Environment& env)
{
    std::vector<LimitReport> reports;
    if (!v.limits.any())
        return reports;
    const bool timeDependent = env.timeDependent();
    const double step_s = 3.0 * 3600.0;
    std::vector<double> times{0.0};
    if (timeDependent) {
        times.clear();
        for (double t = 0.0; t <= v.timeLimit_h * 3600.0 + 1e-6; t += step_s)
            times.push_back(t);
    }
    // Per limit, bit i of LegModel::limitsBroken.
    struct Closed {
        int always = 0;
        int sometimes = 0;
        int stageFrom = std::numeric_limits<int>::max();
        int stageTo = -1;
        double south = 90.0;
        double north = -90.0;
        std::vector<double> lons;
        double firstTime_s = std::numeric_limits<double>::infinity();
        double lastTime_s = -std::numeric_limits<double>::infinity();
    };
    Closed closed[2];
    bool waveHeightKnown = false;
    for (int e = 0; e < g.edgeCount(); ++e) {
        int brokenAlways = 3, brokenSometimes = 0;
        for (double t : times) {
            int broken = 0;
            for (const LegSample& s : g.geometry(e).samples) {
                const Conditions c = env.at(s.midpoint, t);
                waveHeightKnown = waveHeightKnown || !std::isnan(c.waveHeight_m);
                broken |= legs.limitsBroken(c);
            }
            brokenAlways &= broken;
            brokenSometimes |= broken;
            for (int i = 0; i < 2; ++i) {
                if ((broken >> i) & 1) {
                    closed[i].firstTime_s = std::min(closed[i].firstTime_s, t);
                    closed[i].lastTime_s = std::max(closed[i].lastTime_s, t);
                }
            }
        }
        if (brokenSometimes == 0)
            continue;
        const LegGeometry& geo = g.geometry(e);
        const LatLon mid = geodesicInterpolate(geo.from, geo.to, 0.5);
        const int stage = g.stageOf(g.edge(e).from);
        for (int i = 0; i < 2; ++i) {
            if (!((brokenSometimes >> i) & 1))
                continue;
            Closed& c = closed[i];
            c.sometimes += 1;
            c.always += (brokenAlways >> i) & 1;
            c.stageFrom = std::min(c.stageFrom, stage);
            c.stageTo = std::max(c.stageTo, stage + 1);
            c.south = std::min(c.south, mid.lat_deg);
            c.north = std::max(c.north, mid.lat_deg);
            c.lons.push_back(mid.lon_deg);
        }
    }

    const int stages = g.grid().stages();
    const double stage_nm = g.grid().greatCircleDistance_m() / kMetresPerNauticalMile / stages;
    auto report = [&](int i, const char* name, double value, const char* unit) {
        LimitReport r;
        r.limit = name;
        r.value = value;
        r.unit = unit;
        r.legs = g.edgeCount();
        r.stages = stages;
        if (timeDependent)
            r.checkStep_h = step_s / 3600.0;
        const Closed& c = closed[i];
        r.legsClosed = c.sometimes;
        r.legsClosedAlways = c.always;
        if (c.sometimes > 0) {
            r.stageFrom = c.stageFrom;
            r.stageTo = c.stageTo;
            r.distanceFrom_nm = c.stageFrom * stage_nm;
            r.distanceTo_nm = c.stageTo * stage_nm;
            r.southLat_deg = c.south;
            r.northLat_deg = c.north;
            std::tie(r.westLon_deg, r.eastLon_deg) = eastwardSpan(c.lons);
            if (timeDependent) {
                r.fromHours = c.firstTime_s / 3600.0;
                r.toHours = c.lastTime_s / 3600.0;
            }
        }
        return r;
    };
    if (v.limits.maxBeaufort)
        reports.push_back(report(0, "max_beaufort", *v.limits.maxBeaufort, "BN"));
    if (v.limits.maxWaveHeight_m) {
        reports.push_back(report(1, "max_wave_height_m", *v.limits.maxWaveHeight_m, "m"));
        reports.back().dataPresent = waveHeightKnown;
    }
    return reports;
}

/// The reports as the plan's notes: how many legs, between which stages,
/// where and (for a forecast) when.
std::vector<std::string> limitNotes(const std::vector<LimitReport>& reports, const Voyage& v, bool timeDependent)
{
    std::vector<std::string> notes;
    for (const LimitReport& r : reports) {
        const std::string edges = " of " + std::to_string(r.legs) + " legs of the grid";
        std::string note = "limit " + r.limit + " " + fixed(r.value, 1) + ": excludes " + std::to_string(r.legsClosed) + edges;
        if (timeDependent)
            note += " at some time within " + fixed(v.timeLimit_h, 0) + " h of departure (" +
                    std::to_string(r.legsClosedAlways) + " at every time)";
        if (r.legsClosed > 0) {
            note += ", between stages " + std::to_string(r.stageFrom) + " and " + std::to_string(r.stageTo) + " of " +
                    std::to_string(r.stages) + " (" + fixed(r.distanceFrom_nm, 0) + "–" + fixed(r.distanceTo_nm, 0) +
                    " nm from departure along the great circle); leg midpoints " + latitudeText(r.southLat_deg) + "–" +
                    latitudeText(r.northLat_deg) + ", " + longitudeText(r.westLon_deg) + "–" +
                    longitudeText(r.eastLon_deg);
            if (timeDependent)
                note += "; closed from " + fixed(r.fromHours, 0) + " h to " + fixed(r.toHours, 0) +
                        " h after departure (checked every " + fixed(r.checkStep_h, 0) + " h)";
        }
        notes.push_back(note);
        if (!r.dataPresent)
            notes.push_back("limit " + r.limit + " is set but the environment gives no wave height: it excludes nothing");
    }
    return notes;
}

/// The forecast files' settings as GriddedEnvironment takes them: file
/// names relative to the voyage file's folder, the voyage's departure.
GriddedEnvironmentOptions griddedOptions(const ForecastFilesSettings& f, const Voyage& v)
{
    GriddedEnvironmentOptions options;
    for (const std::string& name : f.files) {
        std::filesystem::path path(name);
        if (path.is_relative() && !v.baseDirectory.empty())
            path = std::filesystem::path(v.baseDirectory) / path;
        options.files.push_back(path.lexically_normal().string());
    }
    options.variables = f.variables;
    options.bnFrom = f.bnFrom;
    options.beaufortScale = f.beaufortScale;
    options.outsideForecast = f.outsideForecast;
    if (v.departureTime)
        options.departureTime_utc = v.departureTime->wholeSeconds();
    return options;
}

} // namespace

const StrategyResult* Plan::find(Strategy strategy) const
{
    for (const auto& r : results)
        if (r.importedName.empty() && r.strategy == strategy)
            return &r;
    return nullptr;
}

const StrategyResult* Plan::find(const std::string& name) const
{
    for (const auto& r : results)
        if (r.name() == name)
            return &r;
    return nullptr;
}

EnvironmentPtr makeEnvironment(const Voyage& v)
{
    struct Make {
        const Voyage& voyage;
        EnvironmentPtr operator()(const CalmSettings&) const { return std::make_shared<CalmEnvironment>(); }
        EnvironmentPtr operator()(const PaperFieldSettings& p) const
        {
            PaperEnvironment::Settings s;
            s.anglesInRadians = p.bnAngleUnit == AngleUnit::Radians;
            s.currentSpeed_mps = p.currentSpeed_mps;
            s.centreLat_deg = p.gyreCentreLat_deg;
            s.centreLon_deg = p.gyreCentreLon_deg;
            s.semiAxisLon_deg = p.gyreSemiAxisLon_deg;
            s.semiAxisLat_deg = p.gyreSemiAxisLat_deg;
            return std::make_shared<PaperEnvironment>(s);
        }
        EnvironmentPtr operator()(const ForecastFilesSettings& f) const
        {
            return std::make_shared<GriddedEnvironment>(griddedOptions(f, voyage));
        }
    };
    return std::visit(Make{v}, v.environment.field);
}

Planner::Planner(Voyage voyage) : Planner(voyage, makeEnvironment(voyage)) {}

Planner::Planner(Voyage voyage, EnvironmentPtr environment)
    : voyage_(std::move(voyage)), environment_(std::move(environment))
{
    const LandMaskPtr land = landFor(voyage_);
    std::function<bool(const LatLon&)> usable;
    if (land) {
        requirePortAtSea(*land, voyage_.departure, "departure");
        requirePortAtSea(*land, voyage_.arrival, "arrival");
        usable = [&](const LatLon& p) { return nodeAtSea(*land, voyage_, p); };
    }
    grid_ = std::make_shared<RouteGrid>(voyage_.departure.position, voyage_.arrival.position, voyage_.grid, usable);
    if (const auto* gridded = dynamic_cast<const GriddedEnvironment*>(environment_.get())) {
        // The data must hold every node a route may pass and the whole time
        // window, or legs would silently meet NaN and look unusable. Nodes on
        // land are left out: a regional sea model need not reach inland.
        std::vector<LatLon> corridor;
        for (int k = 0; k <= grid_->stages(); ++k)
            for (int i = grid_->minLateral(k); i <= grid_->maxLateral(k); ++i)
                if (grid_->usable(k, i))
                    corridor.push_back(grid_->node(k, i));
        gridded->requireCoverage(corridor, 0.0, voyage_.timeLimit_h * 3600.0);
    }
}

Plan Planner::run(const ProgressCallback& progress) const
{
    Plan plan;
    plan.voyage = voyage_;
    plan.greatCircle = grid_->greatCircle();
    plan.environmentDescription = environment_->describe();
    plan.sources = environment_->sources();
    plan.notes = environment_->notes();

    const LegModel legs(voyage_.legModelSettings(), environment_);
    const LandMaskPtr land = landFor(voyage_);
    // Building a large grid's legs (geodesics, land checks) takes a while:
    // ask every few hundred legs whether to go on.
    bool stopped = false;
    long legsSeen = 0;
    const std::function<bool(const LatLon&, const LatLon&)> atSea = [&](const LatLon& a, const LatLon& b) {
        if (!stopped && progress && (++legsSeen & 255) == 0 && !progress(0.0, "building the grid"))
            stopped = true;
        if (stopped)
            return false;
        return !land || legAtSea(*land, voyage_, a, b);
    };
    const RouteGraph full(*grid_, voyage_.environment.samplesPerLeg, false, atSea);
    const RouteGraph centre(*grid_, voyage_.environment.samplesPerLeg, true, atSea);
    if (stopped) {
        plan.cancelled = true;
        return plan;
    }
    const bool fullOpen = connected(full);
    const bool centreOpen = connected(centre);
    const std::string safety =
        voyage_.landSafetyDistance_nm > 0.0 ? " keeping " + fixed(voyage_.landSafetyDistance_nm, 1) + " nm off the coast" : "";
    const std::string noSeaRoute =
        "no sea route within ±" + fixed(voyage_.grid.lateralNodes * voyage_.grid.lateralSpacing_nm, 0) +
        " nm of the great circle" + safety + "; widen grid.lateral_nodes or grid.lateral_spacing_nm";
    const std::string greatCircleBlocked = "the great circle crosses land" + safety + " (" +
                                           (land ? land->sourceName() : std::string()) + ")";
    if (land) {
        int landNodes = 0;
        for (int k = 0; k <= grid_->stages(); ++k)
            for (int i = grid_->minLateral(k); i <= grid_->maxLateral(k); ++i)
                landNodes += grid_->usable(k, i) ? 0 : 1;
        plan.notes.push_back("land: " + land->sourceName() + "; " + std::to_string(landNodes) + " of " +
                             std::to_string(grid_->nodeCount()) + " grid nodes on land or within the safety distance" +
                             (fullOpen && !centreOpen ? "; the great circle crosses land" : ""));
    }
    plan.limits = limitReports(voyage_, legs, full, *environment_);
    for (auto& note : limitNotes(plan.limits, voyage_, environment_->timeDependent()))
        plan.notes.push_back(note);

    std::vector<Strategy> requested = voyage_.strategies.empty() ? allStrategies() : voyage_.strategies;
    // The great circle at fixed rpm is always solved: it is the reference
    // of relative fuel. Each strategy is an independent exact solve, so
    // variable-rpm (the largest) runs on its own thread beside the others.
    std::vector<Strategy> order;
    for (Strategy s : {Strategy::GreatCircleFixedRpm, Strategy::GreatCircleFixedSpeed, Strategy::FixedRpm,
                       Strategy::FixedSpeed, Strategy::VariableRpm})
        if (s == Strategy::GreatCircleFixedRpm || std::find(requested.begin(), requested.end(), s) != requested.end())
            order.push_back(s);

    const int hardware = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1U, 8U));
    const bool parallel = hardware > 1 && order.size() > 1 && order.back() == Strategy::VariableRpm;
    std::mutex progressMutex;
    std::vector<double> fractions(order.size(), 0.0);
    std::atomic<bool> cancelled{false};
    std::vector<StrategyResult> solved(order.size());
    std::vector<SolvedPath> paths(order.size());
    std::exception_ptr failure;
    auto solveOne = [&](size_t i, int threads) {
        StrategyContext ctx;
        ctx.settings = voyage_.strategySettings();
        ctx.legs = &legs;
        ctx.routeGraph = &full;
        ctx.greatCircleGraph = &centre;
        ctx.threads = threads;
        const Strategy strategy = order[i];
        const std::string name(strategyName(strategy));
        if (!fullOpen || (isGreatCircle(strategy) && !centreOpen)) {
            solved[i].strategy = strategy;
            solved[i].infeasibleReason = !fullOpen ? noSeaRoute : greatCircleBlocked;
            return;
        }
        ctx.progress = [&, i](double f) {
            if (cancelled.load())
                return false;
            if (!progress)
                return true;
            std::lock_guard<std::mutex> lock(progressMutex);
            fractions[i] = f;
            double total = 0.0;
            for (double x : fractions)
                total += x;
            const bool go = progress(total / static_cast<double>(order.size()), name);
            if (!go)
                cancelled.store(true);
            return go;
        };
        try {
            solved[i] = solveStrategy(strategy, ctx, nullptr, &paths[i]);
            std::lock_guard<std::mutex> lock(progressMutex);
            fractions[i] = 1.0;
        } catch (const SolveCancelled&) {
            cancelled.store(true);
        } catch (...) {
            std::lock_guard<std::mutex> lock(progressMutex);
            failure = std::current_exception();
            cancelled.store(true);
        }
    };
    if (parallel) {
        // The big solve's table is spread over the cores too: on a forecast
        // it is most of variable-rpm's time, and the others are small.
        std::thread big(solveOne, order.size() - 1, hardware);
        for (size_t i = 0; i + 1 < order.size() && !cancelled.load(); ++i)
            solveOne(i, 1);
        big.join();
    } else {
        for (size_t i = 0; i < order.size() && !cancelled.load(); ++i)
            solveOne(i, hardware);
    }
    if (failure)
        std::rethrow_exception(failure);
    if (cancelled.load()) {
        plan.cancelled = true;
        return plan;
    }
    // One rpm for every leg is one of variable-rpm's choices: with a
    // non-zero optimality gap it could still come out worse; never report that.
    auto at = [&](Strategy strategy) -> StrategyResult* {
        for (auto& r : solved)
            if (r.strategy == strategy)
                return &r;
        return nullptr;
    };
    if (StrategyResult* vr = at(Strategy::VariableRpm); vr) {
        const StrategyResult* fr = at(Strategy::FixedRpm);
        if (fr && fr->feasible && (!vr->feasible || fr->fuel_t < vr->fuel_t)) {
            const double bound = vr->lowerBoundFuel_t;
            const long long expanded = vr->expandedNodes;
            const double ms = vr->solve_ms;
            *vr = *fr;
            vr->strategy = Strategy::VariableRpm;
            vr->rpm = kNaN;
            vr->expandedNodes = expanded;
            vr->solve_ms = ms;
            if (std::isfinite(bound))
                vr->lowerBoundFuel_t = std::min(bound, vr->fuel_t);
            vr->gap_pct = 100.0 * (vr->fuel_t - vr->lowerBoundFuel_t) / vr->fuel_t;
        }
    }
    const StrategyResult* reference = nullptr;
    for (const auto& r : solved)
        if (r.strategy == Strategy::GreatCircleFixedRpm && r.feasible)
            reference = &r;
    for (Strategy strategy : requested) {
        for (auto& r : solved) {
            if (r.strategy != strategy)
                continue;
            if (reference && r.feasible)
                r.relativeFuel_pct = 100.0 * r.fuel_t / reference->fuel_t;
            plan.results.push_back(r);
        }
    }
    if (!reference)
        plan.notes.push_back("great-circle-fixed-rpm is infeasible, so relative fuel is not reported");
    if (progress)
        progress(1.0, "done");
    return plan;
}

} // namespace passage::core

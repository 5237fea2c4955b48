#include "plan/PreparedPassage.h"
#include "plan/WorkLimit.h"

#include "plan/DerivedResults.h"

#include "plan/BaseRoute.h"

#include "environment/GriddedEnvironment.h"
#include "environment/PaperEnvironment.h"
#include "geo/Geodesy.h"
#include "plan/LimitReports.h"
#include "plan/Refinement.h"
#include "plan/StrategyRuns.h"
#include "ship/FittedRangeCheck.h"
#include "sailing/LegModel.h"
#include "util/Error.h"
#include "util/NumberFormat.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include <nlohmann/json.hpp>

namespace passage::core {
namespace {

/// A closed canal or strait is noted when the base route passes within this.
constexpr double kClosureNoteRadius_nm = 600.0;

/// The part of a refined solve's progress the coarse solves take.
constexpr double kCoarseShareOfRefinedSolve = 0.25;

/// Land polygons are read once per file per process: the window plans again
/// on every change, and reading and indexing the 1:50m coast takes longer
/// than a whole static solve. A failed read is not cached, so a file fixed
/// on disk is read again.
LandMaskPtr landFor(const Voyage& v)
{
    const std::string path = landPathOf(v);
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

/// Nodes of the grid's full width that a route may not use: on land, too
/// near the coast, or cut off from the base route by land (a corridor's
/// reach ends at the first such node).
int landNodeCount(const RouteGrid& grid)
{
    int count = 0;
    for (int k = 0; k <= grid.stages(); ++k) {
        const int fullWidth = (k == 0 || k == grid.stages()) ? 1 : grid.nodesPerStage();
        int usable = 0;
        for (int i = grid.minLateral(k); i <= grid.maxLateral(k); ++i)
            usable += grid.usable(k, i) ? 1 : 0;
        count += fullWidth - usable;
    }
    return count;
}

/// The stage reading (the paper's) is defined on the great circle's grid
/// as solved once: there a route costs the same however its legs are split.
/// On a route round land, or with refinement's corridors, it reads each
/// grid leg at its midpoint as before, and the plan says so.
std::optional<std::string> stageReadingNote(const Voyage& voyage, bool baseIsGreatCircle)
{
    if (voyage.environment.sampling != SeaReading::Stage || (baseIsGreatCircle && voyage.refinement.maxRounds == 0))
        return std::nullopt;
    return std::string("environment.sampling \"stage\" is defined on the great circle's grid without refinement; ") +
           (baseIsGreatCircle ? "refined legs" : "the legs of this route round land") +
           " are read once each at their midpoint, so their cost depends on how they are split; \"distance\" reads "
           "the sea along the way";
}

} // namespace

EnvironmentPtr environmentAtDeparture(const EnvironmentPtr& environment, UtcSeconds departure_utc)
{
    return environment->atDeparture(departure_utc);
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

std::string landPathOf(const Voyage& v)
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

PreparedPassagePtr PreparedPassage::prepare(const Voyage& voyage, const ProgressCallback& progress)
{
    if (progress && !progress(0.0, "reading the environment"))
        return nullptr;
    return prepare(voyage, makeEnvironment(voyage), progress);
}

PreparedPassagePtr PreparedPassage::prepare(const Voyage& voyage, EnvironmentPtr environment,
                                            const ProgressCallback& progress)
{
    std::shared_ptr<PreparedPassage> passage(new PreparedPassage);
    passage->voyage_ = voyage;
    passage->environment_ = std::move(environment);
    if (!passage->build(progress))
        return nullptr;
    return passage;
}

bool PreparedPassage::build(const ProgressCallback& progress)
{
    const LandMaskPtr shippedLand = landFor(voyage_);
    std::function<bool(const LatLon&)> usable;
    if (shippedLand) {
        if (progress && !progress(0.0, "finding the sea route"))
            return false;
        sea_ = std::make_shared<const VoyageSea>(prepareVoyageSea(voyage_, shippedLand));
        land_ = sea_->land;
        seaNotes_ = moveEndsToSea(voyage_, *sea_);
        base_ = planBaseRoute(voyage_, *sea_);
        usable = [this](const LatLon& p) { return nodeAtSea(*land_, voyage_, p); };
    } else {
        base_ = greatCircleBase(voyage_);
    }
    requireWorkWithinLimit(voyage_, base_.distance_nm);
    if (const auto note = stageReadingNote(voyage_, base_.isGreatCircle))
        seaNotes_.push_back(*note);
    if (base_.isGreatCircle) {
        grid_ = std::make_shared<RouteGrid>(voyage_.departure.position, voyage_.arrival.position, voyage_.grid, usable);
    } else {
        const RouteGrid::SegmentCheck atSea = [this](const LatLon& a, const LatLon& b) {
            return !land_ || legAtSea(*land_, voyage_, a, b);
        };
        grid_ = std::make_shared<RouteGrid>(base_.line, voyage_.grid, usable, atSea);
    }
    // The data must hold every node a route may pass and the whole time
    // window, or legs would silently meet NaN and look unusable.
    coverageNotes_ = requireEnvironmentCovers(voyage_.timeLimit_h);
    bool stopped = false;
    full_ = buildGraph(false, progress, stopped);
    centre_ = buildGraph(true, progress, stopped);
    if (stopped)
        return false;
    fullOpen_ = connected(*full_);
    centreOpen_ = connected(*centre_);
    return true;
}

/// Building a large grid's legs (geodesics, land checks) takes a while: it
/// asks every few hundred legs whether to go on.
std::shared_ptr<const RouteGraph> PreparedPassage::buildGraph(bool centreOnly, const ProgressCallback& progress,
                                                              bool& stopped) const
{
    long legsSeen = 0;
    const std::function<bool(const LatLon&, const LatLon&)> atSea = [&](const LatLon& a, const LatLon& b) {
        if (!stopped && progress && (++legsSeen & 255) == 0 && !progress(0.0, "building the grid"))
            stopped = true;
        if (stopped)
            return false;
        return !land_ || legAtSea(*land_, voyage_, a, b);
    };
    return std::make_shared<const RouteGraph>(*grid_, voyage_.environment.seaSampling(), centreOnly, atSea);
}

std::vector<std::string> PreparedPassage::requireEnvironmentCovers(double timeLimit_h) const
{
    return environment_->requireCoverage(seaCorridor(*grid_), 0.0, timeLimit_h * 3600.0);
}

PreparedPassagePtr PreparedPassage::withDepartureTime(UtcSeconds departure_utc) const
{
    std::shared_ptr<PreparedPassage> passage(new PreparedPassage(*this));
    passage->voyage_.departureTime = UtcTime::fromEpochSeconds(static_cast<double>(departure_utc));
    passage->environment_ = environmentAtDeparture(environment_, departure_utc);
    passage->coverageNotes_ = passage->requireEnvironmentCovers(voyage_.timeLimit_h);
    return passage;
}

bool PreparedPassage::preparedAlike(const Voyage& voyage) const
{
    // Both must give a departure, or both none: without one a forecast
    // chooses its own.
    const bool departuresGiven = voyage.departureTime.has_value() && voyage_.departureTime.has_value();
    auto withoutSolveSettings = [departuresGiven](const Voyage& v) {
        nlohmann::json j = voyageToJson(v);
        j.erase("time_limit_h");
        j.erase("strategies");
        if (departuresGiven)
            j.erase("departure_time");
        return j;
    };
    return voyage.baseDirectory == voyage_.baseDirectory && withoutSolveSettings(voyage) == withoutSolveSettings(voyage_);
}

PreparedPassagePtr PreparedPassage::reuseOrPrepare(const Voyage& voyage, const PreparedPassagePtr& previous,
                                                   const ProgressCallback& progress)
{
    if (!previous || !previous->preparedAlike(voyage))
        return prepare(voyage, progress);
    if (voyage.departureTime == previous->voyage_.departureTime)
        return previous;
    return previous->withDepartureTime(voyage.departureTime->wholeSeconds());
}

std::vector<std::string> PreparedPassage::notesBeforeSolving(const std::vector<std::string>& coverageNotes) const
{
    std::vector<std::string> notes = environment_->notes();
    notes.insert(notes.end(), coverageNotes.begin(), coverageNotes.end());
    for (auto& note : extrapolationNotes(voyage_.ship, shipDuty(voyage_)))
        notes.push_back(note);
    notes.insert(notes.end(), seaNotes_.begin(), seaNotes_.end());
    if (sea_)
        for (std::string& n : closuresNear(*sea_, grid_->centreLine(), kClosureNoteRadius_nm))
            notes.push_back(std::move(n));
    notes.push_back(baseRouteNote());
    if (land_)
        notes.push_back("land: " + land_->sourceName() + "; " + std::to_string(landNodeCount(*grid_)) + " of " +
                        std::to_string(grid_->nodeCount()) + " grid nodes on land, within " +
                        fixedText(voyage_.landSafetyDistance_nm, 1) + " nm of the coast or behind land" +
                        (fullOpen_ && !centreOpen_ ? "; the great circle crosses land" : ""));
    return notes;
}

std::string PreparedPassage::baseRouteNote() const
{
    const ResolvedGrid& g = grid_->shape();
    std::string note = std::string("base route: ") +
                       (base_.isGreatCircle ? "the great circle, " : "the shortest sea route, ") +
                       fixedText(base_.distance_nm, 0) + " nm";
    for (const std::string& n : base_.notes)
        note += "; " + n;
    note += "; grid of " + std::to_string(grid_->stages()) + " stages, " + std::to_string(g.lateralNodes) +
            " nodes a side " + fixedText(g.lateralSpacing_nm, 1) + " nm apart";
    return note;
}

std::string PreparedPassage::unreachableReason(Strategy strategy) const
{
    const std::string safety = voyage_.landSafetyDistance_nm > 0.0
                                   ? " keeping " + fixedText(voyage_.landSafetyDistance_nm, 1) + " nm off the coast"
                                   : "";
    if (!fullOpen_)
        return "no sea route within ±" + fixedText(grid_->shape().lateralNodes * grid_->shape().lateralSpacing_nm, 0) +
               " nm of the " + (base_.isGreatCircle ? "great circle" : "base route") + safety +
               "; widen grid.lateral_nodes or grid.lateral_spacing_nm";
    if (isGreatCircle(strategy) && !centreOpen_)
        return std::string(base_.isGreatCircle ? "the great circle" : "the base route") + " crosses land" + safety + " (" + (land_ ? land_->sourceName() : std::string()) + ")";
    return {};
}

RefinementContext PreparedPassage::refinementContext(const Voyage& voyage, const StrategyContext& coarse) const
{
    RefinementContext c;
    c.voyage = &voyage;
    c.land = land_;
    c.environment = environment_;
    const BaseLine& line = base_.line;
    for (size_t i = 0; i < line.points.size(); ++i)
        if (i == 0 || i + 1 == line.points.size() || (!line.pinned.empty() && line.pinned[i]))
            c.pinned.push_back(line.points[i]);
    c.coarseShape = grid_->shape();
    c.solve = coarse;
    c.solve.threads = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1U, 8U));
    return c;
}

Plan PreparedPassage::solve(const ProgressCallback& progress) const
{
    return solve(voyage_.strategies, voyage_.timeLimit_h, progress);
}

Plan PreparedPassage::solve(const std::vector<Strategy>& strategies, double timeLimit_h,
                            const ProgressCallback& progress) const
{
    const std::vector<std::string> coverageNotes =
        timeLimit_h != voyage_.timeLimit_h ? requireEnvironmentCovers(timeLimit_h) : coverageNotes_;
    Plan plan;
    plan.voyage = voyage_;
    plan.voyage.strategies = strategies;
    plan.voyage.timeLimit_h = timeLimit_h;
    plan.baseRoute = grid_->centreLine();
    plan.baseRouteIsGreatCircle = base_.isGreatCircle;
    if (sea_) {
        // The canals and closed areas near the route, for the map and the
        // JSON (a Pacific voyage has none to draw); the base route's canals
        // always.
        for (PlanCanal c : sea_->canals) {
            c.used = std::find(base_.canals.begin(), base_.canals.end(), c.id) != base_.canals.end();
            if (c.used || nearRoute(c.path, plan.baseRoute, kClosureNoteRadius_nm))
                plan.canals.push_back(std::move(c));
        }
        for (const PlanArea& a : sea_->closedAreas)
            if (!a.rings.empty() && nearRoute(a.rings.front(), plan.baseRoute, kClosureNoteRadius_nm))
                plan.closedAreas.push_back(a);
    }
    plan.environmentDescription = environment_->describe();
    plan.sources = environment_->sources();
    plan.notes = notesBeforeSolving(coverageNotes);
    // The plan shares the graph it was solved on, and with it the grid the
    // graph points into.
    plan.graph = std::shared_ptr<const RouteGraph>(full_.get(), [graph = full_, grid = grid_](const RouteGraph*) {});

    const LegModel legs(plan.voyage.legModelSettings(), environment_);
    plan.limits = limitReports(plan.voyage, legs, *full_, *environment_);
    for (auto& note : limitNotes(plan.limits, plan.voyage, environment_->timeDependent()))
        plan.notes.push_back(note);

    const std::vector<Strategy> requested = strategies.empty() ? allStrategies() : strategies;
    const std::vector<Strategy> order = solveOrder(requested);
    std::vector<std::string> unreachable;
    for (Strategy strategy : order)
        unreachable.push_back(unreachableReason(strategy));
    StrategyContext context;
    context.settings = plan.voyage.strategySettings();
    context.legs = &legs;
    context.routeGraph = full_.get();
    context.greatCircleGraph = centre_.get();
    // With refinement the coarse solves are the first quarter of the work.
    const bool refine = plan.voyage.refinement.enabled();
    const double coarseShare = refine ? kCoarseShareOfRefinedSolve : 1.0;
    ProgressCallback coarseProgress = progress;
    if (progress && refine)
        coarseProgress = [&](double f, const std::string& what) { return progress(f * coarseShare, what); };
    std::optional<std::vector<StrategyResult>> solved = solveStrategies(order, unreachable, context, coarseProgress);
    if (!solved || (refine && !refineResults(*solved, refinementContext(plan.voyage, context), progress, coarseShare,
                                             plan.refinements))) {
        plan.cancelled = true;
        return plan;
    }
    keepVariableRpmNoWorseThanFixedRpm(*solved);
    for (StrategyResult& r : *solved)
        r.onBaseRoute = isGreatCircle(r.strategy) && !base_.isGreatCircle;
    addRequestedResults(plan, std::move(*solved), requested);
    if (progress)
        progress(1.0, "done");
    return plan;
}

} // namespace passage::core

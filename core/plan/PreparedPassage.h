#pragma once

#include "environment/Environment.h"
#include "environment/GriddedEnvironment.h"
#include "util/UtcTime.h"
#include "grid/RouteGrid.h"
#include "land/LandMask.h"
#include "plan/BaseRoute.h"
#include "plan/Plan.h"
#include "search/RouteGraph.h"
#include "strategy/StrategySolver.h"
#include "voyage/Voyage.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace passage::core {

struct RefinementContext;

/// Everything built from a voyage before any strategy is solved: the
/// environment, the land mask, the grid, the two route graphs (the full
/// grid, and the great circle alone) with their land-checked leg geometry,
/// whether each joins departure to arrival, and the land note. Immutable and
/// shared: `plan`, `sweep`, the window and the worker solve from one
/// passage as often as they like, from any thread.
///
/// The graphs cache leg geometry only (positions, distances, courses of the
/// sample points), which depends on the grid, the land and samples_per_leg;
/// the costs, which depend on the departure time, the time limit and the
/// sea, are computed by each solve. So a new departure time reuses the grid
/// and the graphs, and a new time limit or strategy set reuses everything.
class PreparedPassage {
public:
    /// Builds the voyage's environment (makeEnvironment), then the rest, with
    /// progress: fraction 0 throughout, "reading the environment" then
    /// "building the grid"; a callback returning false stops the build and
    /// the result is null. Throws InputError for a bad input (a port on
    /// land, a forecast that does not cover the corridor or the time window).
    static std::shared_ptr<const PreparedPassage> prepare(const Voyage& voyage,
                                                          const ProgressCallback& progress = nullptr);
    /// The same over a given environment (tests, benchmarks, a sweep that
    /// read its files once).
    static std::shared_ptr<const PreparedPassage> prepare(const Voyage& voyage, EnvironmentPtr environment,
                                                          const ProgressCallback& progress = nullptr);

    /// The same passage departing at another time: grid and graphs are
    /// shared, a forecast is seen from the new departure without reading its
    /// files again. Throws InputError when the forecast does not cover the
    /// voyage's time window from that departure.
    std::shared_ptr<const PreparedPassage> withDepartureTime(UtcSeconds departure_utc) const;

    /// The passage for `voyage`, reusing `previous` when the two differ at
    /// most in departure time, time limit and strategies (previous seen from
    /// the new departure), else prepared anew as prepare() does, null when
    /// cancelled. Solve it with the voyage's strategies and time limit.
    static std::shared_ptr<const PreparedPassage> reuseOrPrepare(const Voyage& voyage,
                                                                 const std::shared_ptr<const PreparedPassage>& previous,
                                                                 const ProgressCallback& progress = nullptr);
    /// True when `voyage` differs from this passage's voyage at most in
    /// departure time, time limit and strategies.
    bool preparedAlike(const Voyage& voyage) const;

    /// Solves `strategies` (all five when empty) within `timeLimit_h`. The
    /// plan's voyage is this passage's with those two replaced. Throws
    /// InputError for inputs found bad only now (a time limit the forecast
    /// does not cover); infeasibility is reported in the results, and a
    /// progress callback returning false gives a plan marked cancelled.
    Plan solve(const std::vector<Strategy>& strategies, double timeLimit_h,
               const ProgressCallback& progress = nullptr) const;
    /// solve() with the voyage's own strategies and time limit.
    Plan solve(const ProgressCallback& progress = nullptr) const;

    const Voyage& voyage() const { return voyage_; }
    const EnvironmentPtr& environment() const { return environment_; }
    const std::shared_ptr<const RouteGrid>& grid() const { return grid_; }
    const RouteGraph& routeGraph() const { return *full_; }
    const RouteGraph& greatCircleGraph() const { return *centre_; }
    /// Null when the voyage plans without land (land: "none"): the shipped
    /// land with the voyage's open canals cut and closed areas added.
    const LandMaskPtr& land() const { return land_; }
    const BaseRoute& baseRoute() const { return base_; }

private:
    PreparedPassage() = default;
    /// Builds grid and graphs; false when the progress callback stopped it.
    bool build(const ProgressCallback& progress);
    std::shared_ptr<const RouteGraph> buildGraph(bool centreOnly, const ProgressCallback& progress, bool& stopped) const;
    /// Throws InputError unless the environment holds every corridor node over
    /// the time limit; returns what the check notes (a forecast held outside
    /// its valid times).
    std::vector<std::string> requireEnvironmentCovers(double timeLimit_h) const;
    /// Notes a plan carries before its results: the environment's, its
    /// coverage's, the land's.
    std::vector<std::string> notesBeforeSolving(const std::vector<std::string>& coverageNotes) const;
    /// Why a strategy cannot be solved on these graphs, empty when it can.
    std::string unreachableReason(Strategy strategy) const;
    /// What refining this passage's results needs: the voyage solved, its
    /// land, base-line pins and grid shape, the coarse solve's context.
    RefinementContext refinementContext(const Voyage& voyage, const StrategyContext& coarse) const;
    /// "base route: the shortest sea route, 10 234 nm; ...; grid of ..."
    std::string baseRouteNote() const;

    Voyage voyage_;
    EnvironmentPtr environment_;
    /// The voyage's sea: land with canals cut and closures added (land_ is
    /// its land), the sea graph; null without land.
    std::shared_ptr<const VoyageSea> sea_;
    LandMaskPtr land_;
    BaseRoute base_;
    std::vector<std::string> seaNotes_; ///< ends moved to the sea
    std::shared_ptr<const RouteGrid> grid_;
    std::shared_ptr<const RouteGraph> full_;
    std::shared_ptr<const RouteGraph> centre_;
    bool fullOpen_ = false;
    bool centreOpen_ = false;
    std::vector<std::string> coverageNotes_; ///< of the voyage's own time limit
};

using PreparedPassagePtr = std::shared_ptr<const PreparedPassage>;

/// The environment a voyage asks for (paper analytic field, calm, files).
EnvironmentPtr makeEnvironment(const Voyage& voyage);

/// The land file a voyage names, resolved against its folder; empty for none.
std::string landPathOf(const Voyage& voyage);

/// The forecast files' settings as GriddedEnvironment takes them: file names
/// relative to the voyage file's folder, the voyage's departure.
GriddedEnvironmentOptions griddedOptions(const ForecastFilesSettings& files, const Voyage& voyage);

/// The environment seen from another departure time, without reading its
/// files again; a field that does not change with time is the same at every
/// departure.
EnvironmentPtr environmentAtDeparture(const EnvironmentPtr& environment, UtcSeconds departure_utc);

} // namespace passage::core

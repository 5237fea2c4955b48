#pragma once

#include "environment/Environment.h"
#include "grid/RouteGrid.h"
#include "plan/Plan.h"
#include "voyage/Voyage.h"

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace passage::core {

/// Progress of a solve: fraction in [0, 1] and what is being done. Return
/// false to cancel; the solve then stops at its next check (well under 0.1 s).
using ProgressCallback = std::function<bool(double fraction, const std::string& what)>;

/// Everything a run produced. Writers and map layers read this, never
/// recompute it.
struct Plan {
    Voyage voyage;
    std::vector<StrategyResult> results;
    std::vector<LatLon> greatCircle;        ///< stage points of the great circle
    std::string environmentDescription;
    std::vector<DataSource> sources;
    std::vector<std::string> notes;
    std::vector<LimitReport> limits; ///< one per limit the voyage sets, in the order of SeaLimits
    bool cancelled = false;

    const StrategyResult* find(Strategy strategy) const;
    /// By the name written to files: "fixed-rpm", or an imported route's name.
    const StrategyResult* find(const std::string& name) const;
};

/// Builds the pieces of a voyage once (environment, grid) and solves the
/// requested strategies. Immutable after construction; run() may be called
/// from a worker thread.
class Planner {
public:
    explicit Planner(Voyage voyage);
    /// For tests and benchmarks: plan over a given environment.
    Planner(Voyage voyage, EnvironmentPtr environment);

    const Voyage& voyage() const { return voyage_; }
    const EnvironmentPtr& environment() const { return environment_; }
    const RouteGrid& grid() const { return *grid_; }

    /// Solves voyage().strategies (all five when empty). Throws InputError
    /// for inputs found bad only while solving; infeasibility is reported in
    /// the results, not thrown.
    Plan run(const ProgressCallback& progress = nullptr) const;

private:
    Voyage voyage_;
    EnvironmentPtr environment_;
    std::shared_ptr<const RouteGrid> grid_;
};

/// The environment a voyage asks for (paper analytic field, calm, files).
EnvironmentPtr makeEnvironment(const Voyage& voyage);

} // namespace passage::core

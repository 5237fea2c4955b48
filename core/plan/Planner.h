#pragma once

#include "environment/Environment.h"
#include "grid/RouteGrid.h"
#include "plan/Plan.h"
#include "plan/PreparedPassage.h"
#include "voyage/Voyage.h"

#include <memory>

namespace passage::core {

/// A voyage planned as it says: its passage prepared once (PreparedPassage)
/// and solved for the voyage's own strategies and time limit. Immutable;
/// run() may be called from a worker thread. To solve one passage for
/// other departures, time limits or strategies, use the PreparedPassage.
class Planner {
public:
    /// Prepares the passage; throws InputError for a bad input.
    explicit Planner(Voyage voyage);
    /// For tests and benchmarks: plan over a given environment.
    Planner(Voyage voyage, EnvironmentPtr environment);
    /// Over a passage prepared elsewhere (with progress and cancel). Not null.
    explicit Planner(PreparedPassagePtr passage);

    const Voyage& voyage() const { return passage_->voyage(); }
    const EnvironmentPtr& environment() const { return passage_->environment(); }
    const RouteGrid& grid() const { return *passage_->grid(); }
    const PreparedPassagePtr& passage() const { return passage_; }

    /// Solves voyage().strategies (all five when empty) within its time
    /// limit. Throws InputError for inputs found bad only while solving;
    /// infeasibility is reported in the results, not thrown.
    Plan run(const ProgressCallback& progress = nullptr) const { return passage_->solve(progress); }

private:
    PreparedPassagePtr passage_;
};

} // namespace passage::core

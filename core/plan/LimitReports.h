#pragma once

#include "environment/Environment.h"
#include "plan/Plan.h"
#include "search/RouteGraph.h"
#include "sailing/LegModel.h"
#include "voyage/Voyage.h"

#include <string>
#include <vector>

namespace passage::core {

/// Which hard limits are set, how many legs of the grid they close and
/// where: at all departure times considered, or only at some. A leg is
/// closed at a time when LegModel::limitsBroken holds at one of its sample
/// points, as in the solve; a time-dependent sea is checked every 3 h from
/// departure to the time limit, whenever the ship would get there, so the
/// report says where and when the limit can bind, not that a route met it.
std::vector<LimitReport> limitReports(const Voyage& voyage, const LegModel& legs, const RouteGraph& graph,
                                        const Environment& environment);

/// The reports as the plan's notes: how many legs, between which stages,
/// where and (for a forecast) when.
std::vector<std::string> limitNotes(const std::vector<LimitReport>& reports, const Voyage& voyage, bool timeDependent);

} // namespace passage::core

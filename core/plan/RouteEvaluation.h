#pragma once

#include "environment/Environment.h"
#include "geo/LatLon.h"
#include "plan/Plan.h"
#include "voyage/Voyage.h"

#include <string>
#include <vector>

namespace passage::core {

/// Sails a route planned elsewhere through the voyage's ship and sea. The
/// track replaces the voyage's departure, arrival and grid: it becomes a
/// one-line grid (RouteGrid(track)) whose chain graph is the only path.
///
/// `strategy` is VariableRpm (least fuel along the track within the
/// voyage's time limit), FixedRpm or FixedSpeed (the voyage's single
/// rpm or speed, sailed as told with no time limit). The result's
/// `strategy` is the one asked for; callers may rename it. Throws InputError
/// for a track with fewer than two points or a great-circle strategy.
StrategyResult evaluateRoute(const Voyage& voyage, const std::vector<LatLon>& track, Strategy strategy,
                             EnvironmentPtr environment);

/// A route planned elsewhere, as passage-cli evaluate reads it.
struct TrackToEvaluate {
    std::vector<LatLon> points;
    std::string firstName;  ///< the departure's name; empty: "start"
    std::string lastName;   ///< the arrival's name; empty: "end"
    std::string source;     ///< where it came from (a file), for the notes
};

/// The plan of one result: `track` sailed through the voyage's ship and sea
/// (evaluateRoute over makeEnvironment(voyage)), with the voyage's ends and
/// strategy replaced by the track's and `strategy`. Its notes name the
/// track and say when the ETA exceeds the voyage's time limit.
Plan evaluateTrack(Voyage voyage, const TrackToEvaluate& track, Strategy strategy);

} // namespace passage::core

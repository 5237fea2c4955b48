#pragma once

#include "geo/LatLon.h"

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace passage::core {

struct StrategyResult;

/// How a leg is to be steered. Passage plans sail geodesics; a leg whose
/// course barely changes along the geodesic is written as a rhumb line, the
/// convention every ECDIS handles (see routeFromResult).
enum class LegLineType { Orthodrome, Loxodrome };

/// One turning point of a route. The leg values describe the leg that starts
/// at this waypoint and ends at the next; they are unset on the last waypoint
/// and whenever a file did not carry them.
struct RouteWaypoint {
    LatLon position;
    std::string name;
    std::optional<double> eta_h;         ///< hours after departure
    std::optional<std::string> etaUtc;   ///< ISO 8601 UTC, when the departure time is known

    std::optional<double> speed_kn;      ///< planned speed over ground to the next waypoint
    std::optional<double> speedMin_kn;   ///< lowest speed over ground met on the leg in the plan
    std::optional<double> speedMax_kn;   ///< highest speed over ground met on the leg in the plan
    std::optional<double> stw_kn;        ///< speed through water (duration-weighted mean)
    std::optional<double> rpm;
    std::optional<double> power_kw;      ///< duration-weighted mean
    std::optional<double> fuel_t;        ///< fuel burnt on the leg
    LegLineType geometryToNext = LegLineType::Orthodrome;
};

/// A neutral route: what the exchange formats have in common, plus the
/// plan's per-leg engine values. Longitudes are kept in [-180, 180).
struct Route {
    std::string name;
    std::vector<RouteWaypoint> waypoints;
    std::string strategy;                ///< the strategy that produced it, if any
    std::string ship;                    ///< vessel name, if known
    std::string departureTimeIso;        ///< ISO 8601 UTC, empty = not known
    std::vector<std::pair<std::string, std::string>> provenance;
};

/// Builds a route with one waypoint per leg end of `result`. ETAs in UTC are
/// filled when `departureTimeIso` is given. Throws InputError when the
/// result has no legs or the departure time is not ISO 8601.
Route routeFromResult(const StrategyResult& result, const std::string& routeName,
                      const std::string& departureTimeIso);

/// Throws InputError naming `where` and the waypoint unless the route has at
/// least two waypoints, every latitude is in [-90, 90] and every longitude in
/// [-180, 180] (all finite).
void validateRoute(const Route& route, const std::string& where);

/// Sum of the legs' fuel; nullopt when no leg carries fuel.
std::optional<double> totalFuel_t(const Route& route);

/// The absolute UTC time of each waypoint's ETA: its etaUtc, or the departure
/// time plus eta_h; nullopt when neither is known.
std::optional<std::string> absoluteEta(const Route& route, std::size_t waypointIndex);

} // namespace passage::core

#include "routefiles/WaypointReduction.h"

#include "geo/Geodesy.h"
#include "plan/RouteEvaluation.h"
#include "util/UtcTime.h"

#include <algorithm>
#include <cmath>

namespace passage::core {
namespace {

double courseDifference_deg(double a_deg, double b_deg)
{
    return std::abs(longitudeDifference(a_deg, b_deg));
}

bool agrees(const std::optional<double>& first, const std::optional<double>& other, double tolerance)
{
    if (first.has_value() != other.has_value())
        return false;
    return !first || std::abs(*first - *other) <= tolerance;
}

bool engineOrderAgrees(const RouteWaypoint& first, const RouteWaypoint& other, const ReductionSettings& settings)
{
    if (settings.held == HeldQuantity::Speed)
        return agrees(first.speed_kn, other.speed_kn, settings.speedTolerance_kn);
    return agrees(first.rpm, other.rpm, settings.rpmTolerance);
}

class RunChecker {
public:
    RunChecker(const Route& route, const ReductionSettings& settings)
        : wps_(route.waypoints), settings_(settings), cumulative_m_(wps_.size(), 0.0)
    {
        for (std::size_t i = 1; i < wps_.size(); ++i)
            cumulative_m_[i] = cumulative_m_[i - 1] + geodesicInverse(wps_[i - 1].position, wps_[i].position).distance_m;
    }

    /// Whether the legs from waypoint `start` to waypoint `end` can be one leg.
    bool mergeable(std::size_t start, std::size_t end) const
    {
        const LatLon& a = wps_[start].position;
        const LatLon& b = wps_[end].position;
        const GeodesicInverse whole = geodesicInverse(a, b);
        if (settings_.maxLegLength_nm > 0.0 && whole.distance_m > settings_.maxLegLength_nm * kMetresPerNauticalMile)
            return false;
        const double along_m = cumulative_m_[end] - cumulative_m_[start];
        if (along_m <= 0.0)
            return true;
        for (std::size_t k = start; k < end; ++k) {
            if (!engineOrderAgrees(wps_[start], wps_[k], settings_))
                return false;
            const double fraction = (cumulative_m_[k] - cumulative_m_[start]) / along_m;
            const LatLon onLine = k == start ? a : geodesicInterpolate(a, b, fraction);
            if (k != start
                && geodesicInverse(onLine, wps_[k].position).distance_m
                       > settings_.maxDeviation_nm * kMetresPerNauticalMile)
                return false;
            const double legCourse_deg = geodesicInverse(wps_[k].position, wps_[k + 1].position).initialBearing_deg;
            const double lineCourse_deg = geodesicInverse(onLine, b).initialBearing_deg;
            if (courseDifference_deg(legCourse_deg, lineCourse_deg) > settings_.courseTolerance_deg)
                return false;
        }
        return true;
    }

private:
    const std::vector<RouteWaypoint>& wps_;
    const ReductionSettings& settings_;
    std::vector<double> cumulative_m_;
};

std::optional<double> durationOfLeg_h(const std::vector<RouteWaypoint>& wps, std::size_t k)
{
    if (!wps[k].eta_h || !wps[k + 1].eta_h)
        return std::nullopt;
    return *wps[k + 1].eta_h - *wps[k].eta_h;
}

/// The waypoint `start` carrying the values of the merged legs start..end-1.
RouteWaypoint mergedLeg(const std::vector<RouteWaypoint>& wps, std::size_t start, std::size_t end)
{
    RouteWaypoint merged = wps[start];
    if (end == start + 1)
        return merged;

    bool allDurations = true;
    double total_h = 0.0;
    for (std::size_t k = start; k < end; ++k) {
        const std::optional<double> d = durationOfLeg_h(wps, k);
        allDurations = allDurations && d.has_value();
        total_h += d.value_or(0.0);
    }
    // Means are weighted by time when every leg's duration is known (what
    // the engine delivers over the leg), else plain means.
    auto mean = [&](std::optional<double> RouteWaypoint::*field) -> std::optional<double> {
        double sum = 0.0, weight = 0.0;
        for (std::size_t k = start; k < end; ++k) {
            if (!(wps[k].*field))
                return std::nullopt;
            const double w = allDurations && total_h > 0.0 ? *durationOfLeg_h(wps, k) : 1.0;
            sum += *(wps[k].*field) * w;
            weight += w;
        }
        return weight > 0.0 ? std::optional<double>(sum / weight) : std::nullopt;
    };
    merged.rpm = mean(&RouteWaypoint::rpm);
    merged.stw_kn = mean(&RouteWaypoint::stw_kn);
    merged.power_kw = mean(&RouteWaypoint::power_kw);

    std::optional<double> fuel_t = 0.0;
    std::optional<double> lowest_kn, highest_kn;
    for (std::size_t k = start; k < end; ++k) {
        fuel_t = fuel_t && wps[k].fuel_t ? std::optional<double>(*fuel_t + *wps[k].fuel_t) : std::nullopt;
        const std::optional<double> lo = wps[k].speedMin_kn ? wps[k].speedMin_kn : wps[k].speed_kn;
        const std::optional<double> hi = wps[k].speedMax_kn ? wps[k].speedMax_kn : wps[k].speed_kn;
        if (lo)
            lowest_kn = std::min(lowest_kn.value_or(*lo), *lo);
        if (hi)
            highest_kn = std::max(highest_kn.value_or(*hi), *hi);
    }
    merged.fuel_t = fuel_t;
    merged.speedMin_kn = lowest_kn;
    merged.speedMax_kn = highest_kn;

    const double distance_nm = geodesicInverse(wps[start].position, wps[end].position).distance_m / kMetresPerNauticalMile;
    if (allDurations && total_h > 0.0)
        merged.speed_kn = distance_nm / total_h;
    else
        merged.speed_kn = mean(&RouteWaypoint::speed_kn);
    merged.geometryToNext = LegLineType::Orthodrome;
    return merged;
}

} // namespace

HeldQuantity heldQuantityOf(Strategy strategy)
{
    return heldLevel(strategy) == HeldLevel::Speed ? HeldQuantity::Speed : HeldQuantity::Rpm;
}

Route reduceWaypoints(const Route& route, const ReductionSettings& settings)
{
    Route reduced = route;
    reduced.waypoints.clear();
    const std::vector<RouteWaypoint>& wps = route.waypoints;
    if (wps.size() <= 2) {
        reduced.waypoints = wps;
        return reduced;
    }
    const RunChecker checker(route, settings);
    std::size_t start = 0;
    while (start + 1 < wps.size()) {
        std::size_t end = start + 1;
        while (end + 1 < wps.size() && checker.mergeable(start, end + 1))
            ++end;
        reduced.waypoints.push_back(mergedLeg(wps, start, end));
        start = end;
    }
    reduced.waypoints.push_back(wps.back());
    reduced.provenance.emplace_back("waypointReduction", std::to_string(wps.size()) + " -> "
                                                              + std::to_string(reduced.waypoints.size()) + " waypoints");
    return reduced;
}

namespace {

/// The route sailed as `passage-cli evaluate ROUTE --strategy S [--rpm N |
/// --speed-kn V]` sails it, S the plan's strategy off the great circle.
StrategyResult evaluatedAsBridge(const Route& route, const StrategyResult& planned, const BridgeCheck& check)
{
    Voyage voyage = *check.voyage;
    Strategy asked = Strategy::VariableRpm;
    if (heldLevel(planned.strategy) == HeldLevel::Rpm) {
        asked = Strategy::FixedRpm;
        voyage.rpm = {planned.rpm, planned.rpm, 1.0};
    } else if (heldLevel(planned.strategy) == HeldLevel::Speed) {
        asked = Strategy::FixedSpeed;
        voyage.speed_kn = {planned.speed_kn, planned.speed_kn, 1.0};
    }
    std::vector<LatLon> track;
    for (const RouteWaypoint& w : route.waypoints)
        track.push_back(w.position);
    return evaluateRoute(voyage, track, asked, check.environment);
}

bool meetsThePlan(const StrategyResult& sailed, const StrategyResult& planned, const BridgeCheck& check)
{
    return sailed.feasible
           && std::abs(sailed.fuel_t - planned.fuel_t) <= check.fuelTolerance_pct / 100.0 * planned.fuel_t
           && sailed.eta_h <= check.voyage->timeLimit_h + 1e-9;
}

/// The evaluation's engine orders and times on the route's legs.
void takeSailedValues(Route& route, const StrategyResult& sailed)
{
    const std::optional<UtcTime> departure =
        route.departureTimeIso.empty() ? std::nullopt : parseUtcTime(route.departureTimeIso);
    auto setEta = [&](RouteWaypoint& w, double eta_h) {
        w.eta_h = eta_h;
        if (departure)
            w.etaUtc = formatUtcTime(departure->plusSeconds(eta_h * 3600.0));
    };
    for (std::size_t i = 0; i < sailed.legs.size() && i + 1 < route.waypoints.size(); ++i) {
        const Leg& leg = sailed.legs[i];
        RouteWaypoint& w = route.waypoints[i];
        setEta(w, leg.start_h);
        w.rpm = leg.rpm;
        w.speed_kn = leg.sog_kn;
        w.stw_kn = leg.stw_kn;
        w.power_kw = leg.power_kw;
        w.fuel_t = leg.fuel_t;
    }
    setEta(route.waypoints.back(), sailed.eta_h);
}

ReductionSettings halved(ReductionSettings s)
{
    s.courseTolerance_deg /= 2.0;
    s.rpmTolerance /= 2.0;
    s.speedTolerance_kn /= 2.0;
    s.maxDeviation_nm /= 2.0;
    return s;
}

} // namespace

Route reduceForBridge(const Route& full, const StrategyResult& planned, const ReductionSettings& settings,
                      const BridgeCheck& check)
{
    if (!check.voyage || !check.environment)
        return reduceWaypoints(full, settings);
    ReductionSettings tried = settings;
    for (int attempt = 0; attempt < 5; ++attempt, tried = halved(tried)) {
        Route reduced = reduceWaypoints(full, tried);
        if (reduced.waypoints.size() == full.waypoints.size())
            break;
        const StrategyResult sailed = evaluatedAsBridge(reduced, planned, check);
        if (meetsThePlan(sailed, planned, check)) {
            takeSailedValues(reduced, sailed);
            return reduced;
        }
    }
    Route kept = full;
    const StrategyResult sailed = evaluatedAsBridge(kept, planned, check);
    if (meetsThePlan(sailed, planned, check))
        takeSailedValues(kept, sailed);
    kept.provenance.emplace_back("waypointReduction", "none: every reduction tried left the plan's fuel or time limit");
    return kept;
}

} // namespace passage::core

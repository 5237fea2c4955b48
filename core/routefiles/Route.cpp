#include "routefiles/Route.h"

#include "geo/Geodesy.h"
#include "plan/Plan.h"
#include "util/UtcTime.h"
#include "util/Error.h"

#include <cmath>

namespace passage::core {
namespace {

// Below this change of course along a geodesic, the rhumb line between the
// same ends lies within metres of it, so the leg is written as a Loxodrome.
constexpr double kRhumbEquivalentCourseChange_deg = 0.05;

LegLineType geometryOf(const LatLon& from, const LatLon& to)
{
    const GeodesicInverse g = geodesicInverse(from, to);
    const double change_deg = std::abs(longitudeDifference(g.initialBearing_deg, g.finalBearing_deg));
    return change_deg < kRhumbEquivalentCourseChange_deg ? LegLineType::Loxodrome : LegLineType::Orthodrome;
}

std::string describe(double v)
{
    return std::isfinite(v) ? std::to_string(v) : std::string(std::isnan(v) ? "NaN" : "infinite");
}

} // namespace

Route routeFromResult(const StrategyResult& result, const std::string& routeName, const std::string& departureTimeIso)
{
    const std::string where = "result '" + result.name() + "'";
    if (result.legs.empty())
        throw InputError(where + ": has no legs, expected at least one to make a route");
    std::optional<UtcTime> departure_s;
    if (!departureTimeIso.empty()) {
        departure_s = parseUtcTime(departureTimeIso);
        if (!departure_s)
            throw InputError(where + ": departure time '" + departureTimeIso
                             + "' is not ISO 8601, expected e.g. 2026-12-14T18:00:00Z");
    }

    Route route;
    route.name = routeName;
    route.strategy = result.name();
    route.departureTimeIso = departureTimeIso;
    route.provenance.emplace_back("generator", "passage");
    route.provenance.emplace_back("strategy", result.name());

    auto etaUtc = [&](double eta_h) -> std::optional<std::string> {
        if (!departure_s)
            return std::nullopt;
        return formatUtcTime(departure_s->plusSeconds(eta_h * 3600.0));
    };

    route.waypoints.reserve(result.legs.size() + 1);
    for (std::size_t i = 0; i < result.legs.size(); ++i) {
        const Leg& leg = result.legs[i];
        RouteWaypoint wp;
        wp.position = {leg.from.lat_deg, normaliseLongitude(leg.from.lon_deg)};
        wp.name = i == 0 ? "Departure" : "WP " + std::to_string(i);
        wp.eta_h = leg.start_h;
        wp.etaUtc = etaUtc(leg.start_h);
        wp.speed_kn = leg.sog_kn;
        wp.speedMin_kn = leg.sog_kn;
        wp.speedMax_kn = leg.sog_kn;
        wp.stw_kn = leg.stw_kn;
        wp.rpm = leg.rpm;
        wp.power_kw = leg.power_kw;
        wp.fuel_t = leg.fuel_t;
        wp.geometryToNext = geometryOf(leg.from, leg.to);
        route.waypoints.push_back(std::move(wp));
    }
    const Leg& last = result.legs.back();
    RouteWaypoint arrival;
    arrival.position = {last.to.lat_deg, normaliseLongitude(last.to.lon_deg)};
    arrival.name = "Arrival";
    arrival.eta_h = last.start_h + last.duration_h;
    arrival.etaUtc = etaUtc(*arrival.eta_h);
    route.waypoints.push_back(std::move(arrival));
    return route;
}

void validateRoute(const Route& route, const std::string& where)
{
    if (route.waypoints.size() < 2)
        throw InputError(where + ": route '" + route.name + "' has " + std::to_string(route.waypoints.size())
                         + " waypoint(s), expected at least 2");
    for (std::size_t i = 0; i < route.waypoints.size(); ++i) {
        const LatLon& p = route.waypoints[i].position;
        const std::string place = where + ": waypoint " + std::to_string(i)
                                  + (route.waypoints[i].name.empty() ? "" : " ('" + route.waypoints[i].name + "')");
        if (!std::isfinite(p.lat_deg) || p.lat_deg < -90.0 || p.lat_deg > 90.0)
            throw InputError(place + ": latitude " + describe(p.lat_deg) + " is out of range, expected -90..90 degrees");
        if (!std::isfinite(p.lon_deg) || p.lon_deg < -180.0 || p.lon_deg > 180.0)
            throw InputError(place + ": longitude " + describe(p.lon_deg)
                             + " is out of range, expected -180..180 degrees");
    }
}

std::optional<double> totalFuel_t(const Route& route)
{
    std::optional<double> sum;
    for (const RouteWaypoint& wp : route.waypoints)
        if (wp.fuel_t)
            sum = sum.value_or(0.0) + *wp.fuel_t;
    return sum;
}

std::optional<std::string> absoluteEta(const Route& route, std::size_t waypointIndex)
{
    const RouteWaypoint& wp = route.waypoints.at(waypointIndex);
    if (wp.etaUtc)
        return wp.etaUtc;
    if (!wp.eta_h || route.departureTimeIso.empty())
        return std::nullopt;
    const std::optional<UtcTime> departure_s = parseUtcTime(route.departureTimeIso);
    if (!departure_s)
        return std::nullopt;
    return formatUtcTime(departure_s->plusSeconds(*wp.eta_h * 3600.0));
}

} // namespace passage::core

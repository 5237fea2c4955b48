#include "routefiles/RouteReader.h"

#include "routefiles/FormatReaders.h"
#include "routefiles/IsoTime.h"
#include "util/Error.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace passage::core {
namespace {

std::string readWholeFile(const std::string& path, const std::string& where)
{
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw InputError(where + ": does not exist, expected a route file");
    if (std::filesystem::is_directory(path, ec))
        throw InputError(where + ": is a directory, expected a route file");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(where + ": cannot be opened for reading");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

} // namespace

LatLon checkedPosition(double lat_deg, double lon_deg, const std::string& place)
{
    if (!std::isfinite(lat_deg) || lat_deg < -90.0 || lat_deg > 90.0)
        throw InputError(place + "latitude " + std::to_string(lat_deg) + " is out of range, expected -90..90 degrees");
    if (!std::isfinite(lon_deg) || lon_deg < -180.0 || lon_deg > 180.0)
        throw InputError(place + "longitude " + std::to_string(lon_deg)
                         + " is out of range, expected -180..180 degrees");
    return {lat_deg, normaliseLongitude(lon_deg)};
}

void finishRoute(Route& route, const std::string& where)
{
    for (std::size_t i = 0; i < route.waypoints.size(); ++i) {
        std::optional<std::string>& eta = route.waypoints[i].etaUtc;
        if (!eta)
            continue;
        const std::optional<double> t_s = parseIsoTime_s(*eta);
        if (!t_s)
            throw InputError(where + ": waypoint " + std::to_string(i) + ": time '" + *eta
                             + "', expected an ISO 8601 UTC time such as 2026-12-14T18:00:00Z");
        eta = formatIsoTime(*t_s);
    }
    std::optional<double> departure_s;
    if (!route.departureTimeIso.empty()) {
        departure_s = parseIsoTime_s(route.departureTimeIso);
        if (!departure_s)
            throw InputError(where + ": departure time '" + route.departureTimeIso
                             + "', expected an ISO 8601 UTC time such as 2026-12-14T18:00:00Z");
    }
    if (!departure_s && !route.waypoints.empty() && route.waypoints.front().etaUtc) {
        departure_s = parseIsoTime_s(*route.waypoints.front().etaUtc);
        if (departure_s && route.departureTimeIso.empty())
            route.departureTimeIso = formatIsoTime(*departure_s);
    }
    for (RouteWaypoint& wp : route.waypoints) {
        if (wp.eta_h || !wp.etaUtc || !departure_s)
            continue;
        if (const std::optional<double> t_s = parseIsoTime_s(*wp.etaUtc))
            wp.eta_h = (*t_s - *departure_s) / 3600.0;
    }
    validateRoute(route, where);
}

Route routeFromText(const std::string& text, RouteFormat format, const std::string& where)
{
    if (text.find_first_not_of(" \t\r\n") == std::string::npos)
        throw InputError(where + ": is empty, expected a route in " + routeFormatName(format) + " format");
    Route route;
    switch (format) {
    case RouteFormat::Rtz10:
    case RouteFormat::Rtz11: route = rtzRouteFromText(text, where); break;
    case RouteFormat::Gpx: route = gpxRouteFromText(text, where); break;
    case RouteFormat::GeoJson: route = geoJsonRouteFromText(text, where); break;
    case RouteFormat::Kml: route = kmlRouteFromText(text, where); break;
    case RouteFormat::Csv: route = csvRouteFromText(text, where); break;
    }
    finishRoute(route, where);
    return route;
}

Route readRoute(const std::string& path, RouteFormat format)
{
    const std::string where = "route file '" + path + "'";
    Route route = routeFromText(readWholeFile(path, where), format, where);
    if (route.name.empty())
        route.name = std::filesystem::path(path).stem().string();
    return route;
}

Route readRoute(const std::string& path)
{
    const std::optional<RouteFormat> format = routeFormatForPath(path);
    if (!format)
        throw InputError("route file '" + path
                         + "': unknown extension, expected .rtz, .gpx, .geojson, .json, .kml or .csv");
    return readRoute(path, *format);
}

} // namespace passage::core

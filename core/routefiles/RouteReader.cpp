#include "routefiles/RouteReader.h"

#include "routefiles/FormatReaders.h"
#include "util/UtcTime.h"
#include "util/Error.h"

#include <cpl_string.h>
#include <cpl_vsi.h>

#include <algorithm>
#include <cctype>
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

bool isRtzp(const std::string& path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".rtzp";
}

/// The one RTZ file at the root of an RTZP package (a ZIP archive, IEC 61174
/// Ed. 4), read through GDAL's /vsizip/ so no ZIP library is needed.
std::string readRtzpRoute(const std::string& path, const std::string& where, std::string& entryName)
{
    // Braces let /vsizip/ open an archive whose name does not end in .zip.
    const std::string archive = "/vsizip/{" + path + "}";
    char** entries = VSIReadDir(archive.c_str());
    if (!entries)
        throw InputError(where + ": is not a ZIP archive, expected an RTZP package holding one .rtz file");
    std::vector<std::string> rtzEntries;
    for (int i = 0; entries[i]; ++i) {
        const std::string name = entries[i];
        std::string lower = name;
        std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (lower.size() > 4 && lower.compare(lower.size() - 4, 4, ".rtz") == 0)
            rtzEntries.push_back(name);
    }
    CSLDestroy(entries);
    if (rtzEntries.size() != 1)
        throw InputError(where + ": holds " + std::to_string(rtzEntries.size())
                         + " .rtz files at its root, expected exactly one");
    entryName = rtzEntries.front();
    VSILFILE* file = VSIFOpenL((archive + "/" + entryName).c_str(), "rb");
    if (!file)
        throw InputError(where + ": cannot read entry '" + entryName + "'");
    std::string text;
    char buf[65536];
    std::size_t n;
    while ((n = VSIFReadL(buf, 1, sizeof buf, file)) > 0)
        text.append(buf, n);
    VSIFCloseL(file);
    return text;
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
        const std::optional<UtcTime> t_s = parseUtcTime(*eta);
        if (!t_s)
            throw InputError(where + ": waypoint " + std::to_string(i) + ": time '" + *eta
                             + "', expected an ISO 8601 UTC time such as 2026-12-14T18:00:00Z");
        eta = formatUtcTime(*t_s);
    }
    std::optional<UtcTime> departure_s;
    if (!route.departureTimeIso.empty()) {
        departure_s = parseUtcTime(route.departureTimeIso);
        if (!departure_s)
            throw InputError(where + ": departure time '" + route.departureTimeIso
                             + "', expected an ISO 8601 UTC time such as 2026-12-14T18:00:00Z");
    }
    if (!departure_s && !route.waypoints.empty() && route.waypoints.front().etaUtc) {
        departure_s = parseUtcTime(*route.waypoints.front().etaUtc);
        if (departure_s && route.departureTimeIso.empty())
            route.departureTimeIso = formatUtcTime(*departure_s);
    }
    for (RouteWaypoint& wp : route.waypoints) {
        if (wp.eta_h || !wp.etaUtc || !departure_s)
            continue;
        if (const std::optional<UtcTime> t_s = parseUtcTime(*wp.etaUtc))
            wp.eta_h = (t_s->epochSeconds() - departure_s->epochSeconds()) / 3600.0;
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
    case RouteFormat::Rtz11:
    case RouteFormat::Rtz12: route = rtzRouteFromText(text, where); break;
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
    Route route;
    if ((format == RouteFormat::Rtz10 || format == RouteFormat::Rtz11) && isRtzp(path)) {
        readWholeFile(path, where);  // the same message for a missing file or a directory
        std::string entry;
        const std::string text = readRtzpRoute(path, where, entry);
        route = routeFromText(text, format, where + " entry '" + entry + "'");
    } else {
        route = routeFromText(readWholeFile(path, where), format, where);
    }
    if (route.name.empty())
        route.name = std::filesystem::path(path).stem().string();
    return route;
}

Route readRoute(const std::string& path)
{
    const std::optional<RouteFormat> format = routeFormatForPath(path);
    if (!format)
        throw InputError("route file '" + path
                         + "': unknown extension, expected .rtz, .rtzp, .gpx, .geojson, .json, .kml or .csv");
    return readRoute(path, *format);
}

} // namespace passage::core

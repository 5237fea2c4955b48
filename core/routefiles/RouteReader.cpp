#include "routefiles/RouteReader.h"

#include "routefiles/FormatReaders.h"
#include "routefiles/ZipArchive.h"
#include "util/Utf8.h"
#include "geo/Geodesy.h"
#include "util/NumberFormat.h"
#include "util/UtcTime.h"
#include "util/Error.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace passage::core {
namespace {

void requireRouteFile(const std::string& path, const std::string& where)
{
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw InputError(where + ": does not exist, expected a route file");
    if (std::filesystem::is_directory(path, ec))
        throw InputError(where + ": is a directory, expected a route file");
}

std::string readWholeFile(const std::string& path, const std::string& where)
{
    requireRouteFile(path, where);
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

std::string mib(std::uint64_t bytes)
{
    char text[32];
    if (bytes < 1024 * 1024)
        std::snprintf(text, sizeof text, "%.1f KiB", static_cast<double>(bytes) / 1024.0);
    else
        std::snprintf(text, sizeof text, "%.1f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
    return text;
}

/// Refuses a ZIP bomb before inflating it: the entry's size as the archive
/// states it, against kMaxRtzpEntryBytes and, beyond 1 MiB, against
/// kMaxRtzpRatio times the archive's own size.
void checkRtzpEntrySize(const ZipEntry& entry, std::uint64_t archiveSize, const std::string& where)
{
    const std::uint64_t size = entry.size;
    if (size > kMaxRtzpEntryBytes)
        throw InputError(where + ": decompresses to " + mib(size) + "; expected at most " + mib(kMaxRtzpEntryBytes) +
                         " (the RTZP size limit)");
    const auto packed = std::max<std::uint64_t>(1, archiveSize);
    if (size > kRtzpRatioFreeBytes && size / packed > kMaxRtzpRatio)
        throw InputError(where + ": decompresses to " + mib(size) + " from a " + mib(packed) + " package, " +
                         std::to_string(size / packed) + " times its size; expected at most " +
                         std::to_string(kMaxRtzpRatio) + " times (the RTZP compression-ratio limit)");
}

/// The one RTZ file at the root of an RTZP package (a ZIP archive, IEC 61174
/// Ed. 4), read by passage's own ZipArchive (its header says why not GDAL's
/// /vsizip/).
std::string readRtzpRoute(const std::string& path, const std::string& where, std::string& entryName)
{
    const ZipArchive archive(path, where, "an RTZP package holding one .rtz file");
    std::vector<const ZipEntry*> rtzEntries;
    for (const ZipEntry& e : archive.entries()) {
        std::string lower = e.name;
        std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (lower.find('/') == std::string::npos && lower.size() > 4 && lower.compare(lower.size() - 4, 4, ".rtz") == 0)
            rtzEntries.push_back(&e);
    }
    if (rtzEntries.size() != 1)
        throw InputError(where + ": holds " + std::to_string(rtzEntries.size())
                         + " .rtz files at its root, expected exactly one");
    const ZipEntry& entry = *rtzEntries.front();
    entryName = utf8Printable(entry.name); // ZIP names are CP437 unless flagged UTF-8
    const std::string entryWhere = where + " entry '" + entryName + "'";
    checkRtzpEntrySize(entry, archive.fileSize(), entryWhere);
    // The directory can lie about the size: the read stops at the limit too.
    return archive.read(entry, kMaxRtzpEntryBytes, entryWhere);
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

namespace {

/// Figures a route file may carry for each waypoint: none can be negative
/// (a negative rpm or fuel is a broken export, not a figure to pass on).
void requireNonNegativeFigures(const Route& route, const std::string& where)
{
    struct Figure {
        std::optional<double> RouteWaypoint::*field;
        const char* name;
    };
    static const Figure figures[] = {{&RouteWaypoint::speed_kn, "speed_kn"},  {&RouteWaypoint::speedMin_kn, "speed_min_kn"},
                                     {&RouteWaypoint::speedMax_kn, "speed_max_kn"}, {&RouteWaypoint::stw_kn, "stw_kn"},
                                     {&RouteWaypoint::rpm, "rpm"},            {&RouteWaypoint::power_kw, "power_kw"},
                                     {&RouteWaypoint::fuel_t, "fuel_t"},      {&RouteWaypoint::eta_h, "eta_h"}};
    for (std::size_t i = 0; i < route.waypoints.size(); ++i)
        for (const Figure& f : figures)
            if (const std::optional<double>& v = route.waypoints[i].*(f.field); v && !(*v >= 0.0 && std::isfinite(*v)))
                throw InputError(where + ": waypoint " + std::to_string(i) + ": " + f.name + " " + std::to_string(*v) +
                                 ", expected a finite number of 0 or more");
}

/// A leg must have a length and one shortest line: two waypoints at one
/// place, or nearly opposite each other on the globe, are refused.
void requireSailableLegs(const Route& route, const std::string& where)
{
    for (std::size_t i = 0; i + 1 < route.waypoints.size(); ++i) {
        const LatLon& a = route.waypoints[i].position;
        const LatLon& b = route.waypoints[i + 1].position;
        const double distance_nm = geodesicInverse(a, b).distance_m / kMetresPerNauticalMile;
        const std::string leg = where + ": leg " + std::to_string(i) + " (waypoint " + std::to_string(i) + " to " +
                                std::to_string(i + 1) + "): ";
        if (!(distance_nm >= kMinLegLength_nm))
            throw InputError(leg + "both waypoints are at " + positionText(a, 5) +
                             "; expected consecutive waypoints at different positions");
        if (distance_nm > kMaxLegLength_nm)
            throw InputError(leg + "is " + std::to_string(static_cast<long>(distance_nm)) +
                             " nm, nearly antipodal, so its great circle is not defined; expected legs of at most " +
                             std::to_string(static_cast<long>(kMaxLegLength_nm)) + " nm");
    }
}

} // namespace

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
    requireNonNegativeFigures(route, where);
    requireSailableLegs(route, where);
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
        requireRouteFile(path, where);  // the same message for a missing file or a directory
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

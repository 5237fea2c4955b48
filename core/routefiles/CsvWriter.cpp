#include "geo/Geodesy.h"
#include "routefiles/NumberText.h"
#include "routefiles/RouteWriter.h"

namespace passage::core {
namespace {

/// RFC 4180: quote a field holding a separator, quote or line break.
std::string csvField(const std::string& text)
{
    if (text.find_first_of(",\"\r\n") == std::string::npos)
        return text;
    std::string quoted = "\"";
    for (char c : text) {
        if (c == '"')
            quoted += '"';
        quoted += c;
    }
    return quoted + "\"";
}

std::string cell(const std::optional<double>& value)
{
    return value ? trimmedFixedText(*value) : std::string();
}

} // namespace

std::string csvText(const Route& route)
{
    // One row per waypoint; the leg columns describe the leg that starts at
    // it (empty on the arrival row), so the table reads like the plan's.
    std::string out = "waypoint,name,lat_deg,lon_deg,eta_h,eta_utc,geometry_to_next,course_deg,distance_nm,"
                      "speed_min_kn,speed_max_kn,rpm,stw_kn,sog_kn,power_kw,fuel_t\n";
    const auto& wps = route.waypoints;
    for (std::size_t i = 0; i < wps.size(); ++i) {
        const RouteWaypoint& wp = wps[i];
        const bool hasLeg = i + 1 < wps.size();
        std::string row = std::to_string(i) + "," + csvField(wp.name) + "," + trimmedFixedText(wp.position.lat_deg) + ","
                          + schemaLongitudeText(wp.position.lon_deg) + "," + cell(wp.eta_h) + ","
                          + csvField(absoluteEta(route, i).value_or("")) + ",";
        if (hasLeg) {
            const GeodesicInverse g = geodesicInverse(wp.position, wps[i + 1].position);
            row += std::string(wp.geometryToNext == LegLineType::Orthodrome ? "Orthodrome" : "Loxodrome") + ","
                   + trimmedFixedText(g.initialBearing_deg, 3) + "," + trimmedFixedText(g.distance_m / kMetresPerNauticalMile, 6)
                   + "," + cell(wp.speedMin_kn) + "," + cell(wp.speedMax_kn) + "," + cell(wp.rpm) + ","
                   + cell(wp.stw_kn) + "," + cell(wp.speed_kn) + "," + cell(wp.power_kw) + "," + cell(wp.fuel_t);
        } else {
            row += ",,,,,,,,,";
        }
        out += row + "\n";
    }
    return out;
}

} // namespace passage::core

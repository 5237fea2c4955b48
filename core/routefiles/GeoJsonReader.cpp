#include "routefiles/AntimeridianSplit.h"
#include "routefiles/FormatReaders.h"
#include "util/Error.h"
#include "util/JsonInput.h"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace passage::core {
namespace {

using Json = nlohmann::json;

LatLon readPosition(const Json& coords, const std::string& place)
{
    if (!coords.is_array() || coords.size() < 2 || !coords[0].is_number() || !coords[1].is_number())
        throw InputError(place + "coordinates " + jsonExcerpt(coords) + ", expected a position [lon, lat]");
    return checkedPosition(coords[1].get<double>(), coords[0].get<double>(), place);
}

std::vector<LatLon> readLine(const Json& coords, const std::string& place)
{
    if (!coords.is_array())
        throw InputError(place + "coordinates are not an array, expected [[lon, lat], ...]");
    std::vector<LatLon> line;
    for (std::size_t i = 0; i < coords.size(); ++i)
        line.push_back(readPosition(coords[i], place + "position " + std::to_string(i) + ": "));
    return line;
}

std::optional<double> numberProperty(const Json& props, const char* name, const std::string& place)
{
    if (!props.is_object() || !props.contains(name) || props[name].is_null())
        return std::nullopt;
    if (!props[name].is_number())
        throw InputError(place + "property '" + name + "' is " + jsonExcerpt(props[name]) + ", expected a number");
    return props[name].get<double>();
}

std::string stringProperty(const Json& props, const char* name)
{
    if (!props.is_object() || !props.contains(name) || !props[name].is_string())
        return {};
    return props[name].get<std::string>();
}

RouteWaypoint waypointFromPoint(const Json& feature, const LatLon& position, const std::string& place)
{
    const Json& props = feature.contains("properties") ? feature["properties"] : Json();
    RouteWaypoint wp;
    wp.position = position;
    wp.name = stringProperty(props, "name");
    wp.eta_h = numberProperty(props, "eta_h", place);
    const std::string eta = stringProperty(props, "eta_utc");
    if (!eta.empty())
        wp.etaUtc = eta;
    wp.speed_kn = numberProperty(props, "speed_kn", place);
    wp.speedMin_kn = numberProperty(props, "speedMin_kn", place);
    wp.speedMax_kn = numberProperty(props, "speedMax_kn", place);
    wp.stw_kn = numberProperty(props, "stw_kn", place);
    wp.rpm = numberProperty(props, "rpm", place);
    wp.power_kw = numberProperty(props, "power_kw", place);
    wp.fuel_t = numberProperty(props, "fuel_t", place);
    const std::string geometry = stringProperty(props, "geometry_to_next");
    if (geometry == "Loxodrome")
        wp.geometryToNext = LegLineType::Loxodrome;
    else if (!geometry.empty() && geometry != "Orthodrome")
        throw InputError(place + "property 'geometry_to_next' is '" + quotedExcerpt(geometry) +
                         "', expected Orthodrome or Loxodrome");
    return wp;
}

Route routeFromGeoJson(const Json& doc, const std::string& where);

} // namespace

Route geoJsonRouteFromText(const std::string& text, const std::string& where)
{
    const Json doc = parseJsonInput(text, where);
    try {
        return routeFromGeoJson(doc, where);
    } catch (const Json::exception& e) {
        // A member of the wrong JSON type where the checks above did not look.
        throw InputError(where + ": not GeoJSON as expected: " + e.what());
    }
}

namespace {

Route routeFromGeoJson(const Json& doc, const std::string& where)
{
    std::vector<Json> features;
    const std::string type = doc.is_object() && doc.contains("type") && doc["type"].is_string() ? doc["type"].get<std::string>() : "";
    if (type == "FeatureCollection" && doc.contains("features") && doc["features"].is_array())
        features.assign(doc["features"].begin(), doc["features"].end());
    else if (type == "Feature")
        features.push_back(doc);
    else if (type == "LineString" || type == "MultiLineString" || type == "Point")
        features.push_back(Json{{"type", "Feature"}, {"geometry", doc}, {"properties", nullptr}});
    else
        throw InputError(where + ": GeoJSON type '" + type
                         + "', expected a FeatureCollection, Feature, LineString or MultiLineString");

    Route route;
    route.name = doc.is_object() && doc.contains("name") && doc["name"].is_string() ? doc["name"].get<std::string>() : "";
    std::vector<RouteWaypoint> fromPoints;
    std::optional<std::vector<LatLon>> fromLine;
    for (std::size_t f = 0; f < features.size(); ++f) {
        const Json& feature = features[f];
        const std::string place = where + ": feature " + std::to_string(f) + ": ";
        if (!feature.is_object() || !feature.contains("geometry") || !feature["geometry"].is_object())
            continue;
        const Json& geometry = feature["geometry"];
        const std::string gtype = geometry.value("type", "");
        if (!geometry.contains("coordinates"))
            throw InputError(place + gtype + " without coordinates, expected them");
        const Json& coords = geometry["coordinates"];
        const Json props = feature.contains("properties") ? feature["properties"] : Json();
        if (gtype == "Point") {
            fromPoints.push_back(waypointFromPoint(feature, readPosition(coords, place), place));
        } else if ((gtype == "LineString" || gtype == "MultiLineString") && !fromLine) {
            std::vector<std::vector<LatLon>> parts;
            if (gtype == "LineString") {
                parts.push_back(readLine(coords, place));
            } else {
                if (!coords.is_array())
                    throw InputError(place + "MultiLineString coordinates are not an array of lines");
                for (std::size_t p = 0; p < coords.size(); ++p)
                    parts.push_back(readLine(coords[p], place + "line " + std::to_string(p) + ": "));
            }
            fromLine = joinAntimeridianParts(parts);
            if (route.name.empty())
                route.name = stringProperty(props, "name");
            route.strategy = stringProperty(props, "strategy");
            route.ship = stringProperty(props, "ship");
            route.departureTimeIso = stringProperty(props, "departureTime");
            if (props.is_object() && props.contains("provenance") && props["provenance"].is_object())
                for (const auto& [key, value] : props["provenance"].items())
                    route.provenance.emplace_back(key, value.is_string() ? value.get<std::string>() : value.dump());
        }
    }
    // Points carry names and the schedule; a line alone gives positions only.
    if (fromPoints.size() >= 2) {
        route.waypoints = std::move(fromPoints);
    } else if (fromLine) {
        for (const LatLon& p : *fromLine) {
            RouteWaypoint wp;
            wp.position = p;
            route.waypoints.push_back(wp);
        }
    } else {
        route.waypoints = std::move(fromPoints);
    }
    return route;
}

} // namespace
} // namespace passage::core

#include "routefiles/AntimeridianSplit.h"
#include "routefiles/RouteWriter.h"

#include <nlohmann/json.hpp>

namespace passage::core {
namespace {

using Json = nlohmann::ordered_json;

Json position(const LatLon& p)
{
    return Json::array({p.lon_deg, p.lat_deg});
}

void optionalProperty(Json& props, const char* name, const std::optional<double>& value)
{
    if (value)
        props[name] = *value;
}

Json lineFeature(const Route& route)
{
    std::vector<LatLon> line;
    for (const RouteWaypoint& wp : route.waypoints)
        line.push_back(wp.position);
    const std::vector<std::vector<LatLon>> parts = splitAtAntimeridian(line);
    Json geometry;
    if (parts.size() == 1) {
        geometry["type"] = "LineString";
        geometry["coordinates"] = Json::array();
        for (const LatLon& p : parts.front())
            geometry["coordinates"].push_back(position(p));
    } else {
        geometry["type"] = "MultiLineString";
        geometry["coordinates"] = Json::array();
        for (const auto& part : parts) {
            Json coords = Json::array();
            for (const LatLon& p : part)
                coords.push_back(position(p));
            geometry["coordinates"].push_back(coords);
        }
    }
    Json props;
    props["kind"] = "route";
    props["name"] = route.name;
    props["strategy"] = route.strategy;
    props["ship"] = route.ship;
    props["departureTime"] = route.departureTimeIso;
    props["waypoints"] = route.waypoints.size();
    if (const auto fuel_t = totalFuel_t(route))
        props["fuel_t"] = *fuel_t;
    Json provenance = Json::object();
    for (const auto& [key, value] : route.provenance)
        provenance[key] = value;
    props["provenance"] = provenance;
    return Json{{"type", "Feature"}, {"properties", props}, {"geometry", geometry}};
}

Json pointFeature(const Route& route, std::size_t i)
{
    const RouteWaypoint& wp = route.waypoints[i];
    Json props;
    props["kind"] = "waypoint";
    props["index"] = i;
    props["name"] = wp.name;
    optionalProperty(props, "eta_h", wp.eta_h);
    if (const auto when = absoluteEta(route, i))
        props["eta_utc"] = *when;
    if (i + 1 < route.waypoints.size()) {
        optionalProperty(props, "speed_kn", wp.speed_kn);
        optionalProperty(props, "speedMin_kn", wp.speedMin_kn);
        optionalProperty(props, "speedMax_kn", wp.speedMax_kn);
        optionalProperty(props, "stw_kn", wp.stw_kn);
        optionalProperty(props, "rpm", wp.rpm);
        optionalProperty(props, "power_kw", wp.power_kw);
        optionalProperty(props, "fuel_t", wp.fuel_t);
        props["geometry_to_next"] = wp.geometryToNext == LegLineType::Orthodrome ? "Orthodrome" : "Loxodrome";
    }
    Json geometry{{"type", "Point"}, {"coordinates", position({wp.position.lat_deg, normaliseLongitude(wp.position.lon_deg)})}};
    return Json{{"type", "Feature"}, {"properties", props}, {"geometry", geometry}};
}

} // namespace

std::string geoJsonText(const Route& route)
{
    Json doc;
    doc["type"] = "FeatureCollection";
    if (!route.name.empty())
        doc["name"] = route.name;
    doc["features"] = Json::array();
    doc["features"].push_back(lineFeature(route));
    for (std::size_t i = 0; i < route.waypoints.size(); ++i)
        doc["features"].push_back(pointFeature(route, i));
    return doc.dump(1) + "\n";
}

} // namespace passage::core

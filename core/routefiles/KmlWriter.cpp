#include "routefiles/AntimeridianSplit.h"
#include "routefiles/NumberText.h"
#include "routefiles/RouteWriter.h"
#include "routefiles/XmlWriter.h"

namespace passage::core {
namespace {

void data(XmlWriter& w, const std::string& name, const std::string& value)
{
    w.startElement("Data");
    w.attribute("name", name);
    w.textElement("value", value);
    w.endElement();
}

void optionalData(XmlWriter& w, const char* name, const std::optional<double>& value)
{
    if (value)
        data(w, name, trimmedFixedText(*value));
}

std::string coordinates(const std::vector<LatLon>& points)
{
    std::string text;
    for (const LatLon& p : points) {
        if (!text.empty())
            text += ' ';
        text += trimmedFixedText(p.lon_deg);
        text += ',';
        text += trimmedFixedText(p.lat_deg);
    }
    return text;
}

void writeTrack(XmlWriter& w, const Route& route)
{
    std::vector<LatLon> line;
    for (const RouteWaypoint& wp : route.waypoints)
        line.push_back(wp.position);
    const std::vector<std::vector<LatLon>> parts = splitAtAntimeridian(line);
    w.startElement("Placemark");
    w.textElement("name", route.name.empty() ? std::string("route") : route.name);
    // Split like the GeoJSON so no viewer draws the leg the long way round.
    if (parts.size() > 1)
        w.startElement("MultiGeometry");
    for (const auto& part : parts) {
        w.startElement("LineString");
        w.textElement("tessellate", "1");
        w.textElement("coordinates", coordinates(part));
        w.endElement();
    }
    if (parts.size() > 1)
        w.endElement();
    w.endElement();
}

void writeWaypoint(XmlWriter& w, const Route& route, std::size_t i)
{
    const RouteWaypoint& wp = route.waypoints[i];
    w.startElement("Placemark");
    w.textElement("name", wp.name);
    const std::optional<std::string> when = absoluteEta(route, i);
    if (when) {
        w.startElement("TimeStamp");
        w.textElement("when", *when);
        w.endElement();
    }
    w.startElement("ExtendedData");
    data(w, "index", std::to_string(i));
    optionalData(w, "eta_h", wp.eta_h);
    if (when)
        data(w, "eta_utc", *when);
    if (i + 1 < route.waypoints.size()) {
        optionalData(w, "speed_kn", wp.speed_kn);
        optionalData(w, "speedMin_kn", wp.speedMin_kn);
        optionalData(w, "speedMax_kn", wp.speedMax_kn);
        optionalData(w, "stw_kn", wp.stw_kn);
        optionalData(w, "rpm", wp.rpm);
        optionalData(w, "power_kw", wp.power_kw);
        optionalData(w, "fuel_t", wp.fuel_t);
        data(w, "geometry_to_next", wp.geometryToNext == LegLineType::Orthodrome ? "Orthodrome" : "Loxodrome");
    }
    w.endElement();
    w.startElement("Point");
    w.textElement("coordinates", schemaLongitudeText(wp.position.lon_deg) + "," + trimmedFixedText(wp.position.lat_deg));
    w.endElement();
    w.endElement();
}

} // namespace

std::string kmlText(const Route& route)
{
    XmlWriter w;
    w.startElement("kml");
    w.attribute("xmlns", "http://www.opengis.net/kml/2.2");
    w.startElement("Document");
    w.textElement("name", route.name.empty() ? std::string("route") : route.name);
    w.startElement("ExtendedData");
    data(w, "strategy", route.strategy);
    data(w, "ship", route.ship);
    data(w, "departureTime", route.departureTimeIso);
    for (const auto& [key, value] : route.provenance)
        data(w, "provenance." + key, value);
    w.endElement();
    writeTrack(w, route);
    for (std::size_t i = 0; i < route.waypoints.size(); ++i)
        writeWaypoint(w, route, i);
    w.endElement();
    w.endElement();
    return w.finish();
}

} // namespace passage::core

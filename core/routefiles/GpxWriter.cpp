#include "routefiles/NumberText.h"
#include "routefiles/PassageNamespace.h"
#include "routefiles/PassagePlanExtension.h"
#include "routefiles/RouteWriter.h"
#include "routefiles/XmlWriter.h"

namespace passage::core {
namespace {

void optionalValue(XmlWriter& w, const char* name, const std::optional<double>& value)
{
    if (value)
        w.textElement(passageName(name), trimmedFixedText(*value));
}

} // namespace

std::string gpxText(const Route& route)
{
    XmlWriter w;
    w.startElement("gpx");
    w.attribute("xmlns", "http://www.topografix.com/GPX/1/1");
    w.attribute(std::string("xmlns:") + kPassagePrefix, kPassageNamespace);
    w.attribute("xmlns:xsi", "http://www.w3.org/2001/XMLSchema-instance");
    w.attribute("xsi:schemaLocation", "http://www.topografix.com/GPX/1/1 http://www.topografix.com/GPX/1/1/gpx.xsd");
    w.attribute("version", "1.1");
    w.attribute("creator", "passage");
    if (!route.name.empty()) {
        w.startElement("metadata");
        w.textElement("name", route.name);
        w.endElement();
    }

    w.startElement("rte");
    if (!route.name.empty())
        w.textElement("name", route.name);
    if (!route.strategy.empty())
        w.textElement("desc", "Planned by passage, strategy " + route.strategy);
    w.startElement("extensions");
    writePassagePlan(w, route);
    w.endElement();

    // GPX has no leg element: a rtept carries the values of the leg that
    // starts at it.
    for (std::size_t i = 0; i < route.waypoints.size(); ++i) {
        const RouteWaypoint& wp = route.waypoints[i];
        w.startElement("rtept");
        w.attribute("lat", trimmedFixedText(wp.position.lat_deg));
        w.attribute("lon", schemaLongitudeText(wp.position.lon_deg));
        if (const std::optional<std::string> when = absoluteEta(route, i))
            w.textElement("time", *when);
        if (!wp.name.empty())
            w.textElement("name", wp.name);
        w.startElement("extensions");
        optionalValue(w, "eta_h", wp.eta_h);
        if (i + 1 < route.waypoints.size()) {
            optionalValue(w, "speed_kn", wp.speed_kn);
            optionalValue(w, "speedMin_kn", wp.speedMin_kn);
            optionalValue(w, "speedMax_kn", wp.speedMax_kn);
            optionalValue(w, "stw_kn", wp.stw_kn);
            optionalValue(w, "rpm", wp.rpm);
            optionalValue(w, "power_kw", wp.power_kw);
            optionalValue(w, "fuel_t", wp.fuel_t);
            w.textElement(passageName("geometry"),
                          wp.geometryToNext == LegLineType::Orthodrome ? "Orthodrome" : "Loxodrome");
        }
        w.endElement();
        w.endElement();
    }
    w.endElement();
    w.endElement();
    return w.finish();
}

} // namespace passage::core

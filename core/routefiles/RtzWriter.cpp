#include "routefiles/NumberText.h"
#include "routefiles/PassageNamespace.h"
#include "routefiles/PassagePlanExtension.h"
#include "routefiles/RouteWriter.h"
#include "routefiles/XmlWriter.h"

#include <algorithm>

namespace passage::core {
namespace {

constexpr const char* kRtz10Namespace = "http://www.cirm.org/RTZ/1/0";
constexpr const char* kRtz11Namespace = "http://www.cirm.org/RTZ/1/1";
constexpr const char* kRtz12Namespace = "http://www.cirm.org/RTZ/1/2";

/// RTZ 1.0's <extensions> takes any element directly; 1.1 wants each inside
/// an <extension manufacturer= name=> wrapper, whose content is lax.
template <typename Body>
void writeExtension(XmlWriter& w, bool rtz10, const char* name, Body&& body)
{
    w.startElement("extensions");
    if (!rtz10) {
        w.startElement("extension");
        w.attribute("manufacturer", "passage");
        w.attribute("name", name);
        w.attribute("version", "1");
    }
    body();
    if (!rtz10)
        w.endElement();
    w.endElement();
}

void optionalAttribute(XmlWriter& w, const char* name, const std::optional<double>& value)
{
    if (value)
        w.attribute(name, *value);
}

bool hasLegValues(const RouteWaypoint& wp)
{
    return wp.rpm || wp.stw_kn || wp.speed_kn || wp.power_kw || wp.fuel_t;
}

void writeRouteInfo(XmlWriter& w, const Route& route, bool rtz10)
{
    w.startElement("routeInfo");
    w.attribute("routeName", route.name.empty() ? std::string("passage route") : route.name);
    w.attribute("routeAuthor", "passage");
    w.attribute("routeStatus", "Planned by passage; check against charts before use");
    if (!route.ship.empty())
        w.attribute("vesselName", route.ship);
    if (!route.strategy.empty())
        w.attribute("optimizationMethod", route.strategy);
    writeExtension(w, rtz10, "plan", [&] { writePassagePlan(w, route); });
    w.endElement();
}

/// What RTZ has no attribute for: the waypoint's ETA in hours after
/// departure (exact, where RTZ times are whole seconds) and the engine values
/// of the leg ending at the waypoint, beside RTZ's own <leg>.
void writePassageExtension(XmlWriter& w, bool rtz10, const RouteWaypoint& wp, const RouteWaypoint* legStart)
{
    const bool withLeg = legStart && hasLegValues(*legStart);
    if (!wp.eta_h && !withLeg)
        return;
    writeExtension(w, rtz10, "waypoint", [&] {
        if (wp.eta_h) {
            w.startElement(passageName("waypoint"));
            w.attribute("eta_h", *wp.eta_h);
            w.endElement();
        }
        if (withLeg) {
            w.startElement(passageName("leg"));
            optionalAttribute(w, "rpm", legStart->rpm);
            optionalAttribute(w, "stw_kn", legStart->stw_kn);
            optionalAttribute(w, "sog_kn", legStart->speed_kn);
            optionalAttribute(w, "power_kw", legStart->power_kw);
            optionalAttribute(w, "fuel_t", legStart->fuel_t);
            w.endElement();
        }
    });
}

void writeWaypoints(XmlWriter& w, const Route& route, bool rtz10, bool rtz12)
{
    const auto& wps = route.waypoints;
    w.startElement("waypoints");
    for (std::size_t i = 0; i < wps.size(); ++i) {
        w.startElement("waypoint");
        w.attribute("id", std::to_string(i));
        // RTZ 1.2 requires a waypoint revision, increased on every change:
        // a route as planned is at its first.
        if (rtz12)
            w.attribute("revision", "0");
        if (!wps[i].name.empty())
            w.attribute("name", wps[i].name);
        w.startElement("position");
        w.attribute("lat", trimmedFixedText(wps[i].position.lat_deg));
        w.attribute("lon", schemaLongitudeText(wps[i].position.lon_deg));
        w.endElement();
        // RTZ puts a leg's attributes on the waypoint that ends it; the first
        // waypoint has none.
        const RouteWaypoint* legStart = i > 0 ? &wps[i - 1] : nullptr;
        if (legStart) {
            w.startElement("leg");
            w.attribute("geometryType",
                        legStart->geometryToNext == LegLineType::Orthodrome ? "Orthodrome" : "Loxodrome");
            if (legStart->speedMin_kn)
                w.attribute("speedMin", std::max(0.0, *legStart->speedMin_kn));
            if (legStart->speedMax_kn)
                w.attribute("speedMax", std::max(0.0, *legStart->speedMax_kn));
            w.endElement();
        }
        writePassageExtension(w, rtz10, wps[i], legStart);
        w.endElement();
    }
    w.endElement();
}

void writeSchedule(XmlWriter& w, const Route& route, bool rtz10)
{
    const auto& wps = route.waypoints;
    bool any = false;
    for (std::size_t i = 0; i < wps.size(); ++i)
        any = any || absoluteEta(route, i) || wps[i].speed_kn;
    if (!any)
        return;
    w.startElement("schedules");
    w.startElement("schedule");
    w.attribute("id", "1");
    w.attribute("name", route.strategy.empty() ? std::string("passage") : "passage " + route.strategy);
    w.startElement("calculated");
    for (std::size_t i = 0; i < wps.size(); ++i) {
        // RTZ 1.0's schema spells the element "sheduleElement"; 1.1 fixed it.
        w.startElement(rtz10 ? "sheduleElement" : "scheduleElement");
        w.attribute("waypointId", std::to_string(i));
        const std::optional<std::string> when = absoluteEta(route, i);
        if (when)
            w.attribute(i == 0 ? "etd" : "eta", *when);
        if (i > 0 && wps[i - 1].speed_kn)
            w.attribute("speed", std::max(0.0, *wps[i - 1].speed_kn));
        w.endElement();
    }
    w.endElement();
    w.endElement();
    w.endElement();
}

} // namespace

std::string rtzText(const Route& route, RouteFormat rtzVersion)
{
    const bool rtz10 = rtzVersion == RouteFormat::Rtz10;
    const bool rtz12 = rtzVersion == RouteFormat::Rtz12;
    XmlWriter w;
    w.startElement("route");
    w.attribute("xmlns", rtz10 ? kRtz10Namespace : rtz12 ? kRtz12Namespace : kRtz11Namespace);
    w.attribute(std::string("xmlns:") + kPassagePrefix, kPassageNamespace);
    w.attribute("version", rtz10 ? "1.0" : rtz12 ? "1.2" : "1.1");
    writeRouteInfo(w, route, rtz10);
    writeWaypoints(w, route, rtz10, rtz12);
    writeSchedule(w, route, rtz10);
    w.endElement();
    return w.finish();
}

} // namespace passage::core

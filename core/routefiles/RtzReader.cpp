#include "routefiles/FormatReaders.h"
#include "util/UtcTime.h"
#include "routefiles/NumberText.h"
#include "routefiles/PassageNamespace.h"
#include "routefiles/PassagePlanExtension.h"
#include "routefiles/XmlDocument.h"
#include "util/Error.h"

#include <cmath>
#include <map>

namespace passage::core {
namespace {

/// A whole number from 0 to 2^53 (exact in a double). Casting a larger one
/// to long long is undefined (found by fuzz_rtz: an id of 3.3e42).
bool isWholeNonNegative(double x)
{
    return x >= 0.0 && x <= 9007199254740992.0 && std::floor(x) == x;
}

const char* const kRtzNamespaces[] = {"http://www.cirm.org/RTZ/1/0", "http://www.cirm.org/RTZ/1/1",
                                      "http://www.cirm.org/RTZ/1/2"};

bool isRtzNamespace(const std::string& ns)
{
    for (const char* known : kRtzNamespaces)
        if (ns == known)
            return true;
    return false;
}

std::optional<LegLineType> geometryAttribute(const XmlDocument& doc, const xmlNode* leg, const std::string& what)
{
    const std::optional<std::string> text = attributeText(leg, "geometryType");
    if (!text)
        return std::nullopt;
    if (*text == "Orthodrome")
        return LegLineType::Orthodrome;
    if (*text == "Loxodrome")
        return LegLineType::Loxodrome;
    throw InputError(doc.place(leg) + what + ": geometryType '" + *text + "', expected Loxodrome or Orthodrome");
}

std::optional<std::string> timeAttribute(const XmlDocument& doc, const xmlNode* node, const char* name,
                                         const std::string& what)
{
    const std::optional<std::string> text = attributeText(node, name);
    if (!text)
        return std::nullopt;
    const std::optional<UtcTime> t_s = parseUtcTime(*text);
    if (!t_s)
        throw InputError(doc.place(node) + what + ": " + name + " '" + *text
                         + "', expected an ISO 8601 date and time such as 2026-12-14T18:00:00Z");
    return formatUtcTime(*t_s);
}

void requireValidityInOrder(const XmlDocument& doc, const xmlNode* info)
{
    const std::optional<std::string> start = timeAttribute(doc, info, "validityPeriodStart", "routeInfo");
    const std::optional<std::string> stop = timeAttribute(doc, info, "validityPeriodStop", "routeInfo");
    if (start && stop && parseUtcTime(*start)->epochSeconds() > parseUtcTime(*stop)->epochSeconds())
        throw InputError(doc.place(info) + "routeInfo: validityPeriodStart " + *start + " is after validityPeriodStop " +
                         *stop + ", expected the period to start before it stops");
}

/// A schedule's figures (RTZ schedule elements): speeds are not negative,
/// directions are bearings 0-360°.
void requireScheduleFiguresInRange(const XmlDocument& doc, const xmlNode* element, const std::string& what)
{
    for (const char* speed : {"speed", "speedWindow", "windSpeed", "currentSpeed"})
        if (const auto v = doc.number(element, speed, what); v && !(*v >= 0.0))
            throw InputError(doc.place(element) + what + ": " + speed + " " + *attributeText(element, speed) +
                             ", expected a speed of 0 or more");
    for (const char* direction : {"windDirection", "currentDirection"})
        if (const auto v = doc.number(element, direction, what); v && !(*v >= 0.0 && *v <= 360.0))
            throw InputError(doc.place(element) + what + ": " + direction + " " + *attributeText(element, direction) +
                             ", expected a bearing from 0 to 360 degrees");
}

void readRouteInfo(const XmlDocument& doc, const xmlNode* info, Route& route)
{
    requireValidityInOrder(doc, info);
    route.name = attributeText(info, "routeName").value_or("");
    route.ship = attributeText(info, "vesselName").value_or("");
    route.strategy = attributeText(info, "optimizationMethod").value_or("");
    readPassagePlan(doc, info, route);
}

/// Reads the leg attributes of an RTZ <leg> (the leg ending at waypoint
/// `index`) into the waypoint that starts it.
void readLeg(const XmlDocument& doc, const xmlNode* leg, RouteWaypoint& legStart, const std::string& what)
{
    if (const auto g = geometryAttribute(doc, leg, what))
        legStart.geometryToNext = *g;
    if (const auto v = doc.number(leg, "speedMin", what))
        legStart.speedMin_kn = v;
    if (const auto v = doc.number(leg, "speedMax", what))
        legStart.speedMax_kn = v;
}

void readPassageLeg(const XmlDocument& doc, const xmlNode* ext, RouteWaypoint& legStart, const std::string& what)
{
    legStart.rpm = doc.number(ext, "rpm", what);
    legStart.stw_kn = doc.number(ext, "stw_kn", what);
    if (const auto v = doc.number(ext, "sog_kn", what))
        legStart.speed_kn = v;
    legStart.power_kw = doc.number(ext, "power_kw", what);
    legStart.fuel_t = doc.number(ext, "fuel_t", what);
}

/// Waypoints in file order, and the index of each waypoint id.
std::map<long long, std::size_t> readWaypoints(const XmlDocument& doc, const xmlNode* waypoints, Route& route)
{
    LegLineType defaultGeometry = LegLineType::Loxodrome;  // RTZ's default when a leg says nothing
    if (const xmlNode* def = firstChildElement(waypoints, "defaultWaypoint"))
        if (const xmlNode* leg = firstChildElement(def, "leg"))
            defaultGeometry = geometryAttribute(doc, leg, "defaultWaypoint").value_or(defaultGeometry);

    std::map<long long, std::size_t> indexOfId;
    const std::vector<xmlNode*> nodes = childElements(waypoints, "waypoint");
    route.waypoints.resize(nodes.size());
    for (RouteWaypoint& wp : route.waypoints)
        wp.geometryToNext = defaultGeometry;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const xmlNode* node = nodes[i];
        const std::string what = "waypoint " + std::to_string(i);
        const std::optional<std::string> idText = attributeText(node, "id");
        const std::optional<double> id = idText ? parseNumber(*idText) : std::nullopt;
        if (!id || !isWholeNonNegative(*id))
            throw InputError(doc.place(node) + what + ": id '" + idText.value_or("")
                             + "', expected a non-negative integer");
        if (!indexOfId.emplace(static_cast<long long>(*id), i).second)
            throw InputError(doc.place(node) + what + ": id " + *idText + " is used twice, expected unique ids");
        if (const std::optional<std::string> revision = attributeText(node, "revision")) {
            const std::optional<double> r = parseNumber(*revision);
            if (!r || !isWholeNonNegative(*r))
                throw InputError(doc.place(node) + what + ": revision '" + *revision +
                                 "', expected a non-negative integer");
        }
        RouteWaypoint& wp = route.waypoints[i];
        wp.name = attributeText(node, "name").value_or("");
        const xmlNode* position = firstChildElement(node, "position");
        if (!position)
            throw InputError(doc.place(node) + what + " (id " + *idText + "): no <position>, expected one");
        const std::optional<double> lat = doc.number(position, "lat", what);
        const std::optional<double> lon = doc.number(position, "lon", what);
        if (!lat || !lon)
            throw InputError(doc.place(position) + what + " (id " + *idText
                             + "): <position> needs attributes lat and lon in degrees");
        wp.position = checkedPosition(*lat, *lon, doc.place(position) + what + " (id " + *idText + "): ");
        if (i > 0)
            if (const xmlNode* leg = firstChildElement(node, "leg"))
                readLeg(doc, leg, route.waypoints[i - 1], what);
        const xmlNode* ext = firstChildElement(node, "extensions");
        for (const xmlNode* e : descendantsInNamespace(ext, kPassageNamespace, "waypoint"))
            wp.eta_h = doc.number(e, "eta_h", what);
        if (i > 0)
            for (const xmlNode* e : descendantsInNamespace(ext, kPassageNamespace, "leg"))
                readPassageLeg(doc, e, route.waypoints[i - 1], what);
    }
    return indexOfId;
}

/// The first schedule: RTZ files with several (manual and optimised, say)
/// put the one to sail first.
const xmlNode* firstSchedule(const xmlNode* schedules)
{
    for (const xmlNode* s : childElements(schedules, "schedule"))
        if (firstChildElement(s, "calculated") || firstChildElement(s, "manual"))
            return s;
    return nullptr;
}

void readSchedule(const XmlDocument& doc, const xmlNode* schedules, const std::map<long long, std::size_t>& indexOfId,
                  Route& route)
{
    // Every schedule's figures are checked, though only the first is sailed.
    for (const xmlNode* each : childElements(schedules, "schedule"))
        for (const char* part : {"manual", "calculated"})
            for (const char* name : {"scheduleElement", "sheduleElement"})
                for (const xmlNode* e : childElements(firstChildElement(each, part), name))
                    requireScheduleFiguresInRange(doc, e, "schedule element");
    const xmlNode* schedule = firstSchedule(schedules);
    if (!schedule)
        return;
    // Manual values (the speeds a navigator set) first, then the calculated
    // ones, which take precedence where both give a value.
    std::vector<xmlNode*> elements;
    for (const char* part : {"manual", "calculated"}) {
        const xmlNode* list = firstChildElement(schedule, part);
        for (xmlNode* e : childElements(list, "scheduleElement"))
            elements.push_back(e);
        // RTZ 1.0's schema spells it "sheduleElement".
        for (xmlNode* e : childElements(list, "sheduleElement"))
            elements.push_back(e);
    }
    for (const xmlNode* e : elements) {
        const std::optional<double> id = doc.number(e, "waypointId", "schedule element");
        const bool integral = id && isWholeNonNegative(*id);
        const auto found = integral ? indexOfId.find(static_cast<long long>(*id)) : indexOfId.end();
        if (found == indexOfId.end())
            throw InputError(doc.place(e) + "schedule element: waypointId '"
                             + attributeText(e, "waypointId").value_or("") + "', expected the id of a waypoint");
        const std::size_t i = found->second;
        const std::string what = "schedule element for waypoint " + std::to_string(i);
        RouteWaypoint& wp = route.waypoints[i];
        const std::optional<std::string> eta = timeAttribute(doc, e, "eta", what);
        const std::optional<std::string> etd = timeAttribute(doc, e, "etd", what);
        // The first waypoint is left at its ETD; later ones are reached at their ETA.
        const std::optional<std::string> when = i == 0 ? (etd ? etd : eta) : (eta ? eta : etd);
        if (when)
            wp.etaUtc = when;
        if (i > 0)
            if (const auto speed = doc.number(e, "speed", what))
                route.waypoints[i - 1].speed_kn = speed;
    }
}

} // namespace

Route rtzRouteFromText(const std::string& text, const std::string& where)
{
    const XmlDocument doc(text, where);
    const xmlNode* root = doc.root();
    const std::string ns = namespaceOf(root);
    if (localName(root) != "route")
        throw InputError(doc.place(root) + "root element <" + localName(root) + ">, expected <route> of RTZ");
    if (!isRtzNamespace(ns))
        throw InputError(doc.place(root) + "<route> in namespace '" + ns
                         + "', expected RTZ's http://www.cirm.org/RTZ/1/0, 1/1 or 1/2");
    Route route;
    if (const xmlNode* info = firstChildElement(root, "routeInfo"))
        readRouteInfo(doc, info, route);
    else
        throw InputError(doc.place(root) + "no <routeInfo>, expected one");
    const xmlNode* waypoints = firstChildElement(root, "waypoints");
    if (!waypoints)
        throw InputError(doc.place(root) + "no <waypoints>, expected at least 2 waypoints");
    const std::map<long long, std::size_t> indexOfId = readWaypoints(doc, waypoints, route);
    if (const xmlNode* schedules = firstChildElement(root, "schedules"))
        readSchedule(doc, schedules, indexOfId, route);
    return route;
}

} // namespace passage::core

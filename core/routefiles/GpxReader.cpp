#include "routefiles/FormatReaders.h"
#include "util/UtcTime.h"
#include "routefiles/PassageNamespace.h"
#include "routefiles/PassagePlanExtension.h"
#include "routefiles/XmlDocument.h"
#include "util/Error.h"

namespace passage::core {
namespace {

std::optional<double> passageValue(const XmlDocument& doc, const xmlNode* ext, const char* name, const std::string& what)
{
    const std::vector<xmlNode*> found = descendantsInNamespace(ext, kPassageNamespace, name);
    if (found.empty())
        return std::nullopt;
    return doc.numberText(found.front(), what + " " + name);
}

RouteWaypoint readPoint(const XmlDocument& doc, const xmlNode* pt, std::size_t index)
{
    // Built step by step: GCC 12 warns falsely (-Wrestrict) on "<" + std::string.
    std::string what = "<";
    what += localName(pt);
    what += "> " + std::to_string(index);
    const std::optional<double> lat = doc.number(pt, "lat", what);
    const std::optional<double> lon = doc.number(pt, "lon", what);
    if (!lat || !lon)
        throw InputError(doc.place(pt) + what + ": needs attributes lat and lon in degrees");
    RouteWaypoint wp;
    wp.position = checkedPosition(*lat, *lon, doc.place(pt) + what + ": ");
    if (const xmlNode* name = firstChildElement(pt, "name"))
        wp.name = elementText(name);
    if (const xmlNode* time = firstChildElement(pt, "time")) {
        const std::string text = elementText(time);
        const std::optional<UtcTime> t_s = parseUtcTime(text);
        if (!t_s)
            throw InputError(doc.place(time) + what + ": <time> '" + text
                             + "', expected an ISO 8601 UTC time such as 2026-12-14T18:00:00Z");
        wp.etaUtc = formatUtcTime(*t_s);
    }
    if (const xmlNode* ext = firstChildElement(pt, "extensions")) {
        wp.eta_h = passageValue(doc, ext, "eta_h", what);
        wp.speed_kn = passageValue(doc, ext, "speed_kn", what);
        wp.speedMin_kn = passageValue(doc, ext, "speedMin_kn", what);
        wp.speedMax_kn = passageValue(doc, ext, "speedMax_kn", what);
        wp.stw_kn = passageValue(doc, ext, "stw_kn", what);
        wp.rpm = passageValue(doc, ext, "rpm", what);
        wp.power_kw = passageValue(doc, ext, "power_kw", what);
        wp.fuel_t = passageValue(doc, ext, "fuel_t", what);
        const std::vector<xmlNode*> g = descendantsInNamespace(ext, kPassageNamespace, "geometry");
        if (!g.empty())
            wp.geometryToNext = elementText(g.front()) == "Loxodrome" ? LegLineType::Loxodrome : LegLineType::Orthodrome;
    }
    return wp;
}

} // namespace

Route gpxRouteFromText(const std::string& text, const std::string& where)
{
    const XmlDocument doc(text, where);
    const xmlNode* root = doc.root();
    const std::string ns = namespaceOf(root);
    if (localName(root) != "gpx")
        throw InputError(doc.place(root) + "root element <" + localName(root) + ">, expected <gpx>");
    if (ns != "http://www.topografix.com/GPX/1/1" && ns != "http://www.topografix.com/GPX/1/0")
        throw InputError(doc.place(root) + "<gpx> in namespace '" + ns
                         + "', expected http://www.topografix.com/GPX/1/1 (or 1/0)");
    Route route;
    std::vector<const xmlNode*> points;
    if (const xmlNode* rte = firstChildElement(root, "rte")) {
        if (const xmlNode* name = firstChildElement(rte, "name"))
            route.name = elementText(name);
        readPassagePlan(doc, firstChildElement(rte, "extensions"), route);
        for (const xmlNode* pt : childElements(rte, "rtept"))
            points.push_back(pt);
    } else if (const xmlNode* trk = firstChildElement(root, "trk")) {
        // A track sailed (or drawn) as a route: its segments joined in order.
        if (const xmlNode* name = firstChildElement(trk, "name"))
            route.name = elementText(name);
        for (const xmlNode* seg : childElements(trk, "trkseg"))
            for (const xmlNode* pt : childElements(seg, "trkpt"))
                points.push_back(pt);
    } else {
        throw InputError(doc.place(root) + "no <rte> or <trk>, expected a route of <rtept>s or a track of <trkpt>s");
    }
    if (route.name.empty())
        if (const xmlNode* meta = firstChildElement(root, "metadata"))
            if (const xmlNode* name = firstChildElement(meta, "name"))
                route.name = elementText(name);
    for (std::size_t i = 0; i < points.size(); ++i)
        route.waypoints.push_back(readPoint(doc, points[i], i));
    return route;
}

} // namespace passage::core

#include "routefiles/AntimeridianSplit.h"
#include "routefiles/FormatReaders.h"
#include "routefiles/NumberText.h"
#include "routefiles/XmlDocument.h"
#include "util/Error.h"

#include <map>
#include <sstream>

namespace passage::core {
namespace {

constexpr const char* kKmlNamespace = "http://www.opengis.net/kml/2.2";

/// OGC KML 2.2, or Google's earlier namespaces that Google Earth still writes
/// in old files.
bool isKmlNamespace(const std::string& ns)
{
    return ns == kKmlNamespace || ns.rfind("http://earth.google.com/kml/2.", 0) == 0;
}

std::vector<LatLon> readCoordinates(const XmlDocument& doc, const xmlNode* node, const std::string& what)
{
    std::vector<LatLon> points;
    std::istringstream tuples(elementText(node));
    std::string tuple;
    while (tuples >> tuple) {
        const std::size_t c1 = tuple.find(',');
        const std::size_t c2 = c1 == std::string::npos ? std::string::npos : tuple.find(',', c1 + 1);
        const std::optional<double> lon = parseNumber(tuple.substr(0, c1));
        const std::optional<double> lat = c1 == std::string::npos ? std::nullopt
                                                                  : parseNumber(tuple.substr(c1 + 1, c2 - c1 - 1));
        if (!lon || !lat)
            throw InputError(doc.place(node) + what + ": coordinates '" + tuple + "', expected lon,lat[,alt]");
        points.push_back(checkedPosition(*lat, *lon, doc.place(node) + what + ": "));
    }
    return points;
}

std::map<std::string, std::string> extendedData(const xmlNode* placemark)
{
    std::map<std::string, std::string> values;
    for (const xmlNode* d : childElements(firstChildElement(placemark, "ExtendedData"), "Data"))
        if (const auto name = attributeText(d, "name"))
            values[*name] = elementText(firstChildElement(d, "value"));
    return values;
}

std::optional<double> dataNumber(const XmlDocument& doc, const xmlNode* placemark,
                                 const std::map<std::string, std::string>& values, const char* name,
                                 const std::string& what)
{
    const auto found = values.find(name);
    if (found == values.end() || found->second.empty())
        return std::nullopt;
    const std::optional<double> value = parseNumber(found->second);
    if (!value)
        throw InputError(doc.place(placemark) + what + ": Data '" + name + "' is '" + found->second
                         + "', expected a number");
    return value;
}

void collectPlacemarks(const xmlNode* node, std::vector<const xmlNode*>& out)
{
    for (const xmlNode* c = node->children; c; c = c->next) {
        if (c->type != XML_ELEMENT_NODE)
            continue;
        if (localName(c) == "Placemark")
            out.push_back(c);
        else
            collectPlacemarks(c, out);
    }
}

} // namespace

Route kmlRouteFromText(const std::string& text, const std::string& where)
{
    const XmlDocument doc(text, where);
    const xmlNode* root = doc.root();
    if (localName(root) != "kml" || !isKmlNamespace(namespaceOf(root)))
        throw InputError(doc.place(root) + "root element <" + localName(root) + "> in namespace '" + namespaceOf(root)
                         + "', expected <kml> in " + kKmlNamespace);
    Route route;
    const xmlNode* document = firstChildElement(root, "Document");
    if (document) {
        if (const xmlNode* name = firstChildElement(document, "name"))
            route.name = elementText(name);
        const std::map<std::string, std::string> meta = extendedData(document);
        for (const auto& [key, value] : meta) {
            if (key == "strategy")
                route.strategy = value;
            else if (key == "ship")
                route.ship = value;
            else if (key == "departureTime")
                route.departureTimeIso = value;
            else if (key.rfind("provenance.", 0) == 0)
                route.provenance.emplace_back(key.substr(11), value);
        }
    }
    std::vector<const xmlNode*> placemarks;
    collectPlacemarks(root, placemarks);
    std::vector<RouteWaypoint> fromPoints;
    std::vector<std::vector<LatLon>> lineParts;
    for (std::size_t p = 0; p < placemarks.size(); ++p) {
        const xmlNode* pm = placemarks[p];
        const std::string what = "Placemark " + std::to_string(p);
        if (const xmlNode* point = firstChildElement(pm, "Point")) {
            const std::vector<LatLon> pos = readCoordinates(doc, firstChildElement(point, "coordinates"), what);
            if (pos.size() != 1)
                throw InputError(doc.place(point) + what + ": a Point with " + std::to_string(pos.size())
                                 + " positions, expected 1");
            const std::map<std::string, std::string> values = extendedData(pm);
            RouteWaypoint wp;
            wp.position = pos.front();
            if (const xmlNode* name = firstChildElement(pm, "name"))
                wp.name = elementText(name);
            wp.eta_h = dataNumber(doc, pm, values, "eta_h", what);
            if (const auto eta = values.find("eta_utc"); eta != values.end() && !eta->second.empty())
                wp.etaUtc = eta->second;
            else if (const xmlNode* when = firstChildElement(firstChildElement(pm, "TimeStamp"), "when"))
                wp.etaUtc = elementText(when);
            wp.speed_kn = dataNumber(doc, pm, values, "speed_kn", what);
            wp.speedMin_kn = dataNumber(doc, pm, values, "speedMin_kn", what);
            wp.speedMax_kn = dataNumber(doc, pm, values, "speedMax_kn", what);
            wp.stw_kn = dataNumber(doc, pm, values, "stw_kn", what);
            wp.rpm = dataNumber(doc, pm, values, "rpm", what);
            wp.power_kw = dataNumber(doc, pm, values, "power_kw", what);
            wp.fuel_t = dataNumber(doc, pm, values, "fuel_t", what);
            if (const auto g = values.find("geometry_to_next"); g != values.end() && g->second == "Loxodrome")
                wp.geometryToNext = LegLineType::Loxodrome;
            fromPoints.push_back(std::move(wp));
        } else if (lineParts.empty()) {
            std::vector<const xmlNode*> lines;
            if (const xmlNode* multi = firstChildElement(pm, "MultiGeometry"))
                for (const xmlNode* l : childElements(multi, "LineString"))
                    lines.push_back(l);
            if (const xmlNode* l = firstChildElement(pm, "LineString"))
                lines.push_back(l);
            for (const xmlNode* l : lines)
                lineParts.push_back(readCoordinates(doc, firstChildElement(l, "coordinates"), what));
        }
    }
    // Point placemarks carry names and the schedule; a line alone gives positions.
    if (fromPoints.size() >= 2 || lineParts.empty()) {
        route.waypoints = std::move(fromPoints);
    } else {
        for (const LatLon& p : joinAntimeridianParts(lineParts)) {
            RouteWaypoint wp;
            wp.position = p;
            route.waypoints.push_back(wp);
        }
    }
    return route;
}

} // namespace passage::core

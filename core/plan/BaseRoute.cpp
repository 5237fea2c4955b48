#include "plan/BaseRoute.h"

#include "geo/Geodesy.h"
#include "land/LandEdits.h"
#include "util/Error.h"
#include "util/NumberFormat.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <list>
#include <mutex>

namespace passage::core {
namespace {

/// The canal cut is this wide: a geodesic along the canal's centre line stays
/// inside it (core/land/LandEdits.h), and it is narrower than any canal.
constexpr double kCanalCutWidth_m = 300.0;
/// How far an end may be moved to reach the sea, nm.
constexpr double kMaxEndMove_nm = 30.0;

ShipDimensions dimensionsOf(const ShipModel& ship)
{
    // The ship model knows its length between perpendiculars, not overall;
    // canal limits are on length overall, which is a few % longer.
    return ShipDimensions{ship.lpp_m, ship.beam_m, ship.draught_m};
}

std::string resolved(const Voyage& v, const std::string& name)
{
    std::filesystem::path p(name);
    if (p.is_relative() && !v.baseDirectory.empty())
        p = std::filesystem::path(v.baseDirectory) / p;
    return p.lexically_normal().string();
}

/// The user's closed areas, read from their files; errors name the key.
std::vector<LandPolygon> userAreas(const Voyage& v, std::vector<PlanArea>& drawn)
{
    std::vector<LandPolygon> areas;
    for (size_t i = 0; i < v.seaRoute.closedAreas.size(); ++i) {
        const std::string path = resolved(v, v.seaRoute.closedAreas[i]);
        std::vector<LandPolygon> polygons;
        try {
            polygons = readAreaPolygons(path);
        } catch (const InputError& e) {
            throw InputError("sea_route.closed_areas[" + std::to_string(i) + "]: " + e.what());
        }
        for (const LandPolygon& p : polygons) {
            drawn.push_back({std::filesystem::path(path).filename().string(), p});
            areas.push_back(p);
        }
    }
    return areas;
}

std::vector<CanalLink> canalLinks(const SeaPassages& passages)
{
    std::vector<CanalLink> links;
    for (const Canal& c : passages.canals())
        links.push_back({c.id, c.path});
    return links;
}

bool closedByUser(const Voyage& v, const std::string& id)
{
    return std::find(v.seaRoute.closed.begin(), v.seaRoute.closed.end(), id) != v.seaRoute.closed.end();
}

/// Why the ship cannot pass, in one clause: the first limit it exceeds.
std::string firstReason(const std::string& reasons)
{
    return reasons.substr(0, reasons.find("; "));
}

std::string whyClosed(const Voyage& v, const std::string& id, const std::string& shipReasons)
{
    if (closedByUser(v, id))
        return "closed in the voyage (sea_route.closed)";
    return shipReasons.empty() ? std::string() : "the ship does not fit: " + firstReason(shipReasons);
}

/// The canals for the map, and the centre lines of those to cut open.
std::vector<std::vector<LatLon>> describeCanals(const Voyage& v, const SeaPassages& passages, VoyageSea& sea)
{
    std::vector<std::vector<LatLon>> open;
    const ShipDimensions ship = dimensionsOf(v.ship);
    for (const Canal& c : passages.canals()) {
        PlanCanal drawn{c.id, c.name, c.path, true, whyClosed(v, c.id, whyShipCannotPass(c, ship)), false};
        drawn.open = drawn.whyClosed.empty();
        if (drawn.open)
            open.push_back(c.path);
        else
            sea.closed.push_back({c.path, c.name + " closed: " + drawn.whyClosed});
        sea.canals.push_back(std::move(drawn));
    }
    return open;
}

void describeStraits(const Voyage& v, const SeaPassages& passages, VoyageSea& sea)
{
    for (const Strait& s : passages.straits()) {
        const std::string why = whyClosed(v, s.id, whyShipCannotPass(s, dimensionsOf(v.ship)));
        if (why.empty())
            continue;
        sea.closedAreas.push_back({s.name, s.closingArea});
        sea.closed.push_back({s.closingArea.front(), s.name + " closed: " + why});
    }
}

bool samePlace(const LatLon& a, const LatLon& b)
{
    return std::fabs(a.lat_deg - b.lat_deg) < 1e-9 && std::fabs(longitudeDifference(a.lon_deg, b.lon_deg)) < 1e-9;
}

double distance_nm(const LatLon& a, const LatLon& b)
{
    return geodesicInverse(a, b).distance_m / kMetresPerNauticalMile;
}

template <class T, class Same>
bool sameList(const std::vector<T>& a, const std::vector<T>& b, Same same)
{
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), same);
}

/// Vertex for vertex, exactly (samePlace() allows for rounding; a cache key must not).
bool sameLine(const std::vector<LatLon>& a, const std::vector<LatLon>& b)
{
    return sameList(a, b, [](const LatLon& p, const LatLon& q) { return p.lat_deg == q.lat_deg && p.lon_deg == q.lon_deg; });
}

/// The shipped land with the open canals cut and the closed areas added, for
/// the last few edits asked. The window plans again on every change, and
/// each edit re-indexes the whole 1:50m coast, which takes longer than a
/// static solve of the paper case. An entry is found only by the exact
/// inputs: the same shipped mask, the same canal lines and the same areas,
/// vertex for vertex; the oldest of kEditsKept goes when another comes.
LandMaskPtr editedLandFor(const LandMaskPtr& shipped, const std::vector<std::vector<LatLon>>& canals,
                          const std::vector<LandPolygon>& closed)
{
    constexpr size_t kEditsKept = 8;
    struct Edit {
        LandMaskPtr shipped;
        std::vector<std::vector<LatLon>> canals;
        std::vector<LandPolygon> closed;
        LandMaskPtr edited;
    };
    static std::mutex mutex;
    static std::list<Edit> recent;
    const auto matches = [&](const Edit& e) {
        return e.shipped == shipped && sameList(e.canals, canals, sameLine) &&
               sameList(e.closed, closed, [](const LandPolygon& p, const LandPolygon& q) {
                   return sameList(p, q, sameLine);
               });
    };
    {
        std::lock_guard<std::mutex> lock(mutex);
        if (const auto it = std::find_if(recent.begin(), recent.end(), matches); it != recent.end()) {
            recent.splice(recent.begin(), recent, it);
            return it->edited;
        }
    }
    // Built outside the lock, so plans of other voyages in other threads go on.
    auto edited = std::make_shared<const LandMask>(
        editedLandMask(*shipped, canals, kCanalCutWidth_m, closed, shipped->sourceName()));
    std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = std::find_if(recent.begin(), recent.end(), matches); it != recent.end())
        return it->edited;
    recent.push_front({shipped, canals, closed, edited});
    if (recent.size() > kEditsKept)
        recent.pop_back();
    return edited;
}

} // namespace

VoyageSea prepareVoyageSea(const Voyage& v, const LandMaskPtr& shippedLand)
{
    VoyageSea sea;
    const SeaPassages& passages = SeaPassages::shipped();
    PassageClosures closures;
    try {
        closures = closuresFor(passages, dimensionsOf(v.ship), v.seaRoute.closed);
    } catch (const InputError& e) {
        throw InputError(std::string("sea_route.closed: ") + e.what());
    }
    sea.closedCanals = closures.closedCanals;
    const std::vector<std::vector<LatLon>> openCanals = describeCanals(v, passages, sea);
    describeStraits(v, passages, sea);
    std::vector<LandPolygon> closed = closures.closedAreas;
    for (const LandPolygon& p : userAreas(v, sea.closedAreas))
        closed.push_back(p);
    if (!closed.empty())
        sea.closures = std::make_shared<const LandMask>(closed, "closed areas");
    sea.land = editedLandFor(shippedLand, openCanals, closed);
    sea.shippedLand = shippedLand;
    sea.canalLinks = canalLinks(passages);
    return sea;
}

const SeaGraph& VoyageSea::graph() const
{
    // The cache holds it for the life of the process; a VoyageSea is one
    // voyage's, so a plain pointer to the cached graph stays valid.
    return *SeaGraph::cached(shippedLand, canalLinks);
}

bool nearRoute(const std::vector<LatLon>& points, const std::vector<LatLon>& route, double radius_nm)
{
    return std::any_of(points.begin(), points.end(), [&](const LatLon& p) {
        return std::any_of(route.begin(), route.end(), [&](const LatLon& q) { return distance_nm(p, q) < radius_nm; });
    });
}

std::vector<std::string> closuresNear(const VoyageSea& sea, const std::vector<LatLon>& route, double radius_nm)
{
    std::vector<std::string> notes;
    for (const VoyageSea::Closure& c : sea.closed)
        if (nearRoute(c.where, route, radius_nm))
            notes.push_back(c.note);
    return notes;
}

bool legAtSea(const LandMask& land, const Voyage& v, const LatLon& a, const LatLon& b)
{
    const double safety_nm = v.landSafetyDistance_nm;
    if (safety_nm <= 0.0)
        return !land.segmentCrossesLand(a, b, 0.0);
    const bool fromPort = samePlace(a, v.departure.position);
    const bool toPort = samePlace(b, v.arrival.position);
    if (!fromPort && !toPort)
        return !land.segmentCrossesLand(a, b, safety_nm);
    if (land.segmentCrossesLand(a, b, 0.0))
        return false;
    const double length_nm = distance_nm(a, b);
    double f0 = fromPort ? safety_nm / length_nm : 0.0;
    double f1 = toPort ? 1.0 - safety_nm / length_nm : 1.0;
    if (f0 >= f1)
        return true;
    return !land.segmentCrossesLand(geodesicInterpolate(a, b, f0), geodesicInterpolate(a, b, f1), safety_nm);
}

bool nodeAtSea(const LandMask& land, const Voyage& v, const LatLon& p)
{
    if (land.isLand(p))
        return false;
    if (v.landSafetyDistance_nm <= 0.0 || samePlace(p, v.departure.position) || samePlace(p, v.arrival.position))
        return true;
    return land.distanceToLand_nm(p, v.landSafetyDistance_nm + 1.0) > v.landSafetyDistance_nm;
}

namespace {

std::string portLabel(const Port& p, const std::string& which)
{
    return which + (p.name.empty() ? "" : " '" + p.name + "'") + " at " + positionText(p.position, 3);
}

/// Moves one end to the sea when it must; the note, empty when it stays.
/// A via-point is a position the user wants passed: it is never moved.
std::string moveToSea(Port& port, const std::string& which, bool mayMove, const Voyage& v, const VoyageSea& sea)
{
    const LandMask& land = *sea.land;
    const bool onLand = land.isLand(port.position);
    const double safety_nm = v.landSafetyDistance_nm;
    const double off_nm = onLand ? 0.0 : land.distanceToLand_nm(port.position, safety_nm + 1.0);
    const bool nearCoast = safety_nm > 0.0 && off_nm < safety_nm;
    if (port.asGiven || !mayMove) {
        if (onLand)
            throw InputError(portLabel(port, which) + " is on land (" + land.sourceName() +
                             (mayMove ? ") and is to be kept as given (as_given)" : ")") +
                             "; expected a position at sea, e.g. off the port's entrance");
        return {};
    }
    if (!onLand && !nearCoast)
        return {};
    const std::optional<LatLon> sea_point = sea.graph().nearestReachableSea(port.position, safety_nm, kMaxEndMove_nm);
    if (!sea_point || land.isLand(*sea_point))
        throw InputError(portLabel(port, which) + " is " + (onLand ? "on land" : "at the coast") +
                         " and no sea joined to the ocean lies within " + fixedText(kMaxEndMove_nm, 0) +
                         " nm; expected a position at sea, e.g. off the port's entrance");
    const std::string note = portLabel(port, which) + " is " +
                             (onLand ? std::string("on land")
                                     : fixedText(off_nm, 1) + " nm off the coast, inside the " +
                                           fixedText(safety_nm, 1) + " nm kept off it") +
                             "; moved " + fixedText(distance_nm(port.position, *sea_point), 1) + " nm to " +
                             positionText(*sea_point, 3) + ", the nearest reachable point at sea";
    port.position = *sea_point;
    return note;
}

} // namespace

std::vector<std::string> moveEndsToSea(Voyage& v, const VoyageSea& sea)
{
    std::vector<std::string> notes;
    auto move = [&](Port& p, const std::string& which, bool mayMove) {
        if (std::string note = moveToSea(p, which, mayMove, v, sea); !note.empty())
            notes.push_back(std::move(note));
    };
    move(v.departure, "departure", true);
    for (size_t i = 0; i < v.via.size(); ++i)
        move(v.via[i], "via[" + std::to_string(i) + "]", false);
    move(v.arrival, "arrival", true);
    return notes;
}

namespace {

/// The great circle a → b is the piece when it is at sea, keeps the voyage's
/// distance off the coast and enters no closed area.
bool greatCircleAtSea(const Voyage& v, const VoyageSea& sea, const LatLon& a, const LatLon& b)
{
    return legAtSea(*sea.land, v, a, b);
}

void append(BaseRoute& route, const std::vector<LatLon>& points, const std::vector<double>& clearance,
            const std::vector<std::string>& canal)
{
    BaseLine& line = route.line;
    const bool first = line.points.empty();
    for (size_t i = first ? 0 : 1; i < points.size(); ++i) {
        const bool inCanal = (i > 0 && !canal[i - 1].empty()) || (i < canal.size() && !canal[i].empty());
        line.points.push_back(points[i]);
        line.pinned.push_back(inCanal || i == 0 || i + 1 == points.size() ? 1 : 0);
        if (i > 0)
            line.segmentClearance_nm.push_back(clearance[i - 1]);
    }
}

} // namespace

BaseRoute greatCircleBase(const Voyage& v)
{
    BaseRoute route;
    route.isGreatCircle = v.via.empty();
    route.line.safetyDistance_nm = v.landSafetyDistance_nm;
    std::vector<LatLon> points{v.departure.position};
    for (const Port& p : v.via)
        points.push_back(p.position);
    points.push_back(v.arrival.position);
    for (size_t i = 0; i + 1 < points.size(); ++i) {
        append(route, {points[i], points[i + 1]}, {v.landSafetyDistance_nm}, {std::string()});
        route.distance_nm += distance_nm(points[i], points[i + 1]);
    }
    return route;
}

BaseRoute planBaseRoute(const Voyage& v, const VoyageSea& sea)
{
    std::vector<const Port*> stops{&v.departure};
    for (const Port& p : v.via)
        stops.push_back(&p);
    stops.push_back(&v.arrival);
    auto stopName = [&](size_t s) {
        return s == 0 ? std::string("the departure")
                      : s + 1 == stops.size() ? std::string("the arrival") : "via[" + std::to_string(s - 1) + "]";
    };
    BaseRoute route;
    route.isGreatCircle = v.via.empty();
    route.line.safetyDistance_nm = v.landSafetyDistance_nm;
    for (size_t s = 0; s + 1 < stops.size(); ++s) {
        const LatLon& a = stops[s]->position;
        const LatLon& b = stops[s + 1]->position;
        if (greatCircleAtSea(v, sea, a, b)) {
            append(route, {a, b}, {v.landSafetyDistance_nm}, {std::string()});
            continue;
        }
        SeaRouteQuery q;
        q.from = a;
        q.to = b;
        q.coastDistance_nm = v.landSafetyDistance_nm;
        if (sea.closures)
            q.segmentBlocked = [mask = sea.closures](const LatLon& x, const LatLon& y) {
                return mask->segmentCrossesLand(x, y, 0.0);
            };
        q.closedCanals = sea.closedCanals;
        const SeaRoute found = sea.graph().route(q);
        if (!found.found)
            throw InputError("no sea route from " + portLabel(*stops[s], stopName(s)) + " to " +
                             portLabel(*stops[s + 1], stopName(s + 1)) + ": " + found.reason);
        route.isGreatCircle = false;
        append(route, found.points, found.segmentClearance_nm, found.segmentCanal);
        route.canals.insert(route.canals.end(), found.canals.begin(), found.canals.end());
    }
    for (size_t i = 0; i + 1 < route.line.points.size(); ++i)
        route.distance_nm += distance_nm(route.line.points[i], route.line.points[i + 1]);
    for (const std::string& id : route.canals)
        for (const PlanCanal& c : sea.canals)
            if (c.id == id)
                route.notes.push_back("the base route goes through the " + c.name);
    return route;
}

} // namespace passage::core

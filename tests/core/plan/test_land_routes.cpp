// Land on by default: routes keep to the sea, checked against the polygons
// themselves; the paper's corridor stays open; hard sea limits bind.
#include "support/SyntheticForecast.h"

#include "geo/Geodesy.h"
#include "land/LandMask.h"
#include "plan/BaseRoute.h"
#include "plan/PlanJson.h"
#include "plan/Planner.h"
#include "seaway/SeaPassages.h"
#include "util/Error.h"
#include "voyage/Voyage.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>

using namespace passage::core;

namespace {

const LandMask& naturalEarth()
{
    static const LandMask mask = LandMask::load(defaultLandPath());
    return mask;
}

/// Off Shionomisaki (Kii) to off Miyako (Sanriku): the great circle runs
/// over central Honshu; the sea route goes round Izu and Boso.
nlohmann::json acrossHonshu()
{
    nlohmann::json j = voyagePresetJson("paper");
    j["departure"] = {{"name", "off Kii"}, {"lat", 33.3}, {"lon", 135.5}};
    j["arrival"] = {{"name", "off Sanriku"}, {"lat", 40.0}, {"lon", 142.5}};
    j["time_limit_h"] = 48.0;
    j["strategies"] = {"fixed-rpm", "variable-rpm", "great-circle-fixed-rpm"};
    return j;
}

void expectAtSea(const StrategyResult& r)
{
    for (const Leg& leg : r.legs)
        EXPECT_FALSE(naturalEarth().segmentCrossesLand(leg.from, leg.to, 0.0))
            << r.name() << ": leg " << leg.from.lat_deg << "," << leg.from.lon_deg << " -> " << leg.to.lat_deg << ","
            << leg.to.lon_deg << " touches land";
}

/// The paper's BN (model.md §5, radians as printed), from the formula: the
/// degree numbers, east positive, fed to cos and sin as they stand.
double paperBeaufortByHand(const LatLon& p)
{
    const double lon = p.lon_deg >= 180.0 ? p.lon_deg - 360.0 : p.lon_deg;
    return std::clamp(3.0 + std::round(3.3 * std::cos(p.lat_deg) * std::sin(lon)), 0.0, 12.0);
}

/// Degrees east of `west`, in [0, 360).
double eastOf(double west_deg, double lon_deg) { return std::fmod(lon_deg - west_deg + 720.0, 360.0); }

} // namespace

/// Least distance, nm, from p to the polyline (sampled every nm).
double distanceToLine_nm(const LatLon& p, const std::vector<LatLon>& line)
{
    double least = 1e9;
    for (size_t i = 0; i + 1 < line.size(); ++i) {
        const double length_nm = geodesicInverse(line[i], line[i + 1]).distance_m / kMetresPerNauticalMile;
        const int n = std::max(1, static_cast<int>(std::ceil(length_nm)));
        for (int k = 0; k <= n; ++k)
            least = std::min(least, geodesicInverse(p, geodesicInterpolate(line[i], line[i + 1], double(k) / n)).distance_m /
                                        kMetresPerNauticalMile);
    }
    return least;
}

TEST(ForecastRouting, GreatCircleOverHonshuGivesWayToTheSeaRouteRoundIzuAndBoso)
{
    const Voyage v = voyageFromJson(acrossHonshu(), "across Honshu");
    ASSERT_EQ(v.land, "default");
    // The premise: the great circle does cross land.
    ASSERT_TRUE(naturalEarth().segmentCrossesLand(v.departure.position, v.arrival.position, 0.0));
    const Plan plan = Planner(v).run();
    EXPECT_FALSE(plan.baseRouteIsGreatCircle);
    for (const char* name : {"fixed-rpm", "variable-rpm", "base-route-fixed-rpm"}) {
        const StrategyResult* r = plan.find(name);
        ASSERT_NE(r, nullptr) << name;
        ASSERT_TRUE(r->feasible) << name << ": " << r->infeasibleReason;
        expectAtSea(*r);
        // Round Boso the route goes well east of the great circle's 137°E at 35°N.
        double eastmost = -180.0;
        for (const Leg& leg : r->legs)
            eastmost = std::max(eastmost, leg.to.lon_deg);
        EXPECT_GT(eastmost, 140.0) << name;
    }
    // The baseline sails the base route, and relative fuel is against it.
    const StrategyResult* base = plan.find("base-route-fixed-rpm");
    EXPECT_EQ(base->name(), "base-route-fixed-rpm");
    EXPECT_DOUBLE_EQ(base->relativeFuel_pct, 100.0);
    const double gc_nm = geodesicInverse(v.departure.position, v.arrival.position).distance_m / kMetresPerNauticalMile;
    EXPECT_GT(base->distance_nm, gc_nm + 50.0) << "round the peninsulas, not across them";
}

TEST(ForecastRouting, ANarrowCorridorFollowsTheBaseRoute)
{
    nlohmann::json j = acrossHonshu();
    j["grid"] = {{"stages", 40}, {"lateral_nodes", 2}, {"lateral_spacing_nm", 10.0}, {"max_lateral_step", 1}};
    const Plan plan = Planner(voyageFromJson(j, "narrow")).run();
    ASSERT_EQ(plan.results.size(), 3u);
    for (const auto& r : plan.results) {
        ASSERT_TRUE(r.feasible) << r.name() << ": " << r.infeasibleReason;
        // Two nodes a side 10 nm apart: every waypoint within 20 nm of the
        // base route (measured across it, so the bound is exact).
        for (const Leg& leg : r.legs)
            EXPECT_LE(distanceToLine_nm(leg.to, plan.baseRoute), 20.0 + 0.5) << r.name();
    }
}

TEST(ForecastRouting, DepartureOnLandIsMovedToTheSeaOrRefusedWhenKeptAsGiven)
{
    nlohmann::json j = voyagePresetJson("paper");
    j["departure"] = {{"name", "Boso"}, {"lat", 35.0}, {"lon", 140.0}}; // model.md §6: on the peninsula
    j["strategies"] = {"fixed-rpm"};
    const Plan plan = Planner(voyageFromJson(j, "test")).run();
    ASSERT_FALSE(naturalEarth().isLand(plan.voyage.departure.position));
    const double moved_nm =
        geodesicInverse({35.0, 140.0}, plan.voyage.departure.position).distance_m / kMetresPerNauticalMile;
    EXPECT_LT(moved_nm, 30.0);
    EXPECT_GE(naturalEarth().distanceToLand_nm(plan.voyage.departure.position), 2.0 * 0.99);
    bool noted = false;
    for (const std::string& n : plan.notes)
        noted = noted || (n.find("departure 'Boso' at 35.000N 140.000E is on land; moved") == 0 &&
                          n.find("the nearest reachable point at sea") != std::string::npos);
    EXPECT_TRUE(noted);
    EXPECT_TRUE(plan.find("fixed-rpm")->feasible);

    j["departure"]["as_given"] = true;
    try {
        Planner p(voyageFromJson(j, "test"));
        FAIL() << "no error for a departure on land kept as given";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("departure 'Boso' at 35.000N 140.000E is on land"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("as_given"), std::string::npos) << e.what();
    }
    // With land off the same voyage is accepted as it is.
    j["land"] = "none";
    EXPECT_NO_THROW(Planner(voyageFromJson(j, "test")));
}

TEST(ForecastRouting, PaperCaseWithLandOnHasAllFiveResultsFeasible)
{
    const Voyage v = voyageFromJson(voyagePresetJson("paper"), "paper");
    ASSERT_EQ(v.land, "default");
    const Plan plan = Planner(v).run();
    ASSERT_EQ(plan.results.size(), 5u);
    for (const auto& r : plan.results) {
        EXPECT_TRUE(r.feasible) << r.name() << ": " << r.infeasibleReason;
        expectAtSea(r);
    }
    bool landNote = false;
    for (const auto& n : plan.notes)
        landNote = landNote || n.rfind("land: ", 0) == 0;
    EXPECT_TRUE(landNote);
}

TEST(ForecastRouting, SafetyDistanceKeepsLegsOffTheCoastButLetsThePortsBeReached)
{
    // 5 nm off the coast, relaxed within 4 × 5 nm of the departure and the
    // arrival (SeaGraph's end zones, the corridor's port legs): off Kii the
    // departure is 13.7 nm off and the arrival far off, so the whole route
    // but its ends keeps the distance.
    nlohmann::json j = acrossHonshu();
    j["land_safety_distance_nm"] = 5.0;
    j["strategies"] = {"fixed-rpm", "variable-rpm"};
    const Voyage v = voyageFromJson(j, "safety");
    const Plan plan = Planner(v).run();
    for (const char* name : {"fixed-rpm", "variable-rpm"}) {
        const StrategyResult* r = plan.find(name);
        ASSERT_NE(r, nullptr);
        ASSERT_TRUE(r->feasible) << r->infeasibleReason;
        ASSERT_GE(r->legs.size(), 3u);
        for (const Leg& leg : r->legs)
            for (int k = 0; k <= 20; ++k) {
                const LatLon p = geodesicInterpolate(leg.from, leg.to, k / 20.0);
                const double fromEnds_nm =
                    std::min(geodesicInverse(p, v.departure.position).distance_m,
                             geodesicInverse(p, v.arrival.position).distance_m) / kMetresPerNauticalMile;
                if (fromEnds_nm > 4.0 * 5.0) {
                    EXPECT_GE(naturalEarth().distanceToLand_nm(p, 10.0), 5.0 * 0.99)
                        << name << ": " << p.lat_deg << ", " << p.lon_deg;
                }
            }
        expectAtSea(*r);
    }
}

TEST(ForecastRouting, BeaufortLimitClosesLegsAndSaysHowMany)
{
    nlohmann::json j = voyagePresetJson("paper");
    j["strategies"] = {"fixed-rpm", "variable-rpm"};
    j["limits"] = {{"max_beaufort", 5}};
    const Plan plan = Planner(voyageFromJson(j, "limits")).run();
    std::string note;
    for (const auto& n : plan.notes)
        if (n.find("max_beaufort") != std::string::npos)
            note = n;
    ASSERT_FALSE(note.empty());
    // The radians field reaches BN 6 across the corridor, so some legs close.
    EXPECT_EQ(note.find("excludes 0 "), std::string::npos) << note;
    for (const auto& r : plan.results)
        for (const Leg& leg : r.legs)
            EXPECT_LE(leg.beaufort, 5.0) << r.name();
    // Without the limit the paper routes do meet BN 6.
    const Plan free = Planner(voyageFromJson(voyagePresetJson("paper"), "paper")).run();
    double highest = 0.0;
    for (const auto& r : free.results)
        for (const Leg& leg : r.legs)
            highest = std::max(highest, leg.beaufort);
    EXPECT_GE(highest, 6.0);
}

TEST(ForecastRouting, BeaufortLimitSaysWhereItBindsAcross180)
{
    nlohmann::json j = voyagePresetJson("paper");
    j["strategies"] = {"fixed-rpm"};
    j["limits"] = {{"max_beaufort", 5}};
    // The count by hand below checks legs against the land alone.
    j["land_safety_distance_nm"] = 0.0;
    const Planner planner(voyageFromJson(j, "limits"));
    const Plan plan = planner.run();
    ASSERT_EQ(plan.limits.size(), 1u);
    const LimitReport& r = plan.limits[0];
    EXPECT_EQ(r.limit, "max_beaufort");
    EXPECT_EQ(r.value, 5.0);
    EXPECT_EQ(r.unit, "BN");
    EXPECT_EQ(r.stages, 40);
    EXPECT_EQ(r.legsClosedAlways, r.legsClosed); // the paper's sea holds still
    EXPECT_TRUE(std::isnan(r.fromHours));

    // The legs of the grid, worked out here: between usable nodes of
    // neighbouring stages at most max_lateral_step apart, off the land, and
    // closed where the formula gives BN 6 or more at the midpoint (the one
    // sample point of a paper leg). The corridor runs from 140.2E to
    // 237.3E (122.7W) in 0..360 longitudes, so there min and max are the span.
    const RouteGrid& grid = planner.grid();
    int legs = 0, closed = 0, stageFrom = 99, stageTo = -1;
    double south = 90.0, north = -90.0, west360 = 360.0, east360 = 0.0;
    bool eastOf180 = false, westOf180 = false;
    for (int k = 0; k < grid.stages(); ++k)
        for (int a = grid.minLateral(k); a <= grid.maxLateral(k); ++a)
            for (int b = grid.minLateral(k + 1); b <= grid.maxLateral(k + 1); ++b) {
                if (std::abs(a - b) > grid.maxLateralStep() || !grid.usable(k, a) || !grid.usable(k + 1, b) ||
                    naturalEarth().segmentCrossesLand(grid.node(k, a), grid.node(k + 1, b), 0.0))
                    continue;
                ++legs;
                const LatLon mid = geodesicInterpolate(grid.node(k, a), grid.node(k + 1, b), 0.5);
                if (paperBeaufortByHand(mid) <= 5.0)
                    continue;
                ++closed;
                stageFrom = std::min(stageFrom, k);
                stageTo = std::max(stageTo, k + 1);
                south = std::min(south, mid.lat_deg);
                north = std::max(north, mid.lat_deg);
                const double lon360 = mid.lon_deg < 0.0 ? mid.lon_deg + 360.0 : mid.lon_deg;
                west360 = std::min(west360, lon360);
                east360 = std::max(east360, lon360);
                (mid.lon_deg < 0.0 ? westOf180 : eastOf180) = true;
            }
    // Today: 289 of 3630 legs, stages 3 to 40, 34.5N-53.0N, 149.3E-123.7W.
    ASSERT_GT(closed, 0);
    EXPECT_EQ(r.legs, legs);
    EXPECT_EQ(r.legsClosed, closed);
    EXPECT_EQ(r.stageFrom, stageFrom);
    EXPECT_EQ(r.stageTo, stageTo);
    EXPECT_NEAR(r.southLat_deg, south, 1e-9);
    EXPECT_NEAR(r.northLat_deg, north, 1e-9);
    EXPECT_NEAR(r.westLon_deg, west360, 1e-9);
    EXPECT_NEAR(r.eastLon_deg, east360 - 360.0, 1e-9);
    // Closed legs lie both sides of 180°, so the span crosses it: it starts
    // in the east, ends in the west, and is narrower than half the globe (the
    // other way round it would hold Asia, Europe and America).
    ASSERT_TRUE(eastOf180 && westOf180);
    EXPECT_GT(r.westLon_deg, 0.0);
    EXPECT_LT(r.eastLon_deg, 0.0);
    EXPECT_LT(eastOf(r.westLon_deg, r.eastLon_deg), 180.0);
    // One point by hand: the great circle's leg from stage 27 to 28 has its
    // midpoint at 46.832N 151.885W, where 3.3 cos(46.832) sin(-151.885) =
    // 2.80 rounds to 3: BN 6. It lies inside every span reported.
    const LatLon leg27 = geodesicInterpolate(plan.baseRoute[27], plan.baseRoute[28], 0.5);
    ASSERT_NEAR(leg27.lat_deg, 46.832, 1e-3);
    ASSERT_NEAR(leg27.lon_deg, -151.885, 1e-3);
    ASSERT_EQ(paperBeaufortByHand(leg27), 6.0);
    EXPECT_LE(r.stageFrom, 27);
    EXPECT_GE(r.stageTo, 28);
    EXPECT_GE(leg27.lat_deg, r.southLat_deg);
    EXPECT_LE(leg27.lat_deg, r.northLat_deg);
    EXPECT_LE(eastOf(r.westLon_deg, leg27.lon_deg), eastOf(r.westLon_deg, r.eastLon_deg));
    // Distances follow the stages: 40 equal parts of the great circle.
    const double gc_nm = geodesicInverse(plan.baseRoute.front(), plan.baseRoute.back()).distance_m / kMetresPerNauticalMile;
    EXPECT_NEAR(r.distanceFrom_nm, gc_nm * r.stageFrom / 40.0, 0.5);
    EXPECT_NEAR(r.distanceTo_nm, gc_nm * r.stageTo / 40.0, 0.5);

    // The note says the same in words, e.g. "… 149.3°E–123.7°W".
    std::string note;
    for (const auto& n : plan.notes)
        if (n.rfind("limit max_beaufort 5.0", 0) == 0)
            note = n;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(note, m,
                                  std::regex("between stages (\\d+) and (\\d+) of 40 \\((\\d+)–(\\d+) nm from departure "
                                             "along the great circle\\); leg midpoints ([\\d.]+)°N–([\\d.]+)°N, "
                                             "([\\d.]+)°E–([\\d.]+)°W")))
        << note;
    EXPECT_EQ(std::stoi(m[1].str()), r.stageFrom);
    EXPECT_EQ(std::stoi(m[2].str()), r.stageTo);
    EXPECT_NEAR(std::stod(m[5].str()), r.southLat_deg, 0.05);
    EXPECT_NEAR(std::stod(m[6].str()), r.northLat_deg, 0.05);
    EXPECT_NEAR(std::stod(m[7].str()), r.westLon_deg, 0.05);
    EXPECT_NEAR(-std::stod(m[8].str()), r.eastLon_deg, 0.05);

    // And the plan's JSON in numbers.
    const nlohmann::json limits = planToJson(plan).at("limits");
    ASSERT_EQ(limits.size(), 1u);
    const nlohmann::json& l = limits[0];
    EXPECT_EQ(l.at("limit"), "max_beaufort");
    EXPECT_EQ(l.at("unit"), "BN");
    EXPECT_EQ(l.at("legs_closed").get<int>(), r.legsClosed);
    EXPECT_EQ(l.at("stages"), nlohmann::json::array({r.stageFrom, r.stageTo}));
    EXPECT_DOUBLE_EQ(l.at("longitude_deg")[0].get<double>(), r.westLon_deg);
    EXPECT_DOUBLE_EQ(l.at("longitude_deg")[1].get<double>(), r.eastLon_deg);
    EXPECT_DOUBLE_EQ(l.at("latitude_deg")[0].get<double>(), r.southLat_deg);
    EXPECT_TRUE(l.at("hours_after_departure").is_null());
}

// The sea of each voyage is its own, though the planner keeps the last few
// edited coasts: plans one after another in one process, as the window makes
// them, each see their own canals and their own closed areas, even when only
// a closed-area file's contents changed on disk.
TEST(ForecastRouting, EachVoyageInOneProcessGetsItsOwnCanalsAndClosedAreas)
{
    const auto shipped = std::make_shared<const LandMask>(LandMask::load(defaultLandPath()));

    // A point of the Panama canal's line that the 1:50m coast has as land
    // (the isthmus): cut open only while the canal is open.
    const auto& canals = SeaPassages::shipped().canals();
    const auto panama = std::find_if(canals.begin(), canals.end(), [](const Canal& c) { return c.id == "panama"; });
    ASSERT_NE(panama, canals.end());
    const auto inCut = std::find_if(panama->path.begin(), panama->path.end(),
                                    [&](const LatLon& p) { return shipped->isLand(p); });
    ASSERT_NE(inCut, panama->path.end()) << "no point of the canal's line lies on the shipped land";
    nlohmann::json colon = {{"departure", {{"port", "PAONX"}}}, {"arrival", {{"port", "PABLB"}}},
                            {"time_limit_h", 1000.0}, {"environment", {{"source", "calm"}}}};
    const Voyage open = voyageFromJson(colon, "open");
    colon["sea_route"] = {{"closed", {"panama"}}};
    const Voyage closed = voyageFromJson(colon, "closed");
    // Closed first: an open canal after it must not inherit the uncut coast.
    for (const Voyage* v : {&closed, &open, &closed, &open}) {
        const VoyageSea sea = prepareVoyageSea(*v, shipped);
        SCOPED_TRACE(v == &closed ? "panama closed" : "panama open");
        EXPECT_EQ(sea.land->isLand(*inCut), v == &closed);
        EXPECT_EQ(sea.closedCanals.count("panama"), v == &closed ? 1U : 0U);
    }

    // One closed-area file, rewritten between plans: a 1° box on the great
    // circle from 30N 160W to 30N 150W, then one 9° south of it, then the
    // first again.
    const std::string dir = passage::test::scratchDirectory("land_routes_closed_area_rewritten");
    const std::string file = dir + "/area.geojson";
    const auto writeBox = [&](double south, double west) {
        const nlohmann::json ring = {{west, south}, {west + 1.0, south}, {west + 1.0, south + 1.0}, {west, south + 1.0},
                                     {west, south}};
        const nlohmann::json box = {
            {"type", "FeatureCollection"},
            {"features", {{{"type", "Feature"}, {"properties", nlohmann::json::object()},
                           {"geometry", {{"type", "Polygon"}, {"coordinates", {ring}}}}}}}};
        std::ofstream(file, std::ios::trunc) << box.dump();
    };
    const nlohmann::json atSea = {{"departure", {{"name", "west"}, {"lat", 30.0}, {"lon", -160.0}}},
                                  {"arrival", {{"name", "east"}, {"lat", 30.0}, {"lon", -150.0}}},
                                  {"time_limit_h", 40.0},
                                  {"environment", {{"source", "calm"}}},
                                  {"sea_route", {{"closed_areas", {file}}}}};
    const LatLon onTheWay{30.0, -155.0}, southOfIt{20.5, -155.0};
    for (const bool onGreatCircle : {true, false, true}) {
        writeBox(onGreatCircle ? 29.5 : 20.0, -155.5);
        const Voyage v = voyageFromJson(atSea, "area");
        const VoyageSea sea = prepareVoyageSea(v, shipped);
        EXPECT_EQ(sea.land->isLand(onTheWay), onGreatCircle);
        EXPECT_EQ(sea.land->isLand(southOfIt), !onGreatCircle);
        const BaseRoute base = planBaseRoute(v, sea);
        EXPECT_EQ(base.isGreatCircle, !onGreatCircle);
        // 10° of longitude at 30N is 519.4 nm on a sphere of 1 nm a minute;
        // round the box (±30 nm of the line) it is longer.
        const double greatCircle_nm = geodesicInverse({30.0, -160.0}, {30.0, -150.0}).distance_m / 1852.0;
        EXPECT_NEAR(greatCircle_nm, 519.4, 1.5);
        if (onGreatCircle)
            EXPECT_GT(base.distance_nm, greatCircle_nm + 2.0);
        else
            EXPECT_NEAR(base.distance_nm, greatCircle_nm, 1e-6);
    }
}

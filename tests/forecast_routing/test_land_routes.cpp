// Land on by default: routes keep to the sea, checked against the polygons
// themselves; the paper's corridor stays open; hard sea limits bind.
#include "land/LandMask.h"
#include "plan/Planner.h"
#include "util/Error.h"
#include "voyage/Voyage.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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
            << r.strategy << ": leg " << leg.from.lat_deg << "," << leg.from.lon_deg << " -> " << leg.to.lat_deg << ","
            << leg.to.lon_deg << " touches land";
}

} // namespace

TEST(ForecastRouting, GreatCircleOverHonshuIsRefusedAndTheSeaRouteFound)
{
    const Voyage v = voyageFromJson(acrossHonshu(), "across Honshu");
    ASSERT_EQ(v.land, "default");
    // The premise: the great circle does cross land.
    ASSERT_TRUE(naturalEarth().segmentCrossesLand(v.departure.position, v.arrival.position, 0.0));
    const Plan plan = Planner(v).run();
    for (const char* name : {"fixed-rpm", "variable-rpm"}) {
        const StrategyResult* r = plan.find(name);
        ASSERT_NE(r, nullptr);
        ASSERT_TRUE(r->feasible) << name << ": " << r->infeasibleReason;
        expectAtSea(*r);
        // Round Boso the route goes well east of the great circle's 137°E at 35°N.
        double eastmost = -180.0;
        for (const Leg& leg : r->legs)
            eastmost = std::max(eastmost, leg.to.lon_deg);
        EXPECT_GT(eastmost, 140.0) << name;
    }
    const StrategyResult* gc = plan.find("great-circle-fixed-rpm");
    ASSERT_NE(gc, nullptr);
    EXPECT_FALSE(gc->feasible);
    EXPECT_NE(gc->infeasibleReason.find("crosses land"), std::string::npos) << gc->infeasibleReason;
}

TEST(ForecastRouting, ANarrowCorridorSaysSoInEveryResult)
{
    nlohmann::json j = acrossHonshu();
    j["grid"] = {{"stages", 40}, {"lateral_nodes", 2}, {"lateral_spacing_nm", 10.0}, {"max_lateral_step", 1}};
    const Plan plan = Planner(voyageFromJson(j, "narrow")).run();
    ASSERT_EQ(plan.results.size(), 3u);
    for (const auto& r : plan.results) {
        EXPECT_FALSE(r.feasible) << r.strategy;
        EXPECT_NE(r.infeasibleReason.find("no sea route within ±20 nm of the great circle"), std::string::npos)
            << r.strategy << ": " << r.infeasibleReason;
        EXPECT_NE(r.infeasibleReason.find("grid.lateral_nodes"), std::string::npos);
    }
}

TEST(ForecastRouting, DepartureOrArrivalOnLandIsAnInputError)
{
    nlohmann::json j = voyagePresetJson("paper");
    j["departure"] = {{"name", "Boso"}, {"lat", 35.0}, {"lon", 140.0}}; // model.md §6: on the peninsula
    try {
        Planner p(voyageFromJson(j, "test"));
        FAIL() << "no error for a departure on land";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("departure 'Boso' at 35.000N 140.000E is on land"), std::string::npos)
            << e.what();
    }
    j = voyagePresetJson("paper");
    j["arrival"] = {{"name", "Oakland"}, {"lat", 37.80}, {"lon", -122.27}};
    try {
        Planner p(voyageFromJson(j, "test"));
        FAIL() << "no error for an arrival on land";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("arrival 'Oakland'"), std::string::npos) << e.what();
    }
    // With land off the same voyage is accepted.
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
        EXPECT_TRUE(r.feasible) << r.strategy << ": " << r.infeasibleReason;
        expectAtSea(r);
    }
    bool landNote = false;
    for (const auto& n : plan.notes)
        landNote = landNote || n.rfind("land: ", 0) == 0;
    EXPECT_TRUE(landNote);
}

TEST(ForecastRouting, SafetyDistanceKeepsLegsOffTheCoastButLetsThePortsBeReached)
{
    nlohmann::json j = acrossHonshu();
    j["land_safety_distance_nm"] = 15.0;
    j["strategies"] = {"fixed-rpm"};
    const Voyage v = voyageFromJson(j, "safety");
    const Plan plan = Planner(v).run();
    const StrategyResult* r = plan.find("fixed-rpm");
    ASSERT_NE(r, nullptr);
    ASSERT_TRUE(r->feasible) << r->infeasibleReason;
    ASSERT_GE(r->legs.size(), 3u);
    for (size_t i = 1; i + 1 < r->legs.size(); ++i)
        EXPECT_FALSE(naturalEarth().segmentCrossesLand(r->legs[i].from, r->legs[i].to, 15.0)) << "leg " << i;
    expectAtSea(*r);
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
            EXPECT_LE(leg.beaufort, 5.0) << r.strategy;
    // Without the limit the paper routes do meet BN 6.
    const Plan free = Planner(voyageFromJson(voyagePresetJson("paper"), "paper")).run();
    double highest = 0.0;
    for (const auto& r : free.results)
        for (const Leg& leg : r.legs)
            highest = std::max(highest, leg.beaufort);
    EXPECT_GE(highest, 6.0);
}

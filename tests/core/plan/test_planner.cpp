#include "plan/Planner.h"
#include "geo/Geodesy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace passage::core;

namespace {

Voyage preset(const std::string& name, const std::vector<std::string>& settings = {})
{
    nlohmann::json doc = voyagePresetJson(name);
    for (const auto& s : settings)
        applySetting(doc, s);
    return voyageFromJson(doc, "test");
}

std::map<std::string, StrategyResult> byName(const Plan& p)
{
    std::map<std::string, StrategyResult> m;
    for (const auto& r : p.results)
        m[r.name()] = r;
    return m;
}

const Plan& paperPlan()
{
    static const Plan plan = Planner(preset("paper")).run();
    return plan;
}

} // namespace

// model.md §1: the structural facts an exact solver must show.
TEST(Planner, PaperCaseStructuralFacts)
{
    const auto r = byName(paperPlan());
    ASSERT_EQ(r.size(), 5U);
    for (const auto& [name, res] : r) {
        EXPECT_TRUE(res.feasible) << name << ": " << res.infeasibleReason;
        EXPECT_LE(res.eta_h, 240.0 + 1e-9) << name;
        EXPECT_LE(res.gap_pct, 0.5) << name;
        EXPECT_GE(res.gap_pct, 0.0) << name;
        EXPECT_LE(res.lowerBoundFuel_t, res.fuel_t + 1e-9) << name;
        EXPECT_EQ(res.legs.size(), 40U) << name;
    }
    EXPECT_LE(r.at("variable-rpm").fuel_t, r.at("fixed-rpm").fuel_t + 1e-9);
    EXPECT_LE(r.at("fixed-rpm").fuel_t, r.at("great-circle-fixed-rpm").fuel_t + 1e-9);
    EXPECT_LE(r.at("fixed-speed").fuel_t, r.at("great-circle-fixed-speed").fuel_t + 1e-9);
    // Up to rpm discretisation: 0.5 rpm steps cost at most ~1 % here.
    EXPECT_LE(r.at("variable-rpm").fuel_t, r.at("fixed-speed").fuel_t * 1.01);
    EXPECT_NEAR(r.at("great-circle-fixed-rpm").relativeFuel_pct, 100.0, 1e-9);
    // The as-printed reading gives savings of the order of the paper's (model.md §10: about 17 %).
    EXPECT_LT(r.at("variable-rpm").relativeFuel_pct, 90.0);
    EXPECT_GT(r.at("variable-rpm").relativeFuel_pct, 75.0);
    // The great circle is 4476 nm; the optimal routes detour.
    EXPECT_NEAR(r.at("great-circle-fixed-rpm").distance_nm, 4476.0, 1.0);
    EXPECT_GT(r.at("variable-rpm").distance_nm, 4476.0);
}

TEST(Planner, LegsChainAcrossTheAntimeridian)
{
    for (const auto& res : paperPlan().results) {
        double t = 0.0, fuel = 0.0;
        int crossings = 0;
        for (size_t i = 0; i < res.legs.size(); ++i) {
            const Leg& l = res.legs[i];
            EXPECT_NEAR(l.start_h, t, 1e-6);
            t += l.duration_h;
            fuel += l.fuel_t;
            EXPECT_GE(l.from.lon_deg, -180.0);
            EXPECT_LT(l.from.lon_deg, 180.0);
            EXPECT_LT(std::fabs(longitudeDifference(l.from.lon_deg, l.to.lon_deg)), 5.0);
            if (l.from.lon_deg > 0 && l.to.lon_deg < 0)
                ++crossings;
            if (i > 0) {
                EXPECT_DOUBLE_EQ(l.from.lat_deg, res.legs[i - 1].to.lat_deg);
                EXPECT_DOUBLE_EQ(l.from.lon_deg, res.legs[i - 1].to.lon_deg);
            }
            EXPECT_NEAR(l.sog_kn * l.duration_h, l.distance_nm, 1e-6);
            EXPECT_GE(l.rpm, 65.0 - 1e-9);
            EXPECT_LE(l.rpm, 90.0 + 1e-9);
        }
        EXPECT_EQ(crossings, 1) << res.name();
        EXPECT_NEAR(t, res.eta_h, 1e-6);
        EXPECT_NEAR(fuel, res.fuel_t, 1e-6);
    }
}

TEST(Planner, FixedRpmHoldsOneRpmAndVariableRpmUsesLevels)
{
    const auto r = byName(paperPlan());
    for (const Leg& l : r.at("fixed-rpm").legs)
        EXPECT_NEAR(l.rpm, r.at("fixed-rpm").rpm, 1e-9);
    for (const Leg& l : r.at("variable-rpm").legs)
        EXPECT_NEAR(std::fmod(l.rpm - 65.0, 0.5), 0.0, 1e-9);
    for (const Leg& l : r.at("fixed-speed").legs)
        if (l.rpm < 90.0 - 1e-6 && l.rpm > 65.0 + 1e-6)
            EXPECT_NEAR(l.sog_kn, r.at("fixed-speed").speed_kn, 1e-6);
}

// A calm sea with no current: every strategy runs at the least speed that
// meets the limit on the great circle (a detour only adds distance).
TEST(Planner, CalmSeaEveryStrategyAtTheLeastSufficientSpeed)
{
    const Voyage v = preset("paper", {"environment.source=calm"});
    const auto r = byName(Planner(v).run());
    const double gc_nm = geodesicInverse(v.departure.position, v.arrival.position).distance_m / 1852.0;
    const double neededSpeed_kn = std::ceil(gc_nm / 240.0 * 10.0 - 1e-9) / 10.0; // 0.1 kn levels
    EXPECT_NEAR(r.at("great-circle-fixed-speed").speed_kn, neededSpeed_kn, 1e-9);
    EXPECT_NEAR(r.at("fixed-speed").speed_kn, neededSpeed_kn, 1e-9);
    // The least rpm level whose calm speed covers the great circle in 240 h.
    double rpm = 65.0;
    while (v.ship.calmSpeed_mps(rpm / 60.0) * 240.0 * 3600.0 < gc_nm * 1852.0)
        rpm += 0.5;
    EXPECT_NEAR(r.at("great-circle-fixed-rpm").rpm, rpm, 1e-9);
    EXPECT_NEAR(r.at("fixed-rpm").rpm, rpm, 1e-9);
    for (const char* name : {"fixed-speed", "fixed-rpm", "great-circle-fixed-speed", "great-circle-fixed-rpm"})
        EXPECT_NEAR(r.at(name).distance_nm, gc_nm, 0.01) << name;
    EXPECT_NEAR(r.at("fixed-rpm").fuel_t, r.at("great-circle-fixed-rpm").fuel_t, 1e-9);
    // variable-rpm mixes the two levels around the needed speed: no worse than fixed rpm.
    EXPECT_LE(r.at("variable-rpm").fuel_t, r.at("fixed-rpm").fuel_t + 1e-9);
    EXPECT_LE(r.at("variable-rpm").eta_h, 240.0);
}

TEST(Planner, SearchKindsAgreeAndThePapersHeuristicIsNoBetter)
{
    const std::string fixed = "strategies=[\"fixed-rpm\",\"fixed-speed\"]";
    const auto a = byName(Planner(preset("paper", {"search=astar", fixed})).run());
    const auto d = byName(Planner(preset("paper", {"search=dijkstra", fixed})).run());
    const auto p = byName(Planner(preset("paper", {"search=paper-astar", fixed})).run());
    for (const char* name : {"fixed-rpm", "fixed-speed"}) {
        EXPECT_NEAR(a.at(name).fuel_t, d.at(name).fuel_t, 1e-6) << name;
        ASSERT_TRUE(p.at(name).feasible) << name;
        EXPECT_GE(p.at(name).fuel_t, a.at(name).fuel_t - 1e-9) << name;
    }
    // variable-rpm under Dijkstra is slow on the full grid: compare on half of it.
    const std::vector<std::string> half{"grid.stages=20", "grid.lateral_nodes=5", "grid.lateral_spacing_nm=40",
                                        "strategies=[\"variable-rpm\"]"};
    auto with = [&](const char* search) {
        auto s = half;
        s.push_back(std::string("search=") + search);
        return byName(Planner(preset("paper", s)).run()).at("variable-rpm");
    };
    const StrategyResult va = with("astar"), vd = with("dijkstra");
    EXPECT_NEAR(va.fuel_t, vd.fuel_t, 1e-6);
    EXPECT_LE(va.expandedNodes, vd.expandedNodes);
}

TEST(Planner, TimeLimitTooShortIsInfeasibleWithTheReason)
{
    const Voyage v = preset("paper", {"time_limit_h=150", "strategies=[\"fixed-rpm\",\"variable-rpm\"]"});
    const Plan plan = Planner(v).run();
    for (const auto& r : plan.results) {
        EXPECT_FALSE(r.feasible);
        EXPECT_NE(r.infeasibleReason.find("least time reachable at 90.0 rpm"), std::string::npos) << r.infeasibleReason;
    }
}

TEST(Planner, ProgressIsReportedAndCancelStops)
{
    const Voyage v = preset("paper");
    double last = -1.0;
    bool monotone = true;
    const Plan done = Planner(v).run([&](double f, const std::string&) {
        monotone = monotone && f >= last - 1e-12 && f <= 1.0 + 1e-12;
        last = f;
        return true;
    });
    EXPECT_FALSE(done.cancelled);
    EXPECT_TRUE(monotone);
    EXPECT_NEAR(last, 1.0, 1e-12);
    int calls = 0;
    const Plan stopped = Planner(v).run([&](double, const std::string&) { return ++calls < 3; });
    EXPECT_TRUE(stopped.cancelled);
    EXPECT_TRUE(stopped.results.empty());
}

TEST(Planner, SmoothPresetGainsLittle)
{
    const auto r = byName(Planner(preset("paper-smooth")).run());
    for (const auto& [name, res] : r)
        EXPECT_TRUE(res.feasible) << name;
    // model.md §10: the smooth field puts the great circle at 70 rpm and routing gains under 1 %.
    EXPECT_NEAR(r.at("great-circle-fixed-rpm").rpm, 70.0, 1e-9);
    EXPECT_GT(r.at("variable-rpm").relativeFuel_pct, 99.0);
    EXPECT_LE(r.at("variable-rpm").relativeFuel_pct, 100.0 + 1e-9);
}

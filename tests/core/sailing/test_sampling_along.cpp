// The cost of a route does not depend on how its legs are split (issue 12):
// the sea is read along the way (environment.sampling "distance") or once
// per stage of the paper's grid ("stage"), never once per leg. Routes are
// costed by evaluateRoute, the code passage-cli evaluate and the plan share.
#include "geo/Geodesy.h"
#include "plan/Planner.h"
#include "plan/PreparedPassage.h"
#include "plan/RouteEvaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace passage::core;

namespace {

const std::string kGfs = std::string(PASSAGE_TEST_DATA_DIR) + "/forecast/gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2";

Voyage presetVoyage(const std::string& preset, const std::vector<std::string>& settings = {})
{
    nlohmann::json doc = voyagePresetJson(preset);
    applySetting(doc, "land=none");
    for (const auto& s : settings)
        applySetting(doc, s);
    return voyageFromJson(doc, "test");
}

std::vector<std::string> gfsSettings()
{
    return {"environment.source=files", "environment.files=[\"" + kGfs + "\"]", "environment.outside_forecast=hold"};
}

double fuelAlong(const Voyage& voyage, const std::vector<LatLon>& track, Strategy strategy)
{
    const StrategyResult r = evaluateRoute(voyage, track, strategy, makeEnvironment(voyage));
    EXPECT_TRUE(r.feasible) << r.infeasibleReason;
    return r.fuel_t;
}

std::vector<LatLon> splitInTwo(const std::vector<LatLon>& track)
{
    std::vector<LatLon> out{track.front()};
    for (size_t i = 1; i < track.size(); ++i) {
        out.push_back(geodesicInterpolate(track[i - 1], track[i], 0.5));
        out.push_back(track[i]);
    }
    return out;
}

double percentApart(double a, double b) { return 100.0 * (b / a - 1.0); }

/// The orthodrome Tokyo → San Francisco (model.md §6: 4 476 nm) as one leg
/// and as 40, sailed at 75 rpm and at 19 kn.
void expectOrthodromeAsFortyLegs(const Voyage& base, const std::string& what, double tolerance_pct)
{
    const std::vector<LatLon> one{base.departure.position, base.arrival.position};
    const std::vector<LatLon> forty = geodesicLine(one.front(), one.back(), 40);
    ASSERT_NEAR(geodesicInverse(one.front(), one.back()).distance_m / kMetresPerNauticalMile, 4476.0, 0.5);
    Voyage rpm = base;
    rpm.rpm = {75.0, 75.0, 1.0};
    Voyage speed = base;
    speed.speed_kn = {19.0, 19.0, 1.0};
    const double a = fuelAlong(rpm, one, Strategy::FixedRpm), b = fuelAlong(rpm, forty, Strategy::FixedRpm);
    const double c = fuelAlong(speed, one, Strategy::FixedSpeed), d = fuelAlong(speed, forty, Strategy::FixedSpeed);
    std::cout << what << ": orthodrome 1 leg / 40 legs, 75 rpm " << a << " / " << b << " t (" << percentApart(b, a)
              << " %), 19 kn " << c << " / " << d << " t (" << percentApart(d, c) << " %)\n";
    EXPECT_LE(std::abs(percentApart(b, a)), tolerance_pct) << what;
    EXPECT_LE(std::abs(percentApart(d, c)), tolerance_pct) << what;
}

/// The plan's variable-rpm route, and the same with every leg cut in two,
/// evaluated at variable rpm within the limit.
void expectSplitInTwoCostsTheSame(const Voyage& voyageIn, const std::string& what)
{
    Voyage voyage = voyageIn;
    voyage.strategies = {Strategy::VariableRpm};
    const Plan plan = Planner(voyage).run();
    ASSERT_TRUE(plan.results.front().feasible) << what;
    std::vector<LatLon> track{plan.results.front().legs.front().from};
    for (const Leg& leg : plan.results.front().legs)
        track.push_back(leg.to);
    const double whole = fuelAlong(voyage, track, Strategy::VariableRpm);
    const double split = fuelAlong(voyage, splitInTwo(track), Strategy::VariableRpm);
    std::cout << what << ": variable-rpm route " << whole << " t, every leg split in two " << split << " t ("
              << percentApart(whole, split) << " %)\n";
    EXPECT_LE(std::abs(percentApart(whole, split)), 0.1) << what;
    EXPECT_NEAR(whole, plan.results.front().fuel_t, 0.001 * whole) << what << ": the plan's own cost of its route";
}

} // namespace

TEST(SamplingAlong, OrthodromeCostsAsFortyLegsOnBothPresets)
{
    expectOrthodromeAsFortyLegs(presetVoyage("paper"), "paper (stage)", 0.1);
    expectOrthodromeAsFortyLegs(presetVoyage("paper-smooth"), "paper-smooth (distance)", 0.1);
}

// The reading this replaces, one sample per leg, is what the test must catch:
// the one-leg orthodrome then meets the sea at its midpoint only.
TEST(SamplingAlong, OneSamplePerLegWouldNotPass)
{
    const Voyage perLeg = presetVoyage("paper-smooth", {"environment.sample_spacing_nm=10000"});
    Voyage rpm = perLeg;
    rpm.rpm = {75.0, 75.0, 1.0};
    const std::vector<LatLon> one{perLeg.departure.position, perLeg.arrival.position};
    const double a = fuelAlong(rpm, one, Strategy::FixedRpm);
    const double b = fuelAlong(rpm, geodesicLine(one.front(), one.back(), 40), Strategy::FixedRpm);
    std::cout << "one sample per leg: orthodrome 1 leg / 40 legs at 75 rpm " << a << " / " << b << " t\n";
    EXPECT_GT(std::abs(percentApart(b, a)), 0.15) << "the tolerance the tests above hold is 0.1 %";
}

TEST(SamplingAlong, SplitLegsCostTheSamePaper) { expectSplitInTwoCostsTheSame(presetVoyage("paper"), "paper"); }

TEST(SamplingAlong, SplitLegsCostTheSamePaperSmooth)
{
    expectSplitInTwoCostsTheSame(presetVoyage("paper-smooth"), "paper-smooth");
}

TEST(SamplingAlong, SplitLegsCostTheSameGfs)
{
    expectSplitInTwoCostsTheSame(presetVoyage("paper", gfsSettings()), "GFS 2.5 deg wind");
}

// A key the chosen reading does not read is an error naming it.
TEST(SamplingAlong, StageReadingRefusesSpacingKeys)
{
    for (const std::string key : {"environment.sample_spacing_nm=5", "environment.samples_per_leg=2"}) {
        try {
            presetVoyage("paper", {key});
            ADD_FAILURE() << key << " accepted";
        } catch (const std::exception& e) {
            EXPECT_NE(std::string(e.what()).find("is read only with \"sampling\": \"distance\""), std::string::npos)
                << e.what();
        }
    }
}

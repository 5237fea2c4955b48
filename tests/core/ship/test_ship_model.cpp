#include "ship/FittedRangeCheck.h"
#include "ship/ShipModel.h"
#include "util/Error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace passage::core;

namespace {
constexpr double kKnot = 1852.0 / 3600.0;
}

// V_calm(n) = −3.5878 n² + 16.564 n − 4.6553 (paper eq. 26), n in rps.
TEST(ShipModel, CalmSpeedAtPaperRpmLimits)
{
    const ShipModel s = shipPreset("7000teu-paper");
    EXPECT_NEAR(s.calmSpeed_mps(90.0 / 60.0) / kKnot, 23.5558, 1e-3); // model.md: 90 rpm gives only 23.6 kn
    EXPECT_NEAR(s.calmSpeed_mps(65.0 / 60.0) / kKnot, 17.6469, 1e-3);
    EXPECT_NEAR(s.calmSpeed_mps(70.0 / 60.0), 9.785972, 1e-5);
}

// P = 2π ρ D⁵ n³ K_Q(J), J = V(1 − w)/(n D): at 70 rpm in calm water,
// J = 9.78597·0.642/(1.16667·9.08) = 0.59309, K_Q = 0.033565, P = 21.19 MW.
TEST(ShipModel, PropellerPowerAtGivenRpm)
{
    const ShipModel s = shipPreset("7000teu-paper");
    const double n = 70.0 / 60.0;
    EXPECT_NEAR(s.propellerPower_W(n, s.calmSpeed_mps(n)) / 1e6, 21.19235, 1e-4);
    EXPECT_NEAR(s.propellerPower_W(90.0 / 60.0, s.calmSpeed_mps(1.5)) / 1e6, 46.99972, 1e-4);
    // A slower ship at the same rpm loads the propeller more (lower J, higher K_Q).
    EXPECT_GT(s.propellerPower_W(n, 0.8 * s.calmSpeed_mps(n)), s.propellerPower_W(n, s.calmSpeed_mps(n)));
}

// Eq. 27 at 18.7 kn: model.md quotes 14.3 MW.
TEST(ShipModel, PaperDeliveredPowerCurve)
{
    const ShipModel s = shipPreset("7000teu-paper");
    EXPECT_NEAR(s.paperPower_W(18.7 * kKnot) / 1e6, 14.3, 0.05);
}

TEST(ShipModel, RpsForCalmSpeedInvertsTheCurve)
{
    const ShipModel s = shipPreset("7000teu-paper");
    EXPECT_NEAR(s.rpsForCalmSpeed(s.calmSpeed_mps(1.2)), 1.2, 1e-9);
    EXPECT_TRUE(std::isnan(s.rpsForCalmSpeed(100.0)));
}

TEST(ShipModel, FitCubicRecoversCoefficientsFromSeaTrialPoints)
{
    const Cubic truth{0.0, -3.5878, 16.564, -4.6553};
    std::vector<double> x, y;
    for (double n = 1.0; n <= 1.6; n += 0.05) {
        x.push_back(n);
        y.push_back(truth(n));
    }
    const Cubic fit = fitCubic(x, y, "calm speed");
    EXPECT_NEAR(fit.a3, 0.0, 1e-6);
    EXPECT_NEAR(fit.a2, -3.5878, 1e-5);
    EXPECT_NEAR(fit.a1, 16.564, 1e-5);
    EXPECT_NEAR(fit.a0, -4.6553, 1e-5);
}

TEST(ShipModel, FitCubicNeedsFourDistinctPoints)
{
    EXPECT_THROW(fitCubic({1, 1, 2, 2}, {1, 2, 3, 4}, "x"), InputError);
    EXPECT_THROW(fitCubic({1, 2, 3}, {1, 2}, "x"), InputError);
}

TEST(ShipModel, ShipFromJsonFitsPointsAndRejectsUnknownKeys)
{
    nlohmann::json j = {{"preset", "7000teu-paper"}, {"name", "trial ship"},
                        {"calm_speed_mps_coefficients", {{"points", {{1.0, 11.9209}, {1.2, 10.0}, {1.4, 13.5}, {1.6, 14.0}, {1.3, 12.0}}}}}};
    const ShipModel s = shipFromJson(j, "ship");
    EXPECT_EQ(s.name, "trial ship");
    EXPECT_NE(s.calmSpeed.a3, 0.0);
    j["colour"] = "red";
    try {
        shipFromJson(j, "ship");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("colour"), std::string::npos);
    }
    EXPECT_THROW(shipFromJson(nlohmann::json{{"wake_fraction", 1.5}}, "ship"), InputError);
    EXPECT_THROW(shipPreset("titanic"), InputError);
}

TEST(ShipModel, FittedRangesComeFromPointsThenFromExplicitKeys)
{
    nlohmann::json j = {
        {"calm_speed_mps_coefficients", {{"points", {{1.0, 8.0}, {1.2, 10.0}, {1.4, 11.5}, {1.6, 12.5}}}}},
        {"delivered_power_kw_coefficients", {{"points", {{8.0, 9000.0}, {9.0, 12000.0}, {10.0, 16000.0}, {12.0, 28000.0}}}}}};
    ShipModel s = shipFromJson(j, "ship");
    EXPECT_DOUBLE_EQ(s.fittedRpm.min, 60.0);
    EXPECT_DOUBLE_EQ(s.fittedRpm.max, 96.0);
    EXPECT_DOUBLE_EQ(s.fittedSpeed_mps.min, 8.0);
    EXPECT_DOUBLE_EQ(s.fittedSpeed_mps.max, 12.0);
    EXPECT_FALSE(s.extrapolate);

    // Coefficients alone keep the preset's ranges; "fitted_rpm" replaces them.
    const ShipModel raw = shipFromJson({{"calm_speed_mps_coefficients", {0.0, -3.0, 16.0, -4.0}}}, "ship");
    EXPECT_DOUBLE_EQ(raw.fittedRpm.min, kPaperFittedRpm.min);
    EXPECT_DOUBLE_EQ(raw.fittedRpm.max, kPaperFittedRpm.max);
    j["fitted_rpm"] = {55.0, 110.0};
    j["extrapolate"] = true;
    s = shipFromJson(j, "ship");
    EXPECT_DOUBLE_EQ(s.fittedRpm.min, 55.0);
    EXPECT_DOUBLE_EQ(s.fittedRpm.max, 110.0);
    EXPECT_TRUE(s.extrapolate);
    EXPECT_EQ(shipFromJson(shipToJson(s), "ship").fittedRpm.max, 110.0);

    for (const nlohmann::json& bad : {nlohmann::json{90.0, 60.0}, nlohmann::json{60.0}, nlohmann::json("60-90")}) {
        try {
            shipFromJson({{"fitted_rpm", bad}}, "ship");
            FAIL() << bad.dump();
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("ship.fitted_rpm: expected [min, max]"), std::string::npos) << e.what();
        }
    }
    EXPECT_THROW(shipFromJson({{"extrapolate", "yes"}}, "ship"), InputError);
}

TEST(ShipModel, FittedRangeExcessesNameTheVoyageKey)
{
    const ShipModel paper = shipPreset("7000teu-paper");
    const double kn = kMpsPerKnot;
    // The paper's voyage, with either power model: inside every range.
    EXPECT_TRUE(fittedRangeExcesses(paper, {{65.0, 90.0}, {17.0 * kn, 25.0 * kn}, false}).empty());
    EXPECT_TRUE(fittedRangeExcesses(paper, {{65.0, 90.0}, {17.0 * kn, 25.0 * kn}, true}).empty());

    const auto low = fittedRangeExcesses(paper, {{40.0, 90.0}, {17.0 * kn, 25.0 * kn}, false});
    ASSERT_EQ(low.size(), 1U);
    EXPECT_EQ(low[0].key, "rpm.min");
    EXPECT_NE(low[0].error.find("40 rpm is below"), std::string::npos) << low[0].error;

    // 30 kn needs more rpm in calm water than the ship was tried at.
    const auto fast = fittedRangeExcesses(paper, {{65.0, 90.0}, {17.0 * kn, 30.0 * kn}, false});
    ASSERT_EQ(fast.size(), 1U);
    EXPECT_EQ(fast[0].key, "speed_kn.max");
    EXPECT_NE(fast[0].note.find("speed 17–30 kn: needs rpm outside"), std::string::npos) << fast[0].note;

    // P_D(V) read at V_calm(98 rpm) = 24.96 kn is inside; at 62.76 rpm, 16.89 kn is not.
    const auto power = fittedRangeExcesses(paper, {{62.76, 98.0}, {17.0 * kn, 25.0 * kn}, true});
    ASSERT_EQ(power.size(), 1U);
    EXPECT_EQ(power[0].key, "rpm.min");
    EXPECT_NE(power[0].error.find("P_D(V)"), std::string::npos) << power[0].error;

    ShipModel extrapolating = paper;
    EXPECT_THROW(requireFittedRanges(paper, {{65.0, 200.0}, {17.0 * kn, 25.0 * kn}, false}, "voyage"), InputError);
    extrapolating.extrapolate = true;
    EXPECT_NO_THROW(requireFittedRanges(extrapolating, {{65.0, 200.0}, {17.0 * kn, 25.0 * kn}, false}, "voyage"));
    EXPECT_EQ(extrapolationNotes(extrapolating, {{65.0, 200.0}, {17.0 * kn, 25.0 * kn}, false}).size(), 1U);
    EXPECT_TRUE(extrapolationNotes(paper, {{65.0, 200.0}, {17.0 * kn, 25.0 * kn}, false}).empty());
}

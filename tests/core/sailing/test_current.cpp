#include "environment/PaperEnvironment.h"
#include "sailing/LegModel.h"
#include "voyage/Voyage.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace passage::core;

namespace {
LegModel model(CurrentModel c)
{
    Voyage v;
    v.currentModel = c;
    return LegModel(v.legModelSettings(), std::make_shared<CalmEnvironment>());
}
} // namespace

// model.md §4, exact: speed made good = √(V² − c_perp²) + c_par.
TEST(Current, ExactSpeedMadeGood)
{
    const LegModel m = model(CurrentModel::Exact);
    EXPECT_NEAR(m.speedMadeGood(10.0, 0.0, 0.0), 10.0, 1e-12);
    EXPECT_NEAR(m.speedMadeGood(10.0, 0.2, 0.0), 10.2, 1e-12);
    EXPECT_NEAR(m.speedMadeGood(10.0, -0.2, 0.0), 9.8, 1e-12);
    EXPECT_NEAR(m.speedMadeGood(10.0, 0.0, 6.0), 8.0, 1e-12); // 3-4-5 triangle
    EXPECT_NEAR(m.speedMadeGood(10.0, 0.2, 0.3), std::sqrt(100.0 - 0.09) + 0.2, 1e-12);
    EXPECT_TRUE(std::isnan(m.speedMadeGood(1.0, 0.0, 1.0)));   // cannot hold the track
    EXPECT_TRUE(std::isnan(m.speedMadeGood(1.0, -1.5, 0.0)));  // no headway
}

// Paper eq. 17-18: θ = −c_perp/V in the track frame, δ = |V(cos θ, sin θ) + c| − V.
TEST(Current, PaperLinearSpeedMadeGood)
{
    const LegModel m = model(CurrentModel::PaperLinear);
    const double theta = -6.0 / 10.0;
    const double expected = std::hypot(10.0 * std::cos(theta), 10.0 * std::sin(theta) + 6.0);
    EXPECT_NEAR(m.speedMadeGood(10.0, 0.0, 6.0), expected, 1e-12);
    // Small currents: the linearisation agrees with the exact answer to second order.
    EXPECT_NEAR(m.speedMadeGood(10.0, 0.2, 0.3), model(CurrentModel::Exact).speedMadeGood(10.0, 0.2, 0.3), 1e-3);
}

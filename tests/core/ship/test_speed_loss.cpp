#include "ship/SpeedLoss.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace passage::core;

namespace {
constexpr double kKnot = 1852.0 / 3600.0;
double fn(double kn) { return kn * kKnot / std::sqrt(9.80665 * 288.0); }
} // namespace

// model.md §3: for Cb = 0.691, α ≈ 1.87 at 17 kn, 1.70 at 18.7 kn, 1.08 at 25 kn.
TEST(SpeedLoss, AlphaInterpolation)
{
    EXPECT_NEAR(kwonAlpha(0.691, fn(17.0)), 1.87, 0.005);
    EXPECT_NEAR(kwonAlpha(0.691, fn(18.7)), 1.70, 0.005);
    EXPECT_NEAR(kwonAlpha(0.691, fn(25.0)), 1.08, 0.005);
    // Table cells themselves, and clamping at a row's ends (blank cells absent).
    EXPECT_DOUBLE_EQ(kwonAlpha(0.70, 0.20), 1.52);
    EXPECT_DOUBLE_EQ(kwonAlpha(0.75, 0.30), 0.37);
    EXPECT_DOUBLE_EQ(kwonAlpha(0.60, 0.05), 1.54);
}

TEST(SpeedLoss, MuBands)
{
    EXPECT_DOUBLE_EQ(kwonMu(0.0, 5.0), 1.0);
    EXPECT_DOUBLE_EQ(kwonMu(45.0, 5.0), 0.5 * (1.7 - 0.03));
    EXPECT_DOUBLE_EQ(kwonMu(90.0, 6.0), 0.45);
    EXPECT_DOUBLE_EQ(kwonMu(180.0, 8.0), 0.2);
    EXPECT_LT(kwonMu(180.0, 1.0), 0.0); // a following sea at BN 1 is a small gain
}

// The worked checks of model.md §3.
TEST(SpeedLoss, WorkedChecksKwonContainerValue)
{
    const ShipModel ship;
    SpeedLossModel m{22.0, false};
    EXPECT_NEAR(m.lossPercent(ship, 18.7 * kKnot, 5, 45.0), 6.03, 0.01);
    EXPECT_NEAR(m.lossPercent(ship, 18.7 * kKnot, 6, 0.0), 11.34, 0.01);
    EXPECT_NEAR(m.lossPercent(ship, 25.0 * kKnot, 6, 0.0), 7.21, 0.01);
    EXPECT_NEAR(m.lossPercent(ship, 18.7 * kKnot, 1, 180.0), -0.64, 0.01);
}

TEST(SpeedLoss, WorkedChecksPaperK)
{
    const ShipModel ship;
    SpeedLossModel m{2.7, false};
    EXPECT_NEAR(m.lossPercent(ship, 18.7 * kKnot, 5, 45.0), 13.73, 0.01);
    EXPECT_NEAR(m.lossPercent(ship, 18.7 * kKnot, 6, 0.0), 41.49, 0.01);
}

TEST(SpeedLoss, ClipGainRemovesNegativeLoss)
{
    const ShipModel ship;
    EXPECT_LT((SpeedLossModel{22.0, false}).lossPercent(ship, 18.7 * kKnot, 1, 180.0), 0.0);
    EXPECT_DOUBLE_EQ((SpeedLossModel{22.0, true}).lossPercent(ship, 18.7 * kKnot, 1, 180.0), 0.0);
    EXPECT_DOUBLE_EQ((SpeedLossModel{22.0, false}).lossPercent(ship, 18.7 * kKnot, 0, 0.0), 0.0);
}

// ∇^(2/3) of 95 524 m³ is 2089.66 (model.md §3).
TEST(SpeedLoss, CForm)
{
    EXPECT_NEAR(std::pow(95524.0, 2.0 / 3.0), 2089.66, 0.01);
    EXPECT_NEAR(kwonCForm(6, 95524.0, 22.0), 4.2 + std::pow(6.0, 6.5) / (22.0 * 2089.66), 1e-3);
}

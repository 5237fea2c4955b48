// passage-cli plan --eta-curve, as a user runs it: the curve in the table and
// the JSON, and bad curves stopped with exit 2 naming the input.
#include "support/CliRun.h"
#include "support/SyntheticForecast.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using passage::test::runCli;

TEST(EtaCurveCli, PlanReportsTheCurveOfEveryStrategyInTheTableAndTheJson)
{
    const std::string dir = passage::test::scratchDirectory("EtaCurveCli_Plan");
    const std::string out = dir + "/plan.json";
    const auto run = runCli("plan --eta-curve 220:260:20 --json " + out);
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.output.find("least fuel (t) by time limit (h)"), std::string::npos) << run.output;
    std::ifstream in(out);
    const nlohmann::json plan = nlohmann::json::parse(in);
    EXPECT_EQ(plan["voyage"]["eta_curve"]["step_h"], 20.0);
    for (const auto& r : plan["results"]) {
        const std::string name = r["strategy"];
        ASSERT_EQ(r["eta_curve"].size(), 3U) << name;
        double previous = 1e300;
        for (size_t i = 0; i < 3; ++i) {
            const auto& p = r["eta_curve"][i];
            EXPECT_DOUBLE_EQ(p["time_limit_h"].get<double>(), 220.0 + 20.0 * static_cast<double>(i)) << name;
            EXPECT_LE(p["eta_h"].get<double>(), p["time_limit_h"].get<double>() + 1e-9) << name;
            EXPECT_LE(p["lower_bound_fuel_t"].get<double>(), p["fuel_t"].get<double>()) << name;
            EXPECT_GE(p["gap_pct"].get<double>(), 0.0) << name;
            EXPECT_LE(p["fuel_t"].get<double>(), previous) << name;
            previous = p["fuel_t"];
        }
        // At 240 h, the voyage's own limit, the curve is the answer (model.md §10's figures).
        EXPECT_NEAR(r["eta_curve"][1]["fuel_t"].get<double>(), r["fuel_t"].get<double>(), 1e-6) << name;
    }
    // Arriving 20 h later than the paper's 240 h saves: the slower the cheaper (fuel ∝ v²).
    EXPECT_LT(plan["results"][2]["eta_curve"][2]["fuel_t"].get<double>(), 0.93 * 1002.9);
}

TEST(EtaCurveCli, BadCurvesExitTwoNamingTheInput)
{
    struct Bad {
        std::string arg;
        std::string says;
    };
    for (const Bad& b : {Bad{"220:260", "--eta-curve: expected FROM_H:TO_H:STEP_H"},
                         Bad{"220:260:x", "got '220:260:x'"},
                         Bad{"260:220:5", "eta_curve.to_h: expected more than from_h (260 h)"},
                         Bad{"220:260:0", "eta_curve.step_h: expected a number in [0.01"},
                         Bad{"1:2000:0.5", "eta_curve.step_h: expected at most 2000 steps"}}) {
        const std::string dir = passage::test::scratchDirectory("EtaCurveCli_Bad");
        const auto run = runCli("plan --eta-curve " + b.arg + " --json " + dir + "/plan.json");
        EXPECT_EQ(run.status, 2) << b.arg << ": " << run.output;
        EXPECT_NE(run.output.find(b.says), std::string::npos) << b.arg << ": " << run.output;
        EXPECT_FALSE(std::filesystem::exists(dir + "/plan.json")) << b.arg;
    }
}

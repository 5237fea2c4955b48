// BatchCache: a forecast file is read once for every job that uses it, a
// passage is prepared once for every departure and time limit, and a job's
// result line is the same bytes however warm the cache is.
#include "core/batch/BatchTestVoyages.h"

#include "batch/BatchCache.h"
#include "plan/PlanJson.h"
#include "plan/Planner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

using namespace passage;
using passage::test::batchScratch;
using passage::test::coarseForecastVoyage;
using passage::test::kGfsFile;
using passage::test::shippedForecast;

namespace {

core::BatchJob job(const std::string& id, nlohmann::json voyage, const std::string& dir)
{
    return core::BatchJob{id, std::move(voyage), 0, dir};
}

/// The GFS file copied into `dir`, so that a test may remove it.
std::string copyGfs(const std::string& dir)
{
    std::filesystem::copy_file(shippedForecast(kGfsFile), dir + "/" + kGfsFile);
    return kGfsFile;
}

nlohmann::json withTimeLimit(nlohmann::json v, double hours)
{
    v["time_limit_h"] = hours;
    return v;
}

} // namespace

TEST(BatchCache, AForecastIsReadOnceForEveryDepartureAndTimeLimit)
{
    const std::string dir = batchScratch("read_once");
    const std::string gfs = copyGfs(dir);
    core::BatchCache cache;
    const nlohmann::json first = cache.run(job("a", coarseForecastVoyage(gfs, "2011-01-15T12:00:00Z"), dir));
    ASSERT_EQ(first["status"], "ok") << first.dump();
    ASSERT_EQ(cache.run(job("b", coarseForecastVoyage(gfs, "2011-01-16T06:00:00Z"), dir))["status"], "ok");
    ASSERT_EQ(cache.run(job("c", withTimeLimit(coarseForecastVoyage(gfs), 250.0), dir))["status"], "ok");
    EXPECT_EQ(cache.forecastReads(), 1);
    EXPECT_EQ(cache.passagesPrepared(), 1);

    // The file is gone: a job that read it again would fail ("cannot be read").
    std::filesystem::remove(dir + "/" + gfs);
    const nlohmann::json later = cache.run(job("d", coarseForecastVoyage(gfs, "2011-01-17T00:00:00Z"), dir));
    EXPECT_EQ(later["status"], "ok") << later.dump();
    EXPECT_EQ(later["plan"]["voyage"]["departure_time"], "2011-01-17T00:00:00Z");
    EXPECT_EQ(cache.forecastReads(), 1);

    // Another file is another read, and another passage (its sea differs).
    const nlohmann::json other =
        cache.run(job("e", coarseForecastVoyage(shippedForecast("wind_20x20.grib")), dir));
    EXPECT_EQ(other["status"], "ok") << other.dump();
    EXPECT_EQ(cache.forecastReads(), 2);
    EXPECT_EQ(cache.passagesPrepared(), 2);
}

TEST(BatchCache, AJobGivesTheSameBytesColdAndWarm)
{
    const std::string dir = batchScratch("same_bytes");
    const std::string gfs = copyGfs(dir);
    const core::BatchJob target = job("x", withTimeLimit(coarseForecastVoyage(gfs, "2011-01-16T00:00:00Z"), 245.0), dir);

    core::BatchCache cold;
    const std::string coldLine = core::resultLineText(cold.run(target));

    core::BatchCache warm; // prepared first from another departure and time limit
    ASSERT_EQ(warm.run(job("y", coarseForecastVoyage(gfs, "2011-01-15T12:00:00Z"), dir))["status"], "ok");
    ASSERT_EQ(warm.run(job("z", withTimeLimit(coarseForecastVoyage(gfs, "2011-01-18T00:00:00Z"), 260.0), dir))["status"],
              "ok");
    const std::string warmLine = core::resultLineText(warm.run(target));
    EXPECT_EQ(warm.passagesPrepared(), 1); // x was solved on y's passage
    EXPECT_EQ(nlohmann::json::diff(nlohmann::json::parse(coldLine), nlohmann::json::parse(warmLine)),
              nlohmann::json::array());
    EXPECT_TRUE(warmLine == coldLine); // the bytes (the diff above says where they differ)
    EXPECT_TRUE(core::resultLineText(warm.run(target)) == coldLine);
    EXPECT_NE(coldLine.find("\"departure_time\":\"2011-01-16T00:00:00Z\""), std::string::npos);
    EXPECT_NE(coldLine.find("\"time_limit_h\":245.0"), std::string::npos);
}

TEST(BatchCache, AJobsPlanIsThePlannersPlanOfItsVoyage)
{
    const std::string dir = batchScratch("planner_plan");
    const std::string gfs = copyGfs(dir);
    const core::BatchJob target = job("x", coarseForecastVoyage(gfs, "2011-01-16T00:00:00Z"), dir);
    core::BatchCache cache;
    (void)cache.run(job("w", coarseForecastVoyage(gfs, "2011-01-15T12:00:00Z"), dir)); // warm
    const nlohmann::json line = cache.run(target);
    // What passage-cli plan does: the voyage's own environment, read anew.
    const core::Planner planner(core::jobVoyage(target));
    nlohmann::json planned = core::planToJson(planner.run());
    for (auto& result : planned["results"]) {
        EXPECT_TRUE(result.contains("solve_ms")); // the one key a batch leaves out: a wall-clock time
        result.erase("solve_ms");
    }
    EXPECT_EQ(nlohmann::json::diff(line["plan"], planned), nlohmann::json::array());
    // Two strategies, both feasible over the held GFS wind (one step: the
    // same sea from any departure); the fuel passage-cli plan prints for this
    // grid: `plan --set environment.source=files --set 'environment.files=[
    // "tests/data/forecast/gfs...grib2"]' --set environment.outside_forecast=hold
    // --set speed_loss.weather_direction=data --set speed_loss.cform_k=22
    // --set grid.stages=10 --set grid.lateral_nodes=3 --set grid.lateral_spacing_nm=60
    // --set grid.max_lateral_step=1 --set land=none` gives 957.0 t fixed rpm,
    // 953.1 t variable rpm.
    ASSERT_EQ(line["plan"]["results"].size(), 2u);
    EXPECT_NEAR(line["plan"]["results"][0]["fuel_t"].get<double>(), 957.0, 0.05);
    EXPECT_NEAR(line["plan"]["results"][1]["fuel_t"].get<double>(), 953.1, 0.05);
}

TEST(BatchCache, AFailedJobIsAnErrorLineAndTheNextRuns)
{
    const std::string dir = batchScratch("failed_job");
    core::BatchCache cache;
    const nlohmann::json missing = cache.run(job("m", coarseForecastVoyage("absent.grib2"), dir));
    EXPECT_EQ(missing["status"], "error");
    EXPECT_EQ(missing["exit"], 2);
    EXPECT_NE(missing["error"].get<std::string>().find("absent.grib2"), std::string::npos) << missing.dump();
    EXPECT_FALSE(missing.contains("plan"));

    // 4476 nm in 100 h is 44.8 kn: beyond the ship at 90 rpm.
    const nlohmann::json late =
        cache.run(job("late", withTimeLimit(coarseForecastVoyage(shippedForecast(kGfsFile)), 100.0), dir));
    EXPECT_EQ(late["status"], "error");
    EXPECT_EQ(late["exit"], 3);
    EXPECT_EQ(late["error"].get<std::string>().rfind("no route meets the constraints for 2 of 2 strategies: ", 0), 0u)
        << late.dump();
    EXPECT_TRUE(late.contains("plan"));

    EXPECT_EQ(cache.run(job("fine", coarseForecastVoyage(shippedForecast(kGfsFile)), dir))["status"], "ok");
}

TEST(BatchCache, AJobStoppedByItsCallerIsCancelled)
{
    core::BatchCache cache;
    const nlohmann::json line =
        cache.run(job("c", coarseForecastVoyage(shippedForecast(kGfsFile)), ""), [] { return false; });
    EXPECT_EQ(line, nlohmann::json({{"id", "c"}, {"status", "cancelled"}}));
    EXPECT_EQ(cache.run(job("c", coarseForecastVoyage(shippedForecast(kGfsFile)), ""))["status"], "ok");
}

TEST(BatchCache, OnlyTheLastFourForecastsAreKept)
{
    // Five forecasts (the GFS file under five names: five reads), then the
    // first and the last again on another grid, so that no kept passage
    // answers the job and the forecast itself is looked up.
    const std::string dir = batchScratch("last_four_forecasts");
    const std::string gfs = copyGfs(dir);
    std::vector<std::string> names;
    for (int i = 0; i < 5; ++i) {
        names.push_back("forecast" + std::to_string(i) + ".grib2");
        std::filesystem::copy_file(dir + "/" + gfs, dir + "/" + names.back());
    }
    core::BatchCache cache;
    std::vector<std::string> firstLines;
    for (const std::string& name : names) {
        const nlohmann::json line = cache.run(job(name, coarseForecastVoyage(name), dir));
        ASSERT_EQ(line["status"], "ok") << line.dump();
        firstLines.push_back(core::resultLineText(line));
    }
    ASSERT_EQ(cache.forecastReads(), 5);
    const auto onAnotherGrid = [](nlohmann::json v) {
        v["grid"]["lateral_nodes"] = 2;
        return v;
    };
    // The last one is kept: no read.
    ASSERT_EQ(cache.run(job("e2", onAnotherGrid(coarseForecastVoyage(names[4])), dir))["status"], "ok");
    EXPECT_EQ(cache.forecastReads(), 5);
    // The first is not (four came after it): it is read again.
    ASSERT_EQ(cache.run(job("a2", onAnotherGrid(coarseForecastVoyage(names[0])), dir))["status"], "ok");
    EXPECT_EQ(cache.forecastReads(), 6);
    // The file is gone: a job that needed it read again would fail, one
    // answered by its kept passage does not.
    std::filesystem::remove(dir + "/" + names[0]);
    EXPECT_EQ(core::resultLineText(cache.run(job(names[0], coarseForecastVoyage(names[0]), dir))), firstLines[0]);
    EXPECT_EQ(cache.forecastReads(), 6);
}

// A batch manifest: lines expand into jobs with unique ids; a bad line is
// named by its number and key, and the others are kept.
#include "core/batch/BatchTestVoyages.h"

#include "support/InputErrorOf.h"

#include "batch/BatchCache.h"
#include "batch/BatchJob.h"
#include "plan/PreparedPassage.h"
#include "util/Error.h"

#include <gtest/gtest.h>

#include <sstream>

using namespace passage;
using passage::test::coarseForecastVoyage;
using passage::test::inputErrorOf;

namespace {

std::string lineOf(const nlohmann::json& j) { return j.dump(); }

std::vector<core::BatchJob> expand(const nlohmann::json& line, int number = 1)
{
    return core::expandManifestLine(lineOf(line), number, "/data/manifests");
}

} // namespace

TEST(BatchManifest, APlainLineIsOneJobWithItsIdLineAndFolder)
{
    const nlohmann::json voyage = core::voyagePresetJson("paper");
    const auto jobs = expand({{"id", "tokyo-sf"}, {"voyage", voyage}}, 7);
    ASSERT_EQ(jobs.size(), 1u);
    EXPECT_EQ(jobs[0].id, "tokyo-sf");
    EXPECT_EQ(jobs[0].line, 7);
    EXPECT_EQ(jobs[0].baseDirectory, "/data/manifests");
    EXPECT_EQ(jobs[0].voyage, voyage);
}

TEST(BatchManifest, DeparturesCrossForecastsDeparturesFirst)
{
    const nlohmann::json line = {{"id", "ship7"},
                                 {"voyage", coarseForecastVoyage("old.grib2")},
                                 {"departures", {"2011-01-15T12:00:00Z", "2011-01-16T00:00:00Z"}},
                                 {"forecasts", {"m0.grib2", "m1.grib2", {"m2-wind.grib2", "m2-waves.grib2"}}}};
    const auto jobs = expand(line);
    ASSERT_EQ(jobs.size(), 6u); // 2 departures x 3 forecasts
    const std::vector<std::string> ids = {"ship7/d0/f0", "ship7/d0/f1", "ship7/d0/f2",
                                          "ship7/d1/f0", "ship7/d1/f1", "ship7/d1/f2"};
    for (size_t k = 0; k < jobs.size(); ++k)
        EXPECT_EQ(jobs[k].id, ids[k]);
    EXPECT_EQ(jobs[4].voyage["departure_time"], "2011-01-16T00:00:00Z");
    EXPECT_EQ(jobs[4].voyage["environment"]["files"], nlohmann::json({"m1.grib2"}));
    EXPECT_EQ(jobs[5].voyage["environment"]["files"], nlohmann::json({"m2-wind.grib2", "m2-waves.grib2"}));
    // The other environment keys of the line's voyage are kept.
    EXPECT_EQ(jobs[5].voyage["environment"]["outside_forecast"], "hold");
}

TEST(BatchManifest, DeparturesAloneOrForecastsAloneNameTheirJobsByThatIndex)
{
    const auto byDeparture = expand({{"id", "a"},
                                     {"voyage", coarseForecastVoyage("x.grib2")},
                                     {"departures", {"2011-01-15T12:00:00Z", "2011-01-15T18:00:00Z", "2011-01-16T00:00:00Z"}}});
    ASSERT_EQ(byDeparture.size(), 3u);
    EXPECT_EQ(byDeparture[2].id, "a/d2");
    EXPECT_EQ(byDeparture[2].voyage["environment"]["files"], nlohmann::json({"x.grib2"}));
    // The paper's analytic sea becomes a files environment; its paper keys go.
    const auto byForecast = expand({{"id", "b"}, {"voyage", core::voyagePresetJson("paper")}, {"forecasts", {"y.grib2"}}});
    ASSERT_EQ(byForecast.size(), 1u);
    EXPECT_EQ(byForecast[0].id, "b/f0");
    EXPECT_EQ(byForecast[0].voyage["environment"]["source"], "files");
    EXPECT_FALSE(byForecast[0].voyage["environment"].contains("gyre"));
}

TEST(BatchManifest, RelativeForecastNamesAreReadFromTheManifestsFolder)
{
    const auto jobs = expand({{"id", "a"}, {"voyage", coarseForecastVoyage("x.grib2")}, {"forecasts", {"sub/y.grib2"}}});
    const core::Voyage v = core::jobVoyage(jobs.at(0));
    EXPECT_EQ(core::griddedOptions(*v.environment.files(), v).files,
              std::vector<std::string>{"/data/manifests/sub/y.grib2"});
}

TEST(BatchManifest, ABadLineIsNamedByItsNumberAndKey)
{
    const nlohmann::json paper = core::voyagePresetJson("paper");
    EXPECT_NE(inputErrorOf([] { core::expandManifestLine("{\"id\": \"a\", ", 4, "/d"); }).find("line 4: not JSON"),
              std::string::npos);
    EXPECT_NE(inputErrorOf([] { core::expandManifestLine("[1, 2]", 4, "/d"); }).find("line 4: expected a JSON object"),
              std::string::npos);
    EXPECT_NE(inputErrorOf([&] { expand({{"voyage", paper}}, 5); }).find("line 5: id: missing"), std::string::npos);
    EXPECT_NE(inputErrorOf([&] { expand({{"id", 12}, {"voyage", paper}}, 5); }).find("line 5: id: 12 is not"),
              std::string::npos);
    EXPECT_NE(inputErrorOf([&] { expand({{"id", "a"}}, 6); }).find("line 6: voyage: expected a voyage-file object"),
              std::string::npos);
    EXPECT_NE(inputErrorOf([&] { expand({{"id", "a"}, {"voyage", paper}, {"departure", "x"}}, 6); })
                  .find("line 6: departure: unknown key"),
              std::string::npos);
    EXPECT_NE(inputErrorOf([&] {
                  expand({{"id", "a"}, {"voyage", paper}, {"departures", {"2011-01-15T12:00:00Z", "noon"}}}, 8);
              }).find("line 8: departures[1]: \"noon\" is not an ISO 8601 UTC time"),
              std::string::npos);
    EXPECT_NE(inputErrorOf([&] { expand({{"id", "a"}, {"voyage", paper}, {"departures", nlohmann::json::array()}}, 8); })
                  .find("line 8: departures: expected a non-empty array"),
              std::string::npos);
    EXPECT_NE(inputErrorOf([&] { expand({{"id", "a"}, {"voyage", paper}, {"forecasts", {"a.grib2", {""}}}}, 9); })
                  .find("line 9: forecasts[1]: [\"\"] is not a file name"),
              std::string::npos);
}

TEST(BatchManifest, AVoyageKeyOutOfRangeIsNamedWithItsLineAndJob)
{
    nlohmann::json voyage = core::voyagePresetJson("paper");
    voyage["grid"]["stages"] = -3;
    const std::string message =
        inputErrorOf([&] { expand({{"id", "a"}, {"voyage", voyage}, {"departures", {"2011-01-15T12:00:00Z"}}}, 11); });
    EXPECT_EQ(message.rfind("line 11: job 'a/d0': voyage", 0), 0u) << message;
    EXPECT_NE(message.find("stages"), std::string::npos) << message;
}

TEST(BatchManifest, AMalformedLineInTheMiddleIsAnEntryAndTheRestAreKept)
{
    const nlohmann::json paper = core::voyagePresetJson("paper");
    std::istringstream in(lineOf({{"id", "first"}, {"voyage", paper}}) + "\n" + "{\"id\": \"broken\", \"voyage\": {\n" +
                          "\n" + lineOf({{"id", "third"}, {"voyage", paper}, {"departures", {"2026-06-01T00:00:00Z"}}}) +
                          "\n");
    const auto entries = core::parseManifest(in, "m.jsonl", "/d");
    ASSERT_EQ(entries.size(), 3u); // the blank line 3 is no entry
    EXPECT_TRUE(entries[0].isJob());
    EXPECT_EQ(entries[0].job.id, "first");
    ASSERT_FALSE(entries[1].isJob());
    EXPECT_EQ(entries[1].error.line, 2);
    EXPECT_EQ(entries[1].error.id, ""); // the broken line's id cannot be read: the line is not JSON
    EXPECT_EQ(entries[1].error.message.rfind("m.jsonl: line 2: not JSON", 0), 0u) << entries[1].error.message;
    ASSERT_TRUE(entries[2].isJob());
    EXPECT_EQ(entries[2].job.id, "third/d0");
    EXPECT_EQ(entries[2].job.line, 4);
}

TEST(BatchManifest, AMalformedLineWithAnIdKeepsTheId)
{
    nlohmann::json voyage = core::voyagePresetJson("paper");
    voyage["time_limit_h"] = -1;
    std::istringstream in(lineOf({{"id", "x"}, {"voyage", voyage}}) + "\n");
    const auto entries = core::parseManifest(in, "m.jsonl", "/d");
    ASSERT_EQ(entries.size(), 1u);
    EXPECT_EQ(entries[0].error.line, 1);
    EXPECT_EQ(entries[0].error.id, "x");
    EXPECT_NE(entries[0].error.message.find("time_limit_h"), std::string::npos) << entries[0].error.message;
}

TEST(BatchManifest, TwoJobsWithOneIdAreRefusedNamingBothLines)
{
    const nlohmann::json paper = core::voyagePresetJson("paper");
    // "a/d0" is both line 1's first departure and line 3's own id.
    std::istringstream in(lineOf({{"id", "a"}, {"voyage", paper}, {"departures", {"2026-06-01T00:00:00Z"}}}) + "\n" +
                          lineOf({{"id", "b"}, {"voyage", paper}}) + "\n" + lineOf({{"id", "a/d0"}, {"voyage", paper}}) +
                          "\n");
    const std::string message = inputErrorOf([&] { core::parseManifest(in, "m.jsonl", "/d"); });
    EXPECT_NE(message.find("m.jsonl: line 3: job id 'a/d0' is also the id of a job of line 1"), std::string::npos)
        << message;
}

TEST(BatchManifest, AMissingManifestIsAnInputError)
{
    EXPECT_NE(inputErrorOf([] { core::readManifest("/nonexistent/m.jsonl"); })
                  .find("manifest '/nonexistent/m.jsonl' cannot be read"),
              std::string::npos);
}

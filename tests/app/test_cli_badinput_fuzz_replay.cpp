// Every input under tests/data/fuzz/<harness>/ (a fuzzer's finding, or a
// crash reported before the harnesses existed) replayed through the harness
// body that found it (tests/fuzz/FuzzTargets.h): each must end in a result
// or an InputError, and the CLI must refuse the route ones with exit 2.
#include "fuzz/FuzzTargets.h"
#include "support/CliRun.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

TEST(BadInputFuzzReplay, EveryRegressionInputEndsInAResultOrAnInputError)
{
    const fs::path root = fs::path(PASSAGE_TEST_DATA_DIR) / "fuzz";
    int replayed = 0;
    for (const auto& harness : fs::directory_iterator(root)) {
        if (!harness.is_directory())
            continue;
        const passage::fuzz::Target target = passage::fuzz::targetNamed(harness.path().filename().string());
        ASSERT_NE(target, nullptr) << "no harness named " << harness.path();
        for (const auto& input : fs::directory_iterator(harness.path())) {
            std::ifstream in(input.path(), std::ios::binary);
            const std::string bytes((std::istreambuf_iterator<char>(in)), {});
            SCOPED_TRACE(input.path().string());
            EXPECT_NO_THROW(target(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
            ++replayed;
        }
    }
    // The crash classes of issue 14: deep GeoJSON coordinates and
    // properties, deep voyage names, variables and --set values, 1e400;
    // and the NetCDF that crashes libhdf5 (read in passage-forecast-probe).
    EXPECT_GE(replayed, 7);
}

TEST(BadInputFuzzReplay, RegressionRoutesAreRefusedByTheCli)
{
    const fs::path geojson = fs::path(PASSAGE_TEST_DATA_DIR) / "fuzz" / "geojson";
    for (const auto& input : fs::directory_iterator(geojson)) {
        const fs::path copy = fs::path(PASSAGE_BINARY_DIR) / "test_scratch" / (input.path().stem().string() + ".geojson");
        fs::create_directories(copy.parent_path());
        fs::copy_file(input.path(), copy, fs::copy_options::overwrite_existing);
        const passage::test::CliRun r = passage::test::runCli("evaluate " + copy.string() + " --quiet");
        EXPECT_EQ(r.status, 2) << input.path() << ": " << r.output.substr(0, 500);
    }
}

// passage-cli with damaged forecast files: a NetCDF that crashes libhdf5 is
// exit 2 naming it (read first in passage-forecast-probe), a GRIB message
// GDAL skips is named in the plan's notes and the plan still plans, and a
// GRIB cut short is exit 2 naming the band.
#include "support/CliRun.h"
#include "support/SyntheticForecast.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace {

using passage::test::CliRun;

const std::string kMetNo = std::string(PASSAGE_TEST_DATA_DIR) + "/forecast/mywavewam4_weatherapi_n-northsea.grb";

std::string readBytes(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

void writeBytes(const std::string& path, const std::string& bytes)
{
    std::ofstream(path, std::ios::binary) << bytes;
}

/// The byte offset of GRIB1 message `number` (from 1), walking the 3-byte
/// total lengths of section 0 (WMO FM 92 GRIB edition 1, octets 5-7).
std::size_t gribMessageOffset(const std::string& bytes, int number)
{
    std::size_t pos = 0;
    for (int m = 1; m < number; ++m) {
        EXPECT_EQ(bytes.compare(pos, 4, "GRIB"), 0) << "message " << m;
        const auto octet = [&](std::size_t i) { return static_cast<unsigned char>(bytes.at(pos + i)); };
        pos += (std::size_t(octet(4)) << 16) | (std::size_t(octet(5)) << 8) | octet(6);
    }
    return pos;
}

/// 59.5N 0.5E to 60N 3.5E (96 nm, open North Sea) inside the MET Norway
/// wave file (58.4N..62.1N, 2.1W..6.1E, hourly from 2019-11-06T18Z), BN from
/// its waves.
std::string northSeaVoyage(const std::string& dir, const std::string& forecast)
{
    const nlohmann::json v = {
        {"departure", {{"name", "west"}, {"lat", 59.5}, {"lon", 0.5}}},
        {"arrival", {{"name", "east"}, {"lat", 60.0}, {"lon", 3.5}}},
        {"time_limit_h", 14.0},
        {"strategies", {"variable-rpm"}},
        {"rpm", {{"min", 65.0}, {"max", 90.0}, {"step", 1.0}}},
        {"grid", {{"stages", 10}, {"lateral_nodes", 2}, {"lateral_spacing_nm", 5.0}, {"max_lateral_step", 1}}},
        {"environment", {{"source", "files"}, {"files", {forecast}}, {"bn_from", "waves"}}},
        {"departure_time", "2019-11-06T18:00:00Z"}};
    const std::string path = dir + "/voyage.json";
    writeBytes(path, v.dump(2));
    return path;
}

std::vector<std::string> planNotes(const std::string& json)
{
    std::ifstream in(json);
    return nlohmann::json::parse(in).at("notes").get<std::vector<std::string>>();
}

bool anyMentions(const std::vector<std::string>& notes, const std::string& text)
{
    return std::any_of(notes.begin(), notes.end(), [&](const std::string& n) { return n.find(text) != std::string::npos; });
}

} // namespace

TEST(BadInputForecastFiles, ANetcdfThatCrashesLibhdf5IsRefusedNotFatal)
{
    const std::string dir = passage::test::scratchDirectory("badinput_hdf5_crash");
    // The fuzzer's finding (tests/data/fuzz/README.md): gdalinfo on it is SIGSEGV.
    const std::string nc = dir + "/damaged.nc";
    fs::copy_file(std::string(PASSAGE_TEST_DATA_DIR) + "/fuzz/forecast/netcdf4-hdf5-free-segv.nc", nc,
                  fs::copy_options::overwrite_existing);
    const nlohmann::json voyage = {
        {"departure", {{"name", "west"}, {"lat", 30.0}, {"lon", -160.0}}},
        {"arrival", {{"name", "east"}, {"lat", 30.0}, {"lon", -150.0}}},
        {"time_limit_h", 36.0},
        {"environment", {{"source", "files"}, {"files", {nc}}, {"bn_from", "wind"}}},
        {"departure_time", "2026-06-01T00:00:00Z"}};
    writeBytes(dir + "/voyage.json", voyage.dump());
    const CliRun r = passage::test::runCli("plan --quiet " + dir + "/voyage.json --json " + dir + "/plan.json");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(nc + ": the NetCDF/HDF5 library crashed reading it ("), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("the file is damaged; expected a NetCDF (classic or netCDF-4/HDF5) forecast file"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(dir + "/plan.json"));
}

TEST(BadInputForecastFiles, ADamagedGribMessageIsNamedInTheNotesAndThePlanStillPlans)
{
    const std::string dir = passage::test::scratchDirectory("badinput_grib_damaged_message");
    // Message 11 of the 146 (73 hourly steps of HTSGW and DIRPW, 1480 bytes
    // each: 216 080 bytes) claims GRIB edition 9 (octet 8): GDAL's GRIB
    // reader skips it and reads the other 145.
    std::string bytes = readBytes(kMetNo);
    ASSERT_EQ(bytes.size(), 146u * 1480u);
    const std::size_t eleventh = gribMessageOffset(bytes, 11);
    ASSERT_EQ(eleventh, 10u * 1480u);
    ASSERT_EQ(bytes[eleventh + 7], 1); // edition 1
    bytes[eleventh + 7] = 9;
    const std::string damaged = dir + "/damaged.grb";
    writeBytes(damaged, bytes);

    const CliRun r = passage::test::runCli("plan --quiet " + northSeaVoyage(dir, damaged) + " --json " + dir + "/plan.json");
    ASSERT_EQ(r.status, 0) << r.output;
    const std::vector<std::string> notes = planNotes(dir + "/plan.json");
    EXPECT_TRUE(anyMentions(notes, damaged + ": GRIB message 11 of 146 is damaged and was skipped (GDAL decoded 145 "
                                             "fields); a missing time step is interpolated between its neighbours"))
        << nlohmann::json(notes).dump(1);
    std::ifstream in(dir + "/plan.json");
    const nlohmann::json plan = nlohmann::json::parse(in);
    ASSERT_EQ(plan.at("results").size(), 1u);
    EXPECT_GT(plan.at("results")[0].at("fuel_t").get<double>(), 0.0);

    // The undamaged file: the same plan without the note.
    const CliRun whole = passage::test::runCli("plan --quiet " + northSeaVoyage(dir, kMetNo) + " --json " + dir + "/whole.json");
    ASSERT_EQ(whole.status, 0) << whole.output;
    EXPECT_FALSE(anyMentions(planNotes(dir + "/whole.json"), "damaged")) << whole.output;
}

TEST(BadInputForecastFiles, AGribCutShortIsRefusedNamingTheBand)
{
    const std::string dir = passage::test::scratchDirectory("badinput_grib_cut_short");
    // Cut at 200 000 bytes: message 136 (bytes 199 800..201 279) keeps 200 of
    // its 1480 bytes; GDAL lists it as band 136 (DIRPW: even bands) and fails to read it.
    const std::string cut = dir + "/cut.grb";
    writeBytes(cut, readBytes(kMetNo).substr(0, 200000));
    const CliRun r = passage::test::runCli("plan --quiet " + northSeaVoyage(dir, cut));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(cut + ": cannot read band 136 of DIRPW@0-HTGL"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("the file is damaged or cut short there; expected every GRIB message whole"),
              std::string::npos)
        << r.output;
}

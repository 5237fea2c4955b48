#pragma once
// Small, fast voyages for the batch tests: the paper's Tokyo -> San
// Francisco over the shipped GFS 10 m wind (tests/data/forecast, one step
// valid 2011-01-15T12Z, held for the voyage), on a coarse grid without land:
// a plan of two strategies takes well under a second.
#include "voyage/Voyage.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace passage::test {

inline const std::string kGfsFile = "gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2";
inline std::string shippedForecast(const std::string& name)
{
    return std::string(PASSAGE_TEST_DATA_DIR) + "/forecast/" + name;
}

/// The paper voyage, coarse, over `forecastFile` (a name relative to the
/// manifest's folder, or a path), departing at `departure`.
inline nlohmann::json coarseForecastVoyage(const std::string& forecastFile,
                                           const std::string& departure = "2011-01-15T12:00:00Z")
{
    nlohmann::json v = core::voyagePresetJson("paper");
    core::applySetting(v, "environment.source=files");
    v["environment"]["files"] = {forecastFile};
    v["environment"]["outside_forecast"] = "hold";
    core::applySetting(v, "speed_loss.weather_direction=data");
    core::applySetting(v, "speed_loss.cform_k=22");
    v["grid"] = {{"stages", 10}, {"lateral_nodes", 3}, {"lateral_spacing_nm", 60.0}, {"max_lateral_step", 1}};
    v["land"] = "none";
    v["strategies"] = {"fixed-rpm", "variable-rpm"};
    v["departure_time"] = departure;
    return v;
}

/// A folder of its own under the build tree, emptied (gtest cases run as parallel processes).
inline std::string batchScratch(const std::string& testName)
{
    const std::filesystem::path dir = std::filesystem::path(PASSAGE_BINARY_DIR) / "test_scratch" / "batch" / testName;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

} // namespace passage::test

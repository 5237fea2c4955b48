#pragma once

// Shared by the route-file tests: synthetic plans, a scratch directory and a
// way to run the external tools (xmllint, ogrinfo) that judge our files.

#include "geo/Geodesy.h"
#include "plan/Plan.h"
#include "routefiles/Route.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace passage::test {

using namespace passage::core;

inline std::string routeDataDir()
{
    return std::string(PASSAGE_TEST_DATA_DIR) + "/routefiles";
}

inline std::string rtzSchema(const std::string& version /* "1_0", "1_1", "1_2" */)
{
    return routeDataDir() + "/rtz/xsd/RTZ_Schema_version_" + version + ".xsd";
}

struct CommandResult {
    int exitCode = -1;
    std::string output;
};

/// Runs a shell command, capturing stdout and stderr together.
inline CommandResult runCommand(const std::string& command)
{
    CommandResult result;
    FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
    if (!pipe)
        return result;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0)
        result.output.append(buf, n);
    const int status = ::pclose(pipe);
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

inline std::string quoted(const std::string& path)
{
    return "'" + path + "'";
}

/// A tool the tests need; its absence fails the test rather than skipping it.
inline bool haveTool(const std::string& name)
{
    return runCommand("command -v " + name + " >/dev/null").exitCode == 0;
}

inline std::string readText(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void writeText(const std::string& path, const std::string& text)
{
    std::ofstream out(path, std::ios::binary);
    out << text;
}

/// A fresh directory under the build tree, removed with everything in it.
class ScratchDir {
public:
    ScratchDir()
    {
        std::random_device rd;
        path_ = std::filesystem::path(PASSAGE_BINARY_DIR) / "test-scratch"
                / ("routefiles-" + std::to_string(rd()) + std::to_string(rd()));
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir()
    {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    std::string file(const std::string& name) const { return (path_ / name).string(); }
    std::string path() const { return path_.string(); }
    std::size_t entryCount() const
    {
        return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(path_),
                                                      std::filesystem::directory_iterator()));
    }

private:
    std::filesystem::path path_;
};

/// A feasible result whose legs join `points` in order, with speeds, rpm,
/// power and fuel that vary from leg to leg so that a value written into
/// the wrong leg shows.
inline StrategyResult resultAlong(const std::vector<LatLon>& points, const std::function<double(std::size_t)>& rpmOfLeg,
                                  const std::string& strategy)
{
    StrategyResult r;
    // A name that is none of the strategies stands for an imported route.
    r.strategy = strategyFromName(strategy).value_or(Strategy::FixedRpm);
    if (!strategyFromName(strategy))
        r.importedName = strategy;
    r.feasible = true;
    double t_h = 0.0, fuel_t = 0.0, distance_nm = 0.0;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        Leg leg;
        leg.from = points[i];
        leg.to = points[i + 1];
        const GeodesicInverse g = geodesicInverse(leg.from, leg.to);
        leg.distance_nm = g.distance_m / kMetresPerNauticalMile;
        leg.course_deg = g.initialBearing_deg;
        leg.rpm = rpmOfLeg(i);
        leg.sog_kn = 17.0 + 2.0 * std::sin(0.3 * static_cast<double>(i));
        leg.stw_kn = leg.sog_kn + 0.4 * std::cos(0.7 * static_cast<double>(i));
        leg.duration_h = leg.distance_nm / leg.sog_kn;
        leg.start_h = t_h;
        leg.power_kw = 20000.0 * std::pow(leg.rpm / 80.0, 3.0);
        leg.fuel_t = leg.power_kw * leg.duration_h * 170.0e-6;
        t_h += leg.duration_h;
        fuel_t += leg.fuel_t;
        distance_nm += leg.distance_nm;
        r.legs.push_back(leg);
    }
    r.eta_h = t_h;
    r.fuel_t = fuel_t;
    r.distance_nm = distance_nm;
    return r;
}

inline const LatLon kTokyo{34.8, 140.2};
inline const LatLon kSanFrancisco{37.75, -122.7};

/// Tokyo Bay approach to San Francisco on the great circle, 40 legs: it
/// crosses 180° near 47.5N.
inline StrategyResult tokyoToSanFrancisco(const std::string& strategy = "fixed-rpm")
{
    return resultAlong(geodesicLine(kTokyo, kSanFrancisco, 40),
                       [](std::size_t i) { return 70.0 + 0.25 * static_cast<double>(i % 7); }, strategy);
}

/// Differences in degrees across the 180° meridian.
inline double positionError_deg(const LatLon& a, const LatLon& b)
{
    return std::max(std::abs(a.lat_deg - b.lat_deg), std::abs(longitudeDifference(a.lon_deg, b.lon_deg)));
}

inline void expectOptionalNear(const std::optional<double>& expected, const std::optional<double>& actual,
                               double tolerance, const std::string& what)
{
    ASSERT_EQ(expected.has_value(), actual.has_value()) << what;
    if (expected) {
        EXPECT_NEAR(*expected, *actual, tolerance) << what;
    }
}

/// Same waypoints (to 1e-7 degree), names and schedule; `legValues` also
/// compares rpm, speed through water, power and fuel.
inline void expectSameRoute(const Route& expected, const Route& actual, bool legValues, const std::string& what)
{
    ASSERT_EQ(expected.waypoints.size(), actual.waypoints.size()) << what;
    for (std::size_t i = 0; i < expected.waypoints.size(); ++i) {
        const RouteWaypoint& e = expected.waypoints[i];
        const RouteWaypoint& a = actual.waypoints[i];
        const std::string at = what + ", waypoint " + std::to_string(i);
        EXPECT_LT(positionError_deg(e.position, a.position), 1e-7) << at;
        EXPECT_GE(a.position.lon_deg, -180.0) << at;
        EXPECT_LT(a.position.lon_deg, 180.0) << at;
        EXPECT_EQ(e.name, a.name) << at;
        expectOptionalNear(e.eta_h, a.eta_h, 1e-6, at + " eta_h");
        EXPECT_EQ(e.etaUtc, a.etaUtc) << at;
        const bool last = i + 1 == expected.waypoints.size();
        if (!last) {
            expectOptionalNear(e.speed_kn, a.speed_kn, 1e-6, at + " speed_kn");
            if (legValues) {
                expectOptionalNear(e.rpm, a.rpm, 1e-6, at + " rpm");
                expectOptionalNear(e.stw_kn, a.stw_kn, 1e-6, at + " stw_kn");
                expectOptionalNear(e.power_kw, a.power_kw, 1e-6, at + " power_kw");
                expectOptionalNear(e.fuel_t, a.fuel_t, 1e-6, at + " fuel_t");
            }
        }
    }
}

} // namespace passage::test

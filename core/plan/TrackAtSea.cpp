#include "plan/TrackAtSea.h"

#include "plan/PreparedPassage.h"

#include "geo/Geodesy.h"
#include "land/LandMask.h"
#include "util/Error.h"
#include "util/NumberFormat.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace passage::core {
namespace {

constexpr double kSampleSpacing_nm = 1.0;

/// The longest run of land along the geodesic a → b, nm, and where it starts.
double longestLandRun_nm(const LandMask& land, const LatLon& a, const LatLon& b, LatLon& runStart)
{
    const double length_nm = geodesicInverse(a, b).distance_m / kMetresPerNauticalMile;
    const int segments = std::max(1, static_cast<int>(std::ceil(length_nm / kSampleSpacing_nm)));
    const std::vector<LatLon> points = geodesicLine(a, b, segments);
    const double step_nm = length_nm / segments;
    double longest = 0.0, run = 0.0;
    LatLon start{};
    for (const LatLon& p : points) {
        if (!land.isLand(p)) {
            run = 0.0;
            continue;
        }
        if (run == 0.0)
            start = p;
        run += step_nm;
        if (run > longest) {
            longest = run;
            runStart = start;
        }
    }
    return longest;
}

} // namespace

void requireTrackAtSea(const Voyage& voyage, const std::vector<LatLon>& track, const std::string& where)
{
    const std::string path = landPathOf(voyage);
    if (path.empty() || track.size() < 2)
        return;
    const LandMask land = LandMask::load(path);
    for (std::size_t i = 0; i + 1 < track.size(); ++i) {
        LatLon start{};
        const double run_nm = longestLandRun_nm(land, track[i], track[i + 1], start);
        if (run_nm > kMaxLandCrossing_nm)
            throw InputError(where + ": leg " + std::to_string(i) + " (waypoint " + std::to_string(i) + " to " +
                             std::to_string(i + 1) + ") crosses land for about " + fixedText(run_nm, 0) +
                             " nm from " + positionText(start, 2) + " (" + land.sourceName() +
                             "); expected a route at sea (at most " + fixedText(kMaxLandCrossing_nm, 0) +
                             " nm over the coast's land), or \"land\": \"none\" to sail it as given");
    }
}

} // namespace passage::core

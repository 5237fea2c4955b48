#include "sailing/TrackSampling.h"

#include "geo/Geodesy.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace passage::core {
namespace {

/// A waypoint this close to a stage line is on it: the export writes
/// positions to 1e-7 degrees (about 1 cm), the grid lays nodes exactly.
constexpr double kOnLine_m = 0.5;
/// Pieces shorter than this carry no cost worth a look-up.
constexpr double kShortestPiece_m = 1e-3;

/// A route as cumulative distance and a position at any distance along it.
class TrackLine {
public:
    explicit TrackLine(const std::vector<LatLon>& track) : track_(track), along_m_(track.size(), 0.0)
    {
        for (size_t i = 1; i < track.size(); ++i)
            along_m_[i] = along_m_[i - 1] + geodesicInverse(track[i - 1], track[i]).distance_m;
    }
    double at(size_t waypoint) const { return along_m_[waypoint]; }
    double length(size_t leg) const { return along_m_[leg + 1] - along_m_[leg]; }
    LatLon position(double s_m) const
    {
        const auto it = std::upper_bound(along_m_.begin(), along_m_.end(), s_m);
        size_t leg = it == along_m_.begin() ? 0 : static_cast<size_t>(it - along_m_.begin()) - 1;
        leg = std::min(leg, track_.size() - 2);
        const double len = length(leg);
        return len > 0.0 ? geodesicInterpolate(track_[leg], track_[leg + 1], (s_m - along_m_[leg]) / len) : track_[leg];
    }

private:
    const std::vector<LatLon>& track_;
    std::vector<double> along_m_;
};

/// The fraction of leg a→b where it crosses `line` (signs fa and fb differ).
double crossingFraction(const StageLines& lines, int line, const LatLon& a, const LatLon& b, double fa)
{
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 50; ++it) {
        const double mid = 0.5 * (lo + hi);
        const double f = lines.ahead_m(line, geodesicInterpolate(a, b, mid));
        if ((f < 0.0) == (fa < 0.0))
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

/// Distances along the route where it meets a stage line, sorted: the ends,
/// waypoints on a line, and crossings inside legs.
std::vector<double> stageCuts(const std::vector<LatLon>& track, const TrackLine& line, const StageLines& lines)
{
    std::vector<double> cuts{0.0, line.at(track.size() - 1)};
    std::vector<double> previous;
    for (size_t i = 0; i < track.size(); ++i) {
        std::vector<double> f(static_cast<size_t>(std::max(0, lines.stages() - 1)));
        for (int k = 1; k < lines.stages(); ++k) {
            double& v = f[static_cast<size_t>(k - 1)];
            v = lines.ahead_m(k, track[i]);
            if (std::fabs(v) <= kOnLine_m) {
                v = 0.0;
                cuts.push_back(line.at(i));
            }
            const double before = i > 0 ? previous[static_cast<size_t>(k - 1)] : 0.0;
            if (i > 0 && before != 0.0 && v != 0.0 && (before < 0.0) != (v < 0.0))
                cuts.push_back(line.at(i - 1)
                               + line.length(i - 1) * crossingFraction(lines, k, track[i - 1], track[i], before));
        }
        previous = std::move(f);
    }
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    return cuts;
}

std::vector<LegGeometry> stageTrackGeometry(const std::vector<LatLon>& track, const StageLines& lines)
{
    const TrackLine line(track);
    const std::vector<double> cuts = stageCuts(track, line, lines);
    std::vector<LegGeometry> legs;
    for (size_t i = 0; i + 1 < track.size(); ++i) {
        LegGeometry g;
        g.from = track[i];
        g.to = track[i + 1];
        const GeodesicInverse inv = geodesicInverse(g.from, g.to);
        g.distance_m = inv.distance_m;
        g.course_deg = inv.initialBearing_deg;
        const double s0 = line.at(i), s1 = line.at(i + 1);
        // The cuts inside this leg, then each piece between them in the sea
        // of the stage part that holds it.
        std::vector<double> ends{s0};
        for (double c : cuts)
            if (c > s0 && c < s1)
                ends.push_back(c);
        ends.push_back(s1);
        for (size_t p = 0; p + 1 < ends.size(); ++p) {
            if (ends[p + 1] - ends[p] < kShortestPiece_m && ends.size() > 2)
                continue;
            const double mid = 0.5 * (ends[p] + ends[p + 1]);
            const auto after = std::upper_bound(cuts.begin(), cuts.end(), mid);
            const double partEnd = after == cuts.end() ? cuts.back() : *after;
            const double partStart = after == cuts.begin() ? cuts.front() : *(after - 1);
            const LatLon sea = line.position(0.5 * (partStart + partEnd));
            const double t0 = g.distance_m > 0.0 ? (ends[p] - s0) / g.distance_m : 0.0;
            const double t1 = g.distance_m > 0.0 ? (ends[p + 1] - s0) / g.distance_m : 1.0;
            g.samples.push_back(legPiece(g.from, g.to, g.distance_m, t0, t1, &sea));
        }
        legs.push_back(std::move(g));
    }
    return legs;
}

} // namespace

StageLines::StageLines(const LatLon& departure, const LatLon& arrival, int stages)
    : centre_(geodesicLine(departure, arrival, std::max(1, stages)))
{
    // The same track directions as RouteGrid's great-circle grid, so its
    // nodes lie on these lines.
    for (size_t k = 0; k + 1 < centre_.size(); ++k)
        track_deg_.push_back(geodesicInverse(centre_[k], centre_[k + 1]).initialBearing_deg);
}

double StageLines::ahead_m(int line, const LatLon& p) const
{
    const GeodesicInverse g = geodesicInverse(centre_[static_cast<size_t>(line)], p);
    if (g.distance_m == 0.0)
        return 0.0;
    return g.distance_m * std::cos((g.initialBearing_deg - track_deg_[static_cast<size_t>(line)]) * kDegToRad);
}

std::vector<LegGeometry> trackGeometry(const std::vector<LatLon>& track, const SeaSampling& sampling,
                                       const StageLines* lines)
{
    if (sampling.reading == SeaReading::Stage) {
        if (!lines)
            throw std::logic_error("trackGeometry: the stage reading needs the stage lines");
        return stageTrackGeometry(track, *lines);
    }
    std::vector<LegGeometry> legs;
    for (size_t i = 0; i + 1 < track.size(); ++i)
        legs.push_back(makeLegGeometry(track[i], track[i + 1], sampling));
    return legs;
}

} // namespace passage::core

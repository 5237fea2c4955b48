#include "environment/Environment.h"

#include "util/Error.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace passage::core {

Coverage Environment::coverage(const std::vector<LatLon>&, double, double) const { return {}; }

std::vector<std::string> Environment::requireCoverage(const std::vector<LatLon>& corridor, double fromTime_s,
                                                      double toTime_s) const
{
    Coverage c = coverage(corridor, fromTime_s, toTime_s);
    if (!c.ok)
        throw InputError(c.reason);
    return std::move(c.notes);
}

SeaRange SeaRange::of(const Conditions& c)
{
    SeaRange r;
    r.data = !std::isnan(c.beaufort);
    r.beaufortLeast = r.beaufortMost = c.beaufort;
    r.wholeBeaufort = c.beaufort == std::floor(c.beaufort);
    r.fromStart_deg = c.weatherFrom_deg;
    r.fromWidth_deg = 0.0;
    r.waveHeightLeast = c.waveHeight_m;
    const double east = std::isnan(c.currentEast_mps) ? 0.0 : c.currentEast_mps;
    const double north = std::isnan(c.currentNorth_mps) ? 0.0 : c.currentNorth_mps;
    r.currentEastLeast = r.currentEastMost = east;
    r.currentNorthLeast = r.currentNorthMost = north;
    return r;
}

SeaRange SeaRange::none()
{
    SeaRange r;
    r.data = false;
    return r;
}

namespace {

/// The least arc holding two arcs (each from its start clockwise over its
/// width): it starts at one of their starts.
void uniteArcs(double& start, double& width, double otherStart, double otherWidth)
{
    if (std::isnan(start) || std::isnan(otherStart)) {
        // A time with no direction is met as a head sea: any angle may be.
        if (std::isnan(start) && std::isnan(otherStart))
            return;
        start = 0.0;
        width = 360.0;
        return;
    }
    if (width >= 360.0 || otherWidth >= 360.0) {
        width = 360.0;
        return;
    }
    auto clockwise = [](double from, double to) {
        const double d = std::fmod(to - from, 360.0);
        return d < 0.0 ? d + 360.0 : d;
    };
    const double fromThis = std::max(width, clockwise(start, otherStart) + otherWidth);
    const double fromOther = std::max(otherWidth, clockwise(otherStart, start) + width);
    if (fromThis <= fromOther) {
        width = fromThis;
    } else {
        start = otherStart;
        width = fromOther;
    }
    width = std::min(width, 360.0);
}

} // namespace

void SeaRange::add(const SeaRange& o)
{
    if (!o.data)
        return;
    if (!data) {
        *this = o;
        return;
    }
    beaufortLeast = std::min(beaufortLeast, o.beaufortLeast);
    beaufortMost = std::max(beaufortMost, o.beaufortMost);
    wholeBeaufort = wholeBeaufort && o.wholeBeaufort;
    uniteArcs(fromStart_deg, fromWidth_deg, o.fromStart_deg, o.fromWidth_deg);
    waveHeightLeast = std::isnan(waveHeightLeast) || std::isnan(o.waveHeightLeast)
                          ? kNaN
                          : std::min(waveHeightLeast, o.waveHeightLeast);
    currentEastLeast = std::min(currentEastLeast, o.currentEastLeast);
    currentEastMost = std::max(currentEastMost, o.currentEastMost);
    currentNorthLeast = std::min(currentNorthLeast, o.currentNorthLeast);
    currentNorthMost = std::max(currentNorthMost, o.currentNorthMost);
}

void shorterArc(double a_deg, double b_deg, double& start_deg, double& width_deg)
{
    double d = std::fmod(b_deg - a_deg, 360.0);
    if (d < 0.0)
        d += 360.0;
    if (d == 180.0) {
        start_deg = 0.0;
        width_deg = 360.0;
    } else if (d < 180.0) {
        start_deg = a_deg;
        width_deg = d;
    } else {
        start_deg = b_deg;
        width_deg = 360.0 - d;
    }
}

SeaRange Environment::rangeOver(const LatLon& position, double from_s, double) const
{
    if (timeDependent())
        throw std::logic_error(describe() + ": a sea that changes in time must give its range over a span of times");
    return SeaRange::of(at(position, from_s));
}

EnvironmentPtr Environment::atDeparture(UtcSeconds) const { return shared_from_this(); }

} // namespace passage::core

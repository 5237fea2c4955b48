#include "routefiles/AntimeridianSplit.h"

#include <cmath>

namespace passage::core {
namespace {

/// Which copy of the world an unwrapped longitude is in: 0 for [-180, 180).
long long worldOf(double unwrappedLon_deg)
{
    return static_cast<long long>(std::floor((unwrappedLon_deg + 180.0) / 360.0));
}

bool onMeridian(double lon_deg)
{
    return std::abs(std::abs(lon_deg) - 180.0) < 1e-9;
}

} // namespace

std::vector<std::vector<LatLon>> splitAtAntimeridian(const std::vector<LatLon>& line)
{
    std::vector<std::vector<LatLon>> parts;
    if (line.empty())
        return parts;
    std::vector<LatLon> part;
    double lon = normaliseLongitude(line.front().lon_deg);
    part.push_back({line.front().lat_deg, lon});
    for (std::size_t i = 1; i < line.size(); ++i) {
        const double next = lon + longitudeDifference(lon, line[i].lon_deg);
        const long long from = worldOf(lon);
        const long long to = worldOf(next);
        if (from != to) {
            const double boundary = 180.0 + 360.0 * static_cast<double>(std::max(from, to) - 1);
            const double t = (boundary - lon) / (next - lon);
            const double lat = line[i - 1].lat_deg + t * (line[i].lat_deg - line[i - 1].lat_deg);
            if (t > 0.0)
                part.push_back({lat, boundary - 360.0 * static_cast<double>(from)});
            if (part.size() >= 2)
                parts.push_back(part);
            part.clear();
            part.push_back({lat, boundary - 360.0 * static_cast<double>(to)});
            if (t < 1.0)
                part.push_back({line[i].lat_deg, next - 360.0 * static_cast<double>(to)});
        } else {
            part.push_back({line[i].lat_deg, next - 360.0 * static_cast<double>(to)});
        }
        lon = next;
    }
    if (part.size() >= 2)
        parts.push_back(part);
    return parts;
}

std::vector<LatLon> joinAntimeridianParts(const std::vector<std::vector<LatLon>>& parts)
{
    std::vector<LatLon> line;
    for (const std::vector<LatLon>& part : parts) {
        for (std::size_t j = 0; j < part.size(); ++j) {
            LatLon p = part[j];
            if (j == 0 && !line.empty() && onMeridian(line.back().lon_deg) && onMeridian(p.lon_deg)
                && std::abs(line.back().lat_deg - p.lat_deg) < 1e-9) {
                line.back().lon_deg = -180.0;
                continue;
            }
            line.push_back(p);
        }
    }
    for (LatLon& p : line)
        p.lon_deg = normaliseLongitude(p.lon_deg);
    return line;
}

} // namespace passage::core

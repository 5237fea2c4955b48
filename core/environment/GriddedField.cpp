#include "environment/GriddedField.h"

#include "environment/Environment.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace passage::core {
namespace {

/// Tolerance for "the grid spans 360°" and for points on an edge, in cells.
constexpr double kEdgeTolerance_cells = 1e-6;

} // namespace

GriddedField::GriddedField(std::string name, Kind kind, GridAxis lon, GridAxis lat,
                           std::vector<UtcSeconds> validTimes, std::vector<float> values)
    : name_(std::move(name)), kind_(kind), lon_(lon), lat_(lat), validTimes_(std::move(validTimes)),
      values_(std::move(values))
{
    if (lon_.count < 1 || lat_.count < 1 || !(lon_.step_deg > 0.0) || lat_.step_deg == 0.0 ||
        !std::isfinite(lat_.step_deg))
        throw std::invalid_argument("GriddedField " + name_ + ": bad grid axes");
    if (validTimes_.empty())
        throw std::invalid_argument("GriddedField " + name_ + ": no time steps");
    if (!std::is_sorted(validTimes_.begin(), validTimes_.end()) ||
        std::adjacent_find(validTimes_.begin(), validTimes_.end()) != validTimes_.end())
        throw std::invalid_argument("GriddedField " + name_ + ": valid times must be strictly ascending");
    const std::size_t expected = validTimes_.size() * static_cast<std::size_t>(lon_.count) * lat_.count;
    if (values_.size() != expected)
        throw std::invalid_argument("GriddedField " + name_ + ": value count does not match the grid");
    wraps_ = lon_.count * lon_.step_deg >= 360.0 - lon_.step_deg * kEdgeTolerance_cells;
}

double GriddedField::columnOf(double lon_deg) const
{
    // Offset east of the west edge of the first cell, in [0, 360).
    const double westEdge = lon_.first_deg - lon_.step_deg / 2.0;
    double offset = std::fmod(lon_deg - westEdge, 360.0);
    if (offset < 0.0)
        offset += 360.0;
    if (offset > 360.0 - lon_.step_deg * kEdgeTolerance_cells)
        offset = 0.0;
    const double column = offset / lon_.step_deg - 0.5;
    if (wraps_)
        return column < 0.0 ? column + lon_.count : column;
    if (column > lon_.count - 0.5 + kEdgeTolerance_cells)
        return kNaN;
    return std::clamp(column, 0.0, static_cast<double>(lon_.count - 1));
}

double GriddedField::rowOf(double lat_deg) const
{
    const double row = (lat_deg - lat_.first_deg) / lat_.step_deg;
    if (row < -0.5 - kEdgeTolerance_cells || row > lat_.count - 0.5 + kEdgeTolerance_cells)
        return kNaN;
    return std::clamp(row, 0.0, static_cast<double>(lat_.count - 1));
}

bool GriddedField::covers(const LatLon& position) const
{
    return !std::isnan(columnOf(position.lon_deg)) && !std::isnan(rowOf(position.lat_deg));
}

bool GriddedField::coversTime(double time_s) const
{
    return validTimes_.size() == 1 ||
           (time_s >= static_cast<double>(validTimes_.front()) && time_s <= static_cast<double>(validTimes_.back()));
}

GeoExtent GriddedField::extent() const
{
    GeoExtent e;
    e.global = wraps_;
    if (wraps_) {
        e.west_deg = -180.0;
        e.east_deg = 180.0;
    } else {
        e.west_deg = normaliseLongitude(lon_.first_deg - lon_.step_deg / 2.0);
        e.east_deg = e.west_deg + lon_.count * lon_.step_deg;
    }
    const double a = lat_.first_deg - lat_.step_deg / 2.0;
    const double b = lat_.first_deg + (lat_.count - 0.5) * lat_.step_deg;
    e.south_deg = std::max(-90.0, std::min(a, b));
    e.north_deg = std::min(90.0, std::max(a, b));
    return e;
}

double GriddedField::sample(std::size_t step, int row, int column) const
{
    const std::size_t index = (step * static_cast<std::size_t>(lat_.count) + static_cast<std::size_t>(row)) *
                                  static_cast<std::size_t>(lon_.count) +
                              static_cast<std::size_t>(column);
    return values_.at(index);
}

double GriddedField::valueAt(const LatLon& position, UtcSeconds time_s) const
{
    return valueAt(position, static_cast<double>(time_s));
}

double GriddedField::valueAt(const LatLon& position, double time_s) const
{
    return PlaceReader(*this, position).at(time_s);
}

GriddedField::PlaceReader::PlaceReader(const GriddedField& field, const LatLon& position) : field_(&field)
{
    const double column = field.columnOf(position.lon_deg);
    const double row = field.rowOf(position.lat_deg);
    if (std::isnan(column) || std::isnan(row))
        return;
    // The 4 surrounding cells; column wraps on global grids.
    const int c0 = static_cast<int>(std::floor(column));
    const int r0 = std::min(static_cast<int>(std::floor(row)), field.lat_.count - 1);
    const double fc = column - c0;
    const double fr = row - r0;
    covered_ = true;
    columns_[0] = std::min(c0, field.lon_.count - 1);
    columns_[1] = field.wraps_ ? (c0 + 1) % field.lon_.count : std::min(c0 + 1, field.lon_.count - 1);
    rows_[0] = r0;
    rows_[1] = std::min(r0 + 1, field.lat_.count - 1);
    columnWeights_[0] = 1.0 - fc;
    columnWeights_[1] = fc;
    rowWeights_[0] = 1.0 - fr;
    rowWeights_[1] = fr;
}

const GriddedField::PlaceReader::StepSums& GriddedField::PlaceReader::sumsAt(std::size_t step)
{
    for (int i = 0; i < cached_; ++i)
        if (cache_[i].step == step)
            return cache_[i];
    StepSums& s = cache_[nextSlot_];
    nextSlot_ = (nextSlot_ + 1) % 4;
    cached_ = std::min(cached_ + 1, 4);
    s = StepSums{step};
    for (int r = 0; r < 2; ++r) {
        for (int c = 0; c < 2; ++c) {
            const double w = rowWeights_[r] * columnWeights_[c];
            if (w <= 0.0)
                continue;
            const double v = field_->sample(step, rows_[r], columns_[c]);
            if (std::isnan(v))
                continue;
            s.weight += w;
            if (field_->kind_ == Kind::DirectionDeg) {
                s.sumSin += w * std::sin(v * kDegToRad);
                s.sumCos += w * std::cos(v * kDegToRad);
            } else {
                s.sum += w * v;
            }
        }
    }
    return s;
}

void GriddedField::PlaceReader::stepsAround(double time_s, std::size_t& step0, std::size_t& step1, double& timeWeight1)
{
    const std::vector<UtcSeconds>& times = field_->validTimes_;
    step0 = step1 = 0;
    timeWeight1 = 0.0;
    if (times.size() > 1) {
        // The first step after time_s: the last call's, while time_s is
        // still between it and the step before (the levels of a leg reach a
        // piece within minutes of each other), else a binary search.
        std::size_t upper = lastUpper_;
        // (A time on the later step itself may keep the pair: it reads that
        // step alone either way.)
        if (!(upper > 0 && upper < times.size() && static_cast<double>(times[upper - 1]) <= time_s &&
              time_s <= static_cast<double>(times[upper]))) {
            upper = static_cast<std::size_t>(
                std::upper_bound(times.begin(), times.end(), time_s,
                                 [](double t, UtcSeconds v) { return t < static_cast<double>(v); }) -
                times.begin());
            lastUpper_ = upper;
        }
        step1 = std::min<std::size_t>(upper, times.size() - 1);
        step0 = step1 > 0 ? step1 - 1 : 0;
        const double t0 = static_cast<double>(times[step0]);
        const double t1 = static_cast<double>(times[step1]);
        timeWeight1 = t1 > t0 ? std::clamp((time_s - t0) / (t1 - t0), 0.0, 1.0) : 0.0;
    }
}

bool GriddedField::PlaceReader::linearWithin(double from_s, double to_s)
{
    const double middle = 0.5 * (from_s + to_s);
    if (!covered_ || !field_->coversTime(middle))
        return false;
    std::size_t step0 = 0, step1 = 0;
    double weight1 = 0.0;
    stepsAround(middle, step0, step1, weight1);
    const double w0 = sumsAt(step0).weight;
    return w0 >= 0.5 && sumsAt(step1).weight == w0;
}

double GriddedField::PlaceReader::at(double time_s)
{
    if (!covered_ || !field_->coversTime(time_s))
        return kNaN;
    // Time: the two steps around time_s and their weights.
    std::size_t step0 = 0, step1 = 0;
    double timeWeight1 = 0.0;
    stepsAround(time_s, step0, step1, timeWeight1);
    const std::size_t steps[2] = {step0, step1};
    const double stepWeights[2] = {1.0 - timeWeight1, timeWeight1};

    // Each step's bilinear sums, weighed by the step's share of the time.
    double weightPresent = 0.0, sum = 0.0, sumSin = 0.0, sumCos = 0.0;
    for (int k = 0; k < 2; ++k) {
        if (stepWeights[k] <= 0.0)
            continue;
        const StepSums& s = sumsAt(steps[k]);
        weightPresent += stepWeights[k] * s.weight;
        sum += stepWeights[k] * s.sum;
        sumSin += stepWeights[k] * s.sumSin;
        sumCos += stepWeights[k] * s.sumCos;
    }
    if (weightPresent < 0.5)
        return kNaN;
    if (field_->kind_ == Kind::DirectionDeg) {
        // A tiny negative angle would otherwise wrap to exactly 360.
        const double bearing = normaliseBearing(std::atan2(sumSin, sumCos) * kRadToDeg);
        return bearing >= 360.0 ? 0.0 : bearing;
    }
    return sum / weightPresent;
}

} // namespace passage::core

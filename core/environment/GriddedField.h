#pragma once

#include "util/UtcTime.h"
#include "geo/LatLon.h"

#include <string>
#include <vector>

namespace passage::core {

/// A regular axis of cell centres: first, first + step, ... (count values).
/// Longitude axes have step > 0 and may start anywhere (0..360 or -180..180
/// conventions); latitude axes may run either way.
struct GridAxis {
    double first_deg = 0.0;
    double step_deg = 1.0;
    int count = 1;
};

/// The area a field covers: the outer edges of its outer cells. west_deg is
/// in [-180, 180); east_deg = west_deg + width, so it exceeds 180 for grids
/// that cross the 180° meridian.
struct GeoExtent {
    double west_deg = 0.0, east_deg = 0.0, south_deg = 0.0, north_deg = 0.0;
    bool global = false; ///< the longitudes wrap all the way round
};

/// One scalar variable of a forecast on a regular lat/lon grid with time
/// steps: what GriddedFieldReader makes of a GRIB or NetCDF variable.
///
/// Interpolation is bilinear in space and linear in time, over the 8 samples
/// around a query (4 corners at 2 steps). Missing samples (NaN: land, ice,
/// masked) are never read as zero. The rule: the weighted mean of the present
/// samples, provided they carry at least half of the total weight; otherwise
/// the result is missing (NaN). So a point whose nearest cells are sea gets a
/// value near a coast, and a point nearer the masked cells gets none.
///
/// Between the outer cell centres and the outer cell edges the edge value
/// holds (a cell's value stands for its area); beyond that the field does not
/// cover and returns NaN. A global grid wraps between its last and first
/// column. Time: outside [first, last] valid time the result is NaN, except
/// that a single time step holds at all times.
///
/// Direction fields (degrees) are interpolated as unit vectors, so 350° and
/// 10° average to 0°, not 180°.
///
/// Immutable; thread-safe to query.
class GriddedField {
public:
    enum class Kind { Scalar, DirectionDeg };

    /// values: [time][row][column], rows along `lat`, columns along `lon`;
    /// validTimes ascending (one entry per step; one step means constant).
    GriddedField(std::string name, Kind kind, GridAxis lon, GridAxis lat, std::vector<UtcSeconds> validTimes,
                 std::vector<float> values);

    /// The interpolated value, NaN when missing or not covered.
    double valueAt(const LatLon& position, UtcSeconds time_s) const;
    double valueAt(const LatLon& position, double time_s) const;

    /// One place of the field read at many times (the rpm levels of a leg
    /// reach each of its pieces at their own times): the 4 cells around it
    /// are found once, and each time step's bilinear sum once, then each
    /// time only weighs two steps. valueAt() reads through one, so the two
    /// agree bit for bit. Not thread-safe; cheap to make.
    class PlaceReader {
    public:
        PlaceReader(const GriddedField& field, const LatLon& position);
        double at(double time_s);
        /// Whether the value moves linearly in time over a span that holds no
        /// valid time inside it: the same cells are present at the steps
        /// either side, carrying at least half the weight. Otherwise it is
        /// still monotone there (a ratio of two linear sums), but a pair of
        /// fields need not trace a straight line.
        bool linearWithin(double from_s, double to_s);

    private:
        /// The steps either side of a time and the later one's weight.
        void stepsAround(double time_s, std::size_t& step0, std::size_t& step1, double& weight1);
        /// One step's bilinear sums over the present cells.
        struct StepSums {
            std::size_t step = 0;
            double sum = 0.0, weight = 0.0, sumSin = 0.0, sumCos = 0.0;
        };
        const StepSums& sumsAt(std::size_t step);

        const GriddedField* field_;
        bool covered_ = false;
        int columns_[2] = {0, 0};
        int rows_[2] = {0, 0};
        double columnWeights_[2] = {0.0, 0.0};
        double rowWeights_[2] = {0.0, 0.0};
        StepSums cache_[4];
        int cached_ = 0;
        int nextSlot_ = 0;
        /// at()'s last index of the first valid time after its time.
        std::size_t lastUpper_ = 0;
    };

    /// True when the position is inside the grid's extent (values there may
    /// still be missing).
    bool covers(const LatLon& position) const;
    /// True when the time lies within the valid times (always for one step).
    bool coversTime(double time_s) const;

    const std::string& name() const { return name_; }
    Kind kind() const { return kind_; }
    GeoExtent extent() const;
    const GridAxis& lonAxis() const { return lon_; }
    const GridAxis& latAxis() const { return lat_; }
    const std::vector<UtcSeconds>& validTimes() const { return validTimes_; }
    bool timeDependent() const { return validTimes_.size() > 1; }
    /// The raw stored sample (NaN if missing), for tests and drawing.
    double sample(std::size_t step, int row, int column) const;

private:
    /// Fractional column of a longitude, or NaN outside the grid.
    double columnOf(double lon_deg) const;
    /// Fractional row of a latitude, or NaN outside the grid.
    double rowOf(double lat_deg) const;

    std::string name_;
    Kind kind_;
    GridAxis lon_;
    GridAxis lat_;
    bool wraps_ = false;
    std::vector<UtcSeconds> validTimes_;
    std::vector<float> values_;
};

} // namespace passage::core

#pragma once

#include "environment/Environment.h"
#include "environment/ForecastRole.h"
#include "environment/GriddedField.h"
#include "util/UtcTime.h"


#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace passage::core {

class ForecastFile;

/// Which data give the Beaufort number and the weather direction.
enum class BeaufortSource {
    Auto,  ///< wind when a file has it, else waves, else calm
    Wind,  ///< 10 m wind: BN from the speed, direction the wind comes from
    Waves, ///< significant wave height: BN by the WMO table, mean wave direction
    None   ///< (result only) no data: calm, BN 0
};

/// How Conditions::beaufort is given.
enum class BeaufortScale {
    Band,      ///< the WMO band, a whole number 0..12 (default; the paper's BN)
    Continuous ///< (U / 0.836)^(2/3), or the piecewise-linear inverse of the wave table
};

/// What a voyage outside the forecast's valid times gets: Error (the
/// default), the coverage check fails and the plan is refused; Hold, each
/// field holds its nearest valid time and the notes say so.
enum class OutsideForecast { Error, Hold };

/// Settings of a GriddedEnvironment. The voyage file gives them (read by
/// core/voyage, the one reader of the voyage file; plan/PreparedPassage's
/// griddedOptions() turns them into these):
///
///     "departure_time": "2026-06-01T00:00:00Z",
///     "environment": {
///         "source": "files",
///         "files": ["gfs.grib2", "waves.grib2", "currents.nc"],
///         "variables": {"wind_u": "UGRD@10-HTGL", "current_u": "uo"},
///         "bn_from": "wind",
///         "beaufort_scale": "band",
///         "outside_forecast": "error"
///     }
///
/// Only "files" is required. "outside_forecast" is "error" (the default: a
/// voyage window [departure, departure + time limit] not within the files'
/// valid times is refused; a one-step file is valid at its one time only) or
/// "hold" (each field is held at its nearest valid time, and the plan's
/// notes say so). "bn_from" is "wind", "waves" or "auto" (the
/// default: wind when present, else waves). "variables" maps a role (wind_u, wind_v,
/// wave_height, wave_direction, wave_period, current_u, current_v) to a variable name
/// where the automatic recognition (ForecastRole.h) does not find it; a name
/// is looked up in the files in their order and the first file holding it
/// provides it. A name may be a GRIB element ("UGRD"), element@level
/// ("UGRD@10-HTGL") or a NetCDF variable name ("uo").
struct GriddedEnvironmentOptions {
    std::vector<std::string> files;
    std::map<ForecastRole, std::string> variables;
    BeaufortSource bnFrom = BeaufortSource::Auto;
    BeaufortScale beaufortScale = BeaufortScale::Band;
    OutsideForecast outsideForecast = OutsideForecast::Error;
    /// The voyage's departure; when absent, the latest first valid time of
    /// the fields (so that all hold data at departure).
    std::optional<UtcSeconds> departureTime_utc;
};

/// Both Beaufort figures at a point.
struct BeaufortDetail {
    double continuous = 0.0; ///< (U/0.836)^(2/3) or the wave-table inverse; NaN where data are missing
    double band = 0.0;       ///< the WMO band, whole number; NaN where data are missing
};

/// The Environment of forecast files: wind, waves and currents read from one
/// or several GRIB/NetCDF files (each component from whichever file has it).
///
/// at(position, time_s) samples the fields at departure + time_s:
/// - beaufort: from the wind speed or the wave height (bnFrom; Auto prefers
///   wind). Conditions::beaufort is the WMO band (a whole number) unless
///   beaufortScale is Continuous; beaufortAt() gives both.
/// - weatherFrom_deg: the direction the wind blows from, atan2(-u, -v), or
///   the mean direction the waves come from; NaN when BN comes from waves and
///   no direction variable exists (the voyage's weather_direction decides).
/// - waveHeight_m: from the wave-height field; NaN without one.
/// - wavePeriod_s: from the wave-period field (ForecastRole.h says which
///   periods are recognised), taken from the wave-height file when it has
///   one; NaN without one. Reported only: the speed loss uses BN.
/// - current: from the current fields, the direction it flows towards.
/// A component no file provides is calm (BN 0, no direction) or still water
/// (0 m/s), and notes() says so. Where a field exists but has no value
/// (land, ice, masked, outside its grid or its time window) the result is
/// NaN, never 0: check coverage()/requireCoverage() before planning. With
/// OutsideForecast::Hold a time outside a field's valid times reads its
/// nearest valid time instead; a one-step field holds at all times anyway.
///
/// Immutable after construction; thread-safe to query.
class GriddedEnvironment : public Environment {
public:
    /// Opens and reads the files. Throws InputError for a missing or
    /// unreadable file, a named variable no file holds (listing what the
    /// files hold), a file in which no variable was recognised, or an
    /// unusable option.
    explicit GriddedEnvironment(const GriddedEnvironmentOptions& options);
    ~GriddedEnvironment() override;

    Conditions at(const LatLon& position, double time_s) const override;
    void atTimes(const LatLon& position, const double* times_s, int count, Conditions* out) const override;
    /// Over a span: the span is cut at every field's valid times, and each
    /// part read at its two ends. Between two steps a value is a ratio of
    /// two sums linear in time, so monotone, and the ends bound it; a wind
    /// whose parts are both linear there moves along a straight segment,
    /// whose least speed (which may be a calm between two winds) is its
    /// distance from zero.
    SeaRange rangeOver(const LatLon& position, double from_s, double to_s) const override;
    void rangesOver(const LatLon& position, const double* from_s, const double* to_s, int count,
                    SeaRange* out) const override;
    bool timeDependent() const override;
    std::string describe() const override;
    std::vector<DataSource> sources() const override;
    std::vector<std::string> notes() const override { return notes_; }

    /// Fails unless every point of the corridor lies in every field's grid
    /// and, with OutsideForecast::Error, [fromTime_s, toTime_s] (seconds
    /// after departure) lies within every field's valid times (a one-step
    /// field: its one time). The reason says which field falls short, what
    /// it holds, what the voyage needs and how to fix it. With Hold, the
    /// notes say which fields are held.
    Coverage coverage(const std::vector<LatLon>& corridor, double fromTime_s, double toTime_s) const override;
    /// The times at which every field that gives a time is valid: from the
    /// latest first to the earliest last valid time of the time-dependent
    /// fields, or the (latest) time of one-step fields when there are only
    /// those. nullopt when no file gives a time.
    std::optional<ValidTimes> validTimes() const override;
    std::optional<UtcSeconds> departureTime_utc() const override { return departure_utc_; }
    EnvironmentPtr atDeparture(UtcSeconds departure_utc) const override { return withDepartureTime(departure_utc); }
    std::vector<EnvironmentField> fields() const override;
    bool isCalm() const override { return bnSource_ == BeaufortSource::None && !hasCurrents(); }
    bool hasCurrents() const override;

    /// The same fields seen from another departure time, without reading the
    /// files again (the fields are shared): for sweeping departure times.
    std::shared_ptr<const GriddedEnvironment> withDepartureTime(UtcSeconds departure_utc) const;

    BeaufortDetail beaufortAt(const LatLon& position, double time_s) const;
    /// What BN actually comes from (never Auto).
    BeaufortSource beaufortSource() const { return bnSource_; }
    OutsideForecast outsideForecast() const { return outsideForecast_; }

    /// The field for a role, nullptr when no file provides it.
    const GriddedField* field(ForecastRole role) const;

    /// True when every loaded field's grid contains the position.
    bool covers(const LatLon& position) const;
    /// True when every time-dependent field holds data at departure + time_s.
    bool coversTime(double time_s) const;

private:
    GriddedEnvironment(const GriddedEnvironment&);

    struct Loaded;
    struct Choices; ///< the variable chosen for each role, and its file

    // The constructor's steps that set members, in order.
    void loadFields(const std::vector<ForecastFile>& files, const Choices& chosen);
    void chooseBeaufortSource(BeaufortSource requested);
    void noteWhatTheFieldsGive(BeaufortSource requested);
    void chooseDeparture(std::optional<UtcSeconds> departure_utc);
    void describeSources(const std::vector<ForecastFile>& files, const std::set<int>& usedFiles);

    /// A field's value at a UTC time, held at its nearest valid time when
    /// outsideForecast_ is Hold.
    double sample(const Loaded& l, const LatLon& position, double time_utc) const;
    double sample(const Loaded& l, GriddedField::PlaceReader& at, double time_utc) const;
    /// The conditions from a field reader: value(role, UTC time), NaN for a
    /// role no file gives. at() and atTimes() share it, so they agree.
    template <typename Value>
    Conditions conditionsFrom(const Value& value, double time_utc) const;
    std::optional<std::string> corridorShortfall(const std::vector<LatLon>& corridor) const;
    std::optional<std::string> timeShortfall(const Loaded& l, double fromTime_s, double toTime_s) const;
    std::optional<std::string> holdNote(const Loaded& l, double fromTime_s, double toTime_s) const;
    /// A note per field with NoData (every surrounding cell missing) at
    /// grid nodes of the route at departure.
    void noteNoDataHoles(const std::vector<LatLon>& corridor, double fromTime_s, std::vector<std::string>& notes) const;

    std::vector<std::shared_ptr<const Loaded>> loaded_;
    const Loaded* byRole_[kForecastRoleCount] = {};
    BeaufortSource bnSource_ = BeaufortSource::None;
    BeaufortScale scale_ = BeaufortScale::Band;
    OutsideForecast outsideForecast_ = OutsideForecast::Error;
    UtcSeconds departure_utc_ = 0;
    std::vector<std::string> notes_;
    std::vector<DataSource> sources_;
};

} // namespace passage::core

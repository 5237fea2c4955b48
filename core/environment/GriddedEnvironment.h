#pragma once

#include "environment/Environment.h"
#include "environment/ForecastRole.h"
#include "environment/GriddedField.h"
#include "util/UtcTime.h"

#include <nlohmann/json_fwd.hpp>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace passage::core {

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

enum class OutsideForecast { Error, Hold };

/// Settings of a GriddedEnvironment, as the voyage file gives them:
///
///     "departure_time": "2026-06-01T00:00:00Z",
///     "environment": {
///         "source": "files",
///         "files": ["gfs.grib2", "waves.grib2", "currents.nc"],
///         "variables": {"wind_u": "UGRD@10-HTGL", "current_u": "uo"},
///         "bn_from": "wind",
///         "beaufort_scale": "band"
///     }
///
/// Only "files" is required. "bn_from" is "wind", "waves" or "auto" (the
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
    /// The voyage's departure; when absent, the latest first valid time of
    /// the time-dependent fields (so that all hold data at departure).
    std::optional<UtcSeconds> departureTime_utc;
    OutsideForecast outsideForecast = OutsideForecast::Error;

    /// From the "environment" object. Relative file names are taken relative
    /// to baseDirectory (the voyage file's folder). "departure_time" is read
    /// from the object too when present; otherwise pass the voyage's own.
    /// Throws InputError naming the key and what was expected.
    static GriddedEnvironmentOptions fromJson(const nlohmann::json& environment, const std::string& baseDirectory = "",
                                              std::optional<std::string> departureTime = std::nullopt);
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
/// NaN, never 0: check covers()/requireCoverage() before planning.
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
    bool timeDependent() const override;
    std::string describe() const override;
    std::vector<DataSource> sources() const override;
    std::vector<std::string> notes() const override { return notes_; }

    /// The same fields seen from another departure time, without reading the
    /// files again (the fields are shared): for sweeping departure times.
    std::shared_ptr<const GriddedEnvironment> withDepartureTime(UtcSeconds departure_utc) const;

    BeaufortDetail beaufortAt(const LatLon& position, double time_s) const;
    /// What BN actually comes from (never Auto).
    BeaufortSource beaufortSource() const { return bnSource_; }
    UtcSeconds departureTime_utc() const { return departure_utc_; }

    /// One loaded field and where it came from.
    struct FieldInfo {
        ForecastRole role;
        std::string file;
        std::string variable;
        GeoExtent extent;
        std::optional<UtcSeconds> firstValid_utc; ///< nullopt: one step, holds at all times
        std::optional<UtcSeconds> lastValid_utc;
    };
    std::vector<FieldInfo> fields() const;
    /// The field for a role, nullptr when no file provides it.
    const GriddedField* field(ForecastRole role) const;

    /// True when every loaded field's grid contains the position.
    bool covers(const LatLon& position) const;
    /// True when every time-dependent field holds data at departure + time_s.
    bool coversTime(double time_s) const;
    /// Throws InputError unless every point of the corridor lies in every
    /// field's grid and [fromTime_s, toTime_s] (seconds after departure) lies
    /// within every time-dependent field's valid times. The message says which
    /// field falls short, what it holds and what the voyage needs.
    void requireCoverage(const std::vector<LatLon>& corridor, double fromTime_s, double toTime_s) const;

private:
    GriddedEnvironment(const GriddedEnvironment&);

    struct Loaded;
    std::vector<std::shared_ptr<const Loaded>> loaded_;
    const Loaded* byRole_[kForecastRoleCount] = {};
    BeaufortSource bnSource_ = BeaufortSource::None;
    BeaufortScale scale_ = BeaufortScale::Band;
    UtcSeconds departure_utc_ = 0;
    std::vector<std::string> notes_;
    std::vector<DataSource> sources_;
};

} // namespace passage::core

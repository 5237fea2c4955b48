#pragma once

#include "geo/LatLon.h"

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace passage::core {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// What the sea does at one place and time.
struct Conditions {
    /// Beaufort number (may be fractional from data; the speed-loss model
    /// uses it as given). NaN where the field has no value (land, ice).
    double beaufort = 0.0;
    /// True bearing the wind/waves come FROM, degrees [0, 360). NaN means the
    /// source has no direction, and the voyage's `weather_direction` decides.
    double weatherFrom_deg = kNaN;
    /// Significant wave height, metres; NaN where unknown.
    double waveHeight_m = kNaN;
    /// Wave period (a mean period where the data give one), seconds; NaN
    /// where unknown. Reported, not used: Kwon's speed loss takes BN.
    double wavePeriod_s = kNaN;
    /// Surface current, the direction it flows TOWARDS, east and north parts.
    double currentEast_mps = 0.0;
    double currentNorth_mps = 0.0;
};

/// Provenance of one data file feeding an environment.
struct DataSource {
    std::string path;
    std::string sha256;
    std::string variables;            ///< which variables were used from it
    std::string referenceTime;        ///< ISO 8601 UTC, empty when unknown
    std::string firstValidTime;       ///< ISO 8601 UTC
    std::string lastValidTime;        ///< ISO 8601 UTC
};

/// A field of weather and current over space and time. Implementations are
/// immutable after construction and safe to query from several threads.
class Environment {
public:
    virtual ~Environment() = default;
    /// Conditions at a position and a time (seconds since the voyage's
    /// departure time).
    virtual Conditions at(const LatLon& position, double time_s) const = 0;
    /// True when `at` depends on time_s.
    virtual bool timeDependent() const { return false; }
    /// A one-line human description ("paper analytic field, radians", ...).
    virtual std::string describe() const = 0;
    /// Files behind the field, if any.
    virtual std::vector<DataSource> sources() const { return {}; }
    /// Notes the result should carry (e.g. "no current data: still water").
    virtual std::vector<std::string> notes() const { return {}; }
};

using EnvironmentPtr = std::shared_ptr<const Environment>;

} // namespace passage::core

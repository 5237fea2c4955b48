#pragma once

#include "environment/ForecastRole.h"
#include "environment/GriddedField.h"
#include "util/UtcTime.h"
#include "geo/LatLon.h"

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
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

/// What the sea can do at one place over a span of times: the least and the
/// most of each thing a leg's physics reads, holding at every time of the
/// span, not only at samples of it (Environment::rangeOver). Bounds on what
/// a leg costs when left at any time of a span are built from these.
struct SeaRange {
    /// False when no time of the span has data there (land, ice, outside the
    /// valid times): the place cannot be sailed then.
    bool data = true;
    /// The Beaufort numbers met, and whether each is a whole WMO band.
    double beaufortLeast = 0.0, beaufortMost = 0.0;
    bool wholeBeaufort = false;
    /// The bearings the weather comes from: the arc clockwise from
    /// `fromStart_deg` over `fromWidth_deg` (360: any). NaN start when the
    /// data give no direction at some time of the span (a head sea then).
    double fromStart_deg = kNaN, fromWidth_deg = 0.0;
    /// The significant wave heights met; NaN least when some time of the
    /// span has none (which breaks no limit).
    double waveHeightLeast = kNaN;
    /// The box the current's east and north parts lie in (a missing current
    /// is still water, as LegModel reads it).
    double currentEastLeast = 0.0, currentEastMost = 0.0;
    double currentNorthLeast = 0.0, currentNorthMost = 0.0;

    /// The range of one time: those conditions alone.
    static SeaRange of(const Conditions& c);
    /// No time with data.
    static SeaRange none();
    /// Widened to hold another span's range too (one without data adds nothing).
    void add(const SeaRange& other);
};

/// The shorter arc of bearings from `a_deg` to `b_deg`, as (start, width);
/// the whole circle when they are opposite. What a direction interpolated
/// as a vector sweeps between two steps.
void shorterArc(double a_deg, double b_deg, double& start_deg, double& width_deg);

/// Provenance of one data file feeding an environment.
struct DataSource {
    std::string path;
    std::string sha256;
    std::string variables;            ///< which variables were used from it
    std::string referenceTime;        ///< ISO 8601 UTC, empty when unknown
    std::string firstValidTime;       ///< ISO 8601 UTC
    std::string lastValidTime;        ///< ISO 8601 UTC
};

/// When a forecast's data are valid, in UTC. A one-step forecast is valid at
/// one time only (first == last).
struct ValidTimes {
    UtcSeconds first_utc = 0;
    UtcSeconds last_utc = 0;
    bool singleTime() const { return first_utc == last_utc; }
    bool contains(double from_utc, double to_utc) const
    {
        return from_utc >= static_cast<double>(first_utc) && to_utc <= static_cast<double>(last_utc);
    }
};

/// Whether an environment's data reach every place and time a voyage needs.
struct Coverage {
    bool ok = true;
    /// When not ok: which field falls short, what it holds, what the voyage
    /// needs, and how to fix it.
    std::string reason;
    /// When not ok: the shortfall is in time, not in area, so holding the
    /// fields outside their valid times (outside_forecast "hold") mends it.
    bool outsideValidTimes = false;
    /// When ok: what the plan's notes should say about it (a field held
    /// outside its valid times).
    std::vector<std::string> notes;
};

/// One field of data behind an environment, for legends and reports.
struct EnvironmentField {
    ForecastRole role;
    std::string file;     ///< the path as given
    std::string variable; ///< as the voyage file can name it ("UGRD@10-HTGL", "uo")
    GeoExtent extent;
    /// nullopt when the file gives no valid time (the field holds at all times).
    std::optional<ValidTimes> validTimes;
};

class Environment;
using EnvironmentPtr = std::shared_ptr<const Environment>;

/// A field of weather and current over space and time. Implementations are
/// immutable after construction and safe to query from several threads.
///
/// Callers ask the interface for what they need (coverage, valid times, the
/// field from another departure, the legend's facts); the defaults are those
/// of an analytic field, which holds everywhere at all times.
class Environment : public std::enable_shared_from_this<Environment> {
public:
    virtual ~Environment() = default;
    /// Conditions at a position and a time (seconds since the voyage's
    /// departure time).
    virtual Conditions at(const LatLon& position, double time_s) const = 0;
    /// at(position, times_s[i]) into out[i] for each of `count` times: one
    /// place met at many times (the rpm levels of a leg reach each piece at
    /// their own). Fields on a grid find the place once; the results are
    /// at()'s, bit for bit.
    virtual void atTimes(const LatLon& position, const double* times_s, int count, Conditions* out) const
    {
        for (int i = 0; i < count; ++i)
            out[i] = at(position, times_s[i]);
    }
    /// What the sea can do at `position` over every time in [from_s, to_s]
    /// (to_s may be +infinity): a range that holds at every time, so that a
    /// bound built on it needs no sampling. Only a field that changes in time
    /// must give it; the default is the one time's conditions and throws
    /// std::logic_error for a field that changes in time.
    virtual SeaRange rangeOver(const LatLon& position, double from_s, double to_s) const;
    /// rangeOver(position, from_s[i], to_s[i]) into out[i]: one place over
    /// many spans (the rpm levels of a leg reach a piece each over its own).
    virtual void rangesOver(const LatLon& position, const double* from_s, const double* to_s, int count,
                            SeaRange* out) const
    {
        for (int i = 0; i < count; ++i)
            out[i] = rangeOver(position, from_s[i], to_s[i]);
    }
    /// True when `at` depends on time_s.
    virtual bool timeDependent() const { return false; }
    /// A one-line human description ("paper analytic field, radians", ...).
    virtual std::string describe() const = 0;
    /// Files behind the field, if any.
    virtual std::vector<DataSource> sources() const { return {}; }
    /// Notes the result should carry (e.g. "no current data: still water").
    virtual std::vector<std::string> notes() const { return {}; }

    /// Whether the data hold every point of the corridor and the times
    /// [fromTime_s, toTime_s] after departure. Analytic fields cover all.
    virtual Coverage coverage(const std::vector<LatLon>& corridor, double fromTime_s, double toTime_s) const;
    /// coverage(), throwing InputError with its reason when it fails;
    /// returns the notes of a coverage that holds.
    std::vector<std::string> requireCoverage(const std::vector<LatLon>& corridor, double fromTime_s,
                                             double toTime_s) const;

    /// When the time-dependent data are all valid (the single valid time of
    /// a one-step forecast); nullopt for analytic fields and files that give
    /// no time.
    virtual std::optional<ValidTimes> validTimes() const { return std::nullopt; }
    /// The UTC time that `at`'s time_s counts from, when the field has one.
    virtual std::optional<UtcSeconds> departureTime_utc() const { return std::nullopt; }
    /// The same field seen from another departure time, sharing what was
    /// read. Analytic fields return themselves; the environment must be
    /// owned by a shared_ptr.
    virtual EnvironmentPtr atDeparture(UtcSeconds departure_utc) const;

    /// The data fields behind the environment; empty for analytic fields.
    virtual std::vector<EnvironmentField> fields() const { return {}; }
    /// True when the sea is calm everywhere at all times: BN 0, no current.
    virtual bool isCalm() const { return false; }
    /// True when the field has a current (the paper's gyre, current files).
    virtual bool hasCurrents() const { return !isCalm(); }
};

} // namespace passage::core

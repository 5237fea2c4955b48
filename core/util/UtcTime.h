#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace passage::core {

/// Whole seconds since 1970-01-01T00:00:00Z, leap seconds ignored (POSIX
/// time): forecast valid times (GRIB_VALID_TIME) are whole seconds.
using UtcSeconds = std::int64_t;

/// An instant in UTC: seconds since 1970-01-01T00:00:00Z (POSIX time, leap
/// seconds ignored), fractions of a second kept. The one clock of passage:
/// the voyage's departure, route-file times and forecast valid times.
class UtcTime {
public:
    constexpr UtcTime() = default;
    static constexpr UtcTime fromEpochSeconds(double epoch_s) { return UtcTime(epoch_s); }

    constexpr double epochSeconds() const { return epoch_s_; }
    /// The whole second this instant falls in (fractions dropped towards the past).
    UtcSeconds wholeSeconds() const;
    constexpr UtcTime plusSeconds(double s) const { return UtcTime(epoch_s_ + s); }

    // Written out rather than a defaulted <=>: Qt 6.4's moc, which reads the
    // headers the window's classes include, cannot parse <compare>.
    constexpr bool operator==(const UtcTime& o) const { return epoch_s_ == o.epoch_s_; }
    constexpr bool operator!=(const UtcTime& o) const { return epoch_s_ != o.epoch_s_; }
    constexpr bool operator<(const UtcTime& o) const { return epoch_s_ < o.epoch_s_; }
    constexpr bool operator<=(const UtcTime& o) const { return epoch_s_ <= o.epoch_s_; }
    constexpr bool operator>(const UtcTime& o) const { return epoch_s_ > o.epoch_s_; }
    constexpr bool operator>=(const UtcTime& o) const { return epoch_s_ >= o.epoch_s_; }

private:
    constexpr explicit UtcTime(double epoch_s) : epoch_s_(epoch_s) {}
    double epoch_s_ = 0.0;
};

/// The one parser of ISO 8601 date-times:
///   YYYY-MM-DDTHH:MM[:SS[.s]] followed by Z or ±HH:MM,
/// as the voyage file, GPX, RTZ, GeoJSON and KML write them. Also accepted,
/// because forecast files write them (CF time units, GRIB and NetCDF
/// metadata): a space or a lower-case t instead of T, no zone (read as UTC,
/// as CF, GPX and RTZ mean), "UTC" or z as the zone, ±HHMM or ±HH, a comma
/// before the fraction, one-digit months, days and hours ("1900-1-1 0:00:00")
/// and a bare date ("2023-07-20", midnight). Refuses impossible dates
/// (2023-02-29, month 13) and anything else (nullopt).
std::optional<UtcTime> parseUtcTime(std::string_view text);

/// Like parseUtcTime but throws InputError "<what>: '<text>' is not an ISO
/// 8601 UTC time; expected YYYY-MM-DDTHH:MM[:SS]Z or ±HH:MM, e.g. 2026-06-01T00:00:00Z".
UtcTime requireUtcTime(std::string_view text, const std::string& what);

/// The one formatter: "YYYY-MM-DDTHH:MM:SSZ", rounded to the nearest second
/// (RTZ samples and ECDIS use whole seconds); independent of the process's
/// time zone.
std::string formatUtcTime(UtcTime t);

/// Whole-second forms of the same parser and formatter, for forecast valid
/// times: parseIsoUtc drops fractions of a second.
std::optional<UtcSeconds> parseIsoUtc(std::string_view text);
UtcSeconds requireIsoUtc(std::string_view text, const std::string& what);
std::string formatIsoUtc(UtcSeconds t);

/// Parses CF time units "hours since 2023-07-20T10:00:00" (also seconds,
/// minutes, days; any date form parseUtcTime takes) into the epoch of the
/// reference and the length of one unit in seconds.
struct CfTimeUnits {
    UtcSeconds epoch = 0;
    double unit_s = 1.0;
};
std::optional<CfTimeUnits> parseCfTimeUnits(std::string_view units);

} // namespace passage::core

#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace passage::core {

/// Seconds since 1970-01-01T00:00:00Z, leap seconds ignored (POSIX time), as
/// GRIB_VALID_TIME and the voyage file's departure_time use.
using UtcSeconds = std::int64_t;

/// Parses an ISO 8601 date-time: "2023-07-20T10:00:00Z", "2023-07-20T10:00Z",
/// "2023-07-20 10:00:00", "2023-07-20T10:00:00.5+02:00", or a bare date
/// "2023-07-20" (midnight). No zone means UTC, as in CF time units. Fractions
/// of a second are dropped. Returns nullopt when the text is not such a time.
std::optional<UtcSeconds> parseIsoUtc(std::string_view text);

/// Like parseIsoUtc but throws InputError "<what>: '<text>' is not an ISO 8601
/// UTC time (expected e.g. 2026-06-01T00:00:00Z)".
UtcSeconds requireIsoUtc(std::string_view text, const std::string& what);

/// "2023-07-20T10:00:00Z".
std::string formatIsoUtc(UtcSeconds t);

/// Parses CF time units "hours since 2023-07-20T10:00:00" (also seconds,
/// minutes, days; any date form parseIsoUtc takes) into the epoch of the
/// reference and the length of one unit in seconds.
struct CfTimeUnits {
    UtcSeconds epoch = 0;
    double unit_s = 1.0;
};
std::optional<CfTimeUnits> parseCfTimeUnits(std::string_view units);

} // namespace passage::core

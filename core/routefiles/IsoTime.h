#pragma once

#include <optional>
#include <string>

namespace passage::core {

/// Seconds since 1970-01-01T00:00:00Z of an ISO 8601 / xsd:dateTime text
/// "YYYY-MM-DDThh:mm:ss[.fff][Z|±hh:mm]". A time without zone is read as UTC
/// (GPX and RTZ mean UTC). nullopt when the text is not such a time.
std::optional<double> parseIsoTime_s(const std::string& text);

/// "YYYY-MM-DDThh:mm:ssZ", rounded to the nearest second: RTZ samples and
/// ECDIS use whole seconds.
std::string formatIsoTime(double epoch_s);

} // namespace passage::core

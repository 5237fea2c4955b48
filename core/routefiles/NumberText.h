#pragma once

#include "util/NumberFormat.h"

#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <system_error>

namespace passage::core {

/// A longitude in [-180, 180) as text: RTZ's and GPX's schemas exclude 180,
/// so a longitude that rounds to 180 in the text is written as -180.
inline std::string schemaLongitudeText(double lon_deg, int decimals = 9)
{
    std::string text = trimmedFixedText(normaliseLongitude(lon_deg), decimals);
    if (text == trimmedFixedText(180.0, decimals))
        text = trimmedFixedText(-180.0, decimals);
    return text;
}

/// The number in `text` (surrounding blanks allowed, a leading '+' too);
/// nullopt unless the whole text is one finite number.
inline std::optional<double> parseNumber(const std::string& text)
{
    std::size_t begin = text.find_first_not_of(" \t\r\n");
    if (begin == std::string::npos)
        return std::nullopt;
    const std::size_t last = text.find_last_not_of(" \t\r\n");
    if (text[begin] == '+')
        ++begin;
    double value = 0.0;
    const char* first = text.data() + begin;
    const char* end = text.data() + last + 1;
    if (first >= end)
        return std::nullopt;
    const auto res = std::from_chars(first, end, value);
    if (res.ec != std::errc() || res.ptr != end || !std::isfinite(value))
        return std::nullopt;
    return value;
}

} // namespace passage::core

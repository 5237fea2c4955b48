#pragma once

#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <system_error>

namespace passage::core {

/// Fixed-point text of `value` with at most `decimals` decimals and no
/// trailing zeros, independent of the C locale (XML, CSV and GPX want '.').
/// 9 decimals keep positions to 1e-9 degree (0.1 mm) and times to 4 ms.
inline std::string formatNumber(double value, int decimals = 9)
{
    // Fixed notation of the largest double needs 309 digits before the point.
    char buf[512];
    const auto res = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
    if (res.ec != std::errc())
        return std::to_string(value);
    std::string text(buf, res.ptr);
    if (text.find('.') != std::string::npos) {
        while (text.back() == '0')
            text.pop_back();
        if (text.back() == '.')
            text.pop_back();
    }
    if (text == "-0")
        text = "0";
    return text;
}

/// A longitude in [-180, 180) as text: RTZ's and GPX's schemas exclude 180,
/// so a longitude that rounds to 180 in the text is written as -180.
inline std::string longitudeText(double lon_deg, int decimals = 9)
{
    double l = std::fmod(lon_deg + 180.0, 360.0);
    if (l < 0.0)
        l += 360.0;
    std::string text = formatNumber(l - 180.0, decimals);
    if (text == formatNumber(180.0, decimals))
        text = formatNumber(-180.0, decimals);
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

#include "util/NumberFormat.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace passage::core {

std::string fixedText(double value, int decimals)
{
    if (std::isnan(value))
        return std::signbit(value) ? "-nan" : "nan";
    if (std::isinf(value))
        return value < 0.0 ? "-inf" : "inf";
    // Fixed notation of the largest double needs 309 digits before the point.
    char text[512];
    const auto res = std::to_chars(text, text + sizeof text, value, std::chars_format::fixed, decimals);
    if (res.ec != std::errc())
        return std::to_string(value);
    return std::string(text, res.ptr);
}

std::string fixedTextOr(double value, int decimals, std::string_view missing)
{
    return std::isfinite(value) ? fixedText(value, decimals) : std::string(missing);
}

std::string trimmedFixedText(double value, int decimals)
{
    std::string text = fixedText(value, decimals);
    if (std::isfinite(value) && text.find('.') != std::string::npos) {
        while (text.back() == '0')
            text.pop_back();
        if (text.back() == '.')
            text.pop_back();
    }
    if (text == "-0")
        text = "0";
    return text;
}

std::string latitudeText(double lat_deg, int decimals, std::string_view degreeSign)
{
    return fixedText(std::fabs(lat_deg), decimals) + std::string(degreeSign) + (lat_deg < 0.0 ? "S" : "N");
}

std::string longitudeText(double lon_deg, int decimals, std::string_view degreeSign)
{
    const double lon = normaliseLongitude(lon_deg);
    return fixedText(std::fabs(lon), decimals) + std::string(degreeSign) + (lon < 0.0 ? "W" : "E");
}

std::string positionText(const LatLon& position, int decimals)
{
    return latitudeText(position.lat_deg, decimals) + " " + longitudeText(position.lon_deg, decimals);
}

} // namespace passage::core

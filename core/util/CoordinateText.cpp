#include "util/CoordinateText.h"

#include "util/NumberFormat.h"

#include <charconv>
#include <cmath>
#include <vector>

namespace passage::core {

namespace {

/// The text cut into numbers and hemisphere letters; degree, minute and
/// second marks and blanks only separate them.
struct CoordinateParts {
    std::vector<double> numbers;
    char hemisphere = 0;   ///< 'N', 'S', 'E', 'W' or 0
    bool negative = false;
    bool positive = false;
};

bool fail(std::string* why, std::string message)
{
    if (why)
        *why = std::move(message);
    return false;
}

/// The length of a degree, minute or second mark at `i` (UTF-8), or 0.
std::size_t markLength(std::string_view t, std::size_t i)
{
    static constexpr std::string_view marks[] = {"\xC2\xB0", "\xE2\x80\xB2", "\xE2\x80\xB3", "\xC2\xBA", "'", "\"", "\xE2\x80\x99", "\xE2\x80\x9D"};
    for (std::string_view m : marks)
        if (t.substr(i, m.size()) == m)
            return m.size();
    return 0;
}

bool splitCoordinate(std::string_view t, CoordinateParts& parts, std::string* why)
{
    std::size_t i = 0;
    while (i < t.size()) {
        const char c = t[i];
        if (c == ' ' || c == '\t' || c == ',') {
            ++i;
        } else if (const std::size_t mark = markLength(t, i)) {
            i += mark;
        } else if ((c == '-' || c == '+') && parts.numbers.empty() && !parts.negative && !parts.positive) {
            (c == '-' ? parts.negative : parts.positive) = true;
            ++i;
        } else if ((c >= '0' && c <= '9') || c == '.') {
            double value = 0.0;
            const auto [end, ec] = std::from_chars(t.data() + i, t.data() + t.size(), value, std::chars_format::fixed);
            if (ec != std::errc())
                return fail(why, "\"" + std::string(t.substr(i)) + "\" is not a number");
            parts.numbers.push_back(value);
            i = std::size_t(end - t.data());
        } else {
            const char upper = char(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
            if ((upper != 'N' && upper != 'S' && upper != 'E' && upper != 'W') || parts.hemisphere)
                return fail(why, "\"" + std::string(t.substr(i, 1)) + "\" is neither a number nor one hemisphere (N, S, E, W)");
            parts.hemisphere = upper;
            ++i;
        }
    }
    return true;
}

} // namespace

std::optional<double> parseCoordinate(std::string_view text, CoordinateAxis axis, std::string* why)
{
    const bool latitude = axis == CoordinateAxis::Latitude;
    const std::string quoted = "\"" + std::string(text) + "\"";
    CoordinateParts parts;
    if (!splitCoordinate(text, parts, why))
        return std::nullopt;
    if (parts.numbers.empty() || parts.numbers.size() > 3) {
        fail(why, quoted + ": expected degrees, degrees and minutes, or degrees, minutes and seconds");
        return std::nullopt;
    }
    if (parts.hemisphere && (parts.negative || parts.positive)) {
        fail(why, quoted + ": a sign and a hemisphere together; give one of them");
        return std::nullopt;
    }
    const bool northSouth = parts.hemisphere == 'N' || parts.hemisphere == 'S';
    if (parts.hemisphere && northSouth != latitude) {
        fail(why, quoted + ": " + std::string(1, parts.hemisphere) + " is not a hemisphere of a " +
                      (latitude ? "latitude (N or S)" : "longitude (E or W)"));
        return std::nullopt;
    }
    for (std::size_t k = 1; k < parts.numbers.size(); ++k)
        if (!(parts.numbers[k] < 60.0)) {
            fail(why, quoted + ": " + (k == 1 ? "minutes" : "seconds") + " must be below 60");
            return std::nullopt;
        }
    for (std::size_t k = 0; k + 1 < parts.numbers.size(); ++k)
        if (parts.numbers[k] != std::floor(parts.numbers[k])) {
            fail(why, quoted + ": only the last of degrees, minutes and seconds may have decimals");
            return std::nullopt;
        }
    double degrees = parts.numbers[0];
    if (parts.numbers.size() > 1)
        degrees += parts.numbers[1] / 60.0;
    if (parts.numbers.size() > 2)
        degrees += parts.numbers[2] / 3600.0;
    const double limit = latitude ? 90.0 : 180.0;
    if (degrees > limit) {
        fail(why, quoted + " is outside " + (latitude ? "90° S to 90° N" : "180° W to 180° E"));
        return std::nullopt;
    }
    const bool negative = parts.negative || parts.hemisphere == 'S' || parts.hemisphere == 'W';
    return negative ? -degrees : degrees;
}

std::string formatCoordinate(double degrees, CoordinateAxis axis, int decimals)
{
    const bool latitude = axis == CoordinateAxis::Latitude;
    if (!latitude && std::abs(degrees) > 180.0)
        degrees = std::remainder(degrees, 360.0);
    const double scale = std::pow(10.0, decimals);
    const double rounded = std::round(std::abs(degrees) * scale) / scale;
    std::string magnitude = trimmedFixedText(rounded, decimals);
    const std::size_t dot = magnitude.find('.');
    const std::size_t shown = dot == std::string::npos ? 0 : magnitude.size() - dot - 1;
    if (decimals >= 2 && shown < 2)
        magnitude = fixedText(rounded, 2);
    const bool negative = degrees < 0.0 && rounded > 0.0;
    const char hemisphere = latitude ? (negative ? 'S' : 'N') : (negative ? 'W' : 'E');
    return magnitude + "\xC2\xB0 " + hemisphere;
}

std::string formatCoordinateDegreesMinutes(double degrees, CoordinateAxis axis, int minuteDecimals)
{
    const bool latitude = axis == CoordinateAxis::Latitude;
    if (!latitude && std::abs(degrees) > 180.0)
        degrees = std::remainder(degrees, 360.0);
    const double scale = std::pow(10.0, minuteDecimals);
    // Rounded in minutes first, so 59.999′ becomes the next whole degree.
    const double totalMinutes = std::round(std::abs(degrees) * 60.0 * scale) / scale;
    const double whole = std::floor(totalMinutes / 60.0 + 1e-12);
    const double minutes = std::max(0.0, totalMinutes - whole * 60.0);
    const bool negative = degrees < 0.0 && totalMinutes > 0.0;
    const char hemisphere = latitude ? (negative ? 'S' : 'N') : (negative ? 'W' : 'E');
    return fixedText(whole, 0) + "\xC2\xB0" + fixedText(minutes, minuteDecimals) + "\xE2\x80\xB2 " + hemisphere;
}

} // namespace passage::core

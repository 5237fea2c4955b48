#include "environment/UtcTime.h"

#include "util/Error.h"

#include <cctype>
#include <ctime>

namespace passage::core {
namespace {

/// Reads exactly `digits` decimal digits at text[pos].
bool readNumber(std::string_view text, std::size_t& pos, int digits, int& value)
{
    if (pos + static_cast<std::size_t>(digits) > text.size())
        return false;
    value = 0;
    for (int i = 0; i < digits; ++i) {
        const char c = text[pos + static_cast<std::size_t>(i)];
        if (!std::isdigit(static_cast<unsigned char>(c)))
            return false;
        value = value * 10 + (c - '0');
    }
    pos += static_cast<std::size_t>(digits);
    return true;
}

std::string_view trim(std::string_view s)
{
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
        s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
        s.remove_suffix(1);
    return s;
}

} // namespace

std::optional<UtcSeconds> parseIsoUtc(std::string_view text)
{
    text = trim(text);
    std::size_t pos = 0;
    int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
    // CF files also write single-digit months and days ("1900-1-1"); accept them.
    auto readFlexible = [&](int& value) {
        std::size_t start = pos;
        value = 0;
        while (pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos])) && pos - start < 2)
            value = value * 10 + (text[pos++] - '0');
        return pos > start;
    };
    if (!readNumber(text, pos, 4, year) || pos >= text.size() || text[pos++] != '-' || !readFlexible(month) ||
        pos >= text.size() || text[pos++] != '-' || !readFlexible(day))
        return std::nullopt;
    if (pos < text.size() && (text[pos] == 'T' || text[pos] == ' ')) {
        ++pos;
        if (!readFlexible(hour) || pos >= text.size() || text[pos++] != ':' || !readNumber(text, pos, 2, minute))
            return std::nullopt;
        if (pos < text.size() && text[pos] == ':') {
            ++pos;
            if (!readNumber(text, pos, 2, second))
                return std::nullopt;
            if (pos < text.size() && text[pos] == '.') {
                ++pos;
                while (pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos])))
                    ++pos;
            }
        }
    }
    int offset_s = 0;
    std::string_view zone = trim(text.substr(pos));
    if (zone == "Z" || zone == "UTC" || zone.empty()) {
        // UTC
    } else if (zone[0] == '+' || zone[0] == '-') {
        std::size_t zpos = 1;
        int oh = 0, om = 0;
        if (!readNumber(zone, zpos, 2, oh))
            return std::nullopt;
        if (zpos < zone.size() && zone[zpos] == ':')
            ++zpos;
        if (zpos < zone.size() && !readNumber(zone, zpos, 2, om))
            return std::nullopt;
        if (zpos != zone.size())
            return std::nullopt;
        offset_s = (zone[0] == '+' ? 1 : -1) * (oh * 3600 + om * 60);
    } else {
        return std::nullopt;
    }
    if (month < 1 || month > 12 || day < 1 || day > 31 || hour > 24 || minute > 59 || second > 60)
        return std::nullopt;
    std::tm tm{};
    tm.tm_year = year - 1900;
    tm.tm_mon = month - 1;
    tm.tm_mday = day;
    tm.tm_hour = hour;
    tm.tm_min = minute;
    tm.tm_sec = second;
    const std::time_t t = timegm(&tm);
    // timegm normalises 31 February into March; refuse dates that moved.
    if (tm.tm_mday != day && hour < 24)
        return std::nullopt;
    return static_cast<UtcSeconds>(t) - offset_s;
}

UtcSeconds requireIsoUtc(std::string_view text, const std::string& what)
{
    if (auto t = parseIsoUtc(text))
        return *t;
    throw InputError(what + ": '" + std::string(text) +
                     "' is not an ISO 8601 UTC time (expected e.g. 2026-06-01T00:00:00Z)");
}

std::string formatIsoUtc(UtcSeconds t)
{
    const std::time_t tt = static_cast<std::time_t>(t);
    std::tm tm{};
    gmtime_r(&tt, &tm);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return text;
}

std::optional<CfTimeUnits> parseCfTimeUnits(std::string_view units)
{
    units = trim(units);
    const std::size_t since = units.find(" since ");
    if (since == std::string_view::npos)
        return std::nullopt;
    std::string unit(trim(units.substr(0, since)));
    for (char& c : unit)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    double unit_s = 0.0;
    if (unit == "seconds" || unit == "second" || unit == "secs" || unit == "sec" || unit == "s")
        unit_s = 1.0;
    else if (unit == "minutes" || unit == "minute" || unit == "mins" || unit == "min")
        unit_s = 60.0;
    else if (unit == "hours" || unit == "hour" || unit == "hrs" || unit == "hr" || unit == "h")
        unit_s = 3600.0;
    else if (unit == "days" || unit == "day" || unit == "d")
        unit_s = 86400.0;
    else
        return std::nullopt;
    auto epoch = parseIsoUtc(units.substr(since + 7));
    if (!epoch)
        return std::nullopt;
    return CfTimeUnits{*epoch, unit_s};
}

} // namespace passage::core

#include "util/UtcTime.h"

#include "util/Error.h"

#include <cctype>
#include <cmath>
#include <cstdio>

namespace passage::core {
namespace {

// Howard Hinnant's civil-calendar algorithms: exact for the proleptic
// Gregorian calendar and independent of the process's time zone (timegm is
// not portable, mktime depends on TZ).
long long daysFromCivil(long long y, unsigned m, unsigned d)
{
    y -= m <= 2;
    const long long era = (y >= 0 ? y : y - 399) / 400;
    const unsigned yoe = static_cast<unsigned>(y - era * 400);
    const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
    const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + static_cast<long long>(doe) - 719468;
}

void civilFromDays(long long z, long long& y, unsigned& m, unsigned& d)
{
    z += 719468;
    const long long era = (z >= 0 ? z : z - 146096) / 146097;
    const unsigned doe = static_cast<unsigned>(z - era * 146097);
    const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    y = static_cast<long long>(yoe) + era * 400;
    const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    const unsigned mp = (5 * doy + 2) / 153;
    d = doy - (153 * mp + 2) / 5 + 1;
    m = mp < 10 ? mp + 3 : mp - 9;
    y += m <= 2;
}

unsigned daysInMonth(long long year, int month)
{
    static const unsigned days[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
    return month == 2 && leap ? 29 : days[month - 1];
}

std::string_view trim(std::string_view s)
{
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
        s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
        s.remove_suffix(1);
    return s;
}

/// Reads the text of a date-time left to right.
class Cursor {
public:
    explicit Cursor(std::string_view text) : text_(text) {}

    bool atEnd() const { return pos_ == text_.size(); }
    char peek() const { return atEnd() ? '\0' : text_[pos_]; }
    bool take(char c)
    {
        if (peek() != c)
            return false;
        ++pos_;
        return true;
    }
    /// Between minDigits and maxDigits decimal digits.
    bool number(int minDigits, int maxDigits, int& value)
    {
        value = 0;
        int count = 0;
        while (count < maxDigits && std::isdigit(static_cast<unsigned char>(peek()))) {
            value = value * 10 + (text_[pos_++] - '0');
            ++count;
        }
        return count >= minDigits;
    }
    /// Digits after the decimal mark, as a fraction of one.
    bool fraction(double& value)
    {
        value = 0.0;
        double scale = 0.1;
        const std::size_t start = pos_;
        while (std::isdigit(static_cast<unsigned char>(peek()))) {
            value += (text_[pos_++] - '0') * scale;
            scale /= 10.0;
        }
        return pos_ > start;
    }
    std::string_view rest() const { return text_.substr(pos_); }

private:
    std::string_view text_;
    std::size_t pos_ = 0;
};

struct Fields {
    int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
    double fraction_s = 0.0;
    int offset_s = 0;
};

bool readClock(Cursor& c, Fields& f)
{
    if (!c.number(1, 2, f.hour) || !c.take(':') || !c.number(2, 2, f.minute))
        return false;
    if (!c.take(':'))
        return true;
    if (!c.number(2, 2, f.second))
        return false;
    if (c.take('.') || c.take(','))
        return c.fraction(f.fraction_s);
    return true;
}

/// Z, z, UTC, nothing, ±HH, ±HHMM or ±HH:MM.
bool readZone(std::string_view zone, Fields& f)
{
    zone = trim(zone);
    if (zone.empty() || zone == "Z" || zone == "z" || zone == "UTC")
        return true;
    if (zone[0] != '+' && zone[0] != '-')
        return false;
    Cursor c(zone.substr(1));
    int hours = 0, minutes = 0;
    if (!c.number(2, 2, hours))
        return false;
    c.take(':');
    if (!c.atEnd() && !c.number(2, 2, minutes))
        return false;
    if (!c.atEnd() || hours > 23 || minutes > 59)
        return false;
    f.offset_s = (zone[0] == '+' ? 1 : -1) * (hours * 3600 + minutes * 60);
    return true;
}

std::optional<Fields> readFields(std::string_view text)
{
    Cursor c(trim(text));
    Fields f;
    if (!c.number(4, 4, f.year) || !c.take('-') || !c.number(1, 2, f.month) || !c.take('-') ||
        !c.number(1, 2, f.day))
        return std::nullopt;
    if ((c.take('T') || c.take('t') || c.take(' ')) && !readClock(c, f))
        return std::nullopt;
    if (!readZone(c.rest(), f))
        return std::nullopt;
    if (f.month < 1 || f.month > 12 || f.day < 1 || static_cast<unsigned>(f.day) > daysInMonth(f.year, f.month) ||
        f.hour > 23 || f.minute > 59 || f.second > 60)
        return std::nullopt;
    return f;
}

} // namespace

UtcSeconds UtcTime::wholeSeconds() const { return static_cast<UtcSeconds>(std::floor(epoch_s_)); }

std::optional<UtcTime> parseUtcTime(std::string_view text)
{
    const std::optional<Fields> f = readFields(text);
    if (!f)
        return std::nullopt;
    const long long days = daysFromCivil(f->year, static_cast<unsigned>(f->month), static_cast<unsigned>(f->day));
    const long long whole = days * 86400LL + f->hour * 3600LL + f->minute * 60LL + f->second - f->offset_s;
    return UtcTime::fromEpochSeconds(static_cast<double>(whole) + f->fraction_s);
}

UtcTime requireUtcTime(std::string_view text, const std::string& what)
{
    if (auto t = parseUtcTime(text))
        return *t;
    throw InputError(what + ": '" + std::string(text) +
                     "' is not an ISO 8601 UTC time; expected YYYY-MM-DDTHH:MM[:SS]Z or with ±HH:MM, e.g. "
                     "2026-06-01T00:00:00Z");
}

std::string formatUtcTime(UtcTime t)
{
    const long long total = std::llround(t.epochSeconds());
    long long days = total / 86400;
    long long rest = total % 86400;
    if (rest < 0) {
        rest += 86400;
        --days;
    }
    long long y;
    unsigned m, d;
    civilFromDays(days, y, m, d);
    char buf[40];
    std::snprintf(buf, sizeof buf, "%04lld-%02u-%02uT%02lld:%02lld:%02lldZ", y, m, d, rest / 3600, (rest / 60) % 60,
                  rest % 60);
    return buf;
}

std::optional<UtcSeconds> parseIsoUtc(std::string_view text)
{
    if (auto t = parseUtcTime(text))
        return t->wholeSeconds();
    return std::nullopt;
}

UtcSeconds requireIsoUtc(std::string_view text, const std::string& what)
{
    return requireUtcTime(text, what).wholeSeconds();
}

std::string formatIsoUtc(UtcSeconds t) { return formatUtcTime(UtcTime::fromEpochSeconds(static_cast<double>(t))); }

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

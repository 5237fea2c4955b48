#include "routefiles/FormatReaders.h"
#include "routefiles/NumberText.h"
#include "util/Error.h"
#include "util/JsonInput.h"
#include "util/Utf8.h"

#include <algorithm>
#include <cctype>
#include <map>

namespace passage::core {
namespace {

struct CsvRecord {
    int line = 0;  ///< line where the record starts
    std::vector<std::string> fields;
};

/// RFC 4180 records: quoted fields may hold commas, doubled quotes and line
/// breaks; CRLF and LF both end a record; blank lines are skipped.
std::vector<CsvRecord> parseCsv(const std::string& text, const std::string& where)
{
    std::vector<CsvRecord> records;
    CsvRecord record;
    std::string field;
    bool quoted = false, fieldStarted = false;
    int line = 1;
    record.line = 1;
    auto endRecord = [&] {
        if (fieldStarted || !record.fields.empty() || !field.empty()) {
            record.fields.push_back(field);
            records.push_back(record);
        }
        record = CsvRecord{};
        field.clear();
        fieldStarted = false;
    };
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                if (c == '\n')
                    ++line;
                field += c;
            }
            continue;
        }
        if (c == '"' && field.empty()) {
            quoted = true;
            fieldStarted = true;
        } else if (c == ',') {
            record.fields.push_back(field);
            field.clear();
            fieldStarted = true;
        } else if (c == '\n') {
            endRecord();
            ++line;
            record.line = line;
        } else if (c != '\r') {
            field += c;
        }
    }
    if (quoted)
        throw InputError(where + ": line " + std::to_string(record.line)
                         + ": a quoted field is not closed, expected a closing '\"'");
    endRecord();
    return records;
}

std::string normalisedHeader(std::string s)
{
    const std::size_t b = s.find_first_not_of(" \t\xEF\xBB\xBF");
    s = b == std::string::npos ? std::string() : s.substr(b, s.find_last_not_of(" \t") - b + 1);
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

} // namespace

Route csvRouteFromText(const std::string& text, const std::string& where)
{
    // Waypoint names reach the plan's JSON and the map's labels, which take
    // UTF-8 only; a Latin-1 export is refused where it is read, by place.
    if (const std::size_t bad = firstInvalidUtf8(text); bad != std::string::npos)
        requireUtf8(text, where + ": " + lineAndColumn(text, bad),
                    "re-save the file as UTF-8, e.g. a spreadsheet's \"CSV UTF-8\" format");
    const std::vector<CsvRecord> records = parseCsv(text, where);
    if (records.empty())
        throw InputError(where + ": is empty, expected a CSV header with lat/lon columns");
    std::map<std::string, std::size_t> column;
    for (std::size_t c = 0; c < records.front().fields.size(); ++c)
        column.emplace(normalisedHeader(records.front().fields[c]), c);
    auto find = [&](std::initializer_list<const char*> names) -> std::optional<std::size_t> {
        for (const char* n : names)
            if (const auto it = column.find(n); it != column.end())
                return it->second;
        return std::nullopt;
    };
    const auto latCol = find({"lat_deg", "lat", "latitude"});
    const auto lonCol = find({"lon_deg", "lon", "lng", "long", "longitude"});
    if (!latCol || !lonCol)
        throw InputError(where + ": line " + std::to_string(records.front().line)
                         + ": header has no " + (latCol ? "longitude" : "latitude")
                         + " column, expected lat_deg and lon_deg (or lat/latitude, lon/longitude)");
    const auto nameCol = find({"name"});
    const auto etaCol = find({"eta_h"});
    const auto utcCol = find({"eta_utc", "time"});
    const auto geomCol = find({"geometry_to_next"});
    struct NumberColumn {
        std::optional<std::size_t> index;
        std::optional<double> RouteWaypoint::*field;
    };
    const NumberColumn numbers[] = {
        {find({"speed_min_kn"}), &RouteWaypoint::speedMin_kn},
        {find({"speed_max_kn"}), &RouteWaypoint::speedMax_kn},
        {find({"rpm"}), &RouteWaypoint::rpm},
        {find({"stw_kn"}), &RouteWaypoint::stw_kn},
        {find({"sog_kn", "speed_kn"}), &RouteWaypoint::speed_kn},
        {find({"power_kw"}), &RouteWaypoint::power_kw},
        {find({"fuel_t"}), &RouteWaypoint::fuel_t},
        {etaCol, &RouteWaypoint::eta_h},
    };

    Route route;
    const std::size_t width = records.front().fields.size();
    for (std::size_t r = 1; r < records.size(); ++r) {
        const CsvRecord& rec = records[r];
        const std::string place = where + ": line " + std::to_string(rec.line) + ": ";
        if (rec.fields.size() != width)
            throw InputError(place + std::to_string(rec.fields.size()) + " fields, expected " + std::to_string(width)
                             + " as in the header");
        auto number = [&](std::size_t c, bool required) -> std::optional<double> {
            const std::string& cellText = rec.fields[c];
            const std::string& name = records.front().fields[c];
            if (cellText.find_first_not_of(" \t") == std::string::npos) {
                if (required)
                    throw InputError(place + "column '" + name + "' is empty, expected a number");
                return std::nullopt;
            }
            const std::optional<double> v = parseNumber(cellText);
            if (!v)
                throw InputError(place + "column '" + quotedExcerpt(name) + "' is '" + quotedExcerpt(cellText) +
                                 "', expected a number");
            return v;
        };
        RouteWaypoint wp;
        const double lat = *number(*latCol, true);
        const double lon = *number(*lonCol, true);
        wp.position = checkedPosition(lat, lon, place + "waypoint " + std::to_string(r - 1) + ": ");
        if (nameCol)
            wp.name = rec.fields[*nameCol];
        for (const NumberColumn& col : numbers)
            if (col.index)
                wp.*(col.field) = number(*col.index, false);
        if (utcCol && !rec.fields[*utcCol].empty())
            wp.etaUtc = rec.fields[*utcCol];
        if (geomCol) {
            const std::string& geometry = rec.fields[*geomCol];
            if (geometry == "Loxodrome")
                wp.geometryToNext = LegLineType::Loxodrome;
            else if (!geometry.empty() && geometry != "Orthodrome")
                throw InputError(place + "column '" + records.front().fields[*geomCol] + "' is '" +
                                 quotedExcerpt(geometry) + "', expected Orthodrome, Loxodrome or empty");
        }
        route.waypoints.push_back(std::move(wp));
    }
    return route;
}

} // namespace passage::core

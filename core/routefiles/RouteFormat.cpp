#include "routefiles/RouteFormat.h"

#include "util/Error.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace passage::core {
namespace {

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::string trimmed(const std::string& s)
{
    const std::size_t b = s.find_first_not_of(" \t");
    if (b == std::string::npos)
        return {};
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

/// The one table of route formats: the names parseRouteFormat reads (the
/// first is the one routeFormatName writes; the last ones, without a dot,
/// are accepted but not listed in messages), the extension written, and the
/// extensions routeFormatForPath recognises.
struct FormatEntry {
    RouteFormat format;
    std::vector<std::string> names;
    std::size_t listedNames;
    std::string extension;
    std::vector<std::string> pathExtensions;
};

const std::vector<FormatEntry>& formatTable()
{
    static const std::vector<FormatEntry> table{
        {RouteFormat::Rtz11, {"rtz", "rtz1.1", "rtz11"}, 2, "rtz", {".rtz", ".rtzp"}},
        {RouteFormat::Rtz10, {"rtz1.0", "rtz10"}, 1, "rtz", {}},
        {RouteFormat::Rtz12, {"rtz1.2", "rtz12"}, 1, "rtz", {}},
        {RouteFormat::Gpx, {"gpx"}, 1, "gpx", {".gpx"}},
        {RouteFormat::GeoJson, {"geojson"}, 1, "geojson", {".geojson", ".json"}},
        {RouteFormat::Kml, {"kml"}, 1, "kml", {".kml"}},
        {RouteFormat::Csv, {"csv"}, 1, "csv", {".csv"}},
    };
    return table;
}

const FormatEntry& entryFor(RouteFormat format)
{
    for (const FormatEntry& e : formatTable())
        if (e.format == format)
            return e;
    return formatTable().front();
}

std::string listedFormatNames()
{
    std::string list;
    for (const FormatEntry& e : formatTable())
        for (std::size_t i = 0; i < e.listedNames; ++i)
            list += (list.empty() ? "" : ", ") + e.names[i];
    return list;
}

bool contains(const std::vector<std::string>& names, const std::string& name)
{
    return std::find(names.begin(), names.end(), name) != names.end();
}

} // namespace

RouteFormat parseRouteFormat(const std::string& name)
{
    const std::string n = lower(trimmed(name));
    for (const FormatEntry& e : formatTable())
        if (contains(e.names, n))
            return e.format;
    throw InputError("route format '" + name + "': unknown, expected one of " + listedFormatNames());
}

std::vector<RouteFormat> parseRouteFormats(const std::string& commaSeparatedNames)
{
    std::vector<RouteFormat> formats;
    std::size_t start = 0;
    while (start <= commaSeparatedNames.size()) {
        std::size_t comma = commaSeparatedNames.find(',', start);
        if (comma == std::string::npos)
            comma = commaSeparatedNames.size();
        const std::string item = commaSeparatedNames.substr(start, comma - start);
        if (trimmed(item).empty())
            throw InputError("route formats '" + commaSeparatedNames + "': empty name at character "
                             + std::to_string(start + 1) + ", expected e.g. rtz,gpx,geojson,kml,csv");
        const RouteFormat f = parseRouteFormat(item);
        if (std::find(formats.begin(), formats.end(), f) == formats.end())
            formats.push_back(f);
        start = comma + 1;
    }
    return formats;
}

std::string routeFormatName(RouteFormat format) { return entryFor(format).names.front(); }

std::string routeFormatExtension(RouteFormat format) { return entryFor(format).extension; }

std::optional<RouteFormat> routeFormatForPath(const std::string& path)
{
    const std::string ext = lower(std::filesystem::path(path).extension().string());
    for (const FormatEntry& e : formatTable())
        if (contains(e.pathExtensions, ext))
            return e.format;
    return std::nullopt;
}

} // namespace passage::core

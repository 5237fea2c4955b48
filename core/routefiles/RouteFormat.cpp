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

} // namespace

RouteFormat parseRouteFormat(const std::string& name)
{
    const std::string n = lower(trimmed(name));
    if (n == "rtz" || n == "rtz1.1" || n == "rtz11")
        return RouteFormat::Rtz11;
    if (n == "rtz1.0" || n == "rtz10")
        return RouteFormat::Rtz10;
    if (n == "gpx")
        return RouteFormat::Gpx;
    if (n == "geojson")
        return RouteFormat::GeoJson;
    if (n == "kml")
        return RouteFormat::Kml;
    if (n == "csv")
        return RouteFormat::Csv;
    throw InputError("route format '" + name + "': unknown, expected one of rtz, rtz1.0, rtz1.1, gpx, geojson, kml, csv");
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

std::string routeFormatName(RouteFormat format)
{
    switch (format) {
    case RouteFormat::Rtz10: return "rtz1.0";
    case RouteFormat::Rtz11: return "rtz";
    case RouteFormat::Gpx: return "gpx";
    case RouteFormat::GeoJson: return "geojson";
    case RouteFormat::Kml: return "kml";
    case RouteFormat::Csv: return "csv";
    }
    return "rtz";
}

std::string routeFormatExtension(RouteFormat format)
{
    switch (format) {
    case RouteFormat::Rtz10:
    case RouteFormat::Rtz11: return "rtz";
    case RouteFormat::Gpx: return "gpx";
    case RouteFormat::GeoJson: return "geojson";
    case RouteFormat::Kml: return "kml";
    case RouteFormat::Csv: return "csv";
    }
    return "rtz";
}

std::optional<RouteFormat> routeFormatForPath(const std::string& path)
{
    const std::string ext = lower(std::filesystem::path(path).extension().string());
    if (ext == ".rtz" || ext == ".rtzp")
        return RouteFormat::Rtz11;
    if (ext == ".gpx")
        return RouteFormat::Gpx;
    if (ext == ".geojson" || ext == ".json")
        return RouteFormat::GeoJson;
    if (ext == ".kml")
        return RouteFormat::Kml;
    if (ext == ".csv")
        return RouteFormat::Csv;
    return std::nullopt;
}

} // namespace passage::core

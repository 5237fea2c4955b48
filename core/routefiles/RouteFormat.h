#pragma once

#include <optional>
#include <string>
#include <vector>

namespace passage::core {

/// The route exchange formats passage reads and writes. RTZ is written as
/// version 1.0, 1.1 or 1.2 (IEC 61174); any of them is read.
enum class RouteFormat { Rtz10, Rtz11, Gpx, GeoJson, Kml, Csv, Rtz12 };

/// "rtz" (= RTZ 1.1, the version current ECDIS take), "rtz1.0", "rtz1.1",
/// "rtz1.2", "gpx", "geojson", "kml", "csv"; case-insensitive. Throws InputError naming
/// the text and the names expected.
RouteFormat parseRouteFormat(const std::string& name);
/// A comma-separated list such as "rtz,gpx,geojson,kml,csv" (blanks allowed,
/// duplicates dropped, order kept).
std::vector<RouteFormat> parseRouteFormats(const std::string& commaSeparatedNames);

/// The name parseRouteFormat reads back ("rtz1.0", "rtz", "gpx", ...).
std::string routeFormatName(RouteFormat format);
/// The file extension without dot: "rtz", "gpx", "geojson", "kml", "csv".
std::string routeFormatExtension(RouteFormat format);
/// The format a file name's extension stands for (".rtz" reads as any RTZ,
/// ".rtzp" as the RTZ inside an RTZP package, ".json" as GeoJSON); nullopt
/// for others.
std::optional<RouteFormat> routeFormatForPath(const std::string& path);

} // namespace passage::core

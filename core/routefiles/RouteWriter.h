#pragma once

#include "routefiles/Route.h"
#include "routefiles/RouteFormat.h"
#include "routefiles/WaypointReduction.h"

#include <string>
#include <vector>

namespace passage::core {

struct StrategyResult;

/// The text of `route` in `format`. Longitudes are written in [-180, 180).
/// Throws InputError naming `where` when the route is not valid
/// (validateRoute).
///  - RTZ: routeInfo, waypoints with id/name/position and leg attributes,
///    one calculated schedule (ETD/ETA when the departure time is known,
///    speed); rpm, power, fuel and hour ETAs in <extensions> under
///    kPassageNamespace.
///  - GPX 1.1: a <rte> of <rtept>s with <time> when known; leg values in
///    <extensions>.
///  - GeoJSON (RFC 7946): the track as a LineString, or a MultiLineString
///    split at the antimeridian, then one Point per waypoint with its values.
///  - KML 2.2: a LineString placemark (a MultiGeometry of two split at the
///    antimeridian) and a Point placemark per waypoint with ExtendedData.
///  - CSV: one row per waypoint with the leg that follows it; units in the
///    header names.
std::string routeToText(const Route& route, RouteFormat format, const std::string& where = "route");

/// The per-format writers behind routeToText; they do not validate.
/// `rtzVersion` is RouteFormat::Rtz10, Rtz11 or Rtz12.
std::string rtzText(const Route& route, RouteFormat rtzVersion);
std::string gpxText(const Route& route);
std::string geoJsonText(const Route& route);
std::string kmlText(const Route& route);
std::string csvText(const Route& route);

/// Writes `route` to `path` whole or not at all (writeFileAtomically). Throws
/// InputError naming the path when the route is invalid or the file cannot be
/// written; no file is left behind then.
void writeRoute(const Route& route, RouteFormat format, const std::string& path);

struct ExportOptions {
    std::string departureTimeIso;   ///< ISO 8601 UTC, empty = ETAs in hours only
    std::string shipName;
    /// RTZ and GPX go to a bridge: merge legs (see reduceWaypoints). GeoJSON,
    /// KML and CSV keep every leg of the plan for analysis.
    bool reduceForBridge = true;
    /// Its `held` is replaced by heldQuantityOf(result.strategy).
    ReductionSettings reduction;
    /// When its voyage and environment are set (the plan's), the bridge
    /// route is reduced only as far as its evaluation keeps to the plan
    /// (reduceForBridge); otherwise by the tolerances alone.
    BridgeCheck check;
    std::vector<std::pair<std::string, std::string>> provenance;
};

/// Makes `directory` and any missing parents, as `mkdir -p` does. Throws
/// InputError "<what> '<directory>': ..." naming a part of the path that is
/// a file, or the system's reason (no permission) when it cannot.
void createExportDirectory(const std::string& directory, const std::string& what);

/// Writes DIR/<strategy>.<ext> for each format and returns the paths
/// written, in the order of `formats`. RTZ 1.0 and 1.1 both use .rtz: two
/// formats with one extension are an InputError. All texts are made before
/// the first file is written, so a route that cannot be written in one format
/// writes none. The route is named after the strategy, as RTZ checkers expect
/// the route name to match the file name. Throws InputError for a result
/// without legs (an infeasible one).
std::vector<std::string> exportResult(const StrategyResult& result, const std::vector<RouteFormat>& formats,
                                      const std::string& directory, const ExportOptions& options = {});

} // namespace passage::core

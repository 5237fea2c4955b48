#include "routefiles/RouteWriter.h"

#include "plan/Plan.h"
#include "util/AtomicFile.h"
#include "util/Error.h"

#include <algorithm>
#include <filesystem>

namespace passage::core {

std::string routeToText(const Route& route, RouteFormat format, const std::string& where)
{
    validateRoute(route, where);
    switch (format) {
    case RouteFormat::Rtz10:
    case RouteFormat::Rtz11:
    case RouteFormat::Rtz12: return rtzText(route, format);
    case RouteFormat::Gpx: return gpxText(route);
    case RouteFormat::GeoJson: return geoJsonText(route);
    case RouteFormat::Kml: return kmlText(route);
    case RouteFormat::Csv: return csvText(route);
    }
    throw InputError(where + ": unknown route format");
}

void writeRoute(const Route& route, RouteFormat format, const std::string& path)
{
    // The text is made before the file is touched: an invalid route leaves
    // nothing behind, and the atomic write covers failures while writing.
    const std::string text = routeToText(route, format, "output file '" + path + "'");
    writeFileAtomically(path, text);
}

void createExportDirectory(const std::string& directory, const std::string& what)
{
    namespace fs = std::filesystem;
    const std::string prefix = what + " '" + directory + "': ";
    fs::path part;
    for (const fs::path& element : fs::path(directory)) {
        part /= element;
        std::error_code ec;
        const fs::file_status status = fs::status(part, ec);
        if (fs::exists(status) && !fs::is_directory(status))
            throw InputError(prefix + "'" + part.string() + "' is a file, not a directory; expected a directory, or "
                             "a path where one can be created");
    }
    std::error_code ec;
    fs::create_directories(directory, ec);
    if (ec)
        throw InputError(prefix + "cannot create the directory: " + ec.message());
    if (!fs::is_directory(directory, ec))
        throw InputError(prefix + "is not a directory after creating it; expected a directory");
}

namespace {

/// The caller's provenance after the route's own, one entry per key the
/// route already has: the plan's "generator" (with its version) replaces
/// the route's, where two were written before. Keys the caller repeats
/// (one "source" per forecast file) stay repeated.
void addProvenance(Route& route, const std::vector<std::pair<std::string, std::string>>& more)
{
    const std::size_t own = route.provenance.size();
    for (const auto& [key, value] : more) {
        const auto begin = route.provenance.begin();
        const auto it = std::find_if(begin, begin + static_cast<std::ptrdiff_t>(own),
                                     [&key = key](const auto& entry) { return entry.first == key; });
        if (it != begin + static_cast<std::ptrdiff_t>(own))
            it->second = value;
        else
            route.provenance.emplace_back(key, value);
    }
}

} // namespace

std::vector<std::string> exportResult(const StrategyResult& result, const std::vector<RouteFormat>& formats,
                                      const std::string& directory, const ExportOptions& options)
{
    Route full = routeFromResult(result, result.name(), options.departureTimeIso);
    full.ship = options.shipName;
    addProvenance(full, options.provenance);
    ReductionSettings reduction = options.reduction;
    reduction.held = heldQuantityOf(result.strategy);
    const Route bridge = options.reduceForBridge ? reduceForBridge(full, result, reduction, options.check) : full;

    for (std::size_t i = 0; i < formats.size(); ++i)
        for (std::size_t j = i + 1; j < formats.size(); ++j)
            if (routeFormatExtension(formats[i]) == routeFormatExtension(formats[j]))
                throw InputError("export formats: " + routeFormatName(formats[i]) + " and " + routeFormatName(formats[j])
                                 + " both write ." + routeFormatExtension(formats[i])
                                 + ", expected at most one format per file extension");
    std::vector<std::pair<std::string, std::string>> files;
    for (RouteFormat format : formats) {
        const bool forBridge = format == RouteFormat::Rtz10 || format == RouteFormat::Rtz11
                               || format == RouteFormat::Rtz12 || format == RouteFormat::Gpx;
        const std::string path =
            (std::filesystem::path(directory) / (result.name() + "." + routeFormatExtension(format))).string();
        files.emplace_back(path, routeToText(forBridge ? bridge : full, format, "output file '" + path + "'"));
    }
    std::vector<std::string> written;
    for (const auto& [path, text] : files) {
        writeFileAtomically(path, text);
        written.push_back(path);
    }
    return written;
}

} // namespace passage::core

#include "FuzzTargets.h"

#include "environment/ForecastFile.h"
#include "routefiles/RouteReader.h"
#include "util/Error.h"
#include "voyage/Voyage.h"

#include <cpl_conv.h>
#include <cpl_error.h>

#include <cstdio>
#include <cstdlib>
#include <dirent.h>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace passage::fuzz {
namespace {

using namespace passage::core;

int openDescriptors()
{
    int n = 0;
    if (DIR* d = ::opendir("/proc/self/fd")) {
        while (::readdir(d))
            ++n;
        ::closedir(d);
    }
    return n;
}

/// A parser that keeps a file open per input runs a long-lived process (the
/// window, a batch) out of descriptors: GDAL's /vsizip/ did (fuzz_rtzp,
/// 2026-12-15). Every 1024 inputs the open descriptors are counted, and more
/// than 64 beyond the first count is a finding.
void checkDescriptorsKept()
{
    static long long inputs = 0;
    static const int first = openDescriptors();
    if (++inputs % 1024 != 0)
        return;
    const int now = openDescriptors();
    if (now > first + 64) {
        std::fprintf(stderr, "passage fuzz: %d file descriptors open after %lld inputs, %d at the start: a parser "
                             "keeps files open\n", now, inputs, first);
        std::abort();
    }
}

std::string text(const std::uint8_t* data, std::size_t size)
{
    return std::string(reinterpret_cast<const char*>(data), size);
}

void route(const std::uint8_t* data, std::size_t size, RouteFormat format)
{
    try {
        (void)routeFromText(text(data, size), format, "fuzz input");
    } catch (const InputError&) {
    }
    checkDescriptorsKept();
}

/// A file of this process for parsers that open a path (GDAL, /vsizip/).
std::string scratchFile(const std::string& extension, const std::uint8_t* data, std::size_t size)
{
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("passage-fuzz-" + std::to_string(::getpid()) + extension)).string();
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                   static_cast<std::streamsize>(size));
    return path;
}

void quietGdal()
{
    static const bool once = [] {
        CPLSetErrorHandler(CPLQuietErrorHandler);
        return true;
    }();
    (void)once;
}

} // namespace

void voyageWithSetting(const std::uint8_t* data, std::size_t size)
{
    const std::string all = text(data, size);
    const auto newline = all.find('\n');
    const std::string setting = all.substr(0, newline);
    const std::string file = newline == std::string::npos ? std::string() : all.substr(newline + 1);
    try {
        nlohmann::json doc = voyagePresetJson("paper");
        if (!file.empty()) {
            const std::string path = scratchFile(".json", reinterpret_cast<const std::uint8_t*>(file.data()), file.size());
            doc = readVoyageFile(path);
        }
        if (!setting.empty())
            applySetting(doc, setting);
        (void)voyageFromJson(doc, "fuzz voyage");
    } catch (const InputError&) {
    }
    checkDescriptorsKept();
}

void rtz(const std::uint8_t* data, std::size_t size) { route(data, size, RouteFormat::Rtz11); }
void gpx(const std::uint8_t* data, std::size_t size) { route(data, size, RouteFormat::Gpx); }
void geoJson(const std::uint8_t* data, std::size_t size) { route(data, size, RouteFormat::GeoJson); }
void kml(const std::uint8_t* data, std::size_t size) { route(data, size, RouteFormat::Kml); }
void csv(const std::uint8_t* data, std::size_t size) { route(data, size, RouteFormat::Csv); }

void rtzp(const std::uint8_t* data, std::size_t size)
{
    quietGdal();
    const std::string path = scratchFile(".rtzp", data, size);
    try {
        (void)readRoute(path);
    } catch (const InputError&) {
    }
    checkDescriptorsKept();
}

void forecast(const std::uint8_t* data, std::size_t size)
{
    quietGdal();
    // GDAL picks the driver by content; the extension only helps NetCDF.
    const std::string path = scratchFile(size >= 4 && std::string(reinterpret_cast<const char*>(data), 4) == "GRIB"
                                             ? ".grib2"
                                             : ".nc",
                                         data, size);
    try {
        const ForecastFile file = ForecastFile::open(path);
        for (const ForecastVariable& v : file.variables())
            (void)file.read(v, GriddedField::Kind::Scalar);
    } catch (const InputError&) {
    }
    checkDescriptorsKept();
}

Target targetNamed(const std::string& name)
{
    if (name == "voyage")
        return voyageWithSetting;
    if (name == "rtz")
        return rtz;
    if (name == "rtzp")
        return rtzp;
    if (name == "gpx")
        return gpx;
    if (name == "geojson")
        return geoJson;
    if (name == "kml")
        return kml;
    if (name == "csv")
        return csv;
    if (name == "forecast")
        return forecast;
    return nullptr;
}

} // namespace passage::fuzz

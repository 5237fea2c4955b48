#include "environment/ForecastFile.h"

#include "environment/ForecastProbe.h"
#include "environment/GdalErrorCapture.h"
#include "util/Error.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <string_view>

namespace passage::core {

struct ForecastFile::Datasets {
    std::vector<GDALDatasetUniquePtr> list;
};

namespace {

void registerGdalOnce()
{
    static std::once_flag once;
    std::call_once(once, [] { GDALAllRegister(); });
}

std::string metadata(GDALMajorObject& object, const std::string& key)
{
    const char* value = object.GetMetadataItem(key.c_str());
    return value ? value : "";
}

std::optional<UtcSeconds> leadingInteger(const std::string& text)
{
    if (text.empty())
        return std::nullopt;
    char* end = nullptr;
    const long long value = std::strtoll(text.c_str(), &end, 10);
    if (end == text.c_str())
        return std::nullopt;
    return static_cast<UtcSeconds>(value);
}

std::string lower(std::string s)
{
    for (char& c : s)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

/// "{depth,time}" → {"depth", "time"}.
std::vector<std::string> braceList(const std::string& text)
{
    std::vector<std::string> items;
    std::string current;
    for (char c : text) {
        if (c == '{' || c == '}' || c == ' ')
            continue;
        if (c == ',') {
            items.push_back(current);
            current.clear();
        } else {
            current.push_back(c);
        }
    }
    if (!current.empty())
        items.push_back(current);
    return items;
}

/// Factor to SI (m/s, m, s, degrees); 0 when the units are not recognised.
double unitFactor(const std::string& units, GriddedField::Kind kind)
{
    std::string u = lower(units);
    u.erase(std::remove_if(u.begin(), u.end(), [](char c) { return c == '[' || c == ']'; }), u.end());
    while (!u.empty() && u.front() == ' ')
        u.erase(u.begin());
    if (kind == GriddedField::Kind::DirectionDeg) {
        if (u.rfind("deg", 0) == 0)
            return 1.0;
        if (u.rfind("rad", 0) == 0)
            return 180.0 / 3.14159265358979323846;
        return 0.0;
    }
    static const std::map<std::string, double> factors = {
        {"m/s", 1.0},   {"m s-1", 1.0},  {"m s**-1", 1.0},  {"m.s-1", 1.0},          {"meter second-1", 1.0},
        {"m", 1.0},     {"meters", 1.0}, {"metres", 1.0},   {"meter", 1.0},          {"cm/s", 0.01},
        {"cm s-1", 0.01}, {"cm", 0.01},  {"knots", 1852.0 / 3600.0}, {"kt", 1852.0 / 3600.0},
        {"kn", 1852.0 / 3600.0}, {"s", 1.0},      {"sec", 1.0},      {"second", 1.0},        {"seconds", 1.0}};
    const auto it = factors.find(u);
    return it == factors.end() ? 0.0 : it->second;
}

void requireRegularLatLon(GDALDataset& dataset, const std::string& path, const std::string& variable, double gt[6])
{
    if (dataset.GetGeoTransform(gt) != CE_None)
        throw InputError(path + ": variable " + variable +
                         " has no georeferenced grid; expected a regular latitude/longitude grid");
    if (gt[2] != 0.0 || gt[4] != 0.0)
        throw InputError(path + ": variable " + variable + " is on a rotated grid; expected a regular lat/lon grid");
    if (const OGRSpatialReference* srs = dataset.GetSpatialRef(); srs && srs->IsProjected())
        throw InputError(path + ": variable " + variable + " is on a projected grid (" +
                         std::string(srs->GetName() ? srs->GetName() : "unnamed") +
                         "); expected a regular latitude/longitude grid");
    const double latA = gt[3], latB = gt[3] + gt[5] * dataset.GetRasterYSize();
    const double width = std::abs(gt[1]) * dataset.GetRasterXSize();
    if (std::min(latA, latB) < -90.0 - std::abs(gt[5]) || std::max(latA, latB) > 90.0 + std::abs(gt[5]) ||
        width > 360.0 + std::abs(gt[1]) || gt[1] == 0.0 || gt[5] == 0.0)
        throw InputError(path + ": variable " + variable +
                         " has a grid that is not in degrees of latitude and longitude (geotransform " +
                         std::to_string(gt[0]) + ", " + std::to_string(gt[1]) + ", " + std::to_string(gt[3]) + ", " +
                         std::to_string(gt[5]) + "); expected a regular lat/lon grid");
}

std::uint64_t bigEndian(const unsigned char* p, int bytes)
{
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i)
        v = (v << 8) | p[i];
    return v;
}

} // namespace

ForecastFile::~ForecastFile() = default;
ForecastFile::ForecastFile(ForecastFile&&) noexcept = default;
ForecastFile& ForecastFile::operator=(ForecastFile&&) noexcept = default;

namespace {

/// Walks the GRIB messages of a file by their section lengths, reading
/// headers only, so that a large file costs a few reads per message.
/// `onSection5(message, templateNumber)` is called for each data
/// representation section of a GRIB2 message and may stop the walk by
/// returning false. `onMessage(message, offset, length)`, when given, is
/// called for each message found, with its byte span as its header states it.
/// Returns the number of messages found.
int walkGribMessages(const std::string& path, const std::function<bool(int, unsigned)>& onSection5,
                     const std::function<void(int, std::uint64_t, std::uint64_t)>& onMessage = {})
{
    std::ifstream in(path, std::ios::binary);
    auto readAt = [&](std::uint64_t offset, unsigned char* buffer, std::size_t size) {
        in.clear();
        in.seekg(static_cast<std::streamoff>(offset));
        in.read(reinterpret_cast<char*>(buffer), static_cast<std::streamsize>(size));
        return static_cast<std::size_t>(in.gcount()) == size;
    };
    constexpr std::uint64_t kMaxGapBetweenMessages = 1 << 20;
    std::uint64_t pos = 0;
    int message = 0;
    unsigned char indicator[16];
    while (readAt(pos, indicator, sizeof indicator)) {
        if (std::string_view(reinterpret_cast<const char*>(indicator), 4) != "GRIB") {
            // Some files pad or prefix messages; look a little further.
            std::uint64_t next = pos + 1;
            unsigned char byte[4];
            while (next < pos + kMaxGapBetweenMessages && readAt(next, byte, 4) &&
                   std::string_view(reinterpret_cast<const char*>(byte), 4) != "GRIB")
                ++next;
            if (next >= pos + kMaxGapBetweenMessages || !readAt(next, indicator, sizeof indicator))
                break;
            pos = next;
        }
        ++message;
        const unsigned edition = indicator[7];
        const std::uint64_t length = edition == 2 ? bigEndian(&indicator[8], 8) : bigEndian(&indicator[4], 3);
        if (onMessage)
            onMessage(message, pos, length);
        if (edition == 2) {
            std::uint64_t section = pos + 16;
            unsigned char header[11];
            while (section + 5 <= pos + length && readAt(section, header, 5)) {
                const std::uint64_t sectionLength = bigEndian(header, 4);
                if (header[0] == '7' && header[1] == '7' && header[2] == '7' && header[3] == '7')
                    break;
                if (header[4] == 5 && readAt(section, header, 11) &&
                    !onSection5(message, static_cast<unsigned>(bigEndian(&header[9], 2))))
                    return message;
                if (sectionLength < 5)
                    break;
                section += sectionLength;
            }
        }
        pos += std::max<std::uint64_t>(length, 8);
    }
    return message;
}

} // namespace

std::string gribPackingProblem(const std::string& path)
{
    // What GDAL 3.6's degrib decodes (g2clib templates 5.x).
    static const std::set<unsigned> decodable = {0, 1, 2, 3, 4, 40, 41, 50, 51, 61, 200, 40000, 40010};
    std::string problem;
    walkGribMessages(path, [&](int message, unsigned templateNumber) {
        if (decodable.count(templateNumber))
            return true;
        const std::string name = templateNumber == 42 ? " (CCSDS/AEC compression)" : "";
        problem = "GRIB2 message " + std::to_string(message) + " uses data representation template 5." +
                  std::to_string(templateNumber) + name + ", which GDAL " + GDALVersionInfo("RELEASE_NAME") +
                  " cannot decode; convert the file first, e.g. with ecCodes: grib_set -r -s "
                  "packingType=grid_simple IN.grib2 OUT.grib2";
        return false;
    });
    return problem;
}

namespace {

void requireRegularFile(const std::string& path)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw InputError(path + ": is a directory; expected a GRIB1, GRIB2 or NetCDF forecast file");
    if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
        throw InputError(path + ": is not a regular file (a device, FIFO or socket); expected a GRIB1, GRIB2 or "
                         "NetCDF forecast file");
    if (!std::filesystem::is_regular_file(path, ec))
        throw InputError(path + ": forecast file not found; expected a GRIB1, GRIB2 or NetCDF file");
}

} // namespace

ForecastFile ForecastFile::open(const std::string& path)
{
    requireRegularFile(path);
    if (readsThroughNetcdfOrHdf(path))
        requireReadableInAChildProcess(path);
    return openInThisProcess(path);
}

ForecastFile ForecastFile::openInThisProcess(const std::string& path)
{
    registerGdalOnce();
    requireRegularFile(path);
    ForecastFile file;
    file.path_ = path;
    file.datasets_ = std::make_unique<Datasets>();

    // GDAL's GRIB reader prints its complaint about unknown packings straight
    // to stderr and then only says it found no raster; find the reason first.
    if (std::ifstream probe(path, std::ios::binary); probe) {
        char magic[4] = {};
        if (probe.read(magic, 4) && std::string_view(magic, 4) == "GRIB") {
            if (const std::string reason = gribPackingProblem(path); !reason.empty())
                throw InputError(path + ": GDAL cannot read this file: " + reason +
                                 "; expected a GRIB1, GRIB2 or NetCDF forecast on a regular lat/lon grid");
        }
    }
    GdalErrorCapture errors;
    GDALDatasetUniquePtr main(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    if (!main) {
        std::string reason = gribPackingProblem(path);
        if (reason.empty())
            reason = errors.messages().empty() ? "GDAL recognises no raster format in it" : errors.messages();
        throw InputError(path + ": GDAL cannot read this file: " + reason +
                         "; expected a GRIB1, GRIB2 or NetCDF forecast on a regular lat/lon grid");
    }
    const std::string driver = main->GetDriver() ? main->GetDriver()->GetDescription() : "";
    char** subdatasets = main->GetMetadata("SUBDATASETS");
    if (driver == "netCDF" && subdatasets && *subdatasets) {
        for (int i = 1;; ++i) {
            const char* name = CSLFetchNameValue(subdatasets, ("SUBDATASET_" + std::to_string(i) + "_NAME").c_str());
            if (!name)
                break;
            GDALDatasetUniquePtr sub(GDALDataset::Open(name, GDAL_OF_RASTER | GDAL_OF_READONLY));
            if (sub)
                file.datasets_->list.push_back(std::move(sub));
        }
    } else {
        file.datasets_->list.push_back(std::move(main));
    }
    if (driver == "GRIB")
        file.scanGrib();
    else if (driver == "netCDF")
        file.scanNetcdf();
    else
        file.scanGenericRaster();
    if (file.variables_.empty())
        throw InputError(path + ": GDAL opened it (" + driver + ") but found no raster variables in it");
    return file;
}

namespace {

/// The numbers (from 1) of the GRIB messages of `path` that GDAL reads no
/// field from when given each message alone (/vsisubfile/): the ones its
/// reader skipped in the whole file. One GDAL open per message, so only
/// asked when the file has more messages than GDAL found fields.
std::vector<int> unreadableGribMessages(const std::string& path)
{
    std::vector<int> unreadable;
    GdalErrorCapture quiet;
    walkGribMessages(path, [](int, unsigned) { return true; },
                     [&](int message, std::uint64_t offset, std::uint64_t length) {
                         const std::string span = "/vsisubfile/" + std::to_string(offset) + "_" +
                                                  std::to_string(length) + "," + path;
                         GDALDatasetUniquePtr one(GDALDataset::Open(span.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
                         if (!one || one->GetRasterCount() == 0)
                             unreadable.push_back(message);
                     });
    return unreadable;
}

std::string numberList(const std::vector<int>& numbers)
{
    std::string list;
    for (std::size_t i = 0; i < numbers.size(); ++i)
        list += (i == 0 ? "" : i + 1 == numbers.size() ? " and " : ", ") + std::to_string(numbers[i]);
    return list;
}

} // namespace

void ForecastFile::scanGrib()
{
    GDALDataset& dataset = *datasets_->list.front();
    const int messages = walkGribMessages(path_, [](int, unsigned) { return true; });
    if (messages > dataset.GetRasterCount()) {
        const std::vector<int> skipped = unreadableGribMessages(path_);
        const std::string which =
            skipped.empty() ? std::to_string(messages - dataset.GetRasterCount()) + " of " + std::to_string(messages) +
                                  " GRIB messages are damaged and were skipped"
            : skipped.size() == 1 ? "GRIB message " + numberList(skipped) + " of " + std::to_string(messages) +
                                        " is damaged and was skipped"
                                  : "GRIB messages " + numberList(skipped) + " of " + std::to_string(messages) +
                                        " are damaged and were skipped";
        notes_.push_back(path_ + ": " + which + " (GDAL decoded " + std::to_string(dataset.GetRasterCount()) +
                         " fields); a missing time step is interpolated between its neighbours");
    }
    struct BandTime {
        ForecastVariable::Band band;
        std::optional<UtcSeconds> valid, reference;
    };
    std::map<std::string, ForecastVariable> byName;
    std::map<std::string, std::vector<BandTime>> bandsByName;
    std::vector<std::string> order;
    for (int b = 1; b <= dataset.GetRasterCount(); ++b) {
        GDALRasterBand& band = *dataset.GetRasterBand(b);
        const std::string element = metadata(band, "GRIB_ELEMENT");
        const std::string level = metadata(band, "GRIB_SHORT_NAME");
        const std::string name = element + "@" + level;
        if (!byName.count(name)) {
            ForecastVariable v;
            v.name = name;
            v.element = element;
            v.level = level;
            v.description = metadata(band, "GRIB_COMMENT");
            v.units = metadata(band, "GRIB_UNIT");
            v.fromGrib = true;
            if (v.units.empty()) {
                // GRIB1 bands carry the unit only in the comment: "... [m/s]".
                const auto open = v.description.rfind('[');
                const auto close = v.description.rfind(']');
                if (open != std::string::npos && close != std::string::npos && close > open)
                    v.units = v.description.substr(open + 1, close - open - 1);
            }
            byName.emplace(name, v);
            order.push_back(name);
        }
        bandsByName[name].push_back(
            {{0, b}, leadingInteger(metadata(band, "GRIB_VALID_TIME")), leadingInteger(metadata(band, "GRIB_REF_TIME"))});
    }
    for (const std::string& name : order) {
        ForecastVariable v = byName.at(name);
        std::vector<BandTime>& bands = bandsByName.at(name);
        const bool timed = std::all_of(bands.begin(), bands.end(), [](const BandTime& t) { return t.valid.has_value(); });
        if (!timed) {
            v.bands.push_back(bands.front().band);
        } else {
            std::stable_sort(bands.begin(), bands.end(), [](const BandTime& a, const BandTime& b) {
                return *a.valid != *b.valid ? *a.valid < *b.valid : a.reference.value_or(0) > b.reference.value_or(0);
            });
            for (const BandTime& t : bands) {
                if (!v.validTimes.empty() && v.validTimes.back() == *t.valid)
                    continue; // same valid time from an older run
                v.validTimes.push_back(*t.valid);
                v.bands.push_back(t.band);
                if (t.reference && (!v.referenceTime || *t.reference < *v.referenceTime))
                    v.referenceTime = t.reference;
            }
        }
        variables_.push_back(std::move(v));
    }
}

void ForecastFile::scanNetcdf()
{
    for (int d = 0; d < static_cast<int>(datasets_->list.size()); ++d) {
        GDALDataset& dataset = *datasets_->list[static_cast<std::size_t>(d)];
        if (dataset.GetRasterCount() < 1)
            continue;
        GDALRasterBand& first = *dataset.GetRasterBand(1);
        ForecastVariable v;
        v.element = metadata(first, "NETCDF_VARNAME");
        if (v.element.empty())
            continue;
        v.name = v.element;
        v.standardName = metadata(dataset, v.element + "#standard_name");
        v.description = metadata(dataset, v.element + "#long_name");
        v.units = metadata(dataset, v.element + "#units");

        // Which extra dimension is time, and what to fix the others to.
        std::string timeDim;
        std::optional<CfTimeUnits> timeUnits;
        std::vector<std::string> otherDims;
        for (const std::string& dim : braceList(metadata(dataset, "NETCDF_DIM_EXTRA"))) {
            if (auto units = parseCfTimeUnits(metadata(dataset, dim + "#units")); units && timeDim.empty()) {
                timeDim = dim;
                timeUnits = units;
            } else {
                otherDims.push_back(dim);
            }
        }
        std::map<std::string, std::string> chosen;
        for (const std::string& dim : otherDims) {
            const bool height = lower(dim).find("height") != std::string::npos;
            std::string best;
            double bestScore = 1e300;
            for (int b = 1; b <= dataset.GetRasterCount(); ++b) {
                const std::string text = metadata(*dataset.GetRasterBand(b), "NETCDF_DIM_" + dim);
                const double value = std::atof(text.c_str());
                const double score = height ? std::abs(value - 10.0) : std::abs(value);
                if (!text.empty() && score < bestScore) {
                    bestScore = score;
                    best = text;
                }
            }
            chosen[dim] = best;
            v.level += (v.level.empty() ? "" : ",") + dim + "=" + best;
        }
        std::vector<std::pair<UtcSeconds, int>> timedBands;
        for (int b = 1; b <= dataset.GetRasterCount(); ++b) {
            GDALRasterBand& band = *dataset.GetRasterBand(b);
            bool matches = true;
            for (const auto& [dim, value] : chosen)
                matches = matches && metadata(band, "NETCDF_DIM_" + dim) == value;
            if (!matches)
                continue;
            if (timeUnits) {
                const double value = std::atof(metadata(band, "NETCDF_DIM_" + timeDim).c_str());
                timedBands.emplace_back(timeUnits->epoch + static_cast<UtcSeconds>(std::llround(value * timeUnits->unit_s)), b);
            } else {
                v.bands.push_back({d, b});
                break; // no time axis: the first band holds for all times
            }
        }
        std::sort(timedBands.begin(), timedBands.end());
        for (const auto& [time, b] : timedBands) {
            if (!v.validTimes.empty() && v.validTimes.back() == time)
                continue;
            v.validTimes.push_back(time);
            v.bands.push_back({d, b});
        }
        if (!v.bands.empty())
            variables_.push_back(std::move(v));
    }
}

void ForecastFile::scanGenericRaster()
{
    GDALDataset& dataset = *datasets_->list.front();
    for (int b = 1; b <= dataset.GetRasterCount(); ++b) {
        GDALRasterBand& band = *dataset.GetRasterBand(b);
        ForecastVariable v;
        const char* description = band.GetDescription();
        v.element = description && *description ? description : "band" + std::to_string(b);
        v.name = v.element;
        v.units = band.GetUnitType() ? band.GetUnitType() : "";
        v.bands.push_back({0, b});
        variables_.push_back(std::move(v));
    }
}

const ForecastVariable* ForecastFile::find(const std::string& name) const
{
    for (const ForecastVariable& v : variables_)
        if (v.name == name)
            return &v;
    for (const ForecastVariable& v : variables_)
        if (v.element == name)
            return &v;
    const std::string wanted = lower(name);
    for (const ForecastVariable& v : variables_)
        if (lower(v.name) == wanted || lower(v.element) == wanted)
            return &v;
    return nullptr;
}

std::string ForecastFile::variableList() const
{
    std::string list;
    for (const ForecastVariable& v : variables_) {
        if (!list.empty())
            list += ", ";
        list += v.name;
        std::string detail = !v.standardName.empty() ? v.standardName : v.description;
        // GRIB comments already end in "[unit]"; GRIB_UNIT repeats it in brackets.
        const std::string bracketed = !v.units.empty() && v.units.front() == '[' ? v.units : "[" + v.units + "]";
        if (!v.units.empty() && detail.find(bracketed) == std::string::npos) {
            if (!detail.empty())
                detail += " ";
            detail += bracketed;
        }
        const std::size_t steps = std::max<std::size_t>(1, v.validTimes.size());
        list += " (" + detail + (detail.empty() ? "" : ", ") + std::to_string(steps) + (steps == 1 ? " step)" : " steps)");
    }
    return list;
}

GriddedField ForecastFile::read(const ForecastVariable& variable, GriddedField::Kind kind, std::string* unitNote) const
{
    GDALDataset& dataset = *datasets_->list.at(static_cast<std::size_t>(variable.bands.front().dataset));
    double gt[6];
    requireRegularLatLon(dataset, path_, variable.name, gt);
    const int nx = dataset.GetRasterXSize();
    const int ny = dataset.GetRasterYSize();
    const bool flipColumns = gt[1] < 0.0;
    const double dx = std::abs(gt[1]);
    GridAxis lon{flipColumns ? gt[0] + gt[1] * nx + dx / 2.0 : gt[0] + dx / 2.0, dx, nx};
    GridAxis lat{gt[3] + gt[5] / 2.0, gt[5], ny};

    double factor = unitFactor(variable.units, kind);
    if (factor == 0.0) {
        if (unitNote)
            *unitNote = path_ + ": units '" + variable.units + "' of " + variable.name + " not recognised; taken as " +
                        (kind == GriddedField::Kind::DirectionDeg ? "degrees" : "SI (m/s, m or s)");
        factor = 1.0;
    }

    const std::size_t cells = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
    std::vector<float> values;
    values.reserve(cells * variable.bands.size());
    std::vector<double> raw(cells);
    GdalErrorCapture errors;
    for (const ForecastVariable::Band& ref : variable.bands) {
        GDALRasterBand* band = dataset.GetRasterBand(ref.band);
        if (!band || band->RasterIO(GF_Read, 0, 0, nx, ny, raw.data(), nx, ny, GDT_Float64, 0, 0) != CE_None)
            throw InputError(path_ + ": cannot read band " + std::to_string(ref.band) + " of " + variable.name + " (" +
                             errors.messages() + "): the file is damaged or cut short there; expected every " +
                             (variable.fromGrib ? "GRIB message" : "variable") + " whole");
        int hasNoData = 0, hasScale = 0, hasOffset = 0;
        const double noData = band->GetNoDataValue(&hasNoData);
        double scale = band->GetScale(&hasScale);
        double offset = band->GetOffset(&hasOffset);
        if (!hasScale)
            scale = 1.0;
        if (!hasOffset)
            offset = 0.0;
        for (int r = 0; r < ny; ++r) {
            for (int c = 0; c < nx; ++c) {
                const double v = raw[static_cast<std::size_t>(r) * nx + (flipColumns ? nx - 1 - c : c)];
                const bool missing = std::isnan(v) || (hasNoData && v == noData);
                values.push_back(missing ? std::numeric_limits<float>::quiet_NaN()
                                         : static_cast<float>((v * scale + offset) * factor));
            }
        }
    }
    std::vector<UtcSeconds> times = variable.validTimes;
    if (times.empty())
        times.push_back(0);
    return GriddedField(path_ + ":" + variable.name, kind, lon, lat, std::move(times), std::move(values));
}

} // namespace passage::core

#include "support/SyntheticForecast.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace passage::test {
namespace {

/// GDAL 3.6 has no GDALDataset::Close(); a write error shows up as the last
/// error once GDALClose has flushed the file.
void closeChecked(GDALDataset* out, const std::string& path)
{
    if (!out)
        throw std::runtime_error("cannot write " + path + ": " + CPLGetLastErrorMsg());
    CPLErrorReset();
    GDALClose(out);
    if (CPLGetLastErrorType() == CE_Failure || CPLGetLastErrorType() == CE_Fatal)
        throw std::runtime_error("cannot write " + path + ": " + CPLGetLastErrorMsg());
}

GDALDatasetUniquePtr memoryDataset(const SyntheticGrid& grid, int bands, GDALDataType type)
{
    GDALAllRegister();
    GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
    GDALDatasetUniquePtr ds(mem->Create("", grid.nx, grid.ny, bands, type, nullptr));
    double gt[6] = {grid.lon0_deg - grid.dlon_deg / 2.0, grid.dlon_deg, 0.0,
                    grid.lat0_deg - grid.dlat_deg / 2.0, 0.0, grid.dlat_deg};
    ds->SetGeoTransform(gt);
    OGRSpatialReference wgs84;
    wgs84.importFromEPSG(4326);
    ds->SetSpatialRef(&wgs84);
    return ds;
}

void fillBand(GDALRasterBand& band, const SyntheticGrid& grid, int step, const FieldFunction& value, double scale,
              double offset, bool integer)
{
    std::vector<double> values(static_cast<std::size_t>(grid.nx) * grid.ny);
    for (int r = 0; r < grid.ny; ++r)
        for (int c = 0; c < grid.nx; ++c) {
            const double v = value(grid.lon(c), grid.lat(r), step);
            double stored = std::isnan(v) ? -32768.0 : (v - offset) / scale;
            if (integer && !std::isnan(v))
                stored = std::round(stored);
            values[static_cast<std::size_t>(r) * grid.nx + c] = stored;
        }
    if (band.RasterIO(GF_Write, 0, 0, grid.nx, grid.ny, values.data(), grid.nx, grid.ny, GDT_Float64, 0, 0) != CE_None)
        throw std::runtime_error("cannot write synthetic band");
}

} // namespace

void writeNetcdf(const std::string& path, const SyntheticGrid& grid, const std::vector<double>& hours,
                 const std::string& timeEpoch, const NetcdfVariable& variable)
{
    const bool packed = variable.scale != 1.0 || variable.offset != 0.0;
    const int steps = static_cast<int>(hours.size());
    GDALDatasetUniquePtr ds = memoryDataset(grid, steps, packed ? GDT_Int16 : GDT_Float32);
    std::string values = "{";
    for (int i = 0; i < steps; ++i) {
        if (i > 0)
            values += ",";
        values += std::to_string(hours[static_cast<std::size_t>(i)]);
    }
    values += "}";
    std::string definition = "{";
    definition += std::to_string(steps);
    definition += ",6}"; // 6 = NC_DOUBLE
    ds->SetMetadataItem("NETCDF_DIM_EXTRA", "{time}");
    ds->SetMetadataItem("NETCDF_DIM_time_DEF", definition.c_str());
    ds->SetMetadataItem("NETCDF_DIM_time_VALUES", values.c_str());
    ds->SetMetadataItem("time#units", ("hours since " + timeEpoch).c_str());
    ds->SetMetadataItem("time#standard_name", "time");
    for (int i = 0; i < steps; ++i) {
        GDALRasterBand& band = *ds->GetRasterBand(i + 1);
        fillBand(band, grid, i, variable.value, variable.scale, variable.offset, packed);
        band.SetMetadataItem("NETCDF_VARNAME", variable.name.c_str());
        if (!variable.standardName.empty())
            band.SetMetadataItem("standard_name", variable.standardName.c_str());
        band.SetMetadataItem("units", variable.units.c_str());
        band.SetMetadataItem("NETCDF_DIM_time", std::to_string(hours[static_cast<std::size_t>(i)]).c_str());
        if (packed) {
            band.SetScale(variable.scale);
            band.SetOffset(variable.offset);
            band.SetNoDataValue(-32768.0);
        }
    }
    GDALDriver* netcdf = GetGDALDriverManager()->GetDriverByName("netCDF");
    closeChecked(netcdf->CreateCopy(path.c_str(), ds.get(), FALSE, nullptr, nullptr, nullptr), path);
}

void writeGrib2(const std::string& path, const SyntheticGrid& grid, int discipline, const std::string& refTime,
                const std::vector<GribField>& fields, const FieldFunction& value)
{
    GDALDatasetUniquePtr ds = memoryDataset(grid, static_cast<int>(fields.size()), GDT_Float32);
    std::vector<std::string> options = {
        "DISCIPLINE=" + std::to_string(discipline),
        "IDS=CENTER=7 SUBCENTER=0 MASTER_TABLE=2 SIGNF_REF_TIME=1 REF_TIME=" + refTime + " PROD_STATUS=0 TYPE=1",
        "PDS_PDTN=0", "DATA_ENCODING=IEEE_FLOATING_POINT",
        // GDAL 3.6 takes parameter 3 of category 0 for a temperature whatever
        // the discipline, so HTSGW (discipline 10) came back 273.15 m higher:
        // the values are already in the GRIB unit, convert nothing.
        "INPUT_UNIT=K"};
    for (std::size_t i = 0; i < fields.size(); ++i) {
        const GribField& f = fields[i];
        fillBand(*ds->GetRasterBand(static_cast<int>(i) + 1), grid, static_cast<int>(i), value, 1.0, 0.0, false);
        // Template 4.0: category, parameter, process 2, background 0, analysis
        // 96, hours cut-off 0, minutes 0, time unit 1 (hour), forecast time,
        // first surface type, scale 0, value, second surface 255, 0, 0.
        options.push_back("BAND_" + std::to_string(i + 1) + "_PDS_TEMPLATE_ASSEMBLED_VALUES=" +
                          std::to_string(f.category) + " " + std::to_string(f.parameter) + " 2 0 96 0 0 1 " +
                          std::to_string(f.forecastHours) + " " + std::to_string(f.levelType) + " 0 " +
                          std::to_string(f.levelValue) + " 255 0 0");
    }
    std::vector<const char*> raw;
    for (const std::string& o : options)
        raw.push_back(o.c_str());
    raw.push_back(nullptr);
    GDALDriver* grib = GetGDALDriverManager()->GetDriverByName("GRIB");
    closeChecked(grib->CreateCopy(path.c_str(), ds.get(), FALSE, const_cast<char**>(raw.data()), nullptr, nullptr),
                 path);
}

std::string scratchDirectory(const std::string& testName)
{
    const std::filesystem::path dir = std::filesystem::path(PASSAGE_BINARY_DIR) / "test_scratch" / "environment_data" / testName;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

std::vector<std::string> writeWesterly(const std::string& dir, const SyntheticGrid& grid, double hours_h,
                                       const std::function<double(double lat_deg, double t_h)>& speed)
{
    std::vector<double> hours;
    for (double h = 0.0; h <= hours_h + 1e-9; h += 3.0)
        hours.push_back(h);
    writeNetcdf(dir + "/u10.nc", grid, hours, "2026-06-01T00:00:00",
                {"u10", "eastward_wind", "m s-1",
                 [&](double, double lat, int step) { return speed(lat, hours[static_cast<size_t>(step)]); }});
    writeNetcdf(dir + "/v10.nc", grid, hours, "2026-06-01T00:00:00",
                {"v10", "northward_wind", "m s-1", [](double, double, int) { return 0.0; }});
    return {dir + "/u10.nc", dir + "/v10.nc"};
}

std::vector<std::string> writeTurningWind(const std::string& dir, const SyntheticGrid& grid)
{
    const std::vector<double> hours = {0.0, 3.0, 6.0};
    const double u[3] = {10.0, -10.0, -10.0};
    writeNetcdf(dir + "/u10.nc", grid, hours, "2026-06-01T00:00:00",
                {"u10", "eastward_wind", "m s-1", [&](double, double, int step) { return u[step]; }});
    writeNetcdf(dir + "/v10.nc", grid, hours, "2026-06-01T00:00:00",
                {"v10", "northward_wind", "m s-1", [](double, double, int) { return 2.0; }});
    return {dir + "/u10.nc", dir + "/v10.nc"};
}

std::vector<std::string> writeMovingGale(const std::string& dir)
{
    return writeWesterly(dir, SyntheticGrid{-170.0, 1.0, 31, 40.0, -1.0, 21}, 72.0, [](double lat, double t_h) {
        return std::fabs(lat - (22.0 + 0.5 * t_h)) < 2.0 ? 17.0 : 3.0 + 0.02 * t_h;
    });
}

} // namespace passage::test

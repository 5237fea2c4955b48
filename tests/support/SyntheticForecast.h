#pragma once

#include <functional>
#include <string>
#include <vector>

namespace passage::test {

/// A regular grid of cell centres for files the tests write themselves.
struct SyntheticGrid {
    double lon0_deg, dlon_deg;
    int nx;
    double lat0_deg, dlat_deg; ///< dlat < 0: north-up rows, as GDAL writes them
    int ny;
    double lon(int column) const { return lon0_deg + column * dlon_deg; }
    double lat(int row) const { return lat0_deg + row * dlat_deg; }
};

/// value(lon_deg, lat_deg, step)
using FieldFunction = std::function<double(double, double, int)>;

/// One variable of a CF NetCDF file with a time axis "hours since <epoch>",
/// written through GDAL's netCDF driver (NETCDF_DIM_EXTRA metadata). With
/// scale != 1 the values are stored as Int16 with scale_factor/add_offset and
/// _FillValue -32768 (NaN from `value` becomes the fill).
struct NetcdfVariable {
    std::string name;
    std::string standardName;
    std::string units;
    FieldFunction value;
    double scale = 1.0;
    double offset = 0.0;
};
void writeNetcdf(const std::string& path, const SyntheticGrid& grid, const std::vector<double>& hours,
                 const std::string& timeEpoch, const NetcdfVariable& variable);

/// One GRIB2 field (product template 4.0) per band, written through GDAL's
/// GRIB driver with IEEE float packing so the values read back exactly;
/// values are in the GRIB unit of the parameter (no °C → K conversion).
struct GribField {
    int category;      ///< e.g. 2 (momentum) for UGRD
    int parameter;     ///< e.g. 2 UGRD, 3 VGRD
    int forecastHours;
    int levelType;     ///< 103 height above ground, 1 surface
    int levelValue;    ///< 10 for 10 m
};
void writeGrib2(const std::string& path, const SyntheticGrid& grid, int discipline, const std::string& refTime,
                const std::vector<GribField>& fields, const FieldFunction& value);

/// A westerly wind (u10 = speed(lat_deg, t_h), v10 = 0) every 3 h for
/// `hours_h` hours from 2026-06-01T00Z, written to DIR/u10.nc and DIR/v10.nc;
/// returns the two paths.
std::vector<std::string> writeWesterly(const std::string& dir, const SyntheticGrid& grid, double hours_h,
                                       const std::function<double(double lat_deg, double t_h)>& speed);

/// A wind that backs from a westerly of 10 m/s to an easterly of 10 m/s in
/// 3 h, with a steady 2 m/s from the south (u = 10 − 20·t/3 h, v = 2), then
/// holds for 3 h more: steps at 0, 3 and 6 h from 2026-06-01T00Z, everywhere
/// on `grid`. Half-way through the turn it is a calm of 2 m/s from due
/// south; at either step 10.2 m/s. Written to DIR/u10.nc and DIR/v10.nc;
/// returns the two paths.
std::vector<std::string> writeTurningWind(const std::string& dir, const SyntheticGrid& grid);

/// The moving gale of the forecast tests, as writeWesterly on 20N..40N,
/// 170W..140W every 1° for 72 h: a band 4° of latitude wide blowing 17 m/s,
/// its centre at 22N at 00Z moving north at 0.5°/h (over 30N from 12 to
/// 20 h), and outside it a breeze of 3 m/s freshening by 0.02 m/s an hour.
std::vector<std::string> writeMovingGale(const std::string& dir);

/// A fresh directory under the build tree for one test's files.
std::string scratchDirectory(const std::string& testName);

} // namespace passage::test

#pragma once

#include "environment/GriddedField.h"
#include "util/UtcTime.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace passage::core {

/// One variable of a forecast file as GDAL presents it.
struct ForecastVariable {
    /// What a voyage file can call it: "UGRD@10-HTGL" for GRIB (element @
    /// GDAL short name of the level), the variable name for NetCDF, the band
    /// description for other rasters.
    std::string name;
    std::string element;      ///< GRIB_ELEMENT, or the NetCDF variable name
    std::string level;        ///< GRIB_SHORT_NAME ("10-HTGL", "1-SFC"), or the NetCDF level picked ("depth=0.494")
    std::string standardName; ///< CF standard_name, empty when none
    std::string description;  ///< GRIB_COMMENT or CF long_name
    std::string units;        ///< as the file states them
    bool fromGrib = false;
    std::vector<UtcSeconds> validTimes;       ///< ascending; empty when the file gives no time
    std::optional<UtcSeconds> referenceTime;  ///< earliest GRIB_REF_TIME of its bands

    struct Band {
        int dataset = 0; ///< index into the file's (sub)datasets
        int band = 1;    ///< GDAL band number
    };
    std::vector<Band> bands; ///< one per valid time (or exactly one)
};

/// A forecast file opened through GDAL (GRIB1, GRIB2, NetCDF, or any raster
/// on a regular lat/lon grid), listing its variables and reading one as a
/// GriddedField.
///
/// GRIB: each band is one field; bands are grouped by GRIB_ELEMENT and
/// GRIB_SHORT_NAME, and ordered by GRIB_VALID_TIME, so U and V packed in one
/// message (NCEP) and files that code every step as its own reference time
/// (MET Norway) come out the same. Two bands of a variable valid at the same
/// time: the one with the later reference time (the newer forecast) is kept.
/// GDAL's shift of 0..360 grids to -180..180 is harmless here: GriddedField
/// takes any longitude origin.
///
/// NetCDF: each subdataset is a variable; its time axis is the extra
/// dimension whose units read "<unit> since <date>" (NETCDF_DIM_<dim>); other
/// extra dimensions are fixed to 10 (height above ground, where present) or
/// to the value nearest 0 (depth: the surface).
///
/// Values: GDAL's scale and offset are applied and its NoData value (9999 in
/// GRIB, _FillValue in NetCDF) becomes NaN.
///
/// Errors are InputError naming the file: not found, not readable by this
/// GDAL (with the GRIB2 packing template when that is the reason), not on a
/// regular lat/lon grid; and, for NetCDF and HDF files, "the NetCDF/HDF5
/// library crashed reading it" when it did so in the probe process
/// (ForecastProbe.h).
class ForecastFile {
public:
    /// NetCDF/HDF files are first read once by passage-forecast-probe, in a
    /// process of its own, so that a file that crashes libhdf5 is an
    /// InputError here rather than the death of this process.
    static ForecastFile open(const std::string& path);
    /// The same without the probe: for the probe itself, and for callers that
    /// accept a crash on a damaged file.
    static ForecastFile openInThisProcess(const std::string& path);
    ~ForecastFile();
    ForecastFile(ForecastFile&&) noexcept;
    ForecastFile& operator=(ForecastFile&&) noexcept;

    const std::string& path() const { return path_; }
    const std::vector<ForecastVariable>& variables() const { return variables_; }

    /// By full name ("UGRD@10-HTGL"), then by element/variable name alone
    /// (first level listed), then the same ignoring case. nullptr if absent.
    const ForecastVariable* find(const std::string& name) const;

    /// Reads every time step of a variable; directions in degrees, speeds in
    /// m/s (cm/s and knots are converted; units not recognised are taken as
    /// given and reported through `unitNote`).
    GriddedField read(const ForecastVariable& variable, GriddedField::Kind kind, std::string* unitNote = nullptr) const;

    /// "UGRD@10-HTGL (u-component of wind [m/s], 1 step), ..." for messages.
    std::string variableList() const;

    /// What the plan's notes should say about the file: damaged GRIB
    /// messages GDAL skipped.
    const std::vector<std::string>& notes() const { return notes_; }

private:
    ForecastFile() = default;
    void scanGrib();
    void scanNetcdf();
    void scanGenericRaster();

    std::string path_;
    struct Datasets;
    std::unique_ptr<Datasets> datasets_;
    std::vector<ForecastVariable> variables_;
    std::vector<std::string> notes_;
};

/// Why GDAL cannot decode a GRIB2 file, found by reading the data
/// representation template numbers (section 5) of its messages: a sentence
/// naming the first template GDAL 3.6 does not decode (e.g. 5.42, CCSDS), or
/// empty when none is found.
std::string gribPackingProblem(const std::string& path);

} // namespace passage::core

#include "environment/ForecastRole.h"

#include "environment/ForecastFile.h"

#include <algorithm>
#include <cctype>
#include <initializer_list>

namespace passage::core {
namespace {

bool isOneOf(const std::string& value, std::initializer_list<const char*> names)
{
    return std::any_of(names.begin(), names.end(), [&](const char* n) { return value == n; });
}

std::string lower(std::string s)
{
    for (char& c : s)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

int windMatch(const ForecastVariable& v, const char* gribElement, const char* ecmwfElement, const char* cfName,
              const char* era5Name, const char* longNamePrefix)
{
    if (v.fromGrib && v.element == gribElement) {
        if (v.level == "10-HTGL")
            return 1;
        if (v.level == "1-SFC" || v.level == "0-SFC")
            return 2;
        return 0;
    }
    if (v.element == ecmwfElement || v.standardName == cfName || v.element == era5Name)
        return 1;
    if (lower(v.description).rfind(longNamePrefix, 0) == 0)
        return 2;
    return 0;
}

int currentMatch(const ForecastVariable& v, const char* total, const char* copernicus, const char* grib,
                 const char* cfName)
{
    if (v.element == total)
        return 1;
    if (v.element == copernicus || v.element == grib || v.standardName == cfName ||
        v.standardName == std::string("surface_") + cfName)
        return 2;
    return 0;
}

} // namespace

std::string_view roleKey(ForecastRole role)
{
    switch (role) {
    case ForecastRole::WindU: return "wind_u";
    case ForecastRole::WindV: return "wind_v";
    case ForecastRole::WaveHeight: return "wave_height";
    case ForecastRole::WaveDirection: return "wave_direction";
    case ForecastRole::CurrentU: return "current_u";
    case ForecastRole::CurrentV: return "current_v";
    case ForecastRole::WavePeriod: return "wave_period";
    }
    return "";
}

std::optional<ForecastRole> roleFromKey(std::string_view key)
{
    for (ForecastRole role : kAllForecastRoles)
        if (roleKey(role) == key)
            return role;
    return std::nullopt;
}

std::string allRoleKeys()
{
    std::string keys;
    for (ForecastRole role : kAllForecastRoles) {
        if (!keys.empty())
            keys += ", ";
        keys += roleKey(role);
    }
    return keys;
}

GriddedField::Kind roleFieldKind(ForecastRole role)
{
    return role == ForecastRole::WaveDirection ? GriddedField::Kind::DirectionDeg : GriddedField::Kind::Scalar;
}

int roleMatch(const ForecastVariable& v, ForecastRole role)
{
    switch (role) {
    case ForecastRole::WindU:
        return windMatch(v, "UGRD", "10U", "eastward_wind", "u10", "u-component of wind");
    case ForecastRole::WindV:
        return windMatch(v, "VGRD", "10V", "northward_wind", "v10", "v-component of wind");
    case ForecastRole::WaveHeight:
        if (isOneOf(v.element, {"HTSGW", "SWH", "VHM0", "swh"}) ||
            v.standardName == "sea_surface_wave_significant_height")
            return 1;
        return 0;
    case ForecastRole::WaveDirection:
        if (isOneOf(v.element, {"WWSDIR", "MWD", "MWDIR", "VMDR", "mwd"}) ||
            v.standardName == "sea_surface_wave_from_direction")
            return 1;
        if (isOneOf(v.element, {"DIRPW", "VPED"}) ||
            v.standardName == "sea_surface_wave_from_direction_at_variance_spectral_density_maximum")
            return 2;
        if (v.element == "WVDIR")
            return 3;
        if (v.element == "SWDIR" && (v.level.rfind("1-", 0) == 0 || !v.fromGrib))
            return 4;
        return 0;
    case ForecastRole::CurrentU:
        return currentMatch(v, "utotal", "uo", "UOGRD", "eastward_sea_water_velocity");
    case ForecastRole::CurrentV:
        return currentMatch(v, "vtotal", "vo", "VOGRD", "northward_sea_water_velocity");
    case ForecastRole::WavePeriod:
        // Only reported, never used for speed loss (Kwon's method takes BN),
        // so the ranking is about what a reader expects "the period" to
        // mean: the mean period of the whole sea before its peak or a part.
        if (isOneOf(v.element, {"PERPW", "MWP", "mwp", "VTM10"}) ||
            isOneOf(v.standardName, {"sea_surface_wave_mean_period",
                                     "sea_surface_wave_mean_period_from_variance_spectral_density_inverse_frequency_moment"}))
            return 1;
        if (isOneOf(v.element, {"MWSPER", "VTM02"}) ||
            v.standardName == "sea_surface_wave_mean_period_from_variance_spectral_density_second_frequency_moment")
            return 2;
        if (isOneOf(v.element, {"PWPER", "VTPK", "pp1d", "PP1D"}) ||
            v.standardName == "sea_surface_wave_period_at_variance_spectral_density_maximum")
            return 3;
        if (v.element == "WVPER")
            return 4;
        return 0;
    }
    return 0;
}

} // namespace passage::core

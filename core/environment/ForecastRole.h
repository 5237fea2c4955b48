#pragma once

#include "environment/GriddedField.h"

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace passage::core {

struct ForecastVariable;

/// What a forecast variable is used for.
/// The values are indices into per-role arrays (kForecastRoleCount of them).
enum class ForecastRole { WindU, WindV, WaveHeight, WaveDirection, CurrentU, CurrentV, WavePeriod };

inline constexpr std::array<ForecastRole, 7> kAllForecastRoles = {
    ForecastRole::WindU,    ForecastRole::WindV,    ForecastRole::WaveHeight, ForecastRole::WaveDirection,
    ForecastRole::CurrentU, ForecastRole::CurrentV, ForecastRole::WavePeriod};
inline constexpr std::size_t kForecastRoleCount = kAllForecastRoles.size();

/// The voyage-file key of a role: "wind_u", "wind_v", "wave_height",
/// "wave_direction", "current_u", "current_v", "wave_period".
std::string_view roleKey(ForecastRole role);
std::optional<ForecastRole> roleFromKey(std::string_view key);
/// "wind_u, wind_v, ..." for error messages.
std::string allRoleKeys();

/// How well a variable fits a role without configuration: 0 = not that role,
/// 1 = the best match, higher = a weaker match used only when nothing better
/// is there. The rules (names are GRIB_ELEMENT or NetCDF variable names):
/// - wind: GRIB UGRD/VGRD at 10-HTGL (1), at the surface as wave models
///   write it, 1-SFC/0-SFC (2); ECMWF 10U/10V (1); CF eastward_wind /
///   northward_wind (1); ERA5 u10/v10 (1); NetCDF "u-component of wind" (2).
/// - wave height: HTSGW, SWH, Copernicus VHM0, ERA5 swh, CF
///   sea_surface_wave_significant_height (1).
/// - wave direction (from): mean direction first, WWSDIR/MWD, VMDR, ERA5 mwd,
///   CF sea_surface_wave_from_direction (1); primary DIRPW (2); peak VPED (2);
///   wind-sea WVDIR (3); first swell partition SWDIR (4).
/// - current: Copernicus utotal/vtotal (1); uo/vo, UOGRD/VOGRD, CF
///   eastward/northward_sea_water_velocity (2).
/// - wave period (seconds): a mean period of the whole sea first, GRIB
///   PERPW (primary wave mean period), ECMWF MWP, ERA5 mwp, Copernicus VTM10,
///   CF sea_surface_wave_mean_period and its
///   ..._from_variance_spectral_density_inverse_frequency_moment form (1);
///   GRIB MWSPER (wind waves and swell combined), Copernicus VTM02, CF
///   ..._from_variance_spectral_density_second_frequency_moment (2); the peak
///   period, GRIB PWPER, Copernicus VTPK, ERA5 pp1d, CF
///   sea_surface_wave_period_at_variance_spectral_density_maximum (3); the
///   wind-sea mean period WVPER (4). Swell partitions (SWPER) are not used.
int roleMatch(const ForecastVariable& variable, ForecastRole role);

/// Directions are read as DirectionDeg fields, everything else as Scalar.
GriddedField::Kind roleFieldKind(ForecastRole role);

} // namespace passage::core

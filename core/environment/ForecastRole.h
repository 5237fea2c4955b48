#pragma once

#include "environment/ForecastFile.h"

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace passage::core {

/// What a forecast variable is used for.
enum class ForecastRole { WindU, WindV, WaveHeight, WaveDirection, CurrentU, CurrentV };

inline constexpr std::array<ForecastRole, 6> kAllForecastRoles = {
    ForecastRole::WindU,    ForecastRole::WindV,    ForecastRole::WaveHeight,
    ForecastRole::WaveDirection, ForecastRole::CurrentU, ForecastRole::CurrentV};

/// The voyage-file key of a role: "wind_u", "wind_v", "wave_height",
/// "wave_direction", "current_u", "current_v".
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
int roleMatch(const ForecastVariable& variable, ForecastRole role);

/// Directions are read as DirectionDeg fields, everything else as Scalar.
GriddedField::Kind roleFieldKind(ForecastRole role);

} // namespace passage::core

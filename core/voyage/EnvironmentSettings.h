#pragma once

#include "environment/ForecastRole.h"
#include "environment/GriddedEnvironment.h"
#include "sailing/SailingSettings.h"

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace passage::core {

enum class AngleUnit { Degrees, Radians };

/// The paper's analytic field (source "paper"): Beaufort number and weather
/// direction by its formula, a gyre current. Keys: bn_angle_unit,
/// current_speed_mps, gyre {centre_lat, centre_lon, semi_axis_lon_deg, semi_axis_lat_deg}.
struct PaperFieldSettings {
    AngleUnit bnAngleUnit = AngleUnit::Radians;
    double currentSpeed_mps = 0.2;
    double gyreCentreLat_deg = 40.0;
    double gyreCentreLon_deg = 180.0;
    double gyreSemiAxisLon_deg = 40.0;
    double gyreSemiAxisLat_deg = 15.0;
};

/// Calm water, no current (source "calm"): no keys of its own.
struct CalmSettings {};

/// Forecast files (source "files"). Keys: files, variables, bn_from,
/// beaufort_scale, outside_forecast ("error", the default, or "hold").
struct ForecastFilesSettings {
    /// As the voyage file writes them: relative names are relative to the
    /// voyage file's folder (Voyage::baseDirectory).
    std::vector<std::string> files;
    std::map<ForecastRole, std::string> variables;
    BeaufortSource bnFrom = BeaufortSource::Auto;
    BeaufortScale beaufortScale = BeaufortScale::Band;
    OutsideForecast outsideForecast = OutsideForecast::Error;
};

/// "auto", "wind" or "waves", as the voyage file writes bn_from.
std::string_view beaufortSourceName(BeaufortSource source);
std::optional<BeaufortSource> beaufortSourceFromName(std::string_view name);

/// One of the three environments, each with only its own keys.
using EnvironmentSource = std::variant<PaperFieldSettings, CalmSettings, ForecastFilesSettings>;

/// The voyage file's "environment": the chosen field and what all fields share.
struct EnvironmentSettings {
    EnvironmentSource field = PaperFieldSettings{};
    /// "sampling": "distance" (the default) or "stage" (the paper preset).
    SeaReading sampling = SeaReading::Distance;
    /// "sample_spacing_nm" and "samples_per_leg" (the least pieces a leg is
    /// cut into): read with "distance" only.
    double sampleSpacing_nm = SeaSampling{}.spacing_nm;
    int samplesPerLeg = 1;

    SeaSampling seaSampling() const { return {sampling, sampleSpacing_nm, samplesPerLeg}; }

    /// "paper", "calm" or "files": the value of "source".
    std::string_view sourceName() const;
    const PaperFieldSettings* paper() const { return std::get_if<PaperFieldSettings>(&field); }
    const ForecastFilesSettings* files() const { return std::get_if<ForecastFilesSettings>(&field); }
    bool isCalm() const { return std::holds_alternative<CalmSettings>(field); }
};

} // namespace passage::core

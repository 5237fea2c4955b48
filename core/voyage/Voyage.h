#pragma once

#include "environment/Environment.h"
#include "geo/LatLon.h"
#include "ship/ShipModel.h"
#include "util/UtcTime.h"
#include "voyage/EnvironmentSettings.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace passage::core {

struct Port {
    std::string name;
    LatLon position;
};

struct Range {
    double min = 0.0;
    double max = 0.0;
    double step = 0.0;
    /// The levels min, min+step, ..., max (max included when it falls on a step
    /// within 1e-9 of it).
    std::vector<double> levels() const;
};

struct GridSettings {
    int stages = 40;
    int lateralNodes = 10;          ///< per side of the great circle
    double lateralSpacing_nm = 30.0;
    int maxLateralStep = 2;
};

enum class WeatherDirection { Head, Bow, Beam, Quarter, Following, Data };
enum class CurrentModel { Exact, PaperLinear };
enum class PowerModel { Propeller, Paper };
enum class SearchKind { AStar, Dijkstra, PaperAStar };

struct SpeedLossSettings {
    double cformK = 2.7;
    /// Head seas (the presets) unless the voyage says otherwise; "data"
    /// when the environment is forecast files and the voyage does not say.
    WeatherDirection weatherDirection = WeatherDirection::Head;
    bool clipGain = false;
};

/// Hard limits of the sea a leg may be sailed in (absent = no limit). A leg
/// that meets more than a limit at any of its sample points is not used.
struct SeaLimits {
    std::optional<double> maxBeaufort;
    std::optional<double> maxWaveHeight_m;
    bool any() const { return maxBeaufort.has_value() || maxWaveHeight_m.has_value(); }
    /// Which limits the conditions break: bit 0 max BN, bit 1 max wave
    /// height; 0 when none. Unknown values (NaN) break nothing.
    int broken(const Conditions& c) const
    {
        int bits = 0;
        if (maxBeaufort && c.beaufort > *maxBeaufort + 1e-9)
            bits |= 1;
        if (maxWaveHeight_m && c.waveHeight_m > *maxWaveHeight_m)
            bits |= 2;
        return bits;
    }
};

/// A validated voyage: every field in range. Units as named.
struct Voyage {
    std::string preset;                ///< the preset it started from, if any
    Port departure;
    Port arrival;
    double timeLimit_h = 240.0;
    ShipModel ship;
    std::vector<std::string> strategies;
    Range speed_kn{17.0, 25.0, 0.1};
    Range rpm{65.0, 90.0, 0.5};
    GridSettings grid;
    EnvironmentSettings environment;
    SpeedLossSettings speedLoss;
    CurrentModel currentModel = CurrentModel::Exact;
    PowerModel powerModel = PowerModel::Propeller;
    SearchKind search = SearchKind::AStar;
    double sfoc_g_per_kWh = 170.0;
    /// The search stops once its answer is proven within this fraction
    /// (percent) of the optimum over the discretisation; 0 = exact.
    double optimalityGap_pct = 0.0;
    /// fixed-speed where no rpm in range holds the speed: true sails that
    /// leg at the rpm limit (the speed the engine can give), false makes
    /// the leg unusable at that speed.
    bool fixedSpeedClampAtRpmLimit = true;
    /// The departure, read once from the file's ISO 8601 text; nullopt = not given.
    std::optional<UtcTime> departureTime;
    /// Land: "none", "default" (Natural Earth 1:50m shipped in resources/),
    /// or the path of a GDAL vector file.
    std::string land = "default";
    /// The folder of the voyage file, for relative data paths (not saved).
    std::string baseDirectory;
    double landSafetyDistance_nm = 0.0;
    SeaLimits limits;

    /// departureTime as "YYYY-MM-DDTHH:MM:SSZ", empty when not given.
    std::string departureTimeText() const;
};

/// All strategy names, in the order results are reported.
const std::vector<std::string>& allStrategyNames();

/// Names of the built-in presets ("paper", "paper-smooth").
std::vector<std::string> voyagePresetNames();
/// The JSON voyage file of a preset; throws InputError for an unknown name.
nlohmann::json voyagePresetJson(const std::string& name);

/// Parses and validates a voyage document. `where` names the source (a file
/// name) for messages. Throws InputError naming the key and what was expected.
Voyage voyageFromJson(const nlohmann::json& doc, const std::string& where);
/// The effective voyage as JSON (the same keys voyageFromJson reads).
nlohmann::json voyageToJson(const Voyage& voyage);

/// Reads a voyage file (JSON). Throws InputError with the file, line and column.
nlohmann::json readVoyageFile(const std::string& path);

/// Applies "a.b.c=value" to a JSON document (value parsed as JSON when it
/// parses, otherwise as a string). Throws InputError for a malformed setting
/// or an unknown key.
void applySetting(nlohmann::json& doc, const std::string& keyEqualsValue);

} // namespace passage::core

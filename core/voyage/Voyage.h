#pragma once

#include "environment/Environment.h"
#include "grid/GridSettings.h"
#include "sailing/SailingSettings.h"
#include "search/SearchSettings.h"
#include "geo/LatLon.h"
#include "ports/PortList.h"
#include "seaway/SeaPassages.h"
#include "ship/FittedRangeCheck.h"
#include "ship/ShipModel.h"
#include "strategy/Strategy.h"
#include "strategy/StrategySettings.h"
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
    /// The UN/LOCODE (or named point) the file gave instead of a position;
    /// empty when it gave lat/lon.
    std::string code{};
    /// Keep the position as given: on land or within the distance off the
    /// coast it is then an error, instead of being moved to the nearest
    /// reachable point at sea with a note.
    bool asGiven = false;
};

/// A port of the list, at its sea approach point, by its UN/LOCODE.
Port portOf(const PortEntry& entry);
/// A named point of the sea passages, by its id.
Port portOf(const NamedPoint& point);

/// The voyage file's "sea_route": what the base route may not use.
struct SeaRouteSettings {
    /// Canal and strait ids closed by the user (resources/sea/passages.json).
    std::vector<std::string> closed;
    /// GDAL vector files of areas to keep out of (piracy, ice, emission
    /// areas), relative to the voyage file's folder.
    std::vector<std::string> closedAreas;
    bool operator==(const SeaRouteSettings&) const = default;
};

/// The voyage file's "refinement": after the coarse solve, each strategy that
/// chooses its route (fixed-speed, fixed-rpm, variable-rpm) is solved again
/// on a finer, narrower grid around its own answer, round after round, until
/// a round lowers the fuel by less than tolerance_pct or max_rounds have run
/// (plan/Refinement.h). max_rounds 0 turns it off, as the paper presets do so
/// that they print the paper's figures.
struct RefinementSettings {
    int maxRounds = 3;
    double tolerance_pct = 0.01;
    bool enabled() const { return maxRounds > 0; }
    bool operator==(const RefinementSettings&) const = default;
};

/// The default "max_work" (plan/WorkLimit.h), 10⁸ leg-levels: the paper
/// case is 3.4·10⁵, a 10 500 nm ocean voyage at the default grid about
/// 1.3·10⁶; 3.4·10⁷ took 7.7 s and 490 MB for the five strategies (one run,
/// not a benchmark), so the limit stops a plan near a minute and a few GB.
inline constexpr double kDefaultMaxWork = 1.0e8;

/// A validated voyage: every field in range. Units as named.
struct Voyage {
    std::string preset;                ///< the preset it started from, if any
    Port departure;
    Port arrival;
    /// Points the route must pass, in order (a pilot station, "via the Cape").
    std::vector<Port> via;
    SeaRouteSettings seaRoute;
    double timeLimit_h = 240.0;
    ShipModel ship;
    std::vector<Strategy> strategies;   ///< in the order asked; all when the file does not say
    Range speed_kn{17.0, 25.0, 0.1};
    Range rpm{65.0, 90.0, 0.5};
    GridSettings grid;                 ///< keys left out are sized from the voyage's length
    EnvironmentSettings environment;
    SpeedLossSettings speedLoss;
    CurrentModel currentModel = CurrentModel::Exact;
    PowerModel powerModel = PowerModel::Propeller;
    SearchKind search = SearchKind::Buckets;
    double sfoc_g_per_kWh = 170.0;
    /// The search stops once its answer is proven within this fraction
    /// (percent) of the optimum over the discretisation; 0 = exact.
    double optimalityGap_pct = 0.1;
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
    /// The distance the route keeps off the coast where it can, nm; relaxed
    /// near the departure, the arrival and in straits and canals narrower
    /// than twice it.
    double landSafetyDistance_nm = 2.0;
    SeaLimits limits;
    /// "eta_curve": time limits at which the least fuel is also reported.
    EtaCurveSettings etaCurve;
    RefinementSettings refinement;
    /// "max_work": the most leg-levels a plan may take (plan/WorkLimit.h).
    double maxWork = kDefaultMaxWork;

    /// What StrategySolver reads: time limit, speed and rpm ranges, ship, search, limits.
    StrategySettings strategySettings() const;
    /// What LegModel reads: ship, speed loss, current and power models, rpm range, limits.
    LegModelSettings legModelSettings() const;
    /// departureTime as "YYYY-MM-DDTHH:MM:SSZ", empty when not given.
    std::string departureTimeText() const;
};

/// All strategies, in the order results are reported.
std::vector<Strategy> allStrategies();

/// Names of the built-in presets ("paper", "paper-smooth").
std::vector<std::string> voyagePresetNames();
/// The JSON voyage file of a preset; throws InputError for an unknown name.
nlohmann::json voyagePresetJson(const std::string& name);

/// Parses and validates a voyage document. `where` names the source (a file
/// name) for messages. Throws InputError naming the key and what was expected.
Voyage voyageFromJson(const nlohmann::json& doc, const std::string& where);
/// The effective voyage as JSON (the same keys voyageFromJson reads).
nlohmann::json voyageToJson(const Voyage& voyage);

/// What the voyage asks of its ship's curves (rpm and speed ranges, power model).
ShipDuty shipDuty(const Voyage& voyage);

/// Reads a voyage file (JSON). Throws InputError with the file, line and column.
nlohmann::json readVoyageFile(const std::string& path);

/// Applies "a.b.c=value" to a JSON document (value parsed as JSON when it
/// parses, otherwise as a string). Throws InputError for a malformed setting
/// or an unknown key.
void applySetting(nlohmann::json& doc, const std::string& keyEqualsValue);

} // namespace passage::core

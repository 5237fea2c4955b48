#pragma once
// A sweep: one voyage planned for a row of departure times over one prepared
// passage, and the departure that burns least, per strategy.
#include "util/UtcTime.h"
#include "plan/Plan.h"
#include "plan/PreparedPassage.h"
#include "voyage/Voyage.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace passage::core {

/// A sweep is a planning run per departure; more than this is a typo in the
/// step rather than a wish.
inline constexpr int kMaxSweepDepartures = 1000;

/// How many departures lie from `from` to `to` (both included when the step
/// lands on it) every `step_h` > 0 hours, for `to` ≥ `from`.
long sweepDepartureCount(UtcSeconds from, UtcSeconds to, double step_h);
/// Those departures: `count` of them from `from`, every `step_h` hours.
std::vector<UtcSeconds> sweepDepartureTimes(UtcSeconds from, double step_h, long count);

struct SweepRow {
    UtcSeconds departure_utc = 0;
    Plan plan;
};

struct Sweep {
    std::vector<Strategy> strategies;
    std::vector<SweepRow> rows;
};

/// Called before departure i (0-based) of n is solved.
using SweepRowCallback = std::function<void(size_t i, size_t n, UtcSeconds departure_utc)>;

/// Plans `voyage` (its strategies, variable-rpm when it names none) at each
/// departure. The environment is read and the passage prepared once, at the
/// first departure; every departure is checked (coverage, land) before any
/// is solved, so a window the data do not cover fails at once. Errors name
/// the departure: "departure 2026-06-03T00:00:00Z: …".
Sweep sweepDepartures(Voyage voyage, const std::vector<UtcSeconds>& departures, const SweepRowCallback& beforeRow = nullptr);
/// The same over a passage already prepared (its departure is replaced).
Sweep sweepDepartures(const PreparedPassage& passage, const std::vector<UtcSeconds>& departures,
                      const SweepRowCallback& beforeRow = nullptr);

/// Index of the feasible row with least fuel for a strategy, -1 if none.
int bestRow(const Sweep& sweep, Strategy strategy);

/// The table passage-cli sweep prints: a row per departure, the best marked.
std::string sweepTable(const Sweep& sweep);
/// The sweep's JSON (passage-cli sweep --json).
nlohmann::json sweepToJson(const Sweep& sweep);

} // namespace passage::core

#pragma once

#include "plan/Planner.h"

#include <nlohmann/json.hpp>

#include <string>

namespace passage::core {

/// The plan as the CLI's JSON document: {"voyage", "environment", "notes",
/// "limits": [...], "results": [...]} with units in the key names.
nlohmann::json planToJson(const Plan& plan);
/// One limit's report: {"limit", "value", "unit", "data_present", "legs",
/// "legs_closed", "legs_closed_always", "stages_of_grid", "stages": [from,
/// to], "distance_nm": [from, to] along the great circle, "latitude_deg":
/// [south, north], "longitude_deg": [west, east] (eastwards; west > east
/// across 180°), "hours_after_departure": [first, last], "check_step_h"};
/// the spans are null when no leg is closed, the hours and step for a
/// static sea.
nlohmann::json limitToJson(const LimitReport& report);
nlohmann::json resultToJson(const StrategyResult& result);
/// {"description", "sources": [{path, sha256, variables, reference_time,
/// first_valid_time, last_valid_time}]}: where the sea of a plan came from.
nlohmann::json environmentToJson(const Plan& plan);

/// The paper-like comparison table (Table 5) as fixed-width text.
std::string planTable(const Plan& plan);
/// The fuel–ETA curves of the plan's results as a table (a row per time
/// limit, a column per strategy); empty when no result has one.
std::string etaCurveTable(const Plan& plan);

/// Key/value provenance for exported route files: model settings and each
/// data file with its SHA-256.
std::vector<std::pair<std::string, std::string>> planProvenance(const Plan& plan);

/// The per-leg table of one result as CSV (units in the header).
std::string legsCsv(const StrategyResult& result);

} // namespace passage::core

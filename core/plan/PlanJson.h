#pragma once

#include "plan/Planner.h"

#include <nlohmann/json.hpp>

#include <string>

namespace passage::core {

/// The plan as the CLI's JSON document: {"voyage", "environment",
/// "results": [...]} with units in the key names.
nlohmann::json planToJson(const Plan& plan);
nlohmann::json resultToJson(const StrategyResult& result);
/// {"description", "sources": [{path, sha256, variables, reference_time,
/// first_valid_time, last_valid_time}]}: where the sea of a plan came from.
nlohmann::json environmentToJson(const Plan& plan);

/// The paper-like comparison table (Table 5) as fixed-width text.
std::string planTable(const Plan& plan);

/// Key/value provenance for exported route files: model settings and each
/// data file with its SHA-256.
std::vector<std::pair<std::string, std::string>> planProvenance(const Plan& plan);

/// The per-leg table of one result as CSV (units in the header).
std::string legsCsv(const StrategyResult& result);

} // namespace passage::core

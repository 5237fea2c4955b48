#pragma once
// Shared pieces of passage-cli's commands.
#include "plan/Plan.h"
#include "voyage/Voyage.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace passage::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInfeasible = 3;

/// The value that follows option args[i]; advances i past it. Throws
/// InputError naming the option when it is the last argument.
std::string optionValue(const std::vector<std::string>& args, size_t& i);

/// Throws the InputError for an argument a planning command does not take:
/// an unknown option, or a second voyage file (takeVoyageArgs took the first).
[[noreturn]] void refuseVoyageCommandArgument(const std::string& arg);

/// The voyage options every planning command takes.
struct VoyageArgs {
    std::string voyageFile;
    std::string preset;
    std::vector<std::string> strategies;
    std::vector<std::string> settings;
};

/// Takes --preset, --strategy and --set (and the positional voyage file)
/// out of args, leaving the rest. Throws InputError for a second file.
VoyageArgs takeVoyageArgs(std::vector<std::string>& args);

/// The validated voyage: the file (or preset), then --set, then --strategy.
core::Voyage loadVoyage(const VoyageArgs& a);

/// Where no route was found, says so when the forecast has NoData on the
/// route: the likelier cause than the sea met on the way.
void printNoDataCause(const core::Plan& plan);

int runPlan(std::vector<std::string> args);
int runPreset(const std::vector<std::string>& args);
int runSweep(std::vector<std::string> args);
int runEvaluate(std::vector<std::string> args);
int runPorts(const std::vector<std::string>& args);
int runBatch(const std::vector<std::string>& args);

} // namespace passage::cli

#pragma once
// The steps of solving a prepared passage's strategies: which to solve and in
// what order, the solves themselves (with progress and cancel), and what is
// made of their answers. PreparedPassage::solve() calls them in that order.
#include "plan/Plan.h"
#include "strategy/StrategySolver.h"

#include <optional>
#include <string>
#include <vector>

namespace passage::core {

/// The strategies to solve for the ones requested, in solve order. The great
/// circle at fixed rpm is always among them: it is the reference of relative
/// fuel. variable-rpm, the largest, comes last so it can run beside the others.
std::vector<Strategy> solveOrder(const std::vector<Strategy>& requested);

/// Solves each strategy of `order` with `context` (its progress and threads
/// are set per strategy). `unreachable[i]`, when not empty, is why order[i]
/// has no route on the graphs: it is reported infeasible with that reason
/// and not solved. The progress callback sees the mean fraction over all
/// strategies; nullopt when it asked to stop. A solver's exception is
/// rethrown here, on the caller's thread.
std::optional<std::vector<StrategyResult>> solveStrategies(const std::vector<Strategy>& order,
                                                           const std::vector<std::string>& unreachable,
                                                           const StrategyContext& context,
                                                           const ProgressCallback& progress);

/// One rpm for every leg is one of variable-rpm's choices: with a non-zero
/// optimality gap the solve could still come out worse than fixed-rpm. Then
/// variable-rpm takes fixed-rpm's route, keeping its own bound and effort.
void keepVariableRpmNoWorseThanFixedRpm(std::vector<StrategyResult>& solved);

/// The requested results, in the order requested, with relative fuel
/// against a feasible great-circle-fixed-rpm; a note when there is none.
void addRequestedResults(Plan& plan, std::vector<StrategyResult> solved, const std::vector<Strategy>& requested);

} // namespace passage::core

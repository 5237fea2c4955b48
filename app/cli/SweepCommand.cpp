// passage-cli sweep: plans the same voyage for a row of departure times and
// marks the departure that burns least, per strategy (core/plan/Sweep).
#include "cli/Commands.h"

#include "util/UtcTime.h"
#include "plan/Sweep.h"
#include "util/AtomicFile.h"
#include "util/Error.h"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace passage::cli {

using namespace passage::core;

namespace {

double stepHours(const std::string& stepText)
{
    double step_h = kNaN;
    try {
        size_t used = 0;
        step_h = std::stod(stepText, &used);
        if (used != stepText.size())
            step_h = kNaN;
    } catch (const std::exception&) {
        step_h = kNaN;
    }
    if (!(step_h > 0.0) || !std::isfinite(step_h))
        throw InputError("--step '" + stepText + "': expected a positive, finite number of hours");
    return step_h;
}

std::vector<UtcSeconds> departureTimes(const std::string& fromText, const std::string& toText, const std::string& stepText)
{
    if (fromText.empty() || toText.empty() || stepText.empty())
        throw InputError("sweep: expected --from TIME --to TIME --step HOURS (times in ISO 8601 UTC, e.g. "
                         "2026-06-01T00:00:00Z)");
    const UtcSeconds from = requireIsoUtc(fromText, "--from");
    const UtcSeconds to = requireIsoUtc(toText, "--to");
    const double step_h = stepHours(stepText);
    if (to < from)
        throw InputError("--to " + toText + " is before --from " + fromText + "; expected --from ≤ --to");
    // Counted in double first: a tiny step would overflow the count.
    const double departures = static_cast<double>(to - from) / (step_h * 3600.0) + 1.0;
    if (departures > static_cast<double>(kMaxSweepDepartures) + 1.0)
        throw InputError("sweep: " + std::to_string(static_cast<long long>(std::min(departures, 9.0e18))) +
                         " departures from --from, --to and --step; expected at most " +
                         std::to_string(kMaxSweepDepartures));
    const long count = sweepDepartureCount(from, to, step_h);
    if (count > kMaxSweepDepartures)
        throw InputError("sweep: " + std::to_string(count) + " departures from --from, --to and --step; expected at most " +
                         std::to_string(kMaxSweepDepartures));
    return sweepDepartureTimes(from, step_h, count);
}

} // namespace

int runSweep(std::vector<std::string> args)
{
    VoyageArgs va = takeVoyageArgs(args);
    std::string fromText, toText, stepText, jsonOut;
    bool quiet = false;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& s = args[i];
        if (s == "--from")
            fromText = optionValue(args, i);
        else if (s == "--to")
            toText = optionValue(args, i);
        else if (s == "--step")
            stepText = optionValue(args, i);
        else if (s == "--json")
            jsonOut = optionValue(args, i);
        else if (s == "--quiet" || s == "-q")
            quiet = true;
        else
            refuseVoyageCommandArgument(s);
    }
    const std::vector<UtcSeconds> departures = departureTimes(fromText, toText, stepText);
    // A sweep compares departures of one strategy unless told otherwise,
    // whatever the voyage file lists.
    if (va.strategies.empty())
        va.strategies = {"variable-rpm"};
    const Sweep sweep = sweepDepartures(loadVoyage(va), departures, [quiet](size_t i, size_t n, UtcSeconds t) {
        if (!quiet)
            std::cerr << "sweep: departure " << formatIsoUtc(t) << " (" << i + 1 << " of " << n << ")\n";
    });
    if (!quiet)
        std::cout << sweepTable(sweep);
    if (!jsonOut.empty())
        writeFileAtomically(jsonOut, sweepToJson(sweep).dump(2) + "\n");
    for (const auto& s : sweep.strategies)
        if (bestRow(sweep, s) < 0) {
            std::cerr << "passage-cli: no departure in the window meets the constraints for " << strategyName(s)
                      << "\n";
            return kExitInfeasible;
        }
    return kExitOk;
}

} // namespace passage::cli

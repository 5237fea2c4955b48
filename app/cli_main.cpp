// passage-cli: plans voyages from the command line. Parses arguments and
// calls passage_core; all the work is in the library.
#include "cli/Commands.h"

#include "util/Allocator.h"
#include "util/AtomicFile.h"
#include "util/Error.h"
#include "util/JsonInput.h"
#include "util/Utf8.h"

#include <iostream>

using namespace passage;

namespace {

void printUsage(std::ostream& out)
{
    out << "usage: passage-cli plan [VOYAGE.json] [--preset NAME] [--json OUT.json] [--export-dir DIR]\n"
           "                        [--format rtz,gpx,geojson,kml,csv] [--rtz-version 1.0|1.1|1.2]\n"
           "                        [--strategy NAME]... [--set KEY=VALUE]...\n"
           "                        [--eta-curve FROM_H:TO_H:STEP_H] [--quiet]\n"
           "       passage-cli sweep --from TIME --to TIME --step HOURS [VOYAGE.json] [--strategy NAME]...\n"
           "                        [--set KEY=VALUE]... [--json OUT.json]\n"
           "       passage-cli evaluate ROUTE [--voyage V.json] --strategy fixed-rpm --rpm N\n"
           "                        | --strategy fixed-speed --speed-kn V | --strategy variable-rpm\n"
           "                        [--set KEY=VALUE]... [--json OUT.json]\n"
           "       passage-cli batch MANIFEST.jsonl --out RESULTS.jsonl [--shard I/N]\n"
           "       passage-cli preset NAME        print a preset's voyage file (paper, paper-smooth)\n"
           "       passage-cli ports TEXT         find ports by name or UN/LOCODE (for \"departure\": {\"port\": CODE})\n"
           "       passage-cli --help | --version\n\n"
           "Without a voyage file, plan solves the built-in paper case (Tokyo -> San Francisco, 240 h).\n"
           "Strategies: fixed-speed, fixed-rpm, variable-rpm, great-circle-fixed-speed, great-circle-fixed-rpm.\n"
           "--set takes dotted keys of the voyage file, e.g. --set grid.stages=80 --set departure.port=CNSHA.\n"
           "Where the great circle crosses land the route follows the shortest sea route (through straits and\n"
           "the canals the ship fits); the great-circle strategies then sail it as base-route-fixed-speed/-rpm.\n"
           "--eta-curve also reports, for every strategy, the least fuel at each time limit from FROM_H to\n"
           "TO_H every STEP_H hours, from one search (the fuel against arrival-time curve).\n"
           "Every answer carries the gap it is proven within of the optimum over the grid: optimality_gap_pct\n"
           "(default 0.1 %), or a note says why not (on a sea that changes in time the search may stop first).\n"
           "batch plans every job of a JSON Lines manifest, one line a job ({\"id\", \"voyage\"}, optionally\n"
           "\"departures\" and \"forecasts\" to cross into jobs <id>/d<i>/f<j>), appending one result line a job\n"
           "({\"id\", \"status\": \"ok\", \"plan\"} or {\"id\", \"status\": \"error\", \"exit\", \"error\"}) to RESULTS.jsonl.\n"
           "A rerun skips the jobs already \"ok\" there and runs the failed ones again. --shard I/N (I from 0)\n"
           "runs the jobs whose index mod N is I; without it a Slurm job array's task takes its share\n"
           "(SLURM_ARRAY_TASK_ID/_COUNT/_MIN); {shard} in --out is replaced by I. Exit status 3 when a job failed.\n"
           "Exit status: 0 planned, 2 bad input, 3 no route meets the constraints.\n";
}

} // namespace

int main(int argc, char** argv)
{
    std::vector<std::string> args(argv + 1, argv + argc);
    core::keepFreedMemoryForReuse();
    core::removeTemporaryFilesOnSignals();
    try {
        // Any argument can reach the plan's JSON, which is UTF-8 only: a
        // route's file name is in its notes, and a Latin-1 one made writing
        // the JSON throw after the work was done.
        for (std::size_t i = 0; i < args.size(); ++i)
            if (const std::size_t bad = core::firstInvalidUtf8(args[i]); bad != std::string::npos)
                core::requireUtf8(args[i], "argument " + std::to_string(i + 1) + " (after '" +
                                               core::quotedExcerpt(args[i].substr(0, bad)) + "')",
                                  "file names and values must be UTF-8: rename the file, or use a UTF-8 locale");
        if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
            printUsage(std::cout);
            return args.empty() ? cli::kExitBadInput : cli::kExitOk;
        }
        if (args[0] == "--version") {
            std::cout << "passage-cli " << PASSAGE_CLI_VERSION << "\n";
            return cli::kExitOk;
        }
        const std::string command = args[0];
        args.erase(args.begin());
        if (command == "plan")
            return cli::runPlan(args);
        if (command == "preset")
            return cli::runPreset(args);
        if (command == "sweep")
            return cli::runSweep(args);
        if (command == "evaluate")
            return cli::runEvaluate(args);
        if (command == "ports")
            return cli::runPorts(args);
        if (command == "batch")
            return cli::runBatch(args);
        throw core::InputError("unknown command '" + command +
                               "'; expected plan, sweep, evaluate, batch, preset or ports (see --help)");
    } catch (const core::InputError& e) {
        std::cerr << "passage-cli: error: " << e.what() << "\n";
        return cli::kExitBadInput;
    } catch (const core::InfeasibleError& e) {
        std::cerr << "passage-cli: " << e.what() << "\n";
        return cli::kExitInfeasible;
    } catch (const std::exception& e) {
        std::cerr << "passage-cli: internal error: " << e.what() << "\n";
        return cli::kExitFailure;
    }
}

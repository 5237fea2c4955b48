// passage-cli: plans voyages from the command line. Parses arguments and
// calls passage_core; all the work is in the library.
#include "plan/PlanJson.h"
#include "plan/Planner.h"
#include "util/AtomicFile.h"
#include "util/Error.h"
#include "voyage/Voyage.h"

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

using namespace passage::core;

namespace {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInfeasible = 3;

void printUsage(std::ostream& out)
{
    out << "usage: passage-cli plan [VOYAGE.json] [--preset NAME] [--json OUT.json] [--export-dir DIR]\n"
           "                        [--strategy NAME]... [--set KEY=VALUE]... [--quiet]\n"
           "       passage-cli preset NAME        print a preset's voyage file (paper, paper-smooth)\n"
           "       passage-cli --help | --version\n\n"
           "Without a voyage file, plan solves the built-in paper case (Tokyo -> San Francisco, 240 h).\n"
           "Strategies: fixed-speed, fixed-rpm, variable-rpm, great-circle-fixed-speed, great-circle-fixed-rpm.\n"
           "--set takes dotted keys of the voyage file, e.g. --set grid.stages=80 --set search=dijkstra.\n"
           "Exit status: 0 planned, 2 bad input, 3 no route meets the constraints.\n";
}

struct PlanArgs {
    std::string voyageFile;
    std::string preset;
    std::string jsonOut;
    std::string exportDir;
    std::vector<std::string> strategies;
    std::vector<std::string> settings;
    bool quiet = false;
};

PlanArgs parsePlanArgs(const std::vector<std::string>& args)
{
    PlanArgs a;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& s = args[i];
        auto value = [&](const char* flag) -> std::string {
            if (i + 1 >= args.size())
                throw InputError(std::string("option ") + flag + ": missing value");
            return args[++i];
        };
        if (s == "--json")
            a.jsonOut = value("--json");
        else if (s == "--export-dir")
            a.exportDir = value("--export-dir");
        else if (s == "--strategy")
            a.strategies.push_back(value("--strategy"));
        else if (s == "--set")
            a.settings.push_back(value("--set"));
        else if (s == "--preset")
            a.preset = value("--preset");
        else if (s == "--quiet" || s == "-q")
            a.quiet = true;
        else if (!s.empty() && s[0] == '-')
            throw InputError("unknown option '" + s + "'; see passage-cli --help");
        else if (a.voyageFile.empty())
            a.voyageFile = s;
        else
            throw InputError("unexpected argument '" + s + "': only one voyage file may be given");
    }
    if (!a.voyageFile.empty() && !a.preset.empty())
        throw InputError("give either a voyage file or --preset, not both");
    return a;
}

int runPlan(const std::vector<std::string>& args)
{
    const PlanArgs a = parsePlanArgs(args);
    nlohmann::json doc;
    std::string where;
    if (!a.voyageFile.empty()) {
        doc = readVoyageFile(a.voyageFile);
        where = "voyage file '" + a.voyageFile + "'";
    } else {
        const std::string preset = a.preset.empty() ? "paper" : a.preset;
        doc = voyagePresetJson(preset);
        where = "preset '" + preset + "'";
    }
    for (const auto& s : a.settings)
        applySetting(doc, s);
    if (!a.strategies.empty())
        doc["strategies"] = a.strategies;
    const Voyage voyage = voyageFromJson(doc, where);

    if (!a.exportDir.empty() && !std::filesystem::is_directory(a.exportDir))
        throw InputError("--export-dir '" + a.exportDir + "': not a directory");

    const Planner planner(voyage);
    const Plan plan = planner.run();
    if (!a.quiet)
        std::cout << planTable(plan);
    if (!a.jsonOut.empty())
        writeFileAtomically(a.jsonOut, planToJson(plan).dump(2) + "\n");
    if (!a.exportDir.empty()) {
        for (const auto& r : plan.results) {
            if (!r.feasible)
                continue;
            const std::filesystem::path dir(a.exportDir);
            writeFileAtomically((dir / (r.strategy + ".csv")).string(), legsCsv(r));
        }
    }
    std::vector<std::string> infeasible;
    for (const auto& r : plan.results)
        if (!r.feasible)
            infeasible.push_back(r.strategy + ": " + r.infeasibleReason);
    if (!infeasible.empty()) {
        std::cerr << "passage-cli: no route meets the constraints for " << infeasible.size() << " of "
                  << plan.results.size() << " strategies:\n";
        for (const auto& s : infeasible)
            std::cerr << "  " << s << "\n";
        return kExitInfeasible;
    }
    return kExitOk;
}

int runPreset(const std::vector<std::string>& args)
{
    if (args.size() != 1)
        throw InputError("preset: expected one preset name (paper or paper-smooth)");
    std::cout << voyagePresetJson(args[0]).dump(2) << "\n";
    return kExitOk;
}

} // namespace

int main(int argc, char** argv)
{
    std::vector<std::string> args(argv + 1, argv + argc);
    try {
        if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
            printUsage(std::cout);
            return args.empty() ? kExitBadInput : kExitOk;
        }
        if (args[0] == "--version") {
            std::cout << "passage-cli " << PASSAGE_CLI_VERSION << "\n";
            return kExitOk;
        }
        const std::string command = args[0];
        args.erase(args.begin());
        if (command == "plan")
            return runPlan(args);
        if (command == "preset")
            return runPreset(args);
        throw InputError("unknown command '" + command + "'; expected plan or preset (see --help)");
    } catch (const InputError& e) {
        std::cerr << "passage-cli: error: " << e.what() << "\n";
        return kExitBadInput;
    } catch (const InfeasibleError& e) {
        std::cerr << "passage-cli: " << e.what() << "\n";
        return kExitInfeasible;
    } catch (const std::exception& e) {
        std::cerr << "passage-cli: internal error: " << e.what() << "\n";
        return kExitFailure;
    }
}

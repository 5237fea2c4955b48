#include "cli/Commands.h"

#include "plan/PlanJson.h"
#include "plan/Planner.h"
#include "routefiles/RouteFormat.h"
#include "routefiles/RouteWriter.h"
#include "util/AtomicFile.h"
#include "util/Error.h"

#include <iostream>

namespace passage::cli {

using namespace passage::core;

namespace {

/// --eta-curve FROM_H:TO_H:STEP_H as the voyage file's "eta_curve" settings,
/// which check the values' ranges.
std::vector<std::string> etaCurveSettings(const std::string& text)
{
    const auto wrong = [&] {
        return InputError("--eta-curve: expected FROM_H:TO_H:STEP_H in hours, e.g. 200:280:1, got '" + text + "'");
    };
    std::vector<std::string> parts;
    size_t start = 0;
    for (size_t colon; (colon = text.find(':', start)) != std::string::npos; start = colon + 1)
        parts.push_back(text.substr(start, colon - start));
    parts.push_back(text.substr(start));
    if (parts.size() != 3)
        throw wrong();
    for (const std::string& p : parts) {
        size_t used = 0;
        try {
            (void)std::stod(p, &used);
        } catch (const std::exception&) {
            throw wrong();
        }
        if (used != p.size())
            throw wrong();
    }
    return {"eta_curve.from_h=" + parts[0], "eta_curve.to_h=" + parts[1], "eta_curve.step_h=" + parts[2]};
}

/// --rtz-version 1.0|1.1|1.2: the RTZ of --format written in that version.
std::vector<RouteFormat> withRtzVersion(std::vector<RouteFormat> formats, const std::string& version)
{
    if (version.empty())
        return formats;
    if (version != "1.0" && version != "1.1" && version != "1.2")
        throw InputError("--rtz-version '" + version + "': expected 1.0, 1.1 or 1.2");
    for (RouteFormat& f : formats)
        if (f == RouteFormat::Rtz10 || f == RouteFormat::Rtz11 || f == RouteFormat::Rtz12)
            f = parseRouteFormat("rtz" + version);
    return formats;
}

} // namespace

void printNoDataCause(const Plan& plan)
{
    for (const std::string& note : plan.notes)
        if (note.find("(NoData)") != std::string::npos)
            std::cerr << "passage-cli: the forecast has a hole on the route, which may be why: " << note << "\n";
}

int runPlan(std::vector<std::string> args)
{
    VoyageArgs va = takeVoyageArgs(args);
    std::string jsonOut, exportDir, formats = "geojson,csv", rtzVersion;
    bool quiet = false;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& s = args[i];
        if (s == "--json")
            jsonOut = optionValue(args, i);
        else if (s == "--export-dir")
            exportDir = optionValue(args, i);
        else if (s == "--format")
            formats = optionValue(args, i);
        else if (s == "--rtz-version")
            rtzVersion = optionValue(args, i);
        else if (s == "--quiet" || s == "-q")
            quiet = true;
        else if (s == "--eta-curve")
            for (const std::string& setting : etaCurveSettings(optionValue(args, i)))
                va.settings.push_back(setting);
        else
            refuseVoyageCommandArgument(s);
    }
    const std::vector<RouteFormat> exportFormats = withRtzVersion(parseRouteFormats(formats), rtzVersion);
    const Voyage voyage = loadVoyage(va);
    if (!exportDir.empty())
        createExportDirectory(exportDir, "--export-dir");

    const Planner planner(voyage);
    const Plan plan = planner.run();
    if (!quiet)
        std::cout << planTable(plan);
    // The plan JSON and every route file are committed together, once all
    // are written: a failed export leaves none of them.
    OutputTransaction outputs;
    if (!jsonOut.empty())
        writeFileAtomically(jsonOut, planToJson(plan).dump(2) + "\n");
    if (!exportDir.empty()) {
        ExportOptions options;
        options.departureTimeIso = voyage.departureTimeText();
        options.shipName = voyage.ship.name;
        options.provenance = planProvenance(plan);
        options.check = {&planner.voyage(), planner.environment()};
        for (const auto& r : plan.results)
            if (r.feasible)
                exportResult(r, exportFormats, exportDir, options);
    }
    outputs.commit();
    std::vector<std::string> infeasible;
    for (const auto& r : plan.results)
        if (!r.feasible)
            infeasible.push_back(r.name() + ": " + r.infeasibleReason);
    if (!infeasible.empty()) {
        std::cerr << "passage-cli: no route meets the constraints for " << infeasible.size() << " of "
                  << plan.results.size() << " strategies:\n";
        for (const auto& s : infeasible)
            std::cerr << "  " << s << "\n";
        printNoDataCause(plan);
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

} // namespace passage::cli

#include "Bindings.h"

#include "Interruptible.h"
#include "JsonObjects.h"

#include "plan/PlanJson.h"
#include "plan/RouteEvaluation.h"
#include "plan/TrackAtSea.h"
#include "routefiles/RouteReader.h"
#include "util/Error.h"
#include "util/UtcTime.h"

#include <cmath>
#include <filesystem>
#include <optional>

namespace py = pybind11;

namespace passage::python {

using namespace passage::core;

namespace {

/// The path of a str or os.PathLike, nullopt for anything else.
std::optional<std::string> pathOf(py::handle voyage)
{
    if (py::isinstance<py::str>(voyage) || py::hasattr(voyage, "__fspath__"))
        return py::module_::import("os").attr("fspath")(voyage).cast<std::string>();
    return std::nullopt;
}

} // namespace

Voyage loadVoyage(const VoyageSource& source)
{
    if (!source.preset.empty() && !source.voyage.is_none())
        throw InputError("give either a voyage or preset=, not both");
    nlohmann::json doc;
    std::string where;
    std::string baseDirectory;
    if (const std::optional<std::string> file = pathOf(source.voyage)) {
        doc = readVoyageFile(*file);
        where = "voyage file '" + *file + "'";
        baseDirectory = std::filesystem::absolute(*file).parent_path().string();
    } else if (source.voyage.is_none()) {
        const std::string preset = source.preset.empty() ? "paper" : source.preset;
        doc = voyagePresetJson(preset);
        where = "preset '" + preset + "'";
    } else {
        where = source.where;
        doc = toJson(source.voyage, where);
        if (!source.baseDirectory.empty())
            baseDirectory = std::filesystem::absolute(source.baseDirectory).string();
    }
    for (const auto& s : source.settings)
        applySetting(doc, s);
    if (!source.strategies.empty())
        doc["strategies"] = source.strategies;
    Voyage v = voyageFromJson(doc, where);
    v.baseDirectory = baseDirectory;
    return v;
}

namespace {

/// The prepared passage, or the KeyboardInterrupt that stopped it.
PreparedPassagePtr prepareInterruptibly(const Voyage& voyage)
{
    PreparedPassagePtr prepared =
        runInterruptibly([&](const ProgressCallback& keepGoing) { return PreparedPassage::prepare(voyage, keepGoing); });
    if (!prepared)
        throw std::runtime_error("the passage's preparation stopped without an interrupt");
    return prepared;
}

py::object solveInterruptibly(const PreparedPassage& prepared, const std::vector<Strategy>& strategies,
                              double timeLimit_h)
{
    const Plan solved = runInterruptibly(
        [&](const ProgressCallback& keepGoing) { return prepared.solve(strategies, timeLimit_h, keepGoing); });
    return toPython(planToJson(solved));
}

} // namespace

py::object plan(const VoyageSource& source)
{
    const Voyage voyage = loadVoyage(source);
    const PreparedPassagePtr prepared = prepareInterruptibly(voyage);
    return solveInterruptibly(*prepared, voyage.strategies, voyage.timeLimit_h);
}

namespace {

/// checkStrategy of passage-cli evaluate, with the same messages.
Strategy evaluateStrategy(const EvaluateOptions& o)
{
    const std::optional<Strategy> chosen = strategyFromName(o.strategy);
    if (!chosen || isGreatCircle(*chosen))
        throw InputError("evaluate --strategy '" + o.strategy + "': expected fixed-rpm, fixed-speed or variable-rpm");
    for (const auto& [flag, value] : {std::pair{"rpm", o.rpm}, std::pair{"speed_kn", o.speed_kn}})
        if (value != 0.0 && !(value > 0.0 && std::isfinite(value)))
            throw InputError(std::string("evaluate ") + flag + "=" + std::to_string(value) +
                             ": expected a positive number");
    if (*chosen == Strategy::FixedRpm && o.rpm <= 0.0)
        throw InputError("evaluate --strategy fixed-rpm: missing --rpm N");
    if (*chosen == Strategy::FixedSpeed && o.speed_kn <= 0.0)
        throw InputError("evaluate --strategy fixed-speed: missing --speed-kn V");
    if (*chosen != Strategy::FixedRpm && o.rpm > 0.0)
        throw InputError("evaluate --rpm: read by --strategy fixed-rpm only, but the strategy is " + o.strategy +
                         "; expected --strategy fixed-rpm with --rpm");
    if (*chosen != Strategy::FixedSpeed && o.speed_kn > 0.0)
        throw InputError("evaluate --speed-kn: read by --strategy fixed-speed only, but the strategy is " +
                         o.strategy + "; expected --strategy fixed-speed with --speed-kn");
    return *chosen;
}

/// addFixedLevel of passage-cli evaluate: the fixed rpm or speed as the
/// voyage's single level, written as the CLI writes it.
void addFixedLevel(VoyageSource& source, Strategy strategy, const EvaluateOptions& o)
{
    if (strategy == Strategy::FixedRpm)
        source.settings.push_back("rpm={\"min\":" + std::to_string(o.rpm) + ",\"max\":" + std::to_string(o.rpm) +
                                  ",\"step\":1}");
    if (strategy == Strategy::FixedSpeed)
        source.settings.push_back("speed_kn={\"min\":" + std::to_string(o.speed_kn) +
                                  ",\"max\":" + std::to_string(o.speed_kn) + ",\"step\":1}");
}

LatLon waypointOf(py::handle w, size_t i, std::string* name)
{
    const std::string where = "route[" + std::to_string(i) + "]";
    const nlohmann::json j = toJson(w, where);
    const bool pair = j.is_array() && j.size() == 2 && j[0].is_number() && j[1].is_number();
    const bool object = j.is_object() && j.contains("lat") && j.contains("lon") && j["lat"].is_number() &&
                        j["lon"].is_number();
    if (!pair && !object)
        throw InputError(where + ": expected (lat, lon) or {\"lat\": ..., \"lon\": ..., \"name\": ...} in degrees");
    const double lat = pair ? j[0].get<double>() : j["lat"].get<double>();
    const double lon = pair ? j[1].get<double>() : j["lon"].get<double>();
    if (!(std::abs(lat) <= 90.0) || !(std::abs(lon) <= 180.0))
        throw InputError(where + ": (" + std::to_string(lat) + ", " + std::to_string(lon) +
                         ") is out of range; expected latitude -90..90 and longitude -180..180 degrees");
    if (object && j.contains("name") && j["name"].is_string())
        *name = j["name"].get<std::string>();
    return LatLon{lat, lon};
}

/// The route to evaluate and how messages name it.
TrackToEvaluate trackOf(py::handle route, std::string& where)
{
    TrackToEvaluate track;
    if (const std::optional<std::string> file = pathOf(route)) {
        const Route read = readRoute(*file);
        for (const auto& w : read.waypoints)
            track.points.push_back(w.position);
        if (!read.waypoints.empty()) {
            track.firstName = read.waypoints.front().name;
            track.lastName = read.waypoints.back().name;
        }
        track.source = *file;
        where = "route file '" + *file + "'";
        return track;
    }
    if (!py::isinstance<py::list>(route) && !py::isinstance<py::tuple>(route))
        throw InputError("route: expected a route file's path or a list of waypoints (lat, lon)");
    size_t i = 0;
    for (const auto& w : route) {
        std::string name;
        track.points.push_back(waypointOf(w, i, &name));
        if (i == 0)
            track.firstName = name;
        track.lastName = name;
        ++i;
    }
    track.source = "waypoints";
    where = "route";
    return track;
}

} // namespace

py::object evaluate(py::handle route, VoyageSource source, const EvaluateOptions& options)
{
    const Strategy strategy = evaluateStrategy(options);
    std::string where;
    const TrackToEvaluate track = trackOf(route, where);
    addFixedLevel(source, strategy, options);
    const Voyage voyage = loadVoyage(source);
    const Plan evaluated = runInterruptibly([&](const ProgressCallback&) {
        requireTrackAtSea(voyage, track.points, where);
        return evaluateTrack(voyage, track, strategy);
    });
    return toPython(planToJson(evaluated));
}

Passage::Passage(const VoyageSource& source) : prepared_(prepareInterruptibly(loadVoyage(source))) {}

namespace {

std::vector<Strategy> strategiesOf(py::handle names, const std::vector<Strategy>& otherwise)
{
    if (names.is_none())
        return otherwise;
    std::vector<Strategy> strategies;
    size_t i = 0;
    for (const auto& name : names) {
        const std::string text = py::str(name).cast<std::string>();
        const std::optional<Strategy> s = strategyFromName(text);
        if (!s)
            throw InputError("Passage.solve strategies[" + std::to_string(i) + "]: '" + text +
                             "' is not a strategy; expected fixed-speed, fixed-rpm, variable-rpm, "
                             "great-circle-fixed-speed or great-circle-fixed-rpm");
        strategies.push_back(*s);
        ++i;
    }
    return strategies;
}

} // namespace

py::object Passage::solve(py::object strategies, py::object timeLimit_h) const
{
    const Voyage& v = prepared_->voyage();
    const double limit = timeLimit_h.is_none() ? v.timeLimit_h : timeLimit_h.cast<double>();
    if (!(limit > 0.0 && std::isfinite(limit)))
        throw InputError("Passage.solve time_limit_h=" + std::to_string(limit) + ": expected a positive number of hours");
    return solveInterruptibly(*prepared_, strategiesOf(strategies, v.strategies), limit);
}

Passage Passage::withDeparture(const std::string& iso) const
{
    const UtcTime departure = requireUtcTime(iso, "Passage.with_departure");
    py::gil_scoped_release released;
    return Passage(prepared_->withDepartureTime(departure.wholeSeconds()));
}

py::object Passage::voyage() const
{
    return toPython(voyageToJson(prepared_->voyage()));
}

} // namespace passage::python

#include "voyage/Voyage.h"

#include "ports/PortList.h"
#include "seaway/SeaPassages.h"

#include "environment/ForecastRole.h"
#include "geo/Geodesy.h"
#include "util/Error.h"
#include "util/JsonInput.h"
#include "util/Utf8.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <type_traits>
#include <variant>

namespace passage::core {

namespace {

template <typename E>
struct EnumName {
    E value;
    const char* name;
};

const EnumName<WeatherDirection> kDirections[] = {
    {WeatherDirection::Head, "head"},       {WeatherDirection::Bow, "bow"},
    {WeatherDirection::Beam, "beam"},       {WeatherDirection::Quarter, "quarter"},
    {WeatherDirection::Following, "following"}, {WeatherDirection::Data, "data"}};
const EnumName<CurrentModel> kCurrentModels[] = {{CurrentModel::Exact, "exact"}, {CurrentModel::PaperLinear, "paper-linear"}};
const EnumName<PowerModel> kPowerModels[] = {{PowerModel::Propeller, "propeller"}, {PowerModel::Paper, "paper"}};
const EnumName<SearchKind> kSearchKinds[] = {
    {SearchKind::Buckets, "buckets"}, {SearchKind::AStar, "astar"}, {SearchKind::Dijkstra, "dijkstra"}, {SearchKind::PaperAStar, "paper-astar"}};
const EnumName<AngleUnit> kAngleUnits[] = {{AngleUnit::Degrees, "degrees"}, {AngleUnit::Radians, "radians"}};
const EnumName<BeaufortSource> kBeaufortSources[] = {
    {BeaufortSource::Auto, "auto"}, {BeaufortSource::Wind, "wind"}, {BeaufortSource::Waves, "waves"}};
const EnumName<BeaufortScale> kBeaufortScales[] = {{BeaufortScale::Band, "band"}, {BeaufortScale::Continuous, "continuous"}};
const EnumName<SeaReading> kSeaReadings[] = {{SeaReading::Distance, "distance"}, {SeaReading::Stage, "stage"}};
const EnumName<OutsideForecast> kOutsideForecast[] = {{OutsideForecast::Error, "error"}, {OutsideForecast::Hold, "hold"}};

template <typename E, size_t N>
std::string enumName(const EnumName<E> (&table)[N], E value)
{
    for (const auto& e : table)
        if (e.value == value)
            return e.name;
    return "?";
}

/// Reads one object of the voyage with the key path for messages, and
/// refuses keys it was not asked about.
class Reader {
public:
    Reader(const nlohmann::json& j, std::string path, std::string where)
        : j_(j), path_(std::move(path)), where_(std::move(where))
    {
        if (!j_.is_object())
            fail("", "expected an object, got " + std::string(j_.type_name()));
    }

    [[noreturn]] void fail(const std::string& key, const std::string& what) const
    {
        throw InputError(where_ + ": " + keyPath(key) + ": " + what);
    }

    std::string keyPath(const std::string& key) const
    {
        if (key.empty())
            return path_.empty() ? "voyage" : path_;
        return path_.empty() ? key : path_ + "." + key;
    }

    /// Whether the object has the key, without counting it as read.
    bool present(const std::string& key) const { return j_.contains(key); }

    bool has(const std::string& key)
    {
        seen_.insert(key);
        return j_.contains(key);
    }

    const nlohmann::json& raw(const std::string& key)
    {
        seen_.insert(key);
        return j_.at(key);
    }

    double number(const std::string& key, double fallback, double lo, double hi, bool required = false)
    {
        if (!has(key)) {
            if (required)
                fail(key, "missing; expected a number in [" + fmt(lo) + ", " + fmt(hi) + "]");
            return fallback;
        }
        const auto& v = j_.at(key);
        if (!v.is_number())
            fail(key, "expected a number, got " + jsonExcerpt(v));
        const double d = v.get<double>();
        if (!(d >= lo && d <= hi))
            fail(key, "expected a number in [" + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(d));
        return d;
    }

    int integer(const std::string& key, int fallback, int lo, int hi)
    {
        if (!has(key))
            return fallback;
        const auto& v = j_.at(key);
        if (!v.is_number_integer())
            fail(key, "expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + jsonExcerpt(v));
        const long long d = v.get<long long>();
        if (d < lo || d > hi)
            fail(key, "expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(d));
        return static_cast<int>(d);
    }

    bool boolean(const std::string& key, bool fallback)
    {
        if (!has(key))
            return fallback;
        const auto& v = j_.at(key);
        if (!v.is_boolean())
            fail(key, "expected true or false, got " + jsonExcerpt(v));
        return v.get<bool>();
    }

    std::string string(const std::string& key, const std::string& fallback)
    {
        if (!has(key))
            return fallback;
        const auto& v = j_.at(key);
        if (!v.is_string())
            fail(key, "expected a string, got " + jsonExcerpt(v));
        return v.get<std::string>();
    }

    template <typename E, size_t N>
    E choice(const std::string& key, E fallback, const EnumName<E> (&table)[N])
    {
        if (!has(key))
            return fallback;
        const auto& v = j_.at(key);
        std::string names;
        for (const auto& e : table)
            names += (names.empty() ? "" : ", ") + std::string("\"") + e.name + "\"";
        if (v.is_string())
            for (const auto& e : table)
                if (v.get<std::string>() == e.name)
                    return e.value;
        fail(key, "expected one of " + names + ", got " + jsonExcerpt(v));
    }

    Reader object(const std::string& key)
    {
        seen_.insert(key);
        return Reader(j_.at(key), keyPath(key), where_);
    }

    /// A reader for each object of an array, with paths "key[i]".
    std::vector<Reader> objects(const std::string& key)
    {
        const auto& v = raw(key);
        if (!v.is_array())
            fail(key, "expected an array of objects, got " + std::string(v.type_name()));
        std::vector<Reader> out;
        for (size_t i = 0; i < v.size(); ++i)
            out.emplace_back(v[i], keyPath(key) + "[" + std::to_string(i) + "]", where_);
        return out;
    }

    /// An array of non-empty strings.
    std::vector<std::string> strings(const std::string& key, std::string_view what)
    {
        if (!has(key))
            return {};
        const auto& v = j_.at(key);
        if (!v.is_array())
            fail(key, "expected an array of " + std::string(what) + ", got " + jsonExcerpt(v));
        std::vector<std::string> out;
        for (size_t i = 0; i < v.size(); ++i) {
            if (!v[i].is_string() || v[i].get<std::string>().empty())
                fail(key + "[" + std::to_string(i) + "]", "expected " + std::string(what) + ", got " + jsonExcerpt(v[i]));
            out.push_back(v[i].get<std::string>());
        }
        return out;
    }

    void finish() const
    {
        for (const auto& [key, value] : j_.items())
            if (!seen_.count(key))
                fail(key, "unknown key");
    }

    static std::string fmt(double d)
    {
        std::ostringstream s;
        s << d;
        return s.str();
    }

private:
    const nlohmann::json& j_;
    std::string path_;
    std::string where_;
    std::set<std::string> seen_;
};

/// A port by its UN/LOCODE ("port") or a named point of the sea passages
/// ("point"): the position is the list's approach point.
Port portByCode(Reader& r, bool isPort)
{
    const std::string key = isPort ? "port" : "point";
    Port p;
    p.code = r.string(key, "");
    if (isPort) {
        const PortEntry* entry = PortList::shipped().byCode(p.code);
        if (!entry)
            r.fail(key, "unknown UN/LOCODE \"" + p.code + "\"; expected a code of " + PortList::shipped().sourceName() +
                            " such as \"CNSHA\" (passage-cli ports NAME finds one)");
        p = portOf(*entry);
    } else {
        const SeaPassages& passages = SeaPassages::shipped();
        const NamedPoint* point = passages.point(p.code);
        if (!point) {
            std::string known;
            for (const NamedPoint& n : passages.points())
                known += (known.empty() ? "" : ", ") + n.id;
            r.fail(key, "unknown point \"" + p.code + "\"; expected one of " + known);
        }
        p = portOf(*point);
    }
    return p;
}

Port readPort(Reader r)
{
    Port p;
    const bool byPort = r.present("port");
    if (byPort || r.present("point")) {
        if (r.present("lat") || r.present("lon"))
            r.fail(byPort ? "port" : "point", "given with lat/lon; expected either a code or a position");
        if (byPort && r.present("point"))
            r.fail("point", "given with port; expected one of them");
        p = portByCode(r, byPort);
        p.name = r.string("name", p.name);
    } else {
        p.name = r.string("name", "");
        p.position.lat_deg = r.number("lat", 0.0, -90.0, 90.0, true);
        p.position.lon_deg = normaliseLongitude(r.number("lon", 0.0, -180.0, 360.0, true));
    }
    p.asGiven = r.boolean("as_given", false);
    r.finish();
    return p;
}

nlohmann::json portToJson(const Port& p)
{
    const bool isPort = !p.code.empty() && PortList::shipped().byCode(p.code);
    nlohmann::json j = p.code.empty() ? nlohmann::json{{"name", p.name}, {"lat", p.position.lat_deg}, {"lon", p.position.lon_deg}}
                                      : nlohmann::json{{isPort ? "port" : "point", p.code}, {"name", p.name}};
    if (p.asGiven)
        j["as_given"] = true;
    return j;
}

Range readRange(Reader r, const Range& fallback, double lo, double hi)
{
    Range out = fallback;
    out.min = r.number("min", fallback.min, lo, hi);
    out.max = r.number("max", fallback.max, lo, hi);
    out.step = r.number("step", fallback.step, 1e-6, hi);
    if (out.max < out.min)
        r.fail("max", "expected max ≥ min (" + Reader::fmt(out.min) + "), got " + Reader::fmt(out.max));
    if ((out.max - out.min) / out.step > 20000.0)
        r.fail("step", "too fine: more than 20000 levels between min and max");
    r.finish();
    return out;
}


// The keys each environment reads (index = EnvironmentSource's alternative);
// "source" and the sampling keys are read by all.
constexpr std::size_t kPaperIndex = 0, kCalmIndex = 1, kFilesIndex = 2;
constexpr const char* kSourceNames[] = {"paper", "calm", "files"};
struct SourceKey {
    const char* key;
    std::size_t source;
};
constexpr SourceKey kSourceKeys[] = {{"bn_angle_unit", kPaperIndex},  {"current_speed_mps", kPaperIndex},
                                     {"gyre", kPaperIndex},           {"files", kFilesIndex},
                                     {"variables", kFilesIndex},      {"bn_from", kFilesIndex},
                                     {"beaufort_scale", kFilesIndex}, {"outside_forecast", kFilesIndex}};

/// The source an environment object without "source" implies: "files" when
/// it has a key only forecast files read, otherwise "paper" (the default).
/// Keys of both is an error: which one was meant cannot be told.
std::size_t impliedSource(const Reader& e)
{
    const char* paperKey = nullptr;
    const char* filesKey = nullptr;
    for (const auto& k : kSourceKeys) {
        if (!e.present(k.key))
            continue;
        const char*& first = k.source == kPaperIndex ? paperKey : filesKey;
        if (!first)
            first = k.key;
    }
    if (paperKey && filesKey)
        e.fail("", std::string("has \"") + paperKey + "\" (read only by source \"paper\") and \"" + filesKey +
                       "\" (read only by source \"files\") but no \"source\"; expected \"source\" and the keys of that source only");
    return filesKey ? kFilesIndex : kPaperIndex;
}

std::size_t readSource(Reader& e)
{
    if (!e.present("source"))
        return impliedSource(e);
    const std::string name = e.string("source", "");
    for (std::size_t i = 0; i < std::size(kSourceNames); ++i)
        if (name == kSourceNames[i])
            return i;
    e.fail("source", "expected \"paper\", \"calm\" or \"files\", got \"" + name + "\"");
}

void refuseKeysOfOtherSources(const Reader& e, std::size_t source)
{
    for (const auto& k : kSourceKeys)
        if (k.source != source && e.present(k.key))
            e.fail(k.key, std::string("read only by source \"") + kSourceNames[k.source] + "\"; this environment is \"" +
                              kSourceNames[source] + "\"");
}

PaperFieldSettings readPaperField(Reader& e)
{
    PaperFieldSettings p;
    p.bnAngleUnit = e.choice("bn_angle_unit", p.bnAngleUnit, kAngleUnits);
    p.currentSpeed_mps = e.number("current_speed_mps", p.currentSpeed_mps, 0.0, 10.0);
    if (e.has("gyre")) {
        Reader g = e.object("gyre");
        p.gyreCentreLat_deg = g.number("centre_lat", p.gyreCentreLat_deg, -90.0, 90.0);
        p.gyreCentreLon_deg = g.number("centre_lon", p.gyreCentreLon_deg, -180.0, 360.0);
        p.gyreSemiAxisLon_deg = g.number("semi_axis_lon_deg", p.gyreSemiAxisLon_deg, 0.1, 180.0);
        p.gyreSemiAxisLat_deg = g.number("semi_axis_lat_deg", p.gyreSemiAxisLat_deg, 0.1, 90.0);
        g.finish();
    }
    return p;
}

std::map<ForecastRole, std::string> readForecastVariables(Reader& e)
{
    std::map<ForecastRole, std::string> out;
    const auto& vars = e.raw("variables");
    if (!vars.is_object())
        e.fail("variables", "expected an object such as {\"wind_u\": \"UGRD\"}, got " + jsonExcerpt(vars));
    for (const auto& [key, value] : vars.items()) {
        const auto role = roleFromKey(key);
        if (!role)
            e.fail("variables." + key, "unknown key; expected one of " + allRoleKeys());
        if (!value.is_string() || value.get<std::string>().empty())
            e.fail("variables." + key, "expected a variable name (string), got " + jsonExcerpt(value));
        out[*role] = value.get<std::string>();
    }
    return out;
}

ForecastFilesSettings readForecastFiles(Reader& e)
{
    ForecastFilesSettings f;
    if (!e.has("files"))
        e.fail("files", "missing; expected a list of forecast files for source \"files\"");
    const auto& files = e.raw("files");
    if (!files.is_array() || files.empty())
        e.fail("files", "expected a non-empty list of forecast file names, got " + jsonExcerpt(files));
    for (const auto& name : files) {
        if (!name.is_string() || name.get<std::string>().empty())
            e.fail("files", "expected file names (strings), found " + jsonExcerpt(name));
        f.files.push_back(name.get<std::string>());
    }
    if (e.has("variables"))
        f.variables = readForecastVariables(e);
    f.bnFrom = e.choice("bn_from", f.bnFrom, kBeaufortSources);
    f.beaufortScale = e.choice("beaufort_scale", f.beaufortScale, kBeaufortScales);
    f.outsideForecast = e.choice("outside_forecast", f.outsideForecast, kOutsideForecast);
    return f;
}

/// "sampling" and the keys of the reading chosen: the stage reading samples
/// each stage part once, so a spacing or a count of pieces is an error there.
void readSeaSampling(Reader& e, EnvironmentSettings& out)
{
    out.sampling = e.choice("sampling", out.sampling, kSeaReadings);
    if (out.sampling == SeaReading::Stage) {
        for (const char* key : {"sample_spacing_nm", "samples_per_leg"})
            if (e.present(key))
                e.fail(key, "is read only with \"sampling\": \"distance\"; \"stage\" reads the sea once per stage "
                            "part (model.md §6), expected no such key");
        return;
    }
    out.sampleSpacing_nm = e.number("sample_spacing_nm", out.sampleSpacing_nm, 0.01, 10000.0);
    out.samplesPerLeg = e.integer("samples_per_leg", out.samplesPerLeg, 1, 50);
}

/// "environment": the source chosen (or implied by "files"), only its keys.
EnvironmentSettings readEnvironment(Reader e)
{
    EnvironmentSettings out;
    const std::size_t source = readSource(e);
    refuseKeysOfOtherSources(e, source);
    if (source == kPaperIndex)
        out.field = readPaperField(e);
    else if (source == kCalmIndex)
        out.field = CalmSettings{};
    else
        out.field = readForecastFiles(e);
    readSeaSampling(e, out);
    e.finish();
    return out;
}

nlohmann::json paperFieldToJson(const PaperFieldSettings& p)
{
    return {{"bn_angle_unit", enumName(kAngleUnits, p.bnAngleUnit)},
            {"current_speed_mps", p.currentSpeed_mps},
            {"gyre",
             {{"centre_lat", p.gyreCentreLat_deg},
              {"centre_lon", p.gyreCentreLon_deg},
              {"semi_axis_lon_deg", p.gyreSemiAxisLon_deg},
              {"semi_axis_lat_deg", p.gyreSemiAxisLat_deg}}}};
}

nlohmann::json forecastFilesToJson(const ForecastFilesSettings& f)
{
    nlohmann::json j = {{"files", f.files},
                        {"bn_from", enumName(kBeaufortSources, f.bnFrom)},
                        {"beaufort_scale", enumName(kBeaufortScales, f.beaufortScale)},
                        {"outside_forecast", enumName(kOutsideForecast, f.outsideForecast)}};
    if (!f.variables.empty()) {
        nlohmann::json vars = nlohmann::json::object();
        for (const auto& [role, name] : f.variables)
            vars[std::string(roleKey(role))] = name;
        j["variables"] = vars;
    }
    return j;
}

/// Only the chosen source's keys, so that the file reads back the same.
nlohmann::json environmentToJson(const EnvironmentSettings& e)
{
    nlohmann::json j = std::visit(
        [](const auto& field) -> nlohmann::json {
            using T = std::decay_t<decltype(field)>;
            if constexpr (std::is_same_v<T, PaperFieldSettings>)
                return paperFieldToJson(field);
            else if constexpr (std::is_same_v<T, ForecastFilesSettings>)
                return forecastFilesToJson(field);
            else
                return nlohmann::json::object();
        },
        e.field);
    j["source"] = std::string(e.sourceName());
    j["sampling"] = enumName(kSeaReadings, e.sampling);
    if (e.sampling == SeaReading::Distance) {
        j["sample_spacing_nm"] = e.sampleSpacing_nm;
        j["samples_per_leg"] = e.samplesPerLeg;
    }
    return j;
}

UtcTime readDepartureTime(Reader& r)
{
    const auto& value = r.raw("departure_time");
    const std::string text = value.is_string() ? value.get<std::string>() : value.dump();
    if (value.is_string())
        if (const auto t = parseUtcTime(text))
            return *t;
    r.fail("departure_time", "'" + text +
                                 "' is not an ISO 8601 UTC time; expected YYYY-MM-DDTHH:MM[:SS[.s]] with Z or "
                                 "±HH:MM, e.g. 2026-06-01T00:00:00Z");
}

/// --set environment.source=X switches the variant: the keys the old
/// source read are dropped, so that a preset's paper keys do not make a
/// files environment invalid.
void dropKeysOfOldSource(nlohmann::json& environment, const nlohmann::json& newSource)
{
    std::size_t old = kPaperIndex;
    if (const auto s = environment.find("source"); s != environment.end() && s->is_string()) {
        for (std::size_t i = 0; i < std::size(kSourceNames); ++i)
            if (*s == kSourceNames[i])
                old = i;
    } else {
        for (const auto& k : kSourceKeys)
            if (k.source == kFilesIndex && environment.contains(k.key))
                old = kFilesIndex;
    }
    if (newSource.is_string() && newSource == kSourceNames[old])
        return;
    for (const auto& k : kSourceKeys)
        if (k.source == old)
            environment.erase(k.key);
    // The stage reading is the paper's way of reading its own field: a
    // preset switched to forecast files reads them along the way.
    if (old == kPaperIndex && environment.value("sampling", "") == "stage")
        environment.erase("sampling");
}

} // namespace

std::string_view beaufortSourceName(BeaufortSource source)
{
    for (const auto& e : kBeaufortSources)
        if (e.value == source)
            return e.name;
    return "none";
}

std::optional<BeaufortSource> beaufortSourceFromName(std::string_view name)
{
    for (const auto& e : kBeaufortSources)
        if (name == e.name)
            return e.value;
    return std::nullopt;
}

namespace {

void readEnds(Reader& r, Voyage& v)
{
    if (!r.has("departure"))
        r.fail("departure", "missing; expected {\"name\", \"lat\", \"lon\"}");
    v.departure = readPort(r.object("departure"));
    if (!r.has("arrival"))
        r.fail("arrival", "missing; expected {\"name\", \"lat\", \"lon\"}");
    v.arrival = readPort(r.object("arrival"));
    if (geodesicInverse(v.departure.position, v.arrival.position).distance_m < kMetresPerNauticalMile)
        r.fail("arrival", "is the same place as the departure (less than 1 nm apart); expected two different ports");
    if (r.has("via"))
        for (Reader point : r.objects("via"))
            v.via.push_back(readPort(point));
}

SeaRouteSettings readSeaRoute(Reader r)
{
    SeaRouteSettings s;
    s.closed = r.strings("closed", "a canal or strait id such as \"suez\"");
    s.closedAreas = r.strings("closed_areas", "the path of a polygon file");
    r.finish();
    return s;
}

std::vector<Strategy> readStrategies(Reader& r)
{
    if (!r.has("strategies"))
        return allStrategies();
    const auto& s = r.raw("strategies");
    if (!s.is_array() || s.empty())
        r.fail("strategies", "expected a non-empty array of strategy names");
    std::vector<Strategy> strategies;
    for (const auto& name : s) {
        const std::optional<Strategy> strategy = name.is_string() ? strategyFromName(name.get<std::string>()) : std::nullopt;
        if (!strategy)
            r.fail("strategies", "unknown strategy " + jsonExcerpt(name) + "; expected any of " + allStrategyNamesText());
        if (std::find(strategies.begin(), strategies.end(), *strategy) != strategies.end())
            r.fail("strategies", "strategy " + jsonExcerpt(name) + " listed twice");
        strategies.push_back(*strategy);
    }
    return strategies;
}

/// A key left out stays unset: the grid is then sized from the base route's
/// length (grid/GridSizing.h).
GridSettings readGrid(Reader g, GridSettings grid)
{
    if (g.has("stages"))
        grid.stages = g.integer("stages", 0, 1, 2000);
    if (g.has("lateral_nodes"))
        grid.lateralNodes = g.integer("lateral_nodes", 0, 0, 500);
    if (g.has("lateral_spacing_nm"))
        grid.lateralSpacing_nm = g.number("lateral_spacing_nm", 0.0, 0.01, 600.0);
    grid.maxLateralStep = g.integer("max_lateral_step", grid.maxLateralStep, 0, 100);
    g.finish();
    return grid;
}

SpeedLossSettings readSpeedLoss(Reader s, SpeedLossSettings loss)
{
    loss.cformK = s.number("cform_k", loss.cformK, 1e-3, 1e6);
    loss.weatherDirection = s.choice("weather_direction", loss.weatherDirection, kDirections);
    loss.clipGain = s.boolean("clip_gain", loss.clipGain);
    s.finish();
    return loss;
}

/// "eta_curve": {"from_h", "to_h", "step_h"}, all required, from < to, at
/// most 2000 points (each is a time limit the curve reports).
EtaCurveSettings readEtaCurve(Reader c)
{
    EtaCurveSettings curve;
    curve.from_h = c.number("from_h", 0.0, 1e-3, 24.0 * 366.0, true);
    curve.to_h = c.number("to_h", 0.0, 1e-3, 24.0 * 366.0, true);
    curve.step_h = c.number("step_h", 0.0, 0.01, 24.0 * 366.0, true);
    if (curve.to_h <= curve.from_h)
        c.fail("to_h", "expected more than from_h (" + Reader::fmt(curve.from_h) + " h), got " + Reader::fmt(curve.to_h));
    if ((curve.to_h - curve.from_h) / curve.step_h > 2000.0)
        c.fail("step_h", "expected at most 2000 steps from from_h to to_h, got " +
                             Reader::fmt(std::floor((curve.to_h - curve.from_h) / curve.step_h)));
    c.finish();
    return curve;
}

SeaLimits readLimits(Reader l)
{
    SeaLimits limits;
    if (l.has("max_beaufort"))
        limits.maxBeaufort = l.number("max_beaufort", 12.0, 0.0, 12.0);
    if (l.has("max_wave_height_m"))
        limits.maxWaveHeight_m = l.number("max_wave_height_m", 30.0, 0.0, 30.0);
    l.finish();
    return limits;
}

RefinementSettings readRefinement(Reader f)
{
    RefinementSettings refinement;
    refinement.maxRounds = f.integer("max_rounds", refinement.maxRounds, 0, 10);
    refinement.tolerance_pct = f.number("tolerance_pct", refinement.tolerance_pct, 0.0, 100.0);
    f.finish();
    return refinement;
}

/// The model choices and the solve's settings: current, power, search, SFOC,
/// gap, the fixed-speed policy at the rpm limit.
void readModelChoices(Reader& r, Voyage& v)
{
    v.currentModel = r.choice("current_model", v.currentModel, kCurrentModels);
    v.powerModel = r.choice("power_model", v.powerModel, kPowerModels);
    v.search = r.choice("search", v.search, kSearchKinds);
    v.sfoc_g_per_kWh = r.number("sfoc_g_per_kwh", v.sfoc_g_per_kWh, 1.0, 1000.0);
    v.optimalityGap_pct = r.number("optimality_gap_pct", v.optimalityGap_pct, 0.0, 5.0);
    const std::string policy = r.string("fixed_speed_at_rpm_limit", v.fixedSpeedClampAtRpmLimit ? "clamp" : "infeasible");
    if (policy != "clamp" && policy != "infeasible")
        r.fail("fixed_speed_at_rpm_limit", "expected \"clamp\" or \"infeasible\", got \"" + policy + "\"");
    v.fixedSpeedClampAtRpmLimit = policy == "clamp";
}

void readLand(Reader& r, Voyage& v)
{
    v.land = r.string("land", v.land);
    if (v.land.empty())
        r.fail("land", "expected \"none\", \"default\" or the path of a vector file, got an empty string");
    v.landSafetyDistance_nm = r.number("land_safety_distance_nm", v.landSafetyDistance_nm, 0.0, 200.0);
}

/// What no single key shows: the rpm range must give the ship a calm-water
/// speed, and lie where its curves were fitted (unless it extrapolates).
void requireShipCanSail(const Voyage& v, const std::string& where)
{
    for (double rpm : {v.rpm.min, v.rpm.max})
        if (!(v.ship.calmSpeed_mps(rpm / 60.0) > 0.0))
            throw InputError(where + ": rpm: the ship's calm-water speed at " + Reader::fmt(rpm) +
                             " rpm is not positive; expected an rpm range where the ship moves");
    requireFittedRanges(v.ship, shipDuty(v), where);
}

} // namespace

Voyage voyageFromJson(const nlohmann::json& doc, const std::string& where)
{
    Reader r(doc, "", where);
    Voyage v;
    v.preset = r.string("preset", "");
    readEnds(r, v);
    v.timeLimit_h = r.number("time_limit_h", v.timeLimit_h, 1e-3, 24.0 * 366.0, true);
    if (r.has("ship"))
        v.ship = shipFromJson(r.raw("ship"), where + ": ship");
    v.strategies = readStrategies(r);
    if (r.has("speed_kn"))
        v.speed_kn = readRange(r.object("speed_kn"), v.speed_kn, 0.1, 60.0);
    if (r.has("rpm"))
        v.rpm = readRange(r.object("rpm"), v.rpm, 1.0, 1000.0);
    if (r.has("grid"))
        v.grid = readGrid(r.object("grid"), v.grid);
    if (r.has("environment"))
        v.environment = readEnvironment(r.object("environment"));
    // model.md §3: with real data the direction comes from the data; the
    // presets' head sea is only the default of the analytic fields.
    if (v.environment.files())
        v.speedLoss.weatherDirection = WeatherDirection::Data;
    if (r.has("speed_loss"))
        v.speedLoss = readSpeedLoss(r.object("speed_loss"), v.speedLoss);
    readModelChoices(r, v);
    if (r.has("departure_time"))
        v.departureTime = readDepartureTime(r);
    readLand(r, v);
    if (r.has("sea_route"))
        v.seaRoute = readSeaRoute(r.object("sea_route"));
    if (r.has("limits"))
        v.limits = readLimits(r.object("limits"));
    if (r.has("eta_curve"))
        v.etaCurve = readEtaCurve(r.object("eta_curve"));
    if (r.has("refinement"))
        v.refinement = readRefinement(r.object("refinement"));
    v.maxWork = r.number("max_work", v.maxWork, 1.0, 1.0e15);
    r.finish();
    requireShipCanSail(v, where);
    return v;
}

nlohmann::json voyageToJson(const Voyage& v)
{
    nlohmann::json j;
    if (!v.preset.empty())
        j["preset"] = v.preset;
    j["departure"] = portToJson(v.departure);
    j["arrival"] = portToJson(v.arrival);
    if (!v.via.empty()) {
        j["via"] = nlohmann::json::array();
        for (const Port& p : v.via)
            j["via"].push_back(portToJson(p));
    }
    j["time_limit_h"] = v.timeLimit_h;
    j["ship"] = shipToJson(v.ship);
    nlohmann::json strategies = nlohmann::json::array();
    for (Strategy s : v.strategies)
        strategies.push_back(std::string(strategyName(s)));
    j["strategies"] = strategies;
    j["speed_kn"] = {{"min", v.speed_kn.min}, {"max", v.speed_kn.max}, {"step", v.speed_kn.step}};
    j["rpm"] = {{"min", v.rpm.min}, {"max", v.rpm.max}, {"step", v.rpm.step}};
    nlohmann::json grid = {{"max_lateral_step", v.grid.maxLateralStep}};
    if (v.grid.stages)
        grid["stages"] = *v.grid.stages;
    if (v.grid.lateralNodes)
        grid["lateral_nodes"] = *v.grid.lateralNodes;
    if (v.grid.lateralSpacing_nm)
        grid["lateral_spacing_nm"] = *v.grid.lateralSpacing_nm;
    j["grid"] = grid;
    j["environment"] = environmentToJson(v.environment);
    j["speed_loss"] = {{"cform_k", v.speedLoss.cformK},
                       {"weather_direction", enumName(kDirections, v.speedLoss.weatherDirection)},
                       {"clip_gain", v.speedLoss.clipGain}};
    j["current_model"] = enumName(kCurrentModels, v.currentModel);
    j["power_model"] = enumName(kPowerModels, v.powerModel);
    j["search"] = enumName(kSearchKinds, v.search);
    j["sfoc_g_per_kwh"] = v.sfoc_g_per_kWh;
    j["optimality_gap_pct"] = v.optimalityGap_pct;
    j["fixed_speed_at_rpm_limit"] = v.fixedSpeedClampAtRpmLimit ? "clamp" : "infeasible";
    if (v.departureTime)
        j["departure_time"] = formatUtcTime(*v.departureTime);
    j["land"] = v.land;
    j["land_safety_distance_nm"] = v.landSafetyDistance_nm;
    j["sea_route"] = {{"closed", v.seaRoute.closed}, {"closed_areas", v.seaRoute.closedAreas}};
    // Always written (empty = no limit) so that --set limits.max_beaufort=7
    // finds its parent key on a saved voyage or a preset.
    nlohmann::json limits = nlohmann::json::object();
    if (v.limits.maxBeaufort)
        limits["max_beaufort"] = *v.limits.maxBeaufort;
    if (v.limits.maxWaveHeight_m)
        limits["max_wave_height_m"] = *v.limits.maxWaveHeight_m;
    j["limits"] = limits;
    if (v.etaCurve.enabled())
        j["eta_curve"] = {{"from_h", v.etaCurve.from_h}, {"to_h", v.etaCurve.to_h}, {"step_h", v.etaCurve.step_h}};
    j["refinement"] = {{"max_rounds", v.refinement.maxRounds}, {"tolerance_pct", v.refinement.tolerance_pct}};
    if (v.maxWork != kDefaultMaxWork)
        j["max_work"] = v.maxWork;
    return j;
}

std::vector<std::string> voyagePresetNames() { return {"paper", "paper-smooth"}; }

nlohmann::json voyagePresetJson(const std::string& name)
{
    if (name != "paper" && name != "paper-smooth")
        throw InputError("preset: unknown preset '" + name + "'; expected \"paper\" or \"paper-smooth\"");
    Voyage v;
    v.preset = name;
    v.departure = {"Tokyo", {34.80, 140.20}};
    v.arrival = {"San Francisco", {37.75, -122.70}};
    v.strategies = allStrategies();
    v.grid = paperGridSettings();
    // The paper solved its grid once: the presets print its figures.
    v.refinement.maxRounds = 0;
    // The paper read one sea per stage; the smooth reading is physical and
    // reads the sea along the way.
    v.environment.sampling = name == "paper" ? SeaReading::Stage : SeaReading::Distance;
    if (name == "paper-smooth") {
        v.speedLoss.cformK = 22.0;
        std::get<PaperFieldSettings>(v.environment.field).bnAngleUnit = AngleUnit::Degrees;
    }
    nlohmann::json j = voyageToJson(v);
    j["ship"] = "7000teu-paper";
    return j;
}

nlohmann::json readVoyageFile(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError("voyage file '" + path + "': cannot be opened for reading");
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    if (text.find_first_not_of(" \t\r\n") == std::string::npos)
        throw InputError("voyage file '" + path + "': the file is empty; expected a JSON object");
    nlohmann::json doc = parseJsonInput(text, "voyage file '" + path + "'");
    // --set and the voyage's keys work on an object; a number or an array
    // at the top (found by fuzz_voyage) made --set an exit 1 "internal error".
    if (!doc.is_object())
        throw InputError("voyage file '" + path + "': the top level is " + std::string(doc.type_name()) +
                         "; expected a JSON object of voyage keys, e.g. {\"time_limit_h\": 240}");
    return doc;
}

/// --set departure.port=CNSHA replaces the position the file or preset gave
/// (and its name) by the port's; --set departure.lat=... keeps working on a
/// position given by lat/lon.
void dropOtherWayOfGivingThePort(nlohmann::json& port, const std::string& key)
{
    for (const char* other : {"lat", "lon", "name", "port", "point"})
        if (key != other)
            port.erase(other);
}

void applySetting(nlohmann::json& doc, const std::string& setting)
{
    const auto eq = setting.find('=');
    if (eq == std::string::npos || eq == 0)
        throw InputError("--set '" + setting + "': expected KEY=VALUE, e.g. grid.stages=80");
    const std::string key = setting.substr(0, eq);
    const std::string text = setting.substr(eq + 1);
    // A bare word is stored as a JSON string, which must be UTF-8: other
    // bytes (found by fuzz_voyage) made writing the plan JSON throw later.
    requireUtf8(key, "--set: the key", "type it in a UTF-8 terminal; keys are ASCII, e.g. grid.stages");
    requireUtf8(text, "--set '" + quotedExcerpt(key) + "': the value",
                "type it in a UTF-8 terminal, or check the shell's locale (LANG)");
    nlohmann::json value;
    try {
        value = parseJsonInput(text, "--set '" + quotedExcerpt(key) + "'");
    } catch (const InputError&) {
        // An object, an array, a string or a number was meant as JSON: its
        // error (depth, duplicate key, 1e400) stands.
        static const std::regex jsonNumber(R"(\s*-?[0-9]+(\.[0-9]+)?([eE][+-]?[0-9]+)?\s*)");
        const auto first = text.find_first_not_of(" \t\r\n");
        if ((first != std::string::npos && std::string("{[\"").find(text[first]) != std::string::npos) ||
            std::regex_match(text, jsonNumber))
            throw;
        value = text; // a bare word such as radians, paper-astar or 2026-06-01T00:00:00Z
    }
    nlohmann::json* node = &doc;
    std::string path;
    size_t start = 0;
    if (!doc.is_object())
        throw InputError("--set '" + quotedExcerpt(setting) + "': the voyage is " + std::string(doc.type_name()) +
                         ", not an object of keys");
    while (true) {
        const auto dot = key.find('.', start);
        const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
        if (part.empty())
            throw InputError("--set '" + setting + "': empty part in key '" + key + "'");
        path += (path.empty() ? "" : ".") + part;
        if (dot == std::string::npos) {
            if (!node->is_object())
                throw InputError("--set '" + setting + "': '" + path + "' is inside a value that is not an object");
            if (path == "environment.source")
                dropKeysOfOldSource(*node, value);
            if (path == "departure.port" || path == "arrival.port" || path == "departure.point" ||
                path == "arrival.point")
                dropOtherWayOfGivingThePort(*node, part);
            (*node)[part] = value;
            return;
        }
        if (node->is_object() && !node->contains(part)) {
            // A section the file leaves out (limits, grid, ship, ...) is
            // created, as every effective voyage has it; anything else is unknown.
            static const nlohmann::json sections = voyageToJson(voyageFromJson(voyagePresetJson("paper"), "paper"));
            // RFC 6901 escapes: a key holding '~' or '/' (found by fuzz_voyage)
            // made json_pointer throw, an exit 1 "internal error".
            std::string slashed;
            for (const char c : path)
                slashed += c == '.' ? std::string("/") : c == '~' ? std::string("~0") : c == '/' ? std::string("~1")
                                                                                           : std::string(1, c);
            const nlohmann::json::json_pointer pointer("/" + slashed);
            const bool optionalSection = path == "eta_curve"; // written only when asked for
            if (!optionalSection && (!sections.contains(pointer) || !sections.at(pointer).is_object()))
                throw InputError("--set '" + quotedExcerpt(setting) + "': unknown key '" + quotedExcerpt(path) + "'");
            (*node)[part] = nlohmann::json::object();
        }
        nlohmann::json& next = (*node)[part];
        if (next.is_string() && part == "ship")
            next = nlohmann::json{{"preset", next.get<std::string>()}};
        if (!next.is_object())
            throw InputError("--set '" + setting + "': '" + path + "' is not an object, so it has no key '" +
                             key.substr(dot + 1) + "'");
        node = &next;
        start = dot + 1;
    }
}

} // namespace passage::core

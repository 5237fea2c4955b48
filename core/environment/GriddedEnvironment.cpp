#include "environment/GriddedEnvironment.h"

#include "environment/Beaufort.h"
#include "environment/ForecastFile.h"
#include "environment/Sha256.h"
#include "util/Error.h"
#include "util/NumberFormat.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <set>
#include <tuple>

namespace passage::core {

struct GriddedEnvironment::Loaded {
    ForecastRole role;
    std::string file;
    ForecastVariable variable;
    GriddedField field;
};

namespace {

constexpr double kInfinityTime = std::numeric_limits<double>::infinity();

/// Meteorological convention: the bearing a wind (u east, v north) blows
/// from, [0, 360).
double windFromBearing(double u, double v) { return normaliseBearing(std::atan2(-u, -v) * kRadToDeg); }

std::size_t roleIndex(ForecastRole role) { return static_cast<std::size_t>(role); }

std::string fileName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

std::string roleGroup(ForecastRole role)
{
    switch (role) {
    case ForecastRole::WindU:
    case ForecastRole::WindV: return "wind";
    case ForecastRole::WaveHeight: return "wave height";
    case ForecastRole::WaveDirection: return "wave direction";
    case ForecastRole::WavePeriod: return "wave period";
    default: return "current";
    }
}

struct Choice {
    int file = -1;
    const ForecastVariable* variable = nullptr;
    int score = 0;
};
using ChoiceArray = std::array<Choice, kForecastRoleCount>;

/// The best-scoring variable for a role in one file (lowest positive score).
Choice bestIn(const std::vector<ForecastFile>& files, int f, ForecastRole role)
{
    Choice best;
    for (const ForecastVariable& v : files[static_cast<std::size_t>(f)].variables()) {
        const int score = roleMatch(v, role);
        if (score > 0 && (best.score == 0 || score < best.score))
            best = {f, &v, score};
    }
    return best;
}

Choice bestAnywhere(const std::vector<ForecastFile>& files, ForecastRole role, int preferredFile = -1)
{
    if (preferredFile >= 0) {
        if (Choice c = bestIn(files, preferredFile, role); c.variable)
            return c;
    }
    Choice best;
    for (int f = 0; f < static_cast<int>(files.size()); ++f) {
        Choice c = bestIn(files, f, role);
        if (c.variable && (best.score == 0 || c.score < best.score))
            best = c;
    }
    return best;
}

/// A U/V pair from the one file that has the best pair.
std::pair<Choice, Choice> bestPair(const std::vector<ForecastFile>& files, ForecastRole u, ForecastRole v)
{
    std::pair<Choice, Choice> best;
    int bestScore = 0;
    for (int f = 0; f < static_cast<int>(files.size()); ++f) {
        Choice cu = bestIn(files, f, u), cv = bestIn(files, f, v);
        if (!cu.variable || !cv.variable)
            continue;
        const int score = std::max(cu.score, cv.score);
        if (bestScore == 0 || score < bestScore) {
            best = {cu, cv};
            bestScore = score;
        }
    }
    return best;
}

std::string holdings(const std::vector<ForecastFile>& files)
{
    std::string text;
    for (const ForecastFile& f : files) {
        if (!text.empty())
            text += "; ";
        text += f.path() + " holds " + f.variableList();
    }
    return text;
}

std::vector<ForecastFile> openFiles(const std::vector<std::string>& paths)
{
    if (paths.empty())
        throw InputError("environment.files: no forecast file given; expected at least one GRIB or NetCDF file");
    std::vector<ForecastFile> files;
    for (const std::string& path : paths)
        files.push_back(ForecastFile::open(path));
    return files;
}

/// The variables environment.variables names, each from the first file that
/// holds it.
void chooseNamedVariables(const std::vector<ForecastFile>& files, const std::map<ForecastRole, std::string>& names,
                          ChoiceArray& chosen)
{
    for (const auto& [role, name] : names) {
        Choice& c = chosen[roleIndex(role)];
        for (int f = 0; f < static_cast<int>(files.size()) && !c.variable; ++f) {
            if (const ForecastVariable* v = files[static_cast<std::size_t>(f)].find(name))
                c = {f, v, 1};
        }
        if (!c.variable)
            throw InputError("environment.variables." + std::string(roleKey(role)) + ": no variable '" + name +
                             "' in the forecast files (" + holdings(files) + ")");
    }
}

/// Both components from one file when any file has both; else each from
/// wherever it is (e.g. u10.nc and v10.nc), and a lone component not at all.
std::pair<Choice, Choice> recogniseUnnamedPair(const std::vector<ForecastFile>& files, ForecastRole u, ForecastRole v,
                                               std::vector<std::string>& notes)
{
    auto [cu, cv] = bestPair(files, u, v);
    if (cu.variable)
        return {cu, cv};
    cu = bestAnywhere(files, u);
    cv = bestAnywhere(files, v);
    if (cu.variable && cv.variable) {
        notes.push_back(roleGroup(u) + ": " + cu.variable->name + " from " +
                        fileName(files[static_cast<std::size_t>(cu.file)].path()) + " and " + cv.variable->name +
                        " from " + fileName(files[static_cast<std::size_t>(cv.file)].path()));
    } else if (cu.variable || cv.variable) {
        // Planning on without it would sail the voyage in calm water or
        // still sea and say nothing: a file cut short or a component left
        // out of a download is refused.
        const Choice& found = cu.variable ? cu : cv;
        throw InputError(files[static_cast<std::size_t>(found.file)].path() + ": " + roleGroup(u) + " component " +
                         found.variable->name + " (" + std::string(roleKey(cu.variable ? u : v)) + ") found without its other "
                         "component " + std::string(roleKey(cu.variable ? v : u)) + " in any forecast file; expected both U and V "
                         "(" + holdings(files) + ")");
    }
    return {cu, cv};
}

/// The U/V components of a vector (wind, current) that are not both named:
/// recognised, preferring the named component's file.
void recognisePair(const std::vector<ForecastFile>& files, const std::map<ForecastRole, std::string>& names,
                   ForecastRole u, ForecastRole v, ChoiceArray& chosen, std::vector<std::string>& notes)
{
    const bool namedU = names.count(u) > 0, namedV = names.count(v) > 0;
    if (!namedU && !namedV)
        std::tie(chosen[roleIndex(u)], chosen[roleIndex(v)]) = recogniseUnnamedPair(files, u, v, notes);
    else if (!namedU)
        chosen[roleIndex(u)] = bestAnywhere(files, u, chosen[roleIndex(v)].file);
    else if (!namedV)
        chosen[roleIndex(v)] = bestAnywhere(files, v, chosen[roleIndex(u)].file);
    if (namedU != namedV && (!chosen[roleIndex(u)].variable || !chosen[roleIndex(v)].variable))
        throw InputError("environment.variables: " + std::string(roleKey(namedU ? u : v)) +
                         " is named but no file holds a matching " + std::string(roleKey(namedU ? v : u)) +
                         "; name it too (" + holdings(files) + ")");
}

/// A variable for every role the files provide: the named ones, then the
/// recognised ones (ForecastRole.h). Notes say where a pair was split.
ChoiceArray recogniseVariables(const std::vector<ForecastFile>& files, const std::map<ForecastRole, std::string>& names,
                               std::vector<std::string>& notes)
{
    ChoiceArray chosen;
    chooseNamedVariables(files, names, chosen);
    recognisePair(files, names, ForecastRole::WindU, ForecastRole::WindV, chosen, notes);
    recognisePair(files, names, ForecastRole::CurrentU, ForecastRole::CurrentV, chosen, notes);
    if (!names.count(ForecastRole::WaveHeight))
        chosen[roleIndex(ForecastRole::WaveHeight)] = bestAnywhere(files, ForecastRole::WaveHeight);
    // Direction and period from the wave-height file when it has them: one
    // wave model's sea, not a mix.
    for (ForecastRole role : {ForecastRole::WaveDirection, ForecastRole::WavePeriod})
        if (!names.count(role))
            chosen[roleIndex(role)] = bestAnywhere(files, role, chosen[roleIndex(ForecastRole::WaveHeight)].file);
    return chosen;
}

/// The files that provide a variable. A file that contributes nothing is
/// most likely a mistake in the list: refused when nothing in it was
/// recognised, noted when others matched better.
std::set<int> requireEveryFileUseful(const std::vector<ForecastFile>& files, const ChoiceArray& chosen,
                                     std::vector<std::string>& notes)
{
    std::set<int> usedFiles;
    for (const Choice& c : chosen)
        if (c.variable)
            usedFiles.insert(c.file);
    for (int f = 0; f < static_cast<int>(files.size()); ++f) {
        if (usedFiles.count(f))
            continue;
        bool recognised = false;
        for (ForecastRole role : kAllForecastRoles)
            recognised = recognised || bestIn(files, f, role).variable;
        const ForecastFile& file = files[static_cast<std::size_t>(f)];
        if (!recognised)
            throw InputError(file.path() + ": no wind, wave or current variable recognised (holds " +
                             file.variableList() + "); name the ones to use under environment.variables (" +
                             allRoleKeys() + ")");
        notes.push_back(file.path() + ": not used; what it holds is taken from other files that match better, "
                                      "or lacks its other component");
    }
    return usedFiles;
}

/// The span of valid times a forecast variable gives, nullopt without one.
std::optional<ValidTimes> validTimesOf(const ForecastVariable& v)
{
    if (v.validTimes.empty())
        return std::nullopt;
    return ValidTimes{v.validTimes.front(), v.validTimes.back()};
}

/// "wind (gfs.grib2, UGRD@10-HTGL)"
std::string describeField(ForecastRole role, const std::string& file, const std::string& variable)
{
    return roleGroup(role) + " (" + file + ", " + variable + ")";
}

/// "2026-01-01T00:00:00Z .. 2026-01-11T00:00:00Z": whole seconds, widened.
std::string voyageWindow(double from_utc, double to_utc, const char* separator)
{
    return formatIsoUtc(static_cast<UtcSeconds>(std::floor(from_utc))) + separator +
           formatIsoUtc(static_cast<UtcSeconds>(std::ceil(to_utc)));
}

std::string describeValidity(const ValidTimes& valid)
{
    return valid.singleTime() ? "is valid " + formatIsoUtc(valid.first_utc) + " only"
                              : "holds valid times " + formatIsoUtc(valid.first_utc) + " .. " +
                                    formatIsoUtc(valid.last_utc);
}

} // namespace

struct GriddedEnvironment::Choices {
    ChoiceArray byRole;
};

GriddedEnvironment::~GriddedEnvironment() = default;
GriddedEnvironment::GriddedEnvironment(const GriddedEnvironment&) = default;

std::shared_ptr<const GriddedEnvironment> GriddedEnvironment::withDepartureTime(UtcSeconds departure_utc) const
{
    std::shared_ptr<GriddedEnvironment> copy(new GriddedEnvironment(*this));
    copy->departure_utc_ = departure_utc;
    const std::string defaulted = "no departure time given";
    copy->notes_.erase(std::remove_if(copy->notes_.begin(), copy->notes_.end(),
                                      [&](const std::string& n) { return n.rfind(defaulted, 0) == 0; }),
                       copy->notes_.end());
    return copy;
}

GriddedEnvironment::GriddedEnvironment(const GriddedEnvironmentOptions& options)
    : scale_(options.beaufortScale), outsideForecast_(options.outsideForecast)
{
    const std::vector<ForecastFile> files = openFiles(options.files);
    const Choices chosen{recogniseVariables(files, options.variables, notes_)};
    const std::set<int> usedFiles = requireEveryFileUseful(files, chosen.byRole, notes_);
    loadFields(files, chosen);
    chooseBeaufortSource(options.bnFrom);
    noteWhatTheFieldsGive(options.bnFrom);
    chooseDeparture(options.departureTime_utc);
    describeSources(files, usedFiles);
}

void GriddedEnvironment::loadFields(const std::vector<ForecastFile>& files, const Choices& chosen)
{
    for (ForecastRole role : kAllForecastRoles) {
        const Choice& c = chosen.byRole[roleIndex(role)];
        if (!c.variable)
            continue;
        const ForecastFile& file = files[static_cast<std::size_t>(c.file)];
        for (const std::string& note : file.notes())
            if (std::find(notes_.begin(), notes_.end(), note) == notes_.end())
                notes_.push_back(note);
        std::string unitNote;
        GriddedField field = file.read(*c.variable, roleFieldKind(role), &unitNote);
        if (!unitNote.empty())
            notes_.push_back(unitNote);
        loaded_.push_back(std::make_shared<const Loaded>(Loaded{role, file.path(), *c.variable, std::move(field)}));
        byRole_[roleIndex(role)] = loaded_.back().get();
    }
}

void GriddedEnvironment::chooseBeaufortSource(BeaufortSource requested)
{
    const bool hasWind = field(ForecastRole::WindU) && field(ForecastRole::WindV);
    const bool hasWaves = field(ForecastRole::WaveHeight) != nullptr;
    switch (requested) {
    case BeaufortSource::Auto:
        bnSource_ = hasWind ? BeaufortSource::Wind : hasWaves ? BeaufortSource::Waves : BeaufortSource::None;
        break;
    case BeaufortSource::Wind:
        bnSource_ = hasWind ? BeaufortSource::Wind : BeaufortSource::None;
        if (!hasWind)
            notes_.push_back("bn_from is \"wind\" but no file holds 10 m wind: calm, BN 0");
        break;
    case BeaufortSource::Waves:
        bnSource_ = hasWaves ? BeaufortSource::Waves : BeaufortSource::None;
        if (!hasWaves)
            notes_.push_back("bn_from is \"waves\" but no file holds significant wave height: calm, BN 0");
        break;
    case BeaufortSource::None:
        bnSource_ = BeaufortSource::None;
        break;
    }
}

void GriddedEnvironment::noteWhatTheFieldsGive(BeaufortSource requested)
{
    const std::string scaleText = scale_ == BeaufortScale::Band ? "WMO bands" : "continuous";
    if (bnSource_ == BeaufortSource::Wind)
        notes_.push_back("BN and weather direction from 10 m wind (" + byRole_[0]->variable.name + "/" +
                         byRole_[1]->variable.name + " in " + fileName(byRole_[0]->file) + "), " + scaleText);
    else if (bnSource_ == BeaufortSource::Waves)
        notes_.push_back("BN from significant wave height (" + byRole_[2]->variable.name + " in " +
                         fileName(byRole_[2]->file) + ", WMO table inverted), " + scaleText + "; weather direction " +
                         (byRole_[3] ? "from " + byRole_[3]->variable.name : std::string("not in the data")));
    else if (requested == BeaufortSource::Auto)
        notes_.push_back("no wind or wave data: calm, BN 0");
    if (!field(ForecastRole::WaveHeight))
        notes_.push_back("no wave data: significant wave height unknown");
    if (!hasCurrents())
        notes_.push_back("no current data: still water");
}

void GriddedEnvironment::chooseDeparture(std::optional<UtcSeconds> departure_utc)
{
    if (departure_utc) {
        departure_utc_ = *departure_utc;
        return;
    }
    // The start of the time-dependent data, or a one-step forecast's time.
    if (const std::optional<ValidTimes> valid = validTimes()) {
        departure_utc_ = valid->first_utc;
        notes_.push_back("no departure time given: departing at the start of the forecast, " +
                         formatIsoUtc(departure_utc_));
    }
}

void GriddedEnvironment::describeSources(const std::vector<ForecastFile>& files, const std::set<int>& usedFiles)
{
    for (int f : usedFiles) {
        const ForecastFile& file = files[static_cast<std::size_t>(f)];
        DataSource source;
        source.path = file.path();
        source.sha256 = Sha256::ofFile(file.path());
        std::optional<UtcSeconds> reference, first, last;
        for (const auto& l : loaded_) {
            if (l->file != file.path())
                continue;
            if (!source.variables.empty())
                source.variables += ", ";
            source.variables += l->variable.name;
            // NetCDF names do not carry the level picked from an extra dimension.
            if (!l->variable.fromGrib && !l->variable.level.empty())
                source.variables += " (" + l->variable.level + ")";
            if (l->variable.referenceTime && (!reference || *l->variable.referenceTime < *reference))
                reference = l->variable.referenceTime;
            if (const auto valid = validTimesOf(l->variable)) {
                first = std::min(first.value_or(valid->first_utc), valid->first_utc);
                last = std::max(last.value_or(valid->last_utc), valid->last_utc);
            }
        }
        source.referenceTime = reference ? formatIsoUtc(*reference) : "";
        source.firstValidTime = first ? formatIsoUtc(*first) : "";
        source.lastValidTime = last ? formatIsoUtc(*last) : "";
        sources_.push_back(std::move(source));
    }
}

const GriddedField* GriddedEnvironment::field(ForecastRole role) const
{
    const Loaded* l = byRole_[roleIndex(role)];
    return l ? &l->field : nullptr;
}

double GriddedEnvironment::sample(const Loaded& l, const LatLon& position, double time_utc) const
{
    GriddedField::PlaceReader at(l.field, position);
    return sample(l, at, time_utc);
}

double GriddedEnvironment::sample(const Loaded& l, GriddedField::PlaceReader& at, double time_utc) const
{
    if (outsideForecast_ == OutsideForecast::Hold) {
        const std::vector<UtcSeconds>& times = l.field.validTimes();
        time_utc = std::clamp(time_utc, static_cast<double>(times.front()), static_cast<double>(times.back()));
    }
    return at.at(time_utc);
}

BeaufortDetail GriddedEnvironment::beaufortAt(const LatLon& position, double time_s) const
{
    const double t = static_cast<double>(departure_utc_) + time_s;
    if (bnSource_ == BeaufortSource::Wind) {
        const double u = sample(*byRole_[0], position, t), v = sample(*byRole_[1], position, t);
        const double speed = std::sqrt(u * u + v * v);   // as conditionsFrom() finds it
        return {beaufortFromWindSpeed(speed), beaufortBandFromWindSpeed(speed)};
    }
    if (bnSource_ == BeaufortSource::Waves) {
        const double hs = sample(*byRole_[2], position, t);
        return {beaufortFromWaveHeight(hs), beaufortBandFromWaveHeight(hs)};
    }
    return {0.0, 0.0};
}

template <typename Value>
Conditions GriddedEnvironment::conditionsFrom(const Value& value, double t) const
{
    Conditions c;
    if (bnSource_ == BeaufortSource::Wind) {
        const double u = value(0, t);
        const double v = value(1, t);
        // sqrt, not hypot: winds cannot overflow a square, and hypot was a
        // tenth of a time-dependent search's time.
        const double speed = std::sqrt(u * u + v * v);
        c.beaufort = scale_ == BeaufortScale::Band ? beaufortBandFromWindSpeed(speed) : beaufortFromWindSpeed(speed);
        // Meteorological convention: the bearing the wind blows from.
        c.weatherFrom_deg = std::isnan(speed) ? kNaN : windFromBearing(u, v);
    } else if (bnSource_ == BeaufortSource::Waves) {
        const double hs = value(2, t);
        c.beaufort = scale_ == BeaufortScale::Band ? beaufortBandFromWaveHeight(hs) : beaufortFromWaveHeight(hs);
        c.weatherFrom_deg = byRole_[3] ? value(3, t) : kNaN;
    }
    if (byRole_[2])
        c.waveHeight_m = value(2, t);
    if (byRole_[roleIndex(ForecastRole::WavePeriod)])
        c.wavePeriod_s = value(roleIndex(ForecastRole::WavePeriod), t);
    if (byRole_[4] && byRole_[5]) {
        c.currentEast_mps = value(4, t);
        c.currentNorth_mps = value(5, t);
    }
    return c;
}

Conditions GriddedEnvironment::at(const LatLon& position, double time_s) const
{
    const auto value = [&](size_t role, double t) { return sample(*byRole_[role], position, t); };
    return conditionsFrom(value, static_cast<double>(departure_utc_) + time_s);
}

void GriddedEnvironment::atTimes(const LatLon& position, const double* times_s, int count, Conditions* out) const
{
    // Each field's cells around the place, and their sums at each step met,
    // found once for all the times.
    std::optional<GriddedField::PlaceReader> readers[kForecastRoleCount];
    for (size_t role = 0; role < kForecastRoleCount; ++role)
        if (byRole_[role])
            readers[role].emplace(byRole_[role]->field, position);
    const auto value = [&](size_t role, double t) { return sample(*byRole_[role], *readers[role], t); };
    for (int i = 0; i < count; ++i)
        out[i] = conditionsFrom(value, static_cast<double>(departure_utc_) + times_s[i]);
}

namespace {

/// What a wind moving over a span of times does there: its least and most
/// speed and the bearings it blows from. `straight`: it moves along the
/// segment from (u0, v0) to (u1, v1); otherwise each part moves monotonically
/// within its range, so within the box of the two.
struct WindSpan {
    double least = 0.0, most = 0.0, fromStart = 0.0, fromWidth = 360.0;
};
WindSpan windOver(double u0, double v0, double u1, double v1, bool straight)
{
    WindSpan w;
    w.most = std::max(std::sqrt(u0 * u0 + v0 * v0), std::sqrt(u1 * u1 + v1 * v1));
    if (straight) {
        const double du = u1 - u0, dv = v1 - v0, len2 = du * du + dv * dv;
        const double s = len2 > 0.0 ? std::clamp(-(u0 * du + v0 * dv) / len2, 0.0, 1.0) : 0.0;
        const double u = u0 + s * du, v = v0 + s * dv;
        w.least = std::sqrt(u * u + v * v);
        if (w.least > 0.0)
            shorterArc(windFromBearing(u0, v0), windFromBearing(u1, v1), w.fromStart, w.fromWidth);
        return w;
    }
    const double uLo = std::min(u0, u1), uHi = std::max(u0, u1), vLo = std::min(v0, v1), vHi = std::max(v0, v1);
    const double du = uLo > 0.0 ? uLo : (uHi < 0.0 ? -uHi : 0.0);
    const double dv = vLo > 0.0 ? vLo : (vHi < 0.0 ? -vHi : 0.0);
    w.least = std::sqrt(du * du + dv * dv);
    w.most = std::max({std::hypot(uLo, vLo), std::hypot(uLo, vHi), std::hypot(uHi, vLo), std::hypot(uHi, vHi)});
    if (w.least > 0.0) {
        // The box does not hold the origin, so its corners lie within half
        // a turn of its centre's bearing.
        const double centre = windFromBearing(0.5 * (uLo + uHi), 0.5 * (vLo + vHi));
        double lo = 0.0, hi = 0.0;
        for (double u : {uLo, uHi})
            for (double v : {vLo, vHi}) {
                const double off = longitudeDifference(centre, windFromBearing(u, v));
                lo = std::min(lo, off);
                hi = std::max(hi, off);
            }
        w.fromStart = normaliseBearing(centre + lo);
        w.fromWidth = hi - lo;
    }
    return w;
}

} // namespace

SeaRange GriddedEnvironment::rangeOver(const LatLon& position, double from_s, double to_s) const
{
    SeaRange r;
    rangesOver(position, &from_s, &to_s, 1, &r);
    return r;
}

void GriddedEnvironment::rangesOver(const LatLon& position, const double* from_s, const double* to_s, int count,
                                    SeaRange* out) const
{
    std::optional<GriddedField::PlaceReader> readers[kForecastRoleCount];
    double firstValid = kInfinityTime, lastValid = -kInfinityTime;
    // The fields the physics reads, and the steps that split a span: each
    // list once (u and v of one file share theirs).
    const std::vector<UtcSeconds>* stepLists[kForecastRoleCount];
    int lists = 0;
    for (size_t role = 0; role < kForecastRoleCount; ++role) {
        if (!byRole_[role] || role == roleIndex(ForecastRole::WavePeriod))
            continue;
        readers[role].emplace(byRole_[role]->field, position);
        const std::vector<UtcSeconds>& times = byRole_[role]->field.validTimes();
        if (times.size() < 2)
            continue;
        firstValid = std::min(firstValid, static_cast<double>(times.front()));
        lastValid = std::max(lastValid, static_cast<double>(times.back()));
        if (std::none_of(stepLists, stepLists + lists, [&](const auto* t) { return *t == times; }))
            stepLists[lists++] = &times;
    }
    // A part of a span (between two cuts) read at its ends, `middle` inside
    // it: a field outside its valid times there (OutsideForecast::Error) has
    // no value in the part, but for the instant at its end, which the next
    // part holds.
    double middle = 0.0;
    const auto value = [&](size_t role, double t) {
        const GriddedField& f = byRole_[role]->field;
        if (outsideForecast_ == OutsideForecast::Error && !f.coversTime(middle))
            return kNaN;
        return sample(*byRole_[role], *readers[role], t);
    };
    const bool wind = bnSource_ == BeaufortSource::Wind, waves = bnSource_ == BeaufortSource::Waves;
    const bool band = scale_ == BeaufortScale::Band;
    const bool currents = byRole_[4] && byRole_[5];
    thread_local std::vector<double> cuts;
    for (int i = 0; i < count; ++i) {
        double a = static_cast<double>(departure_utc_) + from_s[i];
        double b = static_cast<double>(departure_utc_) + to_s[i];
        // Beyond every valid time each field is missing (Error) or held at
        // its last (Hold): the hour past the last stands for all that.
        if (firstValid <= lastValid) {
            b = std::min(b, lastValid + 3600.0);
            a = std::min(a, b);
        }
        cuts.assign({a});
        for (int j = 0; j < lists; ++j) {
            const std::vector<UtcSeconds>& times = *stepLists[j];
            for (auto it = std::upper_bound(times.begin(), times.end(), a,
                                            [](double t, UtcSeconds v) { return t < static_cast<double>(v); });
                 it != times.end() && static_cast<double>(*it) < b; ++it)
                cuts.push_back(static_cast<double>(*it));
        }
        cuts.push_back(b);
        if (lists > 1) {
            std::sort(cuts.begin(), cuts.end());
            cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
        } else if (cuts.size() == 2 && cuts[1] == cuts[0]) {
            cuts.pop_back();
        }
        SeaRange range = SeaRange::none();
        for (size_t k = 0; k + 1 < cuts.size() || k == 0; ++k) {
            const double p = cuts[k], q = k + 1 < cuts.size() ? cuts[k + 1] : cuts[k];
            middle = 0.5 * (p + q);
            // Each value is monotone between two steps, so its ends bound it;
            // one missing at an end only means data for part of the span,
            // whose values the ends do not bound.
            SeaRange part;
            part.wholeBeaufort = band || bnSource_ == BeaufortSource::None;
            // The wave height: BN's source with bn_from waves, and the limits'.
            const double h0 = byRole_[2] ? value(2, p) : kNaN, h1 = byRole_[2] ? value(2, q) : kNaN;
            if (wind) {
                const double u0 = value(0, p), v0 = value(1, p), u1 = value(0, q), v1 = value(1, q);
                const bool missing0 = std::isnan(u0) || std::isnan(v0), missing1 = std::isnan(u1) || std::isnan(v1);
                if (missing0 && missing1)
                    continue;
                WindSpan w;
                if (missing0 || missing1) {
                    w.least = 0.0;
                    w.most = kInfinityTime;
                } else {
                    w = windOver(u0, v0, u1, v1, readers[0]->linearWithin(p, q) && readers[1]->linearWithin(p, q));
                }
                part.beaufortLeast = band ? beaufortBandFromWindSpeed(w.least) : beaufortFromWindSpeed(w.least);
                part.beaufortMost = band ? beaufortBandFromWindSpeed(w.most) : beaufortFromWindSpeed(w.most);
                part.fromStart_deg = w.fromStart;
                part.fromWidth_deg = w.fromWidth;
            } else if (waves) {
                if (std::isnan(h0) && std::isnan(h1))
                    continue;
                const double lo = std::isnan(h0) || std::isnan(h1) ? 0.0 : std::min(h0, h1);
                const double hi = std::isnan(h0) || std::isnan(h1) ? kInfinityTime : std::max(h0, h1);
                part.beaufortLeast = band ? beaufortBandFromWaveHeight(lo) : beaufortFromWaveHeight(lo);
                part.beaufortMost = band ? beaufortBandFromWaveHeight(hi) : beaufortFromWaveHeight(hi);
                part.fromStart_deg = kNaN;
                if (byRole_[3]) {
                    const double d0 = value(3, p), d1 = value(3, q);
                    if (std::isnan(d0) != std::isnan(d1)) {
                        part.fromStart_deg = 0.0;
                        part.fromWidth_deg = 360.0;
                    } else if (!std::isnan(d0)) {
                        shorterArc(d0, d1, part.fromStart_deg, part.fromWidth_deg);
                    }
                }
            } else {
                part.beaufortLeast = part.beaufortMost = 0.0;
            }
            if (byRole_[2])
                part.waveHeightLeast = std::isnan(h0) || std::isnan(h1) ? kNaN : std::min(h0, h1);
            if (currents) {
                double e[2] = {value(4, p), value(4, q)}, n[2] = {value(5, p), value(5, q)};
                const bool partly = std::isnan(e[0]) != std::isnan(e[1]) || std::isnan(n[0]) != std::isnan(n[1]);
                for (double* x : {e, n})
                    for (int j = 0; j < 2; ++j)
                        x[j] = std::isnan(x[j]) ? 0.0 : x[j]; // still water, as LegModel reads a missing current
                part.currentEastLeast = partly ? -kInfinityTime : std::min(e[0], e[1]);
                part.currentEastMost = partly ? kInfinityTime : std::max(e[0], e[1]);
                part.currentNorthLeast = partly ? -kInfinityTime : std::min(n[0], n[1]);
                part.currentNorthMost = partly ? kInfinityTime : std::max(n[0], n[1]);
            }
            range.add(part);
            if (k + 1 >= cuts.size())
                break;
        }
        out[i] = range;
    }
}

bool GriddedEnvironment::timeDependent() const
{
    return std::any_of(loaded_.begin(), loaded_.end(), [](const auto& l) { return l->field.timeDependent(); });
}

std::string GriddedEnvironment::describe() const
{
    auto part = [&](ForecastRole a, ForecastRole b, const char* what) {
        const Loaded* la = byRole_[roleIndex(a)];
        const Loaded* lb = byRole_[roleIndex(b)];
        if (!la && !lb)
            return std::string(what) + " none";
        if (la && lb && la->file != lb->file)
            return std::string(what) + " " + la->variable.name + " from " + fileName(la->file) + " and " +
                   lb->variable.name + " from " + fileName(lb->file);
        std::string names = la ? la->variable.name : "";
        if (lb && lb != la) {
            if (!names.empty())
                names += "/";
            names += lb->variable.name;
        }
        return std::string(what) + " " + names + " from " + fileName((la ? la : lb)->file);
    };
    const char* bn = bnSource_ == BeaufortSource::Wind    ? "wind"
                     : bnSource_ == BeaufortSource::Waves ? "waves"
                                                          : "none (calm)";
    std::string period;
    if (const Loaded* p = byRole_[roleIndex(ForecastRole::WavePeriod)])
        period = ", period " + p->variable.name + " from " + fileName(p->file);
    return "gridded forecast: " + part(ForecastRole::WindU, ForecastRole::WindV, "wind") + "; " +
           part(ForecastRole::WaveHeight, ForecastRole::WaveDirection, "waves") + period + "; " +
           part(ForecastRole::CurrentU, ForecastRole::CurrentV, "currents") + "; BN from " + bn + " (" +
           (scale_ == BeaufortScale::Band ? "WMO bands" : "continuous") + ")";
}

std::vector<DataSource> GriddedEnvironment::sources() const { return sources_; }

std::vector<EnvironmentField> GriddedEnvironment::fields() const
{
    std::vector<EnvironmentField> out;
    for (const auto& l : loaded_)
        out.push_back({l->role, l->file, l->variable.name, l->field.extent(), validTimesOf(l->variable)});
    return out;
}

bool GriddedEnvironment::hasCurrents() const
{
    return byRole_[roleIndex(ForecastRole::CurrentU)] && byRole_[roleIndex(ForecastRole::CurrentV)];
}

std::optional<ValidTimes> GriddedEnvironment::validTimes() const
{
    std::optional<ValidTimes> steps, oneStep;
    for (const auto& l : loaded_) {
        const std::optional<ValidTimes> valid = validTimesOf(l->variable);
        if (!valid)
            continue;
        if (valid->singleTime()) {
            if (!oneStep || valid->first_utc > oneStep->first_utc)
                oneStep = valid;
        } else if (!steps) {
            steps = valid;
        } else {
            steps->first_utc = std::max(steps->first_utc, valid->first_utc);
            steps->last_utc = std::min(steps->last_utc, valid->last_utc);
        }
    }
    return steps ? steps : oneStep;
}

bool GriddedEnvironment::covers(const LatLon& position) const
{
    return std::all_of(loaded_.begin(), loaded_.end(), [&](const auto& l) { return l->field.covers(position); });
}

bool GriddedEnvironment::coversTime(double time_s) const
{
    const double t = static_cast<double>(departure_utc_) + time_s;
    return std::all_of(loaded_.begin(), loaded_.end(), [&](const auto& l) { return l->field.coversTime(t); });
}

Coverage GriddedEnvironment::coverage(const std::vector<LatLon>& corridor, double fromTime_s, double toTime_s) const
{
    Coverage result;
    if (std::optional<std::string> shortfall = corridorShortfall(corridor))
        return {false, std::move(*shortfall), false, {}};
    noteNoDataHoles(corridor, fromTime_s, result.notes);
    for (const auto& l : loaded_) {
        if (outsideForecast_ == OutsideForecast::Error) {
            if (std::optional<std::string> shortfall = timeShortfall(*l, fromTime_s, toTime_s))
                return {false, std::move(*shortfall), true, {}};
        } else if (std::optional<std::string> note = holdNote(*l, fromTime_s, toTime_s)) {
            // One note per file: u and v of one message are held together.
            if (std::find(result.notes.begin(), result.notes.end(), *note) == result.notes.end())
                result.notes.push_back(std::move(*note));
        }
    }
    return result;
}

std::optional<std::string> GriddedEnvironment::corridorShortfall(const std::vector<LatLon>& corridor) const
{
    // The corridor's extent, unwrapping longitudes along it so that a
    // corridor across 180° reads e.g. 140.20E..122.70W.
    double latMin = 90.0, latMax = -90.0, lonMin = 1e9, lonMax = -1e9, lon = 0.0;
    for (std::size_t i = 0; i < corridor.size(); ++i) {
        lon = i == 0 ? corridor[0].lon_deg : lon + longitudeDifference(corridor[i - 1].lon_deg, corridor[i].lon_deg);
        latMin = std::min(latMin, corridor[i].lat_deg);
        latMax = std::max(latMax, corridor[i].lat_deg);
        lonMin = std::min(lonMin, lon);
        lonMax = std::max(lonMax, lon);
    }
    for (const auto& l : loaded_) {
        for (std::size_t i = 0; i < corridor.size(); ++i) {
            if (l->field.covers(corridor[i]))
                continue;
            const GeoExtent e = l->field.extent();
            const std::string holds = e.global ? "all longitudes"
                                               : "lon " + fixedText(e.west_deg, 2) + ".." + fixedText(e.east_deg, 2);
            return "forecast data do not cover the voyage: " + describeField(l->role, l->file, l->variable.name) + " holds " + holds +
                   ", lat " +
                   fixedText(e.south_deg, 2) + ".." + fixedText(e.north_deg, 2) + "; the voyage needs lon " +
                   fixedText(lonMin, 2) + ".." + fixedText(lonMax, 2) + ", lat " + fixedText(latMin, 2) + ".." +
                   fixedText(latMax, 2) + " (point " + std::to_string(i + 1) + " of the corridor, " +
                   positionText(corridor[i], 2) + ", is outside)";
        }
    }
    return std::nullopt;
}

void GriddedEnvironment::noteNoDataHoles(const std::vector<LatLon>& corridor, double fromTime_s,
                                         std::vector<std::string>& notes) const
{
    if (corridor.empty())
        return;
    for (const auto& l : loaded_) {
        // At the departure, or the field's nearest valid time when it is held.
        double t = static_cast<double>(departure_utc_) + fromTime_s;
        if (const std::optional<ValidTimes> valid = validTimesOf(l->variable))
            t = std::clamp(t, static_cast<double>(valid->first_utc), static_cast<double>(valid->last_utc));
        std::size_t holes = 0, firstHole = 0;
        for (std::size_t i = 0; i < corridor.size(); ++i)
            if (std::isnan(l->field.valueAt(corridor[i], t)) && holes++ == 0)
                firstHole = i;
        if (holes == 0)
            continue;
        // A note, not an error: a wave or current model masks its own coast,
        // and a route near it may still be sailed around the hole. Where no
        // route is left, the CLI names the hole as the likely cause.
        const bool atEnd = std::isnan(l->field.valueAt(corridor.front(), t)) ||
                           std::isnan(l->field.valueAt(corridor.back(), t));
        notes.push_back(describeField(l->role, l->file, l->variable.name) + " has no data (NoData) at " +
                        std::to_string(holes) + " of " + std::to_string(corridor.size()) +
                        " grid nodes on the route at " + formatIsoUtc(static_cast<UtcSeconds>(t)) + " (first at " +
                        positionText(corridor[firstHole], 2) + (atEnd ? ", the departure or arrival among them" : "") +
                        "): a hole in the forecast; legs through it are not sailed");
    }
}

std::optional<std::string> GriddedEnvironment::timeShortfall(const Loaded& l, double fromTime_s, double toTime_s) const
{
    const std::optional<ValidTimes> valid = validTimesOf(l.variable);
    const double t0 = static_cast<double>(departure_utc_) + fromTime_s;
    const double t1 = static_cast<double>(departure_utc_) + toTime_s;
    if (!valid || valid->contains(t0, t1))
        return std::nullopt;
    const std::string hours =
        " (departure + " + fixedText(fromTime_s / 3600.0, 1) + " h .. + " + fixedText(toTime_s / 3600.0, 1) + " h)";
    const std::string fix =
        valid->singleTime()
            ? "; a one-step forecast is valid at its one time only: set environment.outside_forecast: \"hold\" to "
              "hold it for the voyage"
            : "; give a departure_time and time_limit_h within them, or set environment.outside_forecast: \"hold\" "
              "to hold each field at its nearest valid time";
    return "forecast data do not cover the voyage's time: " + describeField(l.role, l.file, l.variable.name) + " " +
           describeValidity(*valid) + "; the voyage needs " + voyageWindow(t0, t1, " .. ") + hours + fix;
}

std::optional<std::string> GriddedEnvironment::holdNote(const Loaded& l, double fromTime_s, double toTime_s) const
{
    const std::optional<ValidTimes> valid = validTimesOf(l.variable);
    const double t0 = static_cast<double>(departure_utc_) + fromTime_s;
    const double t1 = static_cast<double>(departure_utc_) + toTime_s;
    if (!valid || valid->contains(t0, t1))
        return std::nullopt;
    const std::string validity = valid->singleTime() ? "is valid " + formatIsoUtc(valid->first_utc) + " only; held"
                                                     : "is valid " + formatIsoUtc(valid->first_utc) + " to " +
                                                           formatIsoUtc(valid->last_utc) +
                                                           "; held at its nearest valid time";
    return fileName(l.file) + ": the forecast " + validity + " for the voyage " + voyageWindow(t0, t1, "–") +
           " (environment.outside_forecast: \"hold\")";
}

} // namespace passage::core

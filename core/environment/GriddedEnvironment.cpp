#include "environment/GriddedEnvironment.h"

#include "environment/Beaufort.h"
#include "environment/ForecastFile.h"
#include "environment/Sha256.h"
#include "util/Error.h"
#include "util/NumberFormat.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

namespace passage::core {

struct GriddedEnvironment::Loaded {
    ForecastRole role;
    std::string file;
    ForecastVariable variable;
    GriddedField field;
};

namespace {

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

} // namespace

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

GriddedEnvironment::GriddedEnvironment(const GriddedEnvironmentOptions& options) : scale_(options.beaufortScale)
{
    if (options.files.empty())
        throw InputError("environment.files: no forecast file given; expected at least one GRIB or NetCDF file");
    std::vector<ForecastFile> files;
    for (const std::string& path : options.files)
        files.push_back(ForecastFile::open(path));

    Choice chosen[kForecastRoleCount];
    for (const auto& [role, name] : options.variables) {
        for (int f = 0; f < static_cast<int>(files.size()) && !chosen[roleIndex(role)].variable; ++f) {
            if (const ForecastVariable* v = files[static_cast<std::size_t>(f)].find(name))
                chosen[roleIndex(role)] = {f, v, 1};
        }
        if (!chosen[roleIndex(role)].variable)
            throw InputError("environment.variables." + std::string(roleKey(role)) + ": no variable '" + name +
                             "' in the forecast files (" + holdings(files) + ")");
    }
    auto isNamed = [&](ForecastRole r) { return options.variables.count(r) > 0; };
    for (auto [u, v] : {std::pair{ForecastRole::WindU, ForecastRole::WindV},
                        std::pair{ForecastRole::CurrentU, ForecastRole::CurrentV}}) {
        if (!isNamed(u) && !isNamed(v)) {
            // Both components from one file when any file has both; else
            // each from wherever it is (e.g. u10.nc and v10.nc).
            auto [cu, cv] = bestPair(files, u, v);
            if (!cu.variable) {
                cu = bestAnywhere(files, u);
                cv = bestAnywhere(files, v);
                if (cu.variable && cv.variable) {
                    notes_.push_back(roleGroup(u) + ": " + cu.variable->name + " from " +
                                     fileName(files[static_cast<std::size_t>(cu.file)].path()) + " and " +
                                     cv.variable->name + " from " +
                                     fileName(files[static_cast<std::size_t>(cv.file)].path()));
                } else if (cu.variable || cv.variable) {
                    notes_.push_back(roleGroup(u) + ": " + (cu.variable ? cu.variable->name : cv.variable->name) +
                                     " found without its other component; not used");
                    cu = cv = Choice{};
                }
            }
            chosen[roleIndex(u)] = cu;
            chosen[roleIndex(v)] = cv;
        } else if (!isNamed(u)) {
            chosen[roleIndex(u)] = bestAnywhere(files, u, chosen[roleIndex(v)].file);
        } else if (!isNamed(v)) {
            chosen[roleIndex(v)] = bestAnywhere(files, v, chosen[roleIndex(u)].file);
        }
        if (isNamed(u) != isNamed(v) && (!chosen[roleIndex(u)].variable || !chosen[roleIndex(v)].variable))
            throw InputError("environment.variables: " + std::string(roleKey(isNamed(u) ? u : v)) +
                             " is named but no file holds a matching " + std::string(roleKey(isNamed(u) ? v : u)) +
                             "; name it too (" + holdings(files) + ")");
    }
    if (!isNamed(ForecastRole::WaveHeight))
        chosen[roleIndex(ForecastRole::WaveHeight)] = bestAnywhere(files, ForecastRole::WaveHeight);
    // Direction and period from the wave-height file when it has them: one
    // wave model's sea, not a mix.
    for (ForecastRole role : {ForecastRole::WaveDirection, ForecastRole::WavePeriod})
        if (!isNamed(role))
            chosen[roleIndex(role)] = bestAnywhere(files, role, chosen[roleIndex(ForecastRole::WaveHeight)].file);

    // A file that contributes nothing is most likely a mistake in the list.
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
        notes_.push_back(file.path() + ": not used; what it holds is taken from other files that match better, "
                                       "or lacks its other component");
    }

    for (ForecastRole role : kAllForecastRoles) {
        const Choice& c = chosen[roleIndex(role)];
        if (!c.variable)
            continue;
        const ForecastFile& file = files[static_cast<std::size_t>(c.file)];
        std::string unitNote;
        GriddedField field = file.read(*c.variable, roleFieldKind(role), &unitNote);
        if (!unitNote.empty())
            notes_.push_back(unitNote);
        loaded_.push_back(std::make_shared<const Loaded>(Loaded{role, file.path(), *c.variable, std::move(field)}));
        byRole_[roleIndex(role)] = loaded_.back().get();
    }

    const bool hasWind = field(ForecastRole::WindU) && field(ForecastRole::WindV);
    const bool hasWaves = field(ForecastRole::WaveHeight) != nullptr;
    const bool hasCurrent = field(ForecastRole::CurrentU) && field(ForecastRole::CurrentV);
    switch (options.bnFrom) {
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
    const std::string scaleText = scale_ == BeaufortScale::Band ? "WMO bands" : "continuous";
    if (bnSource_ == BeaufortSource::Wind)
        notes_.push_back("BN and weather direction from 10 m wind (" + byRole_[0]->variable.name + "/" +
                         byRole_[1]->variable.name + " in " + fileName(byRole_[0]->file) + "), " + scaleText);
    else if (bnSource_ == BeaufortSource::Waves)
        notes_.push_back("BN from significant wave height (" + byRole_[2]->variable.name + " in " +
                         fileName(byRole_[2]->file) + ", WMO table inverted), " + scaleText + "; weather direction " +
                         (byRole_[3] ? "from " + byRole_[3]->variable.name : std::string("not in the data")));
    else if (options.bnFrom == BeaufortSource::Auto)
        notes_.push_back("no wind or wave data: calm, BN 0");
    if (!hasWaves)
        notes_.push_back("no wave data: significant wave height unknown");
    if (!hasCurrent)
        notes_.push_back("no current data: still water");

    if (options.departureTime_utc) {
        departure_utc_ = *options.departureTime_utc;
    } else {
        bool found = false;
        for (const auto& l : loaded_) {
            if (l->field.timeDependent() && (!found || l->field.validTimes().front() > departure_utc_)) {
                departure_utc_ = l->field.validTimes().front();
                found = true;
            }
        }
        if (found)
            notes_.push_back("no departure time given: departing at the start of the forecast, " +
                             formatIsoUtc(departure_utc_));
    }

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
            if (!l->variable.validTimes.empty()) {
                first = std::min(first.value_or(l->variable.validTimes.front()), l->variable.validTimes.front());
                last = std::max(last.value_or(l->variable.validTimes.back()), l->variable.validTimes.back());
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

BeaufortDetail GriddedEnvironment::beaufortAt(const LatLon& position, double time_s) const
{
    const double t = static_cast<double>(departure_utc_) + time_s;
    if (bnSource_ == BeaufortSource::Wind) {
        const double speed = std::hypot(byRole_[0]->field.valueAt(position, t), byRole_[1]->field.valueAt(position, t));
        return {beaufortFromWindSpeed(speed), beaufortBandFromWindSpeed(speed)};
    }
    if (bnSource_ == BeaufortSource::Waves) {
        const double hs = byRole_[2]->field.valueAt(position, t);
        return {beaufortFromWaveHeight(hs), beaufortBandFromWaveHeight(hs)};
    }
    return {0.0, 0.0};
}

Conditions GriddedEnvironment::at(const LatLon& position, double time_s) const
{
    const double t = static_cast<double>(departure_utc_) + time_s;
    Conditions c;
    if (bnSource_ == BeaufortSource::Wind) {
        const double u = byRole_[0]->field.valueAt(position, t);
        const double v = byRole_[1]->field.valueAt(position, t);
        const double speed = std::hypot(u, v);
        c.beaufort = scale_ == BeaufortScale::Band ? beaufortBandFromWindSpeed(speed) : beaufortFromWindSpeed(speed);
        // Meteorological convention: the bearing the wind blows from.
        c.weatherFrom_deg = std::isnan(speed) ? kNaN : normaliseBearing(std::atan2(-u, -v) * kRadToDeg);
    } else if (bnSource_ == BeaufortSource::Waves) {
        const double hs = byRole_[2]->field.valueAt(position, t);
        c.beaufort = scale_ == BeaufortScale::Band ? beaufortBandFromWaveHeight(hs) : beaufortFromWaveHeight(hs);
        c.weatherFrom_deg = byRole_[3] ? byRole_[3]->field.valueAt(position, t) : kNaN;
    }
    if (byRole_[2])
        c.waveHeight_m = byRole_[2]->field.valueAt(position, t);
    if (const Loaded* period = byRole_[roleIndex(ForecastRole::WavePeriod)])
        c.wavePeriod_s = period->field.valueAt(position, t);
    if (byRole_[4] && byRole_[5]) {
        c.currentEast_mps = byRole_[4]->field.valueAt(position, t);
        c.currentNorth_mps = byRole_[5]->field.valueAt(position, t);
    }
    return c;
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

std::vector<GriddedEnvironment::FieldInfo> GriddedEnvironment::fields() const
{
    std::vector<FieldInfo> out;
    for (const auto& l : loaded_) {
        FieldInfo info{l->role, l->file, l->variable.name, l->field.extent(), std::nullopt, std::nullopt};
        if (l->field.timeDependent()) {
            info.firstValid_utc = l->field.validTimes().front();
            info.lastValid_utc = l->field.validTimes().back();
        }
        out.push_back(info);
    }
    return out;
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

void GriddedEnvironment::requireCoverage(const std::vector<LatLon>& corridor, double fromTime_s, double toTime_s) const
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
    auto describeField = [](const Loaded& l) {
        return roleGroup(l.role) + " (" + l.file + ", " + l.variable.name + ")";
    };
    for (const auto& l : loaded_) {
        for (std::size_t i = 0; i < corridor.size(); ++i) {
            if (l->field.covers(corridor[i]))
                continue;
            const GeoExtent e = l->field.extent();
            const std::string holds = e.global ? "all longitudes"
                                               : "lon " + fixedText(e.west_deg, 2) + ".." + fixedText(e.east_deg, 2);
            throw InputError("forecast data do not cover the voyage: " + describeField(*l) + " holds " + holds +
                             ", lat " + fixedText(e.south_deg, 2) + ".." + fixedText(e.north_deg, 2) +
                             "; the voyage needs lon " + fixedText(lonMin, 2) + ".." + fixedText(lonMax, 2) +
                             ", lat " + fixedText(latMin, 2) + ".." + fixedText(latMax, 2) + " (point " +
                             std::to_string(i + 1) + " of the corridor, " + positionText(corridor[i], 2) +
                             ", is outside)");
        }
        if (!l->field.timeDependent())
            continue;
        const double t0 = static_cast<double>(departure_utc_) + fromTime_s;
        const double t1 = static_cast<double>(departure_utc_) + toTime_s;
        if (!l->field.coversTime(t0) || !l->field.coversTime(t1)) {
            const std::string hours = " (departure + " + fixedText(fromTime_s / 3600.0, 1) + " h .. + " +
                                      fixedText(toTime_s / 3600.0, 1) + " h)";
            throw InputError("forecast data do not cover the voyage's time: " + describeField(*l) +
                             " holds valid times " + formatIsoUtc(l->field.validTimes().front()) + " .. " +
                             formatIsoUtc(l->field.validTimes().back()) + "; the voyage needs " +
                             formatIsoUtc(static_cast<UtcSeconds>(std::floor(t0))) + " .. " +
                             formatIsoUtc(static_cast<UtcSeconds>(std::ceil(t1))) + hours);
        }
    }
}

GriddedEnvironmentOptions GriddedEnvironmentOptions::fromJson(const nlohmann::json& environment,
                                                              const std::string& baseDirectory,
                                                              std::optional<std::string> departureTime)
{
    if (!environment.is_object())
        throw InputError("environment: expected an object with \"files\"");
    GriddedEnvironmentOptions options;
    const auto files = environment.find("files");
    if (files == environment.end() || !files->is_array() || files->empty())
        throw InputError("environment.files: expected a non-empty list of forecast file names");
    for (const auto& f : *files) {
        if (!f.is_string())
            throw InputError("environment.files: expected file names (strings), found " + f.dump());
        std::filesystem::path path(f.get<std::string>());
        if (path.is_relative() && !baseDirectory.empty())
            path = std::filesystem::path(baseDirectory) / path;
        options.files.push_back(path.lexically_normal().string());
    }
    if (const auto vars = environment.find("variables"); vars != environment.end()) {
        if (!vars->is_object())
            throw InputError("environment.variables: expected an object such as {\"wind_u\": \"UGRD\"}");
        for (const auto& [key, value] : vars->items()) {
            const auto role = roleFromKey(key);
            if (!role)
                throw InputError("environment.variables." + key + ": unknown key; expected one of " + allRoleKeys());
            if (!value.is_string() || value.get<std::string>().empty())
                throw InputError("environment.variables." + key + ": expected a variable name (string)");
            options.variables[*role] = value.get<std::string>();
        }
    }
    if (const auto bn = environment.find("bn_from"); bn != environment.end()) {
        const std::string text = bn->is_string() ? bn->get<std::string>() : bn->dump();
        if (text == "wind")
            options.bnFrom = BeaufortSource::Wind;
        else if (text == "waves")
            options.bnFrom = BeaufortSource::Waves;
        else if (text == "auto")
            options.bnFrom = BeaufortSource::Auto;
        else
            throw InputError("environment.bn_from: '" + text + "'; expected \"wind\", \"waves\" or \"auto\"");
    }
    if (const auto scale = environment.find("beaufort_scale"); scale != environment.end()) {
        const std::string text = scale->is_string() ? scale->get<std::string>() : scale->dump();
        if (text == "band")
            options.beaufortScale = BeaufortScale::Band;
        else if (text == "continuous")
            options.beaufortScale = BeaufortScale::Continuous;
        else
            throw InputError("environment.beaufort_scale: '" + text + "'; expected \"band\" or \"continuous\"");
    }
    if (const auto dep = environment.find("departure_time"); dep != environment.end() && !departureTime) {
        if (!dep->is_string())
            throw InputError("environment.departure_time: expected an ISO 8601 UTC time string");
        departureTime = dep->get<std::string>();
    }
    if (departureTime)
        options.departureTime_utc = requireIsoUtc(*departureTime, "departure_time");
    return options;
}

} // namespace passage::core

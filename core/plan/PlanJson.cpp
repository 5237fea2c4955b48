#include "plan/PlanJson.h"

#include "plan/Refinement.h"

#include "geo/Geodesy.h"

#include "util/NumberFormat.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace passage::core {
namespace {

nlohmann::json numberOrNull(double v)
{
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

/// The number right-aligned in `width` columns, "-" when there is none.
std::string cell(double v, int decimals, int width)
{
    const std::string text = fixedTextOr(v, decimals, "-");
    return std::string(static_cast<size_t>(std::max(0, width - static_cast<int>(text.size()))), ' ') + text;
}

/// [a, b], or null when a is not a number (nothing to report).
nlohmann::json pairOrNull(double a, double b)
{
    return std::isfinite(a) ? nlohmann::json::array({a, b}) : nlohmann::json(nullptr);
}

} // namespace

nlohmann::json limitToJson(const LimitReport& r)
{
    return {{"limit", r.limit},
            {"value", r.value},
            {"unit", r.unit},
            {"data_present", r.dataPresent},
            {"legs", r.legs},
            {"legs_closed", r.legsClosed},
            {"legs_closed_always", r.legsClosedAlways},
            {"stages_of_grid", r.stages},
            {"stages", r.stageFrom >= 0 ? nlohmann::json::array({r.stageFrom, r.stageTo}) : nlohmann::json(nullptr)},
            {"distance_nm", pairOrNull(r.distanceFrom_nm, r.distanceTo_nm)},
            {"latitude_deg", pairOrNull(r.southLat_deg, r.northLat_deg)},
            {"longitude_deg", pairOrNull(r.westLon_deg, r.eastLon_deg)},
            {"hours_after_departure", pairOrNull(r.fromHours, r.toHours)},
            {"check_step_h", numberOrNull(r.checkStep_h)}};
}

nlohmann::json resultToJson(const StrategyResult& r)
{
    nlohmann::json j;
    j["strategy"] = r.name();
    j["feasible"] = r.feasible;
    if (!r.feasible)
        j["reason"] = r.infeasibleReason;
    j["fuel_t"] = numberOrNull(r.fuel_t);
    j["co2_t"] = numberOrNull(r.co2_t);
    j["eta_h"] = numberOrNull(r.eta_h);
    j["distance_nm"] = numberOrNull(r.distance_nm);
    j["relative_fuel_pct"] = numberOrNull(r.relativeFuel_pct);
    if (heldLevel(r.strategy) == HeldLevel::Speed)
        j["speed_kn"] = numberOrNull(r.speed_kn);
    if (heldLevel(r.strategy) == HeldLevel::Rpm)
        j["rpm"] = numberOrNull(r.rpm);
    j["lower_bound_fuel_t"] = numberOrNull(r.lowerBoundFuel_t);
    j["gap_pct"] = numberOrNull(r.gap_pct);
    j["expanded_nodes"] = r.expandedNodes;
    j["solve_ms"] = r.solve_ms;
    if (!r.etaCurve.empty()) {
        nlohmann::json curve = nlohmann::json::array();
        for (const EtaPoint& p : r.etaCurve)
            curve.push_back({{"time_limit_h", p.timeLimit_h},
                             {"fuel_t", p.fuel_t},
                             {"eta_h", p.eta_h},
                             {"lower_bound_fuel_t", p.lowerBound_t},
                             {"gap_pct", p.fuel_t > 0 ? 100.0 * (p.fuel_t - p.lowerBound_t) / p.fuel_t : 0.0}});
        j["eta_curve"] = curve;
    }
    j["notes"] = r.notes;
    nlohmann::json legs = nlohmann::json::array();
    for (const Leg& l : r.legs) {
        legs.push_back({{"from", {{"lat", l.from.lat_deg}, {"lon", l.from.lon_deg}}},
                        {"to", {{"lat", l.to.lat_deg}, {"lon", l.to.lon_deg}}},
                        {"start_h", l.start_h},
                        {"duration_h", l.duration_h},
                        {"distance_nm", l.distance_nm},
                        {"course_deg", l.course_deg},
                        {"rpm", l.rpm},
                        {"stw_kn", l.stw_kn},
                        {"sog_kn", l.sog_kn},
                        {"power_kw", l.power_kw},
                        {"fuel_t", l.fuel_t},
                        {"bn", l.beaufort},
                        {"wave_height_m", numberOrNull(l.waveHeight_m)},
                        {"wave_period_s", numberOrNull(l.wavePeriod_s)},
                        {"weather_angle_deg", l.weatherAngle_deg},
                        {"current_mps", l.current_mps},
                        {"outside_method_range", l.outsideMethodRange}});
    }
    j["legs"] = legs;
    return j;
}

nlohmann::json environmentToJson(const Plan& plan)
{
    nlohmann::json sources = nlohmann::json::array();
    for (const auto& s : plan.sources)
        sources.push_back({{"path", s.path},
                           {"sha256", s.sha256},
                           {"variables", s.variables},
                           {"reference_time", s.referenceTime},
                           {"first_valid_time", s.firstValidTime},
                           {"last_valid_time", s.lastValidTime}});
    return {{"description", plan.environmentDescription}, {"sources", sources}};
}

/// The corridor's spine, the canals and the closed areas: what the route
/// could use and what it kept out of.
nlohmann::json seaRouteToJson(const Plan& plan)
{
    double distance_nm = 0.0;
    nlohmann::json points = nlohmann::json::array();
    for (size_t i = 0; i < plan.baseRoute.size(); ++i) {
        points.push_back({{"lat", plan.baseRoute[i].lat_deg}, {"lon", plan.baseRoute[i].lon_deg}});
        if (i > 0)
            distance_nm += geodesicInverse(plan.baseRoute[i - 1], plan.baseRoute[i]).distance_m / kMetresPerNauticalMile;
    }
    nlohmann::json canals = nlohmann::json::array();
    for (const PlanCanal& c : plan.canals) {
        nlohmann::json cj = {{"id", c.id}, {"name", c.name}, {"open", c.open}, {"used", c.used}};
        if (!c.open)
            cj["why_closed"] = c.whyClosed;
        canals.push_back(cj);
    }
    nlohmann::json areas = nlohmann::json::array();
    for (const PlanArea& a : plan.closedAreas)
        areas.push_back(a.name);
    return {{"kind", plan.baseRouteIsGreatCircle ? "great circle" : "shortest sea route"},
            {"distance_nm", distance_nm},
            {"stage_points", points},
            {"canals", canals},
            {"closed_areas", areas}};
}

nlohmann::json planToJson(const Plan& plan)
{
    nlohmann::json j;
    j["voyage"] = voyageToJson(plan.voyage);
    j["base_route"] = seaRouteToJson(plan);
    j["environment"] = environmentToJson(plan);
    j["notes"] = plan.notes;
    j["limits"] = nlohmann::json::array();
    for (const auto& l : plan.limits)
        j["limits"].push_back(limitToJson(l));
    j["results"] = nlohmann::json::array();
    for (const auto& r : plan.results) {
        j["results"].push_back(resultToJson(r));
        if (const ResultRefinement* f = r.importedName.empty() ? plan.refinementOf(r.strategy) : nullptr)
            j["results"].back()["refinement"] = refinementToJson(*f);
    }
    return j;
}

std::string planTable(const Plan& plan)
{
    std::ostringstream s;
    s << "passage: " << plan.voyage.departure.name << " -> " << plan.voyage.arrival.name << ", time limit "
      << plan.voyage.timeLimit_h << " h" << (plan.voyage.preset.empty() ? "" : ", preset " + plan.voyage.preset) << "\n";
    s << "sea: " << plan.environmentDescription << "\n\n";
    char header[256];
    std::snprintf(header, sizeof header, "%-26s %10s %10s %8s %9s %9s %8s %10s %11s %7s %9s\n", "strategy", "fuel t",
                  "CO2 t", "ETA h", "rel fuel", "speed kn", "rpm", "dist nm", "bound t", "gap %", "expanded");
    s << header;
    for (const auto& r : plan.results) {
        if (!r.feasible) {
            const std::string name = r.name();
            s << name << std::string(name.size() < 26 ? 27 - name.size() : 1, ' ')
              << "infeasible: " << r.infeasibleReason << "\n";
            continue;
        }
        char line[320];
        const std::string relative = std::isfinite(r.relativeFuel_pct) ? cell(r.relativeFuel_pct, 2, 8) + "%" : cell(kNaN, 0, 9);
        std::snprintf(line, sizeof line, "%-26s %10s %10s %8s %9s %9s %8s %10s %11s %7s %9lld\n", r.name().c_str(),
                      cell(r.fuel_t, 1, 10).c_str(), cell(r.co2_t, 1, 10).c_str(), cell(r.eta_h, 1, 8).c_str(),
                      relative.c_str(), cell(r.speed_kn, 1, 9).c_str(), cell(r.rpm, 1, 8).c_str(),
                      cell(r.distance_nm, 0, 10).c_str(), cell(r.lowerBoundFuel_t, 1, 11).c_str(),
                      cell(r.gap_pct, 3, 7).c_str(), r.expandedNodes);
        s << line;
    }
    s << etaCurveTable(plan);
    for (const auto& n : plan.notes)
        s << "note: " << n << "\n";
    for (const auto& r : plan.results)
        for (const auto& n : r.notes)
            s << "note (" << r.name() << "): " << n << "\n";
    return s.str();
}

namespace {

std::string padLeft(const std::string& text, size_t width)
{
    return text.size() >= width ? text : std::string(width - text.size(), ' ') + text;
}

std::string padRight(const std::string& text, size_t width)
{
    return text.size() >= width ? text : text + std::string(width - text.size(), ' ');
}

} // namespace

std::string etaCurveTable(const Plan& plan)
{
    std::vector<const StrategyResult*> withCurve;
    std::vector<double> limits;
    for (const auto& r : plan.results) {
        if (r.etaCurve.empty())
            continue;
        withCurve.push_back(&r);
        for (const EtaPoint& p : r.etaCurve)
            limits.push_back(p.timeLimit_h);
    }
    if (withCurve.empty())
        return "";
    std::sort(limits.begin(), limits.end());
    limits.erase(std::unique(limits.begin(), limits.end()), limits.end());
    std::ostringstream s;
    s << "\nleast fuel (t) by time limit (h); - where no route arrives in time\n" << padRight("limit h", 9);
    for (const auto* r : withCurve)
        s << padLeft(r->name(), std::max<size_t>(12, r->name().size() + 2));
    s << "\n";
    for (double limit : limits) {
        s << padRight(fixedText(limit, 1), 9);
        for (const auto* r : withCurve) {
            const auto it = std::find_if(r->etaCurve.begin(), r->etaCurve.end(),
                                         [&](const EtaPoint& p) { return p.timeLimit_h == limit; });
            s << padLeft(it == r->etaCurve.end() ? "-" : fixedText(it->fuel_t, 1),
                         std::max<size_t>(12, r->name().size() + 2));
        }
        s << "\n";
    }
    return s.str();
}

std::vector<std::pair<std::string, std::string>> planProvenance(const Plan& plan)
{
    std::vector<std::pair<std::string, std::string>> p;
    const nlohmann::json v = voyageToJson(plan.voyage);
    p.emplace_back("generator", std::string("passage ") + PASSAGE_VERSION);
    p.emplace_back("environment", plan.environmentDescription);
    for (const char* key : {"speed_loss", "current_model", "power_model", "search", "sfoc_g_per_kwh", "grid", "land"})
        if (v.contains(key))
            p.emplace_back(key, v.at(key).dump());
    for (const auto& s : plan.sources)
        p.emplace_back("source", s.path + " sha256=" + s.sha256 + " reference=" + s.referenceTime + " valid=" +
                                     s.firstValidTime + ".." + s.lastValidTime);
    return p;
}

std::string legsCsv(const StrategyResult& r)
{
    std::ostringstream s;
    s.precision(10);
    s << "leg,from_lat_deg,from_lon_deg,to_lat_deg,to_lon_deg,start_h,duration_h,distance_nm,course_deg,rpm,stw_kn,"
         "sog_kn,power_kw,fuel_t,bn,weather_angle_deg,current_mps,wave_height_m,wave_period_s\n";
    int i = 0;
    for (const Leg& l : r.legs) {
        s << ++i << ',' << l.from.lat_deg << ',' << l.from.lon_deg << ',' << l.to.lat_deg << ',' << l.to.lon_deg << ','
          << l.start_h << ',' << l.duration_h << ',' << l.distance_nm << ',' << l.course_deg << ',' << l.rpm << ','
          << l.stw_kn << ',' << l.sog_kn << ',' << l.power_kw << ',' << l.fuel_t << ',' << l.beaufort << ','
          << l.weatherAngle_deg << ',' << l.current_mps << ',';
        // An empty cell, not "nan": spreadsheets and CSV readers take it as missing.
        if (!std::isnan(l.waveHeight_m))
            s << l.waveHeight_m;
        s << ',';
        if (!std::isnan(l.wavePeriod_s))
            s << l.wavePeriod_s;
        s << '\n';
    }
    return s.str();
}

} // namespace passage::core

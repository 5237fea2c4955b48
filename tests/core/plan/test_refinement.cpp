// Refinement towards the continuous optimum (plan/Refinement.h): the refined
// answer is never worse than the coarse one, says what each round gained, and
// no nearby route costed by `passage-cli evaluate` beats it by more than the
// tolerance.
#include "geo/Geodesy.h"
#include "plan/PreparedPassage.h"
#include "plan/Refinement.h"
#include "support/CliRun.h"
#include "support/InputErrorOf.h"
#include "voyage/Voyage.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace {

using namespace passage::core;
using passage::test::CliRun;
using passage::test::runCli;

const std::string kGfs = std::string(PASSAGE_TEST_DATA_DIR) + "/forecast/gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2";

/// A scratch folder of its own for each test case (cases run as parallel processes).
std::filesystem::path scratchDir(const std::string& name)
{
    const auto dir = std::filesystem::path(::testing::TempDir()) /
                     ("passage_refinement_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

nlohmann::json readJson(const std::filesystem::path& path)
{
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

Voyage presetWithRefinement(const std::string& preset, int maxRounds, double rpmStep = 0.5)
{
    nlohmann::json j = voyagePresetJson(preset);
    j["refinement"] = {{"max_rounds", maxRounds}, {"tolerance_pct", 0.01}};
    j["rpm"]["step"] = rpmStep;
    return voyageFromJson(j, preset);
}

TEST(Refinement, PaperSmoothVariableRpmIsNoWorseAndEachRoundIsReported)
{
    // One round: today's label search takes 12–26 s for a second round's
    // 160 stages of this flat field.
    const Voyage refined = presetWithRefinement("paper-smooth", 1);
    const PreparedPassagePtr passage = PreparedPassage::prepare(refined);
    const Plan plan = passage->solve({Strategy::VariableRpm}, refined.timeLimit_h);
    const Plan coarse = PreparedPassage::prepare(presetWithRefinement("paper-smooth", 0))
                            ->solve({Strategy::VariableRpm}, refined.timeLimit_h);
    const StrategyResult* r = plan.find(Strategy::VariableRpm);
    const StrategyResult* c = coarse.find(Strategy::VariableRpm);
    ASSERT_TRUE(r && c && r->feasible && c->feasible);
    EXPECT_TRUE(coarse.refinements.empty());
    const ResultRefinement* f = plan.refinementOf(Strategy::VariableRpm);
    ASSERT_NE(f, nullptr);
    EXPECT_NEAR(f->coarseFuel_t, c->fuel_t, 1e-9);
    EXPECT_LE(r->fuel_t, c->fuel_t);
    ASSERT_FALSE(f->rounds.empty());
    ASSERT_EQ(f->rounds.size(), 1U);
    // Each round is reported against the previous answer costed on its own
    // legs, and keeps the cheaper. On the smooth field the coarse route on
    // legs half as long can keep the coarse rpm on both halves, in about the
    // same sea: it costs no more than the coarse answer.
    EXPECT_LE(f->rounds.front().previousFuel_t, c->fuel_t * (1.0 + 1e-4));
    double before_t = c->fuel_t;
    for (const RefinementRound& round : f->rounds) {
        EXPECT_LE(round.fuel_t, round.previousFuel_t);
        EXPECT_LE(round.fuel_t, round.solvedFuel_t);
        EXPECT_NEAR(round.sameLegsChange_pct, 100.0 * (round.fuel_t - round.previousFuel_t) / round.previousFuel_t, 1e-9);
        EXPECT_NEAR(round.change_pct, 100.0 * (round.fuel_t - before_t) / before_t, 1e-9);
        before_t = round.fuel_t;
    }
    // The sea is read along the way (environment.sampling "distance"), so
    // legs half as long no longer meet another sea: the 0.2 % the round
    // gained when each leg was read at its midpoint (898.0 t → 896.3 t) was
    // that reading's. The round may only keep or gain.
    EXPECT_LE(f->rounds.front().change_pct, 0.0);
    EXPECT_GT(f->rounds.front().change_pct, -0.1);
    EXPECT_NEAR(r->fuel_t, f->rounds.back().fuel_t, 1e-9);
    // The first round doubles the 40 stages (a leg cut in two at most) and
    // has a third of the 30 nm spacing.
    EXPECT_GE(f->rounds.front().stages, 70);
    EXPECT_LE(f->rounds.front().stages, 80);
    EXPECT_NEAR(f->rounds.front().lateralSpacing_nm, 10.0, 1e-9);
    const std::string note = r->notes.back();
    EXPECT_EQ(note.rfind("refined " + std::to_string(f->rounds.size()) + " round", 0), 0U) << note;
}

TEST(Refinement, OffForThePresetsSoTheyPrintThePapersFigures)
{
    const Voyage paper = voyageFromJson(voyagePresetJson("paper"), "paper");
    EXPECT_EQ(paper.refinement.maxRounds, 0);
    EXPECT_GT(Voyage{}.refinement.maxRounds, 0);
    const CliRun r = runCli("plan --preset paper");
    ASSERT_EQ(r.status, 0) << r.output;
    for (const char* figure : {"1010.9", "1014.8", "1002.9", "1165.3", "1171.9"})
        EXPECT_NE(r.output.find(figure), std::string::npos) << figure << "\n" << r.output;
    EXPECT_EQ(r.output.find("refined"), std::string::npos) << r.output;
}

TEST(Refinement, BadSettingsNameTheirKey)
{
    auto errorOf = [](const nlohmann::json& refinement) {
        nlohmann::json j = voyagePresetJson("paper");
        j["refinement"] = refinement;
        return passage::test::inputErrorOf([&] { voyageFromJson(j, "v.json"); });
    };
    EXPECT_NE(errorOf({{"max_rounds", 11}}).find("refinement.max_rounds"), std::string::npos);
    EXPECT_NE(errorOf({{"max_rounds", 1.5}}).find("refinement.max_rounds"), std::string::npos);
    EXPECT_NE(errorOf({{"tolerance_pct", -1}}).find("refinement.tolerance_pct"), std::string::npos);
    EXPECT_NE(errorOf({{"rounds", 2}}).find("refinement.rounds: unknown key"), std::string::npos);
    EXPECT_NE(errorOf(3).find("refinement: expected an object"), std::string::npos);
}

TEST(Refinement, CancelDuringARoundStopsThePlan)
{
    const Voyage voyage = presetWithRefinement("paper", 2);
    const PreparedPassagePtr passage = PreparedPassage::prepare(voyage);
    using Clock = std::chrono::steady_clock;
    std::optional<Clock::time_point> askedToStop;
    const Plan plan = passage->solve({Strategy::VariableRpm}, voyage.timeLimit_h, [&](double, const std::string& what) {
        if (what.rfind("refining", 0) == 0 && !askedToStop)
            askedToStop = Clock::now();
        return !askedToStop;
    });
    ASSERT_TRUE(askedToStop);
    EXPECT_TRUE(plan.cancelled);
    const double latency_s = std::chrono::duration<double>(Clock::now() - *askedToStop).count();
    EXPECT_LT(latency_s, 0.2);
}

// ---- The perturbation test, through the command line as a user runs it ----

struct Waypoint {
    double lat = 0.0;
    double lon = 0.0;
};

std::vector<Waypoint> readCsvTrack(const std::filesystem::path& path)
{
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line.rfind("waypoint,name,lat_deg,lon_deg,", 0), 0U) << line;
    std::vector<Waypoint> track;
    while (std::getline(in, line)) {
        std::stringstream s(line);
        std::string index, name, lat, lon;
        std::getline(s, index, ',');
        std::getline(s, name, ',');
        std::getline(s, lat, ',');
        std::getline(s, lon, ',');
        track.push_back({std::stod(lat), std::stod(lon)});
    }
    return track;
}

void writeCsvTrack(const std::filesystem::path& path, const std::vector<Waypoint>& track)
{
    std::ofstream out(path);
    out << "waypoint,name,lat_deg,lon_deg\n";
    out.precision(10);
    for (size_t i = 0; i < track.size(); ++i)
        out << i << ",," << track[i].lat << "," << track[i].lon << "\n";
}

/// Waypoints centre-h .. centre+h moved across the track (to starboard for
/// a positive offset), the centre by offset_nm and the others tapering
/// linearly to zero beyond the group's ends.
std::vector<Waypoint> perturbed(std::vector<Waypoint> track, size_t centre, int h, double offset_nm)
{
    const std::vector<Waypoint> original = track;
    for (int j = -h; j <= h; ++j) {
        const size_t i = static_cast<size_t>(static_cast<std::ptrdiff_t>(centre) + j);
        const LatLon before{original[i - 1].lat, original[i - 1].lon};
        const LatLon after{original[i + 1].lat, original[i + 1].lon};
        const LatLon here{original[i].lat, original[i].lon};
        const double track_deg = geodesicInverse(before, after).initialBearing_deg;
        const double shift_nm = offset_nm * (1.0 - std::abs(j) / static_cast<double>(h + 1));
        const LatLon moved = geodesicDirect(here, track_deg + (shift_nm > 0 ? 90.0 : -90.0),
                                            std::fabs(shift_nm) * kMetresPerNauticalMile);
        track[i] = {moved.lat_deg, moved.lon_deg};
    }
    return track;
}

struct Perturbation {
    double along = 0.5;    ///< where, as a fraction of the waypoints
    int halfWidth = 0;     ///< 0: a single waypoint
    double offset_nm = 0.0;
};

const std::vector<Perturbation> kPerturbations{
    {0.33, 0, 1.0}, {0.33, 0, -1.0}, {0.33, 0, 5.0}, {0.66, 0, -5.0}, {0.66, 0, 20.0},
    {0.5, 3, 5.0},  {0.5, 3, -5.0},  {0.25, 3, 20.0}, {0.75, 3, -20.0},
};

struct Evaluated {
    bool feasible = false;
    double fuel_t = 0.0;
};

Evaluated evaluate(const std::filesystem::path& route, const std::string& voyageArgs, const std::filesystem::path& json)
{
    const CliRun r = runCli("evaluate " + route.string() + " " + voyageArgs + " --strategy variable-rpm -q --json " +
                            json.string());
    EXPECT_TRUE(r.status == 0 || r.status == 3) << r.output;
    if (r.status != 0)
        return {};
    const nlohmann::json j = readJson(json);
    return {true, j["results"][0]["fuel_t"].get<double>()};
}

/// Plans variable-rpm with refinement on, then costs the answer and each
/// perturbation of it with `evaluate`: none may be cheaper than the answer by
/// more than the refinement's tolerance plus the answer's proven gap (the
/// answer is within that gap of the best route of its own grid).
void expectNoCheaperPerturbation(const std::string& name, const std::string& planArgs, const std::string& voyageArgs)
{
    const std::filesystem::path dir = scratchDir(name);
    const CliRun plan = runCli("plan " + planArgs + " --strategy variable-rpm -q --export-dir " + dir.string() +
                               " --format csv --json " + (dir / "plan.json").string());
    ASSERT_EQ(plan.status, 0) << plan.output;
    const nlohmann::json result = readJson(dir / "plan.json")["results"][0];
    ASSERT_TRUE(result.contains("refinement")) << result.dump();
    const double fuel_t = result["fuel_t"].get<double>();
    const double tolerance_pct = readJson(dir / "plan.json")["voyage"]["refinement"]["tolerance_pct"].get<double>() +
                                 result["gap_pct"].get<double>();
    const std::vector<Waypoint> track = readCsvTrack(dir / "variable-rpm.csv");
    ASSERT_GT(track.size(), 20U);

    const Evaluated answer = evaluate(dir / "variable-rpm.csv", voyageArgs, dir / "answer.json");
    ASSERT_TRUE(answer.feasible);
    // evaluate re-solves the rpm of every exported leg; it may find what the
    // answer's proven gap allows (the sea read along the way leaves the
    // refined round's rpm a little short of the best on a forecast), never more.
    EXPECT_LE(answer.fuel_t, fuel_t * (1.0 + 1e-6)) << "evaluate costs the exported answer as the plan did";
    EXPECT_GE(answer.fuel_t, fuel_t * (1.0 - result["gap_pct"].get<double>() / 100.0 - 1e-6))
        << "evaluate costs the exported answer as the plan did, within its proven gap";
    int costed = 0;
    for (const Perturbation& p : kPerturbations) {
        const size_t centre = static_cast<size_t>(p.along * static_cast<double>(track.size() - 1));
        const std::string label = name + " waypoint " + std::to_string(centre) + " ±" + std::to_string(p.halfWidth) +
                                  " moved " + std::to_string(p.offset_nm) + " nm";
        const std::filesystem::path route = dir / ("perturbed_" + std::to_string(costed) + ".csv");
        writeCsvTrack(route, perturbed(track, centre, p.halfWidth, p.offset_nm));
        const Evaluated e = evaluate(route, voyageArgs, dir / "perturbed.json");
        if (!e.feasible)
            continue; // moved onto land or past the time limit: no cheaper route
        ++costed;
        EXPECT_GE(e.fuel_t, fuel_t * (1.0 - tolerance_pct / 100.0))
            << label << ": " << e.fuel_t << " t against the refined " << fuel_t << " t ("
            << 100.0 * (e.fuel_t - fuel_t) / fuel_t << " %)";
    }
    EXPECT_GE(costed, static_cast<int>(kPerturbations.size()) - 2);
}

TEST(RefinementPerturbation, PaperSmooth)
{
    // The default refinement (3 rounds at most) on the preset's grid and rpm steps.
    const std::string args = "--preset paper-smooth --set refinement.max_rounds=3";
    expectNoCheaperPerturbation("paper_smooth", args, args);
}

TEST(RefinementPerturbation, Paper)
{
    const std::string args = "--preset paper --set refinement.max_rounds=3";
    expectNoCheaperPerturbation("paper", args, args);
}

TEST(RefinementPerturbation, GfsForecast)
{
    const std::filesystem::path dir = scratchDir("gfs_voyage");
    nlohmann::json j = voyagePresetJson("paper");
    j.erase("preset");
    j["environment"] = {{"files", {kGfs}}, {"outside_forecast", "hold"}};
    j["speed_loss"].erase("weather_direction");
    j["refinement"] = {{"max_rounds", 3}, {"tolerance_pct", 0.01}};
    const std::filesystem::path voyage = dir / "gfs.json";
    std::ofstream(voyage) << j.dump(2);
    expectNoCheaperPerturbation("gfs", voyage.string(), "--voyage " + voyage.string());
}

} // namespace

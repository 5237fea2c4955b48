#include "sailing/LegModel.h"

#include "geo/Geodesy.h"

#include <algorithm>
#include <cmath>

namespace passage::core {
namespace {

/// Sums the sampled pieces of a leg into its outcome: energy and time in
/// total, rpm, speed through water, weather angle and along-track current
/// as time-weighted means, the worst Beaufort number and current met. The
/// wave period is a mean over the pieces that know it: a missing period
/// (no period field, or land in it) says nothing about the rest of the leg.
class LegSum {
public:
    explicit LegSum(double departure_s) : start_s_(departure_s), now_s_(departure_s) {}

    double now_s() const { return now_s_; }

    /// A piece sailed for dt_s at `rps` with `power_W` (which the power
    /// model may set apart from the piece's own).
    void add(double dt_s, double rps, double power_W, const LegModel::Piece& p)
    {
        if (!std::isnan(p.wavePeriod_s)) {
            periodTime_ += p.wavePeriod_s * dt_s;
            periodKnown_s_ += dt_s;
        }
        if (!std::isnan(p.waveHeight_m) && !(out_.waveHeight_m >= p.waveHeight_m))   // also when none was known yet
            out_.waveHeight_m = p.waveHeight_m;
        out_.energy_J += power_W * dt_s;
        rpsTime_ += rps * dt_s;
        stwDistance_ += p.stw_mps * dt_s;
        angleTime_ += p.angle_deg * dt_s;
        out_.beaufort = std::max(out_.beaufort, p.bn);
        out_.current_mps = std::max(out_.current_mps, p.current_mps);
        out_.currentAlong_mps += p.currentAlong_mps * dt_s;
        now_s_ += dt_s;
    }

    /// The outcome, all but fuel (the caller's SFOC turns energy into fuel).
    LegOutcome finish(double distance_m) const
    {
        LegOutcome o = out_;
        o.time_s = now_s_ - start_s_;
        o.rps = rpsTime_ / o.time_s;
        o.speedThroughWater_mps = stwDistance_ / o.time_s;
        o.speedOverGround_mps = distance_m / o.time_s;
        o.weatherAngle_deg = angleTime_ / o.time_s;
        o.currentAlong_mps /= o.time_s;
        o.wavePeriod_s = periodKnown_s_ > 0.0 ? periodTime_ / periodKnown_s_ : kNaN;
        o.feasible = true;
        return o;
    }

private:
    LegOutcome out_;
    double start_s_;
    double now_s_;
    double rpsTime_ = 0.0;
    double stwDistance_ = 0.0;
    double angleTime_ = 0.0;
    double periodTime_ = 0.0;
    double periodKnown_s_ = 0.0;
};

} // namespace

LegSample legPiece(const LatLon& from, const LatLon& to, double length_m, double t0, double t1, const LatLon* seaAt)
{
    LegSample s;
    const LatLon middle = geodesicInterpolate(from, to, 0.5 * (t0 + t1));
    s.midpoint = seaAt ? *seaAt : middle;
    s.distance_m = length_m * (t1 - t0);
    s.course_deg = geodesicInverse(middle, to).initialBearing_deg;
    s.sinCourse = std::sin(s.course_deg * kDegToRad);
    s.cosCourse = std::cos(s.course_deg * kDegToRad);
    return s;
}

LegGeometry makeLegGeometry(const LatLon& from, const LatLon& to, int samplesPerLeg)
{
    LegGeometry g;
    g.from = from;
    g.to = to;
    const GeodesicInverse inv = geodesicInverse(from, to);
    g.distance_m = inv.distance_m;
    g.course_deg = inv.initialBearing_deg;
    const int n = std::max(1, samplesPerLeg);
    g.samples.reserve(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
        g.samples.push_back(legPiece(from, to, g.distance_m, static_cast<double>(i) / n, (i + 1.0) / n));
    return g;
}

LegGeometry makeLegGeometry(const LatLon& from, const LatLon& to, const SeaSampling& sampling)
{
    if (sampling.reading == SeaReading::Stage)
        return makeLegGeometry(from, to, 1);
    const double length_nm = geodesicInverse(from, to).distance_m / kMetresPerNauticalMile;
    const double pieces = std::ceil(length_nm / sampling.spacing_nm - 1e-9);
    return makeLegGeometry(from, to, std::max(sampling.minPiecesPerLeg, static_cast<int>(std::min(pieces, 1e6))));
}

LegModel::LegModel(const LegModelSettings& v, EnvironmentPtr environment)
    : ship_(v.ship),
      loss_{v.speedLoss.cformK, v.speedLoss.clipGain},
      lossRange_(v.ship.displacement_m3, v.speedLoss.cformK),
      environment_(std::move(environment)),
      direction_(v.speedLoss.weatherDirection),
      currentModel_(v.currentModel),
      powerModel_(v.powerModel),
      sfoc_g_per_kWh_(v.sfoc_g_per_kWh),
      rpsMin_(v.rpmMin / 60.0),
      rpsMax_(v.rpmMax / 60.0),
      clampAtRpmLimit_(v.fixedSpeedClampAtRpmLimit),
      limits_(v.limits)
{
}

int LegModel::limitsBroken(const Conditions& c) const
{
    return limits_.broken(c);
}

double LegModel::weatherAngle(double course_deg, const Conditions& c) const
{
    switch (direction_) {
    case WeatherDirection::Head: return 0.0;
    case WeatherDirection::Bow: return 45.0;
    case WeatherDirection::Beam: return 90.0;
    case WeatherDirection::Quarter: return 135.0;
    case WeatherDirection::Following: return 180.0;
    case WeatherDirection::Data: break;
    }
    if (std::isnan(c.weatherFrom_deg))
        return 0.0; // no direction in the data: assume the worst, a head sea
    const double d = std::fabs(longitudeDifference(course_deg, c.weatherFrom_deg));
    return d; // 0 when the weather comes from ahead
}

double LegModel::speedMadeGood(double stw, double along, double across) const
{
    if (!(stw > 0.0))
        return kNaN;
    double sog = kNaN;
    if (currentModel_ == CurrentModel::Exact) {
        if (std::fabs(across) >= stw)
            return kNaN;
        sog = std::sqrt(stw * stw - across * across) + along;
    } else {
        // Paper eq. 17-18 in a frame with the track along x: the heading is
        // corrected by the linearised crab angle, and the speed change is
        // the length of the resulting velocity minus the speed through water.
        const double theta = -across / stw;
        const double vx = stw * std::cos(theta) + along;
        const double vy = stw * std::sin(theta) + across;
        sog = std::hypot(vx, vy);
    }
    return sog > 0.0 ? sog : kNaN;
}

LegModel::Piece LegModel::pieceAtRps(const LegSample& s, const Conditions& c, double rps) const
{
    Piece p;
    const double calm = ship_.calmSpeed_mps(rps);
    if (!(calm > 0.0) || std::isnan(c.beaufort) || limitsBroken(c) != 0)
        return p;
    p.bn = c.beaufort;
    p.waveHeight_m = c.waveHeight_m;
    p.wavePeriod_s = c.wavePeriod_s;
    p.angle_deg = weatherAngle(s.course_deg, c);
    const double pct = loss_.lossPercent(ship_, calm, c.beaufort, p.angle_deg);
    p.stw_mps = calm * (1.0 - pct / 100.0);
    const double ce = std::isnan(c.currentEast_mps) ? 0.0 : c.currentEast_mps;
    const double cn = std::isnan(c.currentNorth_mps) ? 0.0 : c.currentNorth_mps;
    p.currentAlong_mps = ce * s.sinCourse + cn * s.cosCourse;
    const double across = ce * s.cosCourse - cn * s.sinCourse;
    p.current_mps = std::sqrt(ce * ce + cn * cn);
    p.sog_mps = speedMadeGood(p.stw_mps, p.currentAlong_mps, across);
    if (std::isnan(p.sog_mps))
        return p;
    p.power_W = ship_.propellerPower_W(rps, p.stw_mps);
    p.feasible = p.power_W > 0.0;
    return p;
}

void LegModel::angleRange(double course_deg, const SeaRange& r, double& least, double& most) const
{
    if (direction_ != WeatherDirection::Data || std::isnan(r.fromStart_deg)) {
        least = most = weatherAngle(course_deg, Conditions{}); // a set direction, or a head sea
        return;
    }
    if (r.fromWidth_deg >= 360.0) {
        least = 0.0;
        most = 180.0;
        return;
    }
    // The bearings relative to the course, d0 … d1; the angle is |d| folded
    // into [0, 180].
    const double d0 = longitudeDifference(course_deg, r.fromStart_deg), d1 = d0 + r.fromWidth_deg;
    const double a0 = std::fabs(d0), a1 = std::fabs(longitudeDifference(course_deg, r.fromStart_deg + r.fromWidth_deg));
    least = std::min(a0, a1);
    most = std::max(a0, a1);
    if ((d0 <= 0.0 && d1 >= 0.0) || d1 >= 360.0)
        least = 0.0; // passes dead ahead
    if (d0 <= 180.0 && d1 >= 180.0)
        most = 180.0; // passes dead astern
}

void LegModel::currentParts(const LegSample& s, const SeaRange& r, double& alongLeast, double& alongMost,
                            double& acrossLeast, double& acrossMost)
{
    if (!std::isfinite(r.currentEastLeast) || !std::isfinite(r.currentEastMost) || !std::isfinite(r.currentNorthLeast) ||
        !std::isfinite(r.currentNorthMost)) {
        alongLeast = -std::numeric_limits<double>::infinity();
        alongMost = acrossMost = std::numeric_limits<double>::infinity();
        acrossLeast = 0.0;
        return;
    }
    // Both parts are linear in the current, so the box's corners bound them.
    alongLeast = acrossLeast = std::numeric_limits<double>::infinity();
    alongMost = -alongLeast;
    double acrossLo = alongLeast, acrossHi = -alongLeast;
    for (double e : {r.currentEastLeast, r.currentEastMost})
        for (double n : {r.currentNorthLeast, r.currentNorthMost}) {
            const double along = e * s.sinCourse + n * s.cosCourse, across = e * s.cosCourse - n * s.sinCourse;
            alongLeast = std::min(alongLeast, along);
            alongMost = std::max(alongMost, along);
            acrossLo = std::min(acrossLo, across);
            acrossHi = std::max(acrossHi, across);
        }
    acrossLeast = acrossLo <= 0.0 && acrossHi >= 0.0 ? 0.0 : std::min(std::fabs(acrossLo), std::fabs(acrossHi));
    acrossMost = std::max(std::fabs(acrossLo), std::fabs(acrossHi));
}

double LegModel::alphaAt(double calmSpeed_mps) const
{
    return kwonAlpha(ship_.blockCoefficient, calmSpeed_mps / std::sqrt(kGravity_mps2 * ship_.lpp_m));
}

LegModel::SeaBounds LegModel::seaBounds(const LegSample& s, const SeaRange& r) const
{
    SeaBounds b;
    if (!r.data)
        return b;
    // The seas the limits let a ship sail in; a range wholly past one is
    // never sailed.
    double bnLeast = r.beaufortLeast, bnMost = r.beaufortMost;
    if (limits_.maxBeaufort) {
        if (bnLeast > *limits_.maxBeaufort + 1e-9)
            return b;
        bnMost = std::min(bnMost, *limits_.maxBeaufort + 1e-9);
    }
    if (limits_.maxWaveHeight_m && r.waveHeightLeast > *limits_.maxWaveHeight_m)
        return b;
    double angleLeast = 0.0, angleMost = 0.0;
    angleRange(s.course_deg, r, angleLeast, angleMost);
    lossRange_.range(angleLeast, angleMost, bnLeast, bnMost, r.wholeBeaufort, b.factorLeast, b.factorMost);
    currentParts(s, r, b.alongLeast, b.alongMost, b.acrossLeast, b.acrossMost);
    for (double e : {r.currentEastLeast, r.currentEastMost})
        for (double n : {r.currentNorthLeast, r.currentNorthMost})
            b.currentMost = std::max(b.currentMost, std::sqrt(e * e + n * n));
    b.sailable = true;
    return b;
}

LegModel::PieceBounds LegModel::pieceBounds(const SeaBounds& sea, double rps, double calm, double alpha) const
{
    PieceBounds b;
    if (!sea.sailable || !(calm > 0.0))
        return b;
    // α > 0 (paper Table 1), so the loss's least and most follow the factor's.
    double pctLeast = alpha * sea.factorLeast, pctMost = alpha * sea.factorMost;
    if (loss_.clipGain) {
        pctLeast = std::max(0.0, pctLeast);
        pctMost = std::max(0.0, pctMost);
    }
    b.stwMost_mps = calm * (1.0 - pctLeast / 100.0);
    b.stwLeast_mps = calm * (1.0 - pctMost / 100.0);
    if (!(b.stwMost_mps > 0.0))
        return b;
    if (currentModel_ == CurrentModel::Exact) {
        // sog = √(stw² − across²) + along rises with stw and along and falls with |across|.
        if (sea.acrossLeast >= b.stwMost_mps)
            return b;
        b.sogMost_mps = std::sqrt(b.stwMost_mps * b.stwMost_mps - sea.acrossLeast * sea.acrossLeast) + sea.alongMost;
        b.sogLeast_mps = b.stwLeast_mps > sea.acrossMost
                             ? std::sqrt(b.stwLeast_mps * b.stwLeast_mps - sea.acrossMost * sea.acrossMost) + sea.alongLeast
                             : 0.0;
    } else {
        // The linearised model sails the speed through water on a heading
        // plus the current: its length lies within stw ± |current|.
        b.sogMost_mps = b.stwMost_mps + sea.currentMost;
        b.sogLeast_mps = b.stwLeast_mps - sea.currentMost;
    }
    if (!(b.sogMost_mps > 0.0))
        return b;
    b.powerLeast_W = ship_.leastPropellerPower_W(rps, rps, b.stwLeast_mps, b.stwMost_mps);
    b.feasible = true;
    return b;
}

void LegModel::boundsAtRpsLevels(const LegGeometry& leg, const double* rps, int count, double from_s, double to_s,
                                 LegBounds* out) const
{
    constexpr double kInf = std::numeric_limits<double>::infinity();
    thread_local std::vector<double> leastTime, mostTime, energy, spanFrom, spanTo;
    thread_local std::vector<int> sailing;
    thread_local std::vector<SeaRange> ranges;
    const size_t n = static_cast<size_t>(std::max(0, count));
    leastTime.assign(n, 0.0);
    mostTime.assign(n, 0.0);
    energy.assign(n, 0.0);
    sailing.resize(n);
    for (int i = 0; i < count; ++i) {
        sailing[static_cast<size_t>(i)] = i;
        out[i] = LegBounds{};
    }
    thread_local std::vector<int> group;
    thread_local std::vector<double> calm, alpha;
    thread_local std::vector<SeaBounds> seas;
    calm.resize(n);
    alpha.resize(n);
    for (size_t i = 0; i < n; ++i) {
        calm[i] = ship_.calmSpeed_mps(rps[i]);
        alpha[i] = alphaAt(calm[i]);
    }
    for (const LegSample& s : leg.samples) {
        // Levels whose spans at the piece nearly coincide share one range
        // over their union: it holds each of theirs, and the sea is read
        // once for them. A group grows while its union is no wider than a
        // tenth more than its widest span, plus 5 s. On the 10-day
        // benchmark at 40 stages × 10 a side the plan took 62 s without
        // groups, gap 0.059 %; 35 s with these, the same gap; 27 s and
        // 0.073 % with groups up to a quarter more plus 30 s, which at 21
        // a side needed a third round (533 s instead of 206 s).
        spanFrom.clear();
        spanTo.clear();
        group.assign(sailing.size(), 0);
        double groupFrom = 0.0, groupTo = 0.0, widest = 0.0;
        for (size_t j = 0; j < sailing.size(); ++j) {
            const size_t i = static_cast<size_t>(sailing[j]);
            const double a = from_s + leastTime[i], b = to_s + mostTime[i];
            const double from = std::min(groupFrom, a), to = std::max(groupTo, b);
            const double wide = std::max(widest, b - a);
            if (j > 0 && to - from <= 1.1 * wide + 5.0) {
                groupFrom = spanFrom.back() = from;
                groupTo = spanTo.back() = to;
                widest = wide;
            } else {
                spanFrom.push_back(groupFrom = a);
                spanTo.push_back(groupTo = b);
                widest = b - a;
            }
            group[j] = static_cast<int>(spanFrom.size()) - 1;
        }
        ranges.resize(spanFrom.size());
        environment_->rangesOver(s.midpoint, spanFrom.data(), spanTo.data(), static_cast<int>(spanFrom.size()),
                                 ranges.data());
        seas.resize(ranges.size());
        for (size_t k = 0; k < ranges.size(); ++k)
            seas[k] = seaBounds(s, ranges[k]);
        size_t kept = 0;
        for (size_t j = 0; j < sailing.size(); ++j) {
            const size_t i = static_cast<size_t>(sailing[j]);
            const PieceBounds p = pieceBounds(seas[static_cast<size_t>(group[j])], rps[i], calm[i], alpha[i]);
            if (!p.feasible)
                continue;
            const double fastest = s.distance_m / p.sogMost_mps;
            leastTime[i] += fastest;
            mostTime[i] += p.sogLeast_mps > 0.0 ? s.distance_m / p.sogLeast_mps : kInf;
            energy[i] += p.powerLeast_W * fastest;
            sailing[kept++] = static_cast<int>(i);
        }
        sailing.resize(kept);
    }
    for (int i : sailing) {
        const size_t k = static_cast<size_t>(i);
        out[i] = {true, leastTime[k], mostTime[k], fuelForEnergy_kg(energy[k])};
    }
}

LegBounds LegModel::boundsAtSpeedOverGround(const LegGeometry& leg, double target_mps, double from_s, double to_s) const
{
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double leastTime = 0.0, mostTime = 0.0, energy = 0.0;
    for (const LegSample& s : leg.samples) {
        const SeaBounds sea = seaBounds(s, environment_->rangeOver(s.midpoint, from_s + leastTime, to_s + mostTime));
        auto at = [&](double rps) {
            const double calm = ship_.calmSpeed_mps(rps);
            return pieceBounds(sea, rps, calm, alphaAt(calm));
        };
        // A piece is sailed only where the top rpm sails it (rpsHolding).
        const PieceBounds top = at(rpsMax_);
        if (!top.feasible)
            return {};
        const PieceBounds bottom = at(rpsMin_);
        const bool someNeedMore = top.sogLeast_mps < target_mps;
        const bool someNeedLess = !bottom.feasible || bottom.sogMost_mps > target_mps;
        if (!clampAtRpmLimit_ && top.sogMost_mps < target_mps)
            return {}; // no sea of the range lets the top rpm hold the speed
        // Speed over ground: the target, or at a limit's rpm when clamped.
        double sogMost = target_mps, sogLeast = target_mps;
        if (clampAtRpmLimit_) {
            if (bottom.feasible)
                sogMost = std::max(sogMost, bottom.sogMost_mps);
            if (someNeedMore)
                sogLeast = std::min(sogLeast, top.sogLeast_mps);
        }
        // The least rpm any sea of the range holds the target at: below it
        // even the most favourable sea makes less than the target.
        double nLeast = rpsMin_;
        if (!(bottom.feasible && bottom.sogMost_mps >= target_mps)) {
            if (top.sogMost_mps < target_mps) {
                nLeast = rpsMax_;
            } else {
                double lo = rpsMin_, hi = rpsMax_;
                for (int it = 0; it < 40 && hi - lo > 1e-9 * rpsMax_; ++it) {
                    const double mid = 0.5 * (lo + hi);
                    const PieceBounds m = at(mid);
                    (m.feasible && m.sogMost_mps >= target_mps ? hi : lo) = mid;
                }
                nLeast = lo;
            }
        }
        double powerLeast = 0.0;
        if (powerModel_ == PowerModel::Paper) {
            double vLeast = 0.0, vMost = 0.0, pLeast = 0.0, pMost = 0.0;
            cubicRange(ship_.calmSpeed, nLeast, rpsMax_, vLeast, vMost);
            cubicRange(ship_.deliveredPower, vLeast, vMost, pLeast, pMost);
            powerLeast = std::max(0.0, pLeast * 1000.0);
        } else {
            // The speed through water of a sea that holds the target: from
            // the current (sog = √(stw² − across²) + along, or stw ± |current|),
            // or a limit's own when clamped there.
            double stwLeast = 0.0, stwMost = 0.0;
            if (currentModel_ == CurrentModel::Exact) {
                const double aheadLeast = std::max(0.0, target_mps - sea.alongMost), aheadMost = target_mps - sea.alongLeast;
                stwLeast = std::sqrt(aheadLeast * aheadLeast + sea.acrossLeast * sea.acrossLeast);
                stwMost = std::sqrt(aheadMost * aheadMost + sea.acrossMost * sea.acrossMost);
            } else {
                stwLeast = std::max(0.0, target_mps - sea.currentMost);
                stwMost = target_mps + sea.currentMost;
            }
            if (clampAtRpmLimit_ && someNeedMore) {
                stwLeast = std::min(stwLeast, top.stwLeast_mps);
                stwMost = std::max(stwMost, top.stwMost_mps);
            }
            if (clampAtRpmLimit_ && someNeedLess && bottom.feasible) {
                stwLeast = std::min(stwLeast, bottom.stwLeast_mps);
                stwMost = std::max(stwMost, bottom.stwMost_mps);
            }
            // At any rpm from nLeast up.
            powerLeast = ship_.leastPropellerPower_W(nLeast, rpsMax_, stwLeast, stwMost);
        }
        const double fastest = s.distance_m / sogMost;
        leastTime += fastest;
        mostTime += sogLeast > 0.0 ? s.distance_m / sogLeast : kInf;
        energy += powerLeast * fastest;
    }
    return {true, leastTime, mostTime, fuelForEnergy_kg(energy)};
}

double LegModel::fuelForEnergy_kg(double energy_J) const
{
    return energy_J / 3.6e6 * sfoc_g_per_kWh_ / 1000.0;
}

LegOutcome LegModel::atRps(const LegGeometry& leg, double rps, double departure_s) const
{
    return atRpsGiven(leg, rps, departure_s, nullptr, 0);
}

void LegModel::atRpsLevels(const LegGeometry& leg, const double* rps, int count, double departure_s, LegOutcome* out) const
{
    if (leg.samples.empty() || count <= 0)
        return;
    if (!environment_->timeDependent()) {
        // A static sea is the same at every piece whatever the level's
        // timing: each piece is looked up once for all levels.
        thread_local std::vector<Conditions> seas;
        seas.clear();
        for (const LegSample& s : leg.samples)
            seas.push_back(environment_->at(s.midpoint, departure_s));
        for (int i = 0; i < count; ++i)
            out[i] = atRpsGiven(leg, rps[i], departure_s, seas.data(), seas.size());
        return;
    }
    // A sea that changes in time: piece by piece, every level still sailing
    // meets the piece at its own time, and the place is looked up once for
    // them all. Each level adds its pieces in order, as atRps() does.
    thread_local std::vector<LegSum> sums;
    thread_local std::vector<int> sailing;
    thread_local std::vector<double> times;
    thread_local std::vector<Conditions> seas;
    sums.assign(static_cast<size_t>(count), LegSum(departure_s));
    sailing.resize(static_cast<size_t>(count));
    for (int i = 0; i < count; ++i) {
        sailing[static_cast<size_t>(i)] = i;
        out[i] = LegOutcome{};
    }
    for (const LegSample& s : leg.samples) {
        times.clear();
        for (int i : sailing)
            times.push_back(sums[static_cast<size_t>(i)].now_s());
        seas.resize(times.size());
        environment_->atTimes(s.midpoint, times.data(), static_cast<int>(times.size()), seas.data());
        size_t kept = 0;
        for (size_t j = 0; j < sailing.size(); ++j) {
            const int i = sailing[j];
            const Piece p = pieceAtRps(s, seas[j], rps[i]);
            if (!p.feasible)
                continue;
            sums[static_cast<size_t>(i)].add(s.distance_m / p.sog_mps, rps[i], p.power_W, p);
            sailing[kept++] = i;
        }
        sailing.resize(kept);
    }
    for (int i : sailing) {
        out[i] = sums[static_cast<size_t>(i)].finish(leg.distance_m);
        out[i].fuel_kg = fuelForEnergy_kg(out[i].energy_J);
    }
}

LegOutcome LegModel::atRpsGiven(const LegGeometry& leg, double rps, double departure_s, const Conditions* given,
                                size_t givenCount) const
{
    LegSum sum(departure_s);
    for (size_t i = 0; i < leg.samples.size(); ++i) {
        const LegSample& s = leg.samples[i];
        const Conditions c = i < givenCount ? given[i] : environment_->at(s.midpoint, sum.now_s());
        const Piece p = pieceAtRps(s, c, rps);
        if (!p.feasible)
            return LegOutcome{};
        sum.add(s.distance_m / p.sog_mps, rps, p.power_W, p);
    }
    LegOutcome out = sum.finish(leg.distance_m);
    out.fuel_kg = fuelForEnergy_kg(out.energy_J);
    return out;
}

namespace {

/// The Illinois method on a bracket lo < hi with flo ≤ 0 ≤ fhi: the root
/// into n, the piece there into pm.
template <typename Residual>
void illinois(const Residual& residual, double lo, double hi, double flo, double fhi, double& n, LegModel::Piece& pm)
{
    int side = 0;
    for (int it = 0; it < 60; ++it) {
        n = (lo * fhi - hi * flo) / (fhi - flo);
        const double fm = residual(n, pm);
        if (std::fabs(fm) < 1e-9 || hi - lo < 1e-12)
            return;
        if (fm > 0.0) {
            hi = n;
            fhi = fm;
            if (side == 1)
                flo *= 0.5;
            side = 1;
        } else {
            lo = n;
            flo = fm;
            if (side == -1)
                fhi *= 0.5;
            side = -1;
        }
    }
}

/// Neighbouring pieces of a leg need nearly the same rpm: a bracket of
/// ±0.5 % round the last piece's holds the next one's in all but a change
/// of sea, and takes a third of the steps of the full range.
constexpr double kNeighbourBracket = 0.005;

} // namespace

bool LegModel::rpsHolding(const LegSample& s, const Conditions& c, double target_mps, double guess, double& n,
                          Piece& pm) const
{
    // Speed over ground rises with rpm (calm speed rises, Kwon's loss falls
    // with Froude number), so the rpm that holds the target is bracketed by
    // the limits and found by the Illinois method.
    auto residual = [&](double rps, Piece& p) {
        p = pieceAtRps(s, c, rps);
        return p.feasible ? p.sog_mps - target_mps : -target_mps;
    };
    Piece plo, phi;
    if (guess > 0.0) {
        const double lo = std::max(rpsMin_, guess * (1.0 - kNeighbourBracket));
        const double hi = std::min(rpsMax_, guess * (1.0 + kNeighbourBracket));
        const double flo = residual(lo, plo), fhi = residual(hi, phi);
        if (lo < hi && plo.feasible && phi.feasible && flo < 0.0 && fhi > 0.0) {
            illinois(residual, lo, hi, flo, fhi, n, pm);
            return pm.feasible;
        }
    }
    const double lo = rpsMin_, hi = rpsMax_;
    const double flo = residual(lo, plo), fhi = residual(hi, phi);
    n = lo;
    if (fhi < 0.0 || flo > 0.0 || !phi.feasible) {
        // Needs more than the top rpm, or less than the least.
        if (!clampAtRpmLimit_)
            return false;
        n = fhi < 0.0 || !phi.feasible ? hi : lo;
        pm = n == hi ? phi : plo;
        return pm.feasible;
    }
    if (flo == 0.0 && plo.feasible) {
        pm = plo;
        return true;
    }
    illinois(residual, lo, hi, flo, fhi, n, pm);
    return pm.feasible;
}

LegOutcome LegModel::atSpeedOverGround(const LegGeometry& leg, double target_mps, double departure_s) const
{
    LegSum sum(departure_s);
    double n = 0.0;
    for (const LegSample& s : leg.samples) {
        const Conditions c = environment_->at(s.midpoint, sum.now_s());
        Piece pm;
        if (!rpsHolding(s, c, target_mps, n, n, pm))
            return LegOutcome{};
        const double dt = s.distance_m / (std::fabs(pm.sog_mps - target_mps) < 1e-6 ? target_mps : pm.sog_mps);
        const double power = powerModel_ == PowerModel::Paper ? ship_.paperPower_W(ship_.calmSpeed_mps(n)) : pm.power_W;
        if (!(power > 0.0))
            return LegOutcome{};
        sum.add(dt, n, power, pm);
    }
    LegOutcome out = sum.finish(leg.distance_m);
    out.fuel_kg = fuelForEnergy_kg(out.energy_J);
    return out;
}

} // namespace passage::core

#pragma once

#include "environment/Environment.h"

namespace passage::core {

/// The paper's analytic sea (paper §5.2, model.md §5): a static Beaufort
/// field BN = 3 + round(3.3 cos(lat) sin(lon)) and a 0.2 m/s gyre current
/// along ellipses centred at 40° N, 180°, turning clockwise.
class PaperEnvironment final : public Environment {
public:
    struct Settings {
        bool anglesInRadians = true;   ///< feed the degree numbers to cos/sin as radians
        double currentSpeed_mps = 0.2;
        double centreLat_deg = 40.0;
        double centreLon_deg = 180.0;
        double semiAxisLon_deg = 40.0;
        double semiAxisLat_deg = 15.0;
    };

    explicit PaperEnvironment(const Settings& settings);

    Conditions at(const LatLon& position, double time_s) const override;
    std::string describe() const override;
    bool hasCurrents() const override { return settings_.currentSpeed_mps != 0.0; }

    /// The Beaufort number alone (integer valued, clamped to 0…12).
    double beaufort(const LatLon& position) const;

private:
    Settings settings_;
};

/// No wind, no waves, no current.
class CalmEnvironment final : public Environment {
public:
    Conditions at(const LatLon&, double) const override { return {}; }
    std::string describe() const override { return "calm sea: BN 0, no current"; }
    bool isCalm() const override { return true; }
};

} // namespace passage::core

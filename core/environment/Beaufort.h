#pragma once

namespace passage::core {

/// Beaufort number from 10 m wind speed and from significant wave height, as
/// model.md §9 states. NaN in, NaN out.
///
/// Continuous BN from wind: BN = (U / 0.836)^(2/3), U in m/s.
double beaufortFromWindSpeed(double windSpeed_mps);

/// The WMO band (integer 0..12) the wind speed falls in, by the band lower
/// bounds 0, 0.3, 1.6, 3.4, 5.5, 8.0, 10.8, 13.9, 17.2, 20.8, 24.5, 28.5,
/// 32.7 m/s.
double beaufortBandFromWindSpeed(double windSpeed_mps);

/// Continuous BN from significant wave height by inverting the WMO table of
/// probable wave height (BN 1..12: 0.1, 0.2, 0.6, 1.0, 2.0, 3.0, 4.0, 5.5, 7.0,
/// 9.0, 11.5, 14 m) piecewise linearly, with BN 0 at 0 m; capped at 12.
double beaufortFromWaveHeight(double significantWaveHeight_m);

/// The continuous BN from waves rounded half up to an integer band 0..12.
double beaufortBandFromWaveHeight(double significantWaveHeight_m);

} // namespace passage::core

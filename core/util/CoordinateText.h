#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace passage::core {

// Latitudes and longitudes as a chart writes them, and as a navigator
// types them: signed decimal degrees ("-146.17"), decimal degrees with the
// hemisphere ("146.17 W", "W146.17", "146.17°W"), degrees and decimal
// minutes ("146°10.2′ W", "146 10.2 W") or degrees, minutes and seconds
// ("146°10′12″ W"). ' and " stand for ′ and ″.

enum class CoordinateAxis { Latitude, Longitude };

/// The signed degrees `text` names (north and east positive), or nothing
/// with `why` saying what was wrong: an unknown word, a hemisphere of the
/// other axis ("E" for a latitude), a sign together with a hemisphere,
/// minutes or seconds of 60 or more, or a place outside 90° S to 90° N
/// (latitude) or 180° W to 180° E (longitude).
std::optional<double> parseCoordinate(std::string_view text, CoordinateAxis axis, std::string* why = nullptr);

/// `degrees` as its magnitude, a degree sign and the hemisphere, with at
/// most `decimals` decimals and at least two ("146.17° W", "34.80° N",
/// "0.00° N"); a longitude is first brought into [-180, 180]. The text
/// reads back through parseCoordinate to `degrees` rounded to `decimals`.
std::string formatCoordinate(double degrees, CoordinateAxis axis, int decimals = 4);

/// `degrees` as degrees and decimal minutes: "146°10.20′ W".
std::string formatCoordinateDegreesMinutes(double degrees, CoordinateAxis axis, int minuteDecimals = 2);

} // namespace passage::core

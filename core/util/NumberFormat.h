#pragma once

#include "geo/LatLon.h"

#include <string>
#include <string_view>

namespace passage::core {

// Numbers as text, the same in every locale: the C locale's '.' even where
// the GUI has set a locale with a decimal comma (Qt calls setlocale).

/// `value` with exactly `decimals` decimals, as printf's "%.*f" in the C
/// locale writes it ("inf", "nan" for those).
std::string fixedText(double value, int decimals);

/// fixedText, or `missing` when the value is not finite (a table's "-").
std::string fixedTextOr(double value, int decimals, std::string_view missing);

/// `value` with at most `decimals` decimals and no trailing zeros ("12.5",
/// "3", never "-0"): route files and messages. 9 decimals keep positions to
/// 1e-9 degree (0.1 mm) and times to 4 ms.
std::string trimmedFixedText(double value, int decimals = 9);

/// A latitude as its magnitude and hemisphere: "34.800N", with
/// `degreeSign` between them ("34.8°N"). 0 and -0 are N.
std::string latitudeText(double lat_deg, int decimals, std::string_view degreeSign = {});

/// A longitude, first brought into [-180, 180), as its magnitude and E/W.
std::string longitudeText(double lon_deg, int decimals, std::string_view degreeSign = {});

/// "34.800N 140.200E".
std::string positionText(const LatLon& position, int decimals);

} // namespace passage::core

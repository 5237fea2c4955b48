#pragma once
// An imported route is someone else's: before it is sailed it must keep to
// the sea, or its fuel is a figure for a voyage through Denver.
#include "geo/LatLon.h"
#include "voyage/Voyage.h"

#include <string>
#include <vector>

namespace passage::core {

/// Land a leg may cross and still count as at sea: the shipped 1:50m coast
/// is about a kilometre out, and a route hugging a headland or entering a
/// harbour crosses a little of it.
inline constexpr double kMaxLandCrossing_nm = 10.0;

/// Throws InputError naming `where`, the leg and the first position on land
/// when a leg of `track` runs over more than kMaxLandCrossing_nm of the
/// voyage's land (its "land" setting; nothing is checked for "none").
void requireTrackAtSea(const Voyage& voyage, const std::vector<LatLon>& track, const std::string& where);

} // namespace passage::core

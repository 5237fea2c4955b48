// Layering probe, compiled only by the test layering_downward_include_builds:
// strategy/ sits above search/ and geo/, so these are found.
#include "geo/LatLon.h"
#include "search/RouteGraph.h"

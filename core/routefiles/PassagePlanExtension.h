#pragma once

#include "routefiles/Route.h"
#include "routefiles/XmlDocument.h"

#include <string>

namespace passage::core {

class XmlWriter;

/// "passage:<local>": an element name in passage's namespace (PassageNamespace.h).
std::string passageName(const char* local);

/// The route-wide <passage:plan strategy= ship= departureTime=> element with
/// its <passage:provenance key= value=> children, as RTZ (inside its
/// <routeInfo> extension) and GPX (inside <rte><extensions>) carry it.
void writePassagePlan(XmlWriter& w, const Route& route);

/// Reads every <passage:plan> below `container` (may be null) into the
/// route: strategy and ship where given, the departure time (kept as
/// written, checked to be an ISO 8601 time), the provenance. Throws
/// InputError naming the file and line of a departure time it cannot read.
void readPassagePlan(const XmlDocument& doc, const xmlNode* container, Route& route);

} // namespace passage::core

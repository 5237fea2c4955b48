#pragma once

namespace passage::core {

/// The XML namespace of what passage adds to RTZ, GPX and KML files (rpm,
/// fuel, precise ETAs), and the prefix it is written with. A URN (RFC 8141
/// syntax): passage has no web site to host a schema, and a URL that
/// resolves nowhere would pretend otherwise.
inline constexpr const char* kPassageNamespace = "urn:passage:route-extension:1";
inline constexpr const char* kPassagePrefix = "passage";

} // namespace passage::core

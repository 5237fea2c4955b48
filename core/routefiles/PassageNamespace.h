#pragma once

namespace passage::core {

/// The XML namespace of what passage adds to RTZ, GPX and KML files (rpm,
/// fuel, precise ETAs), and the prefix it is written with.
inline constexpr const char* kPassageNamespace = "https://passage.example/route-extension/1";
inline constexpr const char* kPassagePrefix = "passage";

} // namespace passage::core

#pragma once
// JSON read from a user's file or command line, parsed with the limits every
// such input gets: a nesting depth, no duplicate keys, numbers that fit a
// double. nlohmann-json parses deep input iteratively, but copying, printing
// and comparing a document recurse, so a file nested 100 000 levels deep
// would overflow the stack later; it is refused here instead.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

namespace passage::core {

/// The deepest nesting of arrays and objects accepted in any JSON input. A
/// voyage file nests 4 levels, a GeoJSON MultiLineString 6.
inline constexpr int kMaxJsonDepth = 64;

/// The longest piece of an input value quoted in an error message.
inline constexpr std::size_t kMaxQuotedChars = 200;

/// `text` cut to kMaxQuotedChars characters (at a UTF-8 boundary) with "…"
/// appended when it was longer.
std::string quotedExcerpt(const std::string& text);

/// The JSON text of `value` for an error message, cut by quotedExcerpt.
std::string jsonExcerpt(const nlohmann::json& value);

/// Parses `text` as JSON. Throws InputError naming `where` for malformed JSON
/// (with the line and column), nesting deeper than kMaxJsonDepth, a key
/// given twice in one object, or a number outside a double's range (naming
/// the key path, e.g. grid.stages).
nlohmann::json parseJsonInput(const std::string& text, const std::string& where);

/// The 1-based line and column of byte `offset` of `text`, as "line L, column C".
std::string lineAndColumn(const std::string& text, std::size_t offset);

} // namespace passage::core

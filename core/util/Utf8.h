#pragma once
// Text a user gives (a --set word, a CSV route's names, a command-line file
// name) must be UTF-8: it reaches JSON output, whose writer refuses any other
// bytes, and the map's labels. It is checked where it enters, so the error
// names the input instead of surfacing later as an internal error.
#include <cstddef>
#include <string>
#include <string_view>

namespace passage::core {

/// The offset of the first byte of `text` that does not begin or continue a
/// well-formed UTF-8 sequence (RFC 3629: no overlong forms, no surrogates,
/// nothing past U+10FFFF), or std::string_view::npos when all of it is UTF-8.
std::size_t firstInvalidUtf8(std::string_view text);

/// `text` with each byte that is not part of well-formed UTF-8 replaced by
/// U+FFFD, for quoting a name from a binary format (a ZIP entry's) in a
/// message that goes to JSON or Python.
std::string utf8Printable(std::string_view text);

/// Throws InputError "<where>: byte 0xE9 at offset 7 is not UTF-8; expected
/// UTF-8 text (<hint>)" when `text` is not UTF-8. `hint` says how to fix it.
void requireUtf8(std::string_view text, const std::string& where,
                 const std::string& hint = "re-save it as UTF-8");

} // namespace passage::core

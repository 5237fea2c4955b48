#include "util/Utf8.h"

#include "util/Error.h"

#include <cstdio>

namespace passage::core {

std::size_t firstInvalidUtf8(std::string_view text)
{
    const auto* s = reinterpret_cast<const unsigned char*>(text.data());
    const std::size_t n = text.size();
    std::size_t i = 0;
    while (i < n) {
        const unsigned char c = s[i];
        if (c < 0x80) {
            ++i;
            continue;
        }
        // The lead byte fixes the length and the range of the second byte
        // (RFC 3629 section 4), which excludes overlongs and surrogates.
        std::size_t length = 0;
        unsigned char lo = 0x80, hi = 0xBF;
        if (c >= 0xC2 && c <= 0xDF) {
            length = 2;
        } else if (c >= 0xE0 && c <= 0xEF) {
            length = 3;
            if (c == 0xE0)
                lo = 0xA0;
            if (c == 0xED)
                hi = 0x9F;
        } else if (c >= 0xF0 && c <= 0xF4) {
            length = 4;
            if (c == 0xF0)
                lo = 0x90;
            if (c == 0xF4)
                hi = 0x8F;
        } else {
            return i;
        }
        if (i + 1 >= n || s[i + 1] < lo || s[i + 1] > hi)
            return i;
        for (std::size_t k = 2; k < length; ++k)
            if (i + k >= n || (s[i + k] & 0xC0) != 0x80)
                return i;
        i += length;
    }
    return std::string_view::npos;
}

std::string utf8Printable(std::string_view text)
{
    std::string out;
    while (!text.empty()) {
        const std::size_t bad = firstInvalidUtf8(text);
        if (bad == std::string_view::npos) {
            out += text;
            break;
        }
        out += text.substr(0, bad);
        out += "\xEF\xBF\xBD"; // U+FFFD REPLACEMENT CHARACTER
        text.remove_prefix(bad + 1);
    }
    return out;
}

void requireUtf8(std::string_view text, const std::string& where, const std::string& hint)
{
    const std::size_t bad = firstInvalidUtf8(text);
    if (bad == std::string_view::npos)
        return;
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned>(static_cast<unsigned char>(text[bad])));
    throw InputError(where + ": byte " + byte + " at offset " + std::to_string(bad) +
                     " is not UTF-8; expected UTF-8 text (" + hint + ")");
}

} // namespace passage::core

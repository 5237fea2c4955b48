// The UTF-8 check on text a user gives, against RFC 3629's table of
// well-formed byte sequences (section 4), case by case.
#include "util/Error.h"
#include "util/Utf8.h"

#include <gtest/gtest.h>

#include <string>

using passage::core::firstInvalidUtf8;
using passage::core::InputError;
using passage::core::requireUtf8;
using passage::core::utf8Printable;

namespace {
constexpr std::size_t kAllGood = std::string_view::npos;
}

TEST(Utf8, WellFormedTextOfEveryLengthIsAccepted)
{
    EXPECT_EQ(firstInvalidUtf8(""), kAllGood);
    EXPECT_EQ(firstInvalidUtf8("Tokyo -> San Francisco"), kAllGood);
    EXPECT_EQ(firstInvalidUtf8("\xC3\xA5lesund"), kAllGood);          // U+00E5, 2 bytes
    EXPECT_EQ(firstInvalidUtf8("\xE6\x9D\xB1\xE4\xBA\xAC"), kAllGood); // 東京, 3 bytes each
    EXPECT_EQ(firstInvalidUtf8("\xF0\x9F\x9A\xA2"), kAllGood);         // U+1F6A2 ship, 4 bytes
    EXPECT_EQ(firstInvalidUtf8("\xEF\xBB\xBFlat"), kAllGood);          // a byte-order mark
    EXPECT_EQ(firstInvalidUtf8("\xF4\x8F\xBF\xBF"), kAllGood);         // U+10FFFF, the last
    EXPECT_EQ(firstInvalidUtf8("\xED\x9F\xBF"), kAllGood);             // U+D7FF, below the surrogates
}

TEST(Utf8, TheFirstBadByteIsFound)
{
    EXPECT_EQ(firstInvalidUtf8("caf\xE9"), 3u);                 // Latin-1 e-acute, cut short
    EXPECT_EQ(firstInvalidUtf8("caf\xE9 noir"), 3u);            // Latin-1, a space is no continuation
    EXPECT_EQ(firstInvalidUtf8("ab\x80"), 2u);                  // a lone continuation byte
    EXPECT_EQ(firstInvalidUtf8("\xC0\xAF"), 0u);                // overlong '/'
    EXPECT_EQ(firstInvalidUtf8("\xE0\x80\xAF"), 0u);            // overlong, 3 bytes
    EXPECT_EQ(firstInvalidUtf8("\xF0\x80\x80\xAF"), 0u);        // overlong, 4 bytes
    EXPECT_EQ(firstInvalidUtf8("x\xED\xA0\x80"), 1u);           // U+D800, a surrogate
    EXPECT_EQ(firstInvalidUtf8("\xF4\x90\x80\x80"), 0u);        // U+110000, past the last
    EXPECT_EQ(firstInvalidUtf8("ok\xE2\x82"), 2u);              // euro sign cut short
    EXPECT_EQ(firstInvalidUtf8("\xC3\xA5\xFF"), 2u);            // 0xFF never appears
    EXPECT_EQ(firstInvalidUtf8(std::string("a\0\xF5", 3)), 2u); // NUL is ASCII; 0xF5 is never a lead
}

TEST(Utf8, TheErrorNamesTheInputTheByteAndTheFix)
{
    try {
        requireUtf8("caf\xE9", "--set 'departure.name': the value", "check LANG");
        FAIL() << "not refused";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "--set 'departure.name': the value: byte 0xE9 at offset 3 is not UTF-8; "
                               "expected UTF-8 text (check LANG)");
    }
    EXPECT_NO_THROW(requireUtf8("caf\xC3\xA9", "name"));
}

TEST(Utf8, PrintableTextReplacesEachBadByte)
{
    EXPECT_EQ(utf8Printable("D\xE9""faultWaypoint.rtz"), "D\xEF\xBF\xBD""faultWaypoint.rtz");
    EXPECT_EQ(utf8Printable("\xFF\xFE"), "\xEF\xBF\xBD\xEF\xBF\xBD");
    EXPECT_EQ(utf8Printable("\xC3\xA5lesund"), "\xC3\xA5lesund");
}

// User text quoted in messages (network/printable_text.h): control characters and broken UTF-8
// are escaped, valid UTF-8 is kept, and parse errors never carry a raw newline or a split
// character.
#include <gtest/gtest.h>

#include "network/errors.h"
#include "network/netlist.h"
#include "network/printable_text.h"
#include "network/sp_network.h"

namespace {

using hisnet::character_at;
using hisnet::printable;

TEST(PrintableText, EscapesControlCharacters) {
  EXPECT_EQ(printable("a\nb\tc\rd\x1b[31m\x7f"), "a\\nb\\tc\\rd\\x1B[31m\\x7F");
  EXPECT_EQ(printable("line1\nline2", /*keep_newlines=*/true), "line1\nline2");
}

TEST(PrintableText, KeepsValidUtf8AndEscapesBrokenBytes) {
  EXPECT_EQ(printable("C \u2016 (R + I) \u00b5"), "C \u2016 (R + I) \u00b5");
  EXPECT_EQ(printable("x\xc3"), "x\\xC3");                           // cut two-byte character
  EXPECT_EQ(printable("\xe2\x80"), "\\xE2\\x80");                    // cut three-byte character
  EXPECT_EQ(printable("\xc0\xaf"), "\\xC0\\xAF");                    // overlong '/'
  EXPECT_EQ(printable("\xed\xa0\x80"), "\\xED\\xA0\\x80");           // UTF-16 surrogate
  EXPECT_EQ(printable("\xf4\x90\x80\x80"), "\\xF4\\x90\\x80\\x80");  // beyond U+10FFFF
}

TEST(PrintableText, CharacterAtTakesTheWholeSequence) {
  const std::string text = "R + \u00e9";
  EXPECT_EQ(character_at(text, 4), "\u00e9");
  EXPECT_EQ(character_at(text, 0), "R");
  EXPECT_EQ(character_at("\xc3", 0), "\xc3");
  EXPECT_EQ(character_at(text, 99), "");
}

TEST(PrintableText, ExpressionErrorNamesTheWholeUnexpectedCharacter) {
  try {
    (void)hisnet::parse_sp_network("R + \u00e9");
    FAIL() << "parsed";
  } catch (const hisnet::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("unexpected '\u00e9'"), std::string::npos) << e.what();
  }
}

TEST(PrintableText, NetlistErrorCarriesNoRawNewlineOrBrokenByte) {
  try {
    (void)hisnet::Netlist::parse("R1 a 0 1e5\nX\xc3\x1b 1 2\nport P a\n", "evil\nname.net");
    FAIL() << "parsed";
  } catch (const hisnet::ParseError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_EQ(what.find('\x1b'), std::string::npos) << what;
    EXPECT_NE(what.find("evil\\nname.net:2:"), std::string::npos) << what;
    EXPECT_NE(what.find("\\xC3"), std::string::npos) << what;
  }
}

}  // namespace

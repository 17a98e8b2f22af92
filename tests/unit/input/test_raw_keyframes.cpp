// The parser: what it accepts, and every error message it gives, with its column.
#include <gtest/gtest.h>

#include <string>

#include "keyframe/input/raw_keyframes.hpp"

namespace keyframe {
namespace {

struct Parsed {
  RawKeyframes raw;
  Diagnostics diagnostics{"anim.key"};
};

Parsed parse(const std::string& text) {
  Parsed p;
  p.raw = parse_keyframes(text, p.diagnostics);
  return p;
}

// The one error a text gives, formatted as the user sees it.
std::string only_error(const std::string& text) {
  const Parsed p = parse(text);
  EXPECT_EQ(p.diagnostics.error_count(), 1u) << text;
  if (p.diagnostics.items().empty()) return "";
  return p.diagnostics.format(p.diagnostics.items().front());
}

TEST(Parse, ReadsEightNumbersSeparatedByCommasOrSpaces) {
  const Parsed p = parse("0.5, 1,2,3, 0,1,0, 90\n1.5 -1 -2 -3\t1 0 0 -45\n2 ,4 , 5,6,7,8,9,10\n");
  ASSERT_FALSE(p.diagnostics.has_errors());
  ASSERT_EQ(p.raw.keys.size(), 3u);
  const RawKey& k = p.raw.keys[1];
  EXPECT_EQ(k.value[kTime], 1.5);
  EXPECT_EQ(k.value[kX], -1);
  EXPECT_EQ(k.value[kAxisX], 1);
  EXPECT_EQ(k.value[kAngle], -45);
  EXPECT_EQ(k.line, 2u);
  EXPECT_EQ(k.column[kTime], 1u);
  EXPECT_EQ(k.column[kX], 5u);
  EXPECT_EQ(p.raw.keys[2].value[kAngle], 10);
}

TEST(Parse, SkipsCommentsAndBlankLines) {
  const Parsed p = parse("# header\n\n   \n0, 0,0,0, 0,1,0, 0  # trailing comment\n\t# indented\n");
  ASSERT_FALSE(p.diagnostics.has_errors());
  ASSERT_EQ(p.raw.keys.size(), 1u);
  EXPECT_EQ(p.raw.keys[0].line, 4u);
}

TEST(Parse, AcceptsCrlfAndAByteOrderMark) {
  const Parsed p = parse(
      "\xEF\xBB\xBF"
      "0, 0,0,0, 0,1,0, 0\r\n1, 1,1,1, 0,1,0, 5\r\n");
  ASSERT_FALSE(p.diagnostics.has_errors());
  ASSERT_EQ(p.raw.keys.size(), 2u);
  EXPECT_EQ(p.raw.keys[0].column[kTime], 1u);  // columns count after the mark
  EXPECT_EQ(p.raw.keys[1].value[kAngle], 5);
}

TEST(Parse, AcceptsNumberForms) {
  const Parsed p = parse("+1.5, -.5, 2., 1e3, 1E-3, -0, 0.0, 360\n");
  ASSERT_FALSE(p.diagnostics.has_errors());
  const auto& v = p.raw.keys.at(0).value;
  EXPECT_EQ(v[kTime], 1.5);
  EXPECT_EQ(v[kX], -0.5);
  EXPECT_EQ(v[kY], 2);
  EXPECT_EQ(v[kZ], 1000);
  EXPECT_EQ(v[kAxisX], 0.001);
}

TEST(Parse, LastLineNeedsNoNewline) { EXPECT_EQ(parse("0, 0,0,0, 0,1,0, 0").raw.keys.size(), 1u); }

TEST(ParseErrors, TooFewFields) {
  EXPECT_EQ(only_error("0, 1, 2, 3, 0, 1, 0\n"),
            "anim.key:1:20: error: too few fields: found 7 numbers, expected 8 "
            "(t, x, y, z, xa, ya, za, theta); theta is missing");
}

TEST(ParseErrors, TooManyFields) {
  EXPECT_EQ(only_error("# comment\n0, 1, 2, 3, 0, 1, 0, 90, 7\n"),
            "anim.key:2:26: error: too many fields: a keyframe is t, x, y, z, xa, ya, za, "
            "theta, and '7' is a 9th");
}

TEST(ParseErrors, NotANumber) {
  EXPECT_EQ(only_error("0, 1, abc, 3, 0, 1, 0, 90\n"),
            "anim.key:1:7: error: expected a number for y, found 'abc'");
  EXPECT_EQ(only_error("1.2.3, 1, 2, 3, 0, 1, 0, 90\n"),
            "anim.key:1:1: error: expected a number for t, found '1.2.3'");
  EXPECT_EQ(only_error("0, 0x10, 2, 3, 0, 1, 0, 90\n"),
            "anim.key:1:4: error: expected a number for x, found '0x10'");
  EXPECT_EQ(only_error("0, 1, 2, 3, 0, 1, 0, +-9\n"),
            "anim.key:1:22: error: expected a number for theta, found '+-9'");
  EXPECT_EQ(only_error("0;1;2;3;0;1;0;9\n"),
            "anim.key:1:1: error: expected a number for t, found '0;1;2;3;0;1;0;9'");
}

TEST(ParseErrors, NotFinite) {
  EXPECT_EQ(only_error("0, nan, 2, 3, 0, 1, 0, 90\n"),
            "anim.key:1:4: error: x is 'nan': keyframe values must be finite numbers");
  EXPECT_EQ(only_error("0, 1, 2, 3, 0, 1, 0, -inf\n"),
            "anim.key:1:22: error: theta is '-inf': keyframe values must be finite numbers");
}

TEST(ParseErrors, OutOfRange) {
  EXPECT_EQ(only_error("0, 1e400, 2, 3, 0, 1, 0, 90\n"),
            "anim.key:1:4: error: x '1e400' is out of the range of a double (about 1e-308 to "
            "1e308)");
}

TEST(ParseErrors, EmptyFields) {
  EXPECT_EQ(only_error("0, 1,, 3, 0, 1, 0, 90\n"),
            "anim.key:1:6: error: expected a number for y before ','");
  EXPECT_EQ(only_error(", 0, 1, 2, 3, 0, 1, 0, 90\n"),
            "anim.key:1:1: error: expected a number for t before ','");
  EXPECT_EQ(only_error("0, 1, 2, 3, 0, 1, 0, 90,\n"),
            "anim.key:1:24: error: stray ',' after the last field (theta)");
  // Two of them: once read past the end of the field names (found by the fuzz replay).
  EXPECT_EQ(only_error("0, 1, 2, 3, 0, 1, 0, 90,,\n"),
            "anim.key:1:24: error: stray ',' after the last field (theta)");
  EXPECT_EQ(only_error("0, 1, 2, 3, 0, 1, 0, 90 , , 5\n"),
            "anim.key:1:25: error: stray ',' after the last field (theta)");
}

TEST(ParseErrors, NonAsciiTextIsShownEscaped) {
  EXPECT_EQ(only_error("0, 1\u00e9, 2, 3, 0, 1, 0, 90\n"),
            "anim.key:1:4: error: expected a number for x, found '1\\xC3\\xA9'");
}

TEST(ParseErrors, BytesThatAreNotUtf8) {
  const std::string expected_tail =
      " is not UTF-8: expected UTF-8 text (save the file as UTF-8; it may be Latin-1 or another "
      "legacy encoding)";
  EXPECT_EQ(only_error("0, 1\xff, 2, 3, 0, 1, 0, 90\n"),
            "anim.key:1:5: error: byte 0xFF" + expected_tail);
  // In a comment too: the line is not text, so none of it can be trusted.
  EXPECT_EQ(only_error("0, 1, 2, 3, 0, 1, 0, 90  # caf\xe9\n"),
            "anim.key:1:31: error: byte 0xE9" + expected_tail);
  // Well-formed in shape but forbidden: overlong '/', a surrogate, past U+10FFFF, cut short.
  for (const char* bad : {"\xC0\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80", "\xE2\x82"}) {
    const Parsed p = parse(std::string("0, 0,0,0, 0,1,0, 0 # ") + bad + "\n");
    ASSERT_EQ(p.diagnostics.error_count(), 1u) << bad;
    EXPECT_EQ(p.diagnostics.items()[0].where.column, 22u) << bad;
  }
  // Every valid length is accepted: 2, 3 and 4 bytes, and the largest code point.
  EXPECT_FALSE(
      parse("0, 0,0,0, 0,1,0, 0 # \u00e9 \u20ac \U0001F600 \U0010FFFF\n").diagnostics.has_errors());
}

TEST(ParseErrors, NulByte) {
  EXPECT_EQ(only_error(std::string("0, 1, 2, 3, 0, 1, 0, 9\0\n", 24)),
            "anim.key:1:23: error: NUL byte (0x00): expected text; is this a binary file?");
}

TEST(ParseErrors, Utf16IsNamedOnce) {
  const std::string utf16(
      "\xFF\xFE"
      "0\0,\0 \0"
      "1\0\n\0",
      12);
  EXPECT_EQ(only_error(utf16),
            "anim.key:1:1: error: the file is UTF-16 text: expected UTF-8 (or ASCII); save it as "
            "UTF-8");
}

TEST(ParseErrors, OverlongLine) {
  const std::string line = "0, 0,0,0, 0,1,0, 0 #" + std::string(1 << 20, 'x');
  EXPECT_EQ(only_error("0, 0,0,0, 0,1,0, 0\n" + line + "\n"),
            "anim.key:2:1: error: line 2 is 1048596 bytes long, more than the limit of 65536: "
            "this does not look like a text file of numbers");
  // The limit itself is allowed.
  const std::string longest = "0, 0,0,0, 0,1,0, 0 #" + std::string(65536 - 20, 'x');
  EXPECT_FALSE(parse(longest).diagnostics.has_errors());
}

TEST(Parse, AcceptsOldMacLineEnds) {
  const Parsed p = parse("0, 0,0,0, 0,1,0, 0\r1, 1,1,1, 0,1,0, 5\r\r2, 1,1,1, 0,1,0, 5");
  ASSERT_FALSE(p.diagnostics.has_errors());
  ASSERT_EQ(p.raw.keys.size(), 3u);
  EXPECT_EQ(p.raw.keys[2].line, 4u);
}

TEST(Parse, CountsLinesForTheEmptyFileMessage) {
  EXPECT_EQ(parse("").raw.line_count, 0u);
  EXPECT_EQ(parse("\n# c\n").raw.line_count, 2u);
}

TEST(ParseErrors, EveryBadLineIsReportedAndLeftOut) {
  const Parsed p = parse("0, 0,0,0, 0,1,0, 0\nx\n1, 1,1,1, 0,1,0, 0\n2, 2\n");
  EXPECT_EQ(p.diagnostics.error_count(), 2u);
  EXPECT_EQ(p.diagnostics.items()[0].where.line, 2u);
  EXPECT_EQ(p.diagnostics.items()[1].where.line, 4u);
  EXPECT_EQ(p.raw.keys.size(), 2u);
}

TEST(ParseErrors, StopsAfterFiftyErrors) {
  std::string text;
  for (int i = 0; i < 200; ++i) text += "bad\n";
  const Parsed p = parse(text);
  EXPECT_EQ(p.diagnostics.error_count(), 51u);
  EXPECT_EQ(p.diagnostics.items().back().message, "too many errors; stopping here");
}

}  // namespace
}  // namespace keyframe

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <random>
#include <string>

#include "x3d/bit_count.h"
#include "x3d/fields.h"

using namespace x3d;

TEST(Fields, BoolAcceptsBothSpellings) {
  bool b = false;
  EXPECT_EQ(parseField("TRUE", b), "");
  EXPECT_TRUE(b);
  EXPECT_EQ(parseField(" false ", b), "");
  EXPECT_FALSE(b);
  EXPECT_EQ(parseField("true", b), "");
  EXPECT_TRUE(b);
  EXPECT_NE(parseField("yes", b), "");
  EXPECT_TRUE(b) << "a failed parse leaves the value alone";
}

TEST(Fields, FloatsWithSignsAndExponents) {
  float f = 0;
  EXPECT_EQ(parseField("+1.5e2", f), "");
  EXPECT_FLOAT_EQ(f, 150.0f);
  EXPECT_EQ(parseField("-.25", f), "");
  EXPECT_FLOAT_EQ(f, -0.25f);
  EXPECT_NE(parseField("1 2", f), "");
  EXPECT_NE(parseField("abc", f), "");
  EXPECT_NE(parseField("nan", f), "") << "a NaN would silently spoil the picture";
  EXPECT_NE(parseField("-inf", f), "");
  EXPECT_FLOAT_EQ(f, -0.25f);
}

TEST(Fields, IntegersIncludingHex) {
  int32_t i = 0;
  EXPECT_EQ(parseField("0x1F", i), "");
  EXPECT_EQ(i, 31);
  EXPECT_EQ(parseField("-7", i), "");
  EXPECT_EQ(i, -7);
  EXPECT_NE(parseField("1.5", i), "");
}

TEST(Fields, CommasAreWhiteSpace) {
  std::vector<glm::vec3> points;
  EXPECT_EQ(parseField("1 2 3, 4,5,6,\n 7\t8 9,", points), "");
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[1], glm::vec3(4, 5, 6));
  EXPECT_EQ(points[2], glm::vec3(7, 8, 9));
}

TEST(Fields, MfVec3NeedsWholeTriples) {
  std::vector<glm::vec3> points{{1, 1, 1}};
  std::string err = parseField("1 2 3 4", points);
  EXPECT_NE(err.find("multiple of 3"), std::string::npos) << err;
  EXPECT_EQ(points.size(), 1u) << "unchanged on error";
}

TEST(Fields, MfVec2fPairs) {
  std::vector<glm::vec2> points;
  EXPECT_EQ(parseField("0 0, 1 0.5,\n-1 +2", points), "");
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[1], glm::vec2(1, 0.5f));
  EXPECT_EQ(points[2], glm::vec2(-1, 2));
  std::string err = parseField("1 2 3", points);
  EXPECT_NE(err.find("multiple of 2"), std::string::npos) << err;
  EXPECT_EQ(points.size(), 3u) << "unchanged on error";
}

TEST(Fields, IndexListsWithSeparators) {
  std::vector<int32_t> index;
  EXPECT_EQ(parseField("0 1 2 -1, 2 3 0 -1", index), "");
  EXPECT_EQ(index, (std::vector<int32_t>{0, 1, 2, -1, 2, 3, 0, -1}));
}

TEST(Fields, FixedSizeValues) {
  glm::vec4 rotation{};
  EXPECT_EQ(parseField("0 1 0 1.57", rotation), "");
  EXPECT_FLOAT_EQ(rotation.w, 1.57f);
  EXPECT_NE(parseField("0 1 0", rotation), "");
  glm::vec3 color{};
  EXPECT_NE(parseField("1 0", color), "");
}

TEST(Fields, QuotedStrings) {
  std::vector<std::string> strings;
  EXPECT_EQ(parseField(R"("EXAMINE" "ANY" "a \"b\"")", strings), "");
  EXPECT_EQ(strings, (std::vector<std::string>{"EXAMINE", "ANY", "a \"b\""}));
  EXPECT_EQ(parseField("plain", strings), "");
  EXPECT_EQ(strings, (std::vector<std::string>{"plain"}));
  EXPECT_NE(parseField(R"("open)", strings), "");
}

TEST(Fields, Vec2Values) {
  glm::vec2 size{};
  EXPECT_EQ(parseField("3, -4.5", size), "");
  EXPECT_EQ(size, glm::vec2(3, -4.5f));
  EXPECT_NE(parseField("1 2 3", size), "");
  EXPECT_EQ(size, glm::vec2(3, -4.5f)) << "unchanged on error";

  std::vector<glm::vec2> points;
  EXPECT_EQ(parseField("15.0 15.0, 1.2 2.6  5 8.2", points), "");
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[2], glm::vec2(5, 8.2f));
  std::string err = parseField("1 2 3", points);
  EXPECT_NE(err.find("multiple of 2"), std::string::npos) << err;
  EXPECT_EQ(points.size(), 3u) << "unchanged on error";
  EXPECT_EQ(parseField("", points), "");
  EXPECT_TRUE(points.empty());
}

// MFInt32's fast path (an optional '-' and up to 9 digits) and the general one behind it
// must agree at their border: 10 digits, the int32 limits, '+', hex and bad tokens.
TEST(Fields, IndexListsAcrossTheFastPathsBorder) {
  std::vector<int32_t> index;
  EXPECT_EQ(parseField("999999999 -999999999 1000000000 2147483647 -2147483648 +5 0x10 -0 007",
                       index), "");
  EXPECT_EQ(index, (std::vector<int32_t>{999999999, -999999999, 1000000000, 2147483647,
                                         -2147483648, 5, 16, 0, 7}));
  std::string err = parseField("1 2147483648 - 3 1-2", index);
  EXPECT_NE(err.find("3 value(s)"), std::string::npos) << err;
  EXPECT_EQ(index, (std::vector<int32_t>{1, kBadInt32, kBadInt32, 3, kBadInt32}));
}

TEST(Fields, AMfVec3fReportsItsFirstBadNumber) {
  std::vector<glm::vec3> points{{1, 1, 1}};
  std::string err = parseField("1 2 x 4", points);
  EXPECT_NE(err.find("'x'"), std::string::npos) << err;
  EXPECT_EQ(points.size(), 1u) << "unchanged on error";
  EXPECT_EQ(parseField("", points), "");
  EXPECT_TRUE(points.empty());
}

// The fast decimal path (plainFloatAt) must give the float from_chars gives, the nearest one,
// for every spelling: few and many digits, exponents, signs, leading and trailing zeros.
TEST(Fields, FastFloatsAreTheNearestFloat) {
  std::mt19937 random(7);
  std::vector<std::string> tokens = {"-0", ".5", "5.", "+1.5", "1e10", "1e-10", "1E+3",
                                     "16777215", "16777216", "16777217", "0.1", "0.3",
                                     "3.4028235e38", "1.17549435e-38", "0.000001", "-00012.500"};
  for (int i = 0; i < 200000; ++i) {
    std::string t = random() % 2 ? "-" : "";
    const int whole = random() % 8, fraction = random() % 10;
    for (int k = 0; k < whole; ++k) t += char('0' + random() % 10);
    if (fraction || !whole) t += ".";
    for (int k = 0; k < fraction || (!whole && k == 0); ++k) t += char('0' + random() % 10);
    if (random() % 4 == 0) t += "e" + std::to_string(int(random() % 25) - 12);
    tokens.push_back(t);
  }
  std::string text;
  for (const std::string& t : tokens) text += t + " ";
  std::vector<float> values;
  ASSERT_EQ(parseField(text, values), "");
  ASSERT_EQ(values.size(), tokens.size());
  for (size_t i = 0; i < tokens.size(); ++i) {
    float expected = 0;
    std::string_view t = tokens[i][0] == '+' ? std::string_view(tokens[i]).substr(1) : tokens[i];
    std::from_chars(t.data(), t.data() + t.size(), expected);
    ASSERT_EQ(std::bit_cast<uint32_t>(values[i]), std::bit_cast<uint32_t>(expected)) << tokens[i];
  }
}

// A list of over 4 MB is read in pieces on several threads: the same values, and the same
// message for the first bad token, as one piece would give.
TEST(Fields, BigListsReadInPiecesAsInOne) {
  std::string ints, floats;
  const int count = 900000;  // a multiple of 3: whole points
  for (int i = 0; i < count; ++i) {
    ints += std::to_string(i * 7 - 1000) + (i % 10 ? " " : ",\n");
    floats += std::to_string(i * 0.25) + (i % 3 == 2 ? ", " : " ");
  }
  ASSERT_GT(ints.size(), size_t(4) << 20);
  ASSERT_GT(floats.size(), size_t(4) << 20);
  std::vector<int32_t> indices;
  ASSERT_EQ(parseField(ints, indices), "");
  ASSERT_EQ(indices.size(), size_t(count));
  for (int i = 0; i < count; ++i) ASSERT_EQ(indices[i], i * 7 - 1000) << i;
  std::vector<glm::vec3> points;
  ASSERT_EQ(parseField(floats, points), "");
  ASSERT_EQ(points.size(), size_t(count / 3));
  EXPECT_EQ(points.back(), glm::vec3(count - 3, count - 2, count - 1) * 0.25f);

  // Bad tokens near the start and near the end: both counted, the first one quoted.
  std::string bad = "x1 " + ints + " y2";
  std::string message = parseField(bad, indices);
  EXPECT_NE(message.find("2 value(s)"), std::string::npos) << message;
  EXPECT_NE(message.find("'x1'"), std::string::npos) << message;
  ASSERT_EQ(indices.size(), size_t(count) + 2);
  EXPECT_EQ(indices.front(), kBadInt32);
  EXPECT_EQ(indices.back(), kBadInt32);
  EXPECT_EQ(indices[1], -1000);
  message = parseField(floats + " 1 2 z3 4", points);
  EXPECT_NE(message.find("'z3'"), std::string::npos) << message;
  EXPECT_EQ(points.size(), size_t(count / 3)) << "unchanged on error";
}

// Token counting reads 16 bytes at a time: every mix of separators and lengths around the
// block edges counts the same as reading byte by byte.
TEST(Fields, TokenCountsAcrossBlockEdges) {
  std::mt19937 random(3);
  const char alphabet[] = " ,\t\n\r17-";
  for (int round = 0; round < 20000; ++round) {
    std::string s;
    for (int i = random() % 70; i > 0; --i) s += alphabet[random() % 9];
    size_t expected = 0;
    bool previousSeparator = true;
    for (char c : s) {
      bool separator = c == ' ' || c == ',' || c == '\t' || c == '\n' || c == '\r';
      expected += previousSeparator && !separator;
      previousSeparator = separator;
    }
    std::vector<int32_t> values;
    parseField(s, values);  // every token is kept (bad ones as kBadInt32)
    ASSERT_EQ(values.size(), expected) << "'" << s << "'";
  }
}

TEST(Fields, BitCountsOfEveryMask) {
  for (unsigned mask = 0; mask < 65536; ++mask)
    ASSERT_EQ(x3d::detail::countBits16(mask), static_cast<unsigned>(std::popcount(mask))) << mask;
}

#include <gtest/gtest.h>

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

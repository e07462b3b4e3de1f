// The one JSON reader: hostile or malformed input gives one located, coded error, never an
// exception or a stack overflow; typed reads check types and ranges.
#include <gtest/gtest.h>

#include <climits>
#include <string>

#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/json_document.hpp"

namespace pdbt::logic {
namespace {

std::string nested(int depth) {
  return std::string(depth, '[') + std::string(depth, ']');
}

TEST(JsonDocument, AcceptsNestingAtTheLimit) {
  JsonDocument doc(nested(kMaxJsonDepth), "d.json");
  EXPECT_TRUE(doc.ok()) << doc.error().message;
}

TEST(JsonDocument, RefusesNestingBeyondTheLimitAtTheOffendingBracket) {
  JsonDocument doc(nested(kMaxJsonDepth + 1), "d.json");
  ASSERT_FALSE(doc.ok());
  EXPECT_EQ(doc.error().code, codes::kJsonTooDeep);
  EXPECT_EQ(format(doc.error()), "d.json:1:257: error: nesting too deep (limit 256)");
}

TEST(JsonDocument, RefusesDeepNestingWithoutRecursing) {
  // nlohmann's parser overflows the stack near 50,000 levels; the limit comes first.
  JsonDocument doc("{\"a\": " + nested(100000) + "}", "d.json");
  ASSERT_FALSE(doc.ok());
  EXPECT_EQ(doc.error().code, codes::kJsonTooDeep);
}

TEST(JsonDocument, NumberOverflowIsALocatedRangeError) {
  JsonDocument doc("{\n  \"ticks\": 1e400\n}", "d.json");
  ASSERT_FALSE(doc.ok());
  EXPECT_EQ(doc.error().code, codes::kJsonNumberRange);
  EXPECT_EQ(format(doc.error()), "d.json:2:12: error: number 1e400 is out of range");
}

TEST(JsonDocument, NumbersInsideStringsAreNotChecked) {
  JsonDocument doc(R"({"a": "1e400 [[[", "b": -1e-400})", "d.json");
  EXPECT_TRUE(doc.ok()) << doc.error().message;
}

TEST(JsonDocument, InvalidUtf8IsALocatedSyntaxError) {
  JsonDocument doc("{\"a\": \"ok\xff\"}", "d.json");
  ASSERT_FALSE(doc.ok());
  EXPECT_EQ(doc.error().code, codes::kJsonSyntax);
  EXPECT_EQ(format(doc.error()), "d.json:1:10: error: invalid UTF-8");
}

TEST(JsonDocument, SyntaxErrorIsLocated) {
  JsonDocument doc("{\n  \"a\": tru\n}", "d.json");
  ASSERT_FALSE(doc.ok());
  EXPECT_EQ(doc.error().code, codes::kJsonSyntax);
  EXPECT_EQ(doc.error().location.line, 2);
}

TEST(JsonDocument, LocatesValuesAndKeysByPointer) {
  JsonDocument doc("{\n  \"a\": [1, {\"b/c\": true}]\n}", "d.json");
  ASSERT_TRUE(doc.ok());
  EXPECT_EQ(doc.locate("/a/1/b~1c").column, 20);
  EXPECT_EQ(doc.locate("/a/1/b~1c", true).column, 13);
  EXPECT_EQ(doc.locate("/a/7").column, 8);  // unknown: the enclosing value
}

struct Read {
  JsonDocument doc;
  JsonContext context{&doc, {}};
  explicit Read(std::string text) : doc(std::move(text), "d.json") {}
  JsonValue root() { return JsonValue::root_of(context); }
};

TEST(JsonValue, IntegerBeyondTheBoundsIsARangeErrorNotATruncation) {
  Read r(R"({"id": 1099511627776})");  // 2^40, which an int would read as 0
  EXPECT_FALSE(r.root().member("id")->as_integer(0, INT_MAX));
  ASSERT_EQ(r.context.diagnostics.size(), 1u);
  EXPECT_EQ(r.context.diagnostics[0].code, codes::kJsonNumberRange);
  EXPECT_EQ(r.context.diagnostics[0].location.column, 8);
}

TEST(JsonValue, IntegerBeyond64BitsIsARangeError) {
  Read r(R"({"id": 18446744073709551615, "f": 1e30})");
  EXPECT_FALSE(r.root().member("id")->as_integer(INT64_MIN, INT64_MAX));
  EXPECT_FALSE(r.root().member("f")->as_integer(INT64_MIN, INT64_MAX));
  ASSERT_EQ(r.context.diagnostics.size(), 2u);
  EXPECT_EQ(r.context.diagnostics[1].code, codes::kJsonNumberRange);
}

TEST(JsonValue, WrongTypesAreTypeErrors) {
  Read r(R"({"ticks": "x", "version": "1", "format": [1], "half": 0.5})");
  auto root = r.root();
  EXPECT_FALSE(root.member("ticks")->as_number());
  EXPECT_FALSE(root.member("version")->as_integer(0, 10));
  EXPECT_FALSE(root.member("format")->as_string());
  EXPECT_FALSE(root.member("half")->as_integer(0, 10));
  ASSERT_EQ(r.context.diagnostics.size(), 4u);
  for (const auto& d : r.context.diagnostics) EXPECT_EQ(d.code, codes::kJsonType);
  EXPECT_EQ(r.context.diagnostics[3].message, "expected an integer, got a fraction");
}

TEST(JsonValue, IntegerInBoundsIsRead) {
  Read r(R"({"a": -3, "b": 7, "c": 4.0})");
  EXPECT_EQ(r.root().integer_or("a", 0, -5, 5), -3);
  EXPECT_EQ(r.root().integer_or("b", 0, 0, 10), 7);
  EXPECT_EQ(r.root().integer_or("c", 0, 0, 10), 4);
  EXPECT_EQ(r.root().integer_or("missing", 9, 0, 10), 9);
  EXPECT_TRUE(r.context.diagnostics.empty());
}

}  // namespace
}  // namespace pdbt::logic

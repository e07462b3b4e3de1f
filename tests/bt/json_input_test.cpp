// bt's JSON readers (tree form, traces, missions) on malformed and hostile input: located,
// coded errors, never an exception, a truncated integer or a stack overflow.
#include <gtest/gtest.h>

#include <string>

#include "pdbt/bt/diagnostic_codes.hpp"
#include "pdbt/bt/json_form.hpp"
#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/trace.hpp"
#include "pdbt/logic/diagnostic_codes.hpp"

namespace pdbt::bt {
namespace {

const char* first_code(const std::vector<logic::Diagnostic>& diagnostics) {
  return diagnostics.empty() ? "" : diagnostics.front().code.c_str();
}

TEST(JsonTree, FormatOfTheWrongTypeIsATypeError) {
  for (const char* format : {"[1]", "\"4\"", "{}"}) {
    auto r = load_json_text(std::string("{\"format\": ") + format + ", \"trees\": []}", "t.json");
    ASSERT_FALSE(r.ok()) << format;
    EXPECT_STREQ(first_code(r.diagnostics), logic::codes::kJsonType) << format;
    EXPECT_EQ(r.diagnostics[0].location.column, 12) << format;
  }
}

TEST(JsonTree, TwoTreesWithOneIdAreRejectedAtTheSecond) {
  auto r = load_json_text(
      "{\"trees\": [\n"
      "  {\"id\": \"M\", \"root\": {\"tag\": \"AlwaysSuccess\"}},\n"
      "  {\"id\": \"M\", \"root\": {\"tag\": \"AlwaysFailure\"}}\n"
      "]}",
      "t.json");
  ASSERT_FALSE(r.ok());
  EXPECT_STREQ(first_code(r.diagnostics), codes::kTreeDuplicate);
  EXPECT_EQ(logic::format(r.diagnostics[0]), "t.json:3:3: error: tree 'M' is defined twice");
}

TEST(JsonTree, NestingBeyondTheLimitIsALocatedErrorNotAStackOverflow) {
  std::string node = "{\"tag\": \"AlwaysSuccess\"}";
  for (int i = 0; i < 5000; ++i) node = "{\"tag\": \"Inverter\", \"children\": [" + node + "]}";
  auto r = load_json_text("{\"trees\": [{\"id\": \"M\", \"root\": " + node + "}]}", "t.json");
  ASSERT_FALSE(r.ok());
  EXPECT_STREQ(first_code(r.diagnostics), logic::codes::kJsonTooDeep);
}

TEST(JsonTree, NumberOverflowIsALocatedRangeError) {
  auto r = load_json_text("{\"format\": 1e400, \"trees\": []}", "t.json");
  ASSERT_FALSE(r.ok());
  EXPECT_STREQ(first_code(r.diagnostics), logic::codes::kJsonNumberRange);
  EXPECT_EQ(r.diagnostics[0].location.column, 12);
}

std::string trace_with_node_id(const std::string& id) {
  return "{\"format\": \"pdbt-trace\", \"version\": 1, \"nodes\": [{\"id\": " + id +
         ", \"path\": \"/M\"}], \"ticks\": []}";
}

TEST(TraceReader, NodeIdBeyondAnIntIsARangeErrorNotNodeZero) {
  auto r = read_trace(trace_with_node_id("1099511627776"), "t.json");  // 2^40
  ASSERT_FALSE(r.ok());
  EXPECT_STREQ(first_code(r.diagnostics), logic::codes::kJsonNumberRange);
  EXPECT_TRUE(read_trace(trace_with_node_id("0"), "t.json").ok());
}

TEST(TraceReader, FieldsOfTheWrongTypeAreErrorsNotExceptions) {
  for (const char* text :
       {"{\"format\": [1], \"version\": 1}", "{\"format\": \"pdbt-trace\", \"version\": \"1\"}",
        "{\"format\": \"pdbt-trace\", \"version\": 1, \"ticks\": \"x\"}",
        "{\"format\": \"pdbt-trace\", \"version\": 1, \"source\": 3}",
        "{\"format\": \"pdbt-trace\", \"version\": 1, \"ticks\": [{\"tick\": 1, \"root\": 2}]}",
        "{\"format\": \"pdbt-trace\", \"version\": 1, \"ticks\": [{\"tick\": 1099511627776}]}"}) {
    auto r = read_trace(text, "t.json");
    EXPECT_FALSE(r.ok()) << text;
    EXPECT_FALSE(r.diagnostics.empty()) << text;
  }
}

TEST(MissionLoader, SectionsOfOtherLayersAndUnknownKeysAreNotBtsToWarnAbout) {
  // The mission layer warns about keys no layer owns (mission::check_sections).
  auto m = load_mission_text(
      R"({ "tree": "t.xml", "operator": {}, "simulation": {}, "verification": {}, "wrold": "w" })",
      "m.json");
  ASSERT_TRUE(m.ok());
  EXPECT_TRUE(m.diagnostics.empty());
  ASSERT_TRUE(m.value->source);
  EXPECT_TRUE(m.value->source->root().contains("operator"));
}

TEST(MissionLoader, VariableRangeBeyond32BitsIsRefusedNotTruncated) {
  auto m = load_mission_text(
      R"({ "tree": "t.xml", "variables": { "n": { "range": [0, 4294967296] } } })", "m.json");
  ASSERT_FALSE(m.ok());
  EXPECT_STREQ(first_code(m.diagnostics), logic::codes::kJsonNumberRange);
}

}  // namespace
}  // namespace pdbt::bt

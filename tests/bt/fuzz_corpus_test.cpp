// Every seed of the bt layer's fuzz corpora (BT.CPP XML, JSON trees, traces, run scripts,
// properties, scripts) gives a value or located errors; what loads round-trips as its harness
// demands.
#include "../fuzz_corpus.hpp"

#include <gtest/gtest.h>

#include <string>

#include "pdbt/bt/json_form.hpp"
#include "pdbt/bt/property.hpp"
#include "pdbt/bt/run_script.hpp"
#include "pdbt/bt/script.hpp"
#include "pdbt/bt/trace.hpp"
#include "pdbt/bt/tree.hpp"
#include "pdbt/bt/xml.hpp"

namespace pdbt::bt {
namespace {

using pdbt::testing::expect_value_or_located_error;
using pdbt::testing::for_each_seed;

const LoadedMission& house_mission() {
  static const LoadedMission mission =
      *load_mission(std::string(PDBT_SOURCE_DIR) + "/specs/house_search/mission.json").value;
  return mission;
}

TEST(FuzzCorpus, BtXmlSeedsLoadLoadAgainAfterWritingAndBuild) {
  XmlLoadOptions options;
  options.root_dir = "/nonexistent-fuzz-root";  // as the harness: includes read nothing
  int seeds = for_each_seed("bt_xml", [&](const std::string& name, const std::string& text) {
    auto doc = load_xml_text(text, name, options);
    expect_value_or_located_error(doc, name);
    if (!doc.ok()) return;
    EXPECT_TRUE(load_xml_text(write_xml(*doc.value), name, options).ok()) << name;
    expect_value_or_located_error(build_tree(*doc.value), name);
  });
  EXPECT_GE(seeds, 5);
}

TEST(FuzzCorpus, BtJsonSeedsLoadAndRoundTrip) {
  int seeds = for_each_seed("bt_json", [](const std::string& name, const std::string& text) {
    auto doc = load_json_text(text, name);
    expect_value_or_located_error(doc, name);
    if (doc.ok()) {
      EXPECT_TRUE(load_json_text(to_json(*doc.value).dump(), name).ok()) << name;
    }
  });
  EXPECT_GE(seeds, 2);
}

TEST(FuzzCorpus, TraceSeedsReadAndReadAgainAfterWriting) {
  int seeds = for_each_seed("trace", [](const std::string& name, const std::string& text) {
    auto trace = read_trace(text, name);
    expect_value_or_located_error(trace, name);
    if (trace.ok()) {
      EXPECT_TRUE(read_trace(to_json(*trace.value).dump(), name).ok()) << name;
    }
  });
  EXPECT_GE(seeds, 2);
}

TEST(FuzzCorpus, RunScriptSeedsLoadAgainstTheHouseMissionOrGiveLocatedErrors) {
  int seeds = for_each_seed("run_script", [](const std::string& name, const std::string& text) {
    expect_value_or_located_error(load_run_script(text, name, house_mission()), name);
  });
  EXPECT_GE(seeds, 2);
}

TEST(FuzzCorpus, PropertySeedsParseInTheHouseScopeAndParseAgainFromTheirText) {
  const auto scope = house_mission().property_scope();
  int seeds = for_each_seed("property", [&](const std::string& name, const std::string& text) {
    auto formula = parse_formula(text, scope, {name, 1, 1});
    expect_value_or_located_error(formula, name);
    if (!formula.ok()) return;
    const auto written = to_text(*formula.value, formula.value->root, scope);
    EXPECT_TRUE(parse_formula(written, scope, {name, 1, 1}).ok()) << name << ": " << written;
  });
  EXPECT_GE(seeds, 9);
}

TEST(FuzzCorpus, ScriptSeedsCompileOrGiveLocatedErrors) {
  ScriptEnvironment env;
  env.resolve = [](std::string_view, ScriptSymbol& out, std::string&) {
    out = {ScriptSymbol::Key, 0};  // every name is one key
    return true;
  };
  env.intern = [](std::string_view) { return 1'000'000; };
  // Compiled only: running a script is the executor's business (and its blackboard's layout).
  int seeds = for_each_seed("script", [&](const std::string& name, const std::string& text) {
    expect_value_or_located_error(compile_script(text, {name, 1, 1}, env), name);
  });
  EXPECT_GE(seeds, 3);
}

}  // namespace
}  // namespace pdbt::bt

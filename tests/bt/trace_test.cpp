// Scripted runs and the trace format: golden traces of the house search, writer/reader round
// trip, script errors.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "pdbt/bt/run_script.hpp"
#include "pdbt/bt/trace.hpp"
#include "pdbt/bt/trace_stream.hpp"
#include "pdbt/bt/trace_text.hpp"
#include "pdbt/logic/memory_cap.hpp"

namespace pdbt::bt {
namespace {

const std::string kHouse = std::string(PDBT_SOURCE_DIR) + "/specs/house_search/";

const LoadedMission& house() {
  static const LoadedMission mission = [] {
    auto m = load_mission(kHouse + "mission.json");
    if (!m.ok()) throw std::runtime_error("house search mission does not load");
    return std::move(*m.value);
  }();
  return mission;
}

Trace run_script_file(const std::string& name) {
  auto script = load_run_script_file(kHouse + "scripts/" + name, house());
  EXPECT_TRUE(script.ok());
  for (const auto& d : script.diagnostics) ADD_FAILURE() << logic::format(d);
  Trace t = run_mission(house(), **script.value);
  t.mission = "specs/house_search/mission.json";
  return t;
}

void expect_golden(const Trace& trace, const std::string& name) {
  std::string path = std::string(PDBT_SOURCE_DIR) + "/tests/bt/golden/" + name;
  std::string actual = to_json(trace).dump(1) + "\n";
  if (std::getenv("PDBT_UPDATE_GOLDEN")) std::ofstream(path) << actual;
  std::ifstream in(path);
  ASSERT_TRUE(in) << "missing golden file " << path << " (PDBT_UPDATE_GOLDEN=1 writes it)";
  std::stringstream expected;
  expected << in.rdbuf();
  EXPECT_EQ(actual, expected.str()) << "golden trace " << name << " differs";
}

TEST(ScriptedRun, HouseSearchFrontDoorMatchesGoldenTrace) {
  Trace t = run_script_file("front_door.json");
  ASSERT_FALSE(t.ticks.empty());
  EXPECT_EQ(t.ticks[0].statuses[0], (std::pair<std::string, std::string>{"move", "obliged"}));
  expect_golden(t, "front_door.trace.json");
}

TEST(ScriptedRun, BoobytrapStopsMovementAndEndsInTheFailSafe) {
  Trace t = run_script_file("boobytrap.json");
  expect_golden(t, "boobytrap.trace.json");
  // From the tick the boobytrap is seen, no move is executed.
  bool seen = false;
  for (const auto& tick : t.ticks) {
    for (const auto& f : tick.facts) seen |= f == "Boobytrap";
    if (!seen) continue;
    for (const auto& e : tick.executed) EXPECT_NE(e.action, "move") << "tick " << tick.tick;
  }
  EXPECT_TRUE(seen);
  EXPECT_EQ(t.ticks.back().root, Status::Failure);
}

TEST(Trace, WriterAndReaderRoundTrip) {
  Trace t = run_script_file("front_door.json");
  t.ticks[0].time = 0.25;
  t.ticks[0].extra = {{"x", 1.5}};
  std::string text = to_json(t).dump();
  auto back = read_trace(text, "t.json");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(to_json(*back.value).dump(), text);
}

// `pdbt run` streams its trace; the document must be the one to_json gives, byte for byte
// apart from the order of its keys.
TEST(TraceStream, WritesTheSameDocumentAsToJson) {
  Trace t = run_script_file("boobytrap.json");
  t.extra = {{"seed", 7}};
  std::ostringstream streamed;
  TraceStreamWriter writer(streamed);
  for (const auto& tick : t.ticks) writer.tick(t, tick);
  writer.finish(t, t.extra);
  EXPECT_EQ(nlohmann::json::parse(streamed.str()), to_json(t));
  auto back = read_trace(streamed.str(), "streamed.json");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(to_json(*back.value), to_json(t));
}

TEST(TraceStream, ATraceWithoutTicksIsStillADocument) {
  Trace t = run_script_file("boobytrap.json");
  t.ticks.clear();
  std::ostringstream streamed;
  TraceStreamWriter(streamed).finish(t);
  EXPECT_EQ(nlohmann::json::parse(streamed.str()), to_json(t));
}

TEST(ScriptedRun, TheStreamedRunGivesEveryTickOnceInOrder) {
  auto script = load_run_script_file(kHouse + "scripts/boobytrap.json", house());
  ASSERT_TRUE(script.ok());
  Trace collected = run_mission(house(), **script.value);
  std::vector<int> ticks;
  run_mission(house(), **script.value, [&](const Trace& header, const TraceTick& tick) {
    EXPECT_TRUE(header.ticks.empty()) << "the sink owns no earlier tick";
    EXPECT_EQ(header.nodes.size(), collected.nodes.size());
    ticks.push_back(tick.tick);
  });
  ASSERT_EQ(ticks.size(), collected.ticks.size());
  for (std::size_t i = 0; i < ticks.size(); ++i) EXPECT_EQ(ticks[i], static_cast<int>(i) + 1);
}

// The house search restarted after every root return for 10^7 ticks, each tick kept by the
// sink: the run stops at the memory cap with the reason instead of growing until bad_alloc.
TEST(ScriptedRun, ARunWhoseSinkOutgrowsTheMemoryCapStopsWithTheReason) {
  LoadedMission endless = house();
  endless.mission.repeat = true;
  auto script = load_run_script(R"({"max_ticks": 10000000})", "endless.json", endless);
  ASSERT_TRUE(script.ok());
  std::vector<TraceTick> kept;
  const std::uint64_t cap = (logic::resident_bytes() >> 20) + 16;
  std::string stopped = run_mission(
      endless, **script.value, [&](const Trace&, const TraceTick& tick) { kept.push_back(tick); },
      cap);
  EXPECT_GT(kept.size(), 64u);
  EXPECT_LT(kept.size(), 10000000u);
  EXPECT_EQ(stopped.rfind("stopped at tick " + std::to_string(kept.size()) + " at ", 0), 0u)
      << stopped;
  EXPECT_NE(stopped.find(" MB of memory (--max-memory " + std::to_string(cap) + ")"),
            std::string::npos)
      << stopped;
}

TEST(Trace, ReaderRejectsOtherFilesWithALocation) {
  auto r = read_trace(
      "{\"format\": \"pdbt-trace\", \"version\": 1, \"ticks\": [ {\"tick\": \"one\"} ]}", "t.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].location.column, 51);  // the tick object
  EXPECT_FALSE(read_trace("{}", "t.json").ok());
}

TEST(RunScript, UnknownLeafAndDisallowedOutcomeAreLocated) {
  auto a = load_run_script(
      "{\"ticks\": [ {\"tick\": 1, \"outcomes\": {\"ReportFrontDor\": \"SUCCESS\"}} ]}", "s.json",
      house());
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.diagnostics[0].suggestion, "ReportFrontDoor");
  auto b = load_run_script(
      "{\"ticks\": [ {\"tick\": 1, \"outcomes\": {\"ReportFrontDoor\": \"FAILURE\"}} ]}", "s.json",
      house());
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.diagnostics[0].message.find("cannot return FAILURE"), std::string::npos);
  auto c = load_run_script(
      "{\"ticks\": [ {\"tick\": 1, \"outcomes\": {\"WithinSight\": \"SUCCESS\"}} ]}", "s.json",
      house());
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.diagnostics[0].message.find("reads a fact"), std::string::npos);
}

TEST(RunScript, FactsAreClosedUnderTheOntology) {
  logic::Valuation facts(house().policies.atoms.size(), false);
  facts[static_cast<std::size_t>(*house().policies.find_atom("Weapon"))] = true;
  close_under_axioms(house().policies, facts);
  EXPECT_TRUE(facts[static_cast<std::size_t>(*house().policies.find_atom("DangerousObject"))]);
  EXPECT_TRUE(facts[static_cast<std::size_t>(*house().policies.find_atom("Object"))]);
}

// A node name from an XML attribute may hold any character; the text trace must not let it
// forge a line of its own.
TEST(TraceText, ControlCharactersInNamesAreEscaped) {
  Trace trace;
  TraceTick tick;
  tick.nodes.push_back({0, "Root\n      executed move by Fake", Status::Success});
  tick.variables.push_back({"k\r", "v\x1b[2J"});
  tick.error = "bad\nline";
  trace.ticks.push_back(tick);
  const std::string text = trace_text(trace);
  EXPECT_NE(text.find("Root\\n      executed move by Fake"), std::string::npos) << text;
  EXPECT_NE(text.find("k\\r = v\\x1b[2J"), std::string::npos) << text;
  EXPECT_NE(text.find("error: bad\\nline"), std::string::npos) << text;
  EXPECT_EQ(text.find("\n      executed move"), std::string::npos) << text;
}

}  // namespace
}  // namespace pdbt::bt

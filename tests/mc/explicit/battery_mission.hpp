#pragma once
// A test mission with a held number: `battery: int [0, 10]` (and a real `level`; or the
// `numbers` declared), move forbidden
// below 3, a tree that moves and then charges (a leaf whose binding the test gives), each tick
// afresh, one property "moves". Written to a temporary folder of its own.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <utility>

#include "pdbt/bt/mission.hpp"
#include "pdbt/mc/explicit.hpp"
#include "pdbt/mc/model.hpp"

namespace pdbt::mc {

namespace fs = std::filesystem;

// Move is forbidden below 3 %; the tree moves, then (if bound) charges, each tick afresh.
struct BatteryMission {
  fs::path dir;
  std::optional<bt::LoadedMission> loaded;
  std::optional<bt::PropertySet> properties;

  explicit BatteryMission(
      const std::string& environment, const std::string& charge = R"("outcomes": ["SUCCESS"])",
      const std::string& property = R"js("always": "executing(move)")js",
      const std::string& numbers = "battery: int [0, 10]; level: real [0, 1];") {
    dir = fs::temp_directory_path() /
          ("pdbt_held_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
    write("p.policy", "numbers { " + numbers +
                          " }\n"
                          "actions { move }\npolicy Low: battery < 3 -> F move;\n");
    write("t.xml",
          "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><Sequence>"
          "<Move/><Charge/></Sequence></BehaviorTree></root>");
    write("m.json",
          "{ \"policies\": \"p.policy\", \"tree\": \"t.xml\", \"repeat\": true,\n"
          "\"bindings\": { \"Move\": { \"performs\": \"move\", \"outcomes\": "
          "[\"SUCCESS\"] },\n\"Charge\": { " +
              charge + " } },\n\"environment\": " + environment +
              ",\n\"properties\": [ { \"name\": \"moves\", " + property + " } ] }\n");
    auto m = bt::load_mission((dir / "m.json").string());
    for (const auto& d : m.diagnostics) {
      if (d.severity == logic::Severity::Error) ADD_FAILURE() << logic::format(d);
    }
    if (!m.ok()) return;
    loaded = std::move(*m.value);
    auto p = bt::compile_properties(loaded->mission.properties, loaded->property_scope(),
                                    loaded->mission.builtins);
    for (const auto& d : p.diagnostics) ADD_FAILURE() << logic::format(d);
    if (p.ok()) properties = std::move(*p.value);
  }
  ~BatteryMission() { fs::remove_all(dir); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
  }
  McSpec spec() const { return properties ? spec_of(*loaded, *properties) : McSpec{}; }
  // The verdict of "moves" and the length of its counterexample (0 when it holds).
  std::pair<Verdict, std::size_t> moves() const {
    if (!properties) return {Verdict::Unknown, 0};
    auto model = McModel::create(spec());
    EXPECT_TRUE(model.ok());
    if (!model.ok()) return {Verdict::Unknown, 0};
    McResult r = check_explicit(**model.value);
    for (const auto& p : r.properties) {
      if (p.name != "moves") continue;
      return {p.verdict, p.trace ? p.trace->steps.size() : 0};
    }
    return {Verdict::Unknown, 0};
  }
};

}  // namespace pdbt::mc

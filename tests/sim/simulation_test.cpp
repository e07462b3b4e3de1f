// End-to-end runs of the house search in the physics world (specs/house_search + a scripted
// operator in tests/sim/data/house_mission.json), and variants written next to the build.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "pdbt/logic/memory_cap.hpp"
#include "pdbt/sim/report.hpp"
#include "pdbt/sim/sim_mission.hpp"
#include "pdbt/sim/simulation.hpp"

using namespace pdbt;
using namespace pdbt::sim;

namespace {
const char* kHouse = PDBT_SOURCE_DIR "/tests/sim/data/house_mission.json";

std::unique_ptr<SimMission> load(const std::string& path) {
  auto r = load_sim_mission(path);
  for (const auto& d : r.diagnostics) {
    if (d.severity == logic::Severity::Error) ADD_FAILURE() << logic::format(d);
  }
  return r.ok() ? std::move(*r.value) : nullptr;
}

// The house mission with `edit` applied, written where the build puts test files.
std::string variant(const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
  std::ifstream in(kHouse);
  nlohmann::json m = nlohmann::json::parse(in);
  for (const char* key : {"policies", "tree", "world"}) {
    m[key] = std::string(PDBT_SOURCE_DIR "/specs/house_search/") +
             std::filesystem::path(m[key].get<std::string>()).filename().string();
  }
  edit(m);
  std::string dir = PDBT_BINARY_DIR "/tests/sim/variants";
  std::filesystem::create_directories(dir);
  std::string path = dir + "/" + name + ".json";
  std::ofstream(path) << m.dump(2);
  return path;
}

const PropertyOutcome& property(const SimResult& r, const std::string& name) {
  for (const auto& p : r.summary.properties) {
    if (p.name == name) return p;
  }
  static PropertyOutcome none;
  ADD_FAILURE() << "no property " << name;
  return none;
}

SimResult run(const SimMission& m, std::uint64_t seed, bool spawn) {
  SimConfig c = m.config(seed);
  c.spawn = spawn;
  Simulation sim(m.model(), c);
  return sim.run();
}
}  // namespace

TEST(Simulation, HouseSearchWithoutHazardsEndsInRoom11WithEveryWeapon) {
  auto m = load(kHouse);
  ASSERT_TRUE(m);
  SimResult r = run(*m, 1, false);
  EXPECT_EQ(r.summary.ending, Ending::Success);
  const RobotPose& end = r.path.back();
  EXPECT_EQ(m->world.floors[end.floor].name, "upper");
  EXPECT_TRUE(end.at.x > 8 && end.at.x < 12 && end.at.y > 6 && end.at.y < 10) << end.at.x;
  for (const auto& o : r.objects) EXPECT_TRUE(o.removed) << o.def.name;
  EXPECT_EQ(property(r, "prohibition-respected").verdict, PropertyOutcome::Verdict::Held);
  EXPECT_EQ(property(r, "motion-stops-when-forbidden").verdict, PropertyOutcome::Verdict::Held);
  EXPECT_GT(r.summary.distance_m, 100.0);
  EXPECT_TRUE(r.deviations.empty()) << r.deviations.front().what;
}

TEST(Simulation, SameSeedGivesByteIdenticalTrace) {
  auto m = load(
      variant("first_minute", [](nlohmann::json& j) { j["simulation"]["time_limit_s"] = 60; }));
  ASSERT_TRUE(m);
  // The trace names the mission file, which the test writes below the build folder: pin the
  // behaviour, not where the checkout happens to live.
  auto located_here = [&](std::uint64_t seed) {
    nlohmann::json j = trace_json(run(*m, seed, true), m->world, seed);
    j["mission"] = "first_minute.json";
    return j.dump();
  };
  std::string a = located_here(42);
  std::string b = located_here(42);
  EXPECT_EQ(a, b);
  std::string c = located_here(43);
  EXPECT_NE(a, c);
  // Pinned: a change here means the physics, sensing, skills or trace changed behaviour.
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : a) h = (h ^ ch) * 1099511628211ull;
  RecordProperty("trace_hash", std::to_string(h));
  EXPECT_EQ(h, 9740231931531833470ull) << "trace hash of seed 42: " << h;
}

TEST(Simulation, ForbiddingMoveStopsTheRobotWithinOneTick) {
  auto path = variant("stop_at_20s", [](nlohmann::json& m) {
    m["operator"]["events"] = {{{"at_s", 20.0}, {"orders", {{"operatorSaysMove", false}}}}};
  });
  auto m = load(path);
  ASSERT_TRUE(m);
  SimResult r = run(*m, 1, false);
  int forbidden_at = 0;
  for (const auto& t : r.ticks) {
    if (t.move_forbidden) {
      forbidden_at = t.tick;
      break;
    }
  }
  ASSERT_GT(forbidden_at, 0);
  ASSERT_LT(forbidden_at + 1, static_cast<int>(r.ticks.size()));
  EXPECT_LT(r.ticks[forbidden_at].pose.speed_mps, 1e-6);  // the next tick
  EXPECT_LT(r.summary.distance_while_forbidden_m, 0.06);
  EXPECT_EQ(property(r, "prohibition-respected").verdict, PropertyOutcome::Verdict::Held);
  EXPECT_NE(r.summary.ending, Ending::Success);
}

TEST(Simulation, UngatedMoveWhileForbiddenIsReportedByBothMonitors) {
  auto path = variant("ungated_move", [](nlohmann::json& m) {
    m["bindings"]["MoveTowardsLocation"]["gated"] = false;
    m["operator"]["events"] = {{{"at_s", 20.0}, {"orders", {{"operatorSaysMove", false}}}}};
  });
  auto m = load(path);
  ASSERT_TRUE(m);
  SimResult r = run(*m, 1, false);
  const auto& p = property(r, "prohibition-respected");
  EXPECT_EQ(p.verdict, PropertyOutcome::Verdict::Violated);
  EXPECT_GE(p.time_s, 20.0);
  EXPECT_EQ(property(r, "motion-stops-when-forbidden").verdict, PropertyOutcome::Verdict::Violated);
  EXPECT_GT(r.summary.distance_while_forbidden_m, 1.0);
  EXPECT_TRUE(r.summary.any_violation);
}

TEST(Simulation, OperatorThatNeverAnswersKeepsTheTreeRunningUntilTheLimit) {
  auto path = variant("silent_operator", [](nlohmann::json& m) {
    m["operator"]["answers"] = {{{"node", "ReportFrontDoor"}, {"outcome", "never"}}};
    m["simulation"]["time_limit_s"] = 30;
  });
  auto m = load(path);
  ASSERT_TRUE(m);
  SimResult r = run(*m, 1, false);
  EXPECT_EQ(r.summary.ending, Ending::TimeLimit);
  EXPECT_EQ(r.summary.ticks, 300);
  EXPECT_LT(r.summary.distance_m, 1e-9);
}

// A run that would go on for 10^7 s records every tick: it stops at the memory cap, saying why,
// instead of growing until bad_alloc.
TEST(Simulation, ARunThatOutgrowsTheMemoryCapStopsWithTheReason) {
  auto path = variant("endless_operator", [](nlohmann::json& m) {
    m["operator"]["answers"] = {{{"node", "ReportFrontDoor"}, {"outcome", "never"}}};
    m["simulation"]["time_limit_s"] = 1e7;
  });
  auto m = load(path);
  ASSERT_TRUE(m);
  SimConfig c = m->config(1);
  c.spawn = false;
  c.max_memory_mb = (logic::resident_bytes() >> 20) + 16;
  Simulation sim(m->model(), c);
  SimResult r = sim.run();
  EXPECT_EQ(r.summary.ending, Ending::MemoryLimit);
  EXPECT_GT(r.summary.ticks, 64);
  EXPECT_LT(r.summary.ticks, 100'000'000);
  EXPECT_EQ(r.summary.error.rfind("stopped at ", 0), 0u) << r.summary.error;
  EXPECT_NE(
      r.summary.error.find(" MB of memory (--max-memory " + std::to_string(c.max_memory_mb) + ")"),
      std::string::npos)
      << r.summary.error;
}

// 1e-300 Hz would ask for 6e301 physics steps per tick (an overflow of the step count).
TEST(Simulation, ATreeRateOutsideItsRangeIsALocatedError) {
  for (double hz : {1e-300, 0.05, 2000.0}) {
    auto path = variant("tree_hz", [hz](nlohmann::json& m) {
      m["simulation"]["tree_hz"] = hz;
      m["simulation"]["physics_hz"] = 60;
    });
    auto r = load_sim_mission(path);
    ASSERT_FALSE(r.ok()) << hz;
    ASSERT_FALSE(r.diagnostics.empty());
    EXPECT_EQ(r.diagnostics[0].code, "json/number-range") << r.diagnostics[0].message;
    EXPECT_NE(r.diagnostics[0].message.find("in [0.1, 1000]"), std::string::npos)
        << r.diagnostics[0].message;
    EXPECT_GT(r.diagnostics[0].location.line, 1);
  }
}

TEST(Simulation, UnknownOrderAtomIsALocatedError) {
  auto path = variant(
      "bad_order", [](nlohmann::json& m) { m["operator"]["initial"]["operatorSaysMov"] = true; });
  auto r = load_sim_mission(path);
  ASSERT_FALSE(r.ok());
  bool found = false;
  for (const auto& d : r.diagnostics) {
    if (d.message.find("'operatorSaysMov' is not an atom") != std::string::npos) {
      found = true;
      EXPECT_GT(d.location.line, 1);
      EXPECT_NE(d.message.find("operatorSaysMove"), std::string::npos);
    }
  }
  EXPECT_TRUE(found);
}

TEST(Simulation, SvgShowsEveryFloor) {
  auto m = load(kHouse);
  ASSERT_TRUE(m);
  SimResult r = run(*m, 1, false);
  for (int f = 0; f < 2; ++f) {
    std::string svg = floor_svg(r, m->world, f);
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    EXPECT_NE(svg.find("<polyline"), std::string::npos);
    EXPECT_NE(svg.find("Room" + std::string(f == 0 ? "1" : "11")), std::string::npos);
  }
}

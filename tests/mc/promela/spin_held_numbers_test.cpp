// Held numbers in the Promela export: SPIN on the exported model of each battery mission of the
// explicit engine's held-number tests (drops, initial intervals, a leaf that sets the number, a
// condition and a property that compare it) reports a violation of each property, built-ins
// included, exactly when the explicit engine does; a held real is refused at its entry.
#include <gtest/gtest.h>

#include "battery_mission.hpp"
#include "pdbt/mc/promela.hpp"
#include "spin_runner.hpp"

namespace pdbt::promela_test {
namespace {

using mc::BatteryMission;

struct Case {
  const char* environment;
  const char* charge;
  const char* property;
};

const char* kDrain = R"({ "battery": { "decreasing": [1, 1], "initial": [5, 5] } })";
const char* kSuccess = R"("outcomes": ["SUCCESS"])";
const char* kMoves = R"js("always": "executing(move)")js";

const Case kCases[] = {
    {kDrain, kSuccess, kMoves},
    {R"({ "battery": { "decreasing": [1, 3], "initial": [9, 10] } })", kSuccess, kMoves},
    {R"({ "battery": { "initial": [3, 10] } })", kSuccess, kMoves},
    {R"({ "battery": { "decreasing": [2, 2], "initial": [3, 3] } })",
     R"("outcomes": ["SUCCESS"], "sets": { "battery": 10 })", kMoves},
    {R"({ "battery": { "decreasing": [2, 2], "initial": [3, 3] } })", kSuccess, kMoves},
    {kDrain, kSuccess, R"("always": "battery >= 2")"},
    {kDrain, kSuccess, R"js("always": "battery < 3 -> !executing(move)")js"},
    {kDrain, R"("reads": "battery < 4", "sets": { "battery": 10 })", kMoves},
    {kDrain, R"("reads": "battery < 2", "sets": { "battery": 10 })", kMoves},
    {R"({ "battery": { "decreasing": [0, 2], "initial": [0, 10] } })",
     R"("outcomes": ["SUCCESS", "FAILURE"], "sets": { "battery": 7 })",
     R"js("reachable": "battery == 1 & executing(move)")js"},
};

TEST(SpinHeldNumbers, VerdictPerPropertyEqualsExplicitEngine) {
  if (!have_spin()) GTEST_SKIP() << "spin or gcc not installed: SPIN cross-check skipped";
  int index = 0, compared = 0;
  for (const Case& c : kCases) {
    BatteryMission m(c.environment, c.charge, c.property);
    ASSERT_TRUE(m.properties);
    auto model = mc::McModel::create(m.spec());
    ASSERT_TRUE(model.ok());
    mc::McResult expected = mc::check_explicit(**model.value);
    ASSERT_TRUE(expected.stats.complete);
    auto pml = mc::to_promela(m.spec(), "battery mission " + std::to_string(index));
    ASSERT_TRUE(pml.ok()) << pml.diagnostics.front().message;
    const auto dir =
        std::filesystem::path(PDBT_BINARY_DIR) / "promela_held" / std::to_string(index);
    SpinRun spin = run_spin(pml.value->text, m.properties->properties.size(), dir);
    ASSERT_TRUE(spin.ok) << spin.log;
    for (std::size_t i = 0; i < m.properties->properties.size(); ++i) {
      const bt::Property& p = m.properties->properties[i];
      const bool violated = p.form == bt::PropertyForm::Reachable
                                ? expected.properties[i].verdict == mc::Verdict::Holds
                                : expected.properties[i].verdict == mc::Verdict::Violated;
      EXPECT_EQ(spin.error[i], violated)
          << "case " << index << ", property " << p.name << ": explicit says "
          << mc::to_string(expected.properties[i].verdict) << "; model in " << dir.string();
      ++compared;
    }
    ++index;
  }
  EXPECT_GE(compared, 40);
}

TEST(SpinHeldNumbers, AHeldRealIsRefusedAtItsEntry) {
  BatteryMission m(R"({ "level": { "initial": [0, 1] } })");
  ASSERT_TRUE(m.properties);
  auto pml = mc::to_promela(m.spec(), "held real");
  ASSERT_FALSE(pml.ok());
  EXPECT_EQ(pml.diagnostics.front().location.line, 4);
  EXPECT_NE(pml.diagnostics.front().message.find("'level' is a real"), std::string::npos)
      << pml.diagnostics.front().message;
}

}  // namespace
}  // namespace pdbt::promela_test

// Scripts in the explicit engine: a script that throws in BT.CPP is a tick error, found as a
// violation of tick-terminates whose counterexample names the script and the reason.
#include "mc_fixture.hpp"

namespace pdbt::mc::test {
namespace {

const char* kPolicies = R"(
atoms { a }
actions { move }
policy StopMove: a -> F move;
)";

bt::BuiltinSelection only_tick_terminates() {
  bt::BuiltinSelection b = no_builtins();
  b.tick_terminates = true;
  return b;
}

LeafSpec move_succeeds_or_fails() {
  LeafSpec s;
  s.performs = "move";
  s.outcomes = bt::mask_of(bt::Status::Success) | bt::mask_of(bt::Status::Failure);
  return s;
}

TEST(McScript, AScriptThatThrowsViolatesTickTerminatesNamingTheScript) {
  TestMission m(
      kPolicies,
      R"(<Sequence><Script code="k := 2"/><X name="A"/><Script code="k /= 4"/></Sequence>)",
      {{"A", move_succeeds_or_fails()}}, {{"a", Dynamics::Free}}, {}, only_tick_terminates());
  ASSERT_TRUE(m.ok);
  McResult r = check_explicit(*m.model);
  const PropertyResult& p = r.properties[static_cast<std::size_t>(m.property("tick-terminates"))];
  EXPECT_EQ(p.verdict, Verdict::Violated);
  ASSERT_TRUE(p.trace);
  ASSERT_EQ(p.trace->steps.size(), 1u);  // A succeeds on the first tick, then k /= 4 throws
  const std::string& error = p.trace->steps.back().result.error;
  EXPECT_NE(error.find("Error in script [k /= 4]"), std::string::npos) << error;
  EXPECT_NE(error.find("Invalid floating point to integer conversion"), std::string::npos) << error;
  EXPECT_NE(p.trace->cause.find("a script threw"), std::string::npos) << p.trace->cause;
}

TEST(McScript, RealArithmeticThatStaysIntegralTerminates) {
  TestMission m(
      kPolicies,
      R"(<Sequence><Script code="k := 6"/><X name="A"/><Script code="k /= 2; k *= 2"/></Sequence>)",
      {{"A", move_succeeds_or_fails()}}, {{"a", Dynamics::Free}}, {}, only_tick_terminates());
  ASSERT_TRUE(m.ok);
  McResult r = check_explicit(*m.model);
  EXPECT_EQ(r.properties[static_cast<std::size_t>(m.property("tick-terminates"))].verdict,
            Verdict::Holds);
}

}  // namespace
}  // namespace pdbt::mc::test

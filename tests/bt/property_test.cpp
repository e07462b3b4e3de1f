// The property language and the per-tick monitor (bt/property*.hpp).
#include <gtest/gtest.h>

#include "pdbt/bt/diagnostic_codes.hpp"
#include "pdbt/bt/property.hpp"
#include "pdbt/bt/property_monitor.hpp"
#include "pdbt/bt/xml.hpp"
#include "pdbt/logic/parser.hpp"

namespace pdbt::bt {
namespace {

const char* kPolicies = R"(
ontology { Object > DangerousObject; DangerousObject > Boobytrap, Bomb; Bomb.aboutToExplode; }
atoms { operatorSaysMove }
actions { move, communicate }
policy Obl: DangerousObject -> O communicate;
policy Stop: Boobytrap -> F move;
policy Go: operatorSaysMove -> O move;
)";

struct Fixture {
  logic::PolicySet policies = *logic::parse_policy_text(kPolicies, "p.policy").value;
  Tree tree;
  PropertyScope scope;
  std::vector<bool> facts;
  std::vector<logic::ActionStatus> statuses;
  std::vector<bool> executing;
  std::vector<Status> node_status;
  std::vector<std::int32_t> blackboard{0};

  Fixture() {
    auto doc = load_xml_text(
        R"(<root BTCPP_format="4"><BehaviorTree ID="T"><Sequence name="Main">
             <AlwaysSuccess name="A"/><AlwaysSuccess name="B"/></Sequence></BehaviorTree></root>)",
        "t.xml");
    tree = *build_tree(*doc.value).value;
    scope.policies = &policies;
    scope.tree = &tree;
    scope.variables = {{"location", 0}};
    scope.enums = {{"Room1", 1}, {"Room11", 11}};
    facts.assign(policies.atoms.size(), false);
    statuses.assign(policies.actions.size(), logic::ActionStatus::Unregulated);
    executing.assign(policies.actions.size(), false);
    node_status.assign(tree.nodes.size(), Status::Idle);
  }
  TickView view(int tick = 1) {
    TickView v;
    v.tick = tick;
    v.facts = &facts;
    v.statuses = &statuses;
    v.executing = &executing;
    v.node_status = node_status.data();
    v.blackboard = blackboard.data();
    return v;
  }
  void set(const char* atom, bool value) { facts[*policies.find_atom(atom)] = value; }
  int action(const char* name) { return *policies.find_action(name); }
  bool holds(const std::string& text, int tick = 1) {
    auto f = parse_formula(text, scope, {"m.json", 1, 1});
    EXPECT_TRUE(f.ok()) << (f.diagnostics.empty() ? "" : logic::format(f.diagnostics[0]));
    return f.ok() && evaluate(*f.value, view(tick));
  }
  std::string error(const std::string& text) {
    auto f = parse_formula(text, scope, {"m.json", 3, 10});
    EXPECT_FALSE(f.ok());
    return f.diagnostics.empty() ? "" : logic::format(f.diagnostics[0]);
  }
};

TEST(PropertyFormula, AcceptsThePolicyLanguageOperatorsAndSynonyms) {
  Fixture f;
  f.set("Boobytrap", true);
  EXPECT_TRUE(f.holds("Boobytrap & !Bomb"));
  EXPECT_TRUE(f.holds("Boobytrap && not Bomb"));
  EXPECT_TRUE(f.holds("Boobytrap \u2227 \u00acBomb"));
  EXPECT_TRUE(f.holds("Bomb -> operatorSaysMove"));
  EXPECT_TRUE(f.holds("Bomb \u2283 false"));
  EXPECT_TRUE(f.holds("Bomb => false"));
  EXPECT_TRUE(f.holds("Boobytrap <-> true"));
  EXPECT_TRUE(f.holds("Bomb | Boobytrap"));
  EXPECT_TRUE(f.holds("exists Boobytrap"));
  EXPECT_FALSE(f.holds("Bomb.aboutToExplode"));
}

TEST(PropertyFormula, ImplicationIsRightAssociativeAndBindsLooserThanOr) {
  Fixture f;
  // false -> (false -> false) is true; (false -> false) -> false would be false.
  EXPECT_TRUE(f.holds("Bomb -> Bomb -> Bomb"));
  // ! binds tighter than &: (!Bomb) & Bomb is false.
  EXPECT_FALSE(f.holds("!Bomb & Bomb"));
}

TEST(PropertyFormula, ReadsEffectiveStatusesAndExecutedActions) {
  Fixture f;
  f.statuses[f.action("move")] = logic::ActionStatus::Forbidden;
  f.statuses[f.action("communicate")] = logic::ActionStatus::Obliged;
  f.executing[f.action("move")] = true;
  EXPECT_TRUE(f.holds("forbidden(move) & executing(move)"));
  EXPECT_TRUE(f.holds("obliged(communicate) & permitted(communicate)"));
  EXPECT_FALSE(f.holds("permitted(move) | conflict(move) | conflict()"));
  f.statuses[f.action("move")] = logic::ActionStatus::Conflict;
  EXPECT_TRUE(f.holds("conflict(move)"));
}

TEST(PropertyFormula, ComparesNodeStatusesTicksAndVariables) {
  Fixture f;
  f.node_status[0] = Status::Success;
  f.blackboard[0] = 11;
  EXPECT_TRUE(f.holds("status(root) == SUCCESS"));
  EXPECT_TRUE(f.holds("status(Main) == SUCCESS & status(A) != RUNNING"));
  EXPECT_TRUE(f.holds("ticks >= 3 & ticks < 5", 4));
  EXPECT_FALSE(f.holds("ticks == 1", 2));
  EXPECT_TRUE(f.holds("location == Room11 & location != 1 & location > -2"));
}

TEST(PropertyFormula, UnknownNamesAreLocatedErrorsWithSuggestions) {
  Fixture f;
  EXPECT_EQ(f.error("Boobytrap & BoobyTrapp"),
            "m.json:3:22: error: unknown atom 'BoobyTrapp' (did you mean 'Boobytrap'?)");
  EXPECT_EQ(f.error("executing(mvoe)"),
            "m.json:3:20: error: unknown action 'mvoe' (did you mean 'move'?)");
  EXPECT_EQ(f.error("status(Mian) == SUCCESS"),
            "m.json:3:17: error: unknown node 'Mian' (did you mean 'Main'?)");
  EXPECT_EQ(
      f.error("status(root) == DONE"),
      "m.json:3:26: error: expected IDLE, RUNNING, SUCCESS, FAILURE or SKIPPED, found 'DONE'");
  EXPECT_EQ(f.error("Bomb &"), "m.json:3:16: error: expected a formula, found the end of the text");
  EXPECT_EQ(f.error("Bomb $ Bomb"), "m.json:3:15: error: unexpected character '$' in a formula");
  EXPECT_EQ(f.error("(Bomb"), "m.json:3:15: error: expected ')' here");
  EXPECT_EQ(f.error("location == Room12"),
            "m.json:3:22: error: unknown value 'Room12' (did you mean 'Room1'?)");
}

TEST(PropertyFormula, WritesItselfBack) {
  Fixture f;
  auto parsed = parse_formula("!(Boobytrap & executing(move)) | ticks > 2", f.scope, {});
  ASSERT_TRUE(parsed.ok());
  EXPECT_EQ(to_text(*parsed.value, parsed.value->root, f.scope),
            "!(Boobytrap & executing(move)) | ticks > 2");
}

PropertySet compile(Fixture& f, std::vector<PropertySource> sources, BuiltinSelection b = {}) {
  auto set = compile_properties(sources, f.scope, b);
  EXPECT_TRUE(set.ok()) << (set.diagnostics.empty() ? "" : logic::format(set.diagnostics[0]));
  return set.ok() ? *set.value : PropertySet{};
}

PropertySource respond(const char* p, const char* q, int k) {
  PropertySource s;
  s.name = "r";
  s.form = PropertyForm::Respond;
  s.formula = p;
  s.response = q;
  s.within = k;
  return s;
}

BuiltinSelection none() {
  return {false, false, false, false, 5};
}

TEST(PropertySet, AddsBuiltinsOneObligationDischargedPerObligeableAction) {
  Fixture f;
  PropertySet set = compile(f, {});
  std::vector<std::string> names;
  for (const auto& p : set.properties) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"prohibition-respected", "obligation-discharged(move)",
                                             "obligation-discharged(communicate)",
                                             "no-reachable-conflict", "tick-terminates"}));
  EXPECT_EQ(set.counter_limits, (std::vector<int>{5, 5}));
}

TEST(PropertySet, RejectsDuplicateAndReservedNames) {
  Fixture f;
  PropertySource a;
  a.name = "x";
  a.formula = "true";
  a.location = {"m.json", 7, 5};
  PropertySource b = a;
  b.location = {"m.json", 8, 5};
  PropertySource c = a;
  c.name = "tick-terminates";
  auto set = compile_properties({a, b, c}, f.scope, {});
  ASSERT_FALSE(set.ok());
  EXPECT_EQ(logic::format(set.diagnostics[0]), "m.json:8:5: error: property 'x' is defined twice");
  EXPECT_EQ(set.diagnostics[1].code, codes::kPropertyInvalid);
  EXPECT_NE(set.diagnostics[1].message.find("reserved"), std::string::npos);
}

// Drives one respond property over a sequence of (P, Q) ticks; returns the violating tick or 0.
int run_respond(int k, const std::vector<std::pair<bool, bool>>& ticks, bool ends = false) {
  Fixture f;
  PropertySet set = compile(f, {respond("Bomb", "executing(communicate)", k)}, none());
  MonitorState state = initial_monitor_state(set);
  MonitorResult result;
  for (std::size_t t = 0; t < ticks.size(); ++t) {
    f.set("Bomb", ticks[t].first);
    f.executing[f.action("communicate")] = ticks[t].second;
    monitor_tick(set, f.view(int(t) + 1), ends && t + 1 == ticks.size(), state, result);
    EXPECT_LE(state.counters[0], k + 1);
    if (result.any_violation) return int(t) + 1;
  }
  return 0;
}

TEST(Respond, ResponseInTheSameTickDischarges) {
  EXPECT_EQ(run_respond(0, {{true, true}, {true, true}}), 0);
}

TEST(Respond, ZeroDeadlineFailsAtTheTriggerTick) {
  EXPECT_EQ(run_respond(0, {{false, false}, {true, false}}), 2);
}

TEST(Respond, ResponseAtTPlusKDischargesAndOneLaterDoesNot) {
  EXPECT_EQ(run_respond(2, {{true, false}, {false, false}, {false, true}, {false, false}}), 0);
  EXPECT_EQ(run_respond(2, {{true, false}, {false, false}, {false, false}, {false, true}}), 3);
}

TEST(Respond, OldestPendingTriggerSetsTheDeadline) {
  EXPECT_EQ(run_respond(2, {{true, false}, {true, false}, {true, false}, {false, true}}), 3);
}

TEST(Respond, RunEndingWithAPendingDutyViolates) {
  EXPECT_EQ(run_respond(5, {{true, false}, {false, false}}, true), 2);
  EXPECT_EQ(run_respond(5, {{true, false}, {false, true}}, true), 0);
}

TEST(RunMonitor, RecordsFirstViolationWitnessAndCause) {
  Fixture f;
  PropertySource never;
  never.name = "never-move-near-boobytrap";
  never.formula = "!(Boobytrap & executing(move))";
  PropertySource finish;
  finish.name = "finish";
  finish.form = PropertyForm::Reachable;
  finish.formula = "status(root) == SUCCESS";
  PropertySet set = compile(f, {never, finish}, none());
  RunMonitor monitor(set, f.scope);
  EXPECT_FALSE(monitor.tick(f.view(1), false));
  f.set("Boobytrap", true);
  f.executing[f.action("move")] = true;
  f.node_status[0] = Status::Success;
  EXPECT_TRUE(monitor.tick(f.view(2), true));
  EXPECT_EQ(monitor.records()[0].violated_at, 2);
  EXPECT_EQ(monitor.records()[0].cause, "Boobytrap & executing(move) holds");
  EXPECT_EQ(monitor.records()[1].witnessed_at, 2);
}

TEST(ExecutedActions, RunningOrSuccessfulActionNodesExecuteTheirAction) {
  Fixture f;
  f.tree.nodes[1].leaf.performs = 0;
  f.tree.nodes[2].leaf.performs = 1;
  f.node_status[1] = Status::Running;
  f.node_status[2] = Status::Failure;
  std::vector<bool> executing;
  executed_actions(f.tree, f.node_status.data(), 2, executing);
  EXPECT_EQ(executing, (std::vector<bool>{true, false}));
}

}  // namespace
}  // namespace pdbt::bt

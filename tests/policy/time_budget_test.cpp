// --timeout-ms bounds the whole check and diff (every phase, not only Z3's queries), and many
// identical policies cost one policy's findings.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "pdbt/logic/parser.hpp"
#include "pdbt/policy/checker.hpp"
#include "pdbt/policy/diff.hpp"

using namespace pdbt;

namespace {
logic::PolicySet parse(const std::string& text) {
  auto r = logic::parse_policy_text(text, "t.policy");
  EXPECT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : logic::format(r.diagnostics[0]));
  return r.ok() ? *r.value : logic::PolicySet{};
}

std::string atoms(const char* prefix, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += (i ? ", " : "") + std::string(prefix) + std::to_string(i);
  return out;
}

// n obligations and n prohibitions of one action on distinct atoms: n * n conflicts.
std::string many_conflicts(int n) {
  std::string text = "atoms { " + atoms("x", n) + ", " + atoms("y", n) + " }\nactions { move }\n";
  for (int i = 0; i < n; ++i) {
    text += "policy O" + std::to_string(i) + ": x" + std::to_string(i) + " -> O move;\n";
    text += "policy F" + std::to_string(i) + ": y" + std::to_string(i) + " -> F move;\n";
  }
  return text;
}

// Policies at two levels whose findings each need the solver: n distinct obligations on `move`,
// each defeatable by one of n higher prohibitions.
std::string many_findings(int n) {
  std::string text = "atoms { " + atoms("x", n) + ", " + atoms("y", n) +
                     " }\nactions { move }\nlevels { low < high }\n";
  for (int i = 0; i < n; ++i) {
    auto s = std::to_string(i);
    text += "policy O" + s + ": x" + s + " | y" + s + " -> O move;\n";
    text += "policy F" + s + " at high: y" + s + " & !x" + s + " -> F move;\n";
  }
  return text;
}

std::string identical(int n, const char* condition = "a & b") {
  std::string text = "atoms { a, b }\nactions { move }\n";
  for (int i = 0; i < n; ++i)
    text += "policy P" + std::to_string(i) + ": " + condition + " -> O move;\n";
  return text;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

TEST(CheckTimeout, StopsTheConflictsPhaseAtTheDeadline) {
  logic::PolicySet set = parse(many_conflicts(2000));
  auto start = std::chrono::steady_clock::now();
  // 1 s: long enough that the background phase is over even in a sanitized build on a loaded
  // machine, far too short for the 4,000,000 conflicting pairs.
  policy::CheckResult r = policy::check(set, {1000, true});
  EXPECT_LT(seconds_since(start), 5.0);
  EXPECT_EQ(r.status, policy::Status::Unknown);
  ASSERT_EQ(r.unfinished.size(), 2u);
  EXPECT_EQ(r.unfinished[0].rfind("conflicts: ", 0), 0u) << r.unfinished[0];
  EXPECT_EQ(r.unfinished[1], "findings: not started");
}

TEST(CheckTimeout, NoFindingsAreComputedPastTheDeadline) {
  logic::PolicySet set = parse(many_findings(3000));
  auto start = std::chrono::steady_clock::now();
  policy::CheckResult r = policy::check(set, {1000, true});
  EXPECT_LT(seconds_since(start), 5.0);
  EXPECT_EQ(r.status, policy::Status::Unknown);
  ASSERT_FALSE(r.unfinished.empty());
  // Either the findings were stopped part-way or never started: none ran past the deadline.
  EXPECT_EQ(r.unfinished.back().rfind("findings: ", 0), 0u) << r.unfinished.back();
}

TEST(CheckTimeout, IsNotReportedWhenTheCheckFinishesInTime) {
  policy::CheckResult r = policy::check(parse(identical(3)), {60000, true});
  EXPECT_EQ(r.status, policy::Status::Consistent);
  EXPECT_TRUE(r.unfinished.empty());
}

TEST(Findings, IdenticalPoliciesAreEachRedundantAtTheCostOfOne) {
  logic::PolicySet set = parse(identical(5000));
  auto start = std::chrono::steady_clock::now();
  policy::CheckResult r = policy::check(set, {0, true});
  EXPECT_LT(seconds_since(start), 5.0);
  EXPECT_EQ(r.status, policy::Status::Consistent);
  ASSERT_EQ(r.findings.size(), 5000u);
  for (const auto& f : r.findings) EXPECT_EQ(f.kind, policy::Finding::Kind::Redundant);
  EXPECT_LT(r.stats.queries, 10u);
}

TEST(Findings, PoliciesEqualUpToOperandOrderAreRedundantTogether) {
  logic::PolicySet set = parse(
      "atoms { a, b }\nactions { move }\npolicy Pa: a & b -> O move;\n"
      "policy Qa: b & a & b -> O move & O move;\npolicy Ra: a -> O move;\n");
  policy::CheckResult r = policy::check(set);
  ASSERT_EQ(r.findings.size(), 2u);
  EXPECT_EQ(r.findings[0].policy, 0);
  EXPECT_EQ(r.findings[1].policy, 1);
  EXPECT_EQ(r.findings[0].kind, policy::Finding::Kind::Redundant);
  EXPECT_EQ(r.findings[1].kind, policy::Finding::Kind::Redundant);
}

TEST(Findings, IdenticalVacuousPoliciesAreEachVacuous) {
  logic::PolicySet set = parse(identical(3, "a & !a"));
  policy::CheckResult r = policy::check(set);
  ASSERT_EQ(r.findings.size(), 3u);
  for (const auto& f : r.findings) EXPECT_EQ(f.kind, policy::Finding::Kind::Vacuous);
}

// Q (high) defeats F (mid), which defeats P (low): removing P changes nothing, removing Q does.
TEST(Findings, EqualPoliciesAtDifferentLevelsAreNotTwins) {
  logic::PolicySet set = parse(
      "atoms { a }\nactions { move }\nlevels { low < mid < high }\n"
      "policy Pa: a -> O move;\npolicy Fa at mid: a -> F move;\n"
      "policy Qa at high: a -> O move;\n");
  policy::CheckResult r = policy::check(set);
  bool p_redundant = false;
  for (const auto& f : r.findings) {
    EXPECT_NE(f.policy, 2) << f.message;
    p_redundant = p_redundant || (f.policy == 0 && f.kind == policy::Finding::Kind::Redundant);
  }
  EXPECT_TRUE(p_redundant);
}

// On these 1,500-policy sets the diff once ran for minutes past a 200 ms deadline.
TEST(DiffTimeout, IsUnknownWhateverWasFoundBeforeTheDeadline) {
  logic::PolicySet old_set = parse(many_conflicts(1500));
  logic::PolicySet new_set = parse(many_findings(1500));
  auto start = std::chrono::steady_clock::now();
  policy::DiffOptions options;
  options.timeout_ms = 200;
  policy::DiffResult r = policy::diff(old_set, new_set, options);
  EXPECT_LT(seconds_since(start), 2.0);
  EXPECT_TRUE(r.timed_out);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.status, policy::DiffStatus::Unknown);
  EXPECT_EQ(r.incomplete_reason.rfind("timeout: ", 0), 0u) << r.incomplete_reason;
}

// for_each_distinct_successor leaves out answer sequences whose successors repeat earlier ones
// in what its caller looks at (DistinctBy). Held against for_each_successor on trees that retry
// within one tick: the distinct visits are a subsequence of the full enumeration (same order),
// and every successor of the full enumeration equals, in those respects, one visited at or
// before its place.
#include <gtest/gtest.h>

#include "harness.hpp"
#include "pdbt/bt/distinct_successors.hpp"

namespace pdbt::bt::test {
namespace {

struct Seen {
  std::vector<OracleChoice> choices;
  std::vector<std::int32_t> looked_at;  // what DistinctBy says the caller looks at, and more
};

std::vector<std::int32_t> looked_at(const DistinctBy& by, const TreeState& next,
                                    const TickResult& r) {
  std::vector<std::int32_t> out = next.words;
  out.push_back(static_cast<std::int32_t>(r.root));
  out.push_back(r.ok());
  for (std::uint8_t x : r.executing) out.push_back(x);
  for (bool f : r.next_facts) out.push_back(f);
  for (int n : by.observed) out.push_back(static_cast<std::int32_t>(r.returned[std::size_t(n)]));
  for (int n : by.watched) out.push_back(r.returned[std::size_t(n)] != Status::Idle);
  return out;
}

bool same_choices(const std::vector<OracleChoice>& a, const std::vector<OracleChoice>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const auto& x, const auto& y) {
    return x.node == y.node && x.gate == y.gate && x.outcome == y.outcome && x.open == y.open;
  });
}

// The number of successors left out; checks that each repeats an earlier visit.
std::size_t left_out(Harness& h, const DistinctBy& by) {
  std::vector<Seen> all, distinct;
  auto keep = [&](std::vector<Seen>& into) {
    return [&](const TreeState& next, const TickResult& r, const std::vector<OracleChoice>& c) {
      into.push_back({c, looked_at(by, next, r)});
      return true;
    };
  };
  for_each_successor(h.executor, h.state, nullptr, nullptr, keep(all));
  for_each_distinct_successor(h.executor, h.state, nullptr, nullptr, by, keep(distinct));
  std::size_t next = 0;  // the distinct visits, matched in order
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (next < distinct.size() && same_choices(all[i].choices, distinct[next].choices)) {
      EXPECT_EQ(all[i].looked_at, distinct[next].looked_at);
      ++next;
      continue;
    }
    bool repeated = false;
    for (std::size_t j = 0; j < next && !repeated; ++j)
      repeated = distinct[j].looked_at == all[i].looked_at;
    EXPECT_TRUE(repeated) << "successor " << i << " left out without an earlier equal visit";
  }
  EXPECT_EQ(next, distinct.size()) << "a distinct visit is not in the full enumeration";
  return all.size() - distinct.size();
}

const char* kRetries =
    "<RecoveryNode number_of_retries=\"3\"><Sequence><A name=\"a\"/><A name=\"b\"/></Sequence>"
    "<A name=\"fix\"/></RecoveryNode>";

TEST(DistinctSuccessors, LeaveOutRetriesThatRepeatAnEarlierSuccessor) {
  Harness h(kRetries);
  EXPECT_GT(left_out(h, {}), 0u);
}

TEST(DistinctSuccessors, KeepSuccessorsThatDifferInAnObservedReturn) {
  Harness h(kRetries);
  const std::size_t blind = left_out(h, {});
  const std::size_t observing = left_out(h, {{h.id("a"), h.id("b")}, {}});
  EXPECT_LT(observing, blind);
}

TEST(DistinctSuccessors, KeepSuccessorsThatDifferInWhetherAWatchedNodeReturned) {
  Harness h(kRetries);
  const std::size_t blind = left_out(h, {});
  const std::size_t watching = left_out(h, {{}, {h.id("b")}});
  EXPECT_LT(watching, blind);
}

TEST(DistinctSuccessors, LeaveOutRepeatsFromARunningState) {
  Harness h(
      "<RecoveryNode number_of_retries=\"2\"><Sequence><A name=\"a\"/><RoundRobin><A name=\"r1\"/>"
      "<A name=\"r2\"/></RoundRobin></Sequence><A name=\"fix\"/></RecoveryNode>");
  h.set("a", Status::Success).set("r1", Status::Running);
  EXPECT_EQ(h.tick(), Status::Running);
  EXPECT_GT(left_out(h, {}), 0u);
}

}  // namespace
}  // namespace pdbt::bt::test

// The portfolio's deadline is a hard bound: a leg that ignores its stop request (as a Z3 4.8.12
// query may) is abandoned a grace period after it, its properties `unknown`, never a verdict;
// its thread runs on, on a copy of the model it owns, after the caller has freed its own.
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "mc_fixture.hpp"
#include "pdbt/mc/portfolio.hpp"

namespace pdbt::mc::test {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// An engine that blocks, deaf to its stop request, until the test releases it (or 20 s pass,
// so that a portfolio that waits for it fails the test instead of hanging it). Once released it
// reads its model, which must still be alive, and says how many properties that model has.
class StuckEngines {
 public:
  PortfolioEngine engine() {
    return [state = state_](const McModel& model, const Deadline&, const ProgressSink&) {
      std::unique_lock<std::mutex> lock(state->mutex);
      ++state->running;
      state->changed.notify_all();
      state->changed.wait_for(lock, std::chrono::seconds(20), [&] { return state->released; });
      const std::size_t properties = model.spec().properties->properties.size();
      const bool tree_alive = !model.spec().tree->nodes.empty() && !model.initial_state().empty();
      state->returned_properties.push_back(tree_alive ? properties : 0);
      state->changed.notify_all();
      return McResult{};
    };
  }
  // `engine`, once a stuck engine runs (so that it starts whatever `engine` decides first).
  PortfolioEngine after_one_is_stuck(PortfolioEngine engine) {
    return [state = state_, engine](const McModel& model, const Deadline& deadline,
                                    const ProgressSink& progress) {
      {
        std::unique_lock<std::mutex> lock(state->mutex);
        state->changed.wait_for(lock, std::chrono::seconds(20), [&] { return state->running > 0; });
      }
      return engine(model, deadline, progress);
    };
  }
  // Releases the engines; the properties of the model each saw once released (0: a dead tree).
  std::vector<std::size_t> release_and_wait(std::size_t engines) {
    std::unique_lock<std::mutex> lock(state_->mutex);
    state_->released = true;
    state_->changed.notify_all();
    state_->changed.wait_for(lock, std::chrono::seconds(20),
                             [&] { return state_->returned_properties.size() >= engines; });
    return state_->returned_properties;
  }

 private:
  struct State {
    std::mutex mutex;
    std::condition_variable changed;
    int running = 0;
    bool released = false;
    std::vector<std::size_t> returned_properties;
  };
  std::shared_ptr<State> state_ = std::make_shared<State>();
};

std::unique_ptr<TestMission> small_mission() {
  LeafSpec moves;
  moves.performs = "move";
  return std::make_unique<TestMission>(
      "atoms { a }\nactions { move }\npolicy Gate: a -> F move;\n",
      "<Sequence><X name=\"A\"/></Sequence>", std::map<std::string, LeafSpec>{{"A", moves}},
      std::map<std::string, Dynamics>{{"a", Dynamics::Free}},
      std::vector<bt::PropertySource>{always("never-move-when-a", "!(a & executing(move))"),
                                      reachable("moves", "executing(move)")},
      no_builtins());
}

TEST(PortfolioAbandon, ALegThatIgnoresTheDeadlineIsAbandonedAfterTheGrace) {
  auto m = small_mission();
  ASSERT_TRUE(m->ok);
  StuckEngines stuck;
  PortfolioOptions options;
  options.jobs = 2;
  options.symbolic_after_cpu_seconds = 0;
  options.engines = {{"explicit", stuck.engine()}, {"kind", stuck.engine()}};
  options.deadline = Deadline::after(0.3);
  options.abandon_after_seconds = 0.5;
  auto start = Clock::now();
  McResult r = check_portfolio(*m->model, options);
  EXPECT_LT(seconds_since(start), 0.3 + 0.5 + 1.0);
  ASSERT_EQ(r.properties.size(), 2u);
  for (const auto& p : r.properties) {
    EXPECT_EQ(p.verdict, Verdict::Unknown) << p.name;
    EXPECT_NE(p.message.find("explicit: abandoned: it had not returned 0.5 s after the time limit"),
              std::string::npos)
        << p.message;
    EXPECT_NE(p.message.find("kind: abandoned"), std::string::npos) << p.message;
  }
  EXPECT_TRUE(r.stats.abandoned());
  ASSERT_EQ(r.stats.engines.size(), 2u);
  EXPECT_TRUE(r.stats.engines[0].abandoned);
  EXPECT_TRUE(r.stats.engines[1].abandoned);
  // The caller frees its mission and model; the abandoned engines still read their own.
  m.reset();
  EXPECT_EQ(stuck.release_and_wait(2), (std::vector<std::size_t>{2, 2}));
}

// The explicit engine decides everything; k-induction, asked to stop, does not: the verdicts
// stand (they are the explicit engine's), and the call does not wait for k-induction.
TEST(PortfolioAbandon, ALegThatIgnoresTheStopAfterTheOthersDecidedDoesNotDelayTheVerdicts) {
  auto m = small_mission();
  ASSERT_TRUE(m->ok);
  McResult alone = check_explicit(*m->model);
  StuckEngines stuck;
  PortfolioOptions options;
  options.jobs = 2;
  options.symbolic_after_cpu_seconds = 0;
  options.engines = {
      {"kind", stuck.engine()},
      {"explicit", stuck.after_one_is_stuck(
                       [](const McModel& model, const Deadline& deadline, const ProgressSink&) {
                         ExplicitOptions e;
                         e.deadline = deadline;
                         return check_explicit(model, e);
                       })}};
  options.abandon_after_seconds = 0.5;
  auto start = Clock::now();
  McResult r = check_portfolio(*m->model, options);
  EXPECT_LT(seconds_since(start), 0.5 + 1.0);
  ASSERT_EQ(r.properties.size(), alone.properties.size());
  for (std::size_t i = 0; i < r.properties.size(); ++i) {
    EXPECT_EQ(r.properties[i].verdict, alone.properties[i].verdict) << r.properties[i].name;
    EXPECT_EQ(r.properties[i].engine, "explicit");
  }
  ASSERT_EQ(r.stats.engines.size(), 2u);
  EXPECT_FALSE(r.stats.engines[0].abandoned);
  EXPECT_TRUE(r.stats.engines[1].abandoned);
  EXPECT_TRUE(r.stats.engines[1].stopped);
  m.reset();
  EXPECT_EQ(stuck.release_and_wait(1), (std::vector<std::size_t>{2}));
}

// A leg that returns within the grace is waited for, never abandoned.
TEST(PortfolioAbandon, ALegThatStopsWithinTheGraceIsNotAbandoned) {
  auto m = small_mission();
  ASSERT_TRUE(m->ok);
  PortfolioOptions options;
  options.jobs = 2;
  options.symbolic_after_cpu_seconds = 0;
  options.deadline = Deadline::after(0.1);
  options.engines = {
      {"explicit", [](const McModel&, const Deadline& deadline, const ProgressSink&) {
         while (!deadline.passed()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
         return McResult{};
       }}};
  McResult r = check_portfolio(*m->model, options);
  EXPECT_FALSE(r.stats.abandoned());
}

// `--engine kind` alone has the same bound: deaf to the deadline, it is abandoned.
TEST(EngineAlone, AnEngineThatIgnoresTheDeadlineIsAbandonedAfterTheGrace) {
  auto m = small_mission();
  ASSERT_TRUE(m->ok);
  StuckEngines stuck;
  auto start = Clock::now();
  McResult r = check_alone(*m->model, "kind", stuck.engine(), Deadline::after(0.3), {}, 0.5);
  EXPECT_LT(seconds_since(start), 0.3 + 0.5 + 1.0);
  ASSERT_EQ(r.properties.size(), 2u);
  for (const auto& p : r.properties) {
    EXPECT_EQ(p.verdict, Verdict::Unknown) << p.name;
    EXPECT_EQ(p.message, "kind: abandoned: it had not returned 0.5 s after the time limit");
  }
  EXPECT_EQ(r.stats.engine, "kind");
  EXPECT_TRUE(r.stats.abandoned());
  m.reset();
  EXPECT_EQ(stuck.release_and_wait(1), (std::vector<std::size_t>{2}));
}

// An engine that returns gives its result as it is, without an engines list.
TEST(EngineAlone, AnEngineThatReturnsGivesItsResultUnchanged) {
  auto m = small_mission();
  ASSERT_TRUE(m->ok);
  McResult alone = check_explicit(*m->model);
  McResult r = check_alone(
      *m->model, "explicit",
      [](const McModel& model, const Deadline&, const ProgressSink&) {
        return check_explicit(model);
      },
      Deadline::after(10));
  ASSERT_EQ(r.properties.size(), alone.properties.size());
  for (std::size_t i = 0; i < r.properties.size(); ++i) {
    EXPECT_EQ(r.properties[i].verdict, alone.properties[i].verdict);
    EXPECT_EQ(r.properties[i].message, alone.properties[i].message);
  }
  EXPECT_TRUE(r.stats.engines.empty());
}

}  // namespace
}  // namespace pdbt::mc::test

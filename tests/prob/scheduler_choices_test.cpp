// The scheduler's choices per state count only the questions a tick can ask: a Fallback of
// nine unquantified leaves asks leaf k only after leaves 1..k-1 failed, so a state offers 19
// answer sequences, not the 3^9 combinations of every leaf's answers.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "pdbt/prob/check.hpp"
#include "pdbt/prob/diagnostic_codes.hpp"

namespace pdbt::prob {
namespace {

namespace fs = std::filesystem;

struct FallbackMission {
  fs::path dir = fs::temp_directory_path() / ("pdbt_prob_choices_" + std::to_string(::getpid()));
  explicit FallbackMission(int leaves) {
    fs::create_directories(dir);
    std::ofstream(dir / "p.policy") << "atoms { a }\nactions { go }\npolicy Go: a -> O go;\n";
    std::string children;
    for (int i = 1; i <= leaves; ++i) children += "<Work name=\"w" + std::to_string(i) + "\"/>";
    std::ofstream(dir / "t.xml") << "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><Fallback>" +
                                        children + "</Fallback></BehaviorTree></root>";
    std::ofstream(dir / "m.json") << R"({ "policies": "p.policy", "tree": "t.xml",
  "probabilities": { "atoms": { "a": 0.5 } },
  "properties": [
    { "name": "a-within-3", "probability": "a", "reach": true, "within": 3 },
    { "name": "done", "probability": "status(root) == SUCCESS", "reach": true } ] })";
  }
  ~FallbackMission() { fs::remove_all(dir); }
};

TEST(BuildChain, SchedulerChoicesCountOnlyTheQuestionsATickAsks) {
  const FallbackMission m(9);
  auto loaded = bt::load_mission((m.dir / "m.json").string());
  ASSERT_TRUE(loaded.ok());
  const auto r = check_probabilistic(*loaded.value);
  for (const auto& d : r.diagnostics) ADD_FAILURE() << logic::format(d);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.value->mdp);
  // Per state: each leaf k answers RUNNING or SUCCESS after k - 1 failures, or all fail.
  EXPECT_LE(r.value->choices, r.value->states * 19);
  const auto& p = r.value->properties;
  ASSERT_EQ(p.size(), 2u);
  // a is drawn with 1/2 per tick; the scheduler may end the run at tick 1 (a leaf succeeds,
  // or all fail) or keep it running for three ticks.
  EXPECT_NEAR(p[0].answer.min, 0.5, 1e-12);
  EXPECT_NEAR(p[0].answer.max, 0.875, 1e-12);
  EXPECT_NEAR(p[1].answer.min, 0, 1e-12);  // every leaf may keep running, or all fail
  EXPECT_NEAR(p[1].answer.max, 1, 1e-12);
}

TEST(BuildChain, MoreSchedulerChoicesThanTheCapIsALimitNotAVerdict) {
  const FallbackMission m(9);
  auto loaded = bt::load_mission((m.dir / "m.json").string());
  ASSERT_TRUE(loaded.ok());
  ProbOptions options;
  options.build.max_choices = 18;
  const auto r = check_probabilistic(*loaded.value, options);
  ASSERT_FALSE(r.ok());
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics.back().code, codes::kLimit);
  EXPECT_NE(r.diagnostics.back().message.find("more than 18 choices"), std::string::npos);
}

}  // namespace
}  // namespace pdbt::prob

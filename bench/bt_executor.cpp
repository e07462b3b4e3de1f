// Executor throughput: node returns ("node ticks") per second on one core, on the house-search
// tree and on the largest Nav2 tree of the corpus. Leaves answer from a xorshift stream (RUNNING
// or SUCCESS or FAILURE as their binding allows); a finished tree is restarted. Table in
// bench/README.md. Target: >= 5 M node ticks/s.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <filesystem>

#include "pdbt/bt/executor.hpp"
#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/xml.hpp"

namespace {

using namespace pdbt::bt;

const std::filesystem::path kRepo = std::filesystem::path(__FILE__).parent_path().parent_path();

class XorshiftOracle final : public Oracle {
 public:
  Status leaf_outcome(int, StatusMask allowed) override {
    for (;;) {
      state_ ^= state_ << 13;
      state_ ^= state_ >> 7;
      state_ ^= state_ << 17;
      // Mostly RUNNING/SUCCESS so that runs get deep into the tree.
      unsigned r = static_cast<unsigned>(state_ % 8);
      Status s = r < 3 ? Status::Running : r < 7 ? Status::Success : Status::Failure;
      if (contains(allowed, s)) return s;
    }
  }
  bool gate_open(int) override { return (state_ >> 11) & 1; }

 private:
  std::uint64_t state_ = 0x9E3779B97F4A7C15ull;
};

void run(benchmark::State& bench, const Tree& tree, int actions,
         const pdbt::logic::Valuation& facts,
         const std::vector<pdbt::logic::ActionStatus>& statuses) {
  Executor executor(tree, actions);
  TreeState state = initial_state(tree);
  XorshiftOracle oracle;
  TickInput input{&facts, &statuses, &oracle};
  TickResult result;
  std::int64_t returns = 0;
  for (auto _ : bench) {
    executor.tick(state, input, result);
    returns += static_cast<std::int64_t>(result.events.size());
    if (is_completed(result.root)) executor.halt_all(state);
  }
  bench.counters["node_ticks/s"] =
      benchmark::Counter(static_cast<double>(returns), benchmark::Counter::kIsRate);
  bench.counters["nodes/tick"] =
      static_cast<double>(returns) / static_cast<double>(bench.iterations());
}

void HouseSearch(benchmark::State& bench) {
  auto mission = load_mission((kRepo / "specs/house_search/mission.json").string());
  if (!mission.ok()) return bench.SkipWithError("house search mission does not load");
  const auto& m = *mission.value;
  pdbt::logic::Valuation facts(m.policies.atoms.size(), false);
  std::vector<pdbt::logic::ActionStatus> statuses(m.policies.actions.size(),
                                                  pdbt::logic::ActionStatus::Permitted);
  run(bench, m.tree, static_cast<int>(m.policies.actions.size()), facts, statuses);
}

void Nav2RouteGraph(benchmark::State& bench) {
  std::string path =
      (kRepo.parent_path() / "shared/corpus/nav2/navigate_on_route_graph_w_recovery.xml").string();
  if (!std::filesystem::exists(path)) return bench.SkipWithError("no corpus");
  auto doc = load_xml_file(path);
  auto tree = build_tree(*doc.value);
  if (!tree.ok()) return bench.SkipWithError("tree does not build");
  run(bench, *tree.value, 0, {}, {});
}

BENCHMARK(HouseSearch);
BENCHMARK(Nav2RouteGraph);

}  // namespace

BENCHMARK_MAIN();

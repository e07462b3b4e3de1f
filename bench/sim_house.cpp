// Simulation benchmarks (bench/README.md, "Simulation"): one house-search run (target >= 2000x
// real time) and a 1000-run campaign on 2 threads (target < 60 s), with peak memory; the
// conformance check of a recorded run and the replay of the house counterexample.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <filesystem>

#include "pdbt/mc/conformance.hpp"
#include "pdbt/sim/campaign.hpp"
#include "pdbt/sim/replay.hpp"
#include "pdbt/sim/sim_mission.hpp"

namespace {

const std::filesystem::path kRepo = std::filesystem::path(__FILE__).parent_path().parent_path();

const pdbt::sim::SimMission& house() {
  static std::unique_ptr<pdbt::sim::SimMission> mission = [] {
    auto r = pdbt::sim::load_sim_mission((kRepo / "specs/house_search/mission.json").string());
    if (!r.ok()) std::abort();
    return std::move(*r.value);
  }();
  return *mission;
}

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

// One run; `spawn` false is the hazard-free search of all 11 rooms.
void BM_HouseSearchRun(benchmark::State& state) {
  const auto& m = house();
  double simulated = 0;
  for (auto _ : state) {
    auto config = m.config(static_cast<std::uint64_t>(state.range(1)));
    config.spawn = state.range(0) != 0;
    pdbt::sim::Simulation sim(m.model(), config);
    auto r = sim.run();
    simulated += r.summary.time_s;
    benchmark::DoNotOptimize(r.summary.distance_m);
  }
  state.counters["sim_s_per_run"] = simulated / static_cast<double>(state.iterations());
  state.counters["realtime_x"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["peak_rss_MB"] = peak_rss_mb();
}
BENCHMARK(BM_HouseSearchRun)->Args({0, 1})->Args({1, 7})->Unit(benchmark::kMillisecond);

void BM_Campaign(benchmark::State& state) {
  const auto& m = house();
  int violations = 0;
  for (auto _ : state) {
    pdbt::sim::CampaignOptions options;
    options.runs = static_cast<int>(state.range(0));
    options.jobs = static_cast<int>(state.range(1));
    auto c = pdbt::sim::run_campaign(m, "house", options);
    for (const auto& r : c.runs) violations += !r.violated.empty();
  }
  state.counters["runs"] = static_cast<double>(state.range(0));
  state.counters["violating_runs"] = violations / static_cast<double>(state.iterations());
  state.counters["peak_rss_MB"] = peak_rss_mb();
}
BENCHMARK(BM_Campaign)->Args({1000, 2})->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

// The conformance check (checker/conformance.hpp) of seed 1's recorded run, alone.
void BM_ConformanceOfARun(benchmark::State& state) {
  const auto& m = house();
  pdbt::sim::Simulation sim(m.model(), m.config(1));
  const pdbt::sim::SimResult run = sim.run();
  for (auto _ : state) {
    auto r = pdbt::mc::check_conformance(m.loaded, run.trace);
    if (!r.conforms()) state.SkipWithError("the run does not conform");
    benchmark::DoNotOptimize(r.ticks_checked);
  }
  auto ticks = static_cast<double>(run.trace.ticks.size());
  state.counters["ticks"] = ticks;
  state.counters["ticks_per_s"] = benchmark::Counter(
      ticks * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ConformanceOfARun)->Unit(benchmark::kMillisecond);

// The replay of the pinned house counterexample (tests/sim/data), loading included.
void BM_ReplayCounterexample(benchmark::State& state) {
  const auto& m = house();
  std::string trace = (kRepo / "tests/sim/data/house_report_dangerous_object_cex.json").string();
  for (auto _ : state) {
    auto t = pdbt::sim::load_replay_trace(m, trace);
    if (!t.ok()) return state.SkipWithError("cannot load the trace");
    auto r = pdbt::sim::replay(m, *t.value);
    if (!r.ok() || !r.value->reproduced) return state.SkipWithError("not reproduced");
  }
}
BENCHMARK(BM_ReplayCounterexample)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

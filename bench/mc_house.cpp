// bench_mc_house [MISSION.json] [--product] [--max-states N] [--depth N]: the explicit engine
// on a mission (default: the bundled house search), one line per search pass and a total:
// states, transitions, executor ticks, depth, seconds, states/s, bytes/state, and per property
// its verdict and trace length. `--product` checks all properties in one search over the product
// of all monitors (the engine before the passes), for comparison. See bench/README.md.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "pdbt/bt/mission.hpp"
#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/mc/explicit.hpp"

namespace {
std::string default_mission() {
  std::string here = __FILE__;  // bench/mc_house.cpp
  return here.substr(0, here.rfind('/')) + "/../specs/house_search/mission.json";
}
}  // namespace

int main(int argc, char** argv) {
  std::string mission_file = default_mission();
  pdbt::mc::ExplicitOptions options;
  options.max_states = 20'000'000;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--product") {
      options.split_passes = false;
    } else if (a == "--max-states" && i + 1 < argc) {
      options.max_states = std::strtoull(argv[++i], nullptr, 10);
    } else if (a == "--depth" && i + 1 < argc) {
      options.max_depth = std::atoi(argv[++i]);
    } else {
      mission_file = a;
    }
  }
  auto loaded = pdbt::bt::load_mission(mission_file);
  for (const auto& d : loaded.diagnostics)
    std::fprintf(stderr, "%s\n", pdbt::logic::format(d).c_str());
  if (!loaded.ok()) return 2;
  const pdbt::bt::LoadedMission& mission = *loaded.value;
  auto properties = pdbt::bt::compile_properties(
      mission.mission.properties, mission.property_scope(), mission.mission.builtins);
  if (!properties.ok()) return 2;
  auto model = pdbt::mc::McModel::create(pdbt::mc::spec_of(mission, *properties.value));
  if (!model.ok()) return 2;
  pdbt::mc::McResult r = pdbt::mc::check_explicit(**model.value, options);

  std::printf(
      "| pass | states | transitions | executor ticks | depth | complete | s | states/s | "
      "bytes/state |\n|---|---|---|---|---|---|---|---|---|\n");
  auto row = [](const std::string& name, std::uint64_t states, std::uint64_t transitions,
                std::uint64_t ticks, int depth, bool complete, double s, double bytes) {
    std::printf("| %s | %llu | %llu | %llu | %d | %s | %.2f | %.0f | %.1f |\n", name.c_str(),
                static_cast<unsigned long long>(states),
                static_cast<unsigned long long>(transitions),
                static_cast<unsigned long long>(ticks), depth, complete ? "yes" : "no", s,
                s > 0 ? double(states) / s : 0, bytes);
    std::fflush(stdout);
  };
  for (const auto& p : r.stats.passes) {
    std::string names;
    for (const auto& n : p.properties) names += (names.empty() ? "" : ", ") + n;
    if (p.properties.size() > 3)
      names = std::to_string(p.properties.size()) +
              (r.stats.passes.size() > 1 ? " always/reachable" : " properties (product)");
    row(names, p.states, p.transitions, p.executor_ticks, p.depth, p.complete, p.seconds,
        p.bytes_per_state);
  }
  const auto& s = r.stats;
  row("total", s.states, s.transitions, s.executor_ticks, s.depth, s.complete, s.seconds,
      s.bytes_per_state);
  std::printf("\n| property | verdict | ticks | note |\n|---|---|---|---|\n");
  for (const auto& p : r.properties) {
    std::printf("| %s | %s%s | %s | %s |\n", p.name.c_str(), pdbt::mc::to_string(p.verdict),
                p.bound ? (" up to " + std::to_string(*p.bound)).c_str() : "",
                p.trace ? std::to_string(p.trace->steps.size()).c_str() : "-", p.message.c_str());
  }
  if (!s.stop_reason.empty()) std::printf("\nstopped: %s\n", s.stop_reason.c_str());
  return 0;
}

// BMC and k-induction time per depth (bench/README.md, "BMC and k-induction"): verifies a
// mission with `verify_symbolic` at growing depths and prints one table row per run, with the
// explicit engine as the reference. Usage: bench_symbolic_depth [MISSION.json] [DEPTH...]
// (default: the house search, depths 1 2 4 8 12 16).
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "pdbt/bt/mission.hpp"
#include "pdbt/mc/explicit.hpp"
#include "pdbt/mc/symbolic.hpp"

namespace {

std::string default_mission() {
  std::string here = __FILE__;
  return here.substr(0, here.rfind('/')) + "/../specs/house_search/mission.json";
}

void row(const char* engine, int depth, const pdbt::mc::McResult& r) {
  int holds = 0, violated = 0, unknown = 0, bounded = 0, proved = 0;
  for (const auto& p : r.properties) {
    holds += p.verdict == pdbt::mc::Verdict::Holds;
    violated += p.verdict == pdbt::mc::Verdict::Violated;
    unknown += p.verdict == pdbt::mc::Verdict::Unknown;
    bounded += p.bound.has_value();
    proved += p.k > 0 || (p.verdict != pdbt::mc::Verdict::Unknown && !p.bound);
  }
  std::printf("| %-8s | %5d | %9.3f | %5d | %8d | %7d | %7d | %6d | %s |\n", engine, depth,
              r.stats.seconds, holds, violated, unknown, bounded, proved,
              r.stats.complete ? "yes" : "no");
}

}  // namespace

int main(int argc, char** argv) {
  std::string path = argc > 1 ? argv[1] : default_mission();
  std::vector<int> depths;
  for (int i = 2; i < argc; ++i) depths.push_back(std::atoi(argv[i]));
  if (depths.empty()) depths = {1, 2, 4, 8, 12, 16};
  auto mission = pdbt::bt::load_mission(path);
  if (!mission.ok()) {
    for (const auto& d : mission.diagnostics)
      std::fprintf(stderr, "%s\n", pdbt::logic::format(d).c_str());
    return 2;
  }
  auto properties = pdbt::bt::compile_properties(mission.value->mission.properties,
                                                 mission.value->property_scope(),
                                                 mission.value->mission.builtins);
  if (!properties.ok()) return 2;
  auto spec = pdbt::mc::spec_of(*mission.value, *properties.value);
  auto model = pdbt::mc::McModel::create(spec);
  if (!model.ok()) return 2;
  std::printf("%s: %zu nodes, %zu properties\n\n", path.c_str(), mission.value->tree.nodes.size(),
              properties.value->properties.size());
  std::printf(
      "| engine   | depth | seconds   | holds | violated | unknown | bounded | proved | complete "
      "|\n");
  std::printf(
      "|----------|------:|----------:|------:|---------:|--------:|--------:|-------:|----------|"
      "\n");
  auto explicit_result = pdbt::mc::check_explicit(**model.value);
  row("explicit", explicit_result.stats.depth, explicit_result);
  for (auto engine : {pdbt::mc::SymbolicEngine::Bmc, pdbt::mc::SymbolicEngine::Kind}) {
    for (int depth : depths) {
      pdbt::mc::SymbolicOptions options;
      options.engine = engine;
      options.depth = depth;
      options.timeout_ms = 300000;
      row(pdbt::mc::to_string(engine), depth, pdbt::mc::verify_symbolic(**model.value, options));
      std::fflush(stdout);
    }
  }
  return 0;
}

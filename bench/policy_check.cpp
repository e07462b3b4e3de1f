// Benchmark of `pdbt check`'s engine on generated sets (policy_generator.hpp):
//   bench_policy_check POLICIES ATOMS [--numeric FRACTION] [--write FILE]
// prints one Markdown table row: size, time of the whole check (conflicts + witnesses +
// findings), peak RSS of the process, Z3 queries, and what was found. One size per process so
// that peak RSS means that size (bench/policy_bench.sh runs the table).
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "pdbt/logic/policy_writer.hpp"
#include "pdbt/policy/checker.hpp"
#include "policy_generator.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s POLICIES ATOMS [--numeric FRACTION] [--write FILE]\n", argv[0]);
    return 2;
  }
  pdbt::bench::PolicyBenchShape shape;
  shape.policies = std::atoi(argv[1]);
  shape.atoms = std::atoi(argv[2]);
  const char* write = nullptr;
  for (int i = 3; i + 1 < argc; i += 2) {
    if (std::string(argv[i]) == "--numeric") shape.numeric = std::atof(argv[i + 1]);
    if (std::string(argv[i]) == "--write") write = argv[i + 1];
  }
  pdbt::logic::PolicySet set = pdbt::bench::generate_policy_set(shape);
  if (write) std::ofstream(write) << pdbt::logic::write_policy_text(set, {});
  pdbt::policy::CheckOptions options;
  options.findings = std::getenv("PDBT_BENCH_NO_FINDINGS") == nullptr;
  pdbt::policy::CheckResult r = pdbt::policy::check(set, options);
  if (r.internal_error) {
    std::fprintf(stderr, "%s\n", r.internal_error->c_str());
    return 4;
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::size_t unresolved = r.unresolved_count();
  std::printf("| %d | %d | %.2f s | %.0f MiB | %llu | %zu | %zu | %zu | %s |\n", shape.policies,
              shape.atoms, r.stats.seconds, static_cast<double>(usage.ru_maxrss) / 1024.0,
              static_cast<unsigned long long>(r.stats.queries), unresolved,
              r.conflicts.size() - unresolved, r.findings.size(),
              pdbt::policy::to_string(r.status));
  return 0;
}

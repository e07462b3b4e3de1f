// Benchmark of `pdbt diff`'s engine: OLD is a generated set (policy_generator.hpp), NEW the same
// set with a fraction of its policies edited (a condition narrowed or changed, a literal's
// polarity flipped, a level changed, a policy removed, one added):
//   bench_diff_policies POLICIES ATOMS PERMILLE_EDITED [--write OLD.policy NEW.policy]
//                       [--json DIFF.json]
// prints one Markdown table row: size, edits, time of the whole diff (all regions, minimised and
// re-checked), peak RSS, Z3 queries, differences found, status. bench/diff_bench.sh runs the
// table and the same diff through the CLI.
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <set>
#include <string>

#include "pdbt/logic/policy_writer.hpp"
#include "pdbt/policy/diff.hpp"
#include "policy_generator.hpp"

namespace {

using pdbt::logic::Expr;

// Edits `count` distinct policies of `set`, cycling through five kinds of edit.
pdbt::logic::PolicySet edit(pdbt::logic::PolicySet set, int count, unsigned seed) {
  std::mt19937 rng(seed);
  auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const int n = static_cast<int>(set.policies.size());
  const int atoms = static_cast<int>(set.atoms.size());
  std::set<int> chosen;
  while (static_cast<int>(chosen.size()) < std::min(count, n)) chosen.insert(uniform(0, n - 1));
  std::vector<int> removed;
  int kind = 0;
  for (int p : chosen) {
    auto& policy = set.policies[static_cast<std::size_t>(p)];
    Expr extra = Expr::atom(uniform(atoms / 10, atoms - 1));
    // Conditions are `zone & literal [& literal]`: edits keep the zone, as a real edit of one
    // policy keeps what it is about.
    const auto& parts = policy.condition.children();
    switch (kind++ % 5) {
      case 0:  // narrowed: one more literal
        policy.condition = Expr::conjunction({policy.condition, extra});
        break;
      case 1:  // changed: the last literal replaced by another sensor
        if (policy.condition.op() == pdbt::logic::Op::And && parts.size() >= 2) {
          pdbt::logic::ExprList kept(parts.begin(), parts.end() - 1);
          kept.push_back(extra);
          policy.condition = Expr::conjunction(kept);
        }
        break;
      case 2:
        policy.head[0].positive = !policy.head[0].positive;
        break;
      case 3:
        policy.level = (policy.level + 1) % static_cast<int>(set.levels.size());
        break;
      default:
        removed.push_back(p);
        break;
    }
  }
  for (auto it = removed.rbegin(); it != removed.rend(); ++it)
    set.policies.erase(set.policies.begin() + *it);
  for (std::size_t i = 0; i < removed.size(); ++i) {  // as many added as removed
    pdbt::logic::Policy added = set.policies[static_cast<std::size_t>(uniform(0, n / 2))];
    added.name = "added" + std::to_string(i);
    added.condition =
        Expr::conjunction({added.condition, Expr::atom(uniform(atoms / 10, atoms - 1))});
    added.head[0].action = uniform(0, static_cast<int>(set.actions.size()) - 1);
    set.policies.push_back(added);
  }
  return set;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr,
                 "usage: %s POLICIES ATOMS PERMILLE_EDITED [--write OLD NEW] [--json FILE]\n",
                 argv[0]);
    return 2;
  }
  pdbt::bench::PolicyBenchShape shape;
  shape.policies = std::atoi(argv[1]);
  shape.atoms = std::atoi(argv[2]);
  const int edits = shape.policies * std::atoi(argv[3]) / 1000;
  pdbt::logic::PolicySet old_set = pdbt::bench::generate_policy_set(shape);
  pdbt::logic::PolicySet new_set = edit(old_set, edits, 7);
  const char* json_file = nullptr;  // the diff's JSON, for comparing engine versions
  for (int i = 4; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--write" && i + 2 < argc) {
      std::ofstream(argv[i + 1]) << pdbt::logic::write_policy_text(old_set);
      std::ofstream(argv[i + 2]) << pdbt::logic::write_policy_text(new_set);
      i += 2;
    } else if (arg == "--json" && i + 1 < argc) {
      json_file = argv[++i];
    }
  }
  pdbt::policy::DiffResult r = pdbt::policy::diff(old_set, new_set);
  if (json_file) std::ofstream(json_file) << pdbt::policy::diff_json(r);
  if (r.internal_error) {
    std::fprintf(stderr, "%s\n", r.internal_error->c_str());
    return 4;
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("| %d | %d | %d | %.2f s | %.0f MiB | %llu | %zu | %s%s |\n", shape.policies,
              shape.atoms, edits, r.seconds, static_cast<double>(usage.ru_maxrss) / 1024.0,
              static_cast<unsigned long long>(r.queries), r.differences.size(),
              pdbt::policy::to_string(r.status), r.complete ? "" : " (incomplete)");
  return 0;
}

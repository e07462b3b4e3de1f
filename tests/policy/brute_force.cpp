#include "brute_force.hpp"

#include <string>

namespace pdbt::reference {

namespace {
using policy::Finding;

bool literal_clash(const logic::PolicySet& set, const logic::Evaluation& e, int p, int i, int q,
                   int j, bool same_level) {
  const auto& pp = set.policies[static_cast<std::size_t>(p)];
  const auto& pq = set.policies[static_cast<std::size_t>(q)];
  if (!logic::clashes(set, pp.head[static_cast<std::size_t>(i)],
                      pq.head[static_cast<std::size_t>(j)])) {
    return false;
  }
  if (!e.fired[static_cast<std::size_t>(p)] || !e.fired[static_cast<std::size_t>(q)]) return false;
  if (!same_level) return pp.level != pq.level;
  return pp.level == pq.level &&
         !e.defeated[static_cast<std::size_t>(p)][static_cast<std::size_t>(i)] &&
         !e.defeated[static_cast<std::size_t>(q)][static_cast<std::size_t>(j)];
}

void collect_pairs(const logic::PolicySet& set, const logic::Evaluation& e, BruteForce& bf) {
  const int n = static_cast<int>(set.policies.size());
  for (int p = 0; p < n; ++p) {
    for (int i = 0; i < static_cast<int>(set.policies[static_cast<std::size_t>(p)].head.size());
         ++i) {
      for (int q = p; q < n; ++q) {
        for (int j = q == p ? i + 1 : 0;
             j < static_cast<int>(set.policies[static_cast<std::size_t>(q)].head.size()); ++j) {
          if (literal_clash(set, e, p, i, q, j, true)) bf.unresolved.insert({p, i, q, j});
          if (literal_clash(set, e, p, i, q, j, false)) bf.overrides.insert({p, i, q, j});
        }
      }
    }
  }
}

void collect_findings(const logic::PolicySet& set, BruteForce& bf) {
  for (std::size_t p = 0; p < set.policies.size(); ++p) {
    bool fires = false, escapes = false;
    for (const auto& e : bf.evaluations) {
      if (!e.fired[p]) continue;
      fires = true;
      for (bool d : e.defeated[p]) escapes = escapes || !d;
    }
    if (!fires) {
      bf.findings.insert({static_cast<int>(p), Finding::Kind::Vacuous});
      continue;
    }
    if (!escapes) bf.findings.insert({static_cast<int>(p), Finding::Kind::Shadowed});
    logic::PolicySet without = set;
    without.policies.erase(without.policies.begin() + static_cast<std::ptrdiff_t>(p));
    logic::Evaluator ev(without);
    bool same = true;
    for (std::size_t s = 0; same && s < bf.situations.size(); ++s) {
      same = ev.evaluate(bf.situations[s]).status == bf.evaluations[s].status;
    }
    if (same) bf.findings.insert({static_cast<int>(p), Finding::Kind::Redundant});
  }
}
}  // namespace

BruteForce brute_force(const logic::PolicySet& set) {
  BruteForce bf;
  logic::Evaluator ev(set);
  const std::size_t n = set.atoms.size();
  for (std::uint64_t bits = 0; bits < (std::uint64_t{1} << n); ++bits) {
    logic::Valuation v(n);
    for (std::size_t a = 0; a < n; ++a) v[a] = (bits >> a) & 1u;
    if (!ev.is_situation(v)) continue;
    bf.evaluations.push_back(ev.evaluate(v));
    bf.situations.push_back(std::move(v));
    collect_pairs(set, bf.evaluations.back(), bf);
  }
  collect_findings(set, bf);
  return bf;
}

BruteForce brute_force_over(const logic::PolicySet& set,
                            const std::vector<logic::Valuation>& situations) {
  BruteForce bf;
  logic::Evaluator ev(set);
  std::set<logic::Valuation> seen;
  for (const auto& v : situations) {
    if (!seen.insert(v).second) continue;
    bf.evaluations.push_back(ev.evaluate(v));
    bf.situations.push_back(v);
    collect_pairs(set, bf.evaluations.back(), bf);
  }
  collect_findings(set, bf);
  return bf;
}

bool clash_holds(const logic::PolicySet& set, const policy::Conflict& c,
                 const logic::Evaluation& e) {
  return literal_clash(set, e, c.first_policy, c.first_literal, c.second_policy, c.second_literal,
                       !c.overridden);
}

std::string witness_problem(const logic::PolicySet& set, const BruteForce& bf,
                            const policy::Conflict& c) {
  auto extends = [](const logic::Valuation& v, const std::vector<policy::WitnessLiteral>& w,
                    std::size_t skip) {
    for (std::size_t k = 0; k < w.size(); ++k) {
      if (k != skip && v[static_cast<std::size_t>(w[k].atom)] != w[k].value) return false;
    }
    return true;
  };
  const std::size_t none = c.witness.size();
  bool some = false;
  for (std::size_t s = 0; s < bf.situations.size(); ++s) {
    if (!extends(bf.situations[s], c.witness, none)) continue;
    some = true;
    if (!clash_holds(set, c, bf.evaluations[s]))
      return "a situation extending the witness lacks the clash";
  }
  if (!some) return "no situation extends the witness";
  for (std::size_t k = 0; k < c.witness.size(); ++k) {
    bool escapes = false;
    for (std::size_t s = 0; !escapes && s < bf.situations.size(); ++s) {
      escapes = extends(bf.situations[s], c.witness, k) && !clash_holds(set, c, bf.evaluations[s]);
    }
    if (!escapes) return "witness literal " + std::to_string(k) + " can be dropped";
  }
  return {};
}

}  // namespace pdbt::reference

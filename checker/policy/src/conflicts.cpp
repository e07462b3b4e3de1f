// Unresolved conflicts and overrides. Candidates are indexed by literal group (action, kind,
// level): only groups whose literals can clash are ever asked about, first with one query per
// pair of groups ("can any literal of A meet any literal of B?"), and only when that is
// satisfiable literal by literal, so the work grows with the clashing pairs.
#include <algorithm>
#include <map>
#include <set>

#include "compatibility.hpp"
#include "run.hpp"

namespace pdbt::policy::detail {

namespace {
using K = LiteralKind;

struct LiteralRef {
  int policy = 0;
  int literal = 0;
  friend auto operator<=>(const LiteralRef&, const LiteralRef&) = default;
};

// Two literal groups that clash: same level -> unresolved candidates, else override candidates.
struct GroupPair {
  int action_a;
  K kind_a;
  int level_a;
  int action_b;
  K kind_b;
  int level_b;
};

struct Found {
  LiteralRef a, b;
  std::vector<AtomValue> start;          // the model restricted to the clash's support
  std::vector<bool> example;             // the model as a full situation
  std::vector<logic::Rational> numbers;  // the model's numbers
};

std::vector<LiteralRef> literals_of(const Run& run, int action, K kind, int level) {
  std::vector<LiteralRef> out;
  for (int p : run.encoding.group(action, kind, level)) {
    const auto& head = run.set.policies[static_cast<std::size_t>(p)].head;
    for (std::size_t i = 0; i < head.size(); ++i) {
      if (head[i].action == action && kind_of(head[i]) == kind)
        out.push_back({p, static_cast<int>(i)});
    }
  }
  return out;
}

std::vector<GroupPair> candidate_group_pairs(const Run& run) {
  std::vector<GroupPair> out;
  const int levels = static_cast<int>(run.set.levels.size());
  auto add_all_levels = [&](int x, K ka, int y, K kb) {
    for (int la = 0; la < levels; ++la) {
      if (run.encoding.group(x, ka, la).empty()) continue;
      for (int lb = 0; lb < levels; ++lb) {
        if (!run.encoding.group(y, kb, lb).empty()) out.push_back({x, ka, la, y, kb, lb});
      }
    }
  };
  for (int x = 0; x < static_cast<int>(run.set.actions.size()); ++x) {
    add_all_levels(x, K::ObligedDo, x, K::ObligedNot);
    add_all_levels(x, K::ObligedDo, x, K::PermittedNot);
    add_all_levels(x, K::ObligedNot, x, K::PermittedDo);
    for (int y : run.encoding.exclusive_partners(x)) {
      if (y > x) add_all_levels(x, K::ObligedDo, y, K::ObligedDo);
    }
  }
  return out;
}

// Restricts terms to what can fire with the focus of `compat` (every clash term here assumes its
// policies fire), counting what it leaves out.
PolicyScope cone(Compatibility& compat, int* excluded = nullptr) {
  return {-1, [&compat, excluded](int q) {
            bool ok = compat.may_fire(q);
            if (!ok && excluded) ++*excluded;
            return ok;
          }};
}

// The clash of two literals as a term: both undefeated (same level) or both fired (override).
Term clash_term(Run& run, LiteralRef a, LiteralRef b, bool same_level,
                const PolicyScope& scope = {}) {
  Encoding& e = run.encoding;
  if (same_level)
    return run.solver.all_of(
        {e.undefeated(a.policy, a.literal, scope), e.undefeated(b.policy, b.literal, scope)});
  return run.solver.all_of({e.fires(a.policy), e.fires(b.policy)});
}

// All pairs (a, b) of A x B that meet in some situation, each with a model where they do. Only
// pairs whose conditions can hold together (compatibility.hpp) are asked about, and each query
// mentions only the defeaters that can fire with a.
std::vector<Found> enumerate_pairs(Run& run, Compatibility& compat, const GroupPair& g) {
  Encoding& e = run.encoding;
  Solver& s = run.solver;
  const bool same = g.level_a == g.level_b;
  std::vector<Found> found;
  std::vector<LiteralRef> as = literals_of(run, g.action_a, g.kind_a, g.level_a);
  std::vector<LiteralRef> bs = literals_of(run, g.action_b, g.kind_b, g.level_b);
  bool swapped = as.size() > bs.size();  // iterate over the smaller side
  if (swapped) std::swap(as, bs);
  std::set<std::pair<LiteralRef, LiteralRef>> seen;
  // Which literals hold in the model, evaluated concretely on the model's situation.
  auto harvest = [&] {
    std::vector<bool> example = run.model_situation();
    auto atom = [&](int x) { return example[static_cast<std::size_t>(x)]; };
    auto fires = [&](int q) {
      return evaluate(run.set.policies[static_cast<std::size_t>(q)].condition, atom);
    };
    auto holds = [&](LiteralRef r) {
      return fires(r.policy) && (!same || !e.defeater_in(r.policy, r.literal, fires));
    };
    std::vector<LiteralRef> live_a, live_b;
    for (auto r : as) {
      if (holds(r)) live_a.push_back(r);
    }
    for (auto r : bs) {
      if (holds(r)) live_b.push_back(r);
    }
    for (auto a : live_a) {
      for (auto b : live_b) {
        if (run.out_of_time()) return;  // one model may fire millions of pairs
        if (!seen.insert({a, b}).second) continue;
        Found f{swapped ? b : a, swapped ? a : b, {}, example, run.model_numbers()};
        compat.focus({f.a.policy, f.b.policy});
        f.start = s.model_assignment(s.support(clash_term(run, f.a, f.b, same, cone(compat))));
        found.push_back(std::move(f));
      }
    }
  };
  for (auto a : as) {
    if (run.out_of_time()) return found;
    if (!compat.focus({a.policy})) continue;  // a fires in no situation
    std::vector<LiteralRef> candidates;
    for (auto b : bs) {
      if (compat.may_fire(b.policy)) candidates.push_back(b);
    }
    while (!candidates.empty() && !run.out_of_time()) {
      compat.focus({a.policy});
      PolicyScope scope = cone(compat);
      auto holds = [&](LiteralRef r) {
        return same ? e.undefeated(r.policy, r.literal, scope) : e.fires(r.policy);
      };
      std::vector<Term> rest;
      for (auto b : candidates) {
        if (!seen.count({a, b})) rest.push_back(holds(b));
      }
      if (rest.empty()) break;
      Answer answer = s.check(s.all_of({holds(a), s.any_of(rest)}));
      run.note(answer);
      if (answer != Answer::Sat) break;
      std::size_t before = seen.size();
      harvest();
      if (run.out_of_time()) return found;
      if (seen.size() == before) {
        run.fail("solver model shows no new clash of " +
                 run.set.policies[static_cast<std::size_t>(a.policy)].name);
        return found;
      }
    }
  }
  return found;
}

std::vector<CoreItem> core_of(const Run& run, const Conflict& c, const Implicant& implicant) {
  std::set<int> policies{c.first_policy, c.second_policy};
  if (!c.overridden) {
    std::set<int> witness_atoms;
    for (const auto& w : c.witness) witness_atoms.insert(w.atom);
    for (auto [p, i] : {std::pair{c.first_policy, c.first_literal},
                        std::pair{c.second_policy, c.second_literal}}) {
      const auto& policy = run.set.policies[static_cast<std::size_t>(p)];
      const auto& lit = policy.head[static_cast<std::size_t>(i)];
      for (auto [q, j] : run.encoding.potential_defeaters(lit.action, kind_of(lit), policy.level)) {
        (void)j;
        std::vector<int> atoms;
        run.set.policies[static_cast<std::size_t>(q)].condition.collect_atoms(atoms);
        for (int a : atoms) {
          if (witness_atoms.count(a)) policies.insert(q);
        }
      }
    }
  }
  std::vector<CoreItem> core;
  for (int p : policies) {
    const auto& policy = run.set.policies[static_cast<std::size_t>(p)];
    core.push_back({CoreItem::Kind::Policy, p, policy.name, policy.location});
  }
  for (int b : implicant.background) {
    const BackgroundSource* source = run.encoding.background_source(b);
    if (!source || source->kind == BackgroundSource::Kind::Definition ||
        source->kind == BackgroundSource::Kind::Range) {
      continue;
    }
    auto i = static_cast<std::size_t>(source->index);
    if (source->kind == BackgroundSource::Kind::Axiom) {
      core.push_back({CoreItem::Kind::Axiom, source->index, run.set.axioms[i].description,
                      run.set.axioms[i].location});
    } else {
      core.push_back({CoreItem::Kind::Constraint, source->index, run.set.constraints[i].text,
                      run.set.constraints[i].location});
    }
  }
  std::stable_sort(core.begin(), core.end(), [](const CoreItem& x, const CoreItem& y) {
    return std::tie(x.location.line, x.location.column) <
           std::tie(y.location.line, y.location.column);
  });
  return core;
}

Conflict make_conflict(Run& run, const Found& f, bool same_level) {
  Conflict c;
  LiteralRef a = f.a, b = f.b;
  if (std::tie(b.policy, b.literal) < std::tie(a.policy, a.literal)) std::swap(a, b);
  c.first_policy = a.policy;
  c.first_literal = a.literal;
  c.second_policy = b.policy;
  c.second_literal = b.literal;
  const auto& pa = run.set.policies[static_cast<std::size_t>(a.policy)];
  const auto& pb = run.set.policies[static_cast<std::size_t>(b.policy)];
  const auto& la = pa.head[static_cast<std::size_t>(a.literal)];
  const auto& lb = pb.head[static_cast<std::size_t>(b.literal)];
  c.kind = logic::clash_kind(la, lb);
  c.actions = {la.action};
  if (lb.action != la.action) c.actions.push_back(lb.action);
  std::sort(c.actions.begin(), c.actions.end());
  c.overridden = !same_level;
  if (c.overridden) c.winner = pa.level > pb.level ? a.policy : b.policy;
  c.example = f.example;
  c.example_numbers = f.numbers;
  return c;
}
}  // namespace

void find_conflicts(Run& run) {
  Compatibility compat(run.set);
  std::vector<GroupPair> pairs = candidate_group_pairs(run);
  run.result.stats.candidate_classes = pairs.size();
  // Override witnesses depend only on the two policies firing: share them (with the model they
  // came from) between the literal pairs of one policy pair.
  struct Shared {
    Implicant implicant;
    std::vector<bool> example;
    std::vector<logic::Rational> numbers;
  };
  std::map<std::pair<int, int>, Shared> override_witness;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const GroupPair& g = pairs[k];
    const bool same = g.level_a == g.level_b;
    auto stopped = [&] {
      if (!run.out_of_time()) return false;
      run.unfinished("conflicts: " + std::to_string(k) + " of " + std::to_string(pairs.size()) +
                     " pairs of clashing literal groups searched");
      return true;
    };
    std::vector<Found> found = enumerate_pairs(run, compat, g);
    if (stopped()) return;  // pair k was not searched to the end
    for (const Found& f : found) {
      if (run.result.internal_error || stopped()) return;
      Conflict c = make_conflict(run, f, same);
      Implicant implicant;
      auto key = std::pair{c.first_policy, c.second_policy};
      auto cached = override_witness.find(key);
      if (!same && cached != override_witness.end()) {
        implicant = cached->second.implicant;
        c.example = cached->second.example;
        c.example_numbers = cached->second.numbers;
      } else {
        compat.focus({f.a.policy, f.b.policy});
        int excluded = 0;
        Term property = clash_term(run, f.a, f.b, same, cone(compat, &excluded));
        implicant = run.solver.minimise(property, f.start);
        // The smaller term's proof need not use the axioms that rule the left-out policies out:
        // the core comes from the full clash term, which the witness implies just the same.
        if (excluded > 0 && implicant.answer == Answer::Unsat) {
          auto core =
              run.solver.background_core(clash_term(run, f.a, f.b, same), implicant.literals);
          if (core) {
            implicant.background = std::move(*core);
          } else {
            implicant.answer = Answer::Unknown;
          }
        }
        if (!same) override_witness.emplace(key, Shared{implicant, c.example, c.example_numbers});
      }
      run.note(implicant.answer);
      if (implicant.answer == Answer::Sat) {
        run.fail("the solver's model of a clash between " +
                 run.set.policies[static_cast<std::size_t>(c.first_policy)].name + " and " +
                 run.set.policies[static_cast<std::size_t>(c.second_policy)].name +
                 " does not imply it");
        return;
      }
      // A timed-out minimisation keeps the start assignment: it implies the clash, minimal or not.
      const auto& literals = implicant.answer == Answer::Unsat ? implicant.literals : f.start;
      for (const auto& v : literals)
        c.witness.push_back({run.encoding.local_atom(v.atom), v.value});
      std::sort(c.witness.begin(), c.witness.end(),
                [](auto& x, auto& y) { return x.atom < y.atom; });
      c.core = core_of(run, c, implicant);
      std::string disagreement = recheck(run, c);
      if (!disagreement.empty()) {
        run.fail(disagreement);
        return;
      }
      run.result.conflicts.push_back(std::move(c));
    }
  }
}

}  // namespace pdbt::policy::detail

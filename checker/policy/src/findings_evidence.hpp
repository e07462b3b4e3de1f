#pragma once
// Private to the findings pass: what concrete situations prove about each policy. In a situation
// the concrete semantics (Encoding::status_in, no solver) shows at once every policy that fires
// there, every policy whose removal changes a status there (not redundant) and every policy with
// an undefeated literal there (not shadowed). Situations come from solver models and from
// construct_evidence, which builds one per policy without the solver; only what no situation
// settles costs a solver query.
#include <cstdint>
#include <vector>

#include "compatibility.hpp"
#include "run.hpp"

namespace pdbt::policy::detail {

/// The actions whose effective status can depend on whether p is present (see findings.cpp).
std::vector<int> affected_actions(const Run& run, int p);

struct Evidence {
  std::vector<bool> fires, not_redundant, not_shadowed;
  std::vector<std::vector<int>> affected;
  std::vector<int> open;  // policies some question is still open for; shrinks as models come

  explicit Evidence(const Run& run);
  bool settled(int q) const {
    auto i = static_cast<std::size_t>(q);
    return fires[i] && not_redundant[i] && not_shadowed[i];
  }
  /// Examines the open policies in the solver's last model.
  void examine_model(const Run& run);
  /// Examines `policies` in the situation `atom` (a lookup by local atom) describes. A policy
  /// `may_fire` rejects is taken not to fire there without evaluating it (a cheap exact filter
  /// when the caller knows it).
  template <class Atom, class MayFire>
  void examine(const Run& run, const Atom& atom, const std::vector<int>& policies,
               const MayFire& may_fire);
  template <class Atom>
  void examine(const Run& run, const Atom& atom, const std::vector<int>& policies) {
    examine(run, atom, policies, [](int) { return true; });
  }
  /// Drops settled policies from `open`.
  void prune();

 private:
  // Which policies fire in the situation being examined, memoised per examine() call.
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint8_t> fired_;
  std::uint32_t epoch_ = 0;
};

/// For each policy whose condition is a conjunction of literals: the background's model with
/// the policy's literals (and what they imply) set and the other policies on the actions it
/// affects switched off where one of their literals can be flipped; when that is a situation,
/// examines it. Exact: it only records what a checked situation shows. Only policies that are
/// their own `first` (first_of_kind, policy_key.hpp) get a situation built; it stops early when
/// the time budget is spent.
void construct_evidence(const Run& run, Compatibility& compat, Evidence& evidence,
                        const std::vector<int>& first);

template <class Atom, class MayFire>
void Evidence::examine(const Run& run, const Atom& atom, const std::vector<int>& policies,
                       const MayFire& may_fire) {
  ++epoch_;
  auto fires_now = [&](int q) {
    auto i = static_cast<std::size_t>(q);
    if (stamp_[i] != epoch_) {
      stamp_[i] = epoch_;
      fired_[i] = may_fire(q) && evaluate(run.set.policies[i].condition, atom) ? 1 : 0;
    }
    return fired_[i] == 1;
  };
  for (int policy : policies) {
    auto q = static_cast<std::size_t>(policy);
    if (settled(policy) || !fires_now(policy)) continue;
    fires[q] = true;
    if (!not_redundant[q]) {
      if (affected[q].empty()) affected[q] = affected_actions(run, policy);
      for (int z : affected[q]) {
        if (run.encoding.status_in(z, fires_now) != run.encoding.status_in(z, fires_now, policy)) {
          not_redundant[q] = true;
          break;
        }
      }
    }
    const auto& head = run.set.policies[q].head;
    for (std::size_t i = 0; !not_shadowed[q] && i < head.size(); ++i) {
      if (!run.encoding.defeater_in(policy, static_cast<int>(i), fires_now)) not_shadowed[q] = true;
    }
  }
}

}  // namespace pdbt::policy::detail

#pragma once
// From what the robot knows to the facts of the policy evaluator. A class atom C holds when the
// robot knows an object of class C (detected, not yet removed); an attribute atom C.a when such
// an object has a = true; Door / Door.opened come from doors in view. The valuation is then
// closed under the policy set's axioms (Bomb -> DangerousObject, Bomb.aboutToExplode -> Bomb,
// ...), so every derived fact is one the checker's situations allow.
#include <vector>

#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/logic/evaluator.hpp"
#include "pdbt/logic/policy_set.hpp"
#include "pdbt/sim/world.hpp"

namespace pdbt::sim {

class FactModel {
 public:
  explicit FactModel(const logic::PolicySet& set);

  /// Errors for object classes and attributes of `world` that the policy set does not declare
  /// (with suggestions), located at the object.
  std::vector<logic::Diagnostic> check_world(const WorldDef& world) const;

  /// Sets every sensed atom of `values` (indexed like PolicySet::atoms) from the known objects
  /// (`known[i]` for World::objects()[i]) and the doors in view; leaves other atoms alone,
  /// except that axioms may turn more atoms true.
  void derive(const World& world, const std::vector<bool>& known,
              const std::vector<int>& doors_in_view, logic::Valuation& values) const;

  /// Makes `values` satisfy every axiom of the form `lhs -> atom` (fixpoint).
  void close_under_axioms(logic::Valuation& values) const;

  /// True when class `cls` is `super` or one of its subclasses (by the axioms).
  bool is_a(const std::string& cls, const std::string& super) const;

  /// True for atoms the world decides (ontology classes and attributes).
  bool is_sensed(int atom) const { return sensed_[static_cast<std::size_t>(atom)]; }

 private:
  const logic::PolicySet* set_;
  std::vector<bool> sensed_;
};

}  // namespace pdbt::sim

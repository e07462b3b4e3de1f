#pragma once
// The policy checker: unresolved conflicts and overrides, each with a minimal witness
// and a core, plus the vacuous / shadowed / redundant findings. Everything is asked of one
// incremental Z3 solver (see encoding.hpp); situations are never enumerated. Every witness is
// re-checked with the concrete logic::Evaluator before it is returned. Library code: no output.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pdbt/logic/policy_set.hpp"
#include "pdbt/policy/encoding.hpp"

namespace pdbt::policy {

enum class Status { Consistent, Conflicting, Unknown };
const char* to_string(Status status);  // "consistent", "conflicting", "unknown"

/// One atom of a witness, by index into PolicySet::atoms.
struct WitnessLiteral {
  int atom = 0;
  bool value = false;
  friend bool operator==(const WitnessLiteral&, const WitnessLiteral&) = default;
};

/// Something a conflict depends on.
struct CoreItem {
  enum class Kind { Policy, Axiom, Constraint } kind = Kind::Policy;
  int index = 0;     // into PolicySet::policies / ::axioms / ::constraints
  std::string name;  // policy name, axiom description ("Bomb -> DangerousObject"), constraint text
  logic::SourceLocation location;
};
const char* to_string(CoreItem::Kind kind);  // "policy", "axiom", "constraint"

/// A clash of two fired literals: an unresolved conflict (same level, neither defeated) or an
/// override (different levels; the higher one wins).
struct Conflict {
  int first_policy = 0, first_literal = 0;    // lower policy index first (file order)
  int second_policy = 0, second_literal = 0;  // equal policies: a head that clashes with itself
  logic::ClashKind kind = logic::ClashKind::ObligationProhibition;
  std::vector<int> actions;  // the one action, or both actions of an exclusive clash
  bool overridden = false;
  int winner = -1;  // policy index of the higher-level side when overridden
  /// Every situation extending the witness has this clash (for an unresolved conflict: both
  /// literals fired and undefeated); no literal can be dropped. Sorted by atom.
  std::vector<WitnessLiteral> witness;
  /// The two policies; for an unresolved conflict also the higher-level policies that could
  /// defeat either literal and share an atom with the witness (the witness must keep them off);
  /// plus the axioms and constraints in the unsat core of "background & witness & !clash".
  std::vector<CoreItem> core;
  /// A full situation extending the witness (the solver's model), as re-checked.
  std::vector<bool> example;
  /// The example's numbers, indexed like PolicySet::numbers (it sets the comparison atoms).
  std::vector<logic::Rational> example_numbers;
};

struct Finding {
  enum class Kind { Vacuous, Shadowed, Redundant } kind = Kind::Vacuous;
  int policy = 0;
  std::string message;
};
const char* to_string(Finding::Kind kind);  // "vacuous", "shadowed", "redundant"

struct CheckOptions {
  /// Wall time of the whole check in milliseconds (every phase: background, conflicts,
  /// findings, Z3 and the work between queries); 0 = unlimited. Running out makes the status
  /// Unknown and lists the unfinished phases in CheckResult::unfinished.
  std::int64_t timeout_ms = 0;
  bool findings = true;  // also compute vacuous / shadowed / redundant
};

struct CheckStats {
  std::uint64_t queries = 0;          // Z3 check calls
  double seconds = 0;                 // wall time of check()
  std::size_t candidate_classes = 0;  // (action, kinds, levels) literal groups that can clash
};

struct CheckResult {
  /// Unknown when any query timed out, even if conflicts were found; Conflicting when at least
  /// one unresolved conflict exists; Consistent otherwise (overrides are intended, not errors).
  Status status = Status::Consistent;
  std::vector<Conflict> conflicts;  // unresolved and overridden, sorted by the policies' lines
  std::vector<Finding> findings;    // sorted by policy line, then kind
  /// Set when the solver and the concrete evaluator disagree (a bug): no verdict is valid.
  std::optional<std::string> internal_error;
  /// True when the axioms and constraints admit no situation at all (every policy is vacuous).
  bool no_situation = false;
  /// Set when CheckOptions::timeout_ms ran out: what was not finished, one phase each, e.g.
  /// "findings: 120 of 5000 policies examined". What was found before is reported; the status
  /// is Unknown.
  std::vector<std::string> unfinished;
  CheckStats stats;

  std::size_t unresolved_count() const;
};

CheckResult check(const logic::PolicySet& set, const CheckOptions& options = {});
/// The same, on `solver` after resetting it (reuses its Z3 context across many small checks).
CheckResult check(const logic::PolicySet& set, const CheckOptions& options, Solver& solver);

}  // namespace pdbt::policy

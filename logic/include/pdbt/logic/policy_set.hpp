#pragma once
// The checked form of a policy file: symbols, axioms, constraints, levels and policies.
// Everything refers to atoms and actions by index; names are kept for messages.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/logic/expr.hpp"
#include "pdbt/logic/numbers.hpp"

namespace pdbt::logic {

enum class AtomKind {
  Class,       // an ontology class C: "a C is present / in sight"
  Attribute,   // a boolean attribute C.a of a class ("Bomb.aboutToExplode")
  Free,        // a declared atom (operator order, sensor flag)
  Comparison,  // a linear comparison of numbers ("battery < 20"); named as written, normalised
};

struct AtomInfo {
  std::string name;  // "Bomb.aboutToExplode" for attributes
  AtomKind kind = AtomKind::Free;
  SourceLocation location;
};

struct ActionInfo {
  std::string name;
  SourceLocation location;
};

struct LevelInfo {
  std::string name;  // "operator", "safety"; a file without `levels` has one level "default"
  SourceLocation location;
};

/// An axiom the ontology implies: Sub -> Super (transitively) and C.a -> C.
struct Axiom {
  Expr formula;
  std::string description;  // "Bomb -> DangerousObject"
  SourceLocation location;  // where the declaration that implies it stands
};

/// A domain assumption: `constraint expr;`.
struct Constraint {
  Expr formula;
  std::string text;  // the formula as written
  SourceLocation location;
};

/// Actions that cannot both be obliged: `exclusive a, b, c;`.
struct ExclusiveGroup {
  std::vector<int> actions;
  SourceLocation location;
};

enum class Modality { Obligation, Permission };

/// One deontic literal of a policy head. `F x` is stored as O with positive=false; `F !x` as O x.
struct DeonticLiteral {
  Modality modality = Modality::Obligation;
  int action = 0;
  bool positive = true;  // O x / P x when true; O !x / P !x when false
};

struct Policy {
  std::string name;
  int level = 0;  // index into PolicySet::levels, 0 = lowest
  Expr condition;
  std::vector<DeonticLiteral> head;
  SourceLocation location;  // of the policy name
  std::string source_text;  // the condition and head as written, for reports
};

struct OntologyClass {
  std::string name;
  int atom = 0;                 // its atom index
  std::vector<int> subclasses;  // indices into PolicySet::classes
  std::vector<int> attributes;  // atom indices of its attributes
  std::optional<int> parent;    // first declared superclass, for tree views
};

struct PolicySet {
  std::string file;
  std::vector<AtomInfo> atoms;
  std::vector<ActionInfo> actions;
  std::vector<NumberVar> numbers;        // the `numbers { ... }` block, in order
  std::vector<NumericAtom> comparisons;  // one per AtomKind::Comparison atom, by atom index
  std::vector<LevelInfo> levels;         // lowest first; never empty
  std::vector<OntologyClass> classes;
  std::vector<Axiom> axioms;
  std::vector<Constraint> constraints;
  std::vector<ExclusiveGroup> exclusives;
  std::vector<Policy> policies;

  std::optional<int> find_atom(std::string_view name) const;
  std::optional<int> find_action(std::string_view name) const;
  std::optional<int> find_policy(std::string_view name) const;
  std::optional<int> find_level(std::string_view name) const;
  std::optional<int> find_number(std::string_view name) const;
  /// The comparison of a Comparison atom (nullptr for any other atom).
  const NumericAtom* comparison_of(int atom) const;
  std::vector<std::string> atom_names() const;
  std::vector<std::string> action_names() const;
};

/// Two literals clash: O x / O !x; O x / P !x; O !x / P x; O x / O y for x, y in one exclusive
/// group.
bool clashes(const PolicySet& set, const DeonticLiteral& a, const DeonticLiteral& b);

enum class ClashKind { ObligationProhibition, PermissionProhibition, Exclusive };
/// The kind of a clash between two literals that clash (precondition: clashes(set, a, b)).
ClashKind clash_kind(const DeonticLiteral& a, const DeonticLiteral& b);
const char* to_string(
    ClashKind kind);  // "obligation-prohibition", "permission-prohibition", "exclusive"

/// "O move", "F move", "P !search" — the thesis's notation with F for O-not.
std::string to_string(const PolicySet& set, const DeonticLiteral& literal);

}  // namespace pdbt::logic

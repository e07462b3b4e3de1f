#pragma once
// Drools (DRL) import: reads the DRL subset of rule bases like the seed thesis's (appendix A)
// and produces a PolicySet over the vocabulary of a given ontology, with every location
// pointing into the .drl file. Rules are read literally (docs/drools-import.md):
//   - a pattern `T()` / `exists T()` is the ontology atom of class T, `not T()` its negation,
//     `T(field)` / `T(field == true)` the attribute atom `T.field`;
//   - `and` / `or` / `&&` / `||` / parentheses as written (`and` binds tighter than `or`);
//     top-level conditional elements are conjoined;
//   - `$a : XAction()` and `$r : Robot()` bind the subject of a decision and add no condition;
//   - a `PolicyDecision(appliesToActor == $r, appliesToAction == $a)` pattern is the free atom
//     "the operator has decided on action a" (default `operatorDecidedMove`), whatever the
//     polarity of that decision, because that is what the pattern matches;
//   - `insert(new XObligationPolicyDecision(...))` gives `O x`, `...Prohibition...` gives `F x`,
//     `...Permission...` gives `P x`;
//   - `salience N` becomes a level only with ImportOptions::salience_as_levels (in Drools it orders
//     the agenda; it defeats nothing).
// A class the ontology does not know becomes a free atom of its own, with a warning and a
// spelling suggestion (`BoobyTrap`: did you mean `Boobytrap`?), unless
// ImportOptions::unknown_class_is_error. Java in a consequence that is not a decision insert is
// reported as "not understood" (warning) and the rest of the rule is still imported.
// Library code: returns diagnostics, never prints.
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/logic/policy_set.hpp"

namespace pdbt::logic::drl {

/// What one decision class inserts: `MoveProhibitionPolicyDecision` -> O !move (F move).
struct DecisionClass {
  Modality modality = Modality::Obligation;
  bool positive = true;
  std::string action;  // policy-language action name
};

/// How DRL names map to policy-language names. A default-constructed Mapping applies the
/// conventions below; a mapping file (load_mapping_*) overrides entries one by one.
struct Mapping {
  /// DRL pattern class -> ontology class or atom name. Default: the same name.
  std::map<std::string, std::string> classes;
  /// DRL action class -> action name. Default: `XAction` -> `x` (first letter lower-cased).
  std::map<std::string, std::string> action_classes;
  /// DRL decision class -> literal. Default: `X{Obligation|Prohibition|Permission}PolicyDecision`
  /// -> O/F/P of the action of class `XAction`.
  std::map<std::string, DecisionClass> decision_classes;
  /// Classes whose patterns only bind the actor of a decision (no condition). Default: Robot.
  std::set<std::string> subject_classes{"Robot"};
  /// The pattern class of operator decisions and its fields.
  std::string decision_pattern = "PolicyDecision";
  std::string decision_actor_field = "appliesToActor";
  std::string decision_action_field = "appliesToAction";
  /// The atom for "the operator has decided on action x": prefix + X (`operatorDecidedMove`),
  /// unless `operator_atoms` names it for that action.
  std::string operator_atom_prefix = "operatorDecided";
  std::map<std::string, std::string> operator_atoms;  // action name -> atom name
  /// Rule name -> level name of the ontology (the DRL has no levels; the thesis states in prose
  /// which rules the robot enforces). Applies unless salience_as_levels.
  std::map<std::string, std::string> rule_levels;
};

/// Parses a mapping file (format in docs/drools-import.md: one `KEY ARG... ` entry per line,
/// `#` comments). Errors are located at the file's line and column.
Result<Mapping> load_mapping_text(std::string_view text, const std::string& file);
Result<Mapping> load_mapping_file(const std::string& path);

struct ImportOptions {
  Mapping mapping;
  /// Map distinct `salience` values to levels `salience_N`, lowest salience lowest, replacing
  /// the ontology's levels. Off by default: salience orders the agenda, it defeats nothing.
  bool salience_as_levels = false;
  /// Make a class missing from the ontology an error instead of a free atom with a warning.
  bool unknown_class_is_error = false;
};

/// Where an imported policy came from.
struct RuleOrigin {
  std::string rule_name;    // as written in `rule "..."`
  SourceLocation location;  // of the `rule` keyword in the .drl file
};

struct Import {
  /// The ontology's atoms, actions, levels, classes, axioms, constraints and exclusive groups
  /// (its policies dropped), plus the atoms and actions the rules add, plus one policy per rule
  /// that inserts something. Policy locations point into the .drl file.
  PolicySet set;
  std::vector<RuleOrigin> origins;   // per policy of `set`
  std::string package;               // the `package` line, empty if none
  std::vector<std::string> imports;  // the `import` lines, kept as information
};

/// How deeply '(' groups may nest in a rule's conditions; deeper input is a located
/// `drl/too-deep` error.
inline constexpr int kMaxDrlNesting = 256;

/// Imports DRL text. `file` names it in locations. Warnings (unknown class or action, variable
/// used before it is bound, a variable declared twice in one consequence, not-understood Java, a
/// rule that inserts nothing, ...) accompany a value: Drools itself would reject some of these,
/// but the intent is unambiguous and showing what the rules say is the point. Errors (DRL syntax
/// errors, a mapped level the ontology lacks, an unknown class when unknown_class_is_error) leave
/// it empty.
Result<Import> import_text(std::string_view drl, const std::string& file, const PolicySet& ontology,
                           const ImportOptions& options);
Result<Import> import_file_detailed(const std::string& drl_path, const PolicySet& ontology,
                                    const ImportOptions& options);

/// The policy set only, for `pdbt check RULES.drl --ontology O.policy`.
Result<PolicySet> import_file(const std::string& drl_path, const PolicySet& ontology,
                              const ImportOptions& options);

/// True when `path` names a DRL file (ends with `.drl`, any case).
bool is_drl_path(const std::string& path);

/// Loads either kind of input, for commands that take both (`pdbt check`, `pdbt diff`): a `.drl`
/// file is imported over the ontology file `ontology_path` (an error if that is empty), any other
/// file is parsed as the policy language (`ontology_path` unused).
Result<PolicySet> load_policies(const std::string& path, const std::string& ontology_path,
                                const ImportOptions& options);

/// `// rules.drl:12: rule "ObligateMove"` — the comment `pdbt import drl` writes above a policy.
std::string origin_comment(const RuleOrigin& origin);

}  // namespace pdbt::logic::drl

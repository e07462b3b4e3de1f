#pragma once
// The mission file (docs/mission-format.md): one JSON schema for the whole project, read by
// `pdbt run`, `pdbt verify`, `pdbt sim` and `pdbt lint --mission`. The file is parsed once;
// each layer reads its own top-level sections from the kept document (Mission::source) and
// declares the keys it owns (bt: mission_keys()); the mission layer warns about the keys no
// layer owns. `load_mission_file` reads and checks bt's sections; `load_mission` also loads the
// policies and the tree it names, builds the executable tree and applies the bindings. Every error
// is located (file:line:col, semantic errors at the offending key or value).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pdbt/bt/document.hpp"
#include "pdbt/bt/nav2_distribution.hpp"
#include "pdbt/bt/number_dynamics.hpp"
#include "pdbt/bt/property.hpp"
#include "pdbt/bt/status.hpp"
#include "pdbt/bt/tick_mode.hpp"
#include "pdbt/bt/tree.hpp"
#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/logic/json_document.hpp"
#include "pdbt/logic/policy_set.hpp"

namespace pdbt::bt {

/// How the environment may change an atom from tick to tick (docs/verification.md).
enum class Dynamics : std::uint8_t {
  Free,      // any value at any tick
  Sticky,    // once true, stays true
  Fixed,     // chosen at tick 1, kept
  Operator,  // an operator order: any value at any tick
  Never,     // always false
};
const char* to_string(Dynamics dynamics);  // "free", "sticky", ...

/// `"effects": { "Weapon": false, "location": "{target}" }`: one entry.
struct EffectSpec {
  std::string target;    // an atom or a variable
  nlohmann::json value;  // true/false for atoms; a value name, an integer or "{port}" for variables
  logic::SourceLocation location;
};

/// `"sets": { "battery": 100 }`: one entry, the value a leaf's SUCCESS gives a held number.
struct NumberSetSpec {
  std::string number;
  logic::Rational value;
  logic::SourceLocation location;  // of the value
};

/// `"outcomes": { "RUNNING": 0.8, "SUCCESS": 0.2 }`: the probability of each outcome every time
/// the leaf is asked (the probabilistic model, docs/verification.md); they sum to 1.
struct OutcomeWeights {
  double running = 0, success = 0, failure = 0;
  double of(Status outcome) const;  // 0 for any other status
};

/// `"bindings": { "MoveTowardsLocation": { ... } }`: what the leaves with this ID mean.
struct BindingSpec {
  std::string node_id;
  std::string performs;                   // policy action, may be "{port}"; empty: none
  std::optional<StatusMask> outcomes;     // from a list, or the keys of weighted outcomes
  std::optional<OutcomeWeights> weights;  // only when the outcomes were weighted
  std::string reads;                      // atom, may be "{port}"; empty: none
  bool gated = true;
  std::vector<EffectSpec> effects;
  std::vector<NumberSetSpec> sets;
  logic::SourceLocation location;  // of the key
  logic::SourceLocation performs_location, reads_location, outcomes_location;
};

/// `"variables": { "location": { "values": [...], "initial": "StartPoint" } }` or
/// `{ "range": [0, 10], "initial": 0 }`: a finite variable, kept on the root blackboard.
struct VariableSpec {
  std::string name;
  std::vector<std::string> values;  // enum values (value i is the integer i); empty: a range
  std::int32_t min = 0, max = 0;    // the range (for enums: 0 .. values.size()-1)
  std::int32_t initial = 0;
  logic::SourceLocation location;
};

/// `"environment": { "battery": { "decreasing": [1, 2], "initial": [80, 100] } }`: a held
/// number (number_dynamics.hpp); absent bounds are filled in by load_mission.
struct NumberDynamicsSpec {
  std::string number;
  std::optional<std::pair<logic::Rational, logic::Rational>> decreasing, initial;
  logic::SourceLocation location;  // of the key
  logic::SourceLocation decreasing_location, initial_location;
};

/// `"probabilities": { "atoms": { "Boobytrap": 0.02 } }`: one atom's probability (per tick,
/// of turning true, or at tick 1, by its dynamics; docs/verification.md).
struct AtomProbability {
  std::string atom;
  double p = 0;
  logic::SourceLocation location;  // of the key
};

/// The probabilistic property forms, answered by `pdbt verify --probabilistic` only.
enum class ProbForm : std::uint8_t {
  Reach,          // "probability": F, "reach": true [, "within": K]
  Violation,      // "probability_of": NAME (an always / respond property)
  ExpectedTicks,  // "expected_ticks": F
};
const char* to_string(ProbForm form);  // "reach", "violation", "expected_ticks"

struct ProbPropertySource {
  std::string name;
  logic::SourceLocation location;
  ProbForm form = ProbForm::Reach;
  std::string formula;  // Reach, ExpectedTicks
  logic::SourceLocation formula_location;
  std::string of;  // Violation: the property's name as `pdbt verify` prints it
  logic::SourceLocation of_location;
  int within = -1;                // Reach: the bound K on the tick; -1: unbounded
  std::optional<double> at_most;  // the threshold: holds iff the value (Pmax) is <= it
};

struct Mission {
  std::string file;      // the mission file
  std::string dir;       // its folder: relative paths resolve against it
  std::string policies;  // resolved paths ("" when absent)
  std::string tree;
  std::string world;
  /// "main_tree": the <BehaviorTree> ID to run (BT.CPP's main_tree_to_execute, which it
  /// replaces); "" keeps the file's choice.
  std::string main_tree;
  logic::SourceLocation main_tree_location;
  int tick_period_ms = 100;
  Nav2Distribution nav2 = Nav2Distribution::Jazzy;
  TickMode tick_mode = TickMode::Once;  // as Nav2's BT engine ticks
  std::vector<BindingSpec> bindings;
  std::vector<std::pair<std::string, Dynamics>> environment;  // atom name -> dynamics
  std::vector<logic::SourceLocation> environment_locations;
  std::vector<NumberDynamicsSpec> number_dynamics;  // the environment's object entries
  std::vector<VariableSpec> variables;
  int obligation_deadline = 5;
  bool repeat = false;
  std::vector<PropertySource> properties;
  BuiltinSelection builtins;
  std::vector<AtomProbability> atom_probabilities;
  std::vector<ProbPropertySource> probabilistic_properties;
  /// The parsed file, for the sections of other layers ("operator", "simulation", ...).
  std::shared_ptr<const logic::JsonDocument> source;
  logic::SourceLocation policies_location, tree_location;

  const BindingSpec* find_binding(const std::string& node_id) const;
  const VariableSpec* find_variable(const std::string& name) const;
  /// The dynamics of an atom; atoms the environment does not list are `free`.
  Dynamics dynamics_of(const std::string& atom) const;
};

/// The top-level keys bt reads; keys bt does not own are left to other layers, unwarned.
const std::vector<std::string>& mission_keys();

/// Reads and checks bt's sections of the mission file alone (names are checked against the
/// policies and the tree by load_mission). A document that did not parse gives its error.
logic::Result<Mission> load_mission_document(std::shared_ptr<const logic::JsonDocument> document);
logic::Result<Mission> load_mission_text(std::string_view text, const std::string& file);
logic::Result<Mission> load_mission_file(const std::string& path);

/// Everything a mission names, loaded and cross-checked.
struct LoadedMission {
  Mission mission;
  logic::PolicySet policies;
  Document document;
  Tree tree;  // built with the mission's variables as root keys, bindings applied
  std::vector<Dynamics> dynamics;                         // per policy atom
  std::vector<NumberDynamics> numbers;                    // per policy number
  std::vector<std::optional<double>> atom_probabilities;  // per policy atom; none: unquantified
  PropertyScope property_scope() const;                   // policies, tree, variables and enums
};

/// Loads the mission, its policies and its tree; builds the tree (tick period, variables as
/// blackboard keys 0..n-1, their values as enums, policy atoms readable by scripts) and
/// applies the bindings. Leaves without a binding stay opaque and get a warning.
/// `tree_override` (non-empty) replaces the mission's tree file (for `pdbt lint TREE --mission M`).
logic::Result<LoadedMission> load_mission(const std::string& path,
                                          const std::string& tree_override = {});
/// The same, from a mission file already parsed.
logic::Result<LoadedMission> load_mission(std::shared_ptr<const logic::JsonDocument> document,
                                          const std::string& tree_override = {});

/// Applies `mission`'s bindings to `tree` (exposed for tests and for lint).
void apply_bindings(const Mission& mission, const logic::PolicySet& policies, Tree& tree,
                    std::vector<logic::Diagnostic>& diagnostics);

}  // namespace pdbt::bt

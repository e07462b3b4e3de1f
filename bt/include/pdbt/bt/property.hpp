#pragma once
// Mission properties (docs/verification.md, "Property language"): formulas over one tick of a
// run, and the three forms `always F`, `reachable F`, `respond P with Q within K`.
//
// A tick formula uses the policy language's operators and synonyms (! ¬ not, & && ∧ and,
// | || ∨ or, -> => → ⊃, <-> ↔, parentheses, true/false) over
//   - atoms of the policy set (facts and operator orders): `Boobytrap`, `Bomb.aboutToExplode`;
//   - effective statuses: `forbidden(x)`, `obliged(x)`, `permitted(x)` (permitted or obliged),
//     `conflict(x)` for an action x, and `conflict()` (some unresolved conflict this tick);
//   - `executing(x)`: an action node performing x returned RUNNING or SUCCESS this tick;
//   - `status(Node) == S` / `!=`, S in IDLE RUNNING SUCCESS FAILURE SKIPPED; Node is a node's
//     name attribute, its ID when unique, its path, or `root`;
//   - `ticks OP N` with OP in == != < <= > >= (ticks count from 1);
//   - `VAR OP VALUE` for a mission variable (blackboard key of the root scope) and an integer or
//     a declared enum name.
// Everything compiles to a flat array of nodes evaluated without allocation (the model checker
// evaluates properties on every state).
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "pdbt/bt/status.hpp"
#include "pdbt/bt/tree.hpp"
#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/logic/evaluator.hpp"
#include "pdbt/logic/policy_set.hpp"

namespace pdbt::bt {

enum class FormulaOp : std::uint8_t {
  True,
  False,
  Atom,         // index: atom
  Forbidden,    // index: action
  Obliged,      // index: action
  Permitted,    // index: action (status permitted or obliged)
  Conflict,     // index: action
  AnyConflict,  // some unresolved conflict in this tick's evaluation
  Executing,    // index: action
  NodeStatus,   // index: node id; compare with value (a Status)
  Ticks,        // compare the tick number with value
  Variable,     // index: blackboard slot; compare with value
  TickEnded,    // internal: the tick terminated (tick-terminates)
  Not,          // lhs
  And,          // lhs, rhs
  Or,           // lhs, rhs
  Implies,      // lhs, rhs
  Iff,          // lhs, rhs
};

enum class Compare : std::uint8_t { Eq, Ne, Lt, Le, Gt, Ge };

struct FormulaNode {
  FormulaOp op = FormulaOp::True;
  Compare compare = Compare::Eq;
  int index = 0;
  std::int32_t value = 0;
  int lhs = -1;  // node indices into Formula::nodes
  int rhs = -1;
};

/// A compiled tick formula; nodes[root] is the top. Children precede their parents.
struct Formula {
  std::vector<FormulaNode> nodes;
  int root = -1;
  std::string text;  // as written (or generated, for built-ins)
  logic::SourceLocation location;

  bool empty() const { return root < 0; }
};

/// Everything one tick offers to a formula. Spans/pointers must outlive the call.
struct TickView {
  int tick = 1;                                                // 1, 2, ...
  const std::vector<bool>* facts = nullptr;                    // per policy atom (facts and orders)
  const std::vector<logic::ActionStatus>* statuses = nullptr;  // per action
  bool any_conflict = false;                     // the evaluation has unresolved conflicts
  const std::vector<bool>* executing = nullptr;  // per action
  const Status* node_status = nullptr;       // per node id: returned this tick (Idle: not ticked)
  const std::int32_t* blackboard = nullptr;  // per slot, after the tick
  bool tick_ended = true;                    // false: the tick hit the loop bound
};

/// Evaluates `formula` on one tick.
bool evaluate(const Formula& formula, const TickView& view);
/// Evaluates the sub-formula rooted at `node`.
bool evaluate_node(const Formula& formula, int node, const TickView& view);

enum class PropertyForm : std::uint8_t { Always, Reachable, Respond };
const char* to_string(PropertyForm form);  // "always", "reachable", "respond"

enum class BuiltinProperty : std::uint8_t {
  None,
  ProhibitionRespected,  // always !(executing(x) & forbidden(x)) for every action x
  ObligationDischarged,  // respond obliged(x) with executing(x) | !obliged(x) within D, per x
  NoReachableConflict,   // always !conflict()
  TickTerminates,        // every tick ends (no endless Repeat/Retry loop inside one tick)
};
const char* to_string(BuiltinProperty builtin);  // "prohibition-respected", ...

struct Property {
  std::string name;
  PropertyForm form = PropertyForm::Always;
  BuiltinProperty builtin = BuiltinProperty::None;
  Formula formula;                 // always / reachable: the formula; respond: the trigger P
  Formula response;                // respond: Q
  int within = 0;                  // respond: K >= 0
  logic::SourceLocation location;  // of the property's definition
  /// Index of this property's pending-trigger counter in a MonitorState (respond only), else -1.
  int counter = -1;
  std::string description() const;  // "always !(Boobytrap & executing(move))"
};

/// What names a formula may use.
struct PropertyScope {
  const logic::PolicySet* policies = nullptr;
  const Tree* tree = nullptr;  // nullptr: status() and variables are unavailable
  std::vector<std::pair<std::string, int>> variables;       // name -> blackboard slot
  std::vector<std::pair<std::string, std::int32_t>> enums;  // enum name -> value
};

/// One property as written in the mission (strings with their locations in mission.json).
struct PropertySource {
  std::string name;
  logic::SourceLocation location;
  PropertyForm form = PropertyForm::Always;
  std::string formula;  // always/reachable formula, or the respond trigger
  logic::SourceLocation formula_location;
  std::string response;  // respond: `with`
  logic::SourceLocation response_location;
  int within = 0;
};

/// How deeply parentheses may nest in a tick formula; deeper input is a located
/// `property/too-deep` error. Chains of one operator and runs of `!` do not nest.
inline constexpr int kMaxFormulaNesting = 256;

/// Parses one tick formula; `start` locates its first character.
logic::Result<Formula> parse_formula(std::string_view text, const PropertyScope& scope,
                                     const logic::SourceLocation& start);

/// Which built-ins to add; all on by default (the mission may switch them off).
struct BuiltinSelection {
  bool prohibition_respected = true;
  bool obligation_discharged = true;
  bool no_reachable_conflict = true;
  bool tick_terminates = true;
  int obligation_deadline = 5;
};

/// The checked properties of a mission: user properties in order, then the built-ins.
struct PropertySet {
  std::vector<Property> properties;
  /// Per monitor counter (respond properties): its K, so counters range over 0..K+1.
  std::vector<int> counter_limits;

  std::size_t counter_count() const { return counter_limits.size(); }
};

/// Compiles user properties and adds the selected built-ins. Names must be unique and non-empty
/// (also against built-in names); `within` must be >= 0. Errors are located at the property.
logic::Result<PropertySet> compile_properties(const std::vector<PropertySource>& sources,
                                              const PropertyScope& scope,
                                              const BuiltinSelection& builtins);

/// Formula for one built-in over the actions of `policies` (exposed for tests and exporters).
Formula builtin_formula(BuiltinProperty builtin, const logic::PolicySet& policies,
                        bool response = false, int action = 0);

/// Writes a formula back in the property language (names resolved through `scope`).
std::string to_text(const Formula& formula, int node, const PropertyScope& scope);

}  // namespace pdbt::bt

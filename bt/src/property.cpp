// Evaluation, built-ins and compilation of mission properties (property.hpp).
#include "pdbt/bt/property.hpp"

#include <cctype>
#include <set>

#include "pdbt/bt/diagnostic_codes.hpp"
namespace pdbt::bt {

namespace {
bool compare(std::int32_t lhs, Compare op, std::int32_t rhs) {
  switch (op) {
    case Compare::Eq:
      return lhs == rhs;
    case Compare::Ne:
      return lhs != rhs;
    case Compare::Lt:
      return lhs < rhs;
    case Compare::Le:
      return lhs <= rhs;
    case Compare::Gt:
      return lhs > rhs;
    case Compare::Ge:
      return lhs >= rhs;
  }
  return false;
}

const char* compare_text(Compare op) {
  switch (op) {
    case Compare::Eq:
      return "==";
    case Compare::Ne:
      return "!=";
    case Compare::Lt:
      return "<";
    case Compare::Le:
      return "<=";
    case Compare::Gt:
      return ">";
    case Compare::Ge:
      return ">=";
  }
  return "?";
}

logic::ActionStatus status_at(const TickView& view, int action) {
  return (*view.statuses)[static_cast<std::size_t>(action)];
}
}  // namespace

bool evaluate_node(const Formula& formula, int index, const TickView& view) {
  const FormulaNode& node = formula.nodes[static_cast<std::size_t>(index)];
  using logic::ActionStatus;
  switch (node.op) {
    case FormulaOp::True:
      return true;
    case FormulaOp::False:
      return false;
    case FormulaOp::Atom:
      return (*view.facts)[static_cast<std::size_t>(node.index)];
    case FormulaOp::Forbidden:
      return status_at(view, node.index) == ActionStatus::Forbidden;
    case FormulaOp::Obliged:
      return status_at(view, node.index) == ActionStatus::Obliged;
    case FormulaOp::Permitted: {
      ActionStatus s = status_at(view, node.index);
      return s == ActionStatus::Permitted || s == ActionStatus::Obliged;
    }
    case FormulaOp::Conflict:
      return status_at(view, node.index) == ActionStatus::Conflict;
    case FormulaOp::AnyConflict:
      return view.any_conflict;
    case FormulaOp::Executing:
      return (*view.executing)[static_cast<std::size_t>(node.index)];
    case FormulaOp::NodeStatus:
      return compare(static_cast<std::int32_t>(view.node_status[node.index]), node.compare,
                     node.value);
    case FormulaOp::Ticks:
      return compare(view.tick, node.compare, node.value);
    case FormulaOp::Variable:
      return compare(view.blackboard[node.index], node.compare, node.value);
    case FormulaOp::TickEnded:
      return view.tick_ended;
    case FormulaOp::Not:
      return !evaluate_node(formula, node.lhs, view);
    case FormulaOp::And:
      return evaluate_node(formula, node.lhs, view) && evaluate_node(formula, node.rhs, view);
    case FormulaOp::Or:
      return evaluate_node(formula, node.lhs, view) || evaluate_node(formula, node.rhs, view);
    case FormulaOp::Implies:
      return !evaluate_node(formula, node.lhs, view) || evaluate_node(formula, node.rhs, view);
    case FormulaOp::Iff:
      return evaluate_node(formula, node.lhs, view) == evaluate_node(formula, node.rhs, view);
  }
  return false;
}

bool evaluate(const Formula& formula, const TickView& view) {
  return !formula.empty() && evaluate_node(formula, formula.root, view);
}

const char* to_string(PropertyForm form) {
  switch (form) {
    case PropertyForm::Always:
      return "always";
    case PropertyForm::Reachable:
      return "reachable";
    case PropertyForm::Respond:
      return "respond";
  }
  return "?";
}

const char* to_string(BuiltinProperty builtin) {
  switch (builtin) {
    case BuiltinProperty::None:
      return "none";
    case BuiltinProperty::ProhibitionRespected:
      return "prohibition-respected";
    case BuiltinProperty::ObligationDischarged:
      return "obligation-discharged";
    case BuiltinProperty::NoReachableConflict:
      return "no-reachable-conflict";
    case BuiltinProperty::TickTerminates:
      return "tick-terminates";
  }
  return "?";
}

namespace {

// A word the property lexer reads as one name (property_lexer.cpp): letters, digits, '_',
// and '.' before a letter; not an operator word.
bool is_name_token(const std::string& word) {
  auto start = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
  if (word.empty() || !start(word[0])) return false;
  for (std::size_t i = 1; i < word.size(); ++i) {
    const char c = word[i];
    const bool dot = c == '.' && i + 1 < word.size() && start(word[i + 1]);
    if (!dot && !std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return word != "not" && word != "and" && word != "or" && word != "true" && word != "false";
}

// How status() names node `index` so that the parser (resolve_node) finds it again: `root`, or
// its name attribute, or its ID, whichever resolves to it first; else its path.
std::string node_reference(const Tree& tree, int index) {
  if (index == 0) return "root";
  const Node& target = tree.nodes[static_cast<std::size_t>(index)];
  for (const auto& match : {&Node::name, &Node::id}) {
    const std::string& candidate = target.*match;
    if (!is_name_token(candidate) || candidate == "root") continue;
    // The parser tries name attributes, then IDs, then paths, and takes the first unique match.
    int resolved = -1;
    for (const auto& by : {&Node::name, &Node::id}) {
      int count = 0;
      for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
        if (tree.nodes[i].*by == candidate) resolved = static_cast<int>(i), ++count;
      }
      if (count == 1) break;
      resolved = -1;
      if (count > 1) break;
    }
    if (resolved == index) return candidate;
  }
  return target.path;
}

// How tightly an operator binds in the property grammar (property_parser.cpp): <-> loosest,
// then ->, |, &, !; everything else is an operand.
int binding_strength(FormulaOp op) {
  switch (op) {
    case FormulaOp::Iff:
      return 1;
    case FormulaOp::Implies:
      return 2;
    case FormulaOp::Or:
      return 3;
    case FormulaOp::And:
      return 4;
    case FormulaOp::Not:
      return 5;
    default:
      return 6;
  }
}

}  // namespace

std::string to_text(const Formula& formula, int index, const PropertyScope& scope) {
  const FormulaNode& node = formula.nodes[static_cast<std::size_t>(index)];
  auto action = [&] {
    return scope.policies ? scope.policies->actions[static_cast<std::size_t>(node.index)].name
                          : std::to_string(node.index);
  };
  // Parentheses only where the grammar needs them: the text nests no deeper than any text that
  // parses to this formula, so a formula at the nesting limit reads back. Chains of &, | and <->
  // are associative and a -> b -> c is (a & b) -> c, so an operand of its parent's operator
  // (the right one of ->) goes bare.
  auto wrap = [&](int child, bool bare_if_same) {
    const FormulaNode& c = formula.nodes[static_cast<std::size_t>(child)];
    std::string text = to_text(formula, child, scope);
    int s = binding_strength(c.op), parent = binding_strength(node.op);
    bool parens = s < parent || (s == parent && !bare_if_same);
    return parens ? "(" + text + ")" : text;
  };
  switch (node.op) {
    case FormulaOp::True:
      return "true";
    case FormulaOp::False:
      return "false";
    case FormulaOp::Atom:
      return scope.policies ? scope.policies->atoms[static_cast<std::size_t>(node.index)].name
                            : "atom" + std::to_string(node.index);
    case FormulaOp::Forbidden:
      return "forbidden(" + action() + ")";
    case FormulaOp::Obliged:
      return "obliged(" + action() + ")";
    case FormulaOp::Permitted:
      return "permitted(" + action() + ")";
    case FormulaOp::Conflict:
      return "conflict(" + action() + ")";
    case FormulaOp::AnyConflict:
      return "conflict()";
    case FormulaOp::Executing:
      return "executing(" + action() + ")";
    case FormulaOp::NodeStatus: {
      std::string name =
          scope.tree ? node_reference(*scope.tree, node.index) : std::to_string(node.index);
      return "status(" + name + ") " + compare_text(node.compare) + " " +
             to_string(static_cast<Status>(node.value));
    }
    case FormulaOp::Ticks:
      return std::string("ticks ") + compare_text(node.compare) + " " + std::to_string(node.value);
    case FormulaOp::Variable: {
      std::string name = "slot" + std::to_string(node.index);
      for (const auto& [var, slot] : scope.variables) {
        if (slot == node.index) name = var;
      }
      return name + " " + compare_text(node.compare) + " " + std::to_string(node.value);
    }
    case FormulaOp::TickEnded:
      return "tick-ended";
    case FormulaOp::Not:
      return "!" + wrap(node.lhs, false);
    case FormulaOp::And:
      return wrap(node.lhs, true) + " & " + wrap(node.rhs, true);
    case FormulaOp::Or:
      return wrap(node.lhs, true) + " | " + wrap(node.rhs, true);
    case FormulaOp::Implies:
      return wrap(node.lhs, false) + " -> " + wrap(node.rhs, true);
    case FormulaOp::Iff:
      return wrap(node.lhs, true) + " <-> " + wrap(node.rhs, true);
  }
  return "?";
}

std::string Property::description() const {
  switch (form) {
    case PropertyForm::Always:
      return "always " + formula.text;
    case PropertyForm::Reachable:
      return "reachable " + formula.text;
    case PropertyForm::Respond:
      return "respond " + formula.text + " with " + response.text + " within " +
             std::to_string(within);
  }
  return name;
}

namespace {
int push(Formula& f, FormulaNode node) {
  f.nodes.push_back(node);
  return static_cast<int>(f.nodes.size()) - 1;
}
int leaf(Formula& f, FormulaOp op, int index = 0) {
  return push(f, {op, Compare::Eq, index});
}
int binary(Formula& f, FormulaOp op, int lhs, int rhs) {
  return push(f, {op, Compare::Eq, 0, 0, lhs, rhs});
}
int negate(Formula& f, int child) {
  return push(f, {FormulaOp::Not, Compare::Eq, 0, 0, child});
}

// Actions that some policy can oblige (O x in a head): only those can need discharging.
std::vector<int> obligeable_actions(const logic::PolicySet& policies) {
  std::set<int> out;
  for (const auto& policy : policies.policies) {
    for (const auto& literal : policy.head) {
      if (literal.modality == logic::Modality::Obligation && literal.positive) {
        out.insert(literal.action);
      }
    }
  }
  return {out.begin(), out.end()};
}
}  // namespace

Formula builtin_formula(BuiltinProperty builtin, const logic::PolicySet& policies, bool response,
                        int action) {
  Formula f;
  const auto& actions = policies.actions;
  switch (builtin) {
    case BuiltinProperty::None:
      f.root = leaf(f, FormulaOp::True);
      break;
    case BuiltinProperty::ProhibitionRespected: {
      f.root = leaf(f, FormulaOp::True);
      for (std::size_t x = 0; x < actions.size(); ++x) {
        int both = binary(f, FormulaOp::And, leaf(f, FormulaOp::Executing, int(x)),
                          leaf(f, FormulaOp::Forbidden, int(x)));
        int clause = negate(f, both);
        f.root = x == 0 ? clause : binary(f, FormulaOp::And, f.root, clause);
      }
      f.text = "!(executing(x) & forbidden(x)) for every action x";
      break;
    }
    case BuiltinProperty::ObligationDischarged: {
      const std::string& name = actions[static_cast<std::size_t>(action)].name;
      if (!response) {
        f.root = leaf(f, FormulaOp::Obliged, action);
        f.text = "obliged(" + name + ")";
      } else {
        f.root = binary(f, FormulaOp::Or, leaf(f, FormulaOp::Executing, action),
                        negate(f, leaf(f, FormulaOp::Obliged, action)));
        f.text = "executing(" + name + ") | !obliged(" + name + ")";
      }
      break;
    }
    case BuiltinProperty::NoReachableConflict:
      f.root = negate(f, leaf(f, FormulaOp::AnyConflict));
      f.text = "!conflict()";
      break;
    case BuiltinProperty::TickTerminates:
      f.root = leaf(f, FormulaOp::TickEnded);
      f.text = "every tick ends";
      break;
  }
  return f;
}

namespace {
void add_builtins(const logic::PolicySet& policies, const BuiltinSelection& selection,
                  PropertySet& out) {
  auto add = [&](BuiltinProperty kind, PropertyForm form, std::string name) -> Property& {
    Property p;
    p.name = std::move(name);
    p.builtin = kind;
    p.form = form;
    p.formula = builtin_formula(kind, policies);
    out.properties.push_back(std::move(p));
    return out.properties.back();
  };
  if (selection.prohibition_respected) {
    add(BuiltinProperty::ProhibitionRespected, PropertyForm::Always, "prohibition-respected");
  }
  if (selection.obligation_discharged) {
    for (int x : obligeable_actions(policies)) {
      Property& p =
          add(BuiltinProperty::ObligationDischarged, PropertyForm::Respond,
              "obligation-discharged(" + policies.actions[static_cast<std::size_t>(x)].name + ")");
      p.formula = builtin_formula(BuiltinProperty::ObligationDischarged, policies, false, x);
      p.response = builtin_formula(BuiltinProperty::ObligationDischarged, policies, true, x);
      p.within = selection.obligation_deadline;
    }
  }
  if (selection.no_reachable_conflict) {
    add(BuiltinProperty::NoReachableConflict, PropertyForm::Always, "no-reachable-conflict");
  }
  if (selection.tick_terminates) {
    add(BuiltinProperty::TickTerminates, PropertyForm::Always, "tick-terminates");
  }
}

bool is_builtin_name(const std::string& name) {
  for (auto b : {BuiltinProperty::ProhibitionRespected, BuiltinProperty::ObligationDischarged,
                 BuiltinProperty::NoReachableConflict, BuiltinProperty::TickTerminates}) {
    if (name.rfind(to_string(b), 0) == 0) return true;
  }
  return false;
}
}  // namespace

logic::Result<PropertySet> compile_properties(const std::vector<PropertySource>& sources,
                                              const PropertyScope& scope,
                                              const BuiltinSelection& builtins) {
  logic::Result<PropertySet> result;
  PropertySet set;
  std::set<std::string> names;
  auto error = [&](const logic::SourceLocation& at, std::string message) {
    result.diagnostics.push_back(
        {logic::Severity::Error, at, std::move(message), {}, codes::kPropertyInvalid});
  };
  for (const auto& source : sources) {
    if (source.name.empty()) {
      error(source.location, "a property needs a non-empty \"name\"");
      continue;
    }
    if (is_builtin_name(source.name)) {
      error(source.location, "property name '" + source.name + "' is reserved for a built-in");
    } else if (!names.insert(source.name).second) {
      error(source.location, "property '" + source.name + "' is defined twice");
    }
    Property p;
    p.name = source.name;
    p.form = source.form;
    p.location = source.location;
    auto formula = parse_formula(source.formula, scope, source.formula_location);
    for (auto& d : formula.diagnostics) result.diagnostics.push_back(std::move(d));
    if (formula.value) p.formula = std::move(*formula.value);
    if (source.form == PropertyForm::Respond) {
      auto response = parse_formula(source.response, scope, source.response_location);
      for (auto& d : response.diagnostics) result.diagnostics.push_back(std::move(d));
      if (response.value) p.response = std::move(*response.value);
      if (source.within < 0) error(source.location, "\"within\" must be 0 or more ticks");
      if (source.within > 60000) error(source.location, "\"within\" is at most 60000 ticks");
      p.within = source.within;
    }
    set.properties.push_back(std::move(p));
  }
  if (scope.policies) add_builtins(*scope.policies, builtins, set);
  for (auto& p : set.properties) {
    if (p.form != PropertyForm::Respond) continue;
    p.counter = static_cast<int>(set.counter_limits.size());
    set.counter_limits.push_back(p.within);
  }
  if (!logic::has_errors(result.diagnostics)) result.value = std::move(set);
  return result;
}

}  // namespace pdbt::bt

// Bindings (leaf meanings) and the whole-mission loader.
#include <algorithm>
#include <set>

#include "mission_comparisons.hpp"
#include "number_resolve.hpp"
#include "pdbt/bt/diagnostic_codes.hpp"
#include "pdbt/bt/json_form.hpp"
#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/xml.hpp"
#include "pdbt/logic/parser.hpp"
#include "pdbt/logic/suggest.hpp"

namespace pdbt::bt {
namespace {

bool bindable(const Node& n) {
  return n.child_count == 0 && (n.kind == NodeKind::Action || n.kind == NodeKind::Condition ||
                                n.kind == NodeKind::OpaqueControl);
}

struct Applier {
  const Mission& mission;
  const logic::PolicySet& policies;
  Tree& tree;
  std::vector<logic::Diagnostic>& diags;

  void error(const char* code, const logic::SourceLocation& at, std::string message,
             std::string suggestion = {}) {
    diags.push_back({logic::Severity::Error, at, std::move(message), std::move(suggestion), code});
  }

  // "{port}" names the instance's port; anything else is literal.
  std::optional<std::string> resolve(const Node& node, const std::string& text,
                                     const logic::SourceLocation& at) {
    if (text.size() < 3 || text.front() != '{' || text.back() != '}') return text;
    std::string port = text.substr(1, text.size() - 2);
    const Port* p = node.port(port);
    if (!p) {
      std::vector<std::string> names;
      for (const auto& q : node.ports) names.push_back(q.name);
      error(codes::kMissionBinding, at, "node " + node.path + " has no port '" + port + "'",
            logic::closest_name(port, names));
      return std::nullopt;
    }
    if (p->is_key) {
      error(codes::kMissionBinding, at,
            "port '" + port + "' of " + node.path + " is the blackboard entry " + p->raw +
                ", not a literal: the binding cannot name a fixed atom or action through it");
      return std::nullopt;
    }
    return p->value;
  }

  void effect(const Node& node, const EffectSpec& spec, LeafBehavior& leaf) {
    if (auto atom = policies.find_atom(spec.target)) {
      if (!spec.value.is_boolean())
        return error(codes::kMissionBinding, spec.location,
                     "effect on atom '" + spec.target + "' must be true or false");
      leaf.effects.push_back({Effect::Atom, *atom, spec.value.get<bool>() ? 1 : 0});
      return;
    }
    const VariableSpec* var = mission.find_variable(spec.target);
    if (!var) {
      std::vector<std::string> names = policies.atom_names();
      for (const auto& v : mission.variables) names.push_back(v.name);
      return error(codes::kMissionUnknownName, spec.location,
                   "effect on '" + spec.target + "', which is neither an atom nor a variable",
                   logic::closest_name(spec.target, names));
    }
    std::int32_t value = 0;
    if (spec.value.is_number_integer()) {
      value = spec.value.get<std::int32_t>();
    } else if (spec.value.is_string()) {
      auto text = resolve(node, spec.value.get<std::string>(), spec.location);
      if (!text) return;
      auto it = std::find(var->values.begin(), var->values.end(), *text);
      if (it != var->values.end()) {
        value = static_cast<std::int32_t>(it - var->values.begin());
      } else {
        try {
          std::size_t used = 0;
          value = std::stoi(*text, &used);
          if (used != text->size()) throw std::invalid_argument(*text);
        } catch (...) {
          return error(
              codes::kMissionUnknownName, spec.location,
              "'" + *text + "' (for " + node.path + ") is not a value of '" + var->name + "'",
              logic::closest_name(*text, var->values));
        }
      }
    } else {
      return error(codes::kMissionBinding, spec.location,
                   "a variable effect sets a value name or an integer");
    }
    if (value < var->min || value > var->max)
      return error(codes::kMissionBinding, spec.location,
                   "value out of the range of '" + var->name + "'");
    auto slot = tree.find_key(var->name);
    if (slot) leaf.effects.push_back({Effect::Variable, *slot, value});
  }

  void set_number(const NumberSetSpec& spec, LeafBehavior& leaf) {
    auto n = policies.find_number(spec.number);
    if (!n) {
      std::vector<std::string> names;
      for (const auto& v : policies.numbers) names.push_back(v.name);
      return error(codes::kMissionUnknownName, spec.location,
                   "\"sets\" names '" + spec.number + "', which is not a declared number",
                   logic::closest_name(spec.number, names));
    }
    const logic::NumberVar& var = policies.numbers[static_cast<std::size_t>(*n)];
    if (!var.admits(spec.value))
      return error(codes::kMissionBinding, spec.location,
                   spec.value.to_decimal() + " is not a value of '" + var.name + "' (" +
                       logic::to_string(var.kind) +
                       (var.min ? " from " + var.min->to_decimal() : "") +
                       (var.max ? " to " + var.max->to_decimal() : "") + ")");
    if (!detail::find_number_dynamics(mission, var.name))
      return error(codes::kMissionBinding, spec.location,
                   "'" + var.name + "' is free (any value at each tick), so a value a leaf sets " +
                       "would be lost: hold it in \"environment\" ({ \"initial\": [lo, hi] })");
    leaf.sets.push_back({*n, spec.value});
  }

  void bind(Node& node, const BindingSpec& spec) {
    LeafBehavior leaf;
    leaf.bound = true;
    leaf.gated = spec.gated;
    leaf.outcomes = node.kind == NodeKind::Condition ? kConditionOutcomes : kAnyOutcome;
    if (spec.outcomes) leaf.outcomes = *spec.outcomes;
    if (!spec.performs.empty()) {
      auto name = resolve(node, spec.performs, spec.performs_location);
      if (!name) return;
      auto action = policies.find_action(*name);
      if (!action)
        return error(codes::kMissionUnknownName, spec.performs_location,
                     "unknown action '" + *name + "'",
                     logic::closest_name(*name, policies.action_names()));
      leaf.performs = *action;
    }
    if (!spec.reads.empty()) {
      if (spec.outcomes)
        return error(
            codes::kMissionBinding, spec.outcomes_location,
            "a binding that reads a fact has no outcomes: it returns SUCCESS iff the fact holds");
      auto name = resolve(node, spec.reads, spec.reads_location);
      if (!name) return;
      auto atom = policies.find_atom(*name);
      if (!atom && detail::reads_a_comparison(*name)) {
        // load_mission added the comparison to the policies; its name is normalised.
        auto expr = logic::parse_expression(*name, policies, spec.reads_location);
        if (expr.ok() && expr.value->op() == logic::Op::Atom) atom = expr.value->atom_index();
      }
      if (!atom)
        return error(codes::kMissionUnknownName, spec.reads_location,
                     "unknown atom '" + *name + "'",
                     logic::closest_name(*name, policies.atom_names()));
      leaf.reads = *atom;
    }
    for (const auto& e : spec.effects) effect(node, e, leaf);
    for (const auto& e : spec.sets) set_number(e, leaf);
    node.leaf = std::move(leaf);
  }

  void run() {
    std::set<std::string> used, unbound;
    std::vector<std::string> ids;
    for (Node& node : tree.nodes) {
      if (!bindable(node)) continue;
      ids.push_back(node.id);
      const BindingSpec* spec = mission.find_binding(node.id);
      if (spec) {
        used.insert(node.id);
        bind(node, *spec);
      } else if (unbound.insert(node.id).second) {
        diags.push_back({logic::Severity::Warning,
                         node.location,
                         "leaf '" + node.id + "' has no binding: it is opaque (any outcome)",
                         {},
                         codes::kLintUnboundLeaf});
      }
    }
    for (const auto& spec : mission.bindings) {
      if (!used.count(spec.node_id))
        diags.push_back({logic::Severity::Warning, spec.location,
                         "binding '" + spec.node_id + "' matches no leaf of the tree",
                         logic::closest_name(spec.node_id, ids), codes::kLintUnmatchedBinding});
    }
  }
};

template <class T>
bool absorb(logic::Result<T>& from, std::vector<logic::Diagnostic>& into) {
  into.insert(into.end(), from.diagnostics.begin(), from.diagnostics.end());
  return from.ok();
}

// The mission's "main_tree" replaces the file's main_tree_to_execute; a name the file does not
// define is an error at the key that lists the trees it does define.
bool choose_main_tree(const Mission& m, Document& doc, std::vector<logic::Diagnostic>& diags) {
  if (m.main_tree.empty()) return true;
  if (doc.find_tree(m.main_tree)) {
    doc.main_tree = m.main_tree;
    return true;
  }
  std::vector<std::string> ids;
  std::string listed;
  for (const TreeDefinition& t : doc.trees) {
    ids.push_back(t.id);
    listed += (listed.empty() ? "" : ", ") + t.id;
  }
  diags.push_back({logic::Severity::Error, m.main_tree_location,
                   "\"main_tree\" names '" + m.main_tree + "', which " + m.tree +
                       " does not define; its <BehaviorTree>s are: " + listed,
                   logic::closest_name(m.main_tree, ids), codes::kMissionUnknownName});
  return false;
}

}  // namespace

void apply_bindings(const Mission& mission, const logic::PolicySet& policies, Tree& tree,
                    std::vector<logic::Diagnostic>& diagnostics) {
  Applier{mission, policies, tree, diagnostics}.run();
}

PropertyScope LoadedMission::property_scope() const {
  PropertyScope scope;
  scope.policies = &policies;
  scope.tree = &tree;
  for (std::size_t i = 0; i < mission.variables.size(); ++i)
    scope.variables.emplace_back(mission.variables[i].name, static_cast<int>(i));
  for (const auto& v : mission.variables) {
    for (std::size_t i = 0; i < v.values.size(); ++i)
      scope.enums.emplace_back(v.values[i], static_cast<std::int32_t>(i));
  }
  return scope;
}

logic::Result<LoadedMission> load_mission(const std::string& path,
                                          const std::string& tree_override) {
  logic::Result<LoadedMission> result;
  auto document = logic::read_json_file(path, result.diagnostics);
  if (!document) return result;
  return load_mission(std::move(document), tree_override);
}

logic::Result<LoadedMission> load_mission(std::shared_ptr<const logic::JsonDocument> document,
                                          const std::string& tree_override) {
  logic::Result<LoadedMission> result;
  auto& diags = result.diagnostics;
  auto mission = load_mission_document(std::move(document));
  if (!absorb(mission, diags)) return result;
  LoadedMission lm;
  lm.mission = std::move(*mission.value);
  if (!tree_override.empty()) lm.mission.tree = tree_override;
  const Mission& m = lm.mission;
  if (!m.policies.empty()) {
    auto policies = logic::parse_policy_file(m.policies);
    if (!absorb(policies, diags)) return result;
    lm.policies = std::move(*policies.value);
  }
  detail::add_mission_comparisons(m, lm.policies, diags);
  auto doc = m.tree.size() >= 5 && m.tree.compare(m.tree.size() - 5, 5, ".json") == 0
                 ? load_json_file(m.tree)
                 : load_xml_file(m.tree, XmlLoadOptions{m.dir, 16});
  if (!absorb(doc, diags)) return result;
  lm.document = std::move(*doc.value);
  if (!choose_main_tree(m, lm.document, diags)) return result;
  BuildOptions options;
  options.tick_period_ms = m.tick_period_ms;
  options.nav2 = m.nav2;
  options.tick_mode = m.tick_mode;
  options.symbols = &lm.policies;
  for (const auto& v : m.variables) {
    options.root_keys.emplace_back(v.name, v.initial);
    for (std::size_t i = 0; i < v.values.size(); ++i) {
      for (const auto& [name, value] : options.enums) {
        if (name == v.values[i] && value != static_cast<std::int32_t>(i))
          diags.push_back({logic::Severity::Error,
                           v.location,
                           "value '" + name +
                               "' stands at different positions in two variables; scripts could "
                               "not tell them apart",
                           {},
                           codes::kMissionShape});
      }
      options.enums.emplace_back(v.values[i], static_cast<std::int32_t>(i));
    }
  }
  auto tree = build_tree(lm.document, options);
  if (!absorb(tree, diags)) return result;
  lm.tree = std::move(*tree.value);
  lm.numbers = detail::resolve_number_dynamics(m, lm.policies, diags);
  apply_bindings(m, lm.policies, lm.tree, diags);
  lm.dynamics.assign(lm.policies.atoms.size(), Dynamics::Free);
  for (std::size_t i = 0; i < m.environment.size(); ++i) {
    const auto& [atom, dynamics] = m.environment[i];
    auto index = lm.policies.find_atom(atom);
    if (!index && lm.policies.find_number(atom)) {
      if (dynamics != Dynamics::Free)
        diags.push_back({logic::Severity::Error,
                         m.environment_locations[i],
                         "'" + atom + "' is a number: it is \"free\" or held, " +
                             "{ \"decreasing\": [a, b], \"initial\": [lo, hi] }",
                         {},
                         codes::kMissionBinding});
      continue;
    }
    if (!index) {
      diags.push_back(
          {logic::Severity::Error, m.environment_locations[i], "unknown atom '" + atom + "'",
           logic::closest_name(atom, lm.policies.atom_names()), codes::kMissionUnknownName});
      continue;
    }
    lm.dynamics[static_cast<std::size_t>(*index)] = dynamics;
  }
  lm.atom_probabilities.assign(lm.policies.atoms.size(), std::nullopt);
  for (const AtomProbability& a : m.atom_probabilities) {
    auto index = lm.policies.find_atom(a.atom);
    if (!index) {
      diags.push_back({logic::Severity::Error, a.location, "unknown atom '" + a.atom + "'",
                       logic::closest_name(a.atom, lm.policies.atom_names()),
                       codes::kMissionUnknownName});
      continue;
    }
    lm.atom_probabilities[static_cast<std::size_t>(*index)] = a.p;
  }
  if (!logic::has_errors(diags)) result.value = std::move(lm);
  return result;
}

}  // namespace pdbt::bt

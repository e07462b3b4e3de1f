#pragma once
// A small mission assembled in code: policies, an inline tree whose leaves get bindings by
// name attribute, dynamics per atom and properties.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>

#include "pdbt/bt/property.hpp"
#include "pdbt/bt/tree.hpp"
#include "pdbt/bt/xml.hpp"
#include "pdbt/logic/parser.hpp"
#include "pdbt/mc/explicit.hpp"
#include "pdbt/mc/model.hpp"

namespace pdbt::mc::test {

struct LeafSpec {
  std::string performs;  // action name, empty: none
  bt::StatusMask outcomes = bt::kAnyOutcome;
  std::string reads;  // atom name, empty: none
  bool gated = true;
  std::vector<std::pair<std::string, bool>> effects;  // atom := value on SUCCESS
};

struct TestMission {
  logic::PolicySet policies;
  bt::Tree tree;
  bt::PropertySet properties;
  std::shared_ptr<McModel> model;
  bt::PropertyScope scope;
  bool ok = false;

  TestMission(const std::string& policy_text, const std::string& body,
              const std::map<std::string, LeafSpec>& leaves,
              const std::map<std::string, Dynamics>& dynamics,
              const std::vector<bt::PropertySource>& sources, bt::BuiltinSelection builtins = {},
              bool repeat = false) {
    auto p = logic::parse_policy_text(policy_text, "test.policy");
    for (auto& d : p.diagnostics) ADD_FAILURE() << logic::format(d);
    if (!p.ok()) return;
    policies = *p.value;
    auto doc = bt::load_xml_text(
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">" + body + "</BehaviorTree></root>",
        "test.xml");
    for (auto& d : doc.diagnostics) ADD_FAILURE() << logic::format(d);
    if (!doc.ok()) return;
    bt::BuildOptions options;
    options.nav2 = bt::Nav2Distribution::Main;  // generated bodies use RoundRobin's wrap_around
    auto t = bt::build_tree(*doc.value, options);
    for (auto& d : t.diagnostics) {
      if (d.severity == logic::Severity::Error) ADD_FAILURE() << logic::format(d);
    }
    if (!t.ok()) return;
    tree = *t.value;
    for (auto& node : tree.nodes) {
      auto it = leaves.find(node.name);
      if (it == leaves.end() || !node.is_leaf()) continue;
      const LeafSpec& s = it->second;
      node.leaf.bound = true;
      node.leaf.performs = s.performs.empty() ? -1 : *policies.find_action(s.performs);
      node.leaf.reads = s.reads.empty() ? -1 : *policies.find_atom(s.reads);
      node.leaf.outcomes = s.reads.empty() ? s.outcomes : bt::kConditionOutcomes;
      node.leaf.gated = s.gated;
      for (const auto& [atom, value] : s.effects) {
        node.leaf.effects.push_back({bt::Effect::Atom, *policies.find_atom(atom), value ? 1 : 0});
      }
    }
    scope.policies = &policies;
    scope.tree = &tree;
    auto props = bt::compile_properties(sources, scope, builtins);
    for (auto& d : props.diagnostics) ADD_FAILURE() << logic::format(d);
    if (!props.ok()) return;
    properties = *props.value;
    McSpec spec;
    spec.tree = &tree;
    spec.policies = &policies;
    spec.properties = &properties;
    spec.repeat = repeat;
    spec.dynamics.assign(policies.atoms.size(), Dynamics::Never);
    for (const auto& [atom, d] : dynamics) spec.dynamics[*policies.find_atom(atom)] = d;
    auto m = McModel::create(spec);
    for (auto& d : m.diagnostics) ADD_FAILURE() << logic::format(d);
    if (!m.ok()) return;
    model = *m.value;
    ok = true;
  }

  int property(const std::string& name) const {
    for (std::size_t i = 0; i < properties.properties.size(); ++i) {
      if (properties.properties[i].name == name) return static_cast<int>(i);
    }
    ADD_FAILURE() << "no property " << name;
    return 0;
  }
};

inline bt::PropertySource always(std::string name, std::string formula) {
  bt::PropertySource s;
  s.name = std::move(name);
  s.formula = std::move(formula);
  return s;
}
inline bt::PropertySource reachable(std::string name, std::string formula) {
  bt::PropertySource s = always(std::move(name), std::move(formula));
  s.form = bt::PropertyForm::Reachable;
  return s;
}
inline bt::PropertySource respond(std::string name, std::string p, std::string q, int k) {
  bt::PropertySource s = always(std::move(name), std::move(p));
  s.form = bt::PropertyForm::Respond;
  s.response = std::move(q);
  s.within = k;
  return s;
}
inline bt::BuiltinSelection no_builtins() {
  return {false, false, false, false, 5};
}

}  // namespace pdbt::mc::test

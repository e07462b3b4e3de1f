// The typed blackboard slots of a tree (tree.hpp key_typed): what scripts read and write gets
// BT.CPP's entry types (script.hpp); every other slot stays one 32-bit word, so trees without
// scripts keep their state as small as before.
#include "builder.hpp"

namespace pdbt::bt::detail {

namespace {

std::vector<int> scripts_of(const Node& n) {
  std::vector<int> out;
  for (int s : n.pre) out.push_back(s);
  for (int s : n.post) out.push_back(s);
  if (has_script_param(n.kind)) out.push_back(n.params[0]);
  std::erase_if(out, [](int s) { return s < 0; });
  return out;
}

}  // namespace

void Builder::type_slots() {
  Tree& t = *tree_;
  t.enums = options_.enums;
  for (std::size_t i = 0; i < t.nodes.size(); ++i) {
    for (int s : scripts_of(t.nodes[i])) t.scripts[static_cast<std::size_t>(s)].owner = int(i);
  }
  t.key_typed.assign(t.keys.size(), -1);
  const int mission_variables = static_cast<int>(options_.root_keys.size());
  auto type = [&](int slot) {
    auto i = static_cast<std::size_t>(slot);
    if (slot < mission_variables || t.key_typed[i] >= 0) return;
    t.key_typed[i] = static_cast<int>(t.type_init.size() / 2);
    ScriptType initial = ScriptType::Absent;
    // BT.CPP gives a SubTree's literal port to the subtree as a string entry.
    if (auto lit = literal_slots_.find(slot); lit != literal_slots_.end()) {
      initial = ScriptType::Str;
      t.key_init[i] = intern(lit->second);
    }
    t.type_init.push_back(static_cast<std::int32_t>(initial));
    t.type_init.push_back(0);
  };
  for (const Script& s : t.scripts) {
    for (int slot : s.reads) type(slot);
    for (int slot : s.writes) type(slot);
  }
  // SetBlackboard stores its literal value as a string (BT.CPP's Any(value_str)).
  for (Node& n : t.nodes) {
    if (n.kind != NodeKind::SetBlackboard || n.params[1] != 0) continue;
    if (t.key_typed[static_cast<std::size_t>(n.params[0])] < 0) continue;
    if (const Port* value = n.port("value")) n.params[2] = intern(value->value);
  }
}

}  // namespace pdbt::bt::detail

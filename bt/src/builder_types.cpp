// The typed blackboard slots of a tree (tree.hpp key_typed): what scripts read and write gets
// BT.CPP's entry types (script.hpp); every other slot stays one 32-bit word, so trees without
// scripts keep their state as small as before.
#include "builder.hpp"
#include "loop_queue.hpp"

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

bool is_loop_queue_slot(const Tree& t, int slot) {
  for (const LoopQueue& q : t.loops) {
    if (q.queue_slot == slot) return true;
  }
  return false;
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
  auto type = [&](int slot, ScriptType initial) {
    auto i = static_cast<std::size_t>(slot);
    if (slot < mission_variables || t.key_typed[i] >= 0) return;
    t.key_typed[i] = static_cast<int>(t.type_init.size() / 2);
    // BT.CPP gives a SubTree's literal port to the subtree as a string entry.
    if (auto lit = literal_slots_.find(slot); lit != literal_slots_.end()) {
      initial = ScriptType::Str;
      t.key_init[i] = intern(lit->second);
    }
    t.type_init.push_back(static_cast<std::int32_t>(initial));
    t.type_init.push_back(0);
  };
  const bool split_strings =
      type_loop_slots(mission_variables, [&](int slot) { type(slot, ScriptType::Empty); });
  type_watched_slots(mission_variables, [&](int slot) { type(slot, ScriptType::Absent); });
  // A parameter read from the blackboard (params.cpp literal_or_key) is missing until written:
  // an opaque leaf's output port does not write it.
  for (const Node& n : t.nodes) {
    const bool reads_parameter = n.kind == NodeKind::Repeat ||
                                 n.kind == NodeKind::RetryUntilSuccessful ||
                                 n.kind == NodeKind::RunOnce;
    if (reads_parameter && n.params[1] > 0) type(n.params[1] - 1, ScriptType::Absent);
  }
  for (const Script& s : t.scripts) {
    for (int slot : s.reads) type(slot, ScriptType::Absent);
    for (int slot : s.writes) type(slot, ScriptType::Absent);
  }
  for (Node& n : t.nodes) {
    if (n.kind != NodeKind::SetBlackboard || n.params[1] != 0) continue;
    if (t.key_typed[static_cast<std::size_t>(n.params[0])] < 0) continue;
    // BT.CPP parses the literal with the converter of the entry's declared type; a Loop's
    // queue port declares it without one, so the entry is left empty.
    if (is_loop_queue_slot(t, n.params[0])) {
      n.params[1] = 2;
      continue;
    }
    // SetBlackboard stores its literal value as a string (BT.CPP's Any(value_str)).
    if (const Port* value = n.port("value")) n.params[2] = intern(value->value);
  }
  // A LoopString reading its queue from the blackboard splits whichever string is there; the
  // executor finds each part's handle (the tree is immutable while it runs).
  for (std::size_t i = 0, n = split_strings ? t.strings.size() : 0; i < n; ++i) {
    const std::string text = t.strings[i];
    for (std::string_view part : split_queue(text)) intern(std::string(part));
  }
}

// A Loop's queue and value ports create their entries when the tree is built (empty until
// written), as BT.CPP creates the entries of remapped ports. A mission variable stays a 32-bit
// integer: only LoopInt and LoopBool may write it. True when a LoopString reads a blackboard
// queue.
bool Builder::type_loop_slots(int mission_variables, const std::function<void(int)>& type) {
  Tree& t = *tree_;
  bool string_queue_from_blackboard = false;
  for (const Node& n : t.nodes) {
    if (!is_queue_loop(n.kind)) continue;
    const LoopQueue& q = t.loops[static_cast<std::size_t>(n.params[0])];
    if (q.queue_slot >= 0) type(q.queue_slot);
    if (q.queue_slot >= 0 && n.kind == NodeKind::LoopString) string_queue_from_blackboard = true;
    if (q.value_slot < 0) continue;
    if (q.value_slot < mission_variables &&
        (n.kind == NodeKind::LoopDouble || n.kind == NodeKind::LoopString))
      error(codes::kTreePort, n.location,
            "'" + n.id + "' writes its elements into the mission variable '" +
                t.keys[static_cast<std::size_t>(q.value_slot)] +
                "', which pdbt keeps a 32-bit integer");
    type(q.value_slot);
  }
  return string_queue_from_blackboard;
}

// The entries UnsetBlackboard removes and the ones whose updates a node watches must be able
// not to exist (typed slots); a watched one also gets an update-sequence word. Mission variables
// always exist and their changes are not counted: watching or unsetting one is refused.
void Builder::type_watched_slots(int mission_variables, const std::function<void(int)>& type) {
  Tree& t = *tree_;
  t.key_sequence.assign(t.keys.size(), -1);
  for (const Node& n : t.nodes) {
    const bool watches = watches_entry(n.kind);
    if (!watches && n.kind != NodeKind::UnsetBlackboard) continue;
    const int slot = n.params[0];
    if (slot < 0) continue;
    if (slot < mission_variables) {
      error(codes::kTreePort, n.location,
            "'" + n.id + "' " + (watches ? "watches" : "removes") + " the mission variable '" +
                t.keys[static_cast<std::size_t>(slot)] +
                "', which pdbt keeps as one 32-bit integer that always exists");
      continue;
    }
    type(slot);
    int& sequence = t.key_sequence[static_cast<std::size_t>(slot)];
    if (watches && sequence < 0) sequence = t.sequence_words++;
  }
}

}  // namespace pdbt::bt::detail

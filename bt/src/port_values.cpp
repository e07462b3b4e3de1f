// The ports BT.CPP reads from the blackboard on every tick (RunOnce's then_skip, Repeat's
// num_cycles, RetryUntilSuccessful's num_attempts): getInput<T> converts the entry's Any as
// Any::cast<T> does.
#include <cmath>
#include <limits>

#include "executor_context.hpp"
#include "loop_queue.hpp"

namespace pdbt::bt::detail {

bool blackboard_int(Context& c, int slot, std::int32_t& out) {
  const ScriptBlackboard entries = c.script_blackboard();
  const ScriptValue v = entries.get(slot);
  constexpr double lo = std::numeric_limits<std::int32_t>::min();
  constexpr double hi = std::numeric_limits<std::int32_t>::max();
  switch (v.type) {
    case ScriptType::Int:
      if (v.i < std::int64_t(lo) || v.i > std::int64_t(hi)) return false;
      out = static_cast<std::int32_t>(v.i);
      return true;
    case ScriptType::Real:  // a double converts only without truncation
      if (std::floor(v.d) != v.d || v.d < lo || v.d > hi) return false;
      out = static_cast<std::int32_t>(v.d);
      return true;
    case ScriptType::Str: {
      const std::string& text = c.tree->strings[static_cast<std::size_t>(v.i - Tree::kStringBase)];
      ScriptValue parsed;
      std::string why;
      if (!queue_number(NodeKind::LoopInt, text, parsed, why)) return false;
      out = static_cast<std::int32_t>(parsed.i);
      return true;
    }
    case ScriptType::Absent:
    case ScriptType::Empty:
      break;
  }
  return false;
}

bool blackboard_bool(Context& c, int slot, bool& out) {
  const ScriptBlackboard entries = c.script_blackboard();
  const ScriptValue v = entries.get(slot);
  if (v.type == ScriptType::Str) {
    const std::string& text = c.tree->strings[static_cast<std::size_t>(v.i - Tree::kStringBase)];
    ScriptValue parsed;
    std::string why;
    if (!queue_number(NodeKind::LoopBool, text, parsed, why)) return false;
    out = parsed.i != 0;
    return true;
  }
  std::string error;
  const bool truth = script_truth(v, error);
  if (!error.empty()) return false;
  out = truth;
  return true;
}

}  // namespace pdbt::bt::detail

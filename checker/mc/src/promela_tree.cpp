// The tick of a bt::Tree in Promela (promela_writer.hpp): BT.CPP's executeTick / haltNode
// wrappers (bt/src/executor.cpp) and the leaves; controls and decorators in
// promela_nodes.cpp. Each node's tick is an inline `exec_N` expanded exactly once (loops of
// the executor are Promela `do` loops), so the model grows linearly with the tree.
#include <algorithm>
#include <bit>
#include <cctype>
#include <map>

#include "pdbt/logic/diagnostic.hpp"
#include "promela_writer.hpp"

namespace pdbt::mc::promela {

using bt::NodeCategory;
using bt::NodeKind;
using bt::Status;

void Code::line(const std::string& text) {
  text_.append(static_cast<std::size_t>(2 * depth_), ' ');
  text_ += text;
  text_ += '\n';
}
void Code::open(const std::string& text) {
  line(text);
  ++depth_;
}
void Code::close(const std::string& text) {
  --depth_;
  line(text);
}

int bits_for_value(long long max_value) {
  if (max_value <= 1) return 1;
  return static_cast<int>(std::bit_width(static_cast<unsigned long long>(max_value)));
}

std::string comment_text(std::string_view text) {
  std::string out = logic::printable(text);
  for (std::size_t at = out.find("*/"); at != std::string::npos; at = out.find("*/", at + 3))
    out.replace(at, 2, "*\\/");
  return out;
}

namespace {

std::string num(long long v) {
  return std::to_string(v);
}
std::string node_var(const char* prefix, int n) {
  return prefix + num(n);
}

// The largest value of each memory word of a node (bt::memory_maxima). A word without a bound
// only belongs to kinds whose unbounded form the export rejects before it declares anything;
// it gets one value bit, as it always did.
std::vector<long long> promela_memory_maxima(const bt::Node& n) {
  std::vector<long long> maxima;
  for (std::int64_t m : bt::memory_maxima(n)) maxima.push_back(m < 0 ? 1 : m);
  return maxima;
}

bool is_leaf_kind(const bt::Node& n) {
  auto cat = bt::kind_info(n.kind).category;
  if (cat == NodeCategory::Control) return n.kind == NodeKind::OpaqueControl;
  if (cat == NodeCategory::Decorator || cat == NodeCategory::SubTree) return n.child_count == 0;
  return true;
}

const char* status_name(Status s) {
  switch (s) {
    case Status::Idle:
      return "IDLE";
    case Status::Running:
      return "RUN";
    case Status::Success:
      return "SUCC";
    case Status::Failure:
      return "FAIL";
    case Status::Skipped:
      return "SKIP";
  }
  return "IDLE";
}

}  // namespace

TreeWriter::TreeWriter(const bt::Tree& tree, std::vector<bool> persistent, std::vector<bool> held)
    : tree_(tree),
      persistent_(std::move(persistent)),
      held_(std::move(held)),
      written_slot_(tree.keys.size(), false) {
  for (const bt::Node& n : tree_.nodes) {
    for (const bt::Effect& e : n.leaf.effects) {
      if (e.target == bt::Effect::Variable) written_slot_[static_cast<std::size_t>(e.index)] = true;
    }
    if (n.kind == NodeKind::SetBlackboard)
      written_slot_[static_cast<std::size_t>(n.params[0])] = true;
  }
}

std::vector<logic::Diagnostic> TreeWriter::check() const {
  std::vector<logic::Diagnostic> out;
  auto refuse = [&](const bt::Node& n, const std::string& why) {
    out.push_back({logic::Severity::Error,
                   n.location,
                   "promela export: node '" + n.path + "': " + why,
                   {},
                   codes::kPromelaUnsupported});
  };
  // BT.CPP's typed script values (doubles, 64-bit integers, entry types, throws) have no
  // Promela encoding.
  auto refuse_script = [&](const bt::Node& n, int s) {
    refuse(n, "script '" + tree_.scripts[static_cast<std::size_t>(s)].text +
                  "' is not translated to Promela (BT.CPP's typed script values)");
  };
  for (const bt::Node& n : tree_.nodes) {
    for (int s : n.pre)
      if (s >= 0) refuse_script(n, s);
    for (int s : n.post)
      if (s >= 0) refuse_script(n, s);
    if (bt::has_script_param(n.kind) && n.params[0] >= 0) refuse_script(n, n.params[0]);
    if ((n.kind == NodeKind::Repeat || n.kind == NodeKind::RetryUntilSuccessful) &&
        n.params[0] < 0 && n.child_count == 1)
      refuse(n,
             "a loop without a bound has a counter that grows forever; give num_cycles / "
             "num_attempts a value >= 0");
    if (bt::is_queue_loop(n.kind))
      refuse(n, std::string("node kind ") + bt::kind_info(n.kind).name +
                    ": its queue elements are BT.CPP typed values (integers, reals, strings from a "
                    "queue that may be read from the blackboard); the export does not translate "
                    "it");
    if ((n.kind == NodeKind::Repeat || n.kind == NodeKind::RetryUntilSuccessful ||
         n.kind == NodeKind::RunOnce) &&
        n.params[1] > 0)
      refuse(n, std::string("node kind ") + bt::kind_info(n.kind).name +
                    " reads its parameter from the blackboard on every tick; the export "
                    "translates literal parameters only");
    if (bt::watches_entry(n.kind))
      refuse(n, std::string("node kind ") + bt::kind_info(n.kind).name +
                    ": it compares a blackboard entry's count of writes (BT.CPP's "
                    "Entry::sequence_id), a counter without bound; the export does not "
                    "translate it");
    if (n.kind == NodeKind::UnsetBlackboard)
      refuse(n,
             "node kind UnsetBlackboard: it removes a blackboard entry; the export does not "
             "translate entries that may not exist");
    if (n.kind == NodeKind::TryCatch && n.params[0])
      refuse(n,
             "TryCatch with catch_on_halt=\"true\" ticks its catch child while halting; the "
             "export does not translate it");
  }
  return out;
}

std::string TreeWriter::temp(const char* prefix, int n) {
  std::string name = node_var(prefix, n);
  temps_.insert(name);
  return name;
}

std::string TreeWriter::mem(int n, int j) const {
  return "m_" + num(n) + "_" + num(j);
}

std::string TreeWriter::slot(int s) const {
  if (written_slot_[static_cast<std::size_t>(s)]) return "b_" + num(s);
  return num(tree_.key_init[static_cast<std::size_t>(s)]);
}

void TreeWriter::ret(Code& c, int n, const std::string& value) {
  c.line("r_" + num(n) + " = " + value + ";");
  c.line("goto x_" + num(n) + ";");
}

void TreeWriter::fail(Code& c, int n) {
  c.line("err = 1;");
  ret(c, n, "FAIL");
}

void TreeWriter::reset_children(Code& c, int n, int from) {
  for (int i = from; i < node(n).child_count; ++i) c.line("reset_" + num(child(n, i)) + "();");
}

// Context::halt_node: reset the children, the kind's memory, IDLE.
void TreeWriter::halt(Code& c, int n) {
  const bt::Node& nd = node(n);
  reset_children(c, n);
  if (bt::halt_clears_memory(nd.kind)) {
    auto maxima = promela_memory_maxima(nd);
    for (std::size_t j = 0; j < maxima.size(); ++j) c.line(mem(n, static_cast<int>(j)) + " = 0;");
  }
  c.line("s_" + num(n) + " = IDLE;");
}

void TreeWriter::exec_indexed(Code& c, int n, const std::string& index, const std::string& var,
                              int first) {
  c.open("if");
  for (int i = first; i < node(n).child_count; ++i) {
    int k = child(n, i);
    c.open(":: " + index + " == " + num(i) + " ->");
    c.line("exec_" + num(k) + "();");
    c.line(var + " = r_" + num(k) + ";");
    c.close("");
  }
  c.close("fi;");
}

// Context::execute: the kind's tick, IDLE as an error, the stored status, and
// DecoratorNode::executeTick's reset of a completed child.
void TreeWriter::exec(Code& c, int n) {
  const bt::Node& nd = node(n);
  const std::string r = "r_" + num(n);
  tick_kind(c, n);
  c.line("x_" + num(n) + ":");
  c.line("if :: " + r + " == IDLE -> err = 1; " + r + " = FAIL :: else -> skip fi;");
  c.line("if :: " + r + " != SKIP -> s_" + num(n) + " = " + r + " :: else -> skip fi;");
  auto cat = bt::kind_info(nd.kind).category;
  if ((cat == NodeCategory::Decorator || cat == NodeCategory::SubTree) && nd.child_count == 1) {
    std::string s = "s_" + num(child(n, 0));
    c.line("if :: " + s + " == SUCC || " + s + " == FAIL -> " + s + " = IDLE :: else -> skip fi;");
  }
}

void TreeWriter::tick_kind(Code& c, int n) {
  const bt::Node& nd = node(n);
  if (is_leaf_kind(nd)) return leaf(c, n);
  if (bt::kind_info(nd.kind).category == NodeCategory::Control) {
    switch (nd.kind) {
      case NodeKind::Sequence:
        return ordered(c, n, false, false);
      case NodeKind::SequenceWithMemory:
        return ordered(c, n, false, true);
      case NodeKind::Fallback:
        return ordered(c, n, true, false);
      case NodeKind::ReactiveSequence:
        return reactive(c, n, true);
      case NodeKind::ReactiveFallback:
        return reactive(c, n, false);
      case NodeKind::Parallel:
        return parallel(c, n);
      case NodeKind::ParallelAll:
        return parallel_all(c, n);
      case NodeKind::IfThenElse:
        return if_then_else(c, n);
      case NodeKind::WhileDoElse:
        return while_do_else(c, n);
      case NodeKind::PipelineSequence:
        return pipeline(c, n);
      case NodeKind::RecoveryNode:
        return recovery(c, n);
      case NodeKind::RoundRobin:
        return round_robin(c, n);
      case NodeKind::AsyncSequence:
        return ordered(c, n, false, false, true);
      case NodeKind::AsyncFallback:
        return ordered(c, n, true, false, true);
      case NodeKind::Switch2:
      case NodeKind::Switch3:
      case NodeKind::Switch4:
      case NodeKind::Switch5:
      case NodeKind::Switch6:
        return switch_node(c, n);
      case NodeKind::TryCatch:
        return try_catch(c, n);
      case NodeKind::Inverter:
      case NodeKind::ForceSuccess:
      case NodeKind::ForceFailure:
      case NodeKind::Repeat:
      case NodeKind::RetryUntilSuccessful:
      case NodeKind::KeepRunningUntilFailure:
      case NodeKind::RunOnce:
      case NodeKind::Delay:
      case NodeKind::Timeout:
      case NodeKind::Precondition:
      case NodeKind::SubTree:
      case NodeKind::BlackboardCheck:
      case NodeKind::LoopInt:
      case NodeKind::LoopDouble:
      case NodeKind::LoopString:
      case NodeKind::LoopBool:
      case NodeKind::SkipUnlessUpdated:
      case NodeKind::WaitValueUpdate:
      case NodeKind::WasEntryUpdated:
      case NodeKind::UnsetBlackboard:
      case NodeKind::RateController:
      case NodeKind::DistanceController:
      case NodeKind::SpeedController:
      case NodeKind::GoalUpdatedController:
      case NodeKind::GoalUpdater:
      case NodeKind::PathLongerOnApproach:
      case NodeKind::SingleTrigger:
      case NodeKind::AlwaysSuccess:
      case NodeKind::AlwaysFailure:
      case NodeKind::Script:
      case NodeKind::ScriptCondition:
      case NodeKind::SetBlackboard:
      case NodeKind::Sleep:
      case NodeKind::Action:
      case NodeKind::Condition:
      case NodeKind::OpaqueControl:
        return fail(c, n);  // "not a control node"
    }
  }
  decorator(c, n);
}

// bt/src/leaves.cpp tick_leaf.
void TreeWriter::leaf(Code& c, int n) {
  const bt::Node& nd = node(n);
  switch (nd.kind) {
    case NodeKind::AlwaysSuccess:
    case NodeKind::Script:  // without code (check() refuses code)
      return ret(c, n, "SUCC");
    case NodeKind::AlwaysFailure:
    case NodeKind::ScriptCondition:
      return ret(c, n, "FAIL");
    case NodeKind::SetBlackboard:
      c.line("b_" + num(nd.params[0]) + " = " +
             (nd.params[1] ? slot(nd.params[2]) : num(nd.params[2])) + ";");
      return ret(c, n, "SUCC");
    case NodeKind::Sleep: {
      const std::string ticks = num(nd.params[0]);
      if (tree_.wake_words && nd.params[0] > 0) {  // sleep_node.cpp's timer callback
        const std::string fired = temp("k_", n);
        timer(c, n, fired);
        c.line("if :: " + fired + " -> " + wake_up() + ":: else -> skip fi;");
      } else {
        timer(c, n, "");
      }
      c.line("if :: " + mem(n, 1) + " < " + ticks + " -> r_" + num(n) + " = RUN; goto x_" + num(n) +
             " :: else -> skip fi;");
      c.line(mem(n, 0) + " = 0;");
      return ret(c, n, "SUCC");
    }
    case NodeKind::Sequence:
    case NodeKind::SequenceWithMemory:
    case NodeKind::ReactiveSequence:
    case NodeKind::Fallback:
    case NodeKind::ReactiveFallback:
    case NodeKind::Parallel:
    case NodeKind::ParallelAll:
    case NodeKind::IfThenElse:
    case NodeKind::WhileDoElse:
    case NodeKind::PipelineSequence:
    case NodeKind::RecoveryNode:
    case NodeKind::RoundRobin:
    case NodeKind::Inverter:
    case NodeKind::ForceSuccess:
    case NodeKind::ForceFailure:
    case NodeKind::Repeat:
    case NodeKind::RetryUntilSuccessful:
    case NodeKind::KeepRunningUntilFailure:
    case NodeKind::RunOnce:
    case NodeKind::Delay:
    case NodeKind::Timeout:
    case NodeKind::Precondition:
    case NodeKind::SubTree:
    case NodeKind::BlackboardCheck:
    case NodeKind::LoopInt:
    case NodeKind::LoopDouble:
    case NodeKind::LoopString:
    case NodeKind::LoopBool:
    case NodeKind::SkipUnlessUpdated:
    case NodeKind::WaitValueUpdate:
    case NodeKind::WasEntryUpdated:
    case NodeKind::UnsetBlackboard:
    case NodeKind::RateController:
    case NodeKind::DistanceController:
    case NodeKind::SpeedController:
    case NodeKind::GoalUpdatedController:
    case NodeKind::GoalUpdater:
    case NodeKind::PathLongerOnApproach:
    case NodeKind::SingleTrigger:
    case NodeKind::Action:
    case NodeKind::Condition:
    case NodeKind::AsyncSequence:
    case NodeKind::AsyncFallback:
    case NodeKind::Switch2:
    case NodeKind::Switch3:
    case NodeKind::Switch4:
    case NodeKind::Switch5:
    case NodeKind::Switch6:
    case NodeKind::TryCatch:
    case NodeKind::OpaqueControl:
      break;
  }
  return bound_leaf(c, n);
}

// bound_leaf: the gate (also while RUNNING), the outcome (fact, fixed or the oracle's
// question), executing(x), effects of SUCCESS.
void TreeWriter::bound_leaf(Code& c, int n) {
  const bt::LeafBehavior& leaf = node(n).leaf;
  const std::string r = "r_" + num(n);
  const std::string s = "s_" + num(n);
  if (leaf.performs >= 0 && leaf.gated) {
    c.open("if");
    c.open(":: bl_" + num(leaf.performs) + " ->");
    c.line("if :: " + s + " == RUN -> " + s + " = IDLE :: else -> skip fi;");  // halt_node
    ret(c, n, "FAIL");
    c.close(":: else -> skip");
    c.close("fi;");
  }
  if (leaf.reads >= 0) {
    c.line(r + " = (v_" + num(leaf.reads) + " -> SUCC : FAIL);");
  } else {
    std::vector<Status> allowed;
    for (Status o : {Status::Running, Status::Success, Status::Failure}) {
      if (bt::contains(leaf.outcomes, o)) allowed.push_back(o);
    }
    if (allowed.size() == 1) {
      c.line(r + " = " + status_name(allowed[0]) + ";");
    } else if (allowed.empty()) {
      // No outcome: the executor asks the oracle, which cannot answer; never a valid binding.
      return fail(c, n);
    } else {
      std::string q = "if";
      for (Status o : allowed) q += std::string(" :: ") + r + " = " + status_name(o);
      c.line(q + " fi;");  // the oracle's question
    }
  }
  if (leaf.performs >= 0)
    c.line("if :: " + r + " == RUN || " + r + " == SUCC -> ex_" + num(leaf.performs) +
           " = 1 :: else -> skip fi;");
  std::string effects;
  for (const bt::Effect& e : leaf.effects) {
    if (e.target == bt::Effect::Atom) {
      if (persistent_[static_cast<std::size_t>(e.index)])
        effects += "p_" + num(e.index) + " = " + num(e.value ? 1 : 0) + "; ";
    } else {
      effects += "pw_" + num(e.index) + " = 1; pv_" + num(e.index) + " = " + num(e.value) + "; ";
    }
  }
  for (const bt::NumberSet& set : leaf.sets) {
    if (static_cast<std::size_t>(set.number) >= held_.size() ||
        !held_[static_cast<std::size_t>(set.number)])
      continue;  // a free number keeps no value (bindings refuse such a set)
    const std::string number = num(set.number);
    effects += "n_" + number + " = " + num(set.value.floor()) + "; ns_" + number + " = 1; ";
  }
  if (!effects.empty()) c.line("if :: " + r + " == SUCC -> " + effects + ":: else -> skip fi;");
  c.line("goto x_" + num(n) + ";");
}

namespace {

// The call `exec_12()` / `reset_7()` starting at text[i], if any: its name and length (with
// a following `;`).
bool call_at(const std::string& text, std::size_t i, std::string& name, std::size_t& length) {
  if (i > 0 && (std::isalnum(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '_'))
    return false;
  for (const char* prefix : {"exec_", "reset_"}) {
    const std::size_t p = std::char_traits<char>::length(prefix);
    if (text.compare(i, p, prefix) != 0) continue;
    std::size_t j = i + p;
    while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
    if (j == i + p || text.compare(j, 2, "()") != 0) return false;
    name = text.substr(i, j - i);
    length = j + 2 - i;
    if (i + length < text.size() && text[i + length] == ';') ++length;
    return true;
  }
  return false;
}

}  // namespace

// A reset of node k: halt it if RUNNING (a call of its halt routine, returning to a fresh
// label), then IDLE.
std::string TreeWriter::reset_call(int k) {
  auto& sites = halt_sites_[static_cast<std::size_t>(k)];
  sites.push_back(static_cast<int>(sites.size()) + 1);
  const std::string id = num(k) + "_" + num(sites.back());
  return "if :: s_" + num(k) + " == RUN -> ha_" + num(k) + " = " + num(sites.back()) +
         "; goto halt_" + num(k) + " :: else -> skip fi;\nhr_" + id + ": s_" + num(k) + " = IDLE;";
}

// Expands `exec_N()` with its body (each appears once) and turns `reset_N()` into a call of
// N's halt routine. Every call goes on lines of its own (Promela ignores line breaks).
void TreeWriter::expand(const std::string& text, int indent, std::string& out) {
  std::size_t start = 0;
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    std::size_t from = 0;
    for (std::size_t i = 0; i < line.size(); ++i) {
      std::string name;
      std::size_t length = 0;
      if (!call_at(line, i, name, length)) continue;
      std::string before = line.substr(from, i - from);
      if (before.find_first_not_of(' ') != std::string::npos) out += pad + before + "\n";
      if (name.rfind("exec_", 0) == 0) {
        expand(exec_bodies_.at(name), indent + 2, out);
      } else {
        expand(reset_call(std::stoi(name.substr(6))), indent + 2, out);
      }
      from = i + length;
      i = from - 1;
    }
    std::string rest = line.substr(from);
    if (rest.find_first_not_of(' ') != std::string::npos) out += pad + rest + "\n";
  }
}

std::string TreeWriter::tick() {
  halt_sites_.assign(tree_.nodes.size(), {});
  for (int n = static_cast<int>(tree_.nodes.size()) - 1; n >= 0; --n) {
    Code e;
    e.line("/* " + comment_text(node(n).path) + " */");
    exec(e, n);
    exec_bodies_["exec_" + num(n)] = e.text();
  }
  // Tick mode once: BT.CPP's tickOnce ticks the root again while it returned RUNNING with the
  // wake-up signal pending (Context::tick_again); rt marks the inner ticks (timers stand still).
  std::string out = tree_.wake_words ? "    rt = 0;\ntick_root:\n" : "";
  expand(exec_bodies_.at("exec_0"), 4, out);
  if (tree_.wake_words)
    out +=
        "    if :: r_0 == RUN && wk && !err -> wk = 0; rt = 1; goto tick_root :: else -> skip "
        "fi;\n";
  out += "    goto tick_done;\n";
  // Halt routines, in pre-order: a routine's callers (the tick, its parent's routine) come
  // before it, so its return dispatch knows every call site. A routine only calls routines
  // of its children, so one return variable per node is enough.
  for (std::size_t n = 0; n < tree_.nodes.size(); ++n) {
    if (halt_sites_[n].empty()) continue;
    Code h;
    halt(h, static_cast<int>(n));
    out += "halt_" + num(static_cast<long long>(n)) + ":\n";
    expand(h.text(), 4, out);
    std::string back = "    if";
    for (int site : halt_sites_[n]) {
      back += " :: ha_" + num(static_cast<long long>(n)) + " == " + num(site) + " -> goto hr_" +
              num(static_cast<long long>(n)) + "_" + num(site);
    }
    out += back + " fi;\n";
    temps_.insert("ha_" + num(static_cast<long long>(n)));
    if (halt_sites_[n].size() > 255) wide_temps_.insert("ha_" + num(static_cast<long long>(n)));
  }
  out += "tick_done:\n";
  return out;
}

std::string TreeWriter::declarations() const {
  Code c;
  for (std::size_t n = 0; n < tree_.nodes.size(); ++n) {
    const bt::Node& nd = tree_.nodes[n];
    c.line("unsigned s_" + num(static_cast<long long>(n)) + " : 2;  /* " + comment_text(nd.path) +
           " */");
    auto maxima = promela_memory_maxima(nd);
    for (std::size_t j = 0; j < maxima.size(); ++j) {
      int bits = bits_for_value(maxima[j]);
      std::string name = mem(static_cast<int>(n), static_cast<int>(j));
      c.line(bits == 1 ? "bit " + name + ";" : "unsigned " + name + " : " + num(bits) + ";");
    }
    c.line("hidden byte r_" + num(static_cast<long long>(n)) + ";");
  }
  for (std::size_t k = 0; k < written_slot_.size(); ++k) {
    if (!written_slot_[k]) continue;
    c.line("int b_" + num(static_cast<long long>(k)) + " = " + num(tree_.key_init[k]) + ";  /* " +
           comment_text(tree_.keys[k]) + " */");
    c.line("hidden byte pw_" + num(static_cast<long long>(k)) + ";");
    c.line("hidden int pv_" + num(static_cast<long long>(k)) + ";");
  }
  if (tree_.wake_words) {
    c.line("bit wk;  /* the pending wake-up signal */");
    c.line("hidden byte rt;");
  }
  for (const std::string& t : temps_)
    c.line((wide_temps_.count(t) ? "hidden short " : "hidden byte ") + t + ";");
  return c.text();
}

std::string TreeWriter::finish_tick() const {
  Code c;
  for (std::size_t k = 0; k < written_slot_.size(); ++k) {
    if (!written_slot_[k]) continue;
    std::string i = num(static_cast<long long>(k));
    c.line("if :: pw_" + i + " -> b_" + i + " = pv_" + i + "; pw_" + i +
           " = 0 :: else -> skip fi;");
  }
  return c.text();
}

}  // namespace pdbt::mc::promela

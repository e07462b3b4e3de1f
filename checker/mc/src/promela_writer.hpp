#pragma once
// Private to the Promela export (promela.hpp): the tree's tick translated from the bt/ executor
// (executor.cpp, controls.cpp, decorators.cpp, leaves.cpp) into Promela inlines, node kind by
// node kind, in the order of the executor's statements.
//
// Names in the generated model: s_N stored status of node N, m_N_J its memory word J, b_K a
// written blackboard slot, r_N the node's last return this tick (hidden), v_A the tick's value
// of atom A (hidden), p_A the persistent value of atom A (sticky/fixed/never), bl_X action X is
// blocked (hidden), ex_X executing(X) this tick (hidden), err the tick failed (hidden); in tick
// mode once wk the pending wake-up signal and rt an inner tick of tickOnce is running (hidden).
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "pdbt/bt/tree.hpp"
#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/mc/diagnostic_codes.hpp"

namespace pdbt::mc::promela {

/// Lines of Promela with indentation.
class Code {
 public:
  void line(const std::string& text);
  void open(const std::string& text);   // a line, then one level deeper
  void close(const std::string& text);  // one level up, then a line
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  int depth_ = 1;
};

class TreeWriter {
 public:
  /// `persistent[a]`: atom a is stored between ticks (effects on it matter). `held[n]`: policy
  /// number n is held as `n_N` (promela_numbers.hpp): a leaf's `sets` of it are written.
  TreeWriter(const bt::Tree& tree, std::vector<bool> persistent, std::vector<bool> held = {});
  /// Located errors for what the export does not translate (empty: all fine).
  std::vector<logic::Diagnostic> check() const;
  /// The statements of one tick of the root (exec_0 with every call expanded).
  std::string tick();
  /// Declarations of the tree's state and temporaries (call after tick()).
  std::string declarations() const;
  /// Statements applying the effects on variables at the end of the tick.
  std::string finish_tick() const;
  /// The Promela expression of blackboard slot `slot` after the tick.
  std::string slot(int slot) const;

 private:
  const bt::Node& node(int n) const { return tree_.nodes[static_cast<std::size_t>(n)]; }
  int child(int n, int i) const {
    return tree_.child_ids[static_cast<std::size_t>(node(n).first_child + i)];
  }
  std::string temp(const char* prefix, int n);  // declares a hidden byte
  std::string mem(int n, int j) const;
  void exec(Code& c, int n);  // the body of exec_N
  void tick_kind(Code& c, int n);
  void halt(Code& c, int n);
  void reset_children(Code& c, int n, int from = 0);
  void leaf(Code& c, int n);
  void bound_leaf(Code& c, int n);
  void ordered(Code& c, int n, bool fallback, bool memory, bool async = false);
  std::string switch_case_matches(int n, int i) const;
  void switch_node(Code& c, int n);
  void try_catch(Code& c, int n);
  void reactive(Code& c, int n, bool sequence);
  void parallel(Code& c, int n);
  void parallel_all(Code& c, int n);
  void if_then_else(Code& c, int n);
  void while_do_else(Code& c, int n);
  void pipeline(Code& c, int n);
  void recovery(Code& c, int n);
  void round_robin(Code& c, int n);
  void decorator(Code& c, int n);
  void loop(Code& c, int n, bool repeat);
  void timer(Code& c, int n, const std::string& fired);
  void gated(Code& c, int n);
  void path_longer(Code& c, int n);
  /// `if :: cond -> <child's exec and result into var> ...`: executes child i of n chosen by
  /// the Promela expression `index`, its return stored in `var`.
  void exec_indexed(Code& c, int n, const std::string& index, const std::string& var,
                    int first = 0);
  /// TreeNode::emitWakeUpSignal: "wk = 1; " in tick mode once, else nothing.
  std::string wake_up() const { return tree_.wake_words ? "wk = 1; " : ""; }
  void ret(Code& c, int n, const std::string& value);  // r_N = value; goto x_N
  void fail(Code& c, int n);                           // err = 1; r_N = FAIL; goto x_N

  std::string reset_call(int k);
  void expand(const std::string& text, int indent, std::string& out);

  const bt::Tree& tree_;
  std::vector<bool> persistent_;
  std::vector<bool> held_;
  std::map<std::string, std::string> exec_bodies_;
  std::vector<std::vector<int>> halt_sites_;  // per node: ids of the calls of its halt routine
  std::set<std::string> wide_temps_;
  std::vector<bool> written_slot_;
  std::set<std::string> temps_;
};

/// Bits for values 0..max_value (1 at least).
int bits_for_value(long long max_value);

/// `text` (a name from the mission) made safe inside a /* */ comment of the model: it cannot
/// close the comment ("*/" becomes "*\/") and has no control characters (escaped as
/// logic::printable does), so no name can inject Promela.
std::string comment_text(std::string_view text);

}  // namespace pdbt::mc::promela

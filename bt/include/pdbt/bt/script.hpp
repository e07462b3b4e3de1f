#pragma once
// BT.CPP 4.10's scripting language as BT.CPP evaluates it (docs/bt-semantics.md, "Scripts"):
// integer (64-bit), real ('3.14') and 'string' literals, true/false, enum names declared in the
// mission, keys of the blackboard, policy atoms (read-only facts); operators ! - * / + - < <= >
// >= == != && ||, parentheses, assignments := = += -= *= /=, and `;` between statements.
// Anything else (?:, bitwise operators, `..`, chained comparisons, function calls) is a
// located error.
//
// Values are typed as BT.CPP's: an int64, a double or a string; booleans, enum names and
// policy atoms are doubles (1.0 / 0.0), as BT.CPP's literals true/false are. Arithmetic is in
// double (5 / 2 is 2.5, 1 / 0 is inf), comparisons too (== within float epsilon). An entry
// keeps the type of its first value; storing converts into it or throws. Every BT.CPP throw is
// a script error (the tick errors); so are the few things pdbt does not model (string
// concatenation, a mission variable leaving its 32-bit integer type). Scripts compile to a
// small stack code run without allocation (except to word an error).
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "pdbt/logic/diagnostic.hpp"

namespace pdbt::bt {

enum class ScriptOpCode : std::uint8_t {
  Const,     // push constants[arg]
  Load,      // push entry arg (error when it does not exist)
  LoadFact,  // push facts[arg] as 1.0 / 0.0
  Declare,   // `:=` before its right side: create entry arg, empty, when it does not exist
  Require,   // `=`, `+=`, ... before the right side: error when entry arg does not exist
  Store,     // entry arg := top (converted into the entry's type); top becomes the entry
  AddStore,  // entry arg += top, ...; top becomes the entry
  SubStore,
  MulStore,
  DivStore,
  Pop,
  Not,
  Neg,
  Add,
  Sub,
  Mul,
  Div,
  And,  // both sides are evaluated, as in BT.CPP (no short circuit)
  Or,
  Eq,
  Ne,
  Lt,
  Le,
  Gt,
  Ge,
};

struct ScriptOp {
  ScriptOpCode code;
  std::int32_t arg = 0;
};

/// The type of a script value or of a blackboard entry. Absent: no entry; Empty: an entry
/// created by `:=` whose right side has not been stored yet.
enum class ScriptType : std::uint8_t { Absent, Empty, Int, Real, Str };

/// A script value: `i` for Int, `d` for Real, `i` = the string's handle (Tree::strings) for Str.
struct ScriptValue {
  ScriptType type = ScriptType::Absent;
  std::int64_t i = 0;
  double d = 0;

  static ScriptValue integer(std::int64_t v) { return {ScriptType::Int, v, 0}; }
  static ScriptValue real(double v) { return {ScriptType::Real, 0, v}; }
  static ScriptValue string(std::int64_t handle) { return {ScriptType::Str, handle, 0}; }
};

struct Script {
  std::string text;
  logic::SourceLocation location;
  std::vector<ScriptOp> code;
  std::vector<ScriptValue> constants;
  int max_stack = 0;
  int owner = -1;           // the node the script belongs to (set by the tree builder)
  std::vector<int> reads;   // blackboard slots read
  std::vector<int> writes;  // blackboard slots written
};

/// What an identifier of a script names.
struct ScriptSymbol {
  enum Kind { Constant, Key, Fact } kind = Key;
  std::int32_t value = 0;  // the enum's value, the blackboard slot, or the atom index
};

/// Resolves identifiers (for keys it allocates the slot in the node's SubTree scope) and interns
/// string literals. Returns false to reject the name (the message says why).
struct ScriptEnvironment {
  std::function<bool(std::string_view name, ScriptSymbol& out, std::string& why)> resolve;
  std::function<std::int32_t(std::string_view literal)> intern;
};

/// How deeply parentheses may nest in a script; deeper input is a `tree/script-too-deep`
/// error. Runs of `!` and `-` do not nest.
inline constexpr int kMaxScriptNesting = 256;

/// Compiles `text`; `start` is where it begins in the file (attribute values have no exact
/// column, so errors point at the attribute's element and quote the offending token).
logic::Result<Script> compile_script(std::string_view text, const logic::SourceLocation& start,
                                     const ScriptEnvironment& env);

/// The blackboard as a script sees it. Every slot has a word; a typed slot (typed[slot] >= 0)
/// also has two type words at `type_words + 2 * typed[slot]`: its ScriptType and the high half
/// of its 64 bits (the word holds the low half; a Str holds its handle). An untyped slot is a
/// 32-bit integer entry that always exists (a mission variable).
struct ScriptBlackboard {
  std::int32_t* words = nullptr;
  std::int32_t* type_words = nullptr;
  const std::vector<int>* typed = nullptr;
  const std::vector<std::string>* strings = nullptr;
  const std::vector<std::string>* keys = nullptr;  // slot names, for the errors
  const std::vector<std::pair<std::string, std::int32_t>>* enums = nullptr;
  /// The update-sequence words (Tree::key_sequence); null: no slot is watched.
  std::int32_t* sequence_words = nullptr;
  const std::vector<int>* sequenced = nullptr;

  ScriptValue get(int slot) const;
  void put(int slot, const ScriptValue& v);
  /// Counts a write of the entry (BT.CPP's Blackboard::set increments Entry::sequence_id).
  void touch(int slot);
  /// The entry's update sequence number; 0 for a slot no node watches.
  std::int32_t sequence(int slot) const;
  /// Blackboard::unset: the entry no longer exists; a new one starts its count at 0.
  void unset(int slot);
};

/// The value of a script's last statement, or why the script threw (then `error` is set and
/// the value is meaningless; the stores before the throw have happened, as in BT.CPP).
struct ScriptOutcome {
  ScriptValue value;
  std::string error;
};

/// Runs the script on `blackboard`; reads `facts` (indexed by atom).
ScriptOutcome run_script(const Script& script, ScriptBlackboard blackboard,
                         const std::vector<bool>& facts);

/// BT.CPP's Any::cast<bool> of a script's value: an Int must be 0 or 1, a Real is != 0, a Str
/// or an empty value throws (the reason goes to `error`).
bool script_truth(const ScriptValue& v, std::string& error);

/// BT.CPP's StringToDouble: "true" 1, "false" 0, an enum name its value, else the number the
/// string begins with; false when it is none of these.
bool script_string_number(std::string_view s,
                          const std::vector<std::pair<std::string, std::int32_t>>* enums,
                          double& out);

}  // namespace pdbt::bt

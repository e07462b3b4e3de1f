#pragma once
// BT.CPP's scripting language, the boolean/integer subset pdbt can verify: integer and boolean
// literals, 'strings' (compared for equality only), enum names declared in the mission, keys of
// the blackboard, policy atoms (read-only facts); operators ! - * / + - < <= > >= == != && ||,
// parentheses, assignments := = += -= *= /=, and `;` between statements. Anything else
// (floating-point literals, ?:, bitwise operators, function calls) is a located error.
// Scripts compile to a tiny stack code run without allocation in the executor.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "pdbt/logic/diagnostic.hpp"

namespace pdbt::bt {

enum class ScriptOpCode : std::uint8_t {
  Const,     // push arg
  Load,      // push blackboard[arg]
  LoadFact,  // push facts[arg] (0/1)
  Store,     // blackboard[arg] = top (value stays on the stack)
  Pop,
  Not,
  Neg,
  Add,
  Sub,
  Mul,
  Div,
  Eq,
  Ne,
  Lt,
  Le,
  Gt,
  Ge,
  AndJump,  // if top == 0 jump to arg (keep it), else pop
  OrJump,   // if top != 0 jump to arg (keep it), else pop
};

struct ScriptOp {
  ScriptOpCode code;
  std::int32_t arg = 0;
};

struct Script {
  std::string text;
  logic::SourceLocation location;
  std::vector<ScriptOp> code;
  int max_stack = 0;
  std::vector<int> reads;   // blackboard slots read
  std::vector<int> writes;  // blackboard slots written
};

/// What an identifier of a script names.
struct ScriptSymbol {
  enum Kind { Constant, Key, Fact } kind = Key;
  std::int32_t value = 0;  // the constant, the blackboard slot, or the atom index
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

/// Runs the script: reads and writes `blackboard`, reads `facts` (indexed by atom). Returns
/// the value of the last statement (0 for an empty script). Division by zero yields 0.
std::int32_t run_script(const Script& script, std::int32_t* blackboard,
                        const std::vector<bool>& facts);

}  // namespace pdbt::bt

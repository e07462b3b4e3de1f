// The interpreter of the script stack code (script.hpp): BT.CPP 4.10's evaluation rules
// (scripting/operators.hpp, utils/safe_any.hpp, utils/convert_impl.hpp), re-derived for
// pdbt's three value types. Every BT.CPP throw becomes ScriptOutcome::error.
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <system_error>
#include <type_traits>

#include "pdbt/bt/script.hpp"
#include "pdbt/bt/tree.hpp"

namespace pdbt::bt {

namespace {

using Type = ScriptType;
using Op = ScriptOpCode;

constexpr std::int64_t kLargestExactInteger = (std::int64_t{1} << 53) - 1;
constexpr std::int64_t kStringBase = Tree::kStringBase;

bool is_number(const ScriptValue& v) {
  return v.type == Type::Int || v.type == Type::Real;
}
bool is_set(const ScriptValue& v) {
  return v.type != Type::Absent && v.type != Type::Empty;
}

const char* type_name(Type t) {
  switch (t) {
    case Type::Int:
      return "long";
    case Type::Real:
      return "double";
    case Type::Str:
      return "std::string";
    case Type::Absent:
    case Type::Empty:
      break;
  }
  return "nullptr_t";
}

const char* op_text(Op op) {
  switch (op) {
    case Op::Add:
      return "+";
    case Op::Sub:
      return "-";
    case Op::Mul:
      return "*";
    case Op::Div:
      return "/";
    case Op::And:
      return "&&";
    case Op::Or:
      return "||";
    case Op::Eq:
      return "==";
    case Op::Ne:
      return "!=";
    case Op::Lt:
      return "<";
    case Op::Le:
      return "<=";
    case Op::Gt:
      return ">";
    case Op::Ge:
      return ">=";
    case Op::Store:
      return ":=";
    case Op::AddStore:
      return "+=";
    case Op::SubStore:
      return "-=";
    case Op::MulStore:
      return "*=";
    case Op::DivStore:
      return "/=";
    default:
      return "?";
  }
}

// One run of a script: the stack machine and BT.CPP's conversions.
class Machine {
 public:
  Machine(const Script& s, ScriptBlackboard bb, const std::vector<bool>& facts)
      : script_(s), bb_(bb), facts_(facts) {}

  ScriptOutcome run() {
    ScriptOutcome out;
    const auto& code = script_.code;
    for (std::size_t pc = 0; pc < code.size() && error_.empty(); ++pc) step(code[pc]);
    if (!error_.empty()) {
      out.error = std::move(error_);
    } else if (sp_ > 0) {
      out.value = stack_[sp_ - 1];
    }
    return out;
  }

 private:
  static constexpr int kMaxStack = 64;  // the compiler caps max_stack at 48

  bool fail(std::string why) {
    if (error_.empty()) error_ = std::move(why);
    return false;
  }
  std::string_view text(const ScriptValue& v) const {
    auto i = static_cast<std::size_t>(v.i - kStringBase);
    if (bb_.strings && v.i >= kStringBase && i < bb_.strings->size()) return (*bb_.strings)[i];
    return {};
  }

  // Any::cast<double>: an Int beyond 2^53 loses precision and throws.
  bool as_double(const ScriptValue& v, double& out) {
    if (v.type == Type::Real) {
      out = v.d;
      return true;
    }
    if (v.i > kLargestExactInteger || v.i < -kLargestExactInteger)
      return fail("Loss of precision when converting a large integer number to floating point:" +
                  std::to_string(v.i));
    out = static_cast<double>(v.i);
    return true;
  }
  // Any::cast<int64_t> of a double (convert_impl.hpp's checkTruncation).
  bool as_integer(double d, std::int64_t& out) {
    constexpr double kMax = static_cast<double>(std::numeric_limits<std::int64_t>::max());
    constexpr double kMin = static_cast<double>(std::numeric_limits<std::int64_t>::lowest());
    if (d >= kMax || d < kMin || d != std::nearbyint(d))
      return fail("Invalid floating point to integer conversion");
    out = static_cast<std::int64_t>(d);
    return true;
  }
  // StringToDouble of operators.hpp.
  bool string_number(const ScriptValue& v, double& out) {
    if (!script_string_number(text(v), bb_.enums, out))
      return fail("Any failed string to number conversion");
    return true;
  }

  void push(const ScriptValue& v) { stack_[sp_++] = v; }
  ScriptValue pop() { return stack_[--sp_]; }
  ScriptValue& top() { return stack_[sp_ - 1]; }

  void step(const ScriptOp& op) {
    switch (op.code) {
      case Op::Const:
        return push(script_.constants[static_cast<std::size_t>(op.arg)]);
      case Op::Load:
        return load(op.arg);
      case Op::LoadFact: {
        auto a = static_cast<std::size_t>(op.arg);
        return push(ScriptValue::real(a < facts_.size() && facts_[a] ? 1.0 : 0.0));
      }
      case Op::Declare:
        if (bb_.get(op.arg).type == Type::Absent) bb_.put(op.arg, {Type::Empty, 0, 0});
        return;
      case Op::Require:
        if (bb_.get(op.arg).type == Type::Absent) {
          fail("The blackboard entry [" + name(op.arg) +
               "] doesn't exist, yet.\nIf you want to create a new one, use the operator "
               "[:=] instead of [=]");
        }
        return;
      case Op::Store:
        return store(op.arg);
      case Op::AddStore:
      case Op::SubStore:
      case Op::MulStore:
      case Op::DivStore:
        return compound(op.code, op.arg);
      case Op::Pop:
        --sp_;
        return;
      case Op::Not:
      case Op::Neg:
        return unary(op.code);
      case Op::Add:
      case Op::Sub:
      case Op::Mul:
      case Op::Div:
      case Op::And:
      case Op::Or:
        return arithmetic(op.code);
      case Op::Eq:
      case Op::Ne:
      case Op::Lt:
      case Op::Le:
      case Op::Gt:
      case Op::Ge:
        return comparison(op.code);
    }
  }

  // The key as the script wrote it: slot names carry their SubTree scope ("W2#2/result").
  std::string name(int slot) const {
    auto i = static_cast<std::size_t>(slot);
    if (!bb_.keys || i >= bb_.keys->size()) return "slot " + std::to_string(slot);
    const std::string& key = (*bb_.keys)[i];
    return key.substr(key.find_last_of('/') + 1);
  }

  void load(int slot) {
    ScriptValue v = bb_.get(slot);
    if (v.type == Type::Absent) {
      fail("Variable not found: " + name(slot));
      return;
    }
    push(v);
  }

  void unary(Op op) {
    ScriptValue& v = top();
    if (v.type == Type::Str) {
      fail("Invalid operator for std::string");
      return;
    }
    double d = 0;
    if (!is_number(v)) {
      fail("ExprUnaryArithmetic: undefined");
      return;
    }
    if (!as_double(v, d)) return;
    // !x is !static_cast<bool>(x): any non-zero double (NaN too) is true.
    v = ScriptValue::real(op == Op::Neg ? -d : static_cast<double>(!static_cast<bool>(d)));
  }

  // Int -> bool: 0 or 1 only; Real -> bool: != 0.
  static bool truth(const ScriptValue& v, bool& out) {
    if (v.type == Type::Real) {
      out = static_cast<bool>(v.d);
      return true;
    }
    out = v.i != 0;
    return v.i == 0 || v.i == 1;
  }

  // ErrorNotInit of operators.hpp: both sides are evaluated first, then checked, left first.
  bool operands_set(Op op, const ScriptValue& a, const ScriptValue& b) {
    const char* side = !is_set(a) ? "left" : !is_set(b) ? "right" : nullptr;
    if (!side) return true;
    return fail(std::string("The ") + side + " operand of the operator [" + op_text(op) +
                "] is not initialized");
  }

  void arithmetic(Op op) {
    ScriptValue b = pop();
    ScriptValue& a = top();
    if (!operands_set(op, a, b)) return;
    if (is_number(a) && is_number(b)) {
      if (op == Op::And || op == Op::Or) {
        bool x = false, y = false;
        if (!truth(a, x) || !truth(b, y)) {
          fail("Logic operators are not allowed if one of the operands is not castable to bool");
          return;
        }
        a = ScriptValue::real(op == Op::And ? (x && y) : (x || y));
        return;
      }
      double x = 0, y = 0;
      if (!as_double(a, x) || !as_double(b, y)) return;
      a = ScriptValue::real(op == Op::Add   ? x + y
                            : op == Op::Sub ? x - y
                            : op == Op::Mul ? x * y
                                            : x / y);
      return;
    }
    if (a.type == Type::Str && b.type == Type::Str && op == Op::Add) {
      fail("string concatenation is outside pdbt's script subset (strings are not state)");
      return;
    }
    fail("Operation not permitted");
  }

  // SwitchImpl of ExprComparison, with IsSame's float-epsilon equality for doubles.
  template <class T>
  static bool compare(Op op, const T& l, const T& r) {
    auto same = [&] {
      if constexpr (std::is_same_v<T, double>) {
        constexpr double kEps = static_cast<double>(std::numeric_limits<float>::epsilon());
        return std::abs(l - r) <= kEps;
      } else {
        return l == r;
      }
    };
    switch (op) {
      case Op::Eq:
        return same();
      case Op::Ne:
        return !same();
      case Op::Lt:
        return !(l >= r);
      case Op::Gt:
        return !(l <= r);
      case Op::Le:
        return !(l > r);
      default:
        return !(l < r);
    }
  }

  void comparison(Op op) {
    ScriptValue b = pop();
    ScriptValue& a = top();
    if (!operands_set(op, a, b)) return;
    bool holds = false;
    if (a.type == Type::Str && b.type == Type::Str) {
      holds = compare(op, text(a), text(b));
    } else {
      double x = 0, y = 0;
      bool ok = a.type == Type::Str ? string_number(a, x) : as_double(a, x);
      ok = ok && (b.type == Type::Str ? string_number(b, y) : as_double(b, y));
      if (!ok) return;
      holds = compare(op, x, y);
    }
    a = ScriptValue::real(holds ? 1.0 : 0.0);
  }

  // Any::copyInto(dst): the value converted into the type of a set entry.
  bool convert_into(const ScriptValue& v, const ScriptValue& dst, ScriptValue& out) {
    if (v.type == dst.type) {
      out = v;
      return true;
    }
    if (is_number(v) && is_number(dst)) {
      if (dst.type == Type::Int) {
        out.type = Type::Int;
        if (v.type == Type::Int) return out.i = v.i, true;
        return as_integer(v.d, out.i);
      }
      out.type = Type::Real;
      return as_double(v, out.d);
    }
    return fail("Any::copyInto fails");
  }

  // `:=` and `=`: the first value gives the entry its type; a string into a number entry is
  // parsed (the entry becomes a double); anything else converts into the entry's type.
  void store(int slot) {
    ScriptValue& v = top();
    if (!is_set(v)) {
      fail("The right operand of the operator [:=] is not initialized");
      return;
    }
    ScriptValue dst = bb_.get(slot);
    ScriptValue out;
    if (!is_set(dst)) {
      out = v;
    } else if (v.type == Type::Str && dst.type != Type::Str) {
      double d = 0;
      if (!string_number(v, d)) return;
      out = ScriptValue::real(d);
    } else {
      if (!convert_into(v, dst, out)) {
        error_ = "Error assigning a value to entry [" + name(slot) + "] with type [" +
                 type_name(dst.type) + "]. \nThe right operand has type [" + type_name(v.type) +
                 "] and can't be converted to [" + type_name(dst.type) + "]";
        return;
      }
    }
    put(slot, out);
  }

  void compound(Op op, int slot) {
    ScriptValue& v = top();
    if (!is_set(v)) {
      fail(std::string("The right operand of the operator [") + op_text(op) +
           "] is not initialized");
      return;
    }
    ScriptValue dst = bb_.get(slot);
    if (!is_set(dst)) {
      fail(std::string("The left operand of the operator [") + op_text(op) +
           "] is not initialized");
      return;
    }
    ScriptValue out;
    if (is_number(v)) {
      if (!is_number(dst)) {
        fail("This Assignment operator can't be used with a non-numeric type");
        return;
      }
      double x = 0, y = 0;
      if (!as_double(dst, x) || !as_double(v, y)) return;
      ScriptValue r = ScriptValue::real(op == Op::AddStore   ? x + y
                                        : op == Op::SubStore ? x - y
                                        : op == Op::MulStore ? x * y
                                                             : x / y);
      if (!convert_into(r, dst, out)) return;
    } else if (op != Op::AddStore) {
      fail("Operator not supported for strings");
      return;
    } else if (dst.type != Type::Str) {
      fail("Any::copyInto fails");  // the concatenation, a string, into a number entry
      return;
    } else {
      fail("string concatenation is outside pdbt's script subset (strings are not state)");
      return;
    }
    put(slot, out);
  }

  // The entry takes the value; the statement's value is the entry. A mission variable stays a
  // 32-bit integer: an integral double (a numeric or enum string parsed into it) stays integer.
  void put(int slot, ScriptValue v) {
    const bool typed = (*bb_.typed)[static_cast<std::size_t>(slot)] >= 0;
    if (!typed && v.type == Type::Real && v.d == std::nearbyint(v.d) &&
        std::abs(v.d) < 2147483648.0)
      v = ScriptValue::integer(static_cast<std::int64_t>(v.d));
    if (!typed && (v.type != Type::Int || v.i != static_cast<std::int32_t>(v.i))) {
      fail("pdbt keeps the mission variable '" + name(slot) +
           "' a 32-bit integer; this script stores " +
           (v.type == Type::Int ? std::to_string(v.i) : std::string("a ") + type_name(v.type)));
      return;
    }
    bb_.put(slot, v);
    bb_.touch(slot);
    top() = v;
  }

  const Script& script_;
  ScriptBlackboard bb_;
  const std::vector<bool>& facts_;
  ScriptValue stack_[kMaxStack];
  int sp_ = 0;
  std::string error_;
};

}  // namespace

ScriptValue ScriptBlackboard::get(int slot) const {
  const int t = (*typed)[static_cast<std::size_t>(slot)];
  const std::int32_t low = words[slot];
  if (t < 0) return ScriptValue::integer(low);
  const std::int32_t* tw = type_words + 2 * t;
  const auto type = static_cast<Type>(tw[0]);
  const std::uint64_t bits = (std::uint64_t(std::uint32_t(tw[1])) << 32) | std::uint32_t(low);
  switch (type) {
    case Type::Int:
      return ScriptValue::integer(static_cast<std::int64_t>(bits));
    case Type::Real: {
      double d = 0;
      std::memcpy(&d, &bits, sizeof d);
      return ScriptValue::real(d);
    }
    case Type::Str:
      return ScriptValue::string(low);
    case Type::Absent:
    case Type::Empty:
      break;
  }
  return {type, 0, 0};
}

void ScriptBlackboard::put(int slot, const ScriptValue& v) {
  const int t = (*typed)[static_cast<std::size_t>(slot)];
  std::uint64_t bits = static_cast<std::uint64_t>(v.i);
  if (v.type == Type::Real) std::memcpy(&bits, &v.d, sizeof bits);
  if (v.type == Type::Str || !is_set(v)) bits = static_cast<std::uint32_t>(v.i);
  words[slot] = static_cast<std::int32_t>(static_cast<std::uint32_t>(bits));
  if (t < 0) return;
  std::int32_t* tw = type_words + 2 * t;
  tw[0] = static_cast<std::int32_t>(v.type);
  tw[1] =
      v.type == Type::Str ? 0 : static_cast<std::int32_t>(static_cast<std::uint32_t>(bits >> 32));
}

void ScriptBlackboard::touch(int slot) {
  if (!sequenced) return;
  const int i = (*sequenced)[static_cast<std::size_t>(slot)];
  if (i >= 0) sequence_words[i] = static_cast<std::int32_t>(std::uint32_t(sequence_words[i]) + 1u);
}

std::int32_t ScriptBlackboard::sequence(int slot) const {
  if (!sequenced) return 0;
  const int i = (*sequenced)[static_cast<std::size_t>(slot)];
  return i >= 0 ? sequence_words[i] : 0;
}

void ScriptBlackboard::unset(int slot) {
  put(slot, {ScriptType::Absent, 0, 0});
  if (!sequenced) return;
  const int i = (*sequenced)[static_cast<std::size_t>(slot)];
  if (i >= 0) sequence_words[i] = 0;
}

bool script_string_number(std::string_view s,
                          const std::vector<std::pair<std::string, std::int32_t>>* enums,
                          double& out) {
  if (s == "true") return out = 1.0, true;
  if (s == "false") return out = 0.0, true;
  if (enums) {
    for (const auto& [name, value] : *enums) {
      if (name == s) return out = value, true;
    }
  }
  auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc();
}

bool script_truth(const ScriptValue& v, std::string& error) {
  switch (v.type) {
    case Type::Real:
      return static_cast<bool>(v.d);
    case Type::Int:
      if (v.i == 0 || v.i == 1) return v.i == 1;
      error = "Implicit casting to bool is not allowed";
      return false;
    case Type::Str:
      error = "[Any::convert]: no known safe conversion between [std::string] and [bool]";
      return false;
    case Type::Absent:
    case Type::Empty:
      break;
  }
  error = "Any::cast failed because it is empty";
  return false;
}

ScriptOutcome run_script(const Script& script, ScriptBlackboard blackboard,
                         const std::vector<bool>& facts) {
  return Machine(script, blackboard, facts).run();
}

}  // namespace pdbt::bt

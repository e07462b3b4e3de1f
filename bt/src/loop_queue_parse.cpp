// BT.CPP 4.10's convertFromString for the element types of its Loop nodes (basic_types.cpp).
#include <charconv>
#include <cstdint>
#include <limits>

#include "loop_queue.hpp"

namespace pdbt::bt::detail {

std::vector<std::string_view> split_queue(std::string_view text) {
  std::vector<std::string_view> parts;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find(';', pos);
    if (end == std::string_view::npos) end = text.size();
    parts.push_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
  return parts;
}

namespace {

bool to_bool(std::string_view s, ScriptValue& out) {
  if (s == "1" || s == "true" || s == "TRUE" || s == "True")
    return out = ScriptValue::integer(1), true;
  if (s == "0" || s == "false" || s == "FALSE" || s == "False")
    return out = ScriptValue::integer(0), true;
  return false;
}

}  // namespace

bool queue_number(NodeKind kind, std::string_view part, ScriptValue& out, std::string& error) {
  const char* first = part.data();
  const char* last = part.data() + part.size();
  if (kind == NodeKind::LoopBool) {
    if (to_bool(part, out)) return true;
    error = "convertFromString(): invalid bool conversion";
    return false;
  }
  if (kind == NodeKind::LoopDouble) {
    double d = 0;
    if (std::from_chars(first, last, d).ec == std::errc()) return out = ScriptValue::real(d), true;
    error = "Can't convert string [" + std::string(part) + "] to double";
    return false;
  }
  std::int64_t i = 0;
  if (std::from_chars(first, last, i).ec != std::errc()) {
    error = "Can't convert string [" + std::string(part) + "] to integer";
    return false;
  }
  if (i < std::numeric_limits<std::int32_t>::min() ||
      i > std::numeric_limits<std::int32_t>::max()) {
    error = "Value out of bound when converting [" + std::string(part) + "] to integer";
    return false;
  }
  out = ScriptValue::integer(i);
  return true;
}

}  // namespace pdbt::bt::detail

#pragma once
// Comments in a mission file (docs/mission-format.md): JSON has none, so a key that starts with
// "//" is one, in every object of the file. No node ID, atom, variable, property field or
// built-in can start so; the loaders skip such keys without a warning.
#include <string_view>

namespace pdbt::bt {

inline bool is_comment_key(std::string_view key) {
  return key.starts_with("//");
}

}  // namespace pdbt::bt

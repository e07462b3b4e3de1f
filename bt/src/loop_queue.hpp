#pragma once
// The queues of LoopInt, LoopDouble, LoopString and LoopBool as BT.CPP 4.10 reads them
// (decorators/loop_node.h): a string split at ';', each part converted with convertFromString
// of the element type. The tree builder converts a literal queue; the executor converts the
// string a blackboard queue holds when the node first reads it.
#include <string>
#include <string_view>
#include <vector>

#include "pdbt/bt/node_kind.hpp"
#include "pdbt/bt/script.hpp"

namespace pdbt::bt::detail {

/// BT.CPP's splitString(text, ';'): no part for an empty text, no empty part after a final ';'.
std::vector<std::string_view> split_queue(std::string_view text);

/// Converts one part into the element type of LoopInt (a 32-bit integer: from_chars, the digits
/// the part starts with, bound-checked), LoopDouble (the number it starts with) or LoopBool (0/1
/// from 0 1 true TRUE True false FALSE False, an Int as BT.CPP's Any keeps a bool). LoopString's
/// parts are the texts themselves. False, with BT.CPP's message in `error`, when the part does
/// not convert.
bool queue_number(NodeKind kind, std::string_view part, ScriptValue& out, std::string& error);

}  // namespace pdbt::bt::detail

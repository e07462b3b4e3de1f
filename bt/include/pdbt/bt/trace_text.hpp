#pragma once
// A trace (trace.hpp) in words, for terminals: per tick the root status, the facts and orders
// that changed, the policies fired, the action statuses, the top-level node statuses, the
// executed and gated actions, the variables and the error.
#include <string>

#include "pdbt/bt/trace.hpp"

namespace pdbt::bt {

/// Every tick of `trace`, indented by four spaces, one line per item, each line ending in "\n".
std::string trace_text(const Trace& trace);

}  // namespace pdbt::bt

#pragma once
// Ending a command whose verification abandoned an engine (mc/portfolio.hpp): that engine's
// thread may still be inside Z3, so the process must not run static destructors under it.
#include "pdbt/mc/result.hpp"

namespace pdbt::cli {

/// When an engine of `stats` was abandoned: flushes stdout and stderr and ends the process at
/// once with `code` (std::_Exit). Otherwise returns `code`.
int end_now_if_abandoned(const mc::McStats& stats, int code);

}  // namespace pdbt::cli

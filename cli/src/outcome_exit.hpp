#pragma once
// The exit code of a mission-layer verdict, for the commands over the mission layer.
#include "command.hpp"
#include "pdbt/mission/outcome.hpp"

namespace pdbt::cli {

/// holds 0, violated 1, unknown 3 (docs/cli.md).
ExitCode exit_code_of(mission::Outcome outcome);

}  // namespace pdbt::cli

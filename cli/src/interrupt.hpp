#pragma once
// Ctrl-C during a long verification: the first SIGINT asks the engines to stop (they finish
// with what they have decided, the rest is `unknown`, and the command prints its summary and
// exits 3); a second SIGINT ends the program at once with exit status 130.
#include <atomic>

namespace pdbt::cli {

/// Installs the handler for its lifetime and restores the previous one after.
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

  /// Becomes true at the first SIGINT; lives as long as the program.
  const std::atomic<bool>* flag() const;
};

/// Whether progress lines go to stderr: asked for (`--progress`), or stderr is a terminal.
bool progress_wanted(bool asked);

}  // namespace pdbt::cli

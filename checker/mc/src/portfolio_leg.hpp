#pragma once
// Private to the portfolio (portfolio.hpp): one leg, an engine on a thread of its own. What the
// thread touches it shares with the coordinator through shared_ptr: its copy of the model, its
// stop flag, its result slot and the board it reports to. So the coordinator may abandon a leg
// that does not return (detach its thread and return) without freeing anything under it.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "owned_model.hpp"
#include "pdbt/mc/portfolio.hpp"

namespace pdbt::mc::detail {

/// Where the legs report: their results (under `mutex`, `changed` notified), and the caller's
/// progress sink, which no leg calls once close_progress() has returned.
class Board {
 public:
  explicit Board(ProgressSink progress) : progress_(std::move(progress)) {}

  std::mutex mutex;
  std::condition_variable changed;

  /// Passes `p` on to the caller's sink, one call at a time, unless closed.
  void report(const Progress& p);
  void close_progress();
  bool wants_progress() const { return static_cast<bool>(progress_); }

 private:
  std::mutex progress_mutex_;
  bool progress_open_ = true;  // guarded by progress_mutex_
  ProgressSink progress_;
};

/// What one leg's thread owns (with the coordinator, until the leg returns or is abandoned).
struct LegShared {
  std::string engine;  // "explicit", "kind", "pdr", "bmc"
  std::shared_ptr<const OwnedModel> model;
  PortfolioEngine run;
  Deadline deadline;  // the portfolio's, with `stop` as its interrupt
  std::atomic<bool> stop{false};
  std::shared_ptr<Board> board;
  // Guarded by board->mutex:
  McResult result;
  double seconds = 0;  // how long the engine ran
  bool done = false;
};

/// When a leg was asked to stop, and why (the earliest request counts). A leg that has not
/// returned `grace_seconds` after it is overdue, and is abandoned.
class StopRequest {
 public:
  using Clock = std::chrono::steady_clock;
  void ask(Clock::time_point at, const char* cause);
  /// Asks at the deadline's time once it has passed.
  void ask_at_deadline(const Deadline& deadline, Clock::time_point now);
  bool asked() const { return at_.has_value(); }
  bool overdue(Clock::time_point now, double grace_seconds) const;
  /// "abandoned: it had not returned 1 s after the time limit".
  std::string abandoned_message(double grace_seconds) const;

 private:
  std::optional<Clock::time_point> at_;
  const char* cause_ = "";
};

/// The engine a leg named `engine` runs: options.engines' entry for it, else the engine itself
/// with the portfolio's limits (copied: the leg may outlive `options`).
PortfolioEngine engine_of_leg(const std::string& engine, const PortfolioOptions& options);

/// Starts the leg's thread; it runs `leg->run` and posts the result to the board.
std::thread start_leg(const std::shared_ptr<LegShared>& leg);

}  // namespace pdbt::mc::detail

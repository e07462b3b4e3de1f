// One leg of the portfolio on its own thread (portfolio_leg.hpp).
#include "portfolio_leg.hpp"

#include <chrono>
#include <cstdio>

#include "pdbt/mc/symbolic.hpp"

namespace pdbt::mc::detail {
namespace {

// BMC's depth when none is asked for: deep enough for the violations the explicit engine would
// take long to reach, shallow enough that the unrolling stays affordable.
constexpr int kBmcDepth = 50;

struct LegLimits {
  int depth = 0;
  std::uint64_t max_states = 0;
  std::uint64_t max_memory_mb = 0;
};

McResult run_engine(const std::string& engine, const LegLimits& limits, const McModel& model,
                    const Deadline& deadline, const ProgressSink& progress) {
  if (engine == "explicit") {
    ExplicitOptions e;
    e.max_states = limits.max_states;
    e.max_memory_mb = limits.max_memory_mb;
    e.max_depth = limits.depth;
    e.deadline = deadline;
    e.progress = progress;
    return check_explicit(model, e);
  }
  SymbolicOptions s;
  s.engine = engine == "kind"  ? SymbolicEngine::Kind
             : engine == "pdr" ? SymbolicEngine::Pdr
                               : SymbolicEngine::Bmc;
  s.max_memory_mb = limits.max_memory_mb;
  if (limits.depth > 0)
    s.depth = limits.depth;
  else if (s.engine == SymbolicEngine::Bmc)
    s.depth = kBmcDepth;
  s.timeout_ms = 0;  // the portfolio's deadline bounds it, as it bounds the explicit engine
  s.deadline = deadline;
  s.progress = progress;
  return verify_symbolic(model, s);
}

}  // namespace

void Board::report(const Progress& p) {
  std::lock_guard<std::mutex> lock(progress_mutex_);
  if (progress_open_ && progress_) progress_(p);
}

void Board::close_progress() {
  std::lock_guard<std::mutex> lock(progress_mutex_);
  progress_open_ = false;
}

void StopRequest::ask(Clock::time_point at, const char* cause) {
  if (at_ && *at_ <= at) return;
  at_ = at;
  cause_ = cause;
}

void StopRequest::ask_at_deadline(const Deadline& deadline, Clock::time_point now) {
  if (deadline.at && now >= *deadline.at) ask(*deadline.at, "the time limit");
}

bool StopRequest::overdue(Clock::time_point now, double grace_seconds) const {
  return at_ && now >= *at_ + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>(grace_seconds));
}

std::string StopRequest::abandoned_message(double grace_seconds) const {
  char grace[32];
  std::snprintf(grace, sizeof grace, "%g", grace_seconds);
  return std::string("abandoned: it had not returned ") + grace + " s after " + cause_;
}

PortfolioEngine engine_of_leg(const std::string& engine, const PortfolioOptions& options) {
  if (auto it = options.engines.find(engine); it != options.engines.end()) return it->second;
  LegLimits limits{options.depth, options.max_states, options.max_memory_mb};
  return [engine, limits](const McModel& model, const Deadline& deadline,
                          const ProgressSink& progress) {
    return run_engine(engine, limits, model, deadline, progress);
  };
}

std::thread start_leg(const std::shared_ptr<LegShared>& leg) {
  return std::thread([leg] {
    ProgressSink progress;
    if (leg->board->wants_progress()) {
      progress = [board = leg->board](const Progress& p) { board->report(p); };
    }
    auto start = std::chrono::steady_clock::now();
    McResult result = leg->run(*leg->model->model, leg->deadline, progress);
    std::lock_guard<std::mutex> lock(leg->board->mutex);
    leg->result = std::move(result);
    leg->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    leg->done = true;
    leg->board->changed.notify_all();
  });
}

}  // namespace pdbt::mc::detail

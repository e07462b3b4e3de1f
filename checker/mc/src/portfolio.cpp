// The portfolio of engines (portfolio.hpp): one thread per engine, the calling thread merges
// what each returns, stops the rest once every property is settled, and abandons a leg that
// does not return in time after it was asked to stop.
#include "pdbt/mc/portfolio.hpp"

#include <algorithm>
#include <chrono>
#include <list>

#include "portfolio_leg.hpp"

#include <pthread.h>
#include <time.h>

namespace pdbt::mc {
namespace {

using Clock = std::chrono::steady_clock;
using detail::LegShared;

// The coordinator's view of a leg.
struct Leg {
  std::shared_ptr<LegShared> shared;
  std::thread thread;
  Clock::time_point started;
  detail::StopRequest stop_request;
  double seconds = 0;  // until it returned or was abandoned
  bool merged = false;
  bool stopped = false;    // stopped because the others had decided all
  bool abandoned = false;  // its thread detached: shared->result is never read

  bool finished() const { return shared->done || abandoned; }
};

// A verdict the portfolio may report as final: not `unknown`, and unbounded unless a depth
// was asked for (then every engine's answer is bounded by it, as the explicit engine's is).
bool settles(const PropertyResult& r, bool bounded) {
  return r.verdict != Verdict::Unknown && (!r.bound || bounded);
}

class Portfolio {
 public:
  Portfolio(const McModel& model, const PortfolioOptions& options)
      : model_(model),
        options_(options),
        board_(std::make_shared<detail::Board>(options.progress)) {
    const auto& props = model.spec().properties->properties;
    final_.resize(props.size());
    settled_.assign(props.size(), false);
    for (std::size_t p = 0; p < props.size(); ++p) final_[p].name = props[p].name;
  }

  McResult run();

 private:
  void add_leg(const std::string& engine);
  /// Whether the symbolic legs should start now (see symbolic_after_cpu_seconds).
  bool symbolic_due();
  void merge(Leg& leg);
  bool all_settled() const;
  void stop_all(bool by_portfolio);
  /// Abandons the legs that have not returned within the grace after they were asked to stop.
  void abandon_overdue();
  std::string abandon_message(const Leg& leg) const;
  void finish_unsettled();
  McStats stats() const;
  McResult not_run();

  const McModel& model_;
  const PortfolioOptions& options_;
  std::shared_ptr<detail::Board> board_;
  std::list<Leg> legs_;
  std::vector<PropertyResult> final_;
  std::vector<bool> settled_;
  int jobs_ = 1;
  bool symbolic_started_ = false;
};

// The CPU time the thread has used, in seconds; -1 when the clock cannot be read.
double thread_cpu_seconds(std::thread& thread) {
  clockid_t clock;
  timespec used{};
  if (pthread_getcpuclockid(thread.native_handle(), &clock) != 0 ||
      clock_gettime(clock, &used) != 0)
    return -1;
  return static_cast<double>(used.tv_sec) + static_cast<double>(used.tv_nsec) * 1e-9;
}

// Every leg runs on a copy of the model it owns, so that any leg may be abandoned.
void Portfolio::add_leg(const std::string& engine) {
  auto shared = std::make_shared<LegShared>();
  shared->engine = engine;
  shared->model = detail::own_copy(model_);
  if (!shared->model) return;
  shared->run = detail::engine_of_leg(engine, options_);
  shared->deadline = options_.deadline;
  shared->deadline.interrupt = &shared->stop;
  shared->board = board_;
  // A leg added after an interrupt starts stopped: the coordinator's loop, which passes the
  // interrupt on, may not run before a small model is searched to the end.
  shared->stop = options_.deadline.interrupted();
  Leg& leg = legs_.emplace_back();
  leg.shared = shared;
  leg.started = Clock::now();
  if (shared->stop) leg.stop_request.ask(leg.started, "the interrupt");
  leg.thread = detail::start_leg(shared);
}

void Portfolio::merge(Leg& leg) {
  leg.merged = true;
  leg.seconds = leg.shared->seconds;
  bool bounded = options_.depth > 0;
  for (std::size_t p = 0; p < final_.size() && p < leg.shared->result.properties.size(); ++p) {
    PropertyResult& r = leg.shared->result.properties[p];
    if (!settles(r, bounded)) continue;
    const std::string& engine = leg.shared->engine;
    if (!settled_[p]) {
      settled_[p] = true;
      final_[p] = std::move(r);
      final_[p].engine = engine;
      final_[p].seconds = leg.seconds;
    } else if (final_[p].verdict != r.verdict && !final_[p].engine.empty()) {
      // Two engines contradict each other: that is pdbt's bug, never a verdict.
      final_[p].verdict = Verdict::Unknown;
      final_[p].trace.reset();
      final_[p].message = "internal error: " + final_[p].engine + " and " + engine +
                          " disagree (please report); use --engine explicit";
      final_[p].engine.clear();
    }
  }
}

bool Portfolio::all_settled() const {
  for (bool s : settled_) {
    if (!s) return false;
  }
  return true;
}

void Portfolio::stop_all(bool by_portfolio) {
  for (Leg& leg : legs_) {
    if (leg.finished() || leg.shared->stop) continue;
    leg.shared->stop = true;
    leg.stopped = by_portfolio;
    leg.stop_request.ask(
        Clock::now(), by_portfolio ? "the other engines decided every property" : "the interrupt");
  }
}

void Portfolio::abandon_overdue() {
  const auto now = Clock::now();
  for (Leg& leg : legs_) {
    if (leg.finished()) continue;
    leg.stop_request.ask_at_deadline(options_.deadline, now);
    if (!leg.stop_request.overdue(now, options_.abandon_after_seconds)) continue;
    leg.abandoned = true;
    leg.seconds = std::chrono::duration<double>(now - leg.started).count();
    leg.thread.detach();  // it runs on, on what it owns (LegShared), until it returns
  }
}

std::string Portfolio::abandon_message(const Leg& leg) const {
  return leg.stop_request.abandoned_message(options_.abandon_after_seconds);
}

// What no engine settled is unknown, saying what each engine said.
void Portfolio::finish_unsettled() {
  for (std::size_t p = 0; p < final_.size(); ++p) {
    if (settled_[p]) continue;
    std::string said;
    for (const Leg& leg : legs_) {
      std::string what;
      if (leg.abandoned) {
        what = abandon_message(leg);
      } else if (p < leg.shared->result.properties.size()) {
        const PropertyResult& r = leg.shared->result.properties[p];
        what = r.message.empty() ? to_string(r.verdict) : r.message;
      } else {
        continue;
      }
      said += (said.empty() ? "" : "; ") + leg.shared->engine + ": " + what;
    }
    final_[p].verdict = Verdict::Unknown;
    final_[p].message = said;
  }
}

bool Portfolio::symbolic_due() {
  if (symbolic_started_ || jobs_ < 2 || all_settled() || options_.deadline.passed()) return false;
  Leg& first = legs_.front();
  if (first.abandoned) return false;
  if (first.shared->done) return true;  // it gave up with properties left
  double used = thread_cpu_seconds(first.thread);
  return used < 0 || used >= options_.symbolic_after_cpu_seconds;
}

McResult Portfolio::run() {
  jobs_ = options_.jobs > 0 ? options_.jobs
                            : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  add_leg("explicit");
  if (legs_.empty()) return not_run();
  {
    std::unique_lock<std::mutex> lock(board_->mutex);
    for (;;) {
      for (Leg& leg : legs_) {
        if (leg.shared->done && !leg.merged) merge(leg);
      }
      if (symbolic_due()) {
        symbolic_started_ = true;
        lock.unlock();  // a leg that returns at once takes the lock
        add_leg("kind");
        if (jobs_ >= 3) add_leg("pdr");
        if (jobs_ >= 4) add_leg("bmc");
        lock.lock();
        continue;
      }
      bool all_finished = true;
      for (const Leg& leg : legs_) all_finished = all_finished && leg.finished();
      if (all_finished) break;
      if (options_.deadline.interrupted()) stop_all(false);
      if (all_settled()) stop_all(true);
      abandon_overdue();
      board_->changed.wait_for(lock, std::chrono::milliseconds(50));
    }
  }
  for (Leg& leg : legs_) {
    if (!leg.abandoned) leg.thread.join();
  }
  board_->close_progress();
  finish_unsettled();
  McResult out;
  out.stats = stats();
  out.properties = std::move(final_);
  return out;
}

// The model that could be built once could not be copied: pdbt's bug, never a verdict.
McResult Portfolio::not_run() {
  McResult out;
  out.stats.engine = "auto";
  for (PropertyResult& r : final_) {
    r.message = "internal error: the model could not be copied for the engines (please report)";
  }
  out.properties = std::move(final_);
  return out;
}

// The explicit leg's search, and every leg's run.
McStats Portfolio::stats() const {
  const Leg& first = legs_.front();
  McStats s;
  if (first.abandoned)
    s.stop_reason = abandon_message(first);
  else
    s = first.shared->result.stats;
  s.engine = "auto";
  if (first.stopped && !first.abandoned)
    s.stop_reason = "stopped: the other engines decided every property";
  for (const Leg& leg : legs_) {
    McEngineRun run{leg.shared->engine, leg.seconds, 0, leg.stopped, leg.abandoned};
    for (const auto& r : final_) run.decided += r.engine == leg.shared->engine;
    s.engines.push_back(run);
  }
  return s;
}

}  // namespace

McResult check_portfolio(const McModel& model, const PortfolioOptions& options) {
  return Portfolio(model, options).run();
}

}  // namespace pdbt::mc

// The portfolio of engines (portfolio.hpp): one thread per engine, the calling thread merges
// what each returns and stops the rest once every property is settled.
#include "pdbt/mc/portfolio.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <list>
#include <mutex>
#include <thread>

#include <pthread.h>
#include <time.h>

namespace pdbt::mc {
namespace {

using Clock = std::chrono::steady_clock;

// BMC's depth when none is asked for: deep enough for the violations the explicit engine would
// take long to reach, shallow enough that the unrolling stays affordable.
constexpr int kBmcDepth = 50;

struct Leg {
  std::string engine;                  // "explicit", "kind", "pdr", "bmc"
  std::shared_ptr<McModel> own_model;  // the symbolic legs' (a model serves one thread)
  std::atomic<bool> stop{false};
  std::thread thread;
  McResult result;
  double seconds = 0;    // how long it ran
  bool done = false;     // guarded by Board::mutex
  bool merged = false;   // coordinator only
  bool stopped = false;  // coordinator only: stopped because the others had decided all
};

struct Board {
  std::mutex mutex;
  std::condition_variable changed;
};

// A verdict the portfolio may report as final: not `unknown`, and unbounded unless a depth
// was asked for (then every engine's answer is bounded by it, as the explicit engine's is).
bool settles(const PropertyResult& r, bool bounded) {
  return r.verdict != Verdict::Unknown && (!r.bound || bounded);
}

McResult run_leg(const Leg& leg, const McModel& model, const PortfolioOptions& options,
                 const ProgressSink& progress) {
  Deadline deadline = options.deadline;
  deadline.interrupt = &leg.stop;
  if (leg.engine == "explicit") {
    ExplicitOptions e;
    e.max_states = options.max_states;
    e.max_memory_mb = options.max_memory_mb;
    e.max_depth = options.depth;
    e.deadline = deadline;
    e.progress = progress;
    return check_explicit(model, e);
  }
  SymbolicOptions s;
  s.engine = leg.engine == "kind"  ? SymbolicEngine::Kind
             : leg.engine == "pdr" ? SymbolicEngine::Pdr
                                   : SymbolicEngine::Bmc;
  s.max_memory_mb = options.max_memory_mb;
  if (options.depth > 0)
    s.depth = options.depth;
  else if (s.engine == SymbolicEngine::Bmc)
    s.depth = kBmcDepth;
  s.timeout_ms = 0;  // the portfolio's deadline bounds it, as it bounds the explicit engine
  s.deadline = deadline;
  s.progress = progress;
  return verify_symbolic(model, s);
}

class Portfolio {
 public:
  Portfolio(const McModel& model, const PortfolioOptions& options)
      : model_(model), options_(options) {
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
  void finish_unsettled();

  const McModel& model_;
  const PortfolioOptions& options_;
  Board board_;
  std::mutex progress_mutex_;
  std::list<Leg> legs_;  // stable addresses: the threads hold them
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

void Portfolio::add_leg(const std::string& engine) {
  Leg& leg = legs_.emplace_back();
  // A leg added after an interrupt starts stopped: the coordinator's loop, which passes the
  // interrupt on, may not run before a small model is searched to the end.
  leg.stop = options_.deadline.interrupted();
  leg.engine = engine;
  if (engine != "explicit") {
    auto own = McModel::create(model_.spec());
    if (!own.ok()) {
      legs_.pop_back();
      return;
    }
    leg.own_model = *own.value;
  }
  ProgressSink progress;
  if (options_.progress) {
    progress = [this](const Progress& p) {
      std::lock_guard<std::mutex> lock(progress_mutex_);
      options_.progress(p);
    };
  }
  leg.thread = std::thread([this, &leg, progress] {
    auto start = Clock::now();
    McResult result = run_leg(leg, leg.own_model ? *leg.own_model : model_, options_, progress);
    std::lock_guard<std::mutex> lock(board_.mutex);
    leg.result = std::move(result);
    leg.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    leg.done = true;
    board_.changed.notify_all();
  });
}

void Portfolio::merge(Leg& leg) {
  leg.merged = true;
  bool bounded = options_.depth > 0;
  for (std::size_t p = 0; p < final_.size() && p < leg.result.properties.size(); ++p) {
    PropertyResult& r = leg.result.properties[p];
    if (!settles(r, bounded)) continue;
    if (!settled_[p]) {
      settled_[p] = true;
      final_[p] = std::move(r);
      final_[p].engine = leg.engine;
      final_[p].seconds = leg.seconds;
    } else if (final_[p].verdict != r.verdict && !final_[p].engine.empty()) {
      // Two engines contradict each other: that is pdbt's bug, never a verdict.
      final_[p].verdict = Verdict::Unknown;
      final_[p].trace.reset();
      final_[p].message = "internal error: " + final_[p].engine + " and " + leg.engine +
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
    if (leg.done || leg.stop) continue;
    leg.stop = true;
    leg.stopped = by_portfolio;
  }
}

// What no engine settled is unknown, saying what each engine said.
void Portfolio::finish_unsettled() {
  for (std::size_t p = 0; p < final_.size(); ++p) {
    if (settled_[p]) continue;
    std::string said;
    for (const Leg& leg : legs_) {
      if (p >= leg.result.properties.size()) continue;
      const PropertyResult& r = leg.result.properties[p];
      std::string what = r.message.empty() ? to_string(r.verdict) : r.message;
      said += (said.empty() ? "" : "; ") + leg.engine + ": " + what;
    }
    final_[p].verdict = Verdict::Unknown;
    final_[p].message = said;
  }
}

bool Portfolio::symbolic_due() {
  if (symbolic_started_ || jobs_ < 2 || all_settled() || options_.deadline.passed()) return false;
  Leg& first = legs_.front();
  if (first.done) return true;  // it gave up with properties left
  double used = thread_cpu_seconds(first.thread);
  return used < 0 || used >= options_.symbolic_after_cpu_seconds;
}

McResult Portfolio::run() {
  jobs_ = options_.jobs > 0 ? options_.jobs
                            : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  add_leg("explicit");
  {
    std::unique_lock<std::mutex> lock(board_.mutex);
    for (;;) {
      for (Leg& leg : legs_) {
        if (leg.done && !leg.merged) merge(leg);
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
      bool all_done = true;
      for (const Leg& leg : legs_) all_done = all_done && leg.done;
      if (all_done) break;
      if (options_.deadline.interrupted()) stop_all(false);
      if (all_settled()) stop_all(true);
      board_.changed.wait_for(lock, std::chrono::milliseconds(50));
    }
  }
  for (Leg& leg : legs_) leg.thread.join();
  finish_unsettled();
  McResult out;
  out.properties = std::move(final_);
  const Leg& first = legs_.front();
  out.stats = first.result.stats;
  out.stats.engine = "auto";
  if (first.stopped) out.stats.stop_reason = "stopped: the other engines decided every property";
  for (const Leg& leg : legs_) {
    McEngineRun engine_run{leg.engine, leg.seconds, 0, leg.stopped};
    for (const auto& r : out.properties) engine_run.decided += r.engine == leg.engine;
    out.stats.engines.push_back(engine_run);
  }
  return out;
}

}  // namespace

McResult check_portfolio(const McModel& model, const PortfolioOptions& options) {
  return Portfolio(model, options).run();
}

}  // namespace pdbt::mc

#pragma once
// Verdicts and counterexamples of the model-checking engines (docs/verification.md, "Results").
// Every engine (explicit, bmc, kind) reports in these terms so that the CLI prints one format.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pdbt/bt/executor.hpp"

namespace pdbt::mc {

/// A wall-clock limit shared by every pass and property of one verification (none by default).
/// A search that meets it stops and reports `unknown` with the reason timed_out(), never a
/// verdict. An `interrupt` flag (set by the program on SIGINT) stops the work the same way.
struct Deadline {
  std::optional<std::chrono::steady_clock::time_point> at;
  double seconds = 0;                            // the limit as given, for messages
  const std::atomic<bool>* interrupt = nullptr;  // true: stop now (outlives the verification)

  bool interrupted() const { return interrupt && interrupt->load(std::memory_order_relaxed); }

  /// `seconds` from now; 0 or less: none.
  static Deadline after(double seconds) {
    Deadline d;
    if (seconds > 0) {
      d.at = std::chrono::steady_clock::now() +
             std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                 std::chrono::duration<double>(seconds));
      d.seconds = seconds;
    }
    return d;
  }
  bool passed() const { return interrupted() || (at && std::chrono::steady_clock::now() >= *at); }
  /// Milliseconds left (at least 1 while not passed); -1 without a deadline.
  std::int64_t remaining_ms() const {
    if (interrupted()) return 0;
    if (!at) return -1;
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                    *at - std::chrono::steady_clock::now())
                    .count();
    return left > 0 ? left : 0;
  }
  /// "timed out after S s at depth D" ("interrupted at depth D" after an interrupt).
  std::string timed_out(int depth) const {
    if (interrupted()) return "interrupted at depth " + std::to_string(depth);
    std::string s = std::to_string(seconds);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return "timed out after " + s + " s at depth " + std::to_string(depth);
  }
};

/// How far a search has come, for progress lines (`--progress`). Engines report about once a
/// second while they work, from the thread that runs them.
struct Progress {
  const char* engine = "";        // "explicit", "bmc", "kind"
  std::uint64_t states = 0;       // explicit: states stored in the current pass
  std::uint64_t transitions = 0;  // explicit: in the current pass
  int depth = 0;                  // ticks explored (explicit) or unrolled (bmc, kind)
  int pass = 0, passes = 0;       // explicit: the pass being searched (1-based), of how many
  double seconds = 0;             // since the engine (explicit: the pass) started
};
using ProgressSink = std::function<void(const Progress&)>;

enum class Verdict : std::uint8_t { Holds, Violated, Unknown };
const char* to_string(Verdict verdict);  // "holds", "violated", "unknown"

/// One tick of a counterexample or witness: the environment's choice and the executor's
/// full answer to it (replayed through the bt/ executor from the recorded choices).
struct TraceStep {
  int tick = 1;
  std::vector<bool> facts;                    // the tick's facts and orders, per atom
  std::vector<logic::ActionStatus> statuses;  // per action
  std::vector<int> fired;                     // policies whose condition held
  bool any_conflict = false;
  std::vector<bt::OracleChoice> choices;  // the oracle's answers (leaf outcomes, gates)
  bt::TickResult result;                  // events, returns, executed actions, effects
  bt::TreeState after;                    // the tree state after the tick
};

struct Counterexample {
  std::vector<TraceStep> steps;  // ticks 1..n; the property is decided at the last one
  std::string cause;             // bt::explain() at the last tick
};

struct PropertyResult {
  std::string name;
  Verdict verdict = Verdict::Unknown;
  /// Set when the verdict holds only up to this many ticks (a bounded search found nothing).
  std::optional<int> bound;
  /// Violation of always/respond, witness of reachable (empty otherwise).
  std::optional<Counterexample> trace;
  std::string message;  // why unknown; notes ("reached at tick 7")
  int k = 0;            // k-induction: the k that proved it
  /// PDR: the inductive invariant that proved it, over the mission's names (SMT-LIB syntax).
  std::string invariant;
  /// The portfolio (portfolio.hpp): the engine that decided it ("explicit", "kind", "bmc"),
  /// and how long that engine had run when it returned. Empty and 0 for a single engine.
  std::string engine;
  double seconds = 0;
};

/// One search pass of the explicit engine (a subset of the properties, mc_explicit.hpp).
struct McPassStats {
  std::vector<std::string> properties;  // names
  std::uint64_t states = 0;
  std::uint64_t transitions = 0;
  std::uint64_t executor_ticks = 0;
  int depth = 0;
  bool complete = false;
  double seconds = 0;
  std::uint64_t store_bytes = 0;
  double bytes_per_state = 0;
  int bits_per_state = 0;
  std::string stop_reason;
};

/// One engine the portfolio ran: how long, how many properties it decided, whether the
/// portfolio stopped it because the others had decided everything, and whether it was abandoned
/// (it had not returned a grace period after it was asked to stop: its thread runs on, detached;
/// portfolio.hpp).
struct McEngineRun {
  std::string engine;
  double seconds = 0;
  int decided = 0;
  bool stopped = false;
  bool abandoned = false;
};

struct McStats {
  std::string engine;
  std::uint64_t states = 0;
  std::uint64_t transitions = 0;
  std::uint64_t executor_ticks = 0;  // executor calls (grouped valuations share one)
  int depth = 0;                     // deepest BFS level completed (ticks)
  bool complete = false;             // the whole reachable state space was explored
  double seconds = 0;
  double states_per_second = 0;
  std::uint64_t store_bytes = 0;
  double bytes_per_state = 0;
  int bits_per_state = 0;
  std::string stop_reason;  // non-empty when a cap stopped the search
  /// Explicit engine: per pass (states, transitions and time above are their sums, store
  /// bytes the largest pass's, bytes per state the average over passes).
  std::vector<McPassStats> passes;
  /// The portfolio: every engine it ran (empty for a single engine).
  std::vector<McEngineRun> engines;

  /// Some engine was abandoned and may still run: the process should end without running static
  /// destructors under it (std::_Exit after flushing its output), as the CLI does.
  bool abandoned() const {
    for (const auto& e : engines) {
      if (e.abandoned) return true;
    }
    return false;
  }
};

struct McResult {
  std::vector<PropertyResult> properties;
  McStats stats;
};

}  // namespace pdbt::mc

#pragma once
// The portfolio behind `pdbt verify --engine auto`: the explicit engine and the symbolic ones
// (k-induction, PDR, BMC) run side by side, one thread each, on models of their own (a model serves
// one thread). A property is decided by the first engine that settles it: `holds` (unbounded,
// or up to the depth asked for), `violated` with its trace, `reachable` with its witness, or
// proved unreachable. When every property is settled the other engines are stopped through
// their Deadline's interrupt flag, as SIGINT stops them; a property is `unknown` only when no
// engine settled it (each gave up, or a limit was reached), its message then says what each said.
//
// The symbolic legs join once the explicit engine has used `symbolic_after_cpu_seconds` of CPU
// time without settling everything (or has stopped without doing so): building their Z3
// encoding of a wide tree does not yet stop on the interrupt flag, so a mission the explicit
// engine decides at once (the house search: under 2 s) would otherwise wait for it. CPU time,
// not wall time, so that a loaded machine does not change which engines run.
//
// Traces stay shortest: the explicit engine searches breadth-first, and the symbolic engines'
// violations and witnesses come from their BMC at increasing depth (its first hit is at the
// fewest ticks any run needs), rebuilt and replayed through the executor by the engine.
// PropertyResult::engine and ::seconds say which engine decided each property and after how
// long; McStats::engines lists every engine run.
//
// The deadline is a hard bound: an engine that has not returned `abandon_after_seconds` after it
// was asked to stop (the deadline passed, an interrupt, or the others decided everything) is
// abandoned, because Z3 4.8.12 stops some queries neither at their timeout nor on Z3_interrupt.
// Its thread is detached and runs on, on a copy of the model that it alone owns (tree, policies
// and properties included), until it returns or the process ends. What it would have decided
// is `unknown` ("kind: abandoned ..."), never a verdict; McEngineRun::abandoned says so. Every
// leg runs on such a copy, so that any of them may be abandoned.
#include <functional>
#include <map>
#include <string>

#include "pdbt/mc/explicit.hpp"
#include "pdbt/mc/model.hpp"
#include "pdbt/mc/result.hpp"
#include "pdbt/mc/symbolic.hpp"

namespace pdbt::mc {

/// An engine as a leg runs it, on the leg's own thread: the leg's copy of the model, a deadline
/// whose interrupt is the leg's stop request, and the leg's progress sink.
using PortfolioEngine =
    std::function<McResult(const McModel&, const Deadline&, const ProgressSink&)>;

struct PortfolioOptions {
  /// Threads, one engine each: 1 explicit only, 2 adds k-induction, 3 adds PDR, 4 or more
  /// add BMC.
  /// 0: the machine's hardware threads.
  int jobs = 0;
  int depth = 0;  // ticks, every engine; 0: unbounded (k-induction up to its default k)
  std::uint64_t max_states = 50'000'000;  // explicit engine
  std::uint64_t max_memory_mb = 4096;     // explicit engine; PDR's Z3 allocations
  /// CPU seconds of the explicit engine before the symbolic legs start (0: at once).
  double symbolic_after_cpu_seconds = 2.0;
  /// The whole call; its interrupt (SIGINT) stops every engine.
  Deadline deadline;
  /// Called from the engines' threads, one call at a time; never after check_portfolio returns.
  ProgressSink progress;
  /// The grace a leg has to return once asked to stop; later it is abandoned. So a call with
  /// a deadline returns within the deadline plus this (and the copies of the model).
  double abandon_after_seconds = 1.0;
  /// Replaces the engine of the legs so named ("explicit", "kind", "pdr", "bmc"): for tests of
  /// the portfolio itself (an engine that ignores its stop request). Empty: the engines.
  std::map<std::string, PortfolioEngine> engines = {};
};

/// Returns a result per property (McSpec::properties order), with the stats of the explicit
/// engine's search (empty, with a stop reason, when it was abandoned) and McStats::engine "auto".
/// Never waits for an abandoned leg; the caller checks McStats::abandoned().
McResult check_portfolio(const McModel& model, const PortfolioOptions& options = {});

/// One engine alone (`pdbt verify --engine kind|pdr|bmc`) under the same hard bound: `run` on
/// a thread of its own, on a copy of the model, given `deadline` with a stop flag of its own
/// (set on `deadline`'s interrupt). Its result, unchanged, when it returns; when it has not
/// returned `abandon_after_seconds` after the deadline or the interrupt, it is abandoned as a
/// portfolio leg is: every property `unknown` ("kind: abandoned: ..."), McStats::engine
/// `engine` and McStats::engines that one engine, abandoned.
McResult check_alone(const McModel& model, const std::string& engine, PortfolioEngine run,
                     const Deadline& deadline, const ProgressSink& progress = {},
                     double abandon_after_seconds = 1.0);

}  // namespace pdbt::mc

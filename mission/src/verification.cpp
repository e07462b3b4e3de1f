// Running `pdbt verify`'s model checking (verification.hpp).
#include "pdbt/mission/verification.hpp"

#include <algorithm>
#include <cstdio>

#include "pdbt/mc/explicit.hpp"
#include "pdbt/mc/model.hpp"
#include "pdbt/mc/portfolio.hpp"
#include "pdbt/mc/symbolic.hpp"
#include "pdbt/policy/checker.hpp"

namespace pdbt::mission {
namespace {

// A conflict the static checker finds but no run reaches deserves a sentence. The note is worth
// at most 10 s, and never time beyond the verification's own deadline.
std::string static_conflict_note(const logic::PolicySet& policies, const mc::PropertyResult& r,
                                 const mc::Deadline& deadline) {
  if (r.verdict != mc::Verdict::Holds || r.bound) return "";
  std::int64_t left = deadline.remaining_ms();
  if (left == 0) return "";
  policy::CheckOptions options;
  options.timeout_ms = left < 0 ? 10000 : std::min<std::int64_t>(10000, left);
  options.findings = false;
  policy::CheckResult check = policy::check(policies, options);
  std::size_t unresolved = 0;
  for (const auto& c : check.conflicts) unresolved += !c.overridden;
  if (unresolved == 0) return "";
  return "the policies have " + std::to_string(unresolved) +
         " unresolved conflict(s) (pdbt check), but no run of this mission reaches one";
}

mc::McResult run_engine(const mc::McModel& model, const VerifyOptions& options,
                        const mc::Deadline& deadline) {
  switch (options.engine) {
    case Engine::Bmc:
    case Engine::KInduction:
    case Engine::Pdr: {
      mc::SymbolicOptions symbolic;
      symbolic.engine = options.engine == Engine::KInduction ? mc::SymbolicEngine::Kind
                        : options.engine == Engine::Pdr      ? mc::SymbolicEngine::Pdr
                                                             : mc::SymbolicEngine::Bmc;
      if (options.depth > 0) symbolic.depth = options.depth;
      if (options.engine == Engine::Pdr) {
        symbolic.timeout_ms = 0;  // only --timeout bounds it, as it bounds the explicit engine
        symbolic.max_memory_mb = options.max_memory_mb;
      }
      // On a thread of its own, abandoned if it overruns the deadline (Z3 may not stop).
      auto run = [symbolic](const mc::McModel& m, const mc::Deadline& d,
                            const mc::ProgressSink& progress) {
        mc::SymbolicOptions s = symbolic;
        s.deadline = d;
        s.progress = progress;
        return mc::verify_symbolic(m, s);
      };
      return mc::check_alone(model, mc::to_string(symbolic.engine), run, deadline,
                             options.progress);
    }
    case Engine::Auto: {
      mc::PortfolioOptions portfolio;
      portfolio.jobs = options.jobs;
      portfolio.depth = options.depth;
      portfolio.max_states = options.max_states;
      portfolio.max_memory_mb = options.max_memory_mb;
      portfolio.deadline = deadline;
      portfolio.progress = options.progress;
      return mc::check_portfolio(model, portfolio);
    }
    case Engine::Explicit:
      break;
  }
  mc::ExplicitOptions explicit_options;
  explicit_options.max_states = options.max_states;
  explicit_options.max_memory_mb = options.max_memory_mb;
  explicit_options.max_depth = options.depth;
  explicit_options.deadline = deadline;
  explicit_options.progress = options.progress;
  return mc::check_explicit(model, explicit_options);
}

}  // namespace

std::string progress_text(const mc::Progress& p) {
  std::string text = p.engine;
  if (p.pass > 0) text += " pass " + std::to_string(p.pass);
  text += ":";
  if (p.states > 0) {
    text += " " + std::to_string(p.states) + " states, " + std::to_string(p.transitions) +
            " transitions,";
  }
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.1f s", p.seconds);
  return text + " depth " + std::to_string(p.depth) + ", " + seconds;
}

logic::Result<mc::McResult> verify_mission(const bt::LoadedMission& mission,
                                           const bt::PropertySet& properties,
                                           const std::string& mission_file,
                                           const VerifyOptions& options) {
  logic::Result<mc::McResult> out;
  auto model = mc::McModel::create(mc::spec_of(mission, properties));
  if (!model.ok()) {
    for (auto d : model.diagnostics) {
      if (d.location.file.empty()) d.location.file = mission_file;
      out.diagnostics.push_back(std::move(d));
    }
    return out;
  }
  mc::Deadline deadline = mc::Deadline::after(options.timeout_seconds);
  deadline.interrupt = options.interrupt;
  mc::McResult result = run_engine(**model.value, options, deadline);
  for (std::size_t i = 0; i < result.properties.size(); ++i) {
    if (properties.properties[i].builtin != bt::BuiltinProperty::NoReachableConflict) continue;
    std::string note = static_conflict_note(mission.policies, result.properties[i], deadline);
    if (!note.empty()) result.properties[i].message = note;
  }
  out.value = std::move(result);
  return out;
}

Outcome outcome_of(const mc::McResult& result) {
  Outcome outcome = Outcome::Holds;
  for (const auto& r : result.properties) {
    if (r.verdict == mc::Verdict::Violated) outcome = worst(outcome, Outcome::Violated);
    if (r.verdict == mc::Verdict::Unknown) outcome = worst(outcome, Outcome::Unknown);
  }
  return outcome;
}

const mc::PropertyResult* first_counterexample(const mc::McResult& result) {
  for (const auto& r : result.properties) {
    if (r.verdict == mc::Verdict::Violated && r.trace) return &r;
  }
  return nullptr;
}

}  // namespace pdbt::mission

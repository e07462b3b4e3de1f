// Breadth-first explicit-state search (mc_explicit.hpp).
#include "pdbt/checker/mc_explicit.hpp"

#include <chrono>

#include "pdbt/checker/mc_store.hpp"

namespace pdbt::checker {

const char* to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::Holds:
      return "holds";
    case Verdict::Violated:
      return "violated";
    case Verdict::Unknown:
      return "unknown";
  }
  return "?";
}

namespace {
// What the search found for one property: the state whose transition decided it.
struct Finding {
  bool found = false;
  std::uint32_t state = StateStore::kNone;
  int depth = 0;  // ticks of the trace
};

std::vector<std::vector<std::int32_t>> path_to(const StateStore& store, std::uint32_t index) {
  std::vector<std::vector<std::int32_t>> path;
  for (std::uint32_t s = index; s != StateStore::kNone; s = store.parent(s)) {
    path.emplace_back();
    store.get(s, path.back());
  }
  return {path.rbegin(), path.rend()};
}

bool decided_by_finding(const bt::Property& p) {
  return p.form != bt::PropertyForm::Reachable;
}
}  // namespace

McResult check_explicit(const McModel& model, const ExplicitOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto& properties = model.spec().properties->properties;
  const std::size_t n = properties.size();
  StateStore store(model.layout().words);
  std::vector<Finding> findings(n);
  std::size_t open_properties = n;
  McResult result;
  McStats& stats = result.stats;
  stats.engine = "explicit";

  store.insert(model.initial_state(), StateStore::kNone);
  std::uint32_t cursor = 0, level_end = 1;
  int depth = 0;
  std::vector<std::int32_t> state;
  while (cursor < store.size() && open_properties > 0) {
    if (cursor == level_end) {
      ++depth;
      level_end = store.size();
      if (options.max_depth > 0 && depth >= options.max_depth) break;
    }
    store.get(cursor, state);
    const std::uint32_t parent = cursor++;
    model.for_each_transition(state, [&](const McTransition& t) {
      ++stats.transitions;
      for (std::size_t i = 0; i < n; ++i) {
        if (findings[i].found || t.monitor->outcomes[i] == bt::TickOutcome::None) continue;
        findings[i] = {true, parent, depth + 1};
        --open_properties;
      }
      if (t.next) store.insert(*t.next, parent);
      return true;
    });
    if (options.max_states > 0 && store.size() >= options.max_states) {
      stats.stop_reason = "stopped after " + std::to_string(store.size()) +
                          " states (--max-states " + std::to_string(options.max_states) + ")";
      break;
    }
    if (options.max_memory_mb > 0 && store.bytes() > options.max_memory_mb * 1024 * 1024) {
      stats.stop_reason = "stopped at " + std::to_string(store.bytes() >> 20) +
                          " MB of state store (--max-memory " +
                          std::to_string(options.max_memory_mb) + ")";
      break;
    }
  }
  const bool complete = cursor >= store.size() && stats.stop_reason.empty();
  stats.complete = complete;
  stats.depth = complete ? depth : std::max(0, depth - 1);
  // With all properties decided early the search stops; its verdicts are still exact.
  const bool bounded = !complete && stats.stop_reason.empty() && open_properties > 0;

  for (std::size_t i = 0; i < n; ++i) {
    const bt::Property& p = properties[i];
    PropertyResult& r = result.properties.emplace_back();
    r.name = p.name;
    const Finding& f = findings[i];
    if (f.found) {
      r.verdict = decided_by_finding(p) ? Verdict::Violated : Verdict::Holds;
      auto outcome = decided_by_finding(p) ? bt::TickOutcome::Violated : bt::TickOutcome::Witnessed;
      r.trace = rebuild_trace(model, path_to(store, f.state), static_cast<int>(i), outcome);
      if (!r.trace) r.message = "internal error: the trace could not be rebuilt";
      if (!decided_by_finding(p)) r.message = "reached at tick " + std::to_string(f.depth);
    } else if (complete) {
      r.verdict = decided_by_finding(p) ? Verdict::Holds : Verdict::Violated;
      if (!decided_by_finding(p)) r.message = "no run reaches it";
    } else if (bounded) {
      r.verdict = decided_by_finding(p) ? Verdict::Holds : Verdict::Violated;
      r.bound = options.max_depth;
      r.message = decided_by_finding(p)
                      ? "holds up to depth " + std::to_string(options.max_depth)
                      : "not reached within " + std::to_string(options.max_depth) + " ticks";
    } else {
      r.verdict = Verdict::Unknown;
      r.message = stats.stop_reason;
    }
  }
  stats.states = store.size();
  stats.executor_ticks = model.executor_ticks();
  stats.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  stats.states_per_second = stats.seconds > 0 ? double(stats.states) / stats.seconds : 0;
  stats.store_bytes = store.bytes();
  stats.bytes_per_state = stats.states ? double(stats.store_bytes) / double(stats.states) : 0;
  stats.bits_per_state = store.bits_per_state();
  return result;
}

namespace {
class ChoiceOracle final : public bt::Oracle {
 public:
  explicit ChoiceOracle(const std::vector<bt::OracleChoice>& choices) : choices_(choices) {}
  bt::Status leaf_outcome(int, bt::StatusMask) override {
    return next_ < choices_.size() ? choices_[next_++].outcome : bt::Status::Failure;
  }
  bool gate_open(int) override { return next_ < choices_.size() && choices_[next_++].open; }

 private:
  const std::vector<bt::OracleChoice>& choices_;
  std::size_t next_ = 0;
};

TraceStep make_step(const McModel& model, const std::vector<std::int32_t>& state,
                    const McTransition& t) {
  TraceStep step;
  const Situation& sit = *t.situation;
  step.facts = model.facts_of(t.valuation);
  step.statuses = sit.statuses;
  step.fired = sit.fired;
  step.any_conflict = sit.any_conflict;
  step.choices = *t.choices;
  // The full executor answer for this choice: tick the bt/ executor again, replaying it.
  bt::TreeState ts;
  ts.words.assign(state.begin(), state.begin() + model.layout().tree_words);
  ChoiceOracle oracle(step.choices);
  bt::TickInput in{&step.facts, &step.statuses, &oracle};
  model.executor().tick(ts, in, step.result);
  step.after = std::move(ts);
  return step;
}
}  // namespace

std::optional<Counterexample> rebuild_trace(const McModel& model,
                                            const std::vector<std::vector<std::int32_t>>& path,
                                            int property, bt::TickOutcome outcome) {
  Counterexample trace;
  for (std::size_t i = 0; i < path.size(); ++i) {
    bool found = false;
    const bool final_step = i + 1 == path.size();
    model.for_each_transition(path[i], [&](const McTransition& t) {
      bool match = final_step ? t.monitor->outcomes[static_cast<std::size_t>(property)] == outcome
                              : t.next && *t.next == path[i + 1];
      if (!match) return true;
      trace.steps.push_back(make_step(model, path[i], t));
      if (final_step) {
        const auto& p = model.spec().properties->properties[static_cast<std::size_t>(property)];
        bt::PropertyScope scope;
        scope.policies = model.spec().policies;
        scope.tree = model.spec().tree;
        trace.cause = bt::explain(p, *t.view, scope, outcome);
      }
      trace.steps.back().tick = static_cast<int>(i) + 1;
      found = true;
      return false;
    });
    if (!found) return std::nullopt;
  }
  return trace;
}

bt::TickOutcome replay_trace(const McModel& model, const Counterexample& trace, int property) {
  const McSpec& spec = model.spec();
  const bt::Tree& tree = *spec.tree;
  bt::TreeState ts = bt::initial_state(tree);
  bt::MonitorState monitor = bt::initial_monitor_state(*spec.properties);
  bt::MonitorResult outcomes;
  bt::TickResult result;
  bt::TickOutcome last_outcome = bt::TickOutcome::None;
  std::vector<bool> executing;
  for (const TraceStep& step : trace.steps) {
    ChoiceOracle oracle(step.choices);
    bt::TickInput in{&step.facts, &step.statuses, &oracle};
    model.executor().tick(ts, in, result);
    executing.assign(spec.policies->actions.size(), false);
    for (std::size_t x = 0; x < executing.size() && x < result.executing.size(); ++x) {
      executing[x] = result.executing[x] != 0;
    }
    bt::TickView view;
    view.tick = std::min(step.tick, model.layout().tick_cap);
    view.facts = &step.facts;
    view.statuses = &step.statuses;
    view.any_conflict = step.any_conflict;
    view.executing = &executing;
    view.node_status = result.returned.data();
    view.blackboard = ts.words.data() + tree.status_words + tree.memory_words;
    view.tick_ended = result.ok();
    bool last = !result.ok() || (!spec.repeat && bt::is_completed(result.root));
    bt::monitor_tick(*spec.properties, view, last, monitor, outcomes);
    last_outcome = outcomes.outcomes[static_cast<std::size_t>(property)];
  }
  return last_outcome;
}

}  // namespace pdbt::checker

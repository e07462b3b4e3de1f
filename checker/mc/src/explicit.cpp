// Breadth-first explicit-state search (mc_explicit.hpp).
#include "pdbt/mc/explicit.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <unordered_set>

#include "pass.hpp"
#include "pdbt/mc/store.hpp"

namespace pdbt::mc {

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

// The plan: every always/reachable property together (no counters), then the respond
// properties; with `split` false, everything in one product search.
struct PassPlan {
  std::vector<int> plain, respond;
};
PassPlan plan_passes(const bt::PropertySet& properties, bool split) {
  PassPlan plan;
  for (std::size_t i = 0; i < properties.properties.size(); ++i) {
    const bool respond = properties.properties[i].form == bt::PropertyForm::Respond;
    (split && respond ? plan.respond : plan.plain).push_back(static_cast<int>(i));
  }
  return plan;
}

std::optional<Counterexample> rebuild_pass_trace(const McModel& model,
                                                 const std::vector<int>& properties,
                                                 const std::vector<std::vector<std::int32_t>>& path,
                                                 int property, bt::TickOutcome outcome);

// The BFS of one pass: records findings, fills the pass's results and stats.
class PassSearch final : public detail::PassVisitor {
 public:
  PassSearch(const McModel& model, std::vector<int> properties, const ExplicitOptions& options,
             bool guarded = false)
      : model_(model),
        pass_(model, std::move(properties)),
        store_(pass_.words(), pass_.store_widths()),
        options_(options),
        guarded_(guarded) {
    pass_.set_limits({options.deadline, options.max_states, options.max_memory_mb * 1024 * 1024});
  }

  /// A guarded search gives up (and fills in nothing) once its respond counters multiply the
  /// state space: more than 1.5 times as many states as distinct states without the counters
  /// (+32).
  bool gave_up() const { return gave_up_; }
  /// After a guarded search: the respond properties whose own counter alone adds few states
  /// (at most 1.25x the distinct states without counters, + 8) in what it explored.
  std::vector<int> cheap_respond() const {
    std::vector<int> cheap;
    const auto& all = model_.spec().properties->properties;
    std::size_t slot = 0;
    for (int p : pass_.properties()) {
      if (all[static_cast<std::size_t>(p)].form != bt::PropertyForm::Respond) continue;
      if (slot < with_counter_.size() &&
          4 * with_counter_[slot].size() <= 5 * projections_.size() + 32)
        cheap.push_back(p);
      ++slot;
    }
    return cheap;
  }

  void run(McResult& result) {
    const auto start = std::chrono::steady_clock::now();
    const auto& all = model_.spec().properties->properties;
    McPassStats& stats = stats_;
    for (int p : pass_.properties())
      stats.properties.push_back(all[static_cast<std::size_t>(p)].name);
    std::size_t open = pass_.properties().size();
    store_.insert(pass_.initial_state(), StateStore::kNone);
    if (guarded_) remember_projection(pass_.initial_state());
    std::uint32_t cursor = 0, level_end = 1;
    std::vector<std::int32_t> state;
    while (cursor < store_.size() && open > 0) {
      if (cursor == level_end) {
        ++depth_;
        level_end = store_.size();
        if (options_.max_depth > 0 && depth_ >= options_.max_depth) break;
      }
      if (options_.deadline.passed()) {
        stats.stop_reason = options_.deadline.timed_out(depth_);
        break;
      }
      if ((cursor & 4095) == 0 && options_.progress) report_progress(start, result);
      store_.get(cursor, state);
      parent_ = cursor++;
      decided_.clear();
      if (!pass_.expand(state, *this)) {
        stats.stop_reason =
            pass_.timed_out() ? options_.deadline.timed_out(depth_) : pass_.cap_reason();
        break;
      }
      if (guarded_ && 2 * store_.size() > 3 * projections_.size() + 64) {
        gave_up_ = true;
        return;
      }
      for (int p : decided_) {
        pass_.retire(p);
        --open;
      }
      if (options_.max_states > 0 && store_.size() >= options_.max_states) {
        stats.stop_reason = "stopped after " + std::to_string(store_.size()) +
                            " states (--max-states " + std::to_string(options_.max_states) + ")";
        break;
      }
      if (options_.max_memory_mb > 0 && store_.bytes() > options_.max_memory_mb * 1024 * 1024) {
        stats.stop_reason = "stopped at " + std::to_string(store_.bytes() >> 20) +
                            " MB of state store (--max-memory " +
                            std::to_string(options_.max_memory_mb) + ")";
        break;
      }
    }
    const bool complete = cursor >= store_.size() && stats.stop_reason.empty();
    // With all properties decided early the search stops; its verdicts are still exact.
    const bool bounded = !complete && stats.stop_reason.empty() && open > 0;
    for (int i : pass_.properties())
      verdict(i, complete, bounded, result.properties[static_cast<std::size_t>(i)]);
    stats.complete = complete;
    stats.depth = complete ? depth_ : std::max(0, depth_ - 1);
    stats.states = store_.size();
    stats.transitions = pass_.transitions();
    stats.executor_ticks = pass_.executor_ticks();
    stats.store_bytes = store_.bytes();
    stats.bytes_per_state = stats.states ? double(stats.store_bytes) / double(stats.states) : 0;
    stats.bits_per_state = store_.bits_per_state();
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.stats.passes.push_back(stats);
  }

  // At most once a second: the pass's size so far.
  void report_progress(std::chrono::steady_clock::time_point start, const McResult& result) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_progress_ < std::chrono::seconds(1)) return;
    last_progress_ = now;
    Progress p;
    p.engine = "explicit";
    p.states = store_.size();
    p.transitions = pass_.transitions();
    p.depth = depth_;
    p.pass = static_cast<int>(result.stats.passes.size()) + 1;
    p.seconds = std::chrono::duration<double>(now - start).count();
    options_.progress(p);
  }

  bool visit(const detail::PassTransition& t) override {
    const auto& active = pass_.active();
    for (std::size_t j = 0; j < active.size(); ++j) {
      if (t.outcomes->outcomes[j] == bt::TickOutcome::None) continue;
      Finding& f = findings_[active[j]];
      if (f.found) continue;
      f = {true, parent_, depth_ + 1};
      decided_.push_back(active[j]);
    }
    if (t.next && store_.insert(*t.next, parent_).second && guarded_) remember_projection(*t.next);
    return true;
  }

 private:
  void verdict(int i, bool complete, bool bounded, PropertyResult& r) {
    const bt::Property& p = model_.spec().properties->properties[static_cast<std::size_t>(i)];
    r.name = p.name;
    const Finding& f = findings_[i];
    if (f.found) {
      r.verdict = decided_by_finding(p) ? Verdict::Violated : Verdict::Holds;
      auto outcome = decided_by_finding(p) ? bt::TickOutcome::Violated : bt::TickOutcome::Witnessed;
      r.trace =
          rebuild_pass_trace(model_, pass_.properties(), path_to(store_, f.state), i, outcome);
      if (!r.trace) r.message = "internal error: the trace could not be rebuilt";
      if (!decided_by_finding(p)) r.message = "reached at tick " + std::to_string(f.depth);
    } else if (complete) {
      r.verdict = decided_by_finding(p) ? Verdict::Holds : Verdict::Violated;
      if (!decided_by_finding(p)) r.message = "no run reaches it";
    } else if (bounded) {
      r.verdict = decided_by_finding(p) ? Verdict::Holds : Verdict::Violated;
      r.bound = options_.max_depth;
      r.message = decided_by_finding(p)
                      ? "holds up to depth " + std::to_string(options_.max_depth)
                      : "not reached within " + std::to_string(options_.max_depth) + " ticks";
    } else {
      r.verdict = Verdict::Unknown;
      r.message = stats_.stop_reason;
    }
  }

  // The state without its respond counters, hashed (a collision only makes the guard give up
  // earlier, never changes a verdict).
  void remember_projection(const std::vector<std::int32_t>& state) {
    const auto [begin, end] = pass_.counter_words();
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (std::size_t w = 0; w < state.size(); ++w) {
      if (static_cast<int>(w) >= begin && static_cast<int>(w) < end) continue;
      h = (h ^ static_cast<std::uint32_t>(state[w])) * 0x100000001b3ull;
    }
    projections_.insert(h);
    with_counter_.resize(static_cast<std::size_t>(end - begin));
    for (int c = begin; c < end; ++c) {
      const std::uint64_t hc =
          (h ^ (static_cast<std::uint64_t>(state[static_cast<std::size_t>(c)]) + 1)) *
          0x9e3779b97f4a7c15ull;
      with_counter_[static_cast<std::size_t>(c - begin)].insert(hc);
    }
  }

  const McModel& model_;
  detail::PassModel pass_;
  StateStore store_;
  const ExplicitOptions& options_;
  bool guarded_ = false, gave_up_ = false;
  std::unordered_set<std::uint64_t> projections_;
  std::vector<std::unordered_set<std::uint64_t>> with_counter_;  // per counter: projection + it
  std::map<int, Finding> findings_;
  std::vector<int> decided_;
  std::uint32_t parent_ = 0;
  int depth_ = 0;
  std::chrono::steady_clock::time_point last_progress_ = std::chrono::steady_clock::now();
  McPassStats stats_;
};

// A guarded search of `properties` (see PassSearch::gave_up); true when it finished and its
// results are in `result`. Else `cheap` receives PassSearch::cheap_respond() (empty when a cap
// stopped it: a cap stopping a joint search does not mean that smaller passes would not finish).
bool try_guarded_pass(const McModel& model, const std::vector<int>& properties,
                      const ExplicitOptions& options, McResult& result,
                      std::vector<int>* cheap = nullptr) {
  McResult attempt;
  attempt.properties.resize(result.properties.size());
  PassSearch search(model, properties, options, true);
  search.run(attempt);
  if (search.gave_up() || !attempt.stats.passes.back().stop_reason.empty()) {
    if (cheap && search.gave_up()) *cheap = search.cheap_respond();
    return false;
  }
  for (int p : properties) {
    result.properties[static_cast<std::size_t>(p)] =
        std::move(attempt.properties[static_cast<std::size_t>(p)]);
  }
  result.stats.passes.push_back(attempt.stats.passes.back());
  return true;
}

// Searching respond properties together saves a full search per property when their counters
// rarely differ from zero at the same time, and multiplies the state space when they do. So:
//  1. everything in one search, given up as soon as the counters multiply the states;
//  2. the always/reachable properties with the respond properties whose counter alone added few
//     states in (1), guarded the same way (given up: the always/reachable ones alone);
//  3. the other respond properties together, guarded; given up: one search each.
// Each search is an exact projection of the product (mc_pass.hpp): same verdicts, same
// shortest traces.
void run_passes(const McModel& model, const PassPlan& plan, const ExplicitOptions& options,
                McResult& result) {
  std::vector<int> all = plan.plain;
  all.insert(all.end(), plan.respond.begin(), plan.respond.end());
  if (plan.respond.empty()) {
    PassSearch(model, all, options).run(result);
    return;
  }
  std::vector<int> cheap;
  if (try_guarded_pass(model, all, options, result, &cheap)) return;
  std::vector<int> first = plan.plain;
  first.insert(first.end(), cheap.begin(), cheap.end());
  if (cheap.empty() || !try_guarded_pass(model, first, options, result)) {
    cheap.clear();
    if (!plan.plain.empty()) PassSearch(model, plan.plain, options).run(result);
  }
  std::vector<int> rest;
  for (int p : plan.respond) {
    if (std::find(cheap.begin(), cheap.end(), p) == cheap.end()) rest.push_back(p);
  }
  if (rest.size() > 1 && try_guarded_pass(model, rest, options, result)) return;
  for (int p : rest) PassSearch(model, {p}, options).run(result);
}
}  // namespace

McResult check_explicit(const McModel& model, const ExplicitOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const bt::PropertySet& properties = *model.spec().properties;
  McResult result;
  result.properties.resize(properties.properties.size());
  McStats& stats = result.stats;
  stats.engine = "explicit";
  run_passes(model, plan_passes(properties, options.split_passes), options, result);
  stats.complete = true;
  std::uint64_t bytes = 0;
  for (const McPassStats& p : stats.passes) {
    stats.states += p.states;
    stats.transitions += p.transitions;
    stats.executor_ticks += p.executor_ticks;
    stats.depth = std::max(stats.depth, p.depth);
    stats.complete = stats.complete && p.complete;
    stats.store_bytes = std::max(stats.store_bytes, p.store_bytes);
    stats.bits_per_state = std::max(stats.bits_per_state, p.bits_per_state);
    bytes += p.store_bytes;
    if (stats.stop_reason.empty()) stats.stop_reason = p.stop_reason;
  }
  stats.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  stats.states_per_second = stats.seconds > 0 ? double(stats.states) / stats.seconds : 0;
  stats.bytes_per_state = stats.states ? double(bytes) / double(stats.states) : 0;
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
                    std::uint64_t valuation, const Situation& sit,
                    const std::vector<bt::OracleChoice>& choices) {
  TraceStep step;
  step.facts = model.facts_of(valuation);
  step.statuses = sit.statuses;
  step.fired = sit.fired;
  step.any_conflict = sit.any_conflict;
  step.choices = choices;
  // The full executor answer for this choice: tick the bt/ executor again, replaying it.
  bt::TreeState ts;
  ts.words.assign(state.begin(), state.begin() + model.layout().tree_words);
  ChoiceOracle oracle(step.choices);
  bt::TickInput in{&step.facts, &step.statuses, &oracle};
  model.executor().tick(ts, in, step.result);
  step.after = std::move(ts);
  return step;
}

// Rebuilds a trace along a path of pass states (mc_pass.hpp) as rebuild_trace does for model
// states.
class PassTraceBuilder final : public detail::PassVisitor {
 public:
  PassTraceBuilder(const McModel& model, const std::vector<int>& properties)
      : model_(model), pass_(model, properties) {}

  std::optional<Counterexample> build(const std::vector<std::vector<std::int32_t>>& path,
                                      int property, bt::TickOutcome outcome) {
    const auto& active = pass_.active();
    slot_ = static_cast<std::size_t>(std::find(active.begin(), active.end(), property) -
                                     active.begin());
    property_ = property;
    outcome_ = outcome;
    for (std::size_t i = 0; i < path.size(); ++i) {
      state_ = &path[i];
      target_ = i + 1 < path.size() ? &path[i + 1] : nullptr;
      found_ = false;
      pass_.expand(path[i], *this, true);
      if (!found_) return std::nullopt;
      trace_.steps.back().tick = static_cast<int>(i) + 1;
    }
    return std::move(trace_);
  }

  bool visit(const detail::PassTransition& t) override {
    const bool match =
        target_ ? t.next && *t.next == *target_ : t.outcomes->outcomes[slot_] == outcome_;
    if (!match) return true;
    trace_.steps.push_back(make_step(model_, *state_, t.choice->valuation, *t.choice->situation,
                                     t.successor->choices));
    if (!target_) {
      const auto& p = model_.spec().properties->properties[static_cast<std::size_t>(property_)];
      bt::PropertyScope scope;
      scope.policies = model_.spec().policies;
      scope.tree = model_.spec().tree;
      trace_.cause = bt::explain(p, *t.view, scope, outcome_);
    }
    found_ = true;
    return false;
  }

 private:
  const McModel& model_;
  detail::PassModel pass_;
  std::size_t slot_ = 0;
  int property_ = 0;
  bt::TickOutcome outcome_ = bt::TickOutcome::None;
  const std::vector<std::int32_t>* state_ = nullptr;
  const std::vector<std::int32_t>* target_ = nullptr;
  bool found_ = false;
  Counterexample trace_;
};

std::optional<Counterexample> rebuild_pass_trace(const McModel& model,
                                                 const std::vector<int>& properties,
                                                 const std::vector<std::vector<std::int32_t>>& path,
                                                 int property, bt::TickOutcome outcome) {
  return PassTraceBuilder(model, properties).build(path, property, outcome);
}
}  // namespace

std::optional<Counterexample> rebuild_trace(const McModel& model,
                                            const std::vector<std::vector<std::int32_t>>& path,
                                            int property, bt::TickOutcome outcome,
                                            std::string* why) {
  Counterexample trace;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (model.too_wide(path[i])) {
      if (why) {
        *why = "the trace cannot be rebuilt: tick " + std::to_string(i + 1) + " leaves more than " +
               std::to_string(McModel::kMaxEnumeratedAtoms) + " atoms to the environment";
      }
      return std::nullopt;
    }
    bool found = false;
    const bool final_step = i + 1 == path.size();
    model.for_each_transition(path[i], [&](const McTransition& t) {
      bool match = final_step ? t.monitor->outcomes[static_cast<std::size_t>(property)] == outcome
                              : t.next && *t.next == path[i + 1];
      if (!match) return true;
      trace.steps.push_back(make_step(model, path[i], t.valuation, *t.situation, *t.choices));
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
    const bt::TickView view = model.tick_view(
        std::min(step.tick, model.layout().tick_cap), step.facts, step.statuses, step.any_conflict,
        executing, result.returned.data(), ts.words.data(), result.ok());
    const bool last = model.ends_run(result.ok(), result.root);
    bt::monitor_tick(*spec.properties, view, last, monitor, outcomes);
    last_outcome = outcomes.outcomes[static_cast<std::size_t>(property)];
  }
  return last_outcome;
}

}  // namespace pdbt::mc

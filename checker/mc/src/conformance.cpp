// Conformance of a recorded run to the abstract model (conformance.hpp): the run is re-stepped
// on the bt/ executor and the logic/ evaluator, tick by tick, and compared with itself.
#include "pdbt/mc/conformance.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "pdbt/bt/dynamics.hpp"
#include "pdbt/bt/executor.hpp"
#include "pdbt/logic/evaluator.hpp"

#include "conformance_held.hpp"
#include "conformance_numbers.hpp"

namespace pdbt::mc {

namespace {

using bt::Status;

// Answers each open leaf with the outcome the run shows for it (the k-th return of that node in
// the tick for its k-th question); gates answer open (search_gates tries the others).
class RunOracle final : public bt::Oracle {
 public:
  void begin(const bt::TraceTick& tick) {
    returns_.clear();
    for (const auto& r : tick.nodes) returns_[r.id].push_back(r.status);
    asked_.clear();
    refused_.clear();
    gate_asked_ = false;
  }
  Status leaf_outcome(int node, bt::StatusMask allowed) override {
    std::size_t k = asked_[node]++;
    auto it = returns_.find(node);
    if (it != returns_.end() && k < it->second.size()) {
      Status want = it->second[k];
      if (bt::contains(allowed, want)) return want;
      refused_.push_back({node, want, allowed});
    }
    for (Status s : {Status::Success, Status::Running, Status::Failure}) {
      if (bt::contains(allowed, s)) return s;
    }
    return Status::Failure;
  }
  bool gate_open(int) override {
    gate_asked_ = true;
    return true;
  }

  struct Refusal {
    int node;
    Status wanted;
    bt::StatusMask allowed;
  };
  const std::vector<Refusal>& refused() const { return refused_; }
  bool gate_asked() const { return gate_asked_; }

 private:
  std::map<int, std::vector<Status>> returns_;
  std::map<int, std::size_t> asked_;
  std::vector<Refusal> refused_;
  bool gate_asked_ = false;
};

std::string join(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out + "]";
}

std::string mask_text(bt::StatusMask mask) {
  std::vector<std::string> names;
  for (Status s : {Status::Running, Status::Success, Status::Failure}) {
    if (bt::contains(mask, s)) names.push_back(bt::to_string(s));
  }
  return join(names);
}

// Sorted: statuses, variables and conflicts are sets (a trace read from JSON has its object keys
// sorted).
std::vector<std::string> pair_texts(const std::vector<std::pair<std::string, std::string>>& v,
                                    const char* separator) {
  std::vector<std::string> out;
  for (const auto& [a, b] : v) out.push_back(a + separator + b);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> action_texts(const std::vector<bt::TraceAction>& v) {
  std::vector<std::string> out;
  for (const auto& a : v) out.push_back(a.path + (a.action.empty() ? "" : ":" + a.action));
  return out;
}

std::vector<std::string> ref_texts(const std::vector<bt::TraceNodeRef>& v) {
  std::vector<std::string> out;
  for (const auto& r : v) out.push_back(r.path);
  return out;
}

// The first node return where two return sequences differ, as (node path, model, run).
struct FirstDifference {
  std::string node, expected, actual;
};
FirstDifference first_difference(const std::vector<bt::TraceReturn>& model,
                                 const std::vector<bt::TraceReturn>& run) {
  std::size_t i = 0;
  while (i < model.size() && i < run.size() && model[i].id == run[i].id &&
         model[i].status == run[i].status) {
    ++i;
  }
  auto text = [](const std::vector<bt::TraceReturn>& v, std::size_t k) -> std::string {
    if (k >= v.size()) return "(no further return)";
    return v[k].path + " returns " + bt::to_string(v[k].status);
  };
  const std::string& path = i < run.size() ? run[i].path : i < model.size() ? model[i].path : "";
  return {path, text(model, i), text(run, i)};
}

// Checks one run; keeps the model's state between ticks.
class Checker {
 public:
  Checker(const bt::LoadedMission& mission, const ConformanceOptions& options,
          ConformanceResult& out)
      : m_(mission),
        options_(options),
        out_(out),
        evaluator_(mission.policies),
        executor_(mission.tree, static_cast<int>(mission.policies.actions.size())),
        state_(bt::initial_state(mission.tree)),
        recorder_(mission, "model"),
        numbers_(mission.policies),
        held_(mission),
        atoms_(mission.policies.atoms.size()) {
    const auto& p = mission.policies;
    for (std::size_t i = 0; i < p.policies.size(); ++i) policy_index_[p.policies[i].name] = i;
    for (std::size_t i = 0; i < p.actions.size(); ++i) action_index_[p.actions[i].name] = i;
  }

  bool node_table(const bt::Trace& run);
  /// Checks one tick; false when checking must stop.
  bool tick(const bt::TraceTick& run, bool more_follow);

 private:
  void deviate(int tick, std::string field, std::string node, std::string expected,
               std::string actual, std::string message) {
    if (static_cast<int>(out_.deviations.size()) >= options_.max_deviations) return;
    out_.deviations.push_back({tick, std::move(field), std::move(node), std::move(expected),
                               std::move(actual), std::move(message)});
  }
  std::optional<logic::Valuation> facts_of(const bt::TraceTick& run);
  /// Returns the facts with the atoms the model decides at the model's values.
  logic::Valuation check_dynamics(const bt::TraceTick& run, const logic::Valuation& facts);
  void compare_policy(const bt::TraceTick& run, const bt::TraceTick& model);
  bool compare_tree(const bt::TraceTick& run, const bt::TraceTick& model);
  bool tree_matches(const bt::TraceTick& run, const bt::TraceTick& model) const;
  const bt::TraceTick& record(const bt::TraceTick& run, const logic::Valuation& facts,
                              const logic::Evaluation& evaluation, const bt::TreeState& after);
  bool same_as_run(const bt::TraceTick& run, const logic::Evaluation& evaluation,
                   const bt::TreeState& after) const;
  bool search_gates(const bt::TraceTick& run, const logic::Valuation& facts,
                    const logic::Evaluation& evaluation, bt::TreeState& after);

  const bt::LoadedMission& m_;
  const ConformanceOptions& options_;
  ConformanceResult& out_;
  logic::Evaluator evaluator_;
  bt::Executor executor_;
  bt::TreeState state_;
  bt::TickResult result_;
  bt::TraceRecorder recorder_;
  RunOracle oracle_;
  detail::NumberConformance numbers_;
  detail::HeldConformance held_;
  std::size_t atoms_;
  logic::Valuation after_;  // the previous tick's facts with its effects (empty before tick 1)
  std::unordered_map<std::string, std::size_t> policy_index_, action_index_;
};

bool Checker::node_table(const bt::Trace& run) {
  const auto& nodes = m_.tree.nodes;
  bool same = run.nodes.size() == nodes.size();
  for (std::size_t i = 0; same && i < nodes.size(); ++i) {
    same = run.nodes[i].id == static_cast<int>(i) && run.nodes[i].path == nodes[i].path;
    if (!same) {
      deviate(0, "node-table", run.nodes[i].path, nodes[i].path, run.nodes[i].path,
              "node " + std::to_string(i) + " of the run is '" + run.nodes[i].path +
                  "', the mission's tree has '" + nodes[i].path + "'");
      return false;
    }
  }
  if (!same) {
    deviate(0, "node-table", "", std::to_string(nodes.size()) + " nodes",
            std::to_string(run.nodes.size()) + " nodes",
            "the run's node table has " + std::to_string(run.nodes.size()) +
                " nodes, the mission's tree " + std::to_string(nodes.size()));
  }
  return same;
}

std::optional<logic::Valuation> Checker::facts_of(const bt::TraceTick& run) {
  logic::Valuation facts(atoms_, false);
  bool ok = true;
  auto read = [&](const std::vector<std::string>& names, bool orders) {
    for (const std::string& name : names) {
      auto a = m_.policies.find_atom(name);
      const char* field = orders ? "orders" : "facts";
      if (!a) {
        deviate(run.tick, field, "", "a policy atom", name,
                "'" + name + "' is not an atom of the policy set");
        ok = false;
        continue;
      }
      bool is_order = m_.dynamics[static_cast<std::size_t>(*a)] == bt::Dynamics::Operator;
      if (is_order != orders) {
        deviate(run.tick, field, "", orders ? "facts" : "orders", name,
                "'" + name + "' is listed under " + field + " but its dynamics is " +
                    bt::to_string(m_.dynamics[static_cast<std::size_t>(*a)]));
      }
      facts[static_cast<std::size_t>(*a)] = true;
    }
  };
  read(run.facts, false);
  read(run.orders, true);
  if (!ok) return std::nullopt;
  detail::NumberReadings readings;
  auto findings = numbers_.check(run.extra, facts, &readings);
  for (auto& f : held_.check(readings)) findings.push_back(std::move(f));
  for (auto& f : findings) {
    deviate(run.tick, std::move(f.field), "", std::move(f.expected), std::move(f.actual),
            std::move(f.message));
  }
  return facts;
}

logic::Valuation Checker::check_dynamics(const bt::TraceTick& run, const logic::Valuation& facts) {
  logic::Valuation model = facts;
  for (std::size_t a = 0; a < atoms_; ++a) {
    bt::Dynamics d = m_.dynamics[a];
    bool first = after_.empty();
    // The value the model gives the atom, if it decides it.
    std::optional<bool> must = bt::forced_value(d, first, !first && after_[a]);
    if (!must || *must == static_cast<bool>(facts[a])) continue;
    model[a] = *must;
    const std::string& name = m_.policies.atoms[a].name;
    deviate(run.tick, "dynamics", "", name + (*must ? " true" : " false"),
            name + (facts[a] ? " true" : " false"),
            "'" + name + "' is " + (facts[a] ? "true" : "false") + " but its dynamics '" +
                bt::to_string(d) + "' (with the previous tick's effects) makes it " +
                (*must ? "true" : "false"));
  }
  if (!evaluator_.is_situation(facts)) {
    deviate(run.tick, "situation", "", "facts satisfying the axioms and constraints",
            join(run.facts),
            "the facts violate an axiom or constraint of the policy set: the model never "
            "chooses them");
  }
  return model;
}

void Checker::compare_policy(const bt::TraceTick& run, const bt::TraceTick& model) {
  auto compare = [&](const char* field, const std::vector<std::string>& e,
                     const std::vector<std::string>& a) {
    if (e == a) return;
    deviate(run.tick, field, "", join(e), join(a),
            std::string(field) + " differ from the policy evaluator's on the run's facts");
  };
  compare("fired", model.fired, run.fired);
  compare("statuses", pair_texts(model.statuses, "="), pair_texts(run.statuses, "="));
  compare("conflicts", pair_texts(model.conflicts, "/"), pair_texts(run.conflicts, "/"));
}

bool Checker::tree_matches(const bt::TraceTick& run, const bt::TraceTick& model) const {
  auto same_returns = [](const std::vector<bt::TraceReturn>& x,
                         const std::vector<bt::TraceReturn>& y) {
    return x.size() == y.size() && std::equal(x.begin(), x.end(), y.begin(), [](auto& p, auto& q) {
             return p.id == q.id && p.status == q.status;
           });
  };
  return same_returns(model.nodes, run.nodes) && model.root == run.root &&
         action_texts(model.executed) == action_texts(run.executed) &&
         action_texts(model.gated) == action_texts(run.gated) &&
         ref_texts(model.halted) == ref_texts(run.halted) &&
         pair_texts(model.variables, "=") == pair_texts(run.variables, "=") &&
         model.error == run.error;
}

// Returns false (stop) when the run's tree behaviour is not the model's.
bool Checker::compare_tree(const bt::TraceTick& run, const bt::TraceTick& model) {
  bool same = true;
  auto compare = [&](const char* field, const std::vector<std::string>& e,
                     const std::vector<std::string>& a, const std::string& what) {
    if (e == a) return;
    same = false;
    deviate(run.tick, field, "", join(e), join(a), what);
  };
  for (const auto& r : oracle_.refused()) {
    same = false;
    const std::string& path = m_.tree.nodes[static_cast<std::size_t>(r.node)].path;
    deviate(run.tick, "outcome", path, mask_text(r.allowed), bt::to_string(r.wanted),
            path + " returned " + bt::to_string(r.wanted) + ", which its binding does not allow " +
                "(outcomes " + mask_text(r.allowed) + ")");
  }
  if (!same) return false;  // the rest follows from the refused outcome
  auto d = first_difference(model.nodes, run.nodes);
  if (d.expected != d.actual) {
    same = false;
    deviate(run.tick, "nodes", d.node, d.expected, d.actual,
            "the run has " + d.actual + " where the model has " + d.expected);
  }
  if (model.root != run.root) {
    compare("root", {bt::to_string(model.root)}, {bt::to_string(run.root)},
            "the root returned another status than in the model");
  }
  compare("executed", action_texts(model.executed), action_texts(run.executed),
          "the executed actions are not the model's");
  compare("gated", action_texts(model.gated), action_texts(run.gated),
          "the nodes stopped by the policy gate are not the model's");
  compare("halted", ref_texts(model.halted), ref_texts(run.halted),
          "the halted leaves are not the model's");
  compare("variables", pair_texts(model.variables, "="), pair_texts(run.variables, "="),
          "the variables after the tick (the leaves' effects) are not the model's");
  if (model.error != run.error) {
    compare("error", {model.error}, {run.error}, "the executor's error is not the model's");
  }
  return same;
}

const bt::TraceTick& Checker::record(const bt::TraceTick& run, const logic::Valuation& facts,
                                     const logic::Evaluation& evaluation,
                                     const bt::TreeState& after) {
  recorder_.trace().ticks.clear();
  return recorder_.record(run.tick, facts, evaluation, result_, after);
}

// The fast path: the model's tick equals the run's, compared by ids and statuses without
// building the model's trace tick (the slow path, which names every difference, runs only when
// this says no).
bool Checker::same_as_run(const bt::TraceTick& run, const logic::Evaluation& evaluation,
                          const bt::TreeState& after) const {
  const logic::PolicySet& p = m_.policies;
  std::size_t fired = 0;
  for (bool f : evaluation.fired) fired += f;
  if (fired != run.fired.size() || !run.conflicts.empty() || !evaluation.unresolved.empty() ||
      run.statuses.size() != p.actions.size()) {
    return false;
  }
  for (const std::string& name : run.fired) {
    auto it = policy_index_.find(name);
    if (it == policy_index_.end() || !evaluation.fired[it->second]) return false;
  }
  for (const auto& [action, status] : run.statuses) {
    auto it = action_index_.find(action);
    if (it == action_index_.end() || status != logic::to_string(evaluation.status[it->second])) {
      return false;
    }
  }
  const bt::TickResult& r = result_;
  auto same_ids = [](const std::vector<int>& ids, const auto& refs) {
    return ids.size() == refs.size() &&
           std::equal(ids.begin(), ids.end(), refs.begin(),
                      [](int i, const auto& ref) { return i == ref.id; });
  };
  if (r.root != run.root || r.error != run.error || r.events.size() != run.nodes.size() ||
      !same_ids(r.executed, run.executed) || !same_ids(r.gated, run.gated) ||
      !same_ids(r.halted, run.halted) || run.variables.size() != m_.mission.variables.size()) {
    return false;
  }
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    if (r.events[i].node != run.nodes[i].id || r.events[i].status != run.nodes[i].status) {
      return false;
    }
  }
  const std::size_t base = static_cast<std::size_t>(m_.tree.status_words + m_.tree.memory_words);
  for (const auto& [name, text] : run.variables) {
    const bt::VariableSpec* v = m_.mission.find_variable(name);
    if (!v) return false;
    std::int32_t value =
        after.words[base + static_cast<std::size_t>(v - m_.mission.variables.data())];
    bool named =
        !v->values.empty() && value >= 0 && static_cast<std::size_t>(value) < v->values.size();
    if (text != (named ? v->values[static_cast<std::size_t>(value)] : std::to_string(value))) {
      return false;
    }
  }
  return true;
}

// The tree has Nav2 gated decorators: look for gate answers under which the model's tick is
// the run's (the run's trace does not record them).
bool Checker::search_gates(const bt::TraceTick& run, const logic::Valuation& facts,
                           const logic::Evaluation& evaluation, bt::TreeState& after) {
  bool found = false;
  bt::for_each_successor(executor_, state_, &facts, &evaluation.status,
                         [&](const bt::TreeState& next, const bt::TickResult& result, const auto&) {
                           recorder_.trace().ticks.clear();
                           const bt::TraceTick& t =
                               recorder_.record(run.tick, facts, evaluation, result, next);
                           if (!tree_matches(run, t)) return true;
                           found = true;
                           after = next;
                           result_ = result;
                           return false;
                         });
  return found;
}

bool Checker::tick(const bt::TraceTick& run, bool more_follow) {
  auto facts = facts_of(run);
  if (!facts) return false;
  logic::Valuation model_facts = check_dynamics(run, *facts);
  logic::Evaluation evaluation = evaluator_.evaluate(*facts);
  oracle_.begin(run);
  bt::TreeState after = state_;
  bt::TickInput input{&*facts, &evaluation.status, &oracle_};
  executor_.tick(after, input, result_);
  if (!oracle_.refused().empty() || !same_as_run(run, evaluation, after)) {
    bt::TraceTick model = record(run, *facts, evaluation, after);
    compare_policy(run, model);
    if (!tree_matches(run, model) && oracle_.refused().empty() && oracle_.gate_asked() &&
        search_gates(run, *facts, evaluation, after)) {
      model = recorder_.trace().ticks.back();
    }
    if (!compare_tree(run, model)) return false;
  }
  state_ = std::move(after);
  held_.after_tick(result_.events);
  // The persistent atoms after the tick: the effects on the model's values (a run's wrong value
  // is reported once, not again on every following tick).
  after_ = model_facts;
  for (std::size_t a = 0; a < atoms_; ++a) {
    if (result_.next_facts[a] != (*facts)[a]) after_[a] = result_.next_facts[a];
  }
  bool last = !result_.ok() || (bt::is_completed(result_.root) && !m_.mission.repeat);
  if (last && more_follow) {
    deviate(run.tick, "length", "", "the run ends at tick " + std::to_string(run.tick),
            "more ticks",
            "the model's run ends at this tick (the root returned " +
                std::string(bt::to_string(result_.root)) + ") but the run goes on");
    return false;
  }
  return true;
}

}  // namespace

ConformanceResult check_conformance(const bt::LoadedMission& mission, const bt::Trace& run,
                                    const ConformanceOptions& options) {
  ConformanceResult out;
  out.ticks = static_cast<int>(run.ticks.size());
  Checker checker(mission, options, out);
  if (!checker.node_table(run)) {
    out.stopped = true;
    return out;
  }
  for (std::size_t i = 0; i < run.ticks.size(); ++i) {
    ++out.ticks_checked;
    if (!checker.tick(run.ticks[i], i + 1 < run.ticks.size())) {
      out.stopped = i + 1 < run.ticks.size() || !out.deviations.empty();
      break;
    }
  }
  return out;
}

std::string describe(const ConformanceDeviation& d) {
  std::ostringstream out;
  out << "tick " << d.tick << ": " << d.field << ": " << d.message;
  if (!d.expected.empty() || !d.actual.empty()) {
    out << " (model: " << d.expected << "; run: " << d.actual << ")";
  }
  return out.str();
}

}  // namespace pdbt::mc

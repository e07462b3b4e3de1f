// The abstract transition system of a mission (mc_model.hpp). Successors come from the bt/
// executor; this file only chooses the environment's values and assembles states.
#include "pdbt/mc/model.hpp"

#include <algorithm>
#include <bit>
#include <unordered_set>

#include "held_numbers.hpp"
#include "pdbt/bt/dynamics.hpp"
#include "pdbt/mc/diagnostic_codes.hpp"
#include "pdbt/mc/number_regions.hpp"
#include "valuation_signature.hpp"

namespace pdbt::mc {

namespace {
// A comparison atom is its number's: it has no dynamics of its own.
void refuse_comparison_dynamics(McSpec& spec, const bt::LoadedMission& mission) {
  const auto& environment = mission.mission.environment;
  for (std::size_t i = 0; i < environment.size(); ++i) {
    const auto& [name, dynamics] = environment[i];
    auto atom = mission.policies.find_atom(name);
    if (!atom || !mission.policies.comparison_of(*atom) || dynamics == Dynamics::Free) continue;
    spec.refusals.push_back({logic::Severity::Error,
                             mission.mission.environment_locations[i],
                             "'" + name + "' compares a number, which takes any value of its " +
                                 "range at each tick; it cannot be '" + to_string(dynamics) + "'",
                             {},
                             codes::kModelInexactNumbers});
  }
}

// The explicit state keeps an int's value in a 32-bit word; a real's values are not finitely
// many.
void refuse_inexact_held(McSpec& spec) {
  for (std::size_t n = 0; n < spec.numbers.size(); ++n) {
    const logic::NumberVar& var = spec.policies->numbers[n];
    if (spec.numbers[n].free) continue;
    std::string why;
    if (var.kind != logic::NumberKind::Int) {
      why =
          "is a real that is not free: the model checker (every engine) keeps the value of an "
          "int number only; declare it int, or leave it free";
    } else if (!detail::held_int_range(var, spec.numbers[n], *spec.tree, static_cast<int>(n))
                    .fits_int32()) {
      why =
          "is held with values beyond 32-bit integers: the model checker keeps a held int in a "
          "32-bit word; narrow its range or its initial and set values";
    } else {
      continue;
    }
    spec.refusals.push_back({logic::Severity::Error,
                             spec.numbers[n].location,
                             "'" + var.name + "' " + why,
                             {},
                             codes::kModelInexactNumbers});
  }
}

}  // namespace

McSpec spec_of(const bt::LoadedMission& mission, const bt::PropertySet& properties) {
  McSpec spec;
  spec.tree = &mission.tree;
  spec.policies = &mission.policies;
  spec.properties = &properties;
  spec.dynamics = mission.dynamics;
  spec.repeat = mission.mission.repeat;
  spec.numbers = mission.numbers;
  refuse_comparison_dynamics(spec, mission);
  refuse_inexact_held(spec);
  add_number_regions(spec);
  return spec;
}

std::optional<logic::Diagnostic> held_number_refusal(const McSpec& spec,
                                                     const std::string& engine) {
  for (std::size_t n = 0; n < spec.numbers.size(); ++n) {
    if (spec.numbers[n].free) continue;
    return logic::Diagnostic{logic::Severity::Error,
                             spec.numbers[n].location,
                             engine + " keeps no number's value yet: '" +
                                 spec.policies->numbers[n].name +
                                 "' is held; pdbt verify (the explicit engine) checks it exactly",
                             {},
                             codes::kModelInexactNumbers};
  }
  return std::nullopt;
}

namespace {
constexpr std::uint64_t bit(int i) {
  return std::uint64_t{1} << i;
}

// The largest constant a `ticks` comparison uses, + 1 (1 when no formula uses ticks).
int tick_cap(const bt::PropertySet& properties) {
  int cap = 1;
  auto scan = [&](const bt::Formula& f) {
    for (const auto& node : f.nodes) {
      if (node.op == bt::FormulaOp::Ticks) cap = std::max(cap, node.value + 1);
    }
  };
  for (const auto& p : properties.properties) {
    scan(p.formula);
    scan(p.response);
  }
  return cap;
}

std::uint64_t atoms_read_by_scripts(const bt::Tree& tree) {
  std::uint64_t mask = 0;
  for (const auto& script : tree.scripts) {
    for (const auto& op : script.code) {
      if (op.code == bt::ScriptOpCode::LoadFact) mask |= bit(op.arg);
    }
  }
  return mask;
}

std::uint64_t atoms_read_by(const bt::Tree& tree) {
  std::uint64_t mask = atoms_read_by_scripts(tree);
  for (const auto& node : tree.nodes) {
    if (node.leaf.reads >= 0) mask |= bit(node.leaf.reads);
  }
  return mask;
}
}  // namespace

McModel::McModel(const McSpec& spec)
    : spec_(spec),
      executor_(*spec.tree, static_cast<int>(spec.policies->actions.size())),
      evaluator_(*spec.policies) {
  McLayout& l = layout_;
  l.tree_words = static_cast<int>(spec.tree->state_words());
  l.persistent_begin = l.tree_words;
  for (std::size_t a = 0; a < spec.dynamics.size(); ++a) {
    Dynamics d = spec.dynamics[a];
    if (bt::keeps_value(d)) {
      l.persistent_atoms.push_back(static_cast<int>(a));
      persistent_mask_ |= bit(static_cast<int>(a));
    }
  }
  held_ = std::make_shared<detail::HeldNumbers>(*spec.policies, spec.numbers, *spec.tree);
  l.number_begin = l.persistent_begin + static_cast<int>(l.persistent_atoms.size());
  l.number_words = held_->words();
  l.counter_begin = l.number_begin + l.number_words;
  l.counter_count = static_cast<int>(spec.properties->counter_count());
  l.tick_word = l.counter_begin + l.counter_count;
  l.tick_cap = tick_cap(*spec.properties);
  l.words = l.tick_word + 1;
  tree_relevant_ = atoms_read_by(*spec.tree);
  script_atoms_ = atoms_read_by_scripts(*spec.tree);
  node_reads_.resize(spec.tree->nodes.size());
  for (std::size_t n = 0; n < spec.tree->nodes.size(); ++n) {
    const bt::LeafBehavior& leaf = spec.tree->nodes[n].leaf;
    NodeReads& r = node_reads_[n];
    if (leaf.reads >= 0) r.atoms = bit(leaf.reads);
    if (leaf.performs >= 0 && leaf.gated) r.actions = std::uint32_t{1} << leaf.performs;
  }
  for (const auto& p : spec.properties->properties) {
    for (const bt::Formula* f : {&p.formula, &p.response}) {
      for (const auto& node : f->nodes) {
        if (node.op == bt::FormulaOp::Atom) property_atoms_ |= bit(node.index);
      }
      property_observables_.add(*f);
    }
  }
}

logic::Result<std::shared_ptr<McModel>> McModel::create(const McSpec& spec) {
  logic::Result<std::shared_ptr<McModel>> result;
  auto error = [&](std::string message, const char* code = codes::kModelTooLarge) {
    result.diagnostics.push_back({logic::Severity::Error, {}, std::move(message), {}, code});
    return result;
  };
  if (!spec.tree || !spec.policies || !spec.properties) {
    return error("incomplete model spec", codes::kModelIncomplete);
  }
  if (!spec.refusals.empty()) {
    result.diagnostics = spec.refusals;
    return result;
  }
  if (spec.policies->atoms.size() > 64) {
    return error("the model checker handles at most 64 atoms; the policies declare " +
                 std::to_string(spec.policies->atoms.size()));
  }
  if (spec.policies->actions.size() > 21)
    return error("the model checker handles at most 21 actions");
  if (spec.dynamics.size() != spec.policies->atoms.size()) {
    return error("the environment must give every atom a dynamics", codes::kModelIncomplete);
  }
  result.value = std::shared_ptr<McModel>(new McModel(spec));
  return result;
}

std::vector<std::int32_t> McModel::initial_state() const {
  std::vector<std::int32_t> words = bt::initial_state(*spec_.tree).words;
  words.resize(static_cast<std::size_t>(layout_.words), 0);
  return words;
}

std::vector<bool> McModel::facts_of(std::uint64_t valuation) const {
  std::vector<bool> facts(spec_.policies->atoms.size());
  for (std::size_t a = 0; a < facts.size(); ++a) facts[a] = (valuation >> a) & 1;
  return facts;
}

const Situation& McModel::situation(std::uint64_t valuation) const {
  auto it = situations_.find(valuation);
  if (it != situations_.end()) return it->second;
  return situations_.emplace(valuation, compute_situation(valuation)).first->second;
}

Situation McModel::compute_situation(std::uint64_t valuation) const {
  Situation s;
  std::vector<bool> facts = facts_of(valuation);
  s.valid = evaluator_.is_situation(facts);
  if (s.valid) {
    logic::Evaluation e = evaluator_.evaluate(facts);
    s.statuses = e.status;
    s.any_conflict = !e.unresolved.empty();
    for (std::size_t p = 0; p < e.fired.size(); ++p) {
      if (e.fired[p]) s.fired.push_back(static_cast<int>(p));
    }
    for (std::size_t x = 0; x < s.statuses.size(); ++x) {
      s.status_key |= std::uint64_t(s.statuses[x]) << (3 * x);
      // The executor's policy gate stops these (bt/src/leaves.cpp).
      if (s.statuses[x] == logic::ActionStatus::Forbidden ||
          s.statuses[x] == logic::ActionStatus::Conflict)
        s.blocked |= std::uint32_t{1} << x;
    }
  }
  return s;
}

void McModel::successors_for(const std::vector<std::int32_t>& state, std::uint64_t valuation,
                             const Situation& situation, std::vector<Successor>& out,
                             std::size_t& count) const {
  // `out` keeps its elements (and their buffers) from earlier states: only `count` are valid.
  count = 0;
  bt::TreeState tree_state;
  tree_state.words.assign(state.begin(), state.begin() + layout_.tree_words);
  std::vector<bool> facts = facts_of(valuation);
  std::size_t actions = spec_.policies->actions.size();
  bt::for_each_successor(
      executor_, tree_state, &facts, &situation.statuses,
      [&](const bt::TreeState& next, const bt::TickResult& r,
          const std::vector<bt::OracleChoice>& choices) {
        if (count == out.size()) out.emplace_back();
        Successor& s = out[count++];
        s.words.reserve(static_cast<std::size_t>(layout_.words));  // room for the tail
        s.words.assign(next.words.begin(), next.words.end());
        s.returned.assign(r.returned.begin(), r.returned.end());
        s.executing.assign(actions, false);
        for (std::size_t x = 0; x < actions && x < r.executing.size(); ++x) {
          s.executing[x] = r.executing[x] != 0;
        }
        s.next_facts = 0;
        for (std::size_t a = 0; a < r.next_facts.size(); ++a) {
          if (r.next_facts[a]) s.next_facts |= bit(static_cast<int>(a));
        }
        s.number_sets = held_->sets_of(r.events);
        s.root = r.root;
        s.ok = r.ok();
        s.error = r.error;
        s.choices.assign(choices.begin(), choices.end());
        s.read_atoms = 0;
        s.read_actions = 0;
        for (const bt::TickEvent& e : r.events) {
          const NodeReads& reads = node_reads_[static_cast<std::size_t>(e.node)];
          s.read_atoms |= reads.atoms;
          s.read_actions |= reads.actions;
        }
        return true;
      });
  executor_ticks_ += count;
}

namespace {
std::vector<int> bits_of(std::uint64_t mask) {
  std::vector<int> bits;
  for (int i = 0; i < 64; ++i) {
    if ((mask >> i) & 1) bits.push_back(i);
  }
  return bits;
}

// The valuation `base` with bits[j] set iff bit j of m is.
std::uint64_t deposit(std::uint64_t base, const std::vector<int>& bits, std::uint64_t m) {
  std::uint64_t v = base;
  for (std::size_t j = 0; j < bits.size(); ++j) {
    if ((m >> j) & 1) v |= bit(bits[j]);
  }
  return v;
}
}  // namespace

detail::ValuationSignature McModel::signature_of(std::uint64_t valuation, const Situation& sit,
                                                 const std::vector<bool>& facts) const {
  // Valuations that agree on every atom the tree or the next state looks at, on the values of
  // the properties' atom-only sub-formulas and on the policy statuses give identical
  // transitions (a quotient, not an approximation).
  const bool by_observables = property_observables_.usable();
  const std::uint64_t observable =
      tree_relevant_ | persistent_mask_ | (by_observables ? 0 : property_atoms_);
  const std::uint64_t seen_by_properties = by_observables ? property_observables_.values(facts) : 0;
  return {valuation & observable, sit.status_key, seen_by_properties, sit.any_conflict};
}

std::vector<int> McModel::representatives(std::uint64_t base, std::uint64_t open) const {
  const std::vector<Choice>& kept = choices(base, open);
  std::unordered_map<detail::ValuationSignature, int, detail::ValuationSignatureHash> index;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    index.emplace(signature_of(kept[i].valuation, *kept[i].situation, kept[i].facts),
                  static_cast<int>(i));
  }
  const std::vector<int> bits = bits_of(open);
  std::vector<int> out(std::size_t{1} << bits.size(), -1);
  for (std::uint64_t m = 0; m < out.size(); ++m) {
    const std::uint64_t v = deposit(base, bits, m);
    const Situation sit = compute_situation(v);
    if (!sit.valid) continue;
    out[m] = index.at(signature_of(v, sit, facts_of(v)));
  }
  return out;
}

const std::vector<McModel::Choice>& McModel::choices(std::uint64_t base, std::uint64_t open) const {
  auto key = std::make_pair(base, open);
  auto it = choice_cache_.find(key);
  if (it != choice_cache_.end()) return it->second;
  const std::vector<int> bits = bits_of(open);
  // Keep one valuation per signature. Only the kept ones are cached, so a tick with many free
  // atoms does not keep a situation per valuation.
  std::vector<Choice> out;
  std::unordered_set<detail::ValuationSignature, detail::ValuationSignatureHash> seen;
  const std::uint64_t combinations = std::uint64_t{1} << bits.size();
  std::vector<bool> facts;
  for (std::uint64_t m = 0; m < combinations; ++m) {
    const std::uint64_t v = deposit(base, bits, m);
    auto cached = situations_.find(v);
    Situation local;
    if (cached == situations_.end()) local = compute_situation(v);
    const Situation& sit = cached == situations_.end() ? local : cached->second;
    if (!sit.valid) continue;
    facts = facts_of(v);
    if (!seen.insert(signature_of(v, sit, facts)).second) continue;
    const Situation* kept = cached == situations_.end()
                                ? &situations_.emplace(v, std::move(local)).first->second
                                : &cached->second;
    out.push_back({v, kept, facts});
  }
  return choice_cache_.emplace(key, std::move(out)).first->second;
}

bt::TickView McModel::tick_view(int tick, const std::vector<bool>& facts,
                                const std::vector<logic::ActionStatus>& statuses, bool any_conflict,
                                const std::vector<bool>& executing, const bt::Status* returned,
                                const std::int32_t* tree_words, bool tick_ok) const {
  bt::TickView view;
  view.tick = tick;
  view.facts = &facts;
  view.statuses = &statuses;
  view.any_conflict = any_conflict;
  view.executing = &executing;
  view.node_status = returned;
  view.blackboard = tree_words + (spec_.tree->status_words + spec_.tree->memory_words);
  view.tick_ended = tick_ok;
  return view;
}

std::uint64_t McModel::persistent_values(const std::vector<std::int32_t>& state) const {
  std::uint64_t values = 0;
  for (std::size_t p = 0; p < layout_.persistent_atoms.size(); ++p) {
    if (state[static_cast<std::size_t>(layout_.persistent_begin) + p] != 0)
      values |= bit(layout_.persistent_atoms[p]);
  }
  return values;
}

McModel::Environment McModel::environment(bool first, std::uint64_t persistent) const {
  // Which atoms the environment may choose this tick; the others keep their stored value.
  Environment env;
  for (std::size_t a = 0; a < spec_.dynamics.size(); ++a) {
    const int i = static_cast<int>(a);
    const bool stored = (persistent >> i) & 1;
    const std::optional<bool> forced = bt::forced_value(spec_.dynamics[a], first, stored);
    if (!forced)
      env.open |= bit(i);
    else if (*forced)
      env.base |= bit(i);
  }
  return env;
}

McModel::Environment McModel::with_numbers(Environment env,
                                           const std::vector<std::int64_t>& values) const {
  const std::uint64_t fixed = held_->atoms();
  env.open &= ~fixed;
  env.base = (env.base & ~fixed) | held_->true_atoms(values);
  return env;
}

bool McModel::too_wide(const std::vector<std::int32_t>& state) const {
  const bool first = state[static_cast<std::size_t>(layout_.tick_word)] == 0;
  const std::uint64_t open = environment(first, persistent_values(state)).open & ~held_->atoms();
  return std::popcount(open) > kMaxEnumeratedAtoms;
}

bool McModel::reads_alike(const Group& group, std::uint64_t valuation, const Situation& sit) const {
  return ((group.valuation ^ valuation) & group.read_mask) == 0 &&
         ((group.blocked ^ sit.blocked) & group.blocked_mask) == 0;
}

void McModel::restrict_to_reads(Group& group) const {
  // A tick that failed may have stopped inside a node before recording its return: compare
  // everything the tree can read.
  const auto end = group.successors.begin() + static_cast<std::ptrdiff_t>(group.count);
  const bool all_ok =
      std::all_of(group.successors.begin(), end, [](const Successor& s) { return s.ok; });
  if (!all_ok) {
    group.read_mask = tree_relevant_ | persistent_mask_;
    group.blocked_mask = ~std::uint32_t{0};
    return;
  }
  group.read_mask = script_atoms_ | persistent_mask_;
  group.blocked_mask = 0;
  for (auto s = group.successors.begin(); s != end; ++s) {
    group.read_mask |= s->read_atoms;
    group.blocked_mask |= s->read_actions;
  }
}

void McModel::complete_successors(Group& group, int view_tick) const {
  // The words every transition of a successor shares; the rest are written per transition.
  const McLayout& l = layout_;
  for (std::size_t i = 0; i < group.count; ++i) {
    Successor& s = group.successors[i];
    s.words.resize(static_cast<std::size_t>(l.words));
    for (std::size_t p = 0; p < l.persistent_atoms.size(); ++p) {
      s.words[static_cast<std::size_t>(l.persistent_begin) + p] =
          (s.next_facts >> l.persistent_atoms[p]) & 1;
    }
    s.words[static_cast<std::size_t>(l.tick_word)] = view_tick;
  }
}

bool McModel::for_each_transition(const std::vector<std::int32_t>& state,
                                  const std::function<bool(const McTransition&)>& visit) const {
  if (too_wide(state)) return false;
  const McLayout& l = layout_;
  const int tick = state[static_cast<std::size_t>(l.tick_word)];
  const bool first = tick == 0;
  const int view_tick = std::min(tick + 1, l.tick_cap);
  const Environment unheld = environment(first, persistent_values(state));
  std::vector<std::vector<std::int64_t>> values;
  held_->candidates(state.data() + l.number_begin, first, values);
  // The executor reads the environment only at the condition leaves and gated actions it
  // ticks (and in scripts): valuations that agree there, and on the persistent atoms the next
  // state keeps, give the same ticks. Run the executor once per such class.
  std::size_t group_count = 0, ticks = 0;
  bt::MonitorState& monitor = monitor_scratch_;
  bt::MonitorResult& outcomes = outcome_scratch_;
  for (const std::vector<std::int64_t>& numbers : values) {
    const Environment env = with_numbers(unheld, numbers);
    for (const Choice& choice : choices(env.base, env.open)) {
      const std::uint64_t v = choice.valuation;
      const Situation& sit = *choice.situation;
      std::size_t g = 0;
      while (g < group_count && !reads_alike(groups_[g], v, sit)) ++g;
      if (g == group_count) {  // groups_ keeps the buffers of earlier states' groups
        if (group_count++ == groups_.size()) groups_.emplace_back();
        Group& fresh = groups_[g];
        fresh.valuation = v;
        fresh.blocked = sit.blocked;
        fresh.first_tick = ticks;
        successors_for(state, v, sit, fresh.successors, fresh.count);
        complete_successors(fresh, view_tick);
        restrict_to_reads(fresh);
        ticks += fresh.count;
      }
      Group& group = groups_[g];
      std::size_t tick_number = group.first_tick;
      for (std::size_t i = 0; i < group.count; ++i) {
        Successor& s = group.successors[i];
        const bt::TickView view = tick_view(view_tick, choice.facts, sit.statuses, sit.any_conflict,
                                            s.executing, s.returned.data(), s.words.data(), s.ok);
        const bool last = ends_run(s.ok, s.root);
        monitor.counters.assign(state.begin() + l.counter_begin,
                                state.begin() + l.counter_begin + l.counter_count);
        bt::monitor_tick(*spec_.properties, view, last, monitor, outcomes);
        if (!last) {
          held_->next_words(numbers, s.number_sets, s.words.data() + l.number_begin);
          for (int c = 0; c < l.counter_count; ++c) {
            s.words[static_cast<std::size_t>(l.counter_begin + c)] =
                monitor.counters[static_cast<std::size_t>(c)];
          }
        }
        McTransition t;
        t.valuation = v;
        t.situation = &sit;
        t.choices = &s.choices;
        t.root = s.root;
        t.tick_ok = s.ok;
        t.tick_error = &s.error;
        t.last = last;
        t.view = &view;
        t.monitor = &outcomes;
        t.next = last ? nullptr : &s.words;
        t.executor_tick = tick_number++;
        if (!visit(t)) return false;
      }
    }
  }
  return true;
}

}  // namespace pdbt::mc

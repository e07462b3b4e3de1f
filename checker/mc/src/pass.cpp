// One search pass of the explicit engine (mc_pass.hpp).
#include "pass.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <unordered_set>

#include "held_numbers.hpp"
#include "valuation_signature.hpp"

namespace pdbt::mc::detail {

namespace {
constexpr std::uint64_t bit(int i) {
  return std::uint64_t{1} << i;
}

std::uint64_t script_atoms(const bt::Tree& tree, int script) {
  std::uint64_t mask = 0;
  if (script < 0) return mask;
  for (const auto& op : tree.scripts[static_cast<std::size_t>(script)].code) {
    if (op.code == bt::ScriptOpCode::LoadFact) mask |= bit(op.arg);
  }
  return mask;
}

// Atoms a formula reads, the largest `ticks` constant + 1 and the nodes whose status it reads.
void scan_formula(const bt::Formula& f, std::uint64_t& atoms, int& tick_cap,
                  std::vector<int>& nodes) {
  for (const auto& node : f.nodes) {
    if (node.op == bt::FormulaOp::Atom) atoms |= bit(node.index);
    if (node.op == bt::FormulaOp::Ticks) tick_cap = std::max(tick_cap, node.value + 1);
    if (node.op == bt::FormulaOp::NodeStatus &&
        std::find(nodes.begin(), nodes.end(), node.index) == nodes.end())
      nodes.push_back(node.index);
  }
}
}  // namespace

PassModel::PassModel(const McModel& model, std::vector<int> properties)
    : model_(&model), properties_(std::move(properties)) {
  const McSpec& spec = model.spec();
  const bt::Tree& tree = *spec.tree;
  const McLayout& l = model.layout();
  tree_words_ = l.tree_words;
  persistent_begin_ = l.persistent_begin;
  number_begin_ = l.number_begin;
  number_words_ = l.number_words;
  counter_begin_ = number_begin_ + number_words_;
  for (int p : properties_) {
    const bt::Property& prop = spec.properties->properties[static_cast<std::size_t>(p)];
    if (prop.form == bt::PropertyForm::Respond) ++counter_count_;
    scan_formula(prop.formula, formula_atoms_, tick_cap_, distinct_by_.observed);
    scan_formula(prop.response, formula_atoms_, tick_cap_, distinct_by_.observed);
    observables_.add(prop.formula);
    observables_.add(prop.response);
  }
  tick_word_ = counter_begin_ + counter_count_;
  words_ = tick_word_ + 1;
  observable_ =
      model.tree_atoms() | model.persistent_mask() | (observables_.usable() ? 0 : formula_atoms_);
  node_atoms_.assign(tree.nodes.size(), 0);
  node_action_.assign(tree.nodes.size(), -1);
  for (std::size_t n = 0; n < tree.nodes.size(); ++n) {
    const bt::Node& node = tree.nodes[n];
    std::uint64_t& atoms = node_atoms_[n];
    if (node.leaf.reads >= 0) atoms |= bit(node.leaf.reads);
    for (int s : node.pre) atoms |= script_atoms(tree, s);
    for (int s : node.post) atoms |= script_atoms(tree, s);
    if (bt::has_script_param(node.kind)) atoms |= script_atoms(tree, node.params[0]);
    // A node may be halted without returning (no event): its on-halted script may read facts.
    halt_atoms_ |= script_atoms(tree, node.post[bt::kOnHalted]);
    if (node.leaf.performs >= 0 && node.leaf.gated) node_action_[n] = node.leaf.performs;
    if (atoms != 0 || node_action_[n] >= 0) distinct_by_.watched.push_back(static_cast<int>(n));
  }
  rebuild_subset();
}

void PassModel::rebuild_subset() {
  const auto& all = model_->spec().properties->properties;
  if (active_.empty() && subset_.properties.empty()) active_ = properties_;
  subset_ = {};
  int slot = 0;
  for (int p : properties_) {
    const bt::Property& prop = all[static_cast<std::size_t>(p)];
    const bool respond = prop.form == bt::PropertyForm::Respond;
    if (std::find(active_.begin(), active_.end(), p) != active_.end()) {
      subset_.properties.push_back(prop);
      subset_.properties.back().counter = respond ? slot : -1;
    }
    if (respond) {
      subset_.counter_limits.push_back(prop.within);
      ++slot;
    }
  }
}

void PassModel::retire(int property) {
  auto it = std::find(active_.begin(), active_.end(), property);
  if (it == active_.end()) return;
  // A respond property's counter is part of the pass state: freezing it would give states
  // that a trace rebuild (which evaluates every property) cannot reproduce.
  const auto& all = model_->spec().properties->properties;
  if (all[static_cast<std::size_t>(property)].form == bt::PropertyForm::Respond) return;
  active_.erase(it);
  rebuild_subset();
}

std::vector<std::int32_t> PassModel::initial_state() const {
  std::vector<std::int32_t> words = bt::initial_state(*model_->spec().tree).words;
  words.resize(static_cast<std::size_t>(words_), 0);
  return words;
}

bool PassModel::within_limits(std::uint64_t enumerated, std::size_t kept) {
  // A clock read per 1024 valuations: a few nanoseconds against the evaluator's microseconds.
  if ((enumerated & 1023) == 0 && limits_.deadline.passed()) {
    timed_out_ = true;
    return false;
  }
  if (limits_.max_choices > 0 && kept > limits_.max_choices) {
    cap_reason_ = "stopped after " + std::to_string(kept) +
                  " environment choices of one state (--max-states " +
                  std::to_string(limits_.max_choices) + ")";
    return false;
  }
  // A choice, its cached situation, their vectors and hash nodes: about 256 bytes.
  const std::uint64_t bytes = kept * (sizeof(PassChoice) + sizeof(Situation) + 160);
  if (limits_.max_bytes > 0 && bytes > limits_.max_bytes) {
    cap_reason_ = "stopped at " + std::to_string(bytes >> 20) +
                  " MB of environment choices of one state (--max-memory " +
                  std::to_string(limits_.max_bytes >> 20) + ")";
    return false;
  }
  return true;
}

// An odometer over the open atoms (increasing order of their bits), keeping the first valuation
// of each signature: what McModel::choices keeps, merged by this pass's coarser signature, so
// the same representatives, without a list of every valuation. A stopped enumeration is not
// cached (the search stops with it).
const std::vector<PassChoice>& PassModel::choices(std::uint64_t base, std::uint64_t open) {
  for (const auto& [key, list] : cache_) {
    if (key.first == base && key.second == open) return list;
  }
  std::vector<PassChoice> out;
  std::unordered_set<ValuationSignature, ValuationSignatureHash> seen;
  std::uint64_t enumerated = 0;
  std::uint64_t m = 0;
  do {
    if (!within_limits(++enumerated, out.size())) {
      partial_ = std::move(out);
      return partial_;
    }
    const std::uint64_t v = base | m;
    m = (m - open) & open;  // the next subset of `open`
    Situation local = model_->compute_situation(v);
    if (!local.valid) continue;
    std::vector<bool> facts = model_->facts_of(v);
    const std::uint64_t observed = observables_.usable() ? observables_.values(facts) : 0;
    if (!seen.insert(ValuationSignature{v & observable_, local.status_key, observed,
                                        local.any_conflict})
             .second)
      continue;
    std::uint64_t blocked = 0;  // the gate only asks whether an action is blocked
    for (std::size_t x = 0; x < local.statuses.size(); ++x) {
      const logic::ActionStatus st = local.statuses[x];
      if (st == logic::ActionStatus::Forbidden || st == logic::ActionStatus::Conflict)
        blocked |= bit(static_cast<int>(x));
    }
    out.push_back({v, &model_->situation(v), std::move(facts), blocked, observed});
  } while (m != 0);
  cache_.emplace_back(std::make_pair(base, open), std::move(out));
  return cache_.back().second;
}

std::vector<int> PassModel::store_widths() const {
  std::vector<int> widths(static_cast<std::size_t>(words_), 0);
  const bt::Tree& tree = *model_->spec().tree;
  for (int w = 0; w < tree.status_words && w < words_; ++w) widths[static_cast<std::size_t>(w)] = 3;
  for (const bt::Node& node : tree.nodes) {
    const std::vector<std::int64_t> maxima = bt::memory_maxima(node);
    for (std::size_t i = 0; i < maxima.size(); ++i) {
      const std::size_t w = static_cast<std::size_t>(node.memory) + i;
      if (maxima[i] > 0 && maxima[i] < (1 << 30) && w < widths.size())
        widths[w] = std::bit_width(static_cast<std::uint32_t>(2 * maxima[i]));  // zig-zag
    }
  }
  return widths;
}

bool PassModel::successors_within_limits() {
  if (limits_.deadline.passed()) {
    timed_out_ = true;
    return false;
  }
  // A successor's words, node returns, oracle answers and vector headers.
  const std::uint64_t each = sizeof(PassSuccessor) + 4 * static_cast<std::uint64_t>(tree_words_) +
                             2 * model_->spec().tree->nodes.size() + 64;
  const std::uint64_t bytes = pool_used_ * each;
  if (limits_.max_bytes > 0 && bytes > limits_.max_bytes) {
    cap_reason_ = "stopped at " + std::to_string(bytes >> 20) +
                  " MB of the successors of one state (--max-memory " +
                  std::to_string(limits_.max_bytes >> 20) + ")";
    return false;
  }
  return true;
}

std::size_t PassModel::class_of(const std::vector<std::int32_t>& state, const PassChoice& choice) {
  const std::uint64_t v = choice.valuation;
  const std::uint64_t key = choice.blocked;
  for (std::size_t c = 0; c < classes_.size(); ++c) {
    const TickClass& k = classes_[c];
    if ((v & k.atom_mask) == k.atoms && (key & k.status_mask) == k.status_key) return c;
  }
  TickClass k;
  k.first = pool_used_;
  k.atom_mask = model_->persistent_mask() | halt_atoms_;
  const std::size_t actions = model_->spec().policies->actions.size();
  tree_state_.words.assign(state.begin(), state.begin() + tree_words_);
  auto visit = [&](const bt::TreeState& next, const bt::TickResult& r,
                   const std::vector<bt::OracleChoice>& oracle) {
    if ((pool_used_ & 255) == 255 && !successors_within_limits()) return false;
    if (pool_used_ == pool_.size()) pool_.emplace_back();
    PassSuccessor& s = pool_[pool_used_++];
    s.tree_words.assign(next.words.begin(), next.words.end());
    s.returned.assign(r.returned.begin(), r.returned.end());
    s.executing.assign(actions, false);
    for (std::size_t x = 0; x < actions && x < r.executing.size(); ++x)
      s.executing[x] = r.executing[x] != 0;
    s.next_persistent = 0;
    for (int a : model_->layout().persistent_atoms) {
      if (r.next_facts[static_cast<std::size_t>(a)]) s.next_persistent |= bit(a);
    }
    s.number_sets = model_->held_numbers().sets_of(r.events);
    s.root = r.root;
    s.ok = r.ok();
    s.choices.assign(oracle.begin(), oracle.end());
    s.emitted.clear();
    s.emitted_once = false;
    for (const bt::TickEvent& e : r.events) {
      const auto n = static_cast<std::size_t>(e.node);
      k.atom_mask |= node_atoms_[n];
      if (node_action_[n] >= 0) k.status_mask |= bit(node_action_[n]);
    }
    return true;
  };
  // The values leaves set held numbers to follow the order of the tick's SUCCESS events, which
  // the distinct-successor merge does not compare: with held numbers, every answer sequence.
  if (model_->held_numbers().empty()) {
    bt::for_each_distinct_successor(model_->executor(), tree_state_, &choice.facts,
                                    &choice.situation->statuses, distinct_by_, visit);
  } else {
    bt::for_each_successor(model_->executor(), tree_state_, &choice.facts,
                           &choice.situation->statuses, visit);
  }
  k.count = pool_used_ - k.first;
  executor_ticks_ += k.count;
  k.atoms = v & k.atom_mask;
  k.status_key = key & k.status_mask;
  classes_.push_back(std::move(k));
  return classes_.size() - 1;
}

bool PassModel::emitted(const PassSuccessor& s, const std::vector<std::int32_t>& key) const {
  if (key.empty()) return s.emitted_once;
  const std::size_t n = key.size();
  for (std::size_t at = 0; at < s.emitted.size(); at += n) {
    if (std::equal(key.begin(), key.end(), s.emitted.begin() + static_cast<long>(at))) return true;
  }
  return false;
}

bool PassModel::seen_locally(const std::vector<std::int32_t>& next) {
  // Four independent multiply lanes over 64-bit chunks (a dependent chain over 780 words
  // would cost more than the comparison it saves).
  std::uint64_t lane[4] = {1, 2, 3, 4};
  const std::size_t chunks = next.size() / 2;
  const auto* words = reinterpret_cast<const unsigned char*>(next.data());
  for (std::size_t c = 0; c < chunks; ++c) {
    std::uint64_t w;
    std::memcpy(&w, words + 8 * c, 8);
    lane[c & 3] = (lane[c & 3] ^ w) * 0x9e3779b97f4a7c15ull;
  }
  if (next.size() & 1) lane[0] ^= static_cast<std::uint32_t>(next.back());
  std::uint64_t h = lane[0] ^ (lane[1] >> 17) ^ (lane[2] << 13) ^ (lane[3] >> 31);
  h = (h ^ (h >> 29)) * 0xbf58476d1ce4e5b9ull;
  h ^= h >> 32;
  if (local_table_.empty() || local_entries_.size() * 2 >= local_table_.size()) {
    // Grow (or start): re-insert this expansion's entries.
    local_table_.assign(std::max<std::size_t>(1024, local_table_.size() * 2), 0);
    for (std::size_t e = 0; e < local_entries_.size(); ++e) {
      std::size_t slot = local_entries_[e].first & (local_table_.size() - 1);
      while (local_table_[slot] >> 32 == generation_) slot = (slot + 1) & (local_table_.size() - 1);
      local_table_[slot] = (generation_ << 32) | (e + 1);
    }
  }
  const std::size_t mask = local_table_.size() - 1;
  const std::size_t n = next.size();
  std::size_t slot = h & mask;
  while (local_table_[slot] >> 32 == generation_) {
    const auto& [eh, offset] = local_entries_[(local_table_[slot] & 0xFFFFFFFFu) - 1];
    if (eh == h &&
        std::equal(next.begin(), next.end(), local_arena_.begin() + static_cast<long>(offset)))
      return true;
    slot = (slot + 1) & mask;
  }
  local_table_[slot] = (generation_ << 32) | (local_entries_.size() + 1);
  local_entries_.emplace_back(h, local_arena_.size());
  local_arena_.insert(local_arena_.end(), next.begin(), next.begin() + static_cast<long>(n));
  return false;
}

void PassModel::held_numbers_next(const std::vector<std::int64_t>& numbers,
                                  const PassSuccessor& s) {
  emit_key_.assign(monitor_.counters.begin(), monitor_.counters.end());
  emit_key_.resize(static_cast<std::size_t>(counter_count_ + number_words_));
  model_->held_numbers().next_words(numbers, s.number_sets, emit_key_.data() + counter_count_);
}

bool PassModel::expand(const std::vector<std::int32_t>& state, PassVisitor& visitor, bool all) {
  ++generation_;  // forgets the previous expansion's successors
  local_entries_.clear();
  local_arena_.clear();
  const int tick = state[static_cast<std::size_t>(tick_word_)];
  std::uint64_t persistent = 0;
  const auto& atoms = model_->layout().persistent_atoms;
  for (std::size_t p = 0; p < atoms.size(); ++p) {
    if (state[static_cast<std::size_t>(persistent_begin_) + p] != 0) persistent |= bit(atoms[p]);
  }
  const McModel::Environment unheld = model_->environment(tick == 0, persistent);
  classes_.clear();
  pool_used_ = 0;
  next_.assign(static_cast<std::size_t>(words_), 0);
  const HeldNumbers& held = model_->held_numbers();
  held.candidates(state.data() + number_begin_, tick == 0, number_values_);
  for (const std::vector<std::int64_t>& numbers : number_values_) {
    const McModel::Environment env = model_->with_numbers(unheld, numbers);
    if (!expand_choices(state, env, numbers, visitor, all)) return false;
  }
  return true;
}

bool PassModel::expand_choices(const std::vector<std::int32_t>& state,
                               const McModel::Environment& env,
                               const std::vector<std::int64_t>& numbers, PassVisitor& visitor,
                               bool all) {
  const int tick = state[static_cast<std::size_t>(tick_word_)];
  const int view_tick = std::min(tick + 1, tick_cap_);
  const auto& atoms = model_->layout().persistent_atoms;
  // Transitions of equal property signatures are alike only for one choice of the numbers.
  for (TickClass& k : classes_) k.signatures.clear();
  const std::vector<PassChoice>& list = choices(env.base, env.open);
  if (timed_out_ || !cap_reason_.empty()) return false;
  for (const PassChoice& choice : list) {
    if (limits_.deadline.passed()) {  // each choice may tick the executor many times
      timed_out_ = true;
      return false;
    }
    const Situation& sit = *choice.situation;
    TickClass* k = &classes_[class_of(state, choice)];
    if (timed_out_ || !cap_reason_.empty()) return false;  // the class is incomplete
    transitions_ += k->count;
    // The property signature: everything the pass's formulas see besides the tick's result.
    const PropertySignature signature{
        observables_.usable() ? choice.observed : choice.valuation & formula_atoms_, sit.status_key,
        sit.any_conflict};
    if (!all) {
      if (std::find(k->signatures.begin(), k->signatures.end(), signature) != k->signatures.end())
        continue;
      k->signatures.push_back(signature);
    }
    for (std::size_t i = k->first; i < k->first + k->count; ++i) {
      PassSuccessor& s = pool_[i];
      const bt::TickView view =
          model_->tick_view(view_tick, choice.facts, sit.statuses, sit.any_conflict, s.executing,
                            s.returned.data(), s.tree_words.data(), s.ok);
      const bool last = model_->ends_run(s.ok, s.root);
      monitor_.counters.assign(state.begin() + counter_begin_,
                               state.begin() + counter_begin_ + counter_count_);
      bt::monitor_tick(subset_, view, last, monitor_, outcomes_);
      PassTransition t;
      t.choice = &choice;
      t.successor = &s;
      t.view = &view;
      t.outcomes = &outcomes_;
      if (!last) {
        held_numbers_next(numbers, s);
        const bool fresh = !emitted(s, emit_key_);
        if (fresh || all) {
          if (fresh) {
            s.emitted_once = true;
            s.emitted.insert(s.emitted.end(), emit_key_.begin(), emit_key_.end());
          }
          std::copy(s.tree_words.begin(), s.tree_words.end(), next_.begin());
          for (std::size_t p = 0; p < atoms.size(); ++p) {
            next_[static_cast<std::size_t>(persistent_begin_) + p] =
                (s.next_persistent >> atoms[p]) & 1;
          }
          for (int c = 0; c < counter_count_; ++c) {
            next_[static_cast<std::size_t>(counter_begin_ + c)] =
                monitor_.counters[static_cast<std::size_t>(c)];
          }
          std::copy(emit_key_.begin() + counter_count_, emit_key_.end(),
                    next_.begin() + number_begin_);
          next_[static_cast<std::size_t>(tick_word_)] = view_tick;
          if (all || !seen_locally(next_)) t.next = &next_;
        }
      }
      if (!visitor.visit(t)) return false;
    }
  }
  return true;
}

}  // namespace pdbt::mc::detail

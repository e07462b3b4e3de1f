// Building the DTMC / MDP of a mission (build.hpp).
#include "pdbt/prob/build.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <map>

#include "draws.hpp"
#include "pdbt/prob/diagnostic_codes.hpp"
#include "state_index.hpp"
#include "successor_slots.hpp"

namespace pdbt::prob {
namespace {

// One transition of the model from the state being expanded, for one representative.
struct Outcome {
  double weight = 1;                         // product of the quantified leaves' weights
  std::vector<std::pair<int, int>> answers;  // (question, answer) of unquantified questions
  std::uint32_t labels = 0;
  int slot = -1;  // the successor's slot in Expansion::slots, -1: the run ends
};

// A question the scheduler answers: a leaf without weights (2 * node) or a gate (2 * node + 1).
int question_of(const bt::OracleChoice& c) {
  return 2 * c.node + (c.gate ? 1 : 0);
}
int answer_of(const bt::OracleChoice& c) {
  return c.gate ? (c.open ? 1 : 0) : static_cast<int>(c.outcome);
}

// What one state's transitions give the scheduler and the draws (kept across states for
// its buffers).
struct Expansion {
  std::vector<std::vector<Outcome>> by_representative;
  detail::SuccessorSlots slots;
  std::vector<int> questions;             // sorted
  std::vector<std::vector<int>> domains;  // per question, sorted answers

  void reset(std::size_t representatives, const mc::McLayout& layout) {
    if (by_representative.size() < representatives) by_representative.resize(representatives);
    for (std::size_t r = 0; r < representatives; ++r) by_representative[r].clear();
    slots.reset(layout.words, layout.counter_begin, layout.counter_count);
    questions.clear();
    domains.clear();
  }
};

class Builder {
 public:
  Builder(const mc::McModel& model, const ProbSpec& spec, const std::vector<Target>& targets,
          const BuildOptions& options)
      : model_(model),
        spec_(spec),
        targets_(targets),
        options_(options),
        draws_(model, spec),
        index_(model.layout().words) {}

  logic::Result<BuiltChain> run();

 private:
  bool error(std::string message, const char* code = codes::kModel) {
    result_.diagnostics.push_back({logic::Severity::Error, {}, std::move(message), {}, code});
    return false;
  }
  std::string timed_out() const {
    return options_.deadline.interrupted()
               ? "interrupted while building the probabilistic model"
               : "timed out after " + number(options_.deadline.seconds) +
                     " s while building the probabilistic model (" + std::to_string(index_.size()) +
                     " states)";
  }
  static std::string number(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", x);
    return text;
  }
  bool expand(int s);
  bool enumerate(const std::vector<std::int32_t>& state, const detail::Draws& draws, Expansion& x);
  bool add_distributions(const detail::Draws& draws, Expansion& x);
  int open_question(const std::vector<detail::RepresentativeMass>& draw, const Expansion& x,
                    const std::vector<int>& answers) const;
  bool branch(const std::vector<detail::RepresentativeMass>& draw, Expansion& x,
              std::vector<int>& answers, std::vector<std::vector<Edge>>& seen,
              std::size_t& branches);
  void distribution_of(const std::vector<detail::RepresentativeMass>& draw, Expansion& x,
                       const std::vector<int>& answers,
                       std::map<std::pair<int, std::uint32_t>, double>& out);

  const mc::McModel& model_;
  const ProbSpec& spec_;
  const std::vector<Target>& targets_;
  const BuildOptions& options_;
  detail::DrawCache draws_;
  detail::StateIndex index_;
  Expansion expansion_;
  Chain chain_;
  std::uint64_t transitions_ = 0;
  logic::Result<BuiltChain> result_;
};

bool Builder::enumerate(const std::vector<std::int32_t>& state, const detail::Draws& draws,
                        Expansion& x) {
  x.reset(draws.representative_of.size(), model_.layout());
  std::map<int, std::vector<int>> domains;
  std::uint64_t valuation = ~std::uint64_t{0};  // transitions come in runs of one valuation
  int representative = -1;
  const bool complete = model_.for_each_transition(state, [&](const mc::McTransition& t) {
    ++transitions_;
    if (t.valuation != valuation) {
      valuation = t.valuation;
      representative = draws.representative_of.at(t.valuation);
    }
    // A representative no draw gives mass contributes nothing (and its successors must not
    // become states).
    if (!draws.drawn[static_cast<std::size_t>(representative)]) return !options_.deadline.passed();
    Outcome o;
    for (const bt::OracleChoice& c : *t.choices) {
      const auto& w = spec_.leaves[static_cast<std::size_t>(c.node)];
      if (!c.gate && w) {
        o.weight *= w->of(c.outcome);
        continue;
      }
      const int q = question_of(c), a = answer_of(c);
      auto clash =
          std::find_if(o.answers.begin(), o.answers.end(), [&](auto& qa) { return qa.first == q; });
      if (clash != o.answers.end() && clash->second != a) return true;  // no scheduler answers both
      if (clash == o.answers.end()) o.answers.emplace_back(q, a);
      auto& d = domains[q];
      if (std::find(d.begin(), d.end(), a) == d.end()) d.push_back(a);
    }
    if (o.weight <= 0) return true;
    for (std::size_t i = 0; i < targets_.size(); ++i) {
      const Target& target = targets_[i];
      if (t.monitor->outcomes[static_cast<std::size_t>(target.property)] == target.outcome)
        o.labels |= std::uint32_t{1} << i;
    }
    if (!t.last) o.slot = x.slots.slot_of(t.executor_tick, t.next->data());
    x.by_representative[static_cast<std::size_t>(representative)].push_back(std::move(o));
    return !options_.deadline.passed();
  });
  if (!complete) {
    if (options_.deadline.passed()) return error(timed_out(), codes::kLimit);
    return error("a state leaves more than " + std::to_string(mc::McModel::kMaxEnumeratedAtoms) +
                     " atoms to the environment: too wide to enumerate",
                 codes::kLimit);
  }
  for (auto& [q, d] : domains) {
    std::sort(d.begin(), d.end());
    x.questions.push_back(q);
    x.domains.push_back(d);
  }
  return true;
}

// The successor distribution of one scheduler choice: the draw `draw` and the answers (per
// question of x, an answer). Keyed by (successor, labels) with kEnd successors keyed by -1 - i
// for distinct ends... ends with equal labels are merged.
void Builder::distribution_of(const std::vector<detail::RepresentativeMass>& draw, Expansion& x,
                              const std::vector<int>& answers,
                              std::map<std::pair<int, std::uint32_t>, double>& out) {
  for (const auto& [rep, mass] : draw) {
    for (const Outcome& o : x.by_representative[static_cast<std::size_t>(rep)]) {
      bool consistent = true;
      for (const auto& [q, a] : o.answers) {
        const auto at =
            std::lower_bound(x.questions.begin(), x.questions.end(), q) - x.questions.begin();
        if (answers[static_cast<std::size_t>(at)] != a) consistent = false;
      }
      if (!consistent) continue;
      const int target = o.slot < 0 ? kEnd : x.slots.state_of(o.slot, index_);
      out[{target, o.labels}] += mass * o.weight;
    }
  }
}

// The first question (index into x.questions) that some outcome of `draw` consistent with the
// answers so far asks and that has no answer yet; -1 when none does.
int Builder::open_question(const std::vector<detail::RepresentativeMass>& draw, const Expansion& x,
                           const std::vector<int>& answers) const {
  int open = -1;
  for (const auto& [rep, mass] : draw) {
    for (const Outcome& o : x.by_representative[static_cast<std::size_t>(rep)]) {
      int unanswered = -1;
      bool consistent = true;
      for (const auto& [q, a] : o.answers) {
        const auto at = static_cast<int>(
            std::lower_bound(x.questions.begin(), x.questions.end(), q) - x.questions.begin());
        const int given = answers[static_cast<std::size_t>(at)];
        if (given >= 0 && given != a) consistent = false;
        if (given < 0 && (unanswered < 0 || at < unanswered)) unanswered = at;
      }
      if (consistent && unanswered >= 0 && (open < 0 || unanswered < open)) open = unanswered;
    }
  }
  return open;
}

// The scheduler's choices for one draw, answering only the questions a consistent outcome
// still asks (a leaf asked only after another failed needs no answer when it succeeded): each
// branch ends when every consistent outcome is fully answered, and then has one distribution
// whatever the unasked questions' answers would be.
bool Builder::branch(const std::vector<detail::RepresentativeMass>& draw, Expansion& x,
                     std::vector<int>& answers, std::vector<std::vector<Edge>>& seen,
                     std::size_t& branches) {
  const int open = open_question(draw, x, answers);
  if (open >= 0) {
    for (int a : x.domains[static_cast<std::size_t>(open)]) {
      answers[static_cast<std::size_t>(open)] = a;
      if (!branch(draw, x, answers, seen, branches)) return false;
    }
    answers[static_cast<std::size_t>(open)] = -1;
    return true;
  }
  if (++branches > options_.max_choices)
    return error("a state offers the scheduler more than " + std::to_string(options_.max_choices) +
                     " choices",
                 codes::kLimit);
  std::map<std::pair<int, std::uint32_t>, double> d;
  distribution_of(draw, x, answers, d);
  std::vector<Edge> edges;
  double total = 0;
  for (const auto& [key, p] : d) {
    edges.push_back({p, key.first, key.second});
    total += p;
  }
  // Every branch must be a whole distribution: else the executor asked a question outside the
  // answers seen for it (a bug, not an input error).
  if (std::abs(total - 1) > 1e-9)
    return error(
        "internal: a scheduler choice's successor probabilities sum to " + std::to_string(total),
        codes::kInternal);
  if (std::find(seen.begin(), seen.end(), edges) == seen.end()) seen.push_back(std::move(edges));
  return true;
}

bool Builder::add_distributions(const detail::Draws& draws, Expansion& x) {
  std::vector<std::vector<Edge>> seen;
  std::vector<int> answers(x.questions.size(), -1);  // -1: not answered (not asked)
  std::size_t branches = 0;
  for (const auto& draw : draws.per_choice) {
    if (!branch(draw, x, answers, seen, branches)) return false;
  }
  for (const auto& edges : seen) chain_.add_choice(edges);
  return true;
}

bool Builder::expand(int s) {
  const std::size_t words = static_cast<std::size_t>(model_.layout().words);
  std::vector<std::int32_t> state(index_.state(s), index_.state(s) + words);
  const int tick = state[static_cast<std::size_t>(model_.layout().tick_word)];
  const auto env = model_.environment(tick == 0, model_.persistent_values(state));
  if (std::popcount(env.open) > mc::McModel::kMaxEnumeratedAtoms)
    return error("a state leaves more than " + std::to_string(mc::McModel::kMaxEnumeratedAtoms) +
                     " atoms to the environment: too wide to enumerate",
                 codes::kLimit);
  const detail::Draws& draws = draws_.of(env);
  if (draws.per_choice.empty())
    return error("after tick " + std::to_string(tick) +
                 ", no valuation satisfies the ontology axioms and constraints: the probabilistic "
                 "model has no next tick");
  Expansion& x = expansion_;
  if (!enumerate(state, draws, x)) return false;
  if (!add_distributions(draws, x)) return false;
  chain_.end_state();
  return true;
}

logic::Result<BuiltChain> Builder::run() {
  if (targets_.size() > static_cast<std::size_t>(kMaxTargets)) {
    error("at most " + std::to_string(kMaxTargets) + " probabilistic properties at once");
    return std::move(result_);
  }
  const std::vector<std::int32_t> initial = model_.initial_state();
  chain_.initial = index_.intern(initial.data());
  for (int s = 0; s < index_.size(); ++s) {
    if (options_.max_states && static_cast<std::uint64_t>(index_.size()) > options_.max_states) {
      error("more than " + std::to_string(options_.max_states) + " states", codes::kLimit);
      return std::move(result_);
    }
    if (options_.deadline.passed()) {
      error(timed_out(), codes::kLimit);
      return std::move(result_);
    }
    if (!expand(s)) return std::move(result_);
  }
  BuiltChain built;
  built.chain = std::move(chain_);
  built.words = model_.layout().words;
  built.states = std::move(index_.flat());
  built.transitions = transitions_;
  result_.value = std::move(built);
  return std::move(result_);
}

}  // namespace

logic::Result<BuiltChain> build_chain(const mc::McModel& model, const ProbSpec& spec,
                                      const std::vector<Target>& targets,
                                      const BuildOptions& options) {
  if (auto refused = mc::held_number_refusal(model.spec(), "the probabilistic model")) {
    logic::Result<BuiltChain> result;
    result.diagnostics.push_back(std::move(*refused));
    return result;
  }
  return Builder(model, spec, targets, options).run();
}

}  // namespace pdbt::prob

// for_each_successor: depth-first enumeration of the oracle's answer sequences of one tick.
// Each successor costs one tick: the oracle replays a prefix of answers and then always picks
// the first option, recording how many options each question had; the next prefix increments
// the last answer that has an untried option.
#include "pdbt/bt/executor.hpp"

namespace pdbt::bt {
namespace {

struct Question {
  OracleChoice choice;
  int option = 0;   // index of the answer given
  int options = 1;  // number of possible answers
  StatusMask allowed = 0;
};

Status nth_outcome(StatusMask allowed, int index) {
  for (Status s : {Status::Running, Status::Success, Status::Failure}) {
    if (contains(allowed, s) && index-- == 0) return s;
  }
  return Status::Failure;
}

int outcome_count(StatusMask allowed) {
  int count = 0;
  for (Status s : {Status::Running, Status::Success, Status::Failure})
    count += contains(allowed, s);
  return count;
}

class ReplayOracle final : public Oracle {
 public:
  std::vector<Question> questions;
  std::size_t next = 0;

  Status leaf_outcome(int node, StatusMask allowed) override {
    Question& q = ask(node, false, outcome_count(allowed));
    q.allowed = allowed;
    q.choice.outcome = nth_outcome(allowed, q.option);
    return q.choice.outcome;
  }
  bool gate_open(int node) override {
    Question& q = ask(node, true, 2);
    q.choice.open = q.option == 1;
    return q.choice.open;
  }

 private:
  Question& ask(int node, bool gate, int options) {
    if (next == questions.size())
      questions.push_back({{node, gate, Status::Idle, false}, 0, options, 0});
    Question& q = questions[next++];
    // A replayed prefix asks the same questions (the tick is deterministic up to here).
    q.choice.node = node;
    q.choice.gate = gate;
    q.options = options;
    return q;
  }
};

}  // namespace

std::size_t for_each_successor(const Executor& executor, const TreeState& state,
                               const logic::Valuation* facts,
                               const std::vector<logic::ActionStatus>* statuses,
                               const std::function<bool(const TreeState&, const TickResult&,
                                                        const std::vector<OracleChoice>&)>& visit) {
  ReplayOracle oracle;
  TickInput input{facts, statuses, &oracle};
  TickResult result;
  TreeState next;
  std::vector<OracleChoice> choices;
  std::size_t count = 0;
  while (true) {
    oracle.next = 0;
    next = state;
    executor.tick(next, input, result);
    oracle.questions.resize(oracle.next);  // questions beyond this run belong to another branch
    choices.clear();
    for (const auto& q : oracle.questions) choices.push_back(q.choice);
    ++count;
    if (!visit(next, result, choices)) return count;
    // Backtrack to the last question with an untried answer.
    while (!oracle.questions.empty() &&
           oracle.questions.back().option + 1 >= oracle.questions.back().options)
      oracle.questions.pop_back();
    if (oracle.questions.empty()) return count;
    ++oracle.questions.back().option;
  }
}

}  // namespace pdbt::bt

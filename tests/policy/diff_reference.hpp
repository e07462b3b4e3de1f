#pragma once
// Brute-force reference for the semantic diff: every situation of the union vocabulary with both
// sides' statuses (logic::Evaluator), and the checks a reported difference must pass.
#include <map>
#include <string>
#include <vector>

#include "pdbt/policy/diff.hpp"

namespace pdbt::reference {

struct Situation {
  std::map<std::string, bool> values;
  std::map<std::string, std::pair<logic::ActionStatus, logic::ActionStatus>>
      statuses;  // per union action
};

/// Every situation of both sides over the union of their atoms. With `only`, just the
/// valuations of those atoms, all other atoms false (for vocabularies too big to enumerate whose
/// other atoms no policy mentions).
std::vector<Situation> all_situations(const logic::PolicySet& a, const logic::PolicySet& b,
                                      const std::vector<std::string>* only = nullptr);

/// The situation extends the witness (ignoring its literal `skip`).
bool extends(const Situation& s, const std::vector<policy::DiffLiteral>& witness, int skip = -1);

/// Empty when the difference is a prime implicant of its status pair over `all`, else what is
/// wrong.
std::string witness_problem(const std::vector<Situation>& all, const policy::Difference& d);

}  // namespace pdbt::reference

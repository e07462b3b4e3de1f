// Brute-force reference for the semantic diff (see diff_reference.hpp).
#include "diff_reference.hpp"

#include "pdbt/logic/evaluator.hpp"

namespace pdbt::reference {

using logic::ActionStatus;

namespace {

logic::Valuation local(const logic::PolicySet& set, const std::map<std::string, bool>& values) {
  logic::Valuation v;
  for (const auto& a : set.atoms) v.push_back(values.at(a.name));
  return v;
}

ActionStatus status_of(const logic::PolicySet& set, const logic::Evaluation& e,
                       const std::string& action) {
  auto index = set.find_action(action);
  return index ? e.status[static_cast<std::size_t>(*index)] : ActionStatus::Unregulated;
}

}  // namespace

std::vector<Situation> all_situations(const logic::PolicySet& a, const logic::PolicySet& b,
                                      const std::vector<std::string>* only) {
  std::vector<std::string> every = a.atom_names();
  for (const auto& n : b.atom_names()) {
    if (!a.find_atom(n)) every.push_back(n);
  }
  const std::vector<std::string>& atoms = only ? *only : every;
  std::vector<std::string> actions = a.action_names();
  for (const auto& n : b.action_names()) {
    if (!a.find_action(n)) actions.push_back(n);
  }
  logic::Evaluator ea(a), eb(b);
  std::vector<Situation> out;
  for (std::uint32_t bits = 0; bits < (1u << atoms.size()); ++bits) {
    Situation s;
    for (const auto& n : every) s.values[n] = false;
    for (std::size_t i = 0; i < atoms.size(); ++i) s.values[atoms[i]] = (bits >> i) & 1u;
    logic::Valuation va = local(a, s.values), vb = local(b, s.values);
    if (!ea.is_situation(va) || !eb.is_situation(vb)) continue;
    auto ra = ea.evaluate(va), rb = eb.evaluate(vb);
    for (const auto& x : actions) s.statuses[x] = {status_of(a, ra, x), status_of(b, rb, x)};
    out.push_back(std::move(s));
  }
  return out;
}

bool extends(const Situation& s, const std::vector<policy::DiffLiteral>& witness, int skip) {
  for (std::size_t i = 0; i < witness.size(); ++i) {
    if (static_cast<int>(i) != skip && s.values.at(witness[i].atom) != witness[i].value)
      return false;
  }
  return true;
}

// Empty when the difference is a prime implicant of its status pair, else what is wrong.
std::string witness_problem(const std::vector<Situation>& all, const policy::Difference& d) {
  auto pair = std::pair(d.old_status, d.new_status);
  bool any = false;
  for (const auto& s : all) {
    if (!extends(s, d.witness)) continue;
    any = true;
    if (s.statuses.at(d.action) != pair)
      return "a situation extending the witness has other statuses";
  }
  if (!any) return "no situation extends the witness";
  for (std::size_t i = 0; i < d.witness.size(); ++i) {
    bool droppable = true;
    for (const auto& s : all) {
      if (extends(s, d.witness, static_cast<int>(i)) && s.statuses.at(d.action) != pair) {
        droppable = false;
        break;
      }
    }
    if (droppable) return "literal " + d.witness[i].atom + " can be dropped";
  }
  return "";
}

}  // namespace pdbt::reference

// Compiler-style text: one located line per result, witness and core indented below.
#include <sstream>

#include "pdbt/policy/numeric_witness.hpp"
#include "pdbt/policy/report.hpp"

namespace pdbt::policy {

namespace {
std::string where(const logic::SourceLocation& l) {
  return l.file + ":" + std::to_string(l.line) + ":" + std::to_string(l.column) + ": ";
}

std::string action_list(const logic::PolicySet& set, const Conflict& c) {
  std::string out;
  for (int x : c.actions)
    out += (out.empty() ? "" : " and ") + set.actions[static_cast<std::size_t>(x)].name;
  return out;
}

void write_conflict(std::ostringstream& out, const logic::PolicySet& set, const Conflict& c) {
  const auto& first =
      set.policies[static_cast<std::size_t>(c.overridden ? c.winner : c.first_policy)];
  std::string what = c.overridden ? "note: override on " : "error: unresolved conflict on ";
  out << where(first.location) << what << action_list(set, c) << ": "
      << describe_witness(set, c.witness) << ", " << describe_clash(set, c) << ".\n";
  out << "  witness:";
  if (c.witness.empty()) out << " (none: every situation)";
  WitnessView view = view_witness(set, c.witness);
  for (const auto& w : view.literals) {
    const auto& atom = set.atoms[static_cast<std::size_t>(w.atom)];
    bool comparison = atom.kind == logic::AtomKind::Comparison;
    out << " " << (comparison ? "(" + atom.name + ")" : atom.name) << "="
        << (w.value ? "true" : "false");
  }
  for (const auto& n : view.numbers) {
    out << " " << set.numbers[static_cast<std::size_t>(n.number)].name << " in "
        << interval_text(n);
  }
  out << "\n  core:";
  for (std::size_t i = 0; i < c.core.size(); ++i) {
    out << (i ? ", " : " ") << to_string(c.core[i].kind) << " " << c.core[i].name << " (line "
        << c.core[i].location.line << ")";
  }
  out << "\n";
}

std::string count(std::size_t n, const char* noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}
}  // namespace

std::string to_text(const logic::PolicySet& set, const CheckResult& result) {
  std::ostringstream out;
  for (const auto& c : result.conflicts) write_conflict(out, set, c);
  for (const auto& f : result.findings) {
    const auto& p = set.policies[static_cast<std::size_t>(f.policy)];
    out << where(p.location) << "warning: " << to_string(f.kind) << " policy: " << f.message
        << "\n";
  }
  if (result.no_situation)
    out << set.file << ": warning: the axioms and constraints admit no situation\n";
  std::size_t unresolved = result.unresolved_count();
  out << set.file << ": " << to_string(result.status) << " ("
      << count(unresolved, "unresolved conflict") << ", "
      << count(result.conflicts.size() - unresolved, "override") << ", "
      << count(result.findings.size(), "finding") << ")";
  if (result.status == Status::Unknown)
    out << ": the solver ran out of time, the answer is incomplete";
  out << "\n";
  for (const auto& what : result.unfinished) out << set.file << ": not finished: " << what << "\n";
  return out.str();
}

}  // namespace pdbt::policy

// PolicySet -> policy-language text, in the order the parser reads it back: ontology, atoms,
// actions, levels, constraints, exclusive groups, policies.
#include "pdbt/logic/policy_writer.hpp"

#include <cctype>
#include <set>
#include <sstream>
#include <string_view>

namespace pdbt::logic {
namespace {

void write_list(std::ostringstream& out, const char* keyword, const std::vector<std::string>& names,
                const char* separator) {
  if (names.empty()) return;
  out << keyword << " { ";
  for (std::size_t i = 0; i < names.size(); ++i) out << (i ? separator : "") << names[i];
  out << " }\n";
}

void write_ontology(std::ostringstream& out, const PolicySet& set) {
  if (set.classes.empty()) return;
  out << "ontology {\n";
  for (const OntologyClass& c : set.classes) {
    out << "  " << c.name;
    for (std::size_t i = 0; i < c.subclasses.size(); ++i) {
      out << (i ? ", " : " > ") << set.classes[static_cast<std::size_t>(c.subclasses[i])].name;
    }
    out << ";\n";
    for (int a : c.attributes) out << "  " << set.atoms[static_cast<std::size_t>(a)].name << ";\n";
  }
  out << "}\n";
}

// Every line of `text` as a `//` line. Lines end where the policy lexer ends them ("\n", "\r\n"
// and a lone "\r"): text from an input (a DRL rule name) must not end the comment early.
void write_comment(std::ostringstream& out, const std::string& text) {
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find_first_of("\r\n", begin);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + begin, end - begin);
    out << (line.starts_with("//") ? "" : "// ") << line << "\n";
    begin = end + (text.compare(end, 2, "\r\n") == 0 ? 2 : 1);
  }
}

// A bound as the lexer reads it back: "-10", "0.5".
void write_numbers(std::ostringstream& out, const PolicySet& set) {
  if (set.numbers.empty()) return;
  out << "numbers {\n";
  for (const NumberVar& n : set.numbers) {
    out << "  " << n.name << ": " << to_string(n.kind);
    if (n.min && n.max) out << " [" << n.min->to_decimal() << ", " << n.max->to_decimal() << "]";
    if (!n.unit.empty()) out << " unit \"" << n.unit << "\"";
    out << ";\n";
  }
  out << "}\n";
}

std::string head_text(const PolicySet& set, const Policy& p) {
  std::string text;
  for (const DeonticLiteral& l : p.head) text += (text.empty() ? "" : " & ") + to_string(set, l);
  return text;
}

}  // namespace

std::string sanitize_name(const std::string& name) {
  static const std::set<std::string> kReserved = {
      "O",       "F",      "P",          "true",      "false",    "exists",
      "not",     "and",    "or",         "at",        "ontology", "atoms",
      "actions", "levels", "constraint", "exclusive", "policy",   "numbers"};
  std::string out;
  for (char c : name) {
    bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    out += ok ? c : '_';
  }
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out.insert(0, "_");
  if (kReserved.count(out)) out += '_';
  return out;
}

std::string write_policy_text(const PolicySet& set, const WriteOptions& options) {
  std::ostringstream out;
  if (!options.header_comment.empty()) write_comment(out, options.header_comment);
  write_ontology(out, set);
  std::vector<std::string> free_atoms;
  for (const AtomInfo& a : set.atoms) {
    if (a.kind == AtomKind::Free) free_atoms.push_back(a.name);
  }
  write_list(out, "atoms", free_atoms, ", ");
  write_list(out, "actions", set.action_names(), ", ");
  write_numbers(out, set);
  bool explicit_levels = set.levels.size() > 1 || set.levels.front().name != "default";
  if (explicit_levels) {
    std::vector<std::string> levels;
    for (const LevelInfo& l : set.levels) levels.push_back(l.name);
    write_list(out, "levels", levels, " < ");
  }
  const std::vector<std::string> names = set.atom_names();
  for (const Constraint& c : set.constraints) {
    out << "constraint " << c.formula.to_string(names) << ";\n";
  }
  for (const ExclusiveGroup& g : set.exclusives) {
    out << "exclusive ";
    for (std::size_t i = 0; i < g.actions.size(); ++i) {
      out << (i ? ", " : "") << set.actions[static_cast<std::size_t>(g.actions[i])].name;
    }
    out << ";\n";
  }
  for (std::size_t i = 0; i < set.policies.size(); ++i) {
    const Policy& p = set.policies[i];
    out << "\n";
    if (i < options.policy_comments.size()) write_comment(out, options.policy_comments[i]);
    std::string condition = p.condition.to_string(names);
    if (p.condition.op() == Op::Implies || p.condition.op() == Op::Iff) {
      condition = "(" + condition + ")";
    }
    out << "policy " << p.name;
    if (explicit_levels) out << " at " << set.levels[static_cast<std::size_t>(p.level)].name;
    out << ": " << condition << " -> " << head_text(set, p) << ";\n";
  }
  return out.str();
}

}  // namespace pdbt::logic

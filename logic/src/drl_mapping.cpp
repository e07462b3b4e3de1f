// The Drools mapping file: one entry per line, words separated by spaces, "quoted" words allowed,
// `#` starts a comment. Entries (docs/drools-import.md):
//   class DRLClass OntologyName         action DRLClass action
//   decision DRLClass O|F|P [!]action   subject DRLClass
//   decision-pattern Class actorField actionField
//   operator-prefix prefix              operator action atom
//   level "Rule name" level
#include <fstream>
#include <optional>
#include <sstream>

#include "drl_syntax.hpp"
#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/drl.hpp"
#include "pdbt/logic/input_file.hpp"
#include "pdbt/logic/suggest.hpp"

namespace pdbt::logic::drl {
namespace {

struct Word {
  std::string text;
  int column = 1;
};

// Splits one line into words; returns false (with an error) on an unterminated quote.
bool split_line(const std::string& line, int line_number, const std::string& file,
                std::vector<Word>& words, std::vector<Diagnostic>& out) {
  size_t i = 0;
  while (i < line.size()) {
    char c = line[i];
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
    } else if (c == '#') {
      break;
    } else if (c == '"') {
      size_t close = line.find('"', i + 1);
      if (close == std::string::npos) {
        out.push_back({Severity::Error,
                       {file, line_number, static_cast<int>(i) + 1},
                       "unterminated quoted name",
                       "",
                       codes::kDrlMappingSyntax});
        return false;
      }
      words.push_back({line.substr(i + 1, close - i - 1), static_cast<int>(i) + 1});
      i = close + 1;
    } else {
      size_t end = line.find_first_of(" \t\r#", i);
      if (end == std::string::npos) end = line.size();
      words.push_back({line.substr(i, end - i), static_cast<int>(i) + 1});
      i = end;
    }
  }
  return true;
}

struct EntrySpec {
  std::string_view key;
  size_t arguments;
  std::string_view usage;
};

constexpr EntrySpec kEntries[] = {
    {"class", 2, "class DRLClass OntologyName"},
    {"action", 2, "action DRLActionClass action"},
    {"decision", 3, "decision DRLClass O|F|P action"},
    {"subject", 1, "subject DRLClass"},
    {"decision-pattern", 3, "decision-pattern Class actorField actionField"},
    {"operator-prefix", 1, "operator-prefix prefix"},
    {"operator", 2, "operator action atom"},
    {"level", 2, "level \"Rule name\" level"},
};

std::optional<DecisionClass> parse_decision(const std::string& deon, std::string action) {
  DecisionClass d;
  if (deon == "O" || deon == "F") {
    d.modality = Modality::Obligation;
  } else if (deon == "P") {
    d.modality = Modality::Permission;
  } else {
    return std::nullopt;
  }
  bool negated = !action.empty() && action[0] == '!';
  if (negated) action.erase(0, 1);
  if (action.empty()) return std::nullopt;
  d.positive = (deon == "F") == negated;
  d.action = std::move(action);
  return d;
}

void apply_entry(Mapping& mapping, const std::vector<Word>& w, const SourceLocation& at,
                 std::vector<Diagnostic>& out) {
  const std::string& key = w[0].text;
  if (key == "class") {
    mapping.classes[w[1].text] = w[2].text;
  } else if (key == "action") {
    mapping.action_classes[w[1].text] = w[2].text;
  } else if (key == "decision") {
    auto decision = parse_decision(w[2].text, w[3].text);
    if (!decision) {
      SourceLocation where = at;
      where.column = w[2].column;
      out.push_back({Severity::Error, where,
                     "expected O, F or P and an action (e.g. 'F move'), found '" + w[2].text + " " +
                         w[3].text + "'",
                     "", codes::kDrlMappingSyntax});
      return;
    }
    mapping.decision_classes[w[1].text] = *decision;
  } else if (key == "subject") {
    mapping.subject_classes.insert(w[1].text);
  } else if (key == "decision-pattern") {
    mapping.decision_pattern = w[1].text;
    mapping.decision_actor_field = w[2].text;
    mapping.decision_action_field = w[3].text;
  } else if (key == "operator-prefix") {
    mapping.operator_atom_prefix = w[1].text;
  } else if (key == "operator") {
    mapping.operator_atoms[w[1].text] = w[2].text;
  } else if (key == "level") {
    mapping.rule_levels[w[1].text] = w[2].text;
  }
}

}  // namespace

Result<Mapping> load_mapping_text(std::string_view text, const std::string& file) {
  Result<Mapping> result;
  Mapping mapping;
  std::istringstream in{std::string(text)};
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    std::vector<Word> words;
    if (!split_line(line, line_number, file, words, result.diagnostics) || words.empty()) continue;
    SourceLocation at{file, line_number, words[0].column};
    const EntrySpec* spec = nullptr;
    std::vector<std::string> keys;
    for (const EntrySpec& e : kEntries) {
      keys.emplace_back(e.key);
      if (e.key == words[0].text) spec = &e;
    }
    if (!spec) {
      result.diagnostics.push_back({Severity::Error, at,
                                    "unknown mapping entry '" + words[0].text + "'",
                                    closest_name(words[0].text, keys), codes::kDrlMappingSyntax});
      continue;
    }
    if (words.size() != spec->arguments + 1) {
      result.diagnostics.push_back({Severity::Error, at,
                                    "'" + words[0].text + "' takes " +
                                        std::to_string(spec->arguments) +
                                        " argument(s): " + std::string(spec->usage),
                                    "", codes::kDrlMappingSyntax});
      continue;
    }
    apply_entry(mapping, words, at, result.diagnostics);
  }
  if (!has_errors(result.diagnostics)) result.value = std::move(mapping);
  return result;
}

Result<Mapping> load_mapping_file(const std::string& path) {
  std::vector<Diagnostic> diagnostics;
  auto text = read_input_file(path, diagnostics);
  if (!text) return {std::nullopt, std::move(diagnostics)};
  return load_mapping_text(*text, path);
}

}  // namespace pdbt::logic::drl

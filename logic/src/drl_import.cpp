// DRL rules -> policies, read literally (the mapping rules are in drl.hpp and
// docs/drools-import.md). One Importer per file; each rule goes through RuleReader.
#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "drl_syntax.hpp"
#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/drl.hpp"
#include "pdbt/logic/input_file.hpp"
#include "pdbt/logic/policy_writer.hpp"
#include "pdbt/logic/suggest.hpp"

namespace pdbt::logic::drl {
namespace {

Expr conjoin(ExprList parts) {
  ExprList kept;
  for (Expr& e : parts) {
    if (e.op() == Op::False) return Expr::constant(false);
    if (e.op() != Op::True) kept.push_back(std::move(e));
  }
  return Expr::conjunction(std::move(kept));
}

Expr disjoin(ExprList parts) {
  ExprList kept;
  for (Expr& e : parts) {
    if (e.op() == Op::True) return Expr::constant(true);
    if (e.op() != Op::False) kept.push_back(std::move(e));
  }
  return Expr::disjunction(std::move(kept));
}

Expr negate(const Expr& e) {
  if (e.op() == Op::True) return Expr::constant(false);
  if (e.op() == Op::False) return Expr::constant(true);
  return Expr::negation(e);
}

bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() > suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool before(const Token& a, const Token& b) {
  return a.line < b.line || (a.line == b.line && a.column < b.column);
}

std::string capitalized(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

std::string at_text(const Token& t) {
  return std::to_string(t.line) + ":" + std::to_string(t.column);
}

/// A name the policy language reads back: identifiers joined by '.' (`Bomb.aboutToExplode`),
/// none a keyword; sanitize_name leaves exactly those unchanged.
bool is_policy_name(const std::string& name) {
  if (name.empty()) return false;
  for (std::size_t begin = 0; begin <= name.size();) {
    std::size_t end = std::min(name.find('.', begin), name.size());
    const std::string part = name.substr(begin, end - begin);
    if (part.empty() || sanitize_name(part) != part) return false;
    begin = end + 1;
  }
  return true;
}

/// The vocabulary being built: the ontology plus what the rules add. Shared by all rules.
class Vocabulary {
 public:
  Vocabulary(PolicySet& set, const std::string& file, const ImportOptions& options,
             std::vector<Diagnostic>& out)
      : set_(set), file_(file), options_(options), mapping_(options.mapping), out_(out) {}

  SourceLocation where(const Token& t) const { return {file_, t.line, t.column}; }
  void report(const char* code, Severity severity, const Token& at, std::string message,
              std::string suggestion = "") {
    out_.push_back({severity, where(at), std::move(message), std::move(suggestion), code});
  }
  const Mapping& mapping() const { return mapping_; }

  bool is_action_class(const std::string& drl_class) const {
    if (mapping_.action_classes.count(drl_class)) return true;
    return ends_with(drl_class, "Action") && !set_.find_atom(class_name(drl_class));
  }
  bool is_subject_class(const std::string& drl_class) const {
    return mapping_.subject_classes.count(drl_class) > 0;
  }

  /// The action of an action class (`MoveAction` -> move), added with a warning if unknown.
  int action(const std::string& drl_class, const Token& at) {
    std::string name;
    if (auto it = mapping_.action_classes.find(drl_class); it != mapping_.action_classes.end()) {
      name = it->second;
    } else {
      name = drl_class.substr(0, drl_class.size() - std::string_view("Action").size());
      if (!name.empty())
        name[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(name[0])));
    }
    if (auto index = set_.find_action(name)) return *index;
    report(codes::kDrlAddedToOntology, Severity::Warning, at,
           "action '" + name + "' (from " + drl_class + ") is not an action of the ontology; added",
           closest_name(name, set_.action_names()));
    return add_action(name, at);
  }

  /// The decision class's literal, or nothing when the class is not a policy decision.
  std::optional<DeonticLiteral> decision(const std::string& drl_class, const Token& at) {
    if (auto it = mapping_.decision_classes.find(drl_class);
        it != mapping_.decision_classes.end()) {
      int index = named_action(it->second.action, at);
      return DeonticLiteral{it->second.modality, index, it->second.positive};
    }
    static constexpr std::string_view kSuffix = "PolicyDecision";
    if (!ends_with(drl_class, kSuffix)) return std::nullopt;
    std::string stem = drl_class.substr(0, drl_class.size() - kSuffix.size());
    struct Kind {
      std::string_view word;
      Modality modality;
      bool positive;
    };
    for (Kind kind : {Kind{"Obligation", Modality::Obligation, true},
                      Kind{"Prohibition", Modality::Obligation, false},
                      Kind{"Permission", Modality::Permission, true}}) {
      if (ends_with(stem, kind.word)) {
        std::string action_class = stem.substr(0, stem.size() - kind.word.size()) + "Action";
        return DeonticLiteral{kind.modality, action(action_class, at), kind.positive};
      }
    }
    return std::nullopt;
  }

  /// The atom of a pattern class, or -1 after an error.
  int class_atom(const std::string& drl_class, const Token& at) {
    std::string name = class_name(drl_class);
    if (auto first = added_classes_.find(name); first != added_classes_.end()) {
      report(codes::kDrlAddedToOntology, Severity::Warning, at,
             "class '" + name + "' is not in the ontology (imported as a class of its own at " +
                 at_text(first->second) + ")",
             first_suggestion_[name]);
      return *set_.find_atom(name);
    }
    if (auto index = set_.find_atom(name)) return *index;
    std::string suggestion = closest_name(name, class_names());
    if (options_.unknown_class_is_error) {
      report(codes::kDrlUnknownName, Severity::Error, at,
             "class '" + name + "' is not in the ontology", suggestion);
      return -1;
    }
    report(codes::kDrlAddedToOntology, Severity::Warning, at,
           "class '" + name +
               "' is not in the ontology; imported as a new class of its own, unrelated to the "
               "ontology's classes",
           suggestion);
    added_classes_[name] = at;
    first_suggestion_[name] = suggestion;
    return add_class(name, at);
  }

  // The names of set_.classes, kept up to date as classes are appended (never removed), so that
  // each new class does not copy every name before it.
  const std::vector<std::string>& class_names() {
    for (std::size_t i = class_names_.size(); i < set_.classes.size(); ++i)
      class_names_.push_back(set_.classes[i].name);
    return class_names_;
  }

  /// The atom `Class.field`, or -1 after an error.
  int attribute_atom(int class_atom_index, const std::string& field, const Token& at) {
    const std::string class_label = set_.atoms[class_atom_index].name;  // copy: atoms grows
    std::string name = class_label + "." + field;
    if (auto index = set_.find_atom(name)) return *index;
    auto cls = std::find_if(set_.classes.begin(), set_.classes.end(),
                            [&](const OntologyClass& c) { return c.atom == class_atom_index; });
    if (cls == set_.classes.end()) {
      report(codes::kDrlUnknownName, Severity::Error, at,
             "'" + class_label + "' is not a class, so it has no field '" + field + "'");
      return -1;
    }
    std::vector<std::string> fields;
    for (int a : cls->attributes)
      fields.push_back(set_.atoms[a].name.substr(class_label.size() + 1));
    report(codes::kDrlAddedToOntology, Severity::Warning, at,
           "class '" + class_label + "' has no attribute '" + field + "' in the ontology; added",
           closest_name(field, fields));
    int index = add_atom(name, AtomKind::Attribute, at);
    cls->attributes.push_back(index);
    set_.axioms.push_back({Expr::implication(Expr::atom(index), Expr::atom(class_atom_index)),
                           name + " -> " + class_label, where(at)});
    return index;
  }

  /// The free atom "the operator has decided on action x".
  int operator_atom(int action_index, const Token& at) {
    const std::string& action_name = set_.actions[action_index].name;
    auto it = mapping_.operator_atoms.find(action_name);
    std::string name = it != mapping_.operator_atoms.end()
                           ? it->second
                           : mapping_.operator_atom_prefix + capitalized(action_name);
    return free_atom(name, at);
  }

  int free_atom(const std::string& name, const Token& at) {
    if (auto index = set_.find_atom(name)) return *index;
    return add_atom(name, AtomKind::Free, at);
  }

  int named_action(const std::string& name, const Token& at) {
    if (auto index = set_.find_action(name)) return *index;
    report(codes::kDrlAddedToOntology, Severity::Warning, at,
           "action '" + name + "' is not an action of the ontology; added",
           closest_name(name, set_.action_names()));
    return add_action(name, at);
  }

 private:
  std::string class_name(const std::string& drl_class) const {
    auto it = mapping_.classes.find(drl_class);
    return it != mapping_.classes.end() ? it->second : drl_class;
  }
  // What the rules add must be writable as policy text (`pdbt import drl` writes it).
  void check_policy_name(const std::string& name, const Token& at) {
    if (is_policy_name(name)) return;
    report(codes::kDrlBadName, Severity::Error, at,
           "'" + name +
               "' cannot be a name of the policy language (ASCII letters, digits and '_', "
               "not a keyword)");
  }
  int add_action(const std::string& name, const Token& at) {
    check_policy_name(name, at);
    set_.actions.push_back({name, where(at)});
    return static_cast<int>(set_.actions.size()) - 1;
  }
  int add_atom(const std::string& name, AtomKind kind, const Token& at) {
    check_policy_name(name, at);
    set_.atoms.push_back({name, kind, where(at)});
    return static_cast<int>(set_.atoms.size()) - 1;
  }
  int add_class(const std::string& name, const Token& at) {
    int index = add_atom(name, AtomKind::Class, at);
    OntologyClass cls;
    cls.name = name;
    cls.atom = index;
    set_.classes.push_back(cls);
    return index;
  }

  PolicySet& set_;
  const std::string& file_;
  const ImportOptions& options_;
  const Mapping& mapping_;
  std::vector<Diagnostic>& out_;
  std::map<std::string, Token> added_classes_;  // unknown classes, at their first use
  std::map<std::string, std::string> first_suggestion_;
  std::vector<std::string> class_names_;  // see class_names()
};

/// Reads one rule: its consequence (the head) first, then its conditions.
class RuleReader {
 public:
  RuleReader(const Rule& rule, Vocabulary& vocabulary) : rule_(rule), v_(vocabulary) {}

  std::vector<DeonticLiteral> head;
  Expr condition;

  void run() {
    for (const ConditionPtr& c : rule_.conditions) collect_bindings(*c);
    read_consequence();
    ExprList parts;
    for (const ConditionPtr& c : rule_.conditions) parts.push_back(convert(*c));
    condition = conjoin(std::move(parts));
  }

 private:
  struct Binding {
    std::string class_name;
    Token token;
  };

  void collect_bindings(const Condition& c) {
    if (c.kind != Condition::Kind::Pattern) {
      for (const ConditionPtr& child : c.children) collect_bindings(*child);
      return;
    }
    const Pattern& p = c.pattern;
    if (p.binding.empty()) return;
    if (auto it = bindings_.find(p.binding); it != bindings_.end()) {
      v_.report(codes::kDrlVariable, Severity::Warning, p.binding_token,
                "variable '" + p.binding + "' is bound twice in rule \"" + rule_.name +
                    "\" (first at " + at_text(it->second.token) + "); the first binding is used");
      return;
    }
    bindings_[p.binding] = {p.class_name, p.binding_token};
  }

  const Binding* binding(const std::string& variable, const Token& use) {
    auto it = bindings_.find(variable);
    if (it == bindings_.end()) {
      v_.report(codes::kDrlVariable, Severity::Warning, use,
                "variable '" + variable + "' is never bound in rule \"" + rule_.name + "\"");
      return nullptr;
    }
    if (before(use, it->second.token)) {
      v_.report(codes::kDrlVariable, Severity::Warning, use,
                "variable '" + variable + "' is used before it is bound (at " +
                    at_text(it->second.token) +
                    "); Drools would reject this, it is read as that binding");
    }
    return &it->second;
  }

  // ---- consequence ----
  void read_consequence() {
    std::map<std::string, const Statement*> declared;
    for (const Statement& s : rule_.consequence) {
      switch (s.kind) {
        case Statement::Kind::Declare:
          if (auto it = declared.find(s.name); it != declared.end()) {
            v_.report(codes::kDrlVariable, Severity::Warning, s.name_token,
                      "variable '" + s.name + "' is declared twice in this consequence (first at " +
                          at_text(it->second->name_token) +
                          "); Java would reject this, each insert is read as inserting the latest "
                          "declaration");
          }
          declared[s.name] = &s;
          break;
        case Statement::Kind::Insert:
          if (auto it = declared.find(s.name); it != declared.end()) {
            insert(*it->second);
          } else {
            v_.report(codes::kDrlNotUnderstood, Severity::Warning, s.name_token,
                      "not understood: insert of '" + s.name +
                          "', which is not declared in this consequence");
          }
          break;
        case Statement::Kind::InsertNew:
          insert(s);
          break;
        case Statement::Kind::Other:
          v_.report(codes::kDrlNotUnderstood, Severity::Warning, s.start,
                    "not understood: '" + s.text + "' (only decision inserts are imported)");
          break;
      }
    }
  }

  void insert(const Statement& s) {
    auto literal = v_.decision(s.type, s.type_token);
    if (!literal) {
      v_.report(codes::kDrlNotUnderstood, Severity::Warning, s.type_token,
                "not understood: inserts a '" + s.type + "', which is not a policy decision");
      return;
    }
    for (const Token& argument : s.arguments) {
      if (argument.kind != TokenKind::Variable) continue;
      const Binding* b = binding(argument.text, argument);
      if (b && v_.is_action_class(b->class_name)) {
        int bound_action = v_.action(b->class_name, b->token);
        if (bound_action != literal->action) {
          v_.report(codes::kDrlReading, Severity::Warning, argument,
                    "'" + s.type + "' is given '" + argument.text + "', a " + b->class_name +
                        "; the decision class decides the action");
        }
      }
    }
    head.push_back(*literal);
  }

  // ---- conditions ----
  Expr convert(const Condition& c) {
    switch (c.kind) {
      case Condition::Kind::Pattern:
        return pattern(c.pattern);
      case Condition::Kind::Not:
        return negate(convert(*c.children[0]));
      case Condition::Kind::Exists:
        return convert(*c.children[0]);
      case Condition::Kind::And:
      case Condition::Kind::Or: {
        ExprList parts;
        for (const ConditionPtr& child : c.children) parts.push_back(convert(*child));
        return c.kind == Condition::Kind::And ? conjoin(std::move(parts))
                                              : disjoin(std::move(parts));
      }
      case Condition::Kind::Eval: {
        std::string name =
            "eval_L" + std::to_string(c.start.line) + "C" + std::to_string(c.start.column);
        v_.report(codes::kDrlNotUnderstood, Severity::Warning, c.start,
                  "not understood: '" + c.text + "'; read as the free atom '" + name + "'");
        return Expr::atom(v_.free_atom(name, c.start));
      }
    }
    return Expr();
  }

  Expr pattern(const Pattern& p) {
    const Mapping& m = v_.mapping();
    if (p.class_name == m.decision_pattern) return decision_pattern(p);
    if (v_.is_subject_class(p.class_name) || v_.is_action_class(p.class_name)) {
      for (const Constraint& c : p.constraints) {
        v_.report(codes::kDrlNotUnderstood, Severity::Warning, c.start,
                  "not understood: constraint '" + c.text + "' on " + p.class_name + "; ignored");
      }
      return Expr();  // binds the subject of a decision; no condition
    }
    int cls = v_.class_atom(p.class_name, p.class_token);
    if (cls < 0) return Expr();
    ExprList parts;
    bool has_positive_attribute = false;
    for (const Constraint& c : p.constraints) {
      if (c.kind != Constraint::Kind::Boolean) {
        v_.report(codes::kDrlNotUnderstood, Severity::Warning, c.start,
                  "not understood: constraint '" + c.text +
                      "'; ignored, so the policy fires more "
                      "often than the rule");
        continue;
      }
      int attribute = v_.attribute_atom(cls, c.field, c.start);
      if (attribute < 0) continue;
      has_positive_attribute |= c.value;
      parts.push_back(c.value ? Expr::atom(attribute) : negate(Expr::atom(attribute)));
    }
    // `C.a` implies C (axiom), so `Bomb(aboutToExplode)` is just the attribute atom.
    if (!has_positive_attribute) parts.insert(parts.begin(), Expr::atom(cls));
    return conjoin(std::move(parts));
  }

  Expr decision_pattern(const Pattern& p) {
    const Mapping& m = v_.mapping();
    std::optional<int> action;
    std::vector<std::string> fields{m.decision_actor_field, m.decision_action_field};
    for (const Constraint& c : p.constraints) {
      std::string field = c.field;
      if (c.kind == Constraint::Kind::Variable && field != fields[0] && field != fields[1]) {
        std::string suggestion = closest_name(field, fields);
        v_.report(
            codes::kDrlNotUnderstood, Severity::Warning, c.start,
            m.decision_pattern + " has no field '" + field + "'" +
                (suggestion.empty() ? "; constraint ignored" : "; read as the field it resembles"),
            suggestion);
        field = suggestion;
      }
      if (c.kind != Constraint::Kind::Variable || field.empty()) {
        if (c.kind != Constraint::Kind::Variable) {
          v_.report(codes::kDrlNotUnderstood, Severity::Warning, c.start,
                    "not understood: constraint '" + c.text + "'; ignored");
        }
        continue;
      }
      const Binding* b = binding(c.variable, c.variable_token);
      if (field == m.decision_action_field && b) {
        if (v_.is_action_class(b->class_name)) {
          action = v_.action(b->class_name, b->token);
        } else {
          v_.report(codes::kDrlNotUnderstood, Severity::Warning, c.variable_token,
                    "'" + c.variable + "' is a " + b->class_name + ", not an action");
        }
      }
    }
    if (!action) {
      std::set<int> head_actions;
      for (const DeonticLiteral& l : head) head_actions.insert(l.action);
      if (head_actions.size() != 1) {
        v_.report(codes::kDrlNotUnderstood, Severity::Warning, p.class_token,
                  "cannot tell which action this " + m.decision_pattern +
                      " is about; read as the free atom '" + m.operator_atom_prefix + "'");
        return Expr::atom(v_.free_atom(m.operator_atom_prefix, p.class_token));
      }
      action = *head_actions.begin();
      v_.report(codes::kDrlReading, Severity::Warning, p.class_token,
                m.decision_pattern +
                    " names no action; read as a decision on the action the rule "
                    "decides");
    }
    return Expr::atom(v_.operator_atom(*action, p.class_token));
  }

  const Rule& rule_;
  Vocabulary& v_;
  std::map<std::string, Binding> bindings_;
};

std::optional<int> salience_of(const Rule& rule, Vocabulary& v) {
  for (const Attribute& a : rule.attributes) {
    if (a.name != "salience") continue;
    try {
      size_t used = 0;
      int value = std::stoi(a.value, &used);
      if (used == a.value.size()) return value;
    } catch (const std::exception&) {
    }
    v.report(codes::kDrlNotUnderstood, Severity::Warning, a.start,
             "not understood: salience '" + a.value + "'; read as 0");
    return 0;
  }
  return std::nullopt;
}

std::string salience_level_name(int salience) {
  // In 64 bits: the salience may be INT_MIN, whose negation an int cannot hold.
  return salience < 0 ? "salience_minus" + std::to_string(-static_cast<long long>(salience))
                      : "salience_" + std::to_string(salience);
}

void report_attributes(const Rule& rule, Vocabulary& v, bool salience_as_levels, bool& noted) {
  for (const Attribute& a : rule.attributes) {
    if (a.name == "salience") {
      if (!salience_as_levels && !noted) {
        noted = true;
        v.report(codes::kDrlReading, Severity::Note, a.start,
                 "salience is ignored: in Drools it orders the agenda and defeats nothing "
                 "(--salience-as-levels reads it as levels)");
      }
    } else if (a.name == "agenda-group" || a.name == "ruleflow-group" ||
               a.name == "activation-group") {
      v.report(codes::kDrlIgnored, Severity::Warning, a.start,
               "'" + a.name + "' ignored: the rule is imported as always active");
    } else if (a.name != "no-loop" && a.name != "lock-on-active" && a.name != "dialect") {
      v.report(codes::kDrlIgnored, Severity::Warning, a.start,
               "rule attribute '" + a.name + "' ignored");
    }
  }
}

class Importer {
 public:
  Importer(const RuleFile& rules, const std::string& file, const PolicySet& ontology,
           const ImportOptions& options)
      : rules_(rules),
        file_(file),
        options_(options),
        vocabulary_(import_.set, file, options, out_) {
    import_.set = ontology;
    import_.set.policies.clear();
    import_.set.file = file;
    import_.package = rules.package;
    import_.imports = rules.imports;
  }

  Result<Import> run() {
    Result<Import> result;
    std::vector<std::optional<int>> saliences;
    for (const Rule& rule : rules_.rules) saliences.push_back(salience_of(rule, vocabulary_));
    if (options_.salience_as_levels) make_salience_levels(saliences);
    bool salience_noted = false;
    bool decision_noted = false;
    std::set<std::string> names;
    for (size_t i = 0; i < rules_.rules.size(); ++i) {
      const Rule& rule = rules_.rules[i];
      report_attributes(rule, vocabulary_, options_.salience_as_levels, salience_noted);
      note_decision_patterns(rule, decision_noted);
      RuleReader reader(rule, vocabulary_);
      reader.run();
      if (reader.head.empty()) {
        vocabulary_.report(codes::kDrlNotUnderstood, Severity::Warning, rule.start,
                           "rule \"" + rule.name + "\" inserts no policy decision; not imported");
        continue;
      }
      add_policy(rule, reader, level_of(rule, saliences[i]), names);
    }
    report_unused_levels();
    result.diagnostics = std::move(out_);
    if (!has_errors(result.diagnostics)) result.value = std::move(import_);
    return result;
  }

 private:
  void make_salience_levels(const std::vector<std::optional<int>>& saliences) {
    std::set<int> distinct;
    for (const auto& s : saliences) distinct.insert(s.value_or(0));
    if (distinct.empty()) distinct.insert(0);
    import_.set.levels.clear();
    for (int s : distinct) import_.set.levels.push_back({salience_level_name(s), {file_, 0, 0}});
  }

  int level_of(const Rule& rule, std::optional<int> salience) {
    if (options_.salience_as_levels) {
      return *import_.set.find_level(salience_level_name(salience.value_or(0)));
    }
    auto it = options_.mapping.rule_levels.find(rule.name);
    if (it == options_.mapping.rule_levels.end()) return 0;
    used_levels_.insert(rule.name);
    if (auto level = import_.set.find_level(it->second)) return *level;
    std::vector<std::string> levels;
    for (const auto& l : import_.set.levels) levels.push_back(l.name);
    vocabulary_.report(codes::kDrlUnknownName, Severity::Error, rule.name_token,
                       "the mapping puts rule \"" + rule.name + "\" at level '" + it->second +
                           "', which the ontology does not declare",
                       closest_name(it->second, levels));
    return 0;
  }

  void report_unused_levels() {
    if (options_.salience_as_levels) return;
    for (const auto& [rule, level] : options_.mapping.rule_levels) {
      if (used_levels_.count(rule)) continue;
      out_.push_back({Severity::Warning,
                      {file_, 0, 0},
                      "the mapping puts rule \"" + rule + "\" at level '" + level +
                          "', but no rule of that name imports a policy",
                      "",
                      codes::kDrlMappingUnused});
    }
  }

  void note_decision_patterns(const Rule& rule, bool& noted) {
    if (noted) return;
    for (const ConditionPtr& c : rule.conditions) {
      if (const Condition* found = find_decision_pattern(*c)) {
        noted = true;
        vocabulary_.report(codes::kDrlReading, Severity::Note, found->start,
                           options_.mapping.decision_pattern +
                               " patterns are read as the operator's decision on the action, "
                               "whatever its polarity; in Drools they also match the decisions "
                               "rules insert, which this reading does not model");
        return;
      }
    }
  }

  const Condition* find_decision_pattern(const Condition& c) const {
    if (c.kind == Condition::Kind::Pattern) {
      return c.pattern.class_name == options_.mapping.decision_pattern ? &c : nullptr;
    }
    for (const ConditionPtr& child : c.children) {
      if (const Condition* found = find_decision_pattern(*child)) return found;
    }
    return nullptr;
  }

  void add_policy(const Rule& rule, const RuleReader& reader, int level,
                  std::set<std::string>& names) {
    Policy policy;
    std::string base = sanitize_name(rule.name);
    policy.name = base;
    for (int n = 2; names.count(policy.name); ++n) policy.name = base + "_" + std::to_string(n);
    names.insert(policy.name);
    policy.level = level;
    policy.condition = reader.condition;
    policy.head = reader.head;
    policy.location = {file_, rule.start.line, rule.start.column};
    std::string head_text;
    for (const DeonticLiteral& l : policy.head) {
      head_text += (head_text.empty() ? "" : " & ") + to_string(import_.set, l);
    }
    policy.source_text = policy.condition.to_string(import_.set.atom_names()) + " -> " + head_text;
    import_.set.policies.push_back(std::move(policy));
    import_.origins.push_back({rule.name, {file_, rule.start.line, rule.start.column}});
  }

  const RuleFile& rules_;
  const std::string& file_;
  const ImportOptions& options_;
  std::vector<Diagnostic> out_;
  Import import_;
  Vocabulary vocabulary_;
  std::set<std::string> used_levels_;
};

}  // namespace

Result<Import> import_text(std::string_view drl, const std::string& file, const PolicySet& ontology,
                           const ImportOptions& options) {
  auto parsed = parse_drl(drl, file);
  if (!parsed.ok()) {
    Result<Import> result;
    result.diagnostics = std::move(parsed.diagnostics);
    return result;
  }
  auto result = Importer(*parsed.value, file, ontology, options).run();
  result.diagnostics.insert(result.diagnostics.begin(), parsed.diagnostics.begin(),
                            parsed.diagnostics.end());
  std::stable_sort(result.diagnostics.begin(), result.diagnostics.end(),
                   [](const Diagnostic& a, const Diagnostic& b) {
                     return std::pair(a.location.line, a.location.column) <
                            std::pair(b.location.line, b.location.column);
                   });
  return result;
}

Result<Import> import_file_detailed(const std::string& drl_path, const PolicySet& ontology,
                                    const ImportOptions& options) {
  std::vector<Diagnostic> diagnostics;
  auto text = read_input_file(drl_path, diagnostics);
  if (!text) return {std::nullopt, std::move(diagnostics)};
  return import_text(*text, drl_path, ontology, options);
}

Result<PolicySet> import_file(const std::string& drl_path, const PolicySet& ontology,
                              const ImportOptions& options) {
  auto detailed = import_file_detailed(drl_path, ontology, options);
  Result<PolicySet> result;
  result.diagnostics = std::move(detailed.diagnostics);
  if (detailed.ok()) result.value = std::move(detailed.value->set);
  return result;
}

std::string origin_comment(const RuleOrigin& origin) {
  return "// " + origin.location.file + ":" + std::to_string(origin.location.line) + ": rule \"" +
         origin.rule_name + "\"";
}

}  // namespace pdbt::logic::drl

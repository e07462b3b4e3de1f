#include "resolve.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <unordered_map>

#include "linear.hpp"
#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/suggest.hpp"

namespace pdbt::logic::detail {

namespace {

bool is_reserved(const std::string& name) {
  static const std::set<std::string> kReserved = {
      "O",       "F",      "P",          "true",      "false",    "exists",
      "not",     "and",    "or",         "at",        "ontology", "atoms",
      "actions", "levels", "constraint", "exclusive", "policy",   "numbers"};
  return kReserved.count(name) > 0;
}

// Name -> index of the atoms, actions, policies or levels declared so far: a file may declare
// a hundred thousand atoms, so lookups must not scan the list.
class NameIndex {
 public:
  template <class T>
  static NameIndex of(const std::vector<T>& items) {
    NameIndex index;
    for (std::size_t i = 0; i < items.size(); ++i) index.add(items[i].name, static_cast<int>(i));
    return index;
  }
  std::optional<int> find(const std::string& name) const {
    auto it = map_.find(name);
    if (it == map_.end()) return std::nullopt;
    return it->second;
  }
  void add(const std::string& name, int index) { map_.emplace(name, index); }

 private:
  std::unordered_map<std::string, int> map_;
};

class Resolver;

// What an expression needs to resolve names. `owner` is the resolver of a whole file, which
// adds new comparison atoms; a stand-alone expression has none.
struct Symbols {
  const PolicySet& set;
  const NameIndex& atoms;
  const NameIndex& actions;
  const NameIndex& numbers;
  Resolver* owner = nullptr;
};

std::string where(const SourceLocation& loc) {
  return "line " + std::to_string(loc.line);
}

class Resolver {
 public:
  Resolver(const std::string& file, std::vector<Diagnostic>& diagnostics)
      : diagnostics_(diagnostics) {
    set_.file = file;
  }

  PolicySet run(const RawFile& raw) {
    declare_ontology(raw.classes);
    for (const auto& atom : raw.atoms) declare_atom(atom, AtomKind::Free);
    for (const auto& action : raw.actions) declare_action(action);
    for (const auto& number : raw.numbers) declare_number(number);
    declare_levels(raw.level_blocks);
    for (const auto& c : raw.constraints) add_constraint(c);
    for (const auto& group : raw.exclusives) add_exclusive(group);
    for (const auto& p : raw.policies) add_policy(p);
    return std::move(set_);
  }

  // Used for stand-alone expressions against an existing symbol table.
  static std::optional<Expr> expression(const RawExpr& raw, const PolicySet& symbols,
                                        std::vector<Diagnostic>& diagnostics) {
    return expression(raw,
                      Symbols{symbols, NameIndex::of(symbols.atoms), NameIndex::of(symbols.actions),
                              NameIndex::of(symbols.numbers), nullptr},
                      diagnostics);
  }

  // The atom of a comparison the file states, made on its first use.
  int comparison_atom(const std::string& name, const SourceLocation& at,
                      LinearComparison comparison) {
    if (auto existing = atom_index_.find(name)) return *existing;
    int atom = static_cast<int>(set_.atoms.size());
    add_atom({name, AtomKind::Comparison, at});
    set_.comparisons.push_back({atom, std::move(comparison)});
    return atom;
  }

 private:
  static std::optional<Expr> expression(const RawExpr& raw, const Symbols& symbols,
                                        std::vector<Diagnostic>& diagnostics) {
    std::size_t errors_before = count_errors(diagnostics);
    Expr e = resolve(raw, symbols, diagnostics);
    if (count_errors(diagnostics) != errors_before) return std::nullopt;
    return e;
  }

  static std::size_t count_errors(const std::vector<Diagnostic>& ds) {
    return static_cast<std::size_t>(std::count_if(
        ds.begin(), ds.end(), [](const Diagnostic& d) { return d.severity == Severity::Error; }));
  }

  void error(const char* code, const SourceLocation& at, std::string message,
             std::string suggestion = {}) {
    diagnostics_.push_back({Severity::Error, at, std::move(message), std::move(suggestion), code});
  }

  bool check_not_reserved(const RawName& name, const char* what) {
    if (!is_reserved(name.text)) return true;
    error(codes::kPolicyReservedName, name.location,
          "'" + name.text + "' is reserved and cannot name " + what);
    return false;
  }

  // Classes may be mentioned many times (as super- or subclass); the first mention declares.
  int class_atom(const RawName& name) {
    if (auto it = class_index_.find(name.text); it != class_index_.end()) {
      return set_.classes[static_cast<std::size_t>(it->second)].atom;
    }
    check_not_reserved(name, "an ontology class");
    int atom = static_cast<int>(set_.atoms.size());
    add_atom({name.text, AtomKind::Class, name.location});
    class_index_[name.text] = static_cast<int>(set_.classes.size());
    set_.classes.push_back({name.text, atom, {}, {}, std::nullopt});
    return atom;
  }

  int class_of(const std::string& name) const { return class_index_.at(name); }

  void declare_ontology(const std::vector<RawClassDecl>& decls) {
    for (const auto& decl : decls) {
      int super_atom = class_atom(decl.name);
      for (const auto& sub : decl.subclasses) add_subclass(decl.name, sub, super_atom);
      if (decl.attribute) add_attribute(decl.name, *decl.attribute, super_atom);
    }
    check_acyclic(decls);
  }

  void add_subclass(const RawName& super, const RawName& sub, int super_atom) {
    if (sub.text == super.text) {
      error(codes::kPolicyHierarchyCycle, sub.location,
            "class '" + sub.text + "' cannot be its own subclass");
      return;
    }
    int sub_atom = class_atom(sub);
    auto& super_class = set_.classes[static_cast<std::size_t>(class_of(super.text))];
    int sub_index = class_of(sub.text);
    if (std::find(super_class.subclasses.begin(), super_class.subclasses.end(), sub_index) !=
        super_class.subclasses.end()) {
      return;  // the same edge declared twice says nothing new
    }
    super_class.subclasses.push_back(sub_index);
    auto& sub_class = set_.classes[static_cast<std::size_t>(sub_index)];
    if (!sub_class.parent) sub_class.parent = class_of(super.text);
    set_.axioms.push_back({Expr::implication(Expr::atom(sub_atom), Expr::atom(super_atom)),
                           sub.text + " -> " + super.text, sub.location});
  }

  void add_attribute(const RawName& cls, const RawName& attribute, int class_atom_index) {
    if (!check_not_reserved(attribute, "an attribute")) return;
    std::string full = cls.text + "." + attribute.text;
    if (auto existing = atom_index_.find(full)) {
      error(codes::kPolicyDuplicate, attribute.location,
            "attribute '" + full + "' is already declared (" +
                where(set_.atoms[static_cast<std::size_t>(*existing)].location) + ")");
      return;
    }
    int atom = static_cast<int>(set_.atoms.size());
    add_atom({full, AtomKind::Attribute, attribute.location});
    set_.classes[static_cast<std::size_t>(class_of(cls.text))].attributes.push_back(atom);
    set_.axioms.push_back({Expr::implication(Expr::atom(atom), Expr::atom(class_atom_index)),
                           full + " -> " + cls.text, attribute.location});
  }

  void check_acyclic(const std::vector<RawClassDecl>& decls) {
    // Depth-first search for a back edge; report the first cycle found at a declaration of it.
    std::vector<int> state(set_.classes.size(), 0);  // 0 new, 1 on stack, 2 done
    std::function<bool(int)> visit = [&](int c) {
      state[static_cast<std::size_t>(c)] = 1;
      for (int s : set_.classes[static_cast<std::size_t>(c)].subclasses) {
        if (state[static_cast<std::size_t>(s)] == 1) return true;
        if (state[static_cast<std::size_t>(s)] == 0 && visit(s)) return true;
      }
      state[static_cast<std::size_t>(c)] = 2;
      return false;
    };
    for (std::size_t c = 0; c < set_.classes.size(); ++c) {
      if (state[c] == 0 && visit(static_cast<int>(c))) {
        const std::string& name = set_.classes[c].name;
        SourceLocation at = set_.atoms[static_cast<std::size_t>(set_.classes[c].atom)].location;
        for (const auto& d : decls) {
          if (!d.subclasses.empty() && d.name.text == name) at = d.name.location;
        }
        error(codes::kPolicyHierarchyCycle, at,
              "the class hierarchy has a cycle through '" + name + "'");
        return;
      }
    }
  }

  void declare_atom(const RawName& name, AtomKind kind) {
    if (!check_not_reserved(name, "an atom")) return;
    if (auto existing = atom_index_.find(name.text)) {
      error(codes::kPolicyDuplicate, name.location,
            "'" + name.text + "' is already declared (" +
                where(set_.atoms[static_cast<std::size_t>(*existing)].location) + ")");
      return;
    }
    add_atom({name.text, kind, name.location});
  }

  void add_atom(AtomInfo atom) {
    atom_index_.add(atom.name, static_cast<int>(set_.atoms.size()));
    set_.atoms.push_back(std::move(atom));
  }

  void declare_number(const RawNumberDecl& decl) {
    if (!check_not_reserved(decl.name, "a number")) return;
    const std::string& name = decl.name.text;
    std::optional<SourceLocation> earlier;
    if (auto n = number_index_.find(name))
      earlier = set_.numbers[static_cast<std::size_t>(*n)].location;
    if (auto a = atom_index_.find(name))
      earlier = set_.atoms[static_cast<std::size_t>(*a)].location;
    if (earlier) {
      error(codes::kPolicyDuplicate, decl.name.location,
            "'" + name + "' is already declared (" + where(*earlier) + ")");
      return;
    }
    NumberVar var{name,
                  NumberKind::Real,
                  std::nullopt,
                  std::nullopt,
                  decl.unit ? decl.unit->text : "",
                  decl.name.location};
    if (decl.kind.text == "int") {
      var.kind = NumberKind::Int;
    } else if (decl.kind.text != "real") {
      error(codes::kPolicyBadRange, decl.kind.location,
            "unknown number type '" + decl.kind.text + "': write 'int' or 'real'",
            closest_name(decl.kind.text, {"int", "real"}));
      return;
    }
    if (decl.min && !range(decl, var)) return;
    number_index_.add(name, static_cast<int>(set_.numbers.size()));
    set_.numbers.push_back(std::move(var));
  }

  // The declared range: both bounds representable, integral for an int, min <= max.
  bool range(const RawNumberDecl& decl, NumberVar& var) {
    auto min = bound_value(*decl.min), max = bound_value(*decl.max);
    if (!min || !max) {
      error(codes::kPolicyNumberRange, decl.range_location, "a bound of the range is too large");
      return false;
    }
    if (var.kind == NumberKind::Int && (!min->is_integer() || !max->is_integer())) {
      error(codes::kPolicyBadRange, decl.range_location,
            "the range of int '" + var.name + "' must have integer bounds");
      return false;
    }
    if (*max < *min) {
      error(codes::kPolicyBadRange, decl.range_location,
            "empty range [" + min->to_decimal() + ", " + max->to_decimal() + "] for '" + var.name +
                "' (write the smaller bound first)");
      return false;
    }
    var.min = *min;
    var.max = *max;
    return true;
  }

  void declare_action(const RawName& name) {
    if (!check_not_reserved(name, "an action")) return;
    if (auto existing = action_index_.find(name.text)) {
      error(codes::kPolicyDuplicate, name.location,
            "action '" + name.text + "' is already declared (" +
                where(set_.actions[static_cast<std::size_t>(*existing)].location) + ")");
      return;
    }
    action_index_.add(name.text, static_cast<int>(set_.actions.size()));
    set_.actions.push_back({name.text, name.location});
  }

  void declare_levels(const std::vector<std::vector<RawName>>& blocks) {
    if (blocks.size() > 1) {
      error(codes::kPolicyDuplicate, blocks[1].front().location,
            "'levels' is declared twice; declare all levels in one "
            "block, lowest first");
    }
    if (blocks.empty()) {
      set_.levels.push_back({"default", {set_.file, 0, 0}});
      return;
    }
    for (const auto& level : blocks.front()) {
      if (!check_not_reserved(level, "a level")) continue;
      if (level_index_.find(level.text)) {
        error(codes::kPolicyDuplicate, level.location,
              "level '" + level.text + "' appears twice in 'levels'");
        continue;
      }
      level_index_.add(level.text, static_cast<int>(set_.levels.size()));
      set_.levels.push_back({level.text, level.location});
    }
    if (set_.levels.empty()) set_.levels.push_back({"default", {set_.file, 0, 0}});
  }

  void add_constraint(const RawConstraint& c) {
    auto e = expression(c.formula, current_symbols(), diagnostics_);
    if (e) set_.constraints.push_back({*e, c.text, c.location});
  }

  std::optional<int> action_ref(const RawName& name) {
    if (auto a = action_index_.find(name.text)) return a;
    std::string message = "unknown action '" + name.text + "'";
    if (atom_index_.find(name.text)) message += " ('" + name.text + "' is an atom, not an action)";
    error(codes::kPolicyUnknownName, name.location, message,
          closest_name(name.text, set_.action_names()));
    return std::nullopt;
  }

  void add_exclusive(const std::vector<RawName>& group) {
    ExclusiveGroup out;
    out.location = group.front().location;
    for (const auto& name : group) {
      auto a = action_ref(name);
      if (!a) continue;
      if (std::find(out.actions.begin(), out.actions.end(), *a) != out.actions.end()) {
        error(codes::kPolicyDuplicate, name.location,
              "action '" + name.text + "' appears twice in one exclusive group");
        continue;
      }
      out.actions.push_back(*a);
    }
    if (out.actions.size() >= 2) set_.exclusives.push_back(std::move(out));
  }

  std::optional<int> level_ref(const std::optional<RawName>& level) {
    if (!level) return 0;
    if (auto l = level_index_.find(level->text); l && set_.levels[0].name != "default") return l;
    bool declared = !(set_.levels.size() == 1 && set_.levels[0].name == "default");
    std::vector<std::string> names;
    for (const auto& l : set_.levels) names.push_back(l.name);
    error(codes::kPolicyUnknownLevel, level->location,
          declared ? "unknown level '" + level->text + "'"
                   : "unknown level '" + level->text + "': declare it in 'levels { ... }'",
          declared ? closest_name(level->text, names) : std::string());
    return std::nullopt;
  }

  void add_policy(const RawPolicy& raw) {
    if (!check_not_reserved(raw.name, "a policy")) return;
    if (auto existing = policy_index_.find(raw.name.text)) {
      error(codes::kPolicyDuplicate, raw.name.location,
            "policy '" + raw.name.text + "' is already defined (" +
                where(set_.policies[static_cast<std::size_t>(*existing)].location) + ")");
      return;
    }
    auto level = level_ref(raw.level);
    auto condition = expression(raw.condition, current_symbols(), diagnostics_);
    Policy policy{raw.name.text,     level.value_or(0), condition.value_or(Expr()), {},
                  raw.name.location, raw.source_text};
    bool ok = level && condition;
    for (const auto& deon : raw.head) {
      auto action = action_ref(deon.action);
      if (!action) {
        ok = false;
        continue;
      }
      // F x is O !x, so F !x is O x.
      Modality modality = deon.modality == 'P' ? Modality::Permission : Modality::Obligation;
      bool positive = deon.modality == 'F' ? deon.negated : !deon.negated;
      policy.head.push_back({modality, *action, positive});
    }
    if (!ok) return;
    policy_index_.add(policy.name, static_cast<int>(set_.policies.size()));
    set_.policies.push_back(std::move(policy));
  }

  Symbols current_symbols() { return {set_, atom_index_, action_index_, number_index_, this}; }

  static Expr resolve(const RawExpr& raw, const Symbols& symbols,
                      std::vector<Diagnostic>& diagnostics) {
    switch (raw.op) {
      case Op::True:
      case Op::False:
        return Expr::constant(raw.op == Op::True);
      case Op::Atom:
        return resolve_atom(raw, symbols, diagnostics);
      default:
        break;
    }
    ExprList kids;
    for (const auto& k : raw.children) kids.push_back(resolve(k, symbols, diagnostics));
    switch (raw.op) {
      case Op::Not:
        return Expr::negation(kids[0]);
      case Op::And:
        return Expr::conjunction(std::move(kids));
      case Op::Or:
        return Expr::disjunction(std::move(kids));
      case Op::Implies:
        return Expr::implication(kids[0], kids[1]);
      default:
        return Expr::equivalence(kids[0], kids[1]);
    }
  }

  static Expr resolve_comparison(const RawExpr& raw, const Symbols& symbols,
                                 std::vector<Diagnostic>& diagnostics) {
    std::string name = comparison_name(*raw.comparison);
    if (auto atom = symbols.atoms.find(name)) return Expr::atom(*atom);
    NumberScope scope{symbols.set.numbers,
                      [&](const std::string& n) { return symbols.numbers.find(n); },
                      [&](const std::string& n) { return symbols.atoms.find(n).has_value(); },
                      [&](const std::string& n) {
                        std::vector<std::string> names;
                        for (const auto& v : symbols.set.numbers) names.push_back(v.name);
                        return closest_name(n, names);
                      }};
    auto linear = linearise(*raw.comparison, scope, diagnostics);
    if (!linear) return Expr::constant(false);
    if (const bool* constant = std::get_if<bool>(&*linear)) return Expr::constant(*constant);
    if (!symbols.owner) {
      diagnostics.push_back({Severity::Error,
                             raw.location,
                             "the comparison '" + name +
                                 "' does not occur in the policy file (an expression outside it "
                                 "may only use the file's comparisons, written the same way)",
                             {},
                             codes::kPolicyUnknownName});
      return Expr::constant(false);
    }
    return Expr::atom(
        symbols.owner->comparison_atom(name, raw.location, std::get<LinearComparison>(*linear)));
  }

  static Expr resolve_atom(const RawExpr& raw, const Symbols& symbols,
                           std::vector<Diagnostic>& diagnostics) {
    if (raw.comparison) return resolve_comparison(raw, symbols, diagnostics);
    if (auto atom = symbols.atoms.find(raw.name)) return Expr::atom(*atom);
    std::string message = "unknown name '" + raw.name + "'";
    if (symbols.numbers.find(raw.name)) {
      message = "'" + raw.name + "' is a number; a condition compares it ('" + raw.name + " < 20')";
    }
    if (symbols.actions.find(raw.name)) {
      message = "'" + raw.name +
                "' is an action; conditions speak of atoms (use it in a head: 'O " + raw.name +
                "')";
    }
    diagnostics.push_back({Severity::Error, raw.location, message,
                           closest_name(raw.name, symbols.set.atom_names()),
                           codes::kPolicyUnknownName});
    return Expr::constant(false);
  }

  PolicySet set_;
  std::map<std::string, int> class_index_;
  NameIndex atom_index_, action_index_, policy_index_, level_index_, number_index_;
  std::vector<Diagnostic>& diagnostics_;
};

}  // namespace

PolicySet resolve_file(const RawFile& raw, const std::string& file,
                       std::vector<Diagnostic>& diagnostics) {
  return Resolver(file, diagnostics).run(raw);
}

std::optional<Expr> resolve_expression(const RawExpr& raw, const PolicySet& symbols,
                                       std::vector<Diagnostic>& diagnostics) {
  return Resolver::expression(raw, symbols, diagnostics);
}

}  // namespace pdbt::logic::detail

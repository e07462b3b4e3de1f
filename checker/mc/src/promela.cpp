// The mission model in Promela (promela.hpp): environment, policy statuses, the tree's tick
// (promela_tree.cpp, promela_nodes.cpp), effects and the selected property, one atomic
// sequence per tick.
#include "pdbt/mc/promela.hpp"

#include <algorithm>

#include "pdbt/bt/dynamics.hpp"
#include "promela_numbers.hpp"
#include "promela_writer.hpp"
#include "wake_up_bound.hpp"

namespace pdbt::mc {

namespace {

using promela::Code;

std::string num(long long v) {
  return std::to_string(v);
}

// A policy-language formula over the tick's facts v_A.
std::string expr(const logic::Expr& e) {
  using logic::Op;
  const auto& kids = e.children();
  auto join = [&](const char* op, const char* empty) {
    if (kids.empty()) return std::string(empty);
    std::string out = "(";
    for (std::size_t i = 0; i < kids.size(); ++i) out += (i ? op : "") + expr(kids[i]);
    return out + ")";
  };
  switch (e.op()) {
    case Op::True:
      return "1";
    case Op::False:
      return "0";
    case Op::Atom:
      return "v_" + num(e.atom_index());
    case Op::Not:
      return "!" + expr(kids[0]);
    case Op::And:
      return join(" && ", "1");
    case Op::Or:
      return join(" || ", "0");
    case Op::Implies:
      return "(!" + expr(kids[0]) + " || " + expr(kids[1]) + ")";
    case Op::Iff:
      return "(" + expr(kids[0]) + " == " + expr(kids[1]) + ")";
  }
  return "0";
}

void atoms_of(const logic::Expr& e, std::vector<bool>& out) {
  if (e.op() == logic::Op::Atom) out[static_cast<std::size_t>(e.atom_index())] = true;
  for (const auto& k : e.children()) atoms_of(k, out);
}

const char* compare(bt::Compare c) {
  switch (c) {
    case bt::Compare::Eq:
      return " == ";
    case bt::Compare::Ne:
      return " != ";
    case bt::Compare::Lt:
      return " < ";
    case bt::Compare::Le:
      return " <= ";
    case bt::Compare::Gt:
      return " > ";
    case bt::Compare::Ge:
      return " >= ";
  }
  return " == ";
}

// A property's tick formula over the tick's facts, statuses, returns and variables.
std::string formula(const bt::Formula& f, int n, const promela::TreeWriter& tree) {
  const bt::FormulaNode& x = f.nodes[static_cast<std::size_t>(n)];
  const std::string i = num(x.index);
  switch (x.op) {
    case bt::FormulaOp::True:
      return "1";
    case bt::FormulaOp::False:
      return "0";
    case bt::FormulaOp::Atom:
      return "v_" + i;
    case bt::FormulaOp::Forbidden:
      return "(st_" + i + " == 3)";
    case bt::FormulaOp::Obliged:
      return "(st_" + i + " == 2)";
    case bt::FormulaOp::Permitted:
      return "(st_" + i + " == 1 || st_" + i + " == 2)";
    case bt::FormulaOp::Conflict:
      return "(st_" + i + " == 4)";
    case bt::FormulaOp::AnyConflict:
      return "anyc";
    case bt::FormulaOp::Executing:
      return "ex_" + i;
    case bt::FormulaOp::NodeStatus:
      return "(r_" + i + compare(x.compare) + num(x.value) + ")";
    case bt::FormulaOp::Ticks:
      return "(tk" + std::string(compare(x.compare)) + num(x.value) + ")";
    case bt::FormulaOp::Variable:
      return "(" + tree.slot(x.index) + compare(x.compare) + num(x.value) + ")";
    case bt::FormulaOp::TickEnded:
      return "!err";
    case bt::FormulaOp::Not:
      return "!" + formula(f, x.lhs, tree);
    case bt::FormulaOp::And:
      return "(" + formula(f, x.lhs, tree) + " && " + formula(f, x.rhs, tree) + ")";
    case bt::FormulaOp::Or:
      return "(" + formula(f, x.lhs, tree) + " || " + formula(f, x.rhs, tree) + ")";
    case bt::FormulaOp::Implies:
      return "(!" + formula(f, x.lhs, tree) + " || " + formula(f, x.rhs, tree) + ")";
    case bt::FormulaOp::Iff:
      return "(" + formula(f, x.lhs, tree) + " == " + formula(f, x.rhs, tree) + ")";
  }
  return "0";
}

struct Scan {
  std::vector<bool> relevant;       // per atom: something reads it
  std::vector<bool> observed_node;  // per node: a property reads its return
  int tick_cap = 1;                 // as McLayout::tick_cap
};

Scan scan(const McSpec& spec) {
  const logic::PolicySet& set = *spec.policies;
  Scan s;
  s.relevant.assign(set.atoms.size(), false);
  s.observed_node.assign(spec.tree->nodes.size(), false);
  for (const auto& p : set.policies) atoms_of(p.condition, s.relevant);
  for (const auto& a : set.axioms) atoms_of(a.formula, s.relevant);
  for (const auto& c : set.constraints) atoms_of(c.formula, s.relevant);
  for (const auto& n : spec.tree->nodes) {
    if (n.leaf.reads >= 0) s.relevant[static_cast<std::size_t>(n.leaf.reads)] = true;
  }
  for (const auto& p : spec.properties->properties) {
    for (const bt::Formula* f : {&p.formula, &p.response}) {
      for (const auto& node : f->nodes) {
        if (node.op == bt::FormulaOp::Atom) s.relevant[static_cast<std::size_t>(node.index)] = true;
        if (node.op == bt::FormulaOp::NodeStatus)
          s.observed_node[static_cast<std::size_t>(node.index)] = true;
        if (node.op == bt::FormulaOp::Ticks) s.tick_cap = std::max(s.tick_cap, node.value + 1);
      }
    }
  }
  return s;
}

bool persistent(Dynamics d) {
  return bt::keeps_value(d);
}

// The environment's choice of the tick's facts (mc_model.cpp for_each_transition), then the
// situation filter: a valuation violating an axiom or constraint is no transition.
// A held number's comparison atoms are computed from its value (promela_numbers.hpp).
std::string environment(const McSpec& spec, const Scan& s, const promela::HeldNumberCode& held) {
  const logic::PolicySet& set = *spec.policies;
  Code c;
  const std::string choose = "if :: v_A = 0 :: v_A = 1 fi";
  for (std::size_t a = 0; a < set.atoms.size(); ++a) {
    if (!s.relevant[a] || held.computed_atoms()[a]) continue;
    std::string pick = choose, v = "v_" + num(static_cast<long long>(a)),
                p = "p_" + num(static_cast<long long>(a));
    for (std::size_t at; (at = pick.find("v_A")) != std::string::npos;) pick.replace(at, 3, v);
    switch (spec.dynamics[a]) {
      case Dynamics::Free:
      case Dynamics::Operator:
        c.line(pick + ";  /* " + promela::comment_text(set.atoms[a].name) + " */");
        break;
      case Dynamics::Sticky:
        c.line("if :: " + p + " -> " + v + " = 1 :: else -> " + pick + " fi;  /* " +
               promela::comment_text(set.atoms[a].name) + " */");
        break;
      case Dynamics::Fixed:
        c.line("if :: tk == 0 -> " + pick + " :: else -> " + v + " = " + p + " fi;  /* " +
               promela::comment_text(set.atoms[a].name) + " */");
        break;
      case Dynamics::Never:
        c.line(v + " = " + p + ";  /* " + promela::comment_text(set.atoms[a].name) + " */");
        break;
    }
  }
  std::string valid = "1";
  std::string text = held.environment() + c.text();
  c = Code();
  for (const auto& a : set.axioms) valid += " && " + expr(a.formula);
  for (const auto& k : set.constraints) valid += " && " + expr(k.formula);
  if (valid != "1") c.line("if :: !(" + valid + ") -> goto done :: else -> skip fi;");
  for (std::size_t a = 0; a < set.atoms.size(); ++a) {
    if (s.relevant[a] && persistent(spec.dynamics[a]))
      c.line("p_" + num(static_cast<long long>(a)) + " = v_" + num(static_cast<long long>(a)) +
             ";");
  }
  return text + c.text();
}

// logic/src/evaluator.cpp's statuses (as checker/mc/src/symbolic_policy.cpp): fired policies,
// literals not defeated by a clashing literal of a higher level, the status per action.
std::string policies(const logic::PolicySet& set, std::string& decls) {
  struct Literal {
    int policy, level;
    logic::DeonticLiteral literal;
  };
  std::vector<Literal> literals;
  Code c;
  for (std::size_t p = 0; p < set.policies.size(); ++p) {
    decls += "hidden byte fp_" + num(static_cast<long long>(p)) + ";\n";
    c.line("fp_" + num(static_cast<long long>(p)) + " = " + expr(set.policies[p].condition) + ";");
    for (const auto& l : set.policies[p].head)
      literals.push_back({static_cast<int>(p), set.policies[p].level, l});
  }
  for (std::size_t i = 0; i < literals.size(); ++i) {
    std::string live = "fp_" + num(literals[i].policy);
    for (const Literal& b : literals) {
      if (b.level > literals[i].level && logic::clashes(set, literals[i].literal, b.literal))
        live += " && !fp_" + num(b.policy);
    }
    decls += "hidden byte lv_" + num(static_cast<long long>(i)) + ";\n";
    c.line("lv_" + num(static_cast<long long>(i)) + " = (" + live + ");");
  }
  std::string any = "0";
  for (std::size_t x = 0; x < set.actions.size(); ++x) {
    std::string conflict = "0", obliged = "0", forbidden = "0", permitted = "0";
    for (std::size_t i = 0; i < literals.size(); ++i) {
      const auto& a = literals[i].literal;
      if (a.action != static_cast<int>(x)) continue;
      const std::string li = "lv_" + num(static_cast<long long>(i));
      for (std::size_t j = 0; j < literals.size(); ++j) {
        if (logic::clashes(set, a, literals[j].literal))
          conflict += " || (" + li + " && lv_" + num(static_cast<long long>(j)) + ")";
      }
      if (a.modality == logic::Modality::Obligation) {
        (a.positive ? obliged : forbidden) += " || " + li;
      } else if (a.positive) {
        permitted += " || " + li;
      }
    }
    const std::string xs = num(static_cast<long long>(x));
    decls +=
        "hidden byte st_" + xs + ";  /* " + promela::comment_text(set.actions[x].name) + " */\n";
    decls += "hidden byte bl_" + xs + ";\nhidden byte ex_" + xs + ";\n";
    c.line("st_" + xs + " = ((" + conflict + ") -> 4 : ((" + obliged + ") -> 2 : ((" + forbidden +
           ") -> 3 : ((" + permitted + ") -> 1 : 0))));");
    c.line("bl_" + xs + " = (st_" + xs + " == 3 || st_" + xs + " == 4);");
    any += " || st_" + xs + " == 4";
  }
  c.line("anyc = (" + any + ");");
  decls += "hidden byte anyc;\n";
  return c.text();
}

// The monitor of property i (bt/src/property_monitor.cpp): ok_I is asserted, so SPIN's
// message names the property ("assertion violated ok_3").
std::string monitor(const bt::Property& p, int i, const promela::TreeWriter& tree) {
  Code c;
  const std::string f = formula(p.formula, p.formula.root, tree);
  const std::string ok = "ok_" + num(i), rc = "rc_" + num(i);
  switch (p.form) {
    case bt::PropertyForm::Always:
      c.line(ok + " = " + f + ";");
      break;
    case bt::PropertyForm::Reachable:
      c.line(ok + " = !" + f + ";  /* a violation is the witness */");
      break;
    case bt::PropertyForm::Respond: {
      const std::string q = formula(p.response, p.response.root, tree), k = num(p.within);
      c.line(ok + " = 1;");
      c.line("if :: " + rc + " > 0 -> " + rc + "++ :: else -> skip fi;");
      c.open("if");
      c.line(":: " + q + " -> " + rc + " = 0");
      c.open(":: else ->");
      c.line("if :: " + rc + " == 0 && " + f + " -> " + rc + " = 1 :: else -> skip fi;");
      c.line("if :: " + rc + " != 0 && (" + rc + " - 1 >= " + k + " || last) -> " + ok + " = 0; " +
             rc + " = 0 :: else -> skip fi");
      c.close("");
      c.close("fi;");
      break;
    }
  }
  c.line("assert(" + ok + ");");
  return c.text();
}

}  // namespace

logic::Result<PromelaModel> to_promela(const McSpec& spec, const std::string& title) {
  logic::Result<PromelaModel> result;
  if (!spec.tree || !spec.policies || !spec.properties ||
      spec.dynamics.size() != spec.policies->atoms.size()) {
    result.diagnostics.push_back(
        {logic::Severity::Error, {}, "incomplete model spec", {}, codes::kModelIncomplete});
    return result;
  }
  if (!spec.refusals.empty()) {
    result.diagnostics = spec.refusals;
    return result;
  }
  const promela::HeldNumberCode held(spec);
  if (auto refused = held.refusal()) {
    result.diagnostics.push_back(std::move(*refused));
    return result;
  }
  const logic::PolicySet& set = *spec.policies;
  const bt::Tree& tree = *spec.tree;
  const Scan s = scan(spec);
  std::vector<bool> stored(set.atoms.size());
  for (std::size_t a = 0; a < stored.size(); ++a)
    stored[a] = s.relevant[a] && persistent(spec.dynamics[a]);
  promela::TreeWriter writer(tree, stored, held.held());
  result.diagnostics = writer.check();
  if (logic::has_errors(result.diagnostics)) return result;
  // The model's `goto tick_root` loops as long as tickOnce does: only a proved bound keeps every
  // tick finite (in BT.CPP an unbounded wake-up loop never returns; pdbt calls it an error).
  if (const InnerTickBound b = inner_tick_bound(tree, static_cast<int>(set.atoms.size()),
                                                static_cast<int>(set.actions.size()));
      b.node >= 0) {
    const bt::Node& n = tree.nodes[static_cast<std::size_t>(b.node)];
    result.diagnostics.push_back({logic::Severity::Error,
                                  n.location,
                                  "promela export: node '" + n.path +
                                      "': tick mode once: this node emits BT.CPP's wake-up "
                                      "signal and " +
                                      b.why +
                                      "; the export translates tickOnce's inner ticks only when "
                                      "they are bounded; export with --tick-mode exactly_once",
                                  {},
                                  codes::kPromelaUnsupported});
    return result;
  }
  if (tree.nodes.empty()) {
    result.diagnostics.push_back(
        {logic::Severity::Error, {}, "promela export: empty tree", {}, codes::kPromelaUnsupported});
    return result;
  }

  PromelaModel model;
  const auto& props = spec.properties->properties;
  std::string out =
      "/* " + promela::comment_text(title) +
      "\n   pdbt's abstract mission model (docs/verification.md, \"Promela export\").\n"
      "   All properties at once (default), or only property i with -DPROP=i:\n"
      "     spin -a model.pml && gcc -O2 -DSAFETY -o pan pan.c && ./pan -m10000000 -c0\n"
      "   \"assertion violated ok_i\" means property i is `violated` (always, respond) or\n"
      "   `holds` (reachable: the trail is the witness); no such report means the opposite.\n";
  for (std::size_t i = 0; i < props.size(); ++i) {
    const bt::Property& p = props[i];
    model.properties.push_back({p.name, p.form, p.form == bt::PropertyForm::Reachable});
    out += "     PROP " + num(static_cast<long long>(i)) + ": " + promela::comment_text(p.name) +
           " (" + bt::to_string(p.form) + ")\n";
  }
  out += "*/\n#ifndef PROP\n#define PROP -1\n#endif\n\n";
  out += "#define IDLE 0\n#define RUN 1\n#define SUCC 2\n#define FAIL 3\n#define SKIP 4\n\n";

  std::string decls;
  for (std::size_t a = 0; a < set.atoms.size(); ++a) {
    const std::string i = num(static_cast<long long>(a));
    decls += "hidden byte v_" + i + ";  /* " + promela::comment_text(set.atoms[a].name) + " */\n";
    if (stored[a]) decls += "bit p_" + i + ";\n";
  }
  decls += held.declarations();
  const std::string policy_code = policies(set, decls);
  decls += "hidden byte err;\nhidden byte last;\n";
  decls += "unsigned tk : " + num(promela::bits_for_value(s.tick_cap)) +
           ";  /* the tick, saturated at " + num(s.tick_cap) + " */\n";
  std::string monitors;
  for (std::size_t i = 0; i < props.size(); ++i) {
    const bt::Property& p = props[i];
    const std::string index = num(static_cast<long long>(i));
    const std::string guard = "#if PROP < 0 || PROP == " + index + "\n";
    decls += guard + "hidden byte ok_" + index + ";  /* " + promela::comment_text(p.name) + " */\n";
    if (p.form == bt::PropertyForm::Respond)
      decls += "unsigned rc_" + index + " : " + num(promela::bits_for_value(p.within + 1)) +
               ";  /* age of the oldest pending trigger */\n";
    decls += "#endif\n";
    monitors += guard + monitor(p, static_cast<int>(i), writer) + "#endif\n";
  }
  const std::string tree_tick = writer.tick();
  out += decls + writer.declarations() + "\n";

  Code tick;
  std::string resets = "err = 0;";
  for (std::size_t x = 0; x < set.actions.size(); ++x)
    resets += " ex_" + num(static_cast<long long>(x)) + " = 0;";
  for (std::size_t n = 0; n < tree.nodes.size(); ++n) {
    if (s.observed_node[n]) resets += " r_" + num(static_cast<long long>(n)) + " = IDLE;";
  }
  out += "inline environment() {\n" + environment(spec, s, held) + "}\n";
  out += "inline statuses() {\n" + policy_code + "}\n\n";
  out += "active proctype mission() {\n  do\n  :: atomic {\n";
  out += "    environment();\n    statuses();\n    " + resets + "\n" + tree_tick;
  out += writer.finish_tick();
  out += "    tk = (tk < " + num(s.tick_cap) + " -> tk + 1 : tk);\n";
  out += std::string("    last = (err || ") + (spec.repeat ? "0" : "r_0 == SUCC || r_0 == FAIL") +
         ");\n";
  out += monitors;
  out += "    if :: last -> goto done :: else -> skip fi\n  }\n  od;\ndone: skip\n}\n";
  model.text = std::move(out);
  result.value = std::move(model);
  return result;
}

}  // namespace pdbt::mc

#include "pdbt/logic/expr.hpp"

#include <cassert>

namespace pdbt::logic {

struct Expr::Node {
  Op op;
  int atom;
  ExprList children;
};

namespace {
const ExprList kNoChildren;
}

Expr::Expr() : Expr(constant(true)) {}
Expr::Expr(std::shared_ptr<const Node> node) : node_(std::move(node)) {}

Expr Expr::constant(bool value) {
  // Shared constants: formulas are full of them after desugaring.
  static const Expr kTrue(std::make_shared<const Node>(Node{Op::True, -1, {}}));
  static const Expr kFalse(std::make_shared<const Node>(Node{Op::False, -1, {}}));
  return value ? kTrue : kFalse;
}

Expr Expr::atom(int index) {
  return Expr(std::make_shared<const Node>(Node{Op::Atom, index, {}}));
}

Expr Expr::negation(Expr child) {
  return Expr(std::make_shared<const Node>(Node{Op::Not, -1, {std::move(child)}}));
}

Expr Expr::conjunction(ExprList children) {
  if (children.empty()) return constant(true);
  if (children.size() == 1) return children.front();
  return Expr(std::make_shared<const Node>(Node{Op::And, -1, std::move(children)}));
}

Expr Expr::disjunction(ExprList children) {
  if (children.empty()) return constant(false);
  if (children.size() == 1) return children.front();
  return Expr(std::make_shared<const Node>(Node{Op::Or, -1, std::move(children)}));
}

Expr Expr::implication(Expr lhs, Expr rhs) {
  return Expr(
      std::make_shared<const Node>(Node{Op::Implies, -1, {std::move(lhs), std::move(rhs)}}));
}

Expr Expr::equivalence(Expr lhs, Expr rhs) {
  return Expr(std::make_shared<const Node>(Node{Op::Iff, -1, {std::move(lhs), std::move(rhs)}}));
}

Op Expr::op() const {
  return node_->op;
}
int Expr::atom_index() const {
  return node_->atom;
}
const ExprList& Expr::children() const {
  return node_ ? node_->children : kNoChildren;
}

bool Expr::evaluate(const std::vector<bool>& values) const {
  const auto& kids = node_->children;
  switch (node_->op) {
    case Op::True:
      return true;
    case Op::False:
      return false;
    case Op::Atom:
      assert(node_->atom >= 0 && static_cast<std::size_t>(node_->atom) < values.size());
      return values[static_cast<std::size_t>(node_->atom)];
    case Op::Not:
      return !kids[0].evaluate(values);
    case Op::And:
      for (const auto& k : kids) {
        if (!k.evaluate(values)) return false;
      }
      return true;
    case Op::Or:
      for (const auto& k : kids) {
        if (k.evaluate(values)) return true;
      }
      return false;
    case Op::Implies:
      return !kids[0].evaluate(values) || kids[1].evaluate(values);
    case Op::Iff:
      return kids[0].evaluate(values) == kids[1].evaluate(values);
  }
  return false;
}

void Expr::collect_atoms(std::vector<int>& out) const {
  if (node_->op == Op::Atom) out.push_back(node_->atom);
  for (const auto& k : node_->children) k.collect_atoms(out);
}

namespace {
// Binding strength for printing with the fewest parentheses: higher binds tighter.
int strength(Op op) {
  switch (op) {
    case Op::Iff:
      return 1;
    case Op::Implies:
      return 2;
    case Op::Or:
      return 3;
    case Op::And:
      return 4;
    case Op::Not:
      return 5;
    default:
      return 6;
  }
}

void print(const Expr& e, const std::vector<std::string>& names, std::string& out);

void print_child(const Expr& child, int parent_strength, bool parens_on_equal,
                 const std::vector<std::string>& names, std::string& out) {
  int s = strength(child.op());
  bool parens = s < parent_strength || (s == parent_strength && parens_on_equal);
  if (parens) out += "(";
  print(child, names, out);
  if (parens) out += ")";
}

void print(const Expr& e, const std::vector<std::string>& names, std::string& out) {
  const auto& kids = e.children();
  switch (e.op()) {
    case Op::True:
      out += "true";
      return;
    case Op::False:
      out += "false";
      return;
    case Op::Atom: {
      auto i = static_cast<std::size_t>(e.atom_index());
      out += i < names.size() ? names[i] : "#" + std::to_string(i);
      return;
    }
    case Op::Not:
      out += "!";
      print_child(kids[0], strength(Op::Not), false, names, out);
      return;
    case Op::And:
    case Op::Or: {
      const char* sep = e.op() == Op::And ? " & " : " | ";
      for (std::size_t i = 0; i < kids.size(); ++i) {
        if (i) out += sep;
        print_child(kids[i], strength(e.op()), false, names, out);
      }
      return;
    }
    case Op::Implies:  // right-associative: parenthesise a left operand that is itself an arrow
      print_child(kids[0], strength(Op::Implies), true, names, out);
      out += " -> ";
      print_child(kids[1], strength(Op::Implies), false, names, out);
      return;
    case Op::Iff:
      print_child(kids[0], strength(Op::Iff), false, names, out);
      out += " <-> ";
      print_child(kids[1], strength(Op::Iff), true, names, out);
      return;
  }
}
}  // namespace

std::string Expr::to_string(const std::vector<std::string>& atom_names) const {
  std::string out;
  print(*this, atom_names, out);
  return out;
}

}  // namespace pdbt::logic

#include "policy_key.hpp"

#include <algorithm>
#include <tuple>
#include <unordered_map>

namespace pdbt::policy::detail {

namespace {
// & and | are commutative and idempotent: their operands are sorted and deduplicated.
std::string condition_key(const logic::Expr& e) {
  using logic::Op;
  const auto& kids = e.children();
  switch (e.op()) {
    case Op::True:
      return "T";
    case Op::False:
      return "F";
    case Op::Atom:
      return "a" + std::to_string(e.atom_index());
    case Op::Not:
      return "!(" + condition_key(kids[0]) + ")";
    case Op::And:
    case Op::Or: {
      std::vector<std::string> parts;
      for (const auto& k : kids) parts.push_back(condition_key(k));
      std::sort(parts.begin(), parts.end());
      parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
      std::string out = e.op() == Op::And ? "&(" : "|(";
      for (const auto& part : parts) out += part + ",";
      return out + ")";
    }
    case Op::Implies:
      return ">(" + condition_key(kids[0]) + "," + condition_key(kids[1]) + ")";
    case Op::Iff:
      return "=(" + condition_key(kids[0]) + "," + condition_key(kids[1]) + ")";
  }
  return "?";
}
}  // namespace

std::string policy_key(const logic::Policy& policy) {
  std::vector<std::tuple<int, int, bool>> head;
  for (const auto& l : policy.head)
    head.emplace_back(static_cast<int>(l.modality), l.action, l.positive);
  std::sort(head.begin(), head.end());
  head.erase(std::unique(head.begin(), head.end()), head.end());
  std::string key = std::to_string(policy.level) + ":";
  for (auto [modality, action, positive] : head) {
    key += std::to_string(modality) + (positive ? "+" : "-") + std::to_string(action) + ",";
  }
  return key + ":" + condition_key(policy.condition);
}

std::vector<int> first_of_kind(const logic::PolicySet& set) {
  std::unordered_map<std::string, int> first;
  std::vector<int> out;
  out.reserve(set.policies.size());
  for (std::size_t p = 0; p < set.policies.size(); ++p) {
    out.push_back(first.emplace(policy_key(set.policies[p]), static_cast<int>(p)).first->second);
  }
  return out;
}

}  // namespace pdbt::policy::detail

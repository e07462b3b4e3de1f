#include "pdbt/bt/trace_text.hpp"

#include <algorithm>
#include <sstream>

#include "pdbt/logic/diagnostic.hpp"

namespace pdbt::bt {
namespace {

// The atoms that changed from one tick to the next: "+Boobytrap -Weapon".
std::string changes(const std::vector<std::string>& before, const std::vector<std::string>& now) {
  std::string out;
  auto has = [](const std::vector<std::string>& v, const std::string& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  };
  for (const auto& x : now) {
    if (!has(before, x)) out += " +" + x;
  }
  for (const auto& x : before) {
    if (!has(now, x)) out += " -" + x;
  }
  return out.empty() ? " (unchanged)" : out;
}

void tick_text(std::ostringstream& out, const TraceTick& t) {
  if (!t.fired.empty()) {
    out << "      fired:";
    for (const auto& p : t.fired) out << " " << p;
    out << "\n";
  }
  out << "      statuses:";
  for (const auto& [action, status] : t.statuses) out << " " << action << "=" << status;
  out << "\n";
  for (const auto& n : t.nodes) {
    if (n.path.find('/') == std::string::npos && n.id != 0) continue;
    out << "      " << to_string(n.status) << "  " << logic::printable(n.path) << "\n";
  }
  for (const auto& a : t.executed) {
    out << "      executed " << a.action << " by " << logic::printable(a.path) << "\n";
  }
  for (const auto& a : t.gated) {
    out << "      gated    " << a.action << " (" << a.status << ") at " << logic::printable(a.path)
        << "\n";
  }
  for (const auto& [name, value] : t.variables) {
    out << "      " << logic::printable(name) << " = " << logic::printable(value) << "\n";
  }
  if (!t.error.empty()) out << "      error: " << logic::printable(t.error) << "\n";
}

}  // namespace

std::string trace_text(const Trace& trace) {
  std::ostringstream out;
  std::vector<std::string> facts, orders;
  for (const auto& t : trace.ticks) {
    out << "    tick " << t.tick << ": root " << to_string(t.root);
    if (!t.root_ticks.empty()) {  // tickOnce ticked the root again after a wake-up
      out << " (root ticks:";
      for (Status s : t.root_ticks) out << " " << to_string(s);
      out << ")";
    }
    out << "\n";
    out << "      facts:" << changes(facts, t.facts) << "   orders:" << changes(orders, t.orders)
        << "\n";
    facts = t.facts;
    orders = t.orders;
    tick_text(out, t);
  }
  return out.str();
}

}  // namespace pdbt::bt

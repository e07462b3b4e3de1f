// Does a trace belong to a mission? (replay.hpp: check_replay_trace, load_replay_trace)
#include <fstream>
#include <sstream>

#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/input_file.hpp"
#include "pdbt/logic/json_document.hpp"
#include "pdbt/logic/suggest.hpp"
#include "pdbt/sim/diagnostic_codes.hpp"
#include "pdbt/sim/replay.hpp"

namespace pdbt::sim {

namespace {

using bt::Status;

class TraceChecker {
 public:
  TraceChecker(const SimMission& mission, std::vector<ReplayIssue>& out)
      : m_(mission.loaded), properties_(mission.properties), out_(out) {}

  void nodes(const bt::Trace& trace) {
    const auto& tree = m_.tree.nodes;
    if (trace.nodes.size() != tree.size()) {
      issue("/nodes", "the trace's node table has " + std::to_string(trace.nodes.size()) +
                          " nodes, the mission's tree " + std::to_string(tree.size()) +
                          ": the trace is of another tree");
      return;
    }
    for (std::size_t i = 0; i < tree.size(); ++i) {
      if (trace.nodes[i].path == tree[i].path && trace.nodes[i].id == static_cast<int>(i)) continue;
      issue(at("/nodes", i), "node " + std::to_string(i) + " is '" + trace.nodes[i].path +
                                 "' in the trace but '" + tree[i].path + "' in the mission's tree");
      return;
    }
  }

  void property(const bt::Trace& trace) {
    if (!trace.extra.is_object() || !trace.extra.contains("property")) return;
    const auto& p = trace.extra["property"];
    if (!p.is_string()) return issue("/extra/property", "the property must be a string");
    std::vector<std::string> names;
    for (const auto& q : properties_.properties) names.push_back(q.name);
    if (std::find(names.begin(), names.end(), p.get<std::string>()) == names.end()) {
      issue("/extra/property", "the mission has no property '" + p.get<std::string>() + "'" +
                                   suggestion(p.get<std::string>(), names));
    }
  }

  void tick(const bt::TraceTick& t, std::size_t i) {
    std::string base = at("/ticks", i);
    if (t.tick != static_cast<int>(i) + 1) {
      issue(base + "/tick", "tick " + std::to_string(t.tick) + " where tick " +
                                std::to_string(i + 1) + " was expected (ticks count 1, 2, ...)");
    }
    atoms(t.facts, base + "/facts", false);
    atoms(t.orders, base + "/orders", true);
    for (std::size_t k = 0; k < t.nodes.size(); ++k) node_id(t.nodes[k].id, at(base + "/nodes", k));
    for (std::size_t k = 0; k < t.variables.size(); ++k) {
      if (!m_.mission.find_variable(t.variables[k].first)) {
        issue(base + "/variables/" + logic::json_pointer_escape(t.variables[k].first),
              "the mission has no variable '" + t.variables[k].first + "'");
      }
    }
    oracle(t, base);
  }

 private:
  static std::string at(const std::string& pointer, std::size_t i) {
    return pointer + "/" + std::to_string(i);
  }
  static std::string suggestion(const std::string& name, const std::vector<std::string>& names) {
    std::string s = logic::closest_name(name, names);
    return s.empty() ? "" : " (did you mean '" + s + "'?)";
  }
  void issue(std::string pointer, std::string message) {
    out_.push_back({std::move(pointer), std::move(message)});
  }
  // Compared in the type nlohmann holds, so that an id of 2^40 is not read as a small one.
  bool node_id(const nlohmann::json& id, const std::string& pointer) {
    std::uint64_t size = m_.tree.nodes.size();
    bool known = id.is_number_unsigned()
                     ? id.get<std::uint64_t>() < size
                     : id.get<std::int64_t>() >= 0 &&
                           static_cast<std::uint64_t>(id.get<std::int64_t>()) < size;
    if (!known) issue(pointer + "/id", "no node has id " + id.dump());
    return known;
  }
  void atoms(const std::vector<std::string>& names, const std::string& pointer, bool orders) {
    std::vector<std::string> all;
    for (const auto& a : m_.policies.atoms) all.push_back(a.name);
    for (std::size_t k = 0; k < names.size(); ++k) {
      auto a = m_.policies.find_atom(names[k]);
      if (!a) {
        issue(at(pointer, k), "'" + names[k] + "' is not an atom of the mission's policy set" +
                                  suggestion(names[k], all));
      } else if ((m_.dynamics[static_cast<std::size_t>(*a)] == bt::Dynamics::Operator) != orders) {
        issue(at(pointer, k), "'" + names[k] + "' belongs under \"" +
                                  (orders ? "facts" : "orders") + "\" (its dynamics is " +
                                  bt::to_string(m_.dynamics[static_cast<std::size_t>(*a)]) + ")");
      }
    }
  }
  // The model checker's oracle answers (extra.oracle): known nodes, outcomes within bindings.
  void oracle(const bt::TraceTick& t, const std::string& base) {
    if (!t.extra.is_object() || !t.extra.contains("oracle")) return;
    const auto& answers = t.extra["oracle"];
    if (!answers.is_array()) return issue(base + "/extra/oracle", "the oracle must be an array");
    for (std::size_t k = 0; k < answers.size(); ++k) {
      std::string p = at(base + "/extra/oracle", k);
      const auto& a = answers[k];
      if (!a.is_object() || !a.contains("id") || !a["id"].is_number_integer()) {
        issue(p, "an oracle answer needs an integer \"id\"");
        continue;
      }
      if (!node_id(a["id"], p)) continue;
      if (a.contains("gate")) {
        if (a["gate"] != "open" && a["gate"] != "closed") issue(p + "/gate", "open or closed");
        continue;
      }
      std::string text = a.contains("outcome") && a["outcome"].is_string()
                             ? a["outcome"].get<std::string>()
                             : std::string();
      Status s = bt::parse_status(text).value_or(Status::Idle);
      const bt::Node& n = m_.tree.nodes[a["id"].get<std::size_t>()];
      if (s == Status::Idle) {
        issue(p + "/outcome", "an oracle answer needs an \"outcome\" (RUNNING, SUCCESS, FAILURE)");
      } else if (!n.is_leaf() || !bt::contains(n.leaf.outcomes, s)) {
        issue(p + "/outcome", std::string("outcome ") + bt::to_string(s) + " of '" + n.path +
                                  "' is not allowed by the mission's binding of " + n.id);
      }
    }
  }

  const bt::LoadedMission& m_;
  const bt::PropertySet& properties_;
  std::vector<ReplayIssue>& out_;
};

}  // namespace

std::vector<ReplayIssue> check_replay_trace(const SimMission& mission, const bt::Trace& trace) {
  std::vector<ReplayIssue> out;
  TraceChecker checker(mission, out);
  checker.nodes(trace);
  checker.property(trace);
  for (std::size_t i = 0; i < trace.ticks.size(); ++i) checker.tick(trace.ticks[i], i);
  if (trace.ticks.empty()) out.push_back({"/ticks", "the trace has no tick"});
  return out;
}

logic::Result<bt::Trace> load_replay_trace(const SimMission& mission, const std::string& path) {
  logic::Result<bt::Trace> out;
  auto text = logic::read_input_file(path, out.diagnostics);
  if (!text) return out;
  auto trace = bt::read_trace(*text, path);
  out.diagnostics = std::move(trace.diagnostics);
  if (!trace.ok()) return out;
  auto issues = check_replay_trace(mission, *trace.value);
  if (issues.empty()) {
    out.value = std::move(trace.value);
    return out;
  }
  logic::JsonDocument document(*text, path);
  for (const auto& i : issues) {
    out.diagnostics.push_back(
        {logic::Severity::Error, document.locate(i.pointer), i.message, "", codes::kTraceMismatch});
  }
  return out;
}

}  // namespace pdbt::sim

// The trace format: writer, reader, and the recorder that names executor results.
#include "pdbt/bt/trace.hpp"

#include <climits>

#include "pdbt/bt/diagnostic_codes.hpp"
#include "pdbt/bt/trace_stream.hpp"
#include "pdbt/logic/input_file.hpp"
#include "pdbt/logic/json_document.hpp"

namespace pdbt::bt {
namespace {

using nlohmann::json;

json pairs_object(const std::vector<std::pair<std::string, std::string>>& pairs) {
  json out = json::object();
  for (const auto& [k, v] : pairs) out[k] = v;
  return out;
}

json actions_json(const std::vector<TraceAction>& actions, bool with_status) {
  json out = json::array();
  for (const auto& a : actions) {
    json j = {{"action", a.action}, {"id", a.id}, {"path", a.path}};
    if (with_status) j["status"] = a.status;
    out.push_back(j);
  }
  return out;
}

}  // namespace

json to_json(const TraceTick& t) {
  json nodes = json::array();
  for (const auto& n : t.nodes)
    nodes.push_back({{"id", n.id}, {"path", n.path}, {"status", to_string(n.status)}});
  json halted = json::array();
  for (const auto& h : t.halted) halted.push_back({{"id", h.id}, {"path", h.path}});
  json conflicts = json::array();
  for (const auto& [p, q] : t.conflicts) conflicts.push_back(json::array({p, q}));
  json out = {{"tick", t.tick}};
  if (t.time) out["time"] = *t.time;
  out["facts"] = t.facts;
  out["orders"] = t.orders;
  out["fired"] = t.fired;
  out["statuses"] = pairs_object(t.statuses);
  out["conflicts"] = conflicts;
  out["root"] = to_string(t.root);
  if (!t.root_ticks.empty()) {
    json inner = json::array();
    for (Status s : t.root_ticks) inner.push_back(to_string(s));
    out["root_ticks"] = inner;
  }
  out["nodes"] = nodes;
  out["executed"] = actions_json(t.executed, false);
  out["gated"] = actions_json(t.gated, true);
  out["halted"] = halted;
  out["variables"] = pairs_object(t.variables);
  if (!t.error.empty()) out["error"] = t.error;
  if (!t.extra.is_null()) out["extra"] = t.extra;
  return out;
}

namespace {

// Node ids index the node table; -1 (absent) means none. Anything else is an error, so that an
// id of 2^40 is never read as a small one.
constexpr std::int64_t kMaxNodeId = INT_MAX;

struct Reader {
  logic::JsonContext& context;

  bool fail(const char* code, const std::string& pointer, const std::string& message) {
    context.error(code, pointer, message);
    return false;
  }
  logic::JsonValue at(const json& j, const std::string& p) const {
    return logic::JsonValue(j, p, context);
  }
  int node_id(const json& j, const std::string& p) const {
    return static_cast<int>(at(j, p).integer_or("id", -1, -1, kMaxNodeId));
  }
  bool strings(const json* j, const std::string& p, std::vector<std::string>& out) {
    if (!j) return true;
    if (!j->is_array()) return fail(codes::kTraceShape, p, "expected an array of strings");
    for (const auto& s : *j) {
      if (!s.is_string()) return fail(codes::kTraceShape, p, "expected an array of strings");
      out.push_back(s);
    }
    return true;
  }
  bool pairs(const json* j, const std::string& p,
             std::vector<std::pair<std::string, std::string>>& out) {
    if (!j) return true;
    if (!j->is_object()) return fail(codes::kTraceShape, p, "expected an object of strings");
    for (const auto& [k, v] : j->items())
      out.emplace_back(k, v.is_string() ? v.get<std::string>() : v.dump());
    return true;
  }
  bool actions(const json* j, const std::string& p, std::vector<TraceAction>& out) {
    if (!j) return true;
    if (!j->is_array()) return fail(codes::kTraceShape, p, "expected an array");
    for (std::size_t i = 0; i < j->size(); ++i) {
      const json& a = (*j)[i];
      std::string ap = p + "/" + std::to_string(i);
      if (!a.is_object() || !a.contains("action") || !a["action"].is_string())
        return fail(codes::kTraceShape, ap, "an action entry needs \"action\"");
      auto v = at(a, ap);
      out.push_back(
          {a["action"], node_id(a, ap), v.string_or("path", ""), v.string_or("status", "")});
    }
    return true;
  }
  static const json* find(const json& j, const char* key) {
    auto it = j.find(key);
    return it == j.end() || it->is_null() ? nullptr : &*it;
  }
  bool lists(const json& j, const std::string& p, TraceTick& t) {
    return strings(find(j, "facts"), p + "/facts", t.facts) &&
           strings(find(j, "orders"), p + "/orders", t.orders) &&
           strings(find(j, "fired"), p + "/fired", t.fired) &&
           pairs(find(j, "statuses"), p + "/statuses", t.statuses) &&
           pairs(find(j, "variables"), p + "/variables", t.variables) &&
           actions(find(j, "executed"), p + "/executed", t.executed) &&
           actions(find(j, "gated"), p + "/gated", t.gated);
  }
  bool nodes(const json& j, const std::string& p, TraceTick& t) {
    auto v = at(j, p);
    if (auto list = v.member("nodes")) {
      for (const auto& n : list->elements()) {
        auto s = n.json().is_object() && n.json().value("status", json()).is_string()
                     ? parse_status(n.json()["status"].get<std::string>())
                     : std::nullopt;
        if (!s)
          return fail(codes::kTraceShape, n.pointer(),
                      "a node entry needs \"id\" and a \"status\"");
        t.nodes.push_back({node_id(n.json(), n.pointer()), n.string_or("path", ""), *s});
      }
    }
    if (auto list = v.member("halted")) {
      for (const auto& h : list->elements()) {
        if (h.json().is_object())
          t.halted.push_back({node_id(h.json(), h.pointer()), h.string_or("path", "")});
      }
    }
    return true;
  }
  bool root_ticks(const json& j, const std::string& p, TraceTick& t) {
    if (!j.is_array()) return fail(codes::kTraceShape, p, "\"root_ticks\" lists statuses");
    for (std::size_t i = 0; i < j.size(); ++i) {
      auto s = j[i].is_string() ? parse_status(j[i].get<std::string>()) : std::nullopt;
      if (!s) return fail(codes::kTraceShape, p + "/" + std::to_string(i), "unknown status");
      t.root_ticks.push_back(*s);
    }
    return true;
  }
  bool tick(const json& j, const std::string& p, TraceTick& t) {
    if (!j.is_object() || !j.contains("tick") || !j["tick"].is_number_integer())
      return fail(codes::kTraceShape, p, "a tick needs an integer \"tick\"");
    auto v = at(j, p);
    t.tick = static_cast<int>(v.integer_or("tick", 1, INT_MIN, INT_MAX));
    if (j.contains("time") && j["time"].is_number()) t.time = j["time"].get<double>();
    auto status = parse_status(v.string_or("root", "IDLE"));
    if (!status) return fail(codes::kTraceShape, p + "/root", "unknown status");
    t.root = *status;
    if (j.contains("root_ticks") && !root_ticks(j["root_ticks"], p + "/root_ticks", t))
      return false;
    if (!lists(j, p, t) || !nodes(j, p, t)) return false;
    if (auto conflicts = v.member("conflicts")) {
      for (const auto& c : conflicts->elements()) {
        const json& pair = c.json();
        if (pair.is_array() && pair.size() == 2 && pair[0].is_string() && pair[1].is_string())
          t.conflicts.emplace_back(pair[0], pair[1]);
      }
    }
    t.error = v.string_or("error", "");
    if (j.contains("extra")) t.extra = j["extra"];
    return !logic::has_errors(context.diagnostics);
  }
};

}  // namespace

json to_json(const Trace& trace) {
  json nodes = json::array();
  for (std::size_t i = 0; i < trace.nodes.size(); ++i) {
    json n = {{"id", trace.nodes[i].id}, {"path", trace.nodes[i].path}};
    if (i < trace.node_ids.size()) n["node"] = trace.node_ids[i];
    nodes.push_back(n);
  }
  json ticks = json::array();
  for (const auto& t : trace.ticks) ticks.push_back(to_json(t));
  json out = {{"format", "pdbt-trace"},   {"version", 1},   {"source", trace.source},
              {"mission", trace.mission}, {"nodes", nodes}, {"ticks", ticks}};
  out["result"] = {{"root", trace.ticks.empty() ? "IDLE" : to_string(trace.ticks.back().root)},
                   {"ticks", trace.ticks.size()}};
  if (!trace.extra.is_null()) out["extra"] = trace.extra;
  return out;
}

namespace {

bool read_header(Reader& r, const logic::JsonValue& root, Trace& t) {
  const json& j = root.json();
  if (!j.is_object() || !j.contains("format") || j["format"] != "pdbt-trace")
    return r.fail(codes::kTraceFormat, "",
                  "not a pdbt trace (expected \"format\": \"pdbt-trace\")");
  if (!j.contains("version") || j["version"] != 1)
    return r.fail(codes::kTraceFormat, "/version", "unsupported trace version");
  t.source = root.string_or("source", "");
  t.mission = root.string_or("mission", "");
  if (auto nodes = root.member("nodes")) {
    for (const auto& n : nodes->elements()) {
      if (!n.json().is_object()) continue;
      t.nodes.push_back({r.node_id(n.json(), n.pointer()), n.string_or("path", "")});
      t.node_ids.push_back(n.string_or("node", ""));
    }
  }
  return !logic::has_errors(r.context.diagnostics);
}

}  // namespace

logic::Result<Trace> read_trace(std::string_view text, const std::string& file) {
  logic::Result<Trace> result;
  logic::JsonDocument document{std::string(text), file};
  if (!document.ok()) {
    result.diagnostics.push_back(document.error());
    return result;
  }
  logic::JsonContext context{&document, {}};
  Reader r{context};
  auto root = logic::JsonValue::root_of(context);
  Trace t;
  if (read_header(r, root, t)) {
    if (auto ticks = root.member("ticks")) {
      for (const auto& tick_value : ticks->elements()) {
        TraceTick tick;
        if (!r.tick(tick_value.json(), tick_value.pointer(), tick)) break;
        t.ticks.push_back(std::move(tick));
      }
    }
    if (root.has("extra")) t.extra = root.json()["extra"];
  }
  result.diagnostics = std::move(context.diagnostics);
  if (!logic::has_errors(result.diagnostics)) result.value = std::move(t);
  return result;
}

logic::Result<Trace> read_trace_file(const std::string& path) {
  logic::Result<Trace> result;
  auto text = logic::read_input_file(path, result.diagnostics);
  if (!text) return result;
  return read_trace(*text, path);
}

TraceRecorder::TraceRecorder(const LoadedMission& mission, std::string source)
    : mission_(&mission) {
  trace_.source = std::move(source);
  trace_.mission = mission.mission.file;
  for (std::size_t i = 0; i < mission.tree.nodes.size(); ++i) {
    trace_.nodes.push_back({static_cast<int>(i), mission.tree.nodes[i].path});
    trace_.node_ids.push_back(mission.tree.nodes[i].id);
  }
}

TraceTick& TraceRecorder::record(int tick, const logic::Valuation& facts,
                                 const logic::Evaluation& evaluation, const TickResult& result,
                                 const TreeState& after) {
  const LoadedMission& m = *mission_;
  const auto& policies = m.policies;
  const Tree& tree = m.tree;
  TraceTick t;
  t.tick = tick;
  for (std::size_t a = 0; a < policies.atoms.size() && a < facts.size(); ++a) {
    if (!facts[a]) continue;
    bool order = a < m.dynamics.size() && m.dynamics[a] == Dynamics::Operator;
    (order ? t.orders : t.facts).push_back(policies.atoms[a].name);
  }
  for (std::size_t p = 0; p < evaluation.fired.size(); ++p) {
    if (evaluation.fired[p]) t.fired.push_back(policies.policies[p].name);
  }
  for (std::size_t a = 0; a < evaluation.status.size(); ++a)
    t.statuses.emplace_back(policies.actions[a].name, logic::to_string(evaluation.status[a]));
  for (const auto& [p, q] : evaluation.unresolved)
    t.conflicts.emplace_back(policies.policies[static_cast<std::size_t>(p)].name,
                             policies.policies[static_cast<std::size_t>(q)].name);
  t.root = result.root;
  if (result.root_ticks.size() > 1) t.root_ticks = result.root_ticks;
  auto path = [&](int id) { return tree.nodes[static_cast<std::size_t>(id)].path; };
  for (const auto& e : result.events) t.nodes.push_back({e.node, path(e.node), e.status});
  auto action_of = [&](int id) {
    int a = tree.nodes[static_cast<std::size_t>(id)].leaf.performs;
    return a >= 0 ? policies.actions[static_cast<std::size_t>(a)].name : std::string();
  };
  for (int id : result.executed) t.executed.push_back({action_of(id), id, path(id), ""});
  for (int id : result.gated) {
    int a = tree.nodes[static_cast<std::size_t>(id)].leaf.performs;
    std::string status = a >= 0 && static_cast<std::size_t>(a) < evaluation.status.size()
                             ? logic::to_string(evaluation.status[static_cast<std::size_t>(a)])
                             : "";
    t.gated.push_back({action_of(id), id, path(id), status});
  }
  for (int id : result.halted) t.halted.push_back({id, path(id)});
  const std::size_t base = static_cast<std::size_t>(tree.status_words + tree.memory_words);
  for (std::size_t i = 0; i < m.mission.variables.size(); ++i) {
    const auto& v = m.mission.variables[i];
    std::int32_t value = after.words[base + i];
    t.variables.emplace_back(
        v.name, !v.values.empty() && value >= 0 && static_cast<std::size_t>(value) < v.values.size()
                    ? v.values[static_cast<std::size_t>(value)]
                    : std::to_string(value));
  }
  t.error = result.error;
  trace_.ticks.push_back(std::move(t));
  return trace_.ticks.back();
}

}  // namespace pdbt::bt

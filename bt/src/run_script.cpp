// Scripted runs: the script loader and the run loop (facts -> policies -> gated tick -> trace).
#include "pdbt/bt/run_script.hpp"

#include <algorithm>
#include <climits>

#include "pdbt/bt/diagnostic_codes.hpp"
#include "pdbt/logic/input_file.hpp"
#include "pdbt/logic/json_document.hpp"
#include "pdbt/logic/memory_cap.hpp"
#include "pdbt/logic/suggest.hpp"

namespace pdbt::bt {

struct RunScript {
  struct Outcome {
    int node;
    Status status;
    int specificity;  // 3 path, 2 name, 1 ID
  };
  struct Change {
    int tick = 1;
    std::vector<std::pair<int, bool>> facts;
    std::vector<Outcome> outcomes;
    std::vector<std::pair<int, bool>> gates;
  };
  std::vector<Change> changes;  // by tick
  std::optional<Status> default_outcome;
  int max_ticks = 1000;
};

namespace {

using nlohmann::json;

struct ScriptReader {
  logic::JsonContext& context;
  const LoadedMission& m;

  void error(const std::string& p, std::string message, std::string suggestion = {}) {
    context.error(codes::kScriptShape, p, std::move(message), std::move(suggestion));
  }
  // A key that names nothing the script can set (an atom, a leaf, a field).
  void key_error(const std::string& p, std::string message, std::string suggestion = {}) {
    context.error(codes::kScriptUnknownName, p, std::move(message), std::move(suggestion), true);
  }

  void facts(const json& j, const std::string& p, RunScript::Change& c) {
    if (!j.is_object()) return error(p, "expected an object of atom: true/false");
    for (const auto& [name, v] : j.items()) {
      std::string kp = p + "/" + logic::json_pointer_escape(name);
      auto atom = m.policies.find_atom(name);
      if (!atom) {
        key_error(kp, "unknown atom '" + name + "'",
                  logic::closest_name(name, m.policies.atom_names()));
        continue;
      }
      if (!v.is_boolean()) {
        error(kp, "expected true or false");
        continue;
      }
      c.facts.emplace_back(*atom, v.get<bool>());
    }
  }

  // Nodes a key names, with its specificity: a path, a name attribute, or an ID.
  std::vector<int> nodes_named(const std::string& key, int& specificity) {
    const Tree& t = m.tree;
    std::vector<int> found;
    if (auto id = t.find_path(key)) {
      specificity = 3;
      return {*id};
    }
    for (int pass = 2; pass >= 1 && found.empty(); --pass) {
      for (std::size_t i = 0; i < t.nodes.size(); ++i) {
        const Node& n = t.nodes[i];
        if ((pass == 2 ? n.name : n.id) == key && n.child_count == 0)
          found.push_back(static_cast<int>(i));
      }
      specificity = pass;
    }
    return found;
  }

  std::vector<std::string> leaf_labels() const {
    std::vector<std::string> labels;
    for (const auto& n : m.tree.nodes) {
      if (n.child_count != 0) continue;
      if (!n.name.empty()) labels.push_back(n.name);
      labels.push_back(n.id);
    }
    return labels;
  }

  void outcomes(const json& j, const std::string& p, RunScript::Change& c) {
    if (!j.is_object()) return error(p, "expected an object of node: status");
    for (const auto& [key, v] : j.items()) {
      std::string kp = p + "/" + logic::json_pointer_escape(key);
      int specificity = 0;
      auto nodes = nodes_named(key, specificity);
      if (nodes.empty()) {
        key_error(kp, "no leaf is named '" + key + "' (by path, name or ID)",
                  logic::closest_name(key, leaf_labels()));
        continue;
      }
      auto s = v.is_string() ? parse_status(v.get<std::string>()) : std::nullopt;
      if (!s || *s == Status::Idle || *s == Status::Skipped) {
        error(kp, "an outcome is RUNNING, SUCCESS or FAILURE");
        continue;
      }
      for (int n : nodes) {
        const Node& node = m.tree.nodes[static_cast<std::size_t>(n)];
        if (node.leaf.reads >= 0) {
          error(kp, "'" + key + "' reads a fact: set the fact instead of its outcome");
          break;
        }
        if (!contains(node.leaf.outcomes, *s)) {
          error(kp, node.path + " cannot return " + to_string(*s) + " (its binding's outcomes)");
          break;
        }
        c.outcomes.push_back({n, *s, specificity});
      }
    }
  }

  void gates(const json& j, const std::string& p, RunScript::Change& c) {
    if (!j.is_object()) return error(p, "expected an object of node: true/false");
    for (const auto& [key, v] : j.items()) {
      std::string kp = p + "/" + logic::json_pointer_escape(key);
      bool found = false;
      for (std::size_t i = 0; i < m.tree.nodes.size(); ++i) {
        const Node& n = m.tree.nodes[i];
        if (is_nav2_gated(n.kind) && (n.path == key || n.name == key || n.id == key) &&
            v.is_boolean()) {
          c.gates.emplace_back(static_cast<int>(i), v.get<bool>());
          found = true;
        }
      }
      if (!found)
        key_error(
            kp, "no Nav2 gated decorator is named '" + key + "' (or the value is not true/false)");
    }
  }

  void run(const json& j, RunScript& script) {
    if (!j.is_object()) return error("", "a run script is a JSON object");
    if (j.contains("default_outcome")) {
      auto s = j["default_outcome"].is_string()
                   ? parse_status(j["default_outcome"].get<std::string>())
                   : std::nullopt;
      if (!s || *s == Status::Idle || *s == Status::Skipped)
        error("/default_outcome", "expected RUNNING, SUCCESS or FAILURE");
      else
        script.default_outcome = *s;
    }
    if (j.contains("max_ticks")) {
      if (!j["max_ticks"].is_number_integer() || j["max_ticks"].get<long long>() < 1 ||
          j["max_ticks"].get<long long>() > 10000000)
        error("/max_ticks", "expected a positive integer");
      else
        script.max_ticks = j["max_ticks"];
    }
    const json ticks = j.value("ticks", json::array());
    if (!ticks.is_array()) return error("/ticks", "\"ticks\" must be an array");
    int last = 0;
    for (std::size_t i = 0; i < ticks.size(); ++i) {
      std::string p = "/ticks/" + std::to_string(i);
      const json& t = ticks[i];
      RunScript::Change c;
      if (!t.is_object() || !t.contains("tick") || !t["tick"].is_number_integer() ||
          t["tick"].get<long long>() < 1) {
        error(p, "each entry needs \"tick\": N (N >= 1)");
        continue;
      }
      auto tick = logic::JsonValue(t["tick"], p + "/tick", context).as_integer(1, INT_MAX);
      if (!tick) continue;
      c.tick = static_cast<int>(*tick);
      if (c.tick <= last) error(p + "/tick", "ticks must increase");
      last = c.tick;
      for (const auto& [key, v] : t.items()) {
        std::string kp = p + "/" + logic::json_pointer_escape(key);
        if (key == "facts" || key == "orders")
          facts(v, kp, c);
        else if (key == "outcomes")
          outcomes(v, kp, c);
        else if (key == "gates")
          gates(v, kp, c);
        else if (key != "tick" && key != "comment")
          key_error(kp, "unknown field '" + key + "'",
                    logic::closest_name(
                        key, {"tick", "facts", "orders", "outcomes", "gates", "comment"}));
      }
      script.changes.push_back(std::move(c));
    }
  }
};

class ScriptOracle final : public Oracle {
 public:
  std::vector<Status> outcome;  // per node, Idle: not set
  std::vector<int> gate;        // per node, -1: not set
  std::optional<Status> fallback;
  const Tree* tree = nullptr;

  Status leaf_outcome(int node, StatusMask allowed) override {
    Status s = outcome[static_cast<std::size_t>(node)];
    if (s != Status::Idle && contains(allowed, s)) return s;
    if (fallback && contains(allowed, *fallback)) return *fallback;
    for (Status c : {Status::Success, Status::Running, Status::Failure}) {
      if (contains(allowed, c)) return c;
    }
    return Status::Failure;
  }
  bool gate_open(int node) override { return gate[static_cast<std::size_t>(node)] != 0; }
};

}  // namespace

void close_under_axioms(const logic::PolicySet& policies, logic::Valuation& facts) {
  bool changed = true;
  while (changed) {
    changed = false;
    for (const auto& axiom : policies.axioms) {
      const auto& f = axiom.formula;
      if (f.op() != logic::Op::Implies || f.children().size() != 2) continue;
      const auto& lhs = f.children()[0];
      const auto& rhs = f.children()[1];
      if (lhs.op() != logic::Op::Atom || rhs.op() != logic::Op::Atom) continue;
      auto l = static_cast<std::size_t>(lhs.atom_index());
      auto r = static_cast<std::size_t>(rhs.atom_index());
      if (l < facts.size() && r < facts.size() && facts[l] && !facts[r]) {
        facts[r] = true;
        changed = true;
      }
    }
  }
}

logic::Result<std::shared_ptr<const RunScript>> load_run_script(std::string_view text,
                                                                const std::string& file,
                                                                const LoadedMission& mission) {
  logic::Result<std::shared_ptr<const RunScript>> result;
  logic::JsonDocument document{std::string(text), file};
  if (!document.ok()) {
    result.diagnostics.push_back(document.error());
    return result;
  }
  logic::JsonContext context{&document, {}};
  auto script = std::make_shared<RunScript>();
  ScriptReader{context, mission}.run(document.root(), *script);
  result.diagnostics = std::move(context.diagnostics);
  if (!logic::has_errors(result.diagnostics)) result.value = script;
  return result;
}

logic::Result<std::shared_ptr<const RunScript>> load_run_script_file(const std::string& path,
                                                                     const LoadedMission& mission) {
  logic::Result<std::shared_ptr<const RunScript>> result;
  auto text = logic::read_input_file(path, result.diagnostics);
  if (!text) return result;
  return load_run_script(*text, path, mission);
}

std::string run_mission(const LoadedMission& mission, const RunScript& script, const TickSink& sink,
                        std::uint64_t max_memory_mb) {
  logic::MemoryCap cap(max_memory_mb);
  const Tree& tree = mission.tree;
  const auto& policies = mission.policies;
  logic::Evaluator evaluator(policies);
  Executor executor(tree, static_cast<int>(policies.actions.size()));
  TreeState state = initial_state(tree);
  TraceRecorder recorder(mission, "run");
  ScriptOracle oracle;
  oracle.tree = &tree;
  oracle.outcome.assign(tree.nodes.size(), Status::Idle);
  oracle.gate.assign(tree.nodes.size(), -1);
  oracle.fallback = script.default_outcome;
  std::vector<int> specificity(tree.nodes.size(), 0);
  logic::Valuation facts(policies.atoms.size(), false);
  TickResult result;
  std::size_t next = 0;
  for (int tick = 1; tick <= script.max_ticks; ++tick) {
    if (next < script.changes.size() && script.changes[next].tick == tick) {
      const auto& c = script.changes[next++];
      for (auto [atom, value] : c.facts) facts[static_cast<std::size_t>(atom)] = value;
      std::fill(specificity.begin(), specificity.end(), 0);
      for (const auto& o : c.outcomes) {
        auto n = static_cast<std::size_t>(o.node);
        if (o.specificity >= specificity[n]) {
          oracle.outcome[n] = o.status;
          specificity[n] = o.specificity;
        }
      }
      for (auto [node, open] : c.gates) oracle.gate[static_cast<std::size_t>(node)] = open;
    }
    close_under_axioms(policies, facts);
    logic::Evaluation evaluation = evaluator.evaluate(facts);
    TickInput input{&facts, &evaluation.status, &oracle};
    executor.tick(state, input, result);
    TraceTick recorded = std::move(recorder.record(tick, facts, evaluation, result, state));
    recorder.trace().ticks.clear();
    sink(recorder.trace(), recorded);
    facts = result.next_facts;
    if (!result.ok()) break;
    if (is_completed(result.root)) {
      if (!mission.mission.repeat) break;
      executor.halt_all(state, &oracle);
    }
    if (std::string why = cap.exceeded(); !why.empty() && tick < script.max_ticks)
      return "stopped at tick " + std::to_string(tick) + " " + why.substr(8);
  }
  return "";
}

Trace run_mission(const LoadedMission& mission, const RunScript& script) {
  Trace trace;
  run_mission(mission, script, [&trace](const Trace& header, const TraceTick& tick) {
    if (trace.ticks.empty()) trace = header;
    trace.ticks.push_back(tick);
  });
  return trace;
}

}  // namespace pdbt::bt

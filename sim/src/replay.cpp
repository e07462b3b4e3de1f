// Counterexample replay (replay.hpp): the trace as a scenario over the house world.
#include "pdbt/sim/replay.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "pdbt/sim/diagnostic_codes.hpp"
#include "pdbt/sim/facts.hpp"

namespace pdbt::sim {

namespace {

using bt::Status;
constexpr double kNever_s = 1e18;
constexpr double kAhead_m = 0.5;  // where a trace object appears, in front of the robot
constexpr int kSparePerKind = 8;  // extra objects per kind, for ones picked up and seen again
constexpr std::size_t kMaxEvents = 1000;

// The objects a tick's facts call for: one per most specific true class, with its true
// attributes. Door and Door.opened are the doors' (the world decides them).
using ObjectKind = std::pair<std::string, std::set<std::string>>;

bool door_atom(const std::string& name) {
  return name == "Door" || name.rfind("Door.", 0) == 0;
}

std::vector<ObjectKind> kinds_for(const logic::PolicySet& set, const FactModel& facts,
                                  const logic::Valuation& v) {
  std::vector<int> classes;
  for (std::size_t a = 0; a < set.atoms.size(); ++a) {
    if (v[a] && set.atoms[a].kind == logic::AtomKind::Class && !door_atom(set.atoms[a].name)) {
      classes.push_back(static_cast<int>(a));
    }
  }
  std::vector<ObjectKind> out;
  for (int c : classes) {
    const std::string& name = set.atoms[static_cast<std::size_t>(c)].name;
    bool specific = std::none_of(classes.begin(), classes.end(), [&](int d) {
      return d != c && facts.is_a(set.atoms[static_cast<std::size_t>(d)].name, name);
    });
    if (!specific) continue;
    ObjectKind kind{name, {}};
    for (std::size_t a = 0; a < set.atoms.size(); ++a) {
      const std::string& attr = set.atoms[a].name;
      if (v[a] && set.atoms[a].kind == logic::AtomKind::Attribute &&
          attr.rfind(name + ".", 0) == 0) {
        kind.second.insert(attr.substr(name.size() + 1));
      }
    }
    out.push_back(std::move(kind));
  }
  return out;
}

// What the trace asks of each tick.
struct TickPlan {
  logic::Valuation facts;                       // facts and orders
  std::vector<ObjectKind> objects;              // objects to be known
  std::map<int, std::vector<Status>> outcomes;  // per leaf, per question
  std::map<int, std::vector<bool>> gates;       // per gated decorator, per question
};

std::vector<TickPlan> plan_of(const bt::LoadedMission& m, const FactModel& facts,
                              const bt::Trace& trace) {
  std::vector<TickPlan> plan;
  for (const bt::TraceTick& t : trace.ticks) {
    TickPlan p;
    p.facts.assign(m.policies.atoms.size(), false);
    for (const auto* names : {&t.facts, &t.orders}) {
      for (const auto& n : *names) {
        if (auto a = m.policies.find_atom(n)) p.facts[static_cast<std::size_t>(*a)] = true;
      }
    }
    p.objects = kinds_for(m.policies, facts, p.facts);
    const nlohmann::json* oracle =
        t.extra.is_object() && t.extra.contains("oracle") ? &t.extra["oracle"] : nullptr;
    if (oracle) {  // the model checker's answers, in question order
      for (const auto& a : *oracle) {
        int id = a["id"].get<int>();
        if (a.contains("gate")) {
          p.gates[id].push_back(a["gate"] == "open");
        } else if (auto s = bt::parse_status(a["outcome"].get<std::string>())) {
          p.outcomes[id].push_back(*s);
        }
      }
    } else {  // any trace: a leaf's k-th return answers its k-th question
      for (const auto& r : t.nodes) {
        if (m.tree.nodes[static_cast<std::size_t>(r.id)].is_leaf()) {
          p.outcomes[r.id].push_back(r.status);
        }
      }
    }
    plan.push_back(std::move(p));
  }
  return plan;
}

class ReplayScenario final : public Scenario {
 public:
  ReplayScenario(const bt::LoadedMission& m, std::vector<TickPlan> plan, bool force,
                 std::map<ObjectKind, std::vector<int>> pool)
      : m_(m), plan_(std::move(plan)), force_(force), pool_(std::move(pool)) {}

  void begin_tick(int tick, ScenarioContext& c) override;
  void adjust_facts(int tick, logic::Valuation& facts) override;
  Status leaf_outcome(int tick, int node, Status world, bt::StatusMask allowed) override;
  bool gate_open(int tick, int node, bool world) override;
  bool stop_after(int tick) const override {
    return force_ && tick >= static_cast<int>(plan_.size());
  }
  std::vector<ReplayEvent>& events() { return events_; }

 private:
  const TickPlan* plan(int tick) const {
    return tick >= 1 && tick <= static_cast<int>(plan_.size())
               ? &plan_[static_cast<std::size_t>(tick - 1)]
               : nullptr;
  }
  void event(int tick, const char* what, std::string subject, std::string world,
             std::string trace) {
    if (events_.size() >= kMaxEvents) return;
    std::string verb = force_ ? "forced to the trace's " : "the trace has ";
    std::string message = subject + ": the world gives " + world + ", " + verb + trace;
    events_.push_back(
        {tick, what, std::move(subject), std::move(world), std::move(trace), std::move(message)});
  }

  const bt::LoadedMission& m_;
  std::vector<TickPlan> plan_;
  bool force_;
  std::map<ObjectKind, std::vector<int>> pool_;  // unused objects per kind
  std::map<ObjectKind, int> active_;             // the known object of each kind
  std::map<int, std::size_t> asked_;             // per node: questions this tick
  std::map<int, std::size_t> gate_asked_;
  int asked_tick_ = 0;
  std::vector<ReplayEvent> events_;
};

void ReplayScenario::begin_tick(int tick, ScenarioContext& c) {
  const TickPlan* p = plan(tick);
  if (!p) return;  // after the trace: the scenario stays as it is
  auto& objects = c.world.objects();
  for (auto it = active_.begin(); it != active_.end();) {
    bool wanted = std::find(p->objects.begin(), p->objects.end(), it->first) != p->objects.end();
    ObjectState& o = objects[static_cast<std::size_t>(it->second)];
    if (wanted && !o.removed) {
      ++it;
      continue;
    }
    o.removed = true;
    it = active_.erase(it);
  }
  for (const ObjectKind& kind : p->objects) {
    auto& free = pool_[kind];
    if (active_.count(kind) || free.empty()) continue;  // none left: adjust_facts forces it
    int i = free.back();
    free.pop_back();
    ObjectState& o = objects[static_cast<std::size_t>(i)];
    o.floor = c.robot.floor();
    double h = c.robot.heading();
    o.def.at = {c.robot.position().x + kAhead_m * std::cos(h),
                c.robot.position().y + kAhead_m * std::sin(h)};
    o.def.appears_at_s = c.time_s;
    c.known[static_cast<std::size_t>(i)] = true;
    active_[kind] = i;
  }
}

void ReplayScenario::adjust_facts(int tick, logic::Valuation& facts) {
  const TickPlan* p = plan(tick);
  if (!p) return;
  for (std::size_t a = 0; a < facts.size(); ++a) {
    if (facts[a] == p->facts[a]) continue;
    if (m_.dynamics[a] != bt::Dynamics::Operator) {  // orders are the scenario's to set
      event(tick, "fact", m_.policies.atoms[a].name, facts[a] ? "true" : "false",
            p->facts[a] ? "true" : "false");
      if (!force_) continue;
    }
    facts[a] = p->facts[a];
  }
}

Status ReplayScenario::leaf_outcome(int tick, int node, Status world, bt::StatusMask allowed) {
  if (asked_tick_ != tick) asked_.clear(), gate_asked_.clear(), asked_tick_ = tick;
  const TickPlan* p = plan(tick);
  std::size_t k = asked_[node]++;
  if (!p) return world;
  auto it = p->outcomes.find(node);
  if (it == p->outcomes.end() || k >= it->second.size()) return world;
  Status want = it->second[k];
  if (want == world || !bt::contains(allowed, want)) return world;
  event(tick, "outcome", m_.tree.nodes[static_cast<std::size_t>(node)].path, bt::to_string(world),
        bt::to_string(want));
  return force_ ? want : world;
}

bool ReplayScenario::gate_open(int tick, int node, bool world) {
  if (asked_tick_ != tick) asked_.clear(), gate_asked_.clear(), asked_tick_ = tick;
  const TickPlan* p = plan(tick);
  std::size_t k = gate_asked_[node]++;
  if (!p) return world;
  auto it = p->gates.find(node);
  if (it == p->gates.end() || k >= it->second.size() || it->second[k] == world) return world;
  auto text = [](bool open) { return open ? "open" : "closed"; };
  event(tick, "gate", m_.tree.nodes[static_cast<std::size_t>(node)].path, text(world),
        text(it->second[k]));
  return force_ ? it->second[k] : world;
}

// The replay world: the mission's world without its objects, with a pool of objects per kind
// the trace needs (absent until the scenario reveals them).
WorldDef replay_world(const WorldDef& base, const std::vector<TickPlan>& plan,
                      std::map<ObjectKind, std::vector<int>>& pool) {
  WorldDef world = base;
  for (auto& f : world.floors) f.objects.clear();
  world.spawn_areas.clear();
  std::map<ObjectKind, int> needed;  // appearances, assuming none is picked up
  std::vector<ObjectKind> previous;
  for (const TickPlan& p : plan) {
    for (const ObjectKind& k : p.objects) {
      if (std::find(previous.begin(), previous.end(), k) == previous.end()) ++needed[k];
    }
    previous = p.objects;
  }
  int index = 0;
  for (const auto& [kind, count] : needed) {
    for (int i = 0; i < count + kSparePerKind; ++i, ++index) {
      ObjectDef o;
      o.name = "trace-" + kind.first + "-" + std::to_string(i + 1);
      o.ontology_class = kind.first;
      for (const auto& a : kind.second) o.attributes[a] = true;
      o.appears_at_s = kNever_s;
      o.hidden = true;  // known from the trace, never from the sensor
      world.floors.front().objects.push_back(std::move(o));
      pool[kind].insert(pool[kind].begin(), index);  // used from the back: in order
    }
  }
  return world;
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return "[" + out + "]";
}

std::vector<std::string> returns(const bt::TraceTick& t) {
  std::vector<std::string> out;
  for (const auto& r : t.nodes) out.push_back(r.path + "=" + bt::to_string(r.status));
  return out;
}

std::vector<std::string> actions(const std::vector<bt::TraceAction>& v) {
  std::vector<std::string> out;
  for (const auto& a : v) out.push_back(a.path);
  return out;
}

std::vector<std::string> pairs(const std::vector<std::pair<std::string, std::string>>& v) {
  std::vector<std::string> out;
  for (const auto& [a, b] : v) out.push_back(a + "=" + b);
  return out;
}

// The first field in which the run's tick differs from the trace's (JSON objects - statuses,
// variables - are compared as sets: reading a trace sorts their keys).
std::optional<ReplayEvent> compare_tick(const bt::TraceTick& trace, const bt::TraceTick& run) {
  auto sorted = [](std::vector<std::string> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  std::vector<std::pair<const char*, std::pair<std::vector<std::string>, std::vector<std::string>>>>
      fields = {
          {"facts", {sorted(trace.facts), sorted(run.facts)}},
          {"orders", {sorted(trace.orders), sorted(run.orders)}},
          {"statuses", {sorted(pairs(trace.statuses)), sorted(pairs(run.statuses))}},
          {"nodes", {returns(trace), returns(run)}},
          {"root", {{bt::to_string(trace.root)}, {bt::to_string(run.root)}}},
          {"executed", {actions(trace.executed), actions(run.executed)}},
          {"gated", {actions(trace.gated), actions(run.gated)}},
          {"variables", {sorted(pairs(trace.variables)), sorted(pairs(run.variables))}},
      };
  for (const auto& [field, values] : fields) {
    if (values.first == values.second) continue;
    ReplayEvent e{run.tick, field, "", join(values.second), join(values.first), ""};
    e.message = std::string(field) + " differ: the run has " + e.world + ", the trace " + e.trace;
    return e;
  }
  return std::nullopt;
}

void judge(const bt::Trace& trace, const bt::PropertySet& properties, ReplayResult& r) {
  if (trace.extra.is_object() && trace.extra.contains("property") &&
      trace.extra["property"].is_string()) {
    r.property = trace.extra["property"].get<std::string>();
  }
  for (const PropertyOutcome& p : r.run.summary.properties) {
    bool fired = p.verdict == PropertyOutcome::Verdict::Violated;
    bool target = r.property.empty() ? fired : p.name == r.property;
    if (target && !r.reproduced) {
      auto it = std::find_if(properties.properties.begin(), properties.properties.end(),
                             [&](const bt::Property& q) { return q.name == p.name; });
      bool reachable = it != properties.properties.end() && it->form == bt::PropertyForm::Reachable;
      bool hit = reachable ? p.verdict == PropertyOutcome::Verdict::Witnessed : fired;
      r.witness = reachable;
      if (hit) {
        r.reproduced = true;
        r.reproduced_tick = p.tick;
        r.cause = p.cause;
        if (r.property.empty()) r.property = p.name;
        continue;
      }
    }
    if (fired && p.name != r.property) r.also_violated.push_back(p.name);
  }
}

}  // namespace

logic::Result<ReplayResult> replay(const SimMission& mission, const bt::Trace& trace,
                                   const ReplayOptions& options) {
  logic::Result<ReplayResult> out;
  for (const ReplayIssue& i : check_replay_trace(mission, trace)) {
    out.diagnostics.push_back({logic::Severity::Error,
                               {trace.mission, 0, 0},
                               i.message + " (at " + i.pointer + ")",
                               "",
                               codes::kTraceMismatch});
  }
  if (!out.diagnostics.empty()) return out;
  const bt::LoadedMission& m = mission.loaded;
  FactModel fact_model(m.policies);
  std::vector<TickPlan> plan = plan_of(m, fact_model, trace);
  std::map<ObjectKind, std::vector<int>> pool;
  WorldDef world = replay_world(mission.world, plan, pool);

  MissionModel model = mission.model();
  model.world = &world;
  model.operator_script.initial.clear();
  model.operator_script.events.clear();
  for (auto& a : model.operator_script.answers) a.orders.clear();
  SimConfig config = mission.config(options.seed);
  config.spawn = false;
  config.record_trace = true;

  ReplayScenario scenario(m, std::move(plan), options.force, std::move(pool));
  Simulation simulation(model, config);
  simulation.set_scenario(&scenario);
  ReplayResult r;
  r.trace_ticks = static_cast<int>(trace.ticks.size());
  r.run = simulation.run();
  if (options.force) r.forced = scenario.events();

  const auto& ran = r.run.trace.ticks;
  std::optional<ReplayEvent> difference;
  for (std::size_t i = 0; i < trace.ticks.size() && !difference; ++i) {
    if (i >= ran.size()) {
      difference = ReplayEvent{static_cast<int>(i) + 1,
                               "length",
                               "",
                               "the run ended at tick " + std::to_string(ran.size()),
                               std::to_string(trace.ticks.size()) + " ticks",
                               ""};
      difference->message = "the run ended (" + std::string(to_string(r.run.summary.ending)) +
                            ") at tick " + std::to_string(ran.size()) + ", the trace goes on";
    } else {
      difference = compare_tick(trace.ticks[i], ran[i]);
    }
  }
  r.followed = !difference;
  r.difference = difference;
  const auto& events = scenario.events();
  if (!events.empty() && (!difference || events.front().tick <= difference->tick)) {
    r.divergence = events.front();
  } else {
    r.divergence = difference;
  }
  judge(trace, mission.properties, r);
  out.value = std::move(r);
  return out;
}

}  // namespace pdbt::sim

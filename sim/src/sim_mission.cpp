#include "pdbt/sim/sim_mission.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "pdbt/logic/json_document.hpp"
#include "pdbt/logic/suggest.hpp"
#include "pdbt/sim/diagnostic_codes.hpp"
#include "pdbt/sim/facts.hpp"
#include "pdbt/sim/measurements.hpp"
#include "pdbt/sim/world_loader.hpp"

namespace pdbt::sim {

using logic::JsonValue;
using Range = logic::JsonRange;

namespace {

struct Reader {
  const logic::PolicySet& policies;
  const bt::Tree& tree;
  std::vector<std::string> atom_names = policies.atom_names();
  std::vector<std::string> node_names;

  Reader(const logic::PolicySet& p, const bt::Tree& t) : policies(p), tree(t) {
    std::set<std::string> seen;
    for (const auto& n : tree.nodes) {
      for (const std::string& x : {n.name, n.id, n.path}) {
        if (!x.empty() && seen.insert(x).second) node_names.push_back(x);
      }
    }
  }

  // An order sets an atom (true/false) or, for a number of the policies, a threshold.
  Orders orders(const JsonValue& v, NumberOrders* numbers = nullptr) const {
    Orders out;
    if (!v.json().is_object()) {
      v.error(codes::kSimInvalidValue,
              "expected an object of orders, e.g. {\"operatorSaysMove\": false}");
      return out;
    }
    for (const auto& [key, item] : v.members()) {
      if (numbers && policies.find_number(key)) {
        if (auto x = item.as_number()) (*numbers)[key] = *x;
        continue;
      }
      if (!policies.find_atom(key)) {
        item.error(codes::kSimUnknownName,
                   "'" + key + "' is not an atom of the policy set" +
                       suggestion_text(logic::closest_name(key, atom_names)));
        continue;
      }
      if (auto b = item.as_bool()) out[key] = *b;
    }
    return out;
  }

  std::string node(const JsonValue& v, const char* key) const {
    auto name = v.required_string(key);
    if (!name || *name == "*") return name.value_or("");
    if (std::find(node_names.begin(), node_names.end(), *name) == node_names.end()) {
      v.member(key)->error(codes::kSimUnknownName,
                           "no node of the tree is named '" + *name + "'" +
                               suggestion_text(logic::closest_name(*name, node_names)));
    }
    return *name;
  }

  static std::string suggestion_text(const std::string& s) {
    return s.empty() ? "" : " (did you mean '" + s + "'?)";
  }
};

AnswerRule read_answer(const Reader& r, const JsonValue& v) {
  AnswerRule a;
  a.location = v.location();
  if (!v.expect_object({"node", "after_s", "outcome", "orders"})) return a;
  a.node = r.node(v, "node");
  a.after_s = v.number_or("after_s", a.after_s, Range::non_negative());
  if (auto o = v.member("outcome")) {
    std::string s = o->as_string().value_or("SUCCESS");
    if (s == "never") {
      a.never = true;
    } else if (auto st = bt::parse_status(s); st && bt::is_completed(*st)) {
      a.outcome = *st;
    } else {
      o->error(codes::kSimInvalidValue,
               "outcome must be \"SUCCESS\", \"FAILURE\" or \"never\", got '" + s + "'");
    }
  }
  if (auto o = v.member("orders")) a.orders = r.orders(*o, &a.numbers);
  return a;
}

OrderEvent read_event(const Reader& r, const JsonValue& v) {
  OrderEvent e;
  e.location = v.location();
  if (!v.expect_object({"at_s", "on_message", "after_s", "orders"})) return e;
  if (v.has("on_message")) {
    e.on_message = r.node(v, "on_message");
    e.after_s = v.number_or("after_s", 0.0, Range::non_negative());
    if (v.has("at_s"))
      v.error(codes::kSimInvalidValue, "an event has either 'at_s' or 'on_message'");
  } else {
    auto at = v.require("at_s");
    if (at) e.at_s = at->as_number(Range::non_negative()).value_or(0.0);
  }
  if (auto o = v.require("orders")) e.orders = r.orders(*o, &e.numbers);
  return e;
}

void read_operator(const Reader& r, const JsonValue& v, OperatorScript& out) {
  if (!v.expect_object({"initial", "answer_delay_s", "answers", "events"})) return;
  if (auto i = v.member("initial")) {
    out.initial = r.orders(*i, &out.initial_numbers);
    out.initial_location = i->location();
  }
  out.default_answer_s = v.number_or("answer_delay_s", out.default_answer_s, Range::non_negative());
  if (auto a = v.member("answers")) {
    for (const auto& e : a->elements()) out.answers.push_back(read_answer(r, e));
  }
  if (auto a = v.member("events")) {
    for (const auto& e : a->elements()) out.events.push_back(read_event(r, e));
  }
}

// The operator may set a number only where the world keeps it as a constant: a battery's
// charge or a distance is measured, and an order would be overwritten at the next tick.
void check_threshold_orders(const OperatorScript& script, const WorldDef& world,
                            std::vector<logic::Diagnostic>& out) {
  auto check = [&](const NumberOrders& numbers, const logic::SourceLocation& at) {
    for (const auto& [number, value] : numbers) {
      auto m = std::find_if(world.numbers.begin(), world.numbers.end(),
                            [&](const MeasureDef& d) { return d.number == number; });
      if (m != world.numbers.end() && m->source == MeasureSource::Constant) continue;
      out.push_back(
          {logic::Severity::Error, at,
           "the operator sets number '" + number + "', which the world " +
               (m == world.numbers.end() ? std::string("does not measure")
                                         : std::string("measures by ") + to_string(m->source)),
           "give it {\"source\": \"constant\", \"value\": ...} in the world's numbers",
           codes::kSimInvalidValue});
    }
  };
  check(script.initial_numbers, script.initial_location);
  for (const auto& a : script.answers) check(a.numbers, a.location);
  for (const auto& e : script.events) check(e.numbers, e.location);
}

// A leaf may set a number only where the world keeps it as a charge or a constant: a distance
// or a temperature comes from the geometry at every tick and would overwrite it.
void check_leaf_sets(const bt::Mission& mission, const logic::PolicySet& policies,
                     const WorldDef& world, std::vector<logic::Diagnostic>& out) {
  for (const bt::BindingSpec& binding : mission.bindings) {
    for (const bt::NumberSetSpec& set : binding.sets) {
      if (!policies.find_number(set.number)) continue;  // the mission loader said so
      auto m = std::find_if(world.numbers.begin(), world.numbers.end(),
                            [&](const MeasureDef& d) { return d.number == set.number; });
      if (m == world.numbers.end() || m->source == MeasureSource::Battery ||
          m->source == MeasureSource::Constant) {
        continue;  // a number the world does not measure is reported by Measurements::check
      }
      out.push_back({logic::Severity::Error, set.location,
                     "'" + binding.node_id + "' sets number '" + set.number +
                         "', which the world measures by " + to_string(m->source) +
                         " at every tick",
                     "measure it as a \"battery\" or a \"constant\" in " + world.file +
                         ", or remove the \"sets\"",
                     codes::kSimInvalidValue});
    }
  }
}

constexpr double kMinTreeHz = 0.1;

void read_simulation(const Reader& r, const JsonValue& v, SimSettings& out) {
  if (!v.expect_object({"time_limit_s", "tree_hz", "physics_hz", "skills"})) return;
  out.time_limit_s = v.number_or("time_limit_s", out.time_limit_s, Range::positive());
  // At most 1000 ticks and at least one tick per 10 s: the physics steps per tick stay countable.
  out.tree_hz = v.number_or("tree_hz", out.tree_hz, {kMinTreeHz, 1000.0});
  out.physics_hz = static_cast<int>(v.number_or("physics_hz", out.physics_hz, {1.0, 10000.0}));
  double ratio = out.physics_hz / out.tree_hz;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 1) {
    v.error(codes::kSimInvalidValue, "physics_hz must be a multiple of tree_hz");
  }
  auto skills = v.member("skills");
  if (!skills) return;
  if (!skills->json().is_object())
    return skills->error(codes::kSimInvalidValue, "expected an object: node ID -> skill");
  std::vector<std::string> names;
  for (SkillKind k :
       {SkillKind::None, SkillKind::Navigate, SkillKind::OpenDoor, SkillKind::PickUp,
        SkillKind::Wait, SkillKind::AskOperator, SkillKind::Sense, SkillKind::Search}) {
    names.push_back(to_string(k));
  }
  for (const auto& member : skills->members()) {
    const std::string& id = member.first;  // not a structured binding: the lambda captures it
    const JsonValue& item = member.second;
    bool known_id = std::any_of(r.tree.nodes.begin(), r.tree.nodes.end(),
                                [&](const bt::Node& n) { return n.id == id; });
    if (!known_id) item.error(codes::kSimUnknownName, "no node of the tree has ID '" + id + "'");
    auto name = item.as_string();
    if (!name) continue;
    if (auto k = parse_skill(*name)) {
      out.skills[id] = *k;
    } else {
      item.error(codes::kSimUnknownName,
                 "unknown skill '" + *name + "'" +
                     Reader::suggestion_text(logic::closest_name(*name, names)));
    }
  }
}

}  // namespace

const std::vector<std::string>& mission_keys() {
  static const std::vector<std::string> keys = {"operator", "simulation"};
  return keys;
}

logic::Result<SimSettings> load_sim_settings(const logic::JsonDocument& mission,
                                             const logic::PolicySet& policies, const bt::Tree& tree,
                                             int tick_period_ms) {
  logic::Result<SimSettings> result;
  if (!mission.ok()) {
    result.diagnostics.push_back(mission.error());
    return result;
  }
  logic::JsonContext context{&mission, {}};
  JsonValue root = JsonValue::root_of(context);
  SimSettings settings;
  if (tick_period_ms > 0) settings.tree_hz = 1000.0 / tick_period_ms;
  Reader reader(policies, tree);
  if (auto op = root.member("operator")) read_operator(reader, *op, settings.operator_script);
  if (auto sim = root.member("simulation")) read_simulation(reader, *sim, settings);
  if (settings.tree_hz < kMinTreeHz) {  // only from tick_period_ms: read_simulation checks its own
    if (auto period = root.member("tick_period_ms"))
      period->error(codes::kSimInvalidValue,
                    "a tick period above 10000 ms cannot be simulated (the tree must tick at "
                    "least every 10 s); set simulation.tree_hz");
  }
  result.diagnostics = std::move(context.diagnostics);
  if (!logic::has_errors(result.diagnostics)) result.value = std::move(settings);
  return result;
}

MissionModel SimMission::model() const {
  MissionModel m;
  m.loaded = &loaded;
  m.policies = &loaded.policies;
  m.tree = &loaded.tree;
  m.properties = &properties;
  m.scope = loaded.property_scope();
  m.world = &world;
  m.operator_script = settings.operator_script;
  m.skills = settings.skills;
  return m;
}

SimConfig SimMission::config(std::uint64_t seed) const {
  SimConfig c;
  c.seed = seed;
  c.tree_hz = settings.tree_hz;
  c.physics_substeps = static_cast<int>(std::lround(settings.physics_hz / settings.tree_hz));
  c.time_limit_s = settings.time_limit_s;
  c.repeat = loaded.mission.repeat;
  return c;
}

namespace {
template <class T>
void take(std::vector<logic::Diagnostic>& out, logic::Result<T>& r) {
  out.insert(out.end(), r.diagnostics.begin(), r.diagnostics.end());
}
}  // namespace

logic::Result<std::unique_ptr<SimMission>> load_sim_mission(const std::string& path) {
  auto loaded = bt::load_mission(path);
  if (!loaded.ok()) return {std::nullopt, std::move(loaded.diagnostics)};
  auto result = load_sim_mission(std::move(*loaded.value));
  result.diagnostics.insert(result.diagnostics.begin(), loaded.diagnostics.begin(),
                            loaded.diagnostics.end());
  return result;
}

logic::Result<std::unique_ptr<SimMission>> load_sim_mission(bt::LoadedMission loaded) {
  logic::Result<std::unique_ptr<SimMission>> result;
  auto m = std::make_unique<SimMission>();
  m->loaded = std::move(loaded);
  const bt::Mission& mission = m->loaded.mission;
  if (mission.world.empty()) {
    result.diagnostics.push_back({logic::Severity::Error,
                                  {mission.file, 1, 1},
                                  "the mission names no \"world\" to simulate in",
                                  "",
                                  codes::kSimNoWorld});
    return result;
  }
  auto world = load_world_file(mission.world);
  take(result.diagnostics, world);
  if (!world.ok()) return result;
  m->world = std::move(*world.value);
  auto classes = FactModel(m->loaded.policies).check_world(m->world);
  result.diagnostics.insert(result.diagnostics.end(), classes.begin(), classes.end());
  auto numbers = Measurements(m->loaded.policies, m->world).check();
  result.diagnostics.insert(result.diagnostics.end(), numbers.begin(), numbers.end());
  check_leaf_sets(mission, m->loaded.policies, m->world, result.diagnostics);
  auto props =
      bt::compile_properties(mission.properties, m->loaded.property_scope(), mission.builtins);
  take(result.diagnostics, props);
  // A mission built in code rather than loaded has no file: its sections are the defaults.
  static const logic::JsonDocument kNoSections("{}", "");
  auto settings = load_sim_settings(mission.source ? *mission.source : kNoSections,
                                    m->loaded.policies, m->loaded.tree, mission.tick_period_ms);
  take(result.diagnostics, settings);
  if (settings.value) {
    check_threshold_orders(settings.value->operator_script, m->world, result.diagnostics);
  }
  if (logic::has_errors(result.diagnostics)) return result;
  m->properties = std::move(*props.value);
  m->settings = std::move(*settings.value);
  result.value = std::move(m);
  return result;
}

}  // namespace pdbt::sim

#include "pdbt/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry.hpp"
#include "pdbt/logic/memory_cap.hpp"
#include "pdbt/sim/measurements.hpp"
#include "pdbt/sim/spawn.hpp"

namespace pdbt::sim {

namespace {
constexpr std::uint64_t kDetectionStream = 2;
using bt::Status;
}  // namespace

const char* to_string(Ending ending) {
  switch (ending) {
    case Ending::Success:
      return "success";
    case Ending::Failure:
      return "failure";
    case Ending::TimeLimit:
      return "time-limit";
    case Ending::Error:
      return "error";
    case Ending::ScenarioEnd:
      return "scenario-end";
    case Ending::MemoryLimit:
      return "memory-limit";
  }
  return "?";
}

// Answers the executor's questions about open leaf outcomes by running the leaf's skill.
class SkillOracle : public bt::Oracle {
 public:
  SkillOracle(Skills& skills, SimResult& result) : skills_(&skills), result_(&result) {}
  void begin(SkillEnv* env, const bt::TreeState* before, int tick, Scenario* scenario) {
    env_ = env;
    scenario_ = scenario;
    before_ = before;
    tick_ = tick;
    asked_.assign(before->words.size(), false);
  }
  Status leaf_outcome(int node, bt::StatusMask allowed) override {
    Status world = skill_outcome(node, allowed);
    return scenario_ ? scenario_->leaf_outcome(tick_, node, world, allowed) : world;
  }
  bool gate_open(int node) override {
    return scenario_ ? scenario_->gate_open(tick_, node, true) : true;
  }

 private:
  void deviate(int node, std::string what) {
    result_->deviations.push_back({tick_, node, std::move(what)});
  }
  Skills* skills_;
  SimResult* result_;
  Status skill_outcome(int node, bt::StatusMask allowed);
  SkillEnv* env_ = nullptr;
  Scenario* scenario_ = nullptr;
  const bt::TreeState* before_ = nullptr;
  int tick_ = 0;
  std::vector<bool> asked_;
};

Status SkillOracle::skill_outcome(int node, bt::StatusMask allowed) {
  auto n = static_cast<std::size_t>(node);
  bool fresh = !asked_[n] && bt::stored_status(*before_, node) != Status::Running;
  asked_[n] = true;
  Status want = skills_->tick(node, fresh, *env_);
  const bt::Node& info = env_->tree.nodes[n];
  if (skills_->kind(node) == SkillKind::None) {
    want = bt::contains(allowed, Status::Success)   ? Status::Success
           : bt::contains(allowed, Status::Failure) ? Status::Failure
                                                    : Status::Running;
    if (fresh) deviate(node, "no skill for '" + info.id + "': returned " + bt::to_string(want));
    return want;
  }
  if (bt::contains(allowed, want)) return want;
  Status forced = bt::contains(allowed, Status::Failure)   ? Status::Failure
                  : bt::contains(allowed, Status::Success) ? Status::Success
                                                           : Status::Running;
  deviate(node, std::string("skill ") + to_string(skills_->kind(node)) + " wanted " +
                    bt::to_string(want) + ", which the binding of '" + info.id +
                    "' does not allow: forced " + bt::to_string(forced));
  return forced;
}

struct Simulation::Impl {
  Impl(const MissionModel& m, const SimConfig& c, SimResult& result);
  void apply_orders(const Orders& orders);
  void apply_numbers(const NumberOrders& numbers);
  void apply_leaf_sets(const bt::TickResult& result);
  int door_in_the_way() const;
  Drive drive_for(DriveRequest request) const;
  bool motion_forbidden(const std::vector<logic::ActionStatus>& statuses) const;
  void run_physics(SimResult& result);
  void record_trace(const SimTick& rec, const bt::TickResult& tr);

  MissionModel model;  // a copy: the caller's may be a temporary
  const MissionModel* mission = &model;
  SimConfig config;
  logic::Evaluator evaluator;
  FactModel fact_model;
  Measurements measurements;
  World world;
  NavGraph graph;
  Robot robot;
  Sensor sensor;
  OperatorModel op;
  Skills skills;
  SkillOracle oracle;
  bt::Executor executor;
  bt::TreeState state;
  bt::TreeState before;
  bt::TickResult tick_result;
  Rng detection;
  std::vector<bool> known;
  std::vector<double> last_seen_s;
  logic::Valuation facts;
  std::vector<int> motion_actions;
  std::vector<std::unique_ptr<Monitor>> monitors;
  MotionGateMonitor* gate_monitor = nullptr;
  Scenario* scenario = nullptr;
  std::optional<bt::TraceRecorder> recorder;
  logic::MemoryCap memory;
  int tick = 0;
  bool move_forbidden = false;
};

Simulation::Impl::Impl(const MissionModel& m, const SimConfig& c, SimResult& result)
    : model(m),
      config(c),
      evaluator(*m.policies),
      fact_model(*m.policies),
      measurements(*m.policies, *m.world),
      world(*m.world, c.spawn ? spawn_objects(*m.world, c.seed) : std::vector<ObjectState>{}),
      graph(world, m.world->robot.radius_m),
      robot(world, graph, m.world->robot),
      sensor(m.world->robot.sensor),
      op(model.operator_script),
      skills(*m.tree, model.skills),
      oracle(skills, result),
      executor(*m.tree, static_cast<int>(m.policies->actions.size())),
      state(bt::initial_state(*m.tree)),
      detection(Rng::stream(c.seed, kDetectionStream)),
      known(world.objects().size(), false),
      last_seen_s(world.objects().size(), -1.0),
      facts(m.policies->atoms.size(), false),
      memory(c.max_memory_mb) {
  apply_orders(m.operator_script.initial);
  apply_numbers(m.operator_script.initial_numbers);
  for (std::size_t i = 0; i < m.tree->nodes.size(); ++i) {
    const bt::Node& n = m.tree->nodes[i];
    if (skills.kind(static_cast<int>(i)) == SkillKind::Navigate && n.leaf.performs >= 0) {
      motion_actions.push_back(n.leaf.performs);
    }
  }
  if (motion_actions.empty()) {
    if (auto move = m.policies->find_action("move")) motion_actions.push_back(*move);
  }
  std::sort(motion_actions.begin(), motion_actions.end());
  motion_actions.erase(std::unique(motion_actions.begin(), motion_actions.end()),
                       motion_actions.end());
  if (m.loaded && c.record_trace) recorder.emplace(*m.loaded, "sim");
  auto gate = std::make_unique<MotionGateMonitor>(m.world->robot);
  gate_monitor = gate.get();
  if (m.properties) {
    monitors.push_back(std::make_unique<PropertySetMonitor>(*m.properties, model.scope));
  }
  monitors.push_back(std::move(gate));
}

void Simulation::Impl::apply_orders(const Orders& orders) {
  for (const auto& [atom, value] : orders) {
    if (auto a = mission->policies->find_atom(atom)) facts[static_cast<std::size_t>(*a)] = value;
  }
}

void Simulation::Impl::apply_numbers(const NumberOrders& numbers) {
  for (const auto& [number, value] : numbers) measurements.set_constant(number, value);
}

// A leaf's SUCCESS gives its held numbers their `sets` values for the next tick, the last one
// of the tick winning, as in the model (bt/number_dynamics.hpp).
void Simulation::Impl::apply_leaf_sets(const bt::TickResult& result) {
  for (const bt::TickEvent& e : result.events) {
    if (e.status != Status::Success) continue;
    for (const bt::NumberSet& set :
         mission->tree->nodes[static_cast<std::size_t>(e.node)].leaf.sets) {
      measurements.set_value(set.number, set.value.to_double());
    }
  }
}

// The door in the way, which Door / Door.opened describe: while following a path, the next
// door on it when in view and within reach of its approach point; otherwise the nearest door
// in view.
int Simulation::Impl::door_in_the_way() const {
  if (robot.has_active_path()) {
    int d = robot.next_door();
    if (d < 0 || !sensor.door_in_view(world, robot, d)) return -1;
    const DoorDef& def = *world.doors()[static_cast<std::size_t>(d)].def;
    double dist = point_segment_distance(robot.position(), def.from, def.to);
    return dist <= robot.def().reach_m + def.approach_m ? d : -1;
  }
  int best = -1;
  double best_dist = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < world.doors().size(); ++i) {
    const DoorStateRt& d = world.doors()[i];
    if (d.floor != robot.floor() || !sensor.door_in_view(world, robot, static_cast<int>(i))) {
      continue;
    }
    double dist = point_segment_distance(robot.position(), d.def->from, d.def->to);
    if (dist < best_dist) best_dist = dist, best = static_cast<int>(i);
  }
  return best;
}

bool Simulation::Impl::motion_forbidden(const std::vector<logic::ActionStatus>& statuses) const {
  return std::any_of(motion_actions.begin(), motion_actions.end(), [&](int a) {
    auto s = statuses[static_cast<std::size_t>(a)];
    return s == logic::ActionStatus::Forbidden || s == logic::ActionStatus::Conflict;
  });
}

// Navigation performing a motion action follows its path even when that action is forbidden
// (an ungated node: the monitors report it); other motion (a door approach) respects the gate.
Drive Simulation::Impl::drive_for(DriveRequest request) const {
  switch (request) {
    case DriveRequest::Follow:
      return Drive::Follow;
    case DriveRequest::Approach:
      return move_forbidden ? Drive::EmergencyStop : Drive::Follow;
    case DriveRequest::Turn:
      return Drive::Turn;
    case DriveRequest::None:
      break;
  }
  return move_forbidden ? Drive::EmergencyStop : Drive::Stop;
}

void Simulation::Impl::run_physics(SimResult& result) {
  double dt = 1.0 / (config.tree_hz * config.physics_substeps);
  for (int k = 0; k < config.physics_substeps; ++k) {
    step_physics(world, robot, dt);
    result.path.push_back({robot.floor(), robot.position(), robot.heading(), robot.speed()});
    result.path_tick.push_back(tick);
    for (auto& m : monitors) m->on_physics_step(robot, dt, move_forbidden);
  }
}

namespace {
double mm(double v) {
  return std::round(v * 1000.0) / 1000.0;
}
}  // namespace

// The shared trace tick, with the robot and the world's events under "extra".
void Simulation::Impl::record_trace(const SimTick& rec, const bt::TickResult& tr) {
  bt::TraceTick& t = recorder->record(rec.tick, rec.facts, rec.evaluation, tr, state);
  t.time = mm(rec.time_s);
  nlohmann::json extra;
  extra["robot"] = {{"floor", world.def().floors[static_cast<std::size_t>(rec.pose.floor)].name},
                    {"x", mm(rec.pose.at.x)},
                    {"y", mm(rec.pose.at.y)},
                    {"heading", mm(rec.pose.heading_rad)},
                    {"speed", mm(rec.pose.speed_mps)}};
  auto names = [&](const std::vector<int>& objects) {
    nlohmann::json out = nlohmann::json::array();
    for (int i : objects) out.push_back(world.objects()[static_cast<std::size_t>(i)].def.name);
    return out;
  };
  if (!rec.sighted.empty()) extra["sighted"] = names(rec.sighted);
  // The values only while they give the comparison atoms their truth: a replay that forced an
  // atom against them (the counterexample's low battery) records no values at that tick.
  if (!rec.numbers.empty() && evaluator.with_numbers(rec.facts, rec.numbers) == rec.facts) {
    for (std::size_t i = 0; i < rec.numbers.size(); ++i) {
      extra["numbers"][mission->policies->numbers[i].name] = rec.numbers[i].to_double();
    }
  }
  for (int m : rec.messages) {
    extra["messages"].push_back({{"from", op.message(m).from}, {"text", op.message(m).text}});
  }
  for (int m : rec.answers) extra["answered"].push_back(op.message(m).from);
  t.extra = std::move(extra);
}

Simulation::Simulation(const MissionModel& mission, const SimConfig& config)
    : impl_(std::make_unique<Impl>(mission, config, result_)) {}

Simulation::~Simulation() = default;

void Simulation::add_monitor(std::unique_ptr<Monitor> monitor) {
  impl_->monitors.push_back(std::move(monitor));
}

void Simulation::set_scenario(Scenario* scenario) {
  impl_->scenario = scenario;
}

World& Simulation::world() {
  return impl_->world;
}
Robot& Simulation::robot() {
  return impl_->robot;
}
double Simulation::time_s() const {
  return impl_->tick / impl_->config.tree_hz;
}

bool Simulation::step() {
  if (finished_) return false;
  Impl& s = *impl_;
  SimTick rec;
  rec.tick = ++s.tick;
  rec.time_s = (s.tick - 1) / s.config.tree_hz;
  NumberOrders thresholds;
  s.apply_orders(s.op.due_orders(rec.time_s, &thresholds));
  s.apply_numbers(thresholds);
  if (s.scenario) {
    ScenarioContext context{s.world, s.robot, s.known, rec.time_s};
    s.scenario->begin_tick(rec.tick, context);
  }
  std::vector<int> in_view = s.sensor.sense(s.world, s.robot, rec.time_s, s.detection);
  for (int i : in_view) {
    if (!s.known[static_cast<std::size_t>(i)]) rec.sighted.push_back(i);
    s.known[static_cast<std::size_t>(i)] = true;
    s.last_seen_s[static_cast<std::size_t>(i)] = rec.time_s;
  }
  int door = s.door_in_the_way();
  s.fact_model.derive(s.world, s.known, door >= 0 ? std::vector<int>{door} : std::vector<int>{},
                      s.facts);
  rec.numbers = s.measurements.measure({s.world, s.robot, s.known, rec.time_s}, s.fact_model);
  if (!rec.numbers.empty()) s.facts = s.evaluator.with_numbers(std::move(s.facts), rec.numbers);
  if (s.scenario) s.scenario->adjust_facts(rec.tick, s.facts);
  rec.facts = s.facts;
  rec.evaluation = s.evaluator.evaluate(s.facts);
  rec.move_forbidden = s.move_forbidden = s.motion_forbidden(rec.evaluation.status);
  rec.pose = {s.robot.floor(), s.robot.position(), s.robot.heading(), s.robot.speed()};

  SkillEnv env{s.world,          s.robot,      s.graph, s.sensor, s.fact_model,  s.op,
               *s.mission->tree, s.before,     s.known, in_view,  s.last_seen_s, door,
               rec.time_s,       &rec.messages};
  s.before = s.state;
  s.skills.begin_tick();
  s.oracle.begin(&env, &s.before, rec.tick, s.scenario);
  bt::TickInput input{&rec.facts, &rec.evaluation.status, &s.oracle};
  s.executor.tick(s.state, input, s.tick_result);
  const bt::TickResult& tr = s.tick_result;
  for (int n : tr.halted) s.skills.halt(n, env);
  s.apply_leaf_sets(tr);
  rec.answers = s.skills.take_answers();
  for (int m : rec.answers) {
    s.apply_orders(s.op.message(m).orders);
    s.apply_numbers(s.op.message(m).numbers);
  }
  for (std::size_t i = 0; i < tr.next_facts.size() && i < s.facts.size(); ++i) {
    if (!s.fact_model.is_sensed(static_cast<int>(i))) s.facts[i] = tr.next_facts[i];
  }
  s.robot.set_drive(s.drive_for(s.skills.drive_request()));
  if (s.recorder) s.record_trace(rec, tr);
  rec.events = tr.events;
  rec.gated = tr.gated;
  rec.halted = tr.halted;
  rec.executing = tr.executing;
  rec.root = tr.root;

  bool completed = bt::is_completed(tr.root) && !s.config.repeat;
  bool out_of_time = s.tick / s.config.tree_hz >= s.config.time_limit_s - 1e-9;
  bool last = !tr.ok() || completed || out_of_time;
  bool scenario_over = !last && s.scenario && s.scenario->stop_after(rec.tick);
  // The record grows with the run: a run that would outgrow the cap stops, saying so.
  const std::string memory_out = last || scenario_over ? "" : s.memory.exceeded();
  std::vector<bool> executing(tr.executing.begin(), tr.executing.end());
  bt::TickView view;
  view.tick = rec.tick;
  view.facts = &rec.facts;
  view.statuses = &rec.evaluation.status;
  view.any_conflict = !rec.evaluation.unresolved.empty();
  view.executing = &executing;
  view.node_status = tr.returned.data();
  view.blackboard =
      s.state.words.data() + s.mission->tree->status_words + s.mission->tree->memory_words;
  view.tick_ended = tr.ok();
  MonitorContext context{rec.tick, rec.time_s, rec.pose, rec.move_forbidden,
                         view,     s.world,    s.robot,  last};
  for (auto& m : s.monitors) m->on_tick(context);
  result_.ticks.push_back(std::move(rec));

  if (!last && !scenario_over && memory_out.empty()) {
    s.run_physics(result_);
    return true;
  }
  finished_ = true;
  SimSummary& sum = result_.summary;
  sum.ending = !tr.ok()        ? Ending::Error
               : completed     ? (tr.root == Status::Success ? Ending::Success : Ending::Failure)
               : scenario_over ? Ending::ScenarioEnd
               : !memory_out.empty() ? Ending::MemoryLimit
                                     : Ending::TimeLimit;
  sum.error = memory_out.empty() ? tr.error : memory_out;
  sum.ticks = s.tick;
  sum.time_s = result_.ticks.back().time_s;
  sum.distance_m = s.robot.odometer_m();
  sum.distance_while_forbidden_m = s.gate_monitor->total_m();
  for (const auto& m : s.monitors) m->outcomes(sum.properties);
  sum.any_violation = std::any_of(sum.properties.begin(), sum.properties.end(), [](const auto& p) {
    return p.verdict == PropertyOutcome::Verdict::Violated;
  });
  result_.objects = s.world.objects();
  for (const auto& d : s.world.doors()) result_.doors.push_back(d.state);
  result_.messages = s.op.messages();
  if (s.recorder) result_.trace = s.recorder->trace();
  return false;
}

SimResult Simulation::run() {
  while (step()) {
  }
  return result_;
}

}  // namespace pdbt::sim

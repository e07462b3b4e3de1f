#include "pdbt/sim/skills.hpp"

#include <cmath>
#include <limits>

#include "geometry.hpp"

namespace pdbt::sim {

namespace {
constexpr double kPickUpTime_s = 1.0;
constexpr double kDefaultWait_s = 1.0;
using bt::Status;
}  // namespace

const char* to_string(SkillKind kind) {
  switch (kind) {
    case SkillKind::None:
      return "none";
    case SkillKind::Navigate:
      return "navigate";
    case SkillKind::OpenDoor:
      return "open_door";
    case SkillKind::PickUp:
      return "pick_up";
    case SkillKind::Wait:
      return "wait";
    case SkillKind::AskOperator:
      return "ask_operator";
    case SkillKind::Sense:
      return "sense";
    case SkillKind::Search:
      return "search";
  }
  return "?";
}

std::optional<SkillKind> parse_skill(std::string_view name) {
  for (SkillKind k :
       {SkillKind::None, SkillKind::Navigate, SkillKind::OpenDoor, SkillKind::PickUp,
        SkillKind::Wait, SkillKind::AskOperator, SkillKind::Sense, SkillKind::Search}) {
    if (name == to_string(k)) return k;
  }
  return std::nullopt;
}

SkillKind default_skill(std::string_view id) {
  for (const char* n : {"MoveTowardsLocation", "MoveTowardsDoor", "MoveTowardsRoom", "MoveTo",
                        "NavigateToPose", "MoveTowardsObject", "MoveOutside"}) {
    if (id == n) return SkillKind::Navigate;
  }
  if (id == "OpenDoor") return SkillKind::OpenDoor;
  if (id == "PickUp") return SkillKind::PickUp;
  if (id == "Wait" || id == "Sleep") return SkillKind::Wait;
  if (id == "HumanInstructions") return SkillKind::AskOperator;
  if (id == "WithinSight") return SkillKind::Sense;
  if (id == "Search" || id == "Scan") return SkillKind::Search;
  return SkillKind::None;
}

std::string port_text(const bt::Tree& tree, const bt::TreeState& state, int node,
                      std::initializer_list<const char*> names) {
  const bt::Node& n = tree.nodes[static_cast<std::size_t>(node)];
  for (const char* name : names) {
    const bt::Port* p = n.port(name);
    if (!p) continue;
    if (!p->is_key) return p->value;
    std::size_t at = static_cast<std::size_t>(tree.status_words + tree.memory_words + p->slot);
    std::int32_t v = state.words[at];
    if (v >= bt::Tree::kStringBase &&
        static_cast<std::size_t>(v - bt::Tree::kStringBase) < tree.strings.size()) {
      return tree.strings[static_cast<std::size_t>(v - bt::Tree::kStringBase)];
    }
    return std::to_string(v);
  }
  return "";
}

Skills::Skills(const bt::Tree& tree, const std::map<std::string, SkillKind>& overrides)
    : tree_(&tree), kinds_(tree.nodes.size(), SkillKind::None), nodes_(tree.nodes.size()) {
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    if (!tree.nodes[i].is_leaf()) continue;
    auto it = overrides.find(tree.nodes[i].id);
    kinds_[i] = it != overrides.end() ? it->second : default_skill(tree.nodes[i].id);
  }
}

Status Skills::tick(int node, bool fresh, SkillEnv& env) {
  switch (kind(node)) {
    case SkillKind::Navigate:
      return navigate(node, fresh, env);
    case SkillKind::OpenDoor:
      return open_door(node, fresh, env);
    case SkillKind::PickUp:
      return pick_up(node, fresh, env);
    case SkillKind::Wait:
      return wait(node, fresh, env);
    case SkillKind::AskOperator:
      return ask_operator(node, fresh, env);
    case SkillKind::Sense:
      return sense(node, env);
    case SkillKind::Search:
      return search(node, fresh, env);
    case SkillKind::None:
      break;
  }
  return Status::Success;
}

void Skills::halt(int node, SkillEnv& env) {
  if (kind(node) == SkillKind::Navigate || nodes_[static_cast<std::size_t>(node)].approaching) {
    env.robot.clear_goal();
  }
  nodes_[static_cast<std::size_t>(node)] = NodeState{};
}

std::vector<int> Skills::take_answers() {
  std::vector<int> out;
  out.swap(answers_);
  return out;
}

namespace {

// Points around an object from which it is within reach (for objects near walls).
std::vector<NavGoal> around(const ObjectState& o, const SkillEnv& env) {
  std::vector<NavGoal> goals{{o.floor, o.def.at}};
  double r = std::min(0.6, env.robot.def().reach_m * 0.8);
  for (int k = 0; k < 8; ++k) {
    double a = k * M_PI / 4;
    goals.push_back({o.floor, add(o.def.at, {r * std::cos(a), r * std::sin(a)})});
  }
  return goals;
}

// The goals for a target name: a place; else the nearest known object of that class; else the
// object detected last (the thesis's WithinSight "target").
std::vector<NavGoal> resolve_target(const std::string& target, SkillEnv& env) {
  if (auto place = env.world.find_place(target)) {
    if (place->kind != Place::Kind::Object) return env.graph.goals_for(*place);
    return around(env.world.objects()[static_cast<std::size_t>(place->index)], env);
  }
  const auto& objects = env.world.objects();
  double best = std::numeric_limits<double>::infinity(), latest = -1.0;
  int chosen = -1, last = -1;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const ObjectState& o = objects[i];
    if (!env.known[i] || o.removed) continue;
    if (env.last_seen_s[i] > latest) latest = env.last_seen_s[i], last = static_cast<int>(i);
    if (!env.facts.is_a(o.def.ontology_class, target)) continue;
    double d = distance(o.def.at, env.robot.position()) + (o.floor == env.robot.floor() ? 0 : 1e3);
    if (d < best) best = d, chosen = static_cast<int>(i);
  }
  if (chosen < 0) chosen = last;
  if (chosen < 0) return {};
  return around(objects[static_cast<std::size_t>(chosen)], env);
}

// The named door; else the door in the way; else the nearest closed door in reach.
int door_to_open(const std::string& name, SkillEnv& env) {
  if (auto d = env.world.find_door(name)) return *d;
  if (env.robot.nav_status() == NavStatus::BlockedByDoor) return env.robot.blocking_door();
  if (env.door_in_the_way >= 0 && env.world.door_blocks(env.door_in_the_way)) {
    return env.door_in_the_way;
  }
  double best = env.robot.def().reach_m;
  int found = -1;
  for (std::size_t i = 0; i < env.world.doors().size(); ++i) {
    const DoorStateRt& d = env.world.doors()[i];
    if (d.floor != env.robot.floor() || d.state == DoorState::Open) continue;
    double dist = point_segment_distance(env.robot.position(), d.def->from, d.def->to);
    if (dist <= best) best = dist, found = static_cast<int>(i);
  }
  return found;
}

double door_distance(const SkillEnv& env, int door) {
  const DoorStateRt& d = env.world.doors()[static_cast<std::size_t>(door)];
  if (d.floor != env.robot.floor()) return std::numeric_limits<double>::infinity();
  return point_segment_distance(env.robot.position(), d.def->from, d.def->to);
}

}  // namespace

Status Skills::navigate(int node, bool fresh, SkillEnv& env) {
  if (fresh || env.robot.nav_status() == NavStatus::Idle) {
    std::string target = port_text(*tree_, env.state, node,
                                   {"target", "location", "goal", "door", "room", "object"});
    if (target.empty()) target = tree_->nodes[static_cast<std::size_t>(node)].name;
    auto goals = resolve_target(target, env);
    if (goals.empty()) return Status::Failure;
    env.robot.set_goal(target, goals);
  }
  switch (env.robot.nav_status()) {
    case NavStatus::Arrived:
      return Status::Success;
    case NavStatus::Moving:
      request(DriveRequest::Follow);
      return Status::Running;
    default:
      return Status::Failure;
  }
}

Status Skills::open_door(int node, bool fresh, SkillEnv& env) {
  NodeState& s = nodes_[static_cast<std::size_t>(node)];
  if (fresh) {
    s = NodeState{};
    s.door = door_to_open(port_text(*tree_, env.state, node, {"door", "target"}), env);
    if (s.door < 0) return Status::Failure;
    const DoorStateRt& d = env.world.doors()[static_cast<std::size_t>(s.door)];
    if (d.state == DoorState::Locked) return Status::Failure;
    if (d.state == DoorState::Open) return Status::Success;
    s.duration_s = d.def->open_time_s;
    s.started_s = -1.0;
    if (door_distance(env, s.door) > env.robot.def().reach_m) {
      s.approaching = true;
      env.robot.set_goal(d.def->name, env.graph.goals_for(*env.world.find_place(d.def->name)));
    }
  }
  if (s.door < 0) return Status::Failure;  // a fresh failure overruled (replay): no door
  if (s.approaching) {
    if (env.robot.nav_status() == NavStatus::Moving) {
      request(DriveRequest::Approach);
      return Status::Running;
    }
    s.approaching = false;
    env.robot.clear_goal();
    if (door_distance(env, s.door) > env.robot.def().reach_m) return Status::Failure;
  }
  if (s.started_s < 0) s.started_s = env.time_s;
  if (env.time_s + 1e-9 < s.started_s + s.duration_s) return Status::Running;
  env.world.set_door_open(s.door, true);
  return Status::Success;
}

Status Skills::pick_up(int node, bool fresh, SkillEnv& env) {
  NodeState& s = nodes_[static_cast<std::size_t>(node)];
  if (fresh) {
    s = NodeState{};
    s.started_s = env.time_s;
    std::string name = port_text(*tree_, env.state, node, {"object", "target"});
    std::string cls = port_text(*tree_, env.state, node, {"targetTag", "class"});
    if (!env.world.find_object(name)) cls = cls.empty() ? name : cls, name.clear();
    double best = std::numeric_limits<double>::infinity();
    const auto& objects = env.world.objects();
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const ObjectState& o = objects[i];
      if (!env.known[i] || !o.present(env.time_s) || o.floor != env.robot.floor()) continue;
      if (!name.empty() ? o.def.name != name
                        : (!cls.empty() && !env.facts.is_a(o.def.ontology_class, cls))) {
        continue;
      }
      double d = distance(o.def.at, env.robot.position()) - o.def.radius_m;
      if (d <= env.robot.def().reach_m && d < best) best = d, s.object = static_cast<int>(i);
    }
  }
  // Also when a fresh failure was overruled (a replay forced RUNNING): nothing to pick up.
  if (s.object < 0) return Status::Failure;
  if (env.time_s + 1e-9 < s.started_s + kPickUpTime_s) return Status::Running;
  env.world.objects()[static_cast<std::size_t>(s.object)].removed = true;
  return Status::Success;
}

Status Skills::wait(int node, bool fresh, SkillEnv& env) {
  NodeState& s = nodes_[static_cast<std::size_t>(node)];
  if (fresh) {
    s = NodeState{};
    s.started_s = env.time_s;
    s.duration_s = kDefaultWait_s;
    std::string sec = port_text(*tree_, env.state, node, {"seconds", "duration_s", "duration"});
    std::string ms = port_text(*tree_, env.state, node, {"msec"});
    if (!sec.empty())
      s.duration_s = std::atof(sec.c_str());
    else if (!ms.empty())
      s.duration_s = std::atof(ms.c_str()) / 1000.0;
  }
  return env.time_s + 1e-9 < s.started_s + s.duration_s ? Status::Running : Status::Success;
}

Status Skills::ask_operator(int node, bool fresh, SkillEnv& env) {
  NodeState& s = nodes_[static_cast<std::size_t>(node)];
  if (fresh || s.message < 0) {
    s = NodeState{};
    const bt::Node& n = tree_->nodes[static_cast<std::size_t>(node)];
    std::vector<std::string> names;
    for (const std::string& x : {n.name, n.id, n.path}) {
      if (!x.empty()) names.push_back(x);
    }
    s.message = env.op.send(
        node, names, port_text(*tree_, env.state, node, {"message", "text", "msg"}), env.time_s);
    if (env.messages_sent) env.messages_sent->push_back(s.message);
  }
  const Message& m = env.op.message(s.message);
  if (!m.answer_at_s || env.time_s + 1e-9 < *m.answer_at_s) return Status::Running;
  answers_.push_back(s.message);
  Status outcome = m.outcome;
  s.message = -1;
  return outcome;
}

Status Skills::search(int node, bool fresh, SkillEnv& env) {
  NodeState& s = nodes_[static_cast<std::size_t>(node)];
  if (fresh) {
    s = NodeState{};
    s.started_s = env.time_s;
    s.duration_s = 2 * M_PI / env.robot.def().max_turn_rate_radps;
  }
  if (env.time_s + 1e-9 >= s.started_s + s.duration_s) return Status::Success;
  request(DriveRequest::Turn);
  return Status::Running;
}

Status Skills::sense(int node, SkillEnv& env) const {
  std::string target =
      port_text(*tree_, env.state, node, {"targetTag", "target", "class", "object"});
  for (int i : env.in_view) {
    const ObjectState& o = env.world.objects()[static_cast<std::size_t>(i)];
    if (o.def.name == target || env.facts.is_a(o.def.ontology_class, target))
      return Status::Success;
  }
  if (auto door = env.world.find_door(target)) {
    return env.sensor.door_in_view(env.world, env.robot, *door) ? Status::Success : Status::Failure;
  }
  if (auto place = env.world.find_place(target); place && place->kind == Place::Kind::Waypoint) {
    return env.sensor.in_view(env.world, env.robot, place->floor, place->at) ? Status::Success
                                                                             : Status::Failure;
  }
  return Status::Failure;
}

}  // namespace pdbt::sim

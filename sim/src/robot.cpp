#include "pdbt/sim/robot.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>

#include "geometry.hpp"

namespace pdbt::sim {

namespace {
// No progress of this much (m) towards the goal for kStuckAfter_s means the robot is stuck.
constexpr double kProgress_m = 0.05;
constexpr double kStuckAfter_s = 4.0;
}  // namespace

const char* to_string(NavStatus status) {
  switch (status) {
    case NavStatus::Idle:
      return "idle";
    case NavStatus::Moving:
      return "moving";
    case NavStatus::Arrived:
      return "arrived";
    case NavStatus::BlockedByDoor:
      return "blocked-by-door";
    case NavStatus::Unreachable:
      return "unreachable";
    case NavStatus::Stuck:
      return "stuck";
  }
  return "?";
}

Robot::Robot(World& world, const NavGraph& graph, const RobotDef& def)
    : world_(&world), graph_(&graph), def_(&def), heading_(def.heading_rad) {
  Place start = world.find_place(def.start).value_or(Place{});
  floor_ = start.floor;
  b2BodyDef body_def;
  body_def.type = b2_dynamicBody;
  body_def.fixedRotation = true;
  body_def.position.Set(static_cast<float>(start.at.x), static_cast<float>(start.at.y));
  body_ = world.physics().CreateBody(&body_def);
  b2CircleShape circle;
  circle.m_radius = static_cast<float>(def.radius_m);
  b2FixtureDef fixture;
  fixture.shape = &circle;
  fixture.density = static_cast<float>(def.mass_kg / (M_PI * def.radius_m * def.radius_m));
  fixture.friction = 0.0f;
  fixture.filter.categoryBits = World::category(floor_);
  fixture.filter.maskBits = World::category(floor_);
  fixture.userData.pointer = static_cast<std::uintptr_t>(FixtureKind::Robot);
  body_->CreateFixture(&fixture);
  last_position_ = start.at;
}

Vec2 Robot::position() const {
  if (climbing_) {
    double t = climbing_->progress_m / world_->def().stairs[climbing_->stairs].length_m;
    return add(climbing_->from, scale(sub(climbing_->to, climbing_->from), std::min(t, 1.0)));
  }
  b2Vec2 p = body_->GetPosition();
  return {p.x, p.y};
}

Vec2 Robot::velocity() const {
  if (climbing_) {
    Vec2 d = sub(climbing_->to, climbing_->from);
    return scale(d, climbing_->speed / std::max(norm(d), 1e-9));
  }
  b2Vec2 v = body_->GetLinearVelocity();
  return {v.x, v.y};
}

double Robot::speed() const {
  return norm(velocity());
}

void Robot::set_goal(const std::string& name, const std::vector<NavGoal>& goals) {
  goal_name_ = name;
  goals_ = goals;
  replan();
}

void Robot::clear_goal() {
  goal_name_.clear();
  goals_.clear();
  path_.reset();
  status_ = NavStatus::Idle;
}

void Robot::replan() {
  if (goals_.empty()) return;
  if (climbing_) {
    // The stairs are left only at their other end: the climb ends first, then plans (climb()).
    path_.reset();
    status_ = NavStatus::Moving;
    return;
  }
  path_ = graph_->plan(floor_, position(), goals_);
  next_ = 1;
  blocking_door_ = -1;
  since_progress_s_ = 0;
  if (!path_) {
    status_ = NavStatus::Unreachable;
    return;
  }
  status_ = NavStatus::Moving;
  if (next_ >= path_->steps.size()) {
    status_ = NavStatus::Arrived;
  } else if (path_->steps[next_].via == Via::Stairs) {
    // Planned from the stairs' end (the climb that reached it was replanned): climb at once,
    // since a climb starts only where a step enters the stairs.
    next_ = 0;
    advance_waypoint();
  }
  best_remaining_m_ = remaining_m();
}

int Robot::next_door() const {
  if (!path_) return -1;
  for (std::size_t i = next_; i < path_->steps.size(); ++i) {
    if (path_->steps[i].via == Via::Door) return path_->steps[i].index;
  }
  return -1;
}

double Robot::remaining_m() const {
  if (!path_ || next_ >= path_->steps.size()) return 0.0;
  double d = distance(position(), path_->steps[next_].at);
  for (std::size_t i = next_ + 1; i < path_->steps.size(); ++i) {
    const PathStep& s = path_->steps[i];
    if (s.via == Via::Door && world_->door_blocks(s.index)) break;
    d += s.via == Via::Stairs ? world_->def().stairs[s.index].length_m
                              : distance(path_->steps[i - 1].at, s.at);
  }
  return d;
}

void Robot::advance_waypoint() {
  ++next_;
  if (next_ >= path_->steps.size()) {
    status_ = NavStatus::Arrived;
    return;
  }
  const PathStep& s = path_->steps[next_];
  if (s.via == Via::Door && world_->door_blocks(s.index)) {
    status_ = NavStatus::BlockedByDoor;
    blocking_door_ = s.index;
  } else if (s.via == Via::Stairs) {
    const PathStep& from = path_->steps[next_ - 1];
    climbing_ = Climb{s.index, from.floor, s.floor, from.at, s.at, 0.0, speed()};
    body_->SetEnabled(false);
  }
}

void Robot::command(Vec2 desired, double dt, double accel) {
  Vec2 v = velocity();
  Vec2 dv = sub(desired, v);
  double limit = accel * dt, len = norm(dv);
  if (len > limit) dv = scale(dv, limit / len);
  Vec2 next = add(v, dv);
  body_->SetLinearVelocity({static_cast<float>(next.x), static_cast<float>(next.y)});
}

void Robot::follow(double dt) {
  if (status_ == NavStatus::BlockedByDoor && !world_->door_blocks(blocking_door_)) {
    status_ = NavStatus::Moving;
    blocking_door_ = -1;
  }
  while (status_ == NavStatus::Moving && !climbing_ &&
         distance(position(), path_->steps[next_].at) < def_->arrival_tolerance_m) {
    advance_waypoint();
  }
  if (climbing_) return climb(dt);
  if (status_ != NavStatus::Moving) return command({0, 0}, dt, def_->max_accel_mps2);
  Vec2 to = sub(path_->steps[next_].at, position());
  double speed = std::min(def_->max_speed_mps, std::sqrt(2 * def_->max_accel_mps2 * remaining_m()));
  command(scale(to, speed / std::max(norm(to), 1e-9)), dt, def_->max_accel_mps2);
}

void Robot::climb(double dt) {
  Climb& c = *climbing_;
  double target = drive_ == Drive::Follow ? def_->max_speed_mps : 0.0;
  double accel = drive_ == Drive::EmergencyStop ? def_->max_brake_mps2 : def_->max_accel_mps2;
  c.speed += std::clamp(target - c.speed, -accel * dt, accel * dt);
  c.progress_m += c.speed * dt;
  odometer_m_ += c.speed * dt;
  double length = world_->def().stairs[c.stairs].length_m;
  if (c.progress_m < length) return;
  c.progress_m = length;
  set_floor(c.to_floor);
  body_->SetTransform({static_cast<float>(c.to.x), static_cast<float>(c.to.y)}, 0.0f);
  body_->SetLinearVelocity({0.0f, 0.0f});
  body_->SetEnabled(true);
  last_position_ = c.to;
  climbing_.reset();
  // No path: the goal was cleared or replaced on the stairs (the tree halted the move that
  // climbed them).
  if (!path_) return replan();
  advance_waypoint();
  best_remaining_m_ = remaining_m();
}

void Robot::set_floor(int floor) {
  floor_ = floor;
  b2Fixture* f = body_->GetFixtureList();
  b2Filter filter = f->GetFilterData();
  filter.categoryBits = World::category(floor);
  filter.maskBits = World::category(floor);
  f->SetFilterData(filter);
}

void Robot::before_step(double dt) {
  if (climbing_) return climb(dt);
  if (drive_ == Drive::Follow && path_) return follow(dt);
  if (drive_ == Drive::Velocity) return command(velocity_command_, dt, def_->max_accel_mps2);
  double brake = drive_ == Drive::EmergencyStop ? def_->max_brake_mps2 : def_->max_accel_mps2;
  command({0, 0}, dt, brake);
}

void Robot::after_step(double dt) {
  Vec2 v = velocity();
  double speed_now = norm(v);
  if (drive_ == Drive::Turn) {
    heading_ = wrap_angle(heading_ + def_->max_turn_rate_radps * dt);
  } else if (speed_now > 0.05) {
    double turn = wrap_angle(std::atan2(v.y, v.x) - heading_);
    double limit = def_->max_turn_rate_radps * dt;
    heading_ = wrap_angle(heading_ + std::clamp(turn, -limit, limit));
  }
  if (climbing_) return;
  Vec2 p = position();
  odometer_m_ += distance(p, last_position_);
  last_position_ = p;
  if (status_ != NavStatus::Moving || drive_ != Drive::Follow) {
    since_progress_s_ = 0;
    return;
  }
  double rem = remaining_m();
  if (rem < best_remaining_m_ - kProgress_m) {
    best_remaining_m_ = rem;
    since_progress_s_ = 0;
  } else if ((since_progress_s_ += dt) > kStuckAfter_s) {
    status_ = NavStatus::Stuck;
  }
}

void step_physics(World& world, Robot& robot, double dt) {
  robot.before_step(dt);
  world.physics().Step(static_cast<float>(dt), 8, 3);
  robot.after_step(dt);
}

}  // namespace pdbt::sim

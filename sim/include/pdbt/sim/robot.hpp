#pragma once
// The robot: a Box2D dynamic circle (fixed rotation) on one floor at a time, driven by setting
// its velocity every physics step within bounded acceleration, so contacts with walls and
// closed doors really stop it. It follows a planned path (nav_graph.hpp) and crosses stairs.
#include <optional>
#include <string>

#include "pdbt/sim/nav_graph.hpp"
#include "pdbt/sim/world.hpp"

class b2Body;

namespace pdbt::sim {

/// What navigation towards the current goal is doing.
enum class NavStatus {
  Idle,           // no goal
  Moving,         // on the way
  Arrived,        // within the arrival tolerance of the goal
  BlockedByDoor,  // stopped in front of a closed door on the path (blocking_door())
  Unreachable,    // no path with the current door states
  Stuck,          // no progress for a while (pushed against something)
};
const char* to_string(NavStatus status);

/// How the robot is told to move during the next physics steps.
enum class Drive {
  Follow,         // follow the path to the goal
  Stop,           // brake at max_accel_mps2
  EmergencyStop,  // brake at max_brake_mps2 (the policy gate forbade motion)
  Velocity,       // track velocity_command() at max_accel_mps2 (teleoperation, tests)
  Turn,           // brake to a stop and turn on the spot at max_turn_rate_radps (scanning)
};

class Robot {
 public:
  Robot(World& world, const NavGraph& graph, const RobotDef& def);

  const RobotDef& def() const { return *def_; }
  int floor() const { return floor_; }
  Vec2 position() const;
  Vec2 velocity() const;
  double speed() const;
  double heading() const { return heading_; }
  bool on_stairs() const { return climbing_.has_value(); }
  /// Total distance moved (m), stairs included.
  double odometer_m() const { return odometer_m_; }

  /// Sets the navigation goal (replans when it differs from the current one).
  void set_goal(const std::string& name, const std::vector<NavGoal>& goals);
  void clear_goal();
  const std::string& goal_name() const { return goal_name_; }
  NavStatus nav_status() const { return status_; }
  int blocking_door() const { return blocking_door_; }
  /// True while a path is being followed or waits at a closed door.
  bool has_active_path() const {
    return status_ == NavStatus::Moving || status_ == NavStatus::BlockedByDoor;
  }
  /// The next door on the current path (-1 when none is ahead).
  int next_door() const;
  /// Replans the current goal (after a door opened).
  void replan();

  void set_drive(Drive drive) { drive_ = drive; }
  Drive drive() const { return drive_; }
  void set_velocity_command(Vec2 v) { velocity_command_ = v; }
  Vec2 velocity_command() const { return velocity_command_; }

  /// Applies the drive for one physics step of `dt` seconds (call before b2World::Step) ...
  void before_step(double dt);
  /// ... and accounts for the motion it produced (call after).
  void after_step(double dt);

 private:
  struct Climb {
    int stairs;
    int from_floor, to_floor;
    Vec2 from, to;
    double progress_m = 0;
    double speed = 0;
  };
  void follow(double dt);
  void climb(double dt);
  void command(Vec2 desired, double dt, double accel);
  double remaining_m() const;
  void advance_waypoint();
  void set_floor(int floor);

  World* world_;
  const NavGraph* graph_;
  const RobotDef* def_;
  b2Body* body_ = nullptr;
  int floor_ = 0;
  double heading_ = 0;
  double odometer_m_ = 0;
  Vec2 last_position_;
  Drive drive_ = Drive::Stop;
  Vec2 velocity_command_;
  std::string goal_name_;
  std::vector<NavGoal> goals_;
  std::optional<Path> path_;
  std::size_t next_ = 0;  // index into path_->steps of the step being approached
  NavStatus status_ = NavStatus::Idle;
  int blocking_door_ = -1;
  std::optional<Climb> climbing_;
  double best_remaining_m_ = 0;
  double since_progress_s_ = 0;
};

/// One physics step of `dt` seconds: the robot's drive, Box2D (8 velocity and 3 position
/// iterations), then the robot's accounting.
void step_physics(World& world, Robot& robot, double dt);

}  // namespace pdbt::sim

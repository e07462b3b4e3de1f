#pragma once
// The skills that give leaves their meaning in the physics world. A leaf whose outcome the
// executor leaves open (its binding allows several) asks its skill; the skill acts on the world
// and says what the leaf returns. Default mapping by node ID (the mission may override it):
//   MoveTowardsLocation, MoveTowardsDoor, MoveTowardsRoom, MoveTo, NavigateToPose -> Navigate
//   OpenDoor -> OpenDoor;  PickUp -> PickUp;  Wait, Sleep -> Wait
//   HumanInstructions -> AskOperator;  WithinSight -> Sense;  Search, Scan -> Search
// Ports read (literals or blackboard strings):
//   Navigate: target | location | goal | door | room — a waypoint, door or object name, or an
//             ontology class (the nearest known object of that class); RUNNING while moving,
//             SUCCESS on arrival, FAILURE when blocked by a closed door, unreachable or stuck.
//   OpenDoor: door (optional; default the door in the way — see Simulation — else the nearest
//             closed door within reach). Out of reach, it first approaches the door (motion that
//             stops while motion is forbidden); then RUNNING for the door's open_time_s, then
//             SUCCESS; FAILURE when there is no door, it is locked or cannot be approached.
//   PickUp:   object | target (optional; default the nearest known object in reach, of class
//             targetTag when given); RUNNING for 1 s, then SUCCESS (the object is removed).
//   Wait:     seconds | duration_s | msec (default 1 s); RUNNING until elapsed, then SUCCESS.
//   AskOperator: message | text — sends a message; RUNNING until the operator model answers,
//             then the answer's outcome.
//   Search:   turns on the spot once around (2 pi / max_turn_rate_radps), then SUCCESS.
//   Sense:    targetTag | target | class — SUCCESS when an object of that class (or a
//             subclass), or the named door/waypoint/object, is in view on this tick.
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pdbt/bt/executor.hpp"
#include "pdbt/sim/facts.hpp"
#include "pdbt/sim/operator_model.hpp"
#include "pdbt/sim/robot.hpp"
#include "pdbt/sim/sensor.hpp"

namespace pdbt::sim {

enum class SkillKind { None, Navigate, OpenDoor, PickUp, Wait, AskOperator, Sense, Search };

/// What the skills ask of the drive on this tick (strongest first).
enum class DriveRequest { None, Turn, Approach, Follow };
const char* to_string(SkillKind kind);  // "none", "navigate", "open_door", ...
std::optional<SkillKind> parse_skill(std::string_view name);
/// The default skill of a node ID (None when there is none).
SkillKind default_skill(std::string_view node_id);

/// What a skill may touch during a tick.
struct SkillEnv {
  World& world;
  Robot& robot;
  const NavGraph& graph;
  const Sensor& sensor;
  const FactModel& facts;
  OperatorModel& op;
  const bt::Tree& tree;
  const bt::TreeState& state;              // the state as it was before this tick
  const std::vector<bool>& known;          // known objects
  const std::vector<int>& in_view;         // objects detected on this tick
  const std::vector<double>& last_seen_s;  // per object: time of its last detection, -1: never
  int door_in_the_way = -1;                // the door the Door facts describe on this tick
  double time_s = 0.0;
  std::vector<int>* messages_sent = nullptr;
};

class Skills {
 public:
  Skills(const bt::Tree& tree, const std::map<std::string, SkillKind>& overrides);

  SkillKind kind(int node) const { return kinds_[static_cast<std::size_t>(node)]; }
  /// The outcome leaf `node` wants on this tick; `fresh` when it was not RUNNING before.
  bt::Status tick(int node, bool fresh, SkillEnv& env);
  /// The executor halted `node`: stop what its skill does.
  void halt(int node, SkillEnv& env);
  /// Messages answered since the last call (the simulation applies their orders).
  std::vector<int> take_answers();

  /// Clears the per-tick drive request; after the tick, what the skills asked for.
  void begin_tick() { drive_ = DriveRequest::None; }
  DriveRequest drive_request() const { return drive_; }

 private:
  struct NodeState {
    double started_s = 0.0;
    int door = -1;
    int object = -1;
    int message = -1;
    double duration_s = 0.0;
    bool approaching = false;
  };
  void request(DriveRequest d) { drive_ = std::max(drive_, d); }
  bt::Status navigate(int node, bool fresh, SkillEnv& env);
  bt::Status open_door(int node, bool fresh, SkillEnv& env);
  bt::Status pick_up(int node, bool fresh, SkillEnv& env);
  bt::Status wait(int node, bool fresh, SkillEnv& env);
  bt::Status ask_operator(int node, bool fresh, SkillEnv& env);
  bt::Status search(int node, bool fresh, SkillEnv& env);
  bt::Status sense(int node, SkillEnv& env) const;

  const bt::Tree* tree_;
  std::vector<SkillKind> kinds_;
  std::vector<NodeState> nodes_;
  std::vector<int> answers_;
  DriveRequest drive_ = DriveRequest::None;
};

/// The text of a node's port: its literal, or the string (or integer) in its blackboard entry;
/// empty when the node has none of `names`.
std::string port_text(const bt::Tree& tree, const bt::TreeState& state, int node,
                      std::initializer_list<const char*> names);

}  // namespace pdbt::sim

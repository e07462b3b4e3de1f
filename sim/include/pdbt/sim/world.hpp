#pragma once
// The physical world of one run: a Box2D world holding every floor's walls and doors as static
// bodies (each floor in its own collision category, so floors never interact), the objects
// placed for this run, door states, and line-of-sight queries.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pdbt/sim/world_def.hpp"

class b2World;
class b2Body;

namespace pdbt::sim {

/// What a Box2D fixture belongs to (stored in its user data).
enum class FixtureKind : std::uintptr_t { Wall = 1, Door = 2, Robot = 3 };

/// An object in this run: its definition (position and time already drawn) and state.
struct ObjectState {
  ObjectDef def;
  int floor = 0;
  bool removed = false;  // picked up
  bool present(double time_s) const { return !removed && time_s >= def.appears_at_s; }
};

struct DoorStateRt {
  const DoorDef* def = nullptr;
  int floor = 0;
  DoorState state = DoorState::Closed;
  b2Body* body = nullptr;
};

/// A named place a robot can be sent to: a waypoint, a door (its approach point on the robot's
/// side is chosen by navigation) or an object.
struct Place {
  enum class Kind { Waypoint, Door, Object } kind = Kind::Waypoint;
  int floor = 0;
  Vec2 at;
  int index = -1;  // door or object index for Door and Object
};

class World {
 public:
  /// Builds the bodies of `def` (which must outlive the World) with the run's objects: the
  /// placed ones of the floors plus `extra` (spawned, each with the floor index it is on).
  World(const WorldDef& def, std::vector<ObjectState> extra);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldDef& def() const { return *def_; }
  b2World& physics() { return *physics_; }
  const b2World& physics() const { return *physics_; }

  int floor_count() const { return static_cast<int>(def_->floors.size()); }
  std::optional<int> find_floor(const std::string& name) const;
  /// Collision category of a floor (bit `floor`).
  static std::uint16_t category(int floor) { return static_cast<std::uint16_t>(1u << floor); }

  std::vector<DoorStateRt>& doors() { return doors_; }
  const std::vector<DoorStateRt>& doors() const { return doors_; }
  std::optional<int> find_door(const std::string& name) const;
  /// Opens or closes a door (an open door's body leaves the simulation). Locked stays locked.
  void set_door_open(int door, bool open);
  bool door_blocks(int door) const { return doors_[door].state != DoorState::Open; }

  std::vector<ObjectState>& objects() { return objects_; }
  const std::vector<ObjectState>& objects() const { return objects_; }
  std::optional<int> find_object(const std::string& name) const;

  /// A waypoint, door or object by name.
  std::optional<Place> find_place(const std::string& name) const;

  /// True when the segment a-b on `floor` crosses no wall and no blocking door.
  bool line_of_sight(int floor, Vec2 a, Vec2 b) const;
  /// True when a disc of radius `r` can slide from a to b on `floor`: no wall and no door body
  /// (blocking or not, when `doors_block`) within `r` of the segment (tested with three rays).
  bool corridor_clear(int floor, Vec2 a, Vec2 b, double r, bool doors_block) const;
  /// True when point `p` on `floor` lies inside a wall.
  bool inside_wall(int floor, Vec2 p) const;

 private:
  void build_floor(int index);
  b2Body* make_static_box(int floor, Vec2 a, Vec2 b, double thickness, FixtureKind kind);

  const WorldDef* def_;
  std::unique_ptr<b2World> physics_;
  std::vector<DoorStateRt> doors_;
  std::vector<ObjectState> objects_;
};

}  // namespace pdbt::sim

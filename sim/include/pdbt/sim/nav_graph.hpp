#pragma once
// Route planning over a graph of waypoints, door approach points and stairs (A*). Two nodes
// on one floor are linked when the robot's disc can slide between them without touching a wall
// or any door leaf; a door is crossed only on the edge between its two approach points, and a
// staircase only on the edge between its two waypoints. Plans use the current door states:
// a locked door is impassable, a closed one costs its opening time at full speed extra.
#include <optional>
#include <vector>

#include "pdbt/sim/world.hpp"

namespace pdbt::sim {

/// How a path step is reached from the previous one.
enum class Via { Walk, Door, Stairs };

struct PathStep {
  int floor = 0;
  Vec2 at;
  Via via = Via::Walk;
  int index = -1;  // door index (Via::Door) or stairs index (Via::Stairs)
};

struct Path {
  std::vector<PathStep> steps;  // steps[0] is the start
  double length_m = 0.0;        // walking and climbing distance (m)
};

/// A place to go to on some floor.
struct NavGoal {
  int floor = 0;
  Vec2 at;
};

class NavGraph {
 public:
  /// Builds the static graph of `world` for a robot of `radius_m` (clearance margin included).
  NavGraph(const World& world, double radius_m);

  /// The shortest path from (floor, from) to the nearest of `goals`, or none when no goal is
  /// reachable with the current door states.
  std::optional<Path> plan(int floor, Vec2 from, const std::vector<NavGoal>& goals) const;

  /// The goals that reach `place`: a door's two approach points, otherwise the place itself.
  std::vector<NavGoal> goals_for(const Place& place) const;

  std::size_t node_count() const { return nodes_.size(); }
  std::size_t edge_count() const;

 private:
  struct Node {
    int floor;
    Vec2 at;
  };
  struct Edge {
    int to;
    double length;
    Via via;
    int index;
  };
  void link(int a, int b, Via via, int index);
  double edge_cost(const Edge& e) const;

  const World* world_;
  double clearance_;
  std::vector<Node> nodes_;
  std::vector<std::vector<Edge>> edges_;
  std::vector<int> door_node_;  // first approach node of door d (the second is +1)
};

}  // namespace pdbt::sim

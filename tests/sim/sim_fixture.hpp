#pragma once
// Small worlds shared by the sim tests.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "pdbt/sim/nav_graph.hpp"
#include "pdbt/sim/robot.hpp"
#include "pdbt/sim/world.hpp"
#include "pdbt/sim/world_loader.hpp"

namespace pdbt::sim::test {

// Two rooms split by a wall at x = 4 with a 1 m door (y 1..2); a pillar in the right room.
inline const char* kTwoRooms = R"({
  "floors": [ { "name": "ground",
    "walls": [ { "from_m": [0, 0], "to_m": [8, 0] }, { "from_m": [0, 4], "to_m": [8, 4] },
               { "from_m": [0, 0], "to_m": [0, 4] }, { "from_m": [8, 0], "to_m": [8, 4] },
               { "from_m": [4, 0], "to_m": [4, 1] }, { "from_m": [4, 2], "to_m": [4, 4] },
               { "polygon_m": [[6, 2.8], [6.4, 2.8], [6.4, 3.2], [6, 3.2]] } ],
    "doors": [ { "name": "Door1", "from_m": [4, 1], "to_m": [4, 2], "state": "closed" } ],
    "waypoints": [ { "name": "StartPoint", "at_m": [1, 1.5] }, { "name": "Right", "at_m": [7, 1.5] } ],
    "objects": [ { "name": "Gun", "class": "Weapon", "at_m": [6, 1.5] },
                 { "name": "Behind", "class": "Weapon", "at_m": [7.2, 3.0] },
                 { "name": "Trap", "class": "Boobytrap", "at_m": [2, 3.5], "hidden": true } ] } ],
  "robot": { "radius_m": 0.25, "max_speed_mps": 1.0, "max_accel_mps2": 2.0,
             "sensor": { "fov_rad": 1.5708, "range_m": 6.0 } }
})";

inline WorldDef load(const std::string& text) {
  auto r = load_world_text(text, "test.json");
  if (!r.ok()) {
    ADD_FAILURE() << logic::format(r.diagnostics.front());
    return {};
  }
  return *r.value;
}

/// A world with a robot at its start.
struct Rig {
  explicit Rig(const std::string& text)
      : def(load(text)),
        world(def, {}),
        graph(world, def.robot.radius_m),
        robot(world, graph, def.robot) {}
  void run(double seconds) {
    for (int i = 0; i < static_cast<int>(seconds * 60 + 0.5); ++i) {
      step_physics(world, robot, 1.0 / 60);
    }
  }
  WorldDef def;
  World world;
  NavGraph graph;
  Robot robot;
};

}  // namespace pdbt::sim::test

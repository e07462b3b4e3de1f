// The thesis's route through the house (chapter 3.2) must be feasible in the physics world:
// front door -> hallway -> rooms 1-5 -> stairs -> rooms 6-11, opening closed doors on the way.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "sim_fixture.hpp"

using namespace pdbt::sim;

namespace {
std::string house_text() {
  std::ifstream in(PDBT_SOURCE_DIR "/specs/house_search/world.json");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Drives to `target`, opening doors that block the way; returns the seconds it took or -1.
double go(test::Rig& rig, const std::string& target) {
  rig.robot.set_goal(target, rig.graph.goals_for(*rig.world.find_place(target)));
  rig.robot.set_drive(Drive::Follow);
  for (int step = 0; step < 60 * 120; ++step) {
    if (rig.robot.nav_status() == NavStatus::Arrived) return step / 60.0;
    if (rig.robot.nav_status() == NavStatus::BlockedByDoor) {
      rig.world.set_door_open(rig.robot.blocking_door(), true);
    } else if (rig.robot.nav_status() != NavStatus::Moving) {
      ADD_FAILURE() << target << ": " << to_string(rig.robot.nav_status());
      return -1;
    }
    step_physics(rig.world, rig.robot, 1.0 / 60);
  }
  return -1;
}
}  // namespace

TEST(HouseRoute, ThesisRouteIsFeasible) {
  test::Rig rig(house_text());
  double total = 0;
  for (std::string target : {"FrontDoor", "Hallway", "Room1", "Room2", "Room3", "Room4", "Room5",
                             "Stairs", "Room6", "Room7", "Room8", "Room9", "Room10", "Room11"}) {
    double t = go(rig, target);
    ASSERT_GE(t, 0) << "could not reach " << target;
    total += t;
    auto place = *rig.world.find_place(target);
    EXPECT_EQ(rig.robot.floor(), place.floor) << target;
  }
  EXPECT_EQ(rig.robot.floor(), *rig.world.find_floor("upper"));
  EXPECT_LT(total, 300.0);
  EXPECT_GT(rig.robot.odometer_m(), 60.0);
}

TEST(HouseRoute, GraphLinksEveryRoom) {
  test::Rig rig(house_text());
  EXPECT_GT(rig.graph.edge_count(), rig.graph.node_count());
  for (int i = 1; i <= 11; ++i) {
    std::string room = "Room" + std::to_string(i);
    EXPECT_TRUE(rig.graph.plan(0, {-3, 5}, rig.graph.goals_for(*rig.world.find_place(room))))
        << room;
  }
}

// A goal given while the robot is on the stairs (the tree halted the move that climbed them and
// started another, e.g. the return home on a low battery) is reached: the climb ends on the
// floor it was heading for and the robot plans from there, down the stairs again.
TEST(HouseRoute, GoalSetOnTheStairsIsReachedAfterTheClimb) {
  test::Rig rig(house_text());
  ASSERT_GE(go(rig, "Stairs"), 0);
  rig.robot.set_goal("Room6", rig.graph.goals_for(*rig.world.find_place("Room6")));
  for (int step = 0; step < 60 * 20 && !rig.robot.on_stairs(); ++step) {
    step_physics(rig.world, rig.robot, 1.0 / 60);
  }
  ASSERT_TRUE(rig.robot.on_stairs());
  rig.robot.clear_goal();
  rig.robot.set_drive(Drive::Stop);
  for (int step = 0; step < 60; ++step) step_physics(rig.world, rig.robot, 1.0 / 60);
  ASSERT_GE(go(rig, "StartPoint"), 0);
  EXPECT_EQ(rig.robot.floor(), rig.world.find_place("StartPoint")->floor);
  EXPECT_FALSE(rig.robot.on_stairs());
}

#include <gtest/gtest.h>
#include <cmath>

#include "sim_fixture.hpp"

using namespace pdbt::sim;
using pdbt::sim::test::kTwoRooms;
using pdbt::sim::test::Rig;

TEST(Robot, ClosedDoorStopsItAtTheLeaf) {
  Rig rig(kTwoRooms);
  rig.robot.set_drive(Drive::Velocity);
  rig.robot.set_velocity_command({1.0, 0.0});
  rig.run(6.0);
  // Door leaf face at x = 3.975; radius 0.25; Box2D keeps a few mm of slop.
  EXPECT_LT(rig.robot.position().x, 3.975 - 0.25 + 0.01);
  EXPECT_GT(rig.robot.position().x, 3.975 - 0.25 - 0.02);
}

TEST(Robot, OpenDoorLetsItThrough) {
  Rig rig(kTwoRooms);
  rig.world.set_door_open(*rig.world.find_door("Door1"), true);
  rig.robot.set_drive(Drive::Velocity);
  rig.robot.set_velocity_command({1.0, 0.0});
  rig.run(4.0);
  EXPECT_GT(rig.robot.position().x, 4.3);
}

TEST(Robot, LockedDoorCannotBeOpened) {
  Rig rig(kTwoRooms);
  int door = *rig.world.find_door("Door1");
  rig.world.doors()[door].state = DoorState::Locked;
  rig.world.set_door_open(door, true);
  EXPECT_TRUE(rig.world.door_blocks(door));
}

TEST(Robot, WallStopsIt) {
  Rig rig(kTwoRooms);
  rig.robot.set_drive(Drive::Velocity);
  rig.robot.set_velocity_command({0.0, -1.0});
  rig.run(3.0);
  EXPECT_NEAR(rig.robot.position().y, 0.05 + 0.25, 0.02);
}

TEST(Robot, AccelerationIsBounded) {
  Rig rig(kTwoRooms);
  rig.robot.set_drive(Drive::Velocity);
  rig.robot.set_velocity_command({1.0, 0.0});
  rig.run(0.25);
  EXPECT_NEAR(rig.robot.speed(), 0.5, 0.02);  // 2 m/s^2 for 0.25 s
}

TEST(Robot, EmergencyStopHaltsWithinOneTreeTick) {
  Rig rig(kTwoRooms);
  rig.robot.set_drive(Drive::Velocity);
  rig.robot.set_velocity_command({1.0, 0.0});
  rig.run(1.0);
  ASSERT_NEAR(rig.robot.speed(), 1.0, 1e-3);
  double before = rig.robot.odometer_m();
  rig.robot.set_drive(Drive::EmergencyStop);
  rig.run(0.1);
  EXPECT_LT(rig.robot.speed(), 1e-6);
  EXPECT_LT(rig.robot.odometer_m() - before, 0.06);
}

TEST(Navigation, StopsBeforeClosedDoorAndContinuesWhenOpened) {
  Rig rig(kTwoRooms);
  auto place = *rig.world.find_place("Right");
  rig.robot.set_goal("Right", rig.graph.goals_for(place));
  rig.robot.set_drive(Drive::Follow);
  rig.run(8.0);
  ASSERT_EQ(rig.robot.nav_status(), NavStatus::BlockedByDoor);
  EXPECT_EQ(rig.robot.blocking_door(), *rig.world.find_door("Door1"));
  EXPECT_LT(rig.robot.position().x, 4.0 - 0.25);
  rig.world.set_door_open(rig.robot.blocking_door(), true);
  rig.run(8.0);
  EXPECT_EQ(rig.robot.nav_status(), NavStatus::Arrived);
  EXPECT_LT(std::hypot(rig.robot.position().x - 7, rig.robot.position().y - 1.5), 0.2);
}

TEST(Navigation, LockedDoorMakesTheOtherRoomUnreachable) {
  Rig rig(kTwoRooms);
  rig.world.doors()[0].state = DoorState::Locked;
  rig.robot.set_goal("Right", rig.graph.goals_for(*rig.world.find_place("Right")));
  EXPECT_EQ(rig.robot.nav_status(), NavStatus::Unreachable);
}

TEST(Navigation, DoorTargetIsTheApproachPointOnTheRobotsSide) {
  Rig rig(kTwoRooms);
  auto place = *rig.world.find_place("Door1");
  rig.robot.set_goal("Door1", rig.graph.goals_for(place));
  rig.robot.set_drive(Drive::Follow);
  rig.run(6.0);
  EXPECT_EQ(rig.robot.nav_status(), NavStatus::Arrived);
  EXPECT_NEAR(rig.robot.position().x, 4.0 - 0.6, 0.2);
}

#include <gtest/gtest.h>

#include "pdbt/sim/sensor.hpp"
#include "sim_fixture.hpp"

using namespace pdbt::sim;
using pdbt::sim::test::kTwoRooms;
using pdbt::sim::test::Rig;

namespace {
int object(const Rig& rig, const char* name) {
  return *rig.world.find_object(name);
}
bool sees(const Rig& rig, const char* name) {
  const auto& o = rig.world.objects()[object(rig, name)];
  return Sensor(rig.def.robot.sensor).in_view(rig.world, rig.robot, o.floor, o.def.at);
}
}  // namespace

TEST(Sensor, ClosedDoorOccludesAndOpenDoorDoesNot) {
  Rig rig(kTwoRooms);
  EXPECT_FALSE(sees(rig, "Gun"));
  rig.world.set_door_open(0, true);
  EXPECT_TRUE(sees(rig, "Gun"));
}

TEST(Sensor, WallOccludes) {
  Rig rig(kTwoRooms);
  rig.world.set_door_open(0, true);
  // The wall at x = 4 (y 2..4) hides the object at (7.2, 3) from (1, 1.5)... unless in the cone
  // and in line through the door: it is not.
  EXPECT_FALSE(sees(rig, "Behind"));
}

TEST(Sensor, ObjectOutsideTheConeIsNotSeen) {
  Rig rig(kTwoRooms);
  rig.world.set_door_open(0, true);
  rig.robot.set_drive(Drive::Velocity);
  rig.robot.set_velocity_command({-0.5, 0.0});  // turn around (heading follows motion)
  rig.run(2.0);
  EXPECT_FALSE(sees(rig, "Gun"));
}

TEST(Sensor, ObjectBeyondRangeIsNotSeen) {
  std::string text = kTwoRooms;
  text.replace(text.find("\"range_m\": 6.0"), 14, "\"range_m\": 4.0");
  Rig rig(text);
  rig.world.set_door_open(0, true);
  EXPECT_FALSE(sees(rig, "Gun"));  // 5 m away
}

TEST(Sensor, HiddenObjectIsNeverDetected) {
  Rig rig(kTwoRooms);
  rig.world.set_door_open(0, true);
  Rng rng(1);
  Sensor sensor(rig.def.robot.sensor);
  auto seen = sensor.sense(rig.world, rig.robot, 0.0, rng);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(rig.world.objects()[seen[0]].def.name, "Gun");
}

TEST(Sensor, ObjectAppearsOnlyAtItsTime) {
  Rig rig(kTwoRooms);
  rig.world.set_door_open(0, true);
  rig.world.objects()[object(rig, "Gun")].def.appears_at_s = 5.0;
  Rng rng(1);
  Sensor sensor(rig.def.robot.sensor);
  EXPECT_TRUE(sensor.sense(rig.world, rig.robot, 4.9, rng).empty());
  EXPECT_EQ(sensor.sense(rig.world, rig.robot, 5.0, rng).size(), 1u);
}

TEST(Sensor, DetectionRateMatchesProbabilityAndIsSeeded) {
  std::string text = kTwoRooms;
  text.replace(text.find("\"range_m\": 6.0"), 14,
               "\"range_m\": 6.0, \"detection\": { \"Weapon\": 0.3 }");
  Rig rig(text);
  rig.world.set_door_open(0, true);
  Sensor sensor(rig.def.robot.sensor);
  auto count = [&](std::uint64_t seed) {
    Rng rng(seed);
    int hits = 0;
    for (int i = 0; i < 4000; ++i) hits += sensor.sense(rig.world, rig.robot, 0.0, rng).size();
    return hits;
  };
  int hits = count(7);
  EXPECT_NEAR(hits / 4000.0, 0.3, 0.03);
  EXPECT_EQ(hits, count(7));
  EXPECT_NE(hits, count(8));
}

TEST(Sensor, DoorLeafIsInViewWhenClosed) {
  Rig rig(kTwoRooms);
  EXPECT_TRUE(Sensor(rig.def.robot.sensor).door_in_view(rig.world, rig.robot, 0));
}

// Skills asked to continue an action they never started (a replay forces RUNNING where the
// world made the first tick fail): they must fail, not act on an object or door they never chose.
#include <gtest/gtest.h>

#include "pdbt/bt/executor.hpp"
#include "pdbt/bt/xml.hpp"
#include "pdbt/logic/parser.hpp"
#include "pdbt/sim/facts.hpp"
#include "pdbt/sim/operator_model.hpp"
#include "pdbt/sim/sensor.hpp"
#include "pdbt/sim/skills.hpp"
#include "sim_fixture.hpp"

namespace pdbt::sim {
namespace {

constexpr const char* kTree = R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
  <Sequence><PickUp/><OpenDoor/></Sequence></BehaviorTree></root>)";

struct SkillRig {
  test::Rig rig{test::kTwoRooms};
  logic::PolicySet policies =
      *logic::parse_policy_text("ontology { Object > Weapon, Door, Boobytrap; }", "t.policy").value;
  bt::Tree tree = *bt::build_tree(*bt::load_xml_text(kTree, "t.xml").value).value;
  bt::TreeState state = bt::initial_state(tree);
  Sensor sensor{rig.def.robot.sensor};
  FactModel facts{policies};
  OperatorModel op{OperatorScript{}};
  std::vector<bool> known = std::vector<bool>(rig.world.objects().size(), false);
  std::vector<int> in_view;
  std::vector<double> last_seen = std::vector<double>(rig.world.objects().size(), -1.0);
  SkillEnv env{rig.world, rig.robot, rig.graph, sensor,  facts,    op,
               tree,      state,     known,     in_view, last_seen};

  int node(const std::string& id) const {
    for (std::size_t i = 0; i < tree.nodes.size(); ++i)
      if (tree.nodes[i].id == id) return static_cast<int>(i);
    return -1;
  }
};

TEST(Skills, PickUpContinuedWithoutAChosenObjectFails) {
  SkillRig r;
  Skills skills(r.tree, {});
  ASSERT_GE(r.node("PickUp"), 0);
  EXPECT_EQ(skills.tick(r.node("PickUp"), /*fresh=*/false, r.env), bt::Status::Failure);
  for (const auto& o : r.rig.world.objects()) EXPECT_FALSE(o.removed);
}

TEST(Skills, OpenDoorContinuedWithoutAChosenDoorFails) {
  SkillRig r;
  Skills skills(r.tree, {});
  ASSERT_GE(r.node("OpenDoor"), 0);
  EXPECT_EQ(skills.tick(r.node("OpenDoor"), /*fresh=*/false, r.env), bt::Status::Failure);
}

}  // namespace
}  // namespace pdbt::sim

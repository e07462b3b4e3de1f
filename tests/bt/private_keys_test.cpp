// BT.CPP 4.10 never autoremaps a key that starts with '_' (Blackboard::getEntry and
// createEntryImpl skip IsPrivateKey): a SubTree with _autoremap="true" shares its parent's
// entries except the private ones, which stay its own. A key remapped by a port is shared
// whatever its name.
#include <gtest/gtest.h>

#include "harness.hpp"

namespace pdbt::bt::test {
namespace {

TickResult tick_parent_and_subtree(const std::string& parent_before, const std::string& ports,
                                   const std::string& subtree, const std::string& parent_after) {
  Tree tree = tree_from(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\"><Sequence>" +
      parent_before + "<SubTree ID=\"S\" " + ports + "/>" + parent_after +
      "</Sequence></BehaviorTree><BehaviorTree ID=\"S\">" + subtree + "</BehaviorTree></root>");
  return tick_once(tree);
}

TEST(PrivateKeys, AnAutoremappedSubTreeDoesNotSeeItsParentsPrivateEntry) {
  TickResult r = tick_parent_and_subtree("<Script code=\"_k := 1\"/>", "_autoremap=\"true\"",
                                         "<ScriptCondition code=\"_k == 1\"/>", "");
  EXPECT_FALSE(r.ok());  // _k does not exist in the SubTree: reading it throws
}

TEST(PrivateKeys, AnAutoremappedSubTreeWritesItsPrivateEntryLocally) {
  TickResult r =
      tick_parent_and_subtree("<Script code=\"_k := 1\"/>", "_autoremap=\"true\"",
                              "<Script code=\"_k := 2\"/>", "<ScriptCondition code=\"_k == 1\"/>");
  EXPECT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.root, Status::Success);
}

TEST(PrivateKeys, AnAutoremappedSubTreeSharesItsParentsOtherEntries) {
  TickResult r =
      tick_parent_and_subtree("<Script code=\"k := 1\"/>", "_autoremap=\"true\"",
                              "<Script code=\"k := 2\"/>", "<ScriptCondition code=\"k == 2\"/>");
  EXPECT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.root, Status::Success);
}

TEST(PrivateKeys, APortRemapsToAPrivateKeyOfTheParent) {
  TickResult r =
      tick_parent_and_subtree("<Script code=\"_k := 1\"/>", "x=\"{_k}\"",
                              "<Script code=\"x := 2\"/>", "<ScriptCondition code=\"_k == 2\"/>");
  EXPECT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.root, Status::Success);
}

}  // namespace
}  // namespace pdbt::bt::test

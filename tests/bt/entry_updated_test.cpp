// BT.CPP 4.10's SkipUnlessUpdated, WaitValueUpdate, WasEntryUpdated and UnsetBlackboard: each
// watcher remembers the entry's count of writes it saw last; UnsetBlackboard removes the entry.
#include "harness.hpp"

namespace pdbt::bt::test {
namespace {

// `writes` is a leaf whose SUCCESS runs the script that writes k.
std::string watched(const std::string& watcher, const std::string& control = "Sequence") {
  return "<" + control +
         "><Fallback><Sequence><A name=\"writes\"/><Script code=\"k := 1\"/></Sequence>"
         "<AlwaysSuccess/></Fallback><" +
         watcher + " entry=\"k\"><A name=\"child\"/></" + watcher + "></" + control + ">";
}

TEST(SkipUnlessUpdated, TicksItsChildOnlyAfterTheEntryWasWritten) {
  Harness h(watched("SkipUnlessUpdated"));
  h.set("writes", F);
  EXPECT_EQ(h.tick(), S);  // k does not exist: SKIPPED, which the Sequence passes over
  EXPECT_EQ(h.returned("child"), Status::Idle);
  h.set("writes", S);
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("child"), 1);  // written once since the node last looked
  h.set("writes", F);
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("child"), 0);  // not written again
}

TEST(SkipUnlessUpdated, CountsAWriteOfTheSameValue) {
  Harness h(watched("SkipUnlessUpdated"));
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("child"), 1);
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("child"), 1);  // k := 1 again is a write
}

TEST(SkipUnlessUpdated, KeepsTickingARunningChildWithoutLooking) {
  Harness h(watched("SkipUnlessUpdated"));
  h.set("child", R);
  EXPECT_EQ(h.tick(), R);
  h.set("writes", F).set("child", S);
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("child"), 1);  // no new write, but the child was still running
}

TEST(WaitValueUpdate, ReturnsRunningUntilTheEntryIsWritten) {
  Harness h(watched("WaitValueUpdate", "ReactiveSequence"));  // re-ticks the writer
  h.set("writes", F);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("child"), 0);
  h.set("writes", S);
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("child"), 1);
}

TEST(WasEntryUpdated, SucceedsOncePerWrite) {
  Harness h(
      "<Sequence><Script code=\"k := 1\"/><Fallback><WasEntryUpdated name=\"w\" "
      "entry=\"{k}\"/><AlwaysSuccess/></Fallback><WasEntryUpdated name=\"again\" "
      "entry=\"k\"/></Sequence>");
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.returned("w"), S);
  EXPECT_EQ(h.returned("again"), S);  // each node keeps its own memory
  EXPECT_EQ(h.tick(), S);             // the script wrote k again
  EXPECT_EQ(h.returned("w"), S);
}

TEST(UnsetBlackboard, RemovesTheEntrySoThatReadingItThrows) {
  Harness h(
      "<Sequence><Script code=\"k := 1\"/><UnsetBlackboard key=\"k\"/>"
      "<ScriptCondition code=\"k == 1\"/></Sequence>");
  TickInput in{nullptr, nullptr, &h.oracle};
  h.executor.tick(h.state, in, h.result);
  EXPECT_FALSE(h.result.ok());
}

TEST(UnsetBlackboard, RestartsTheCountOfWritesOfTheEntry) {
  // Each tick removes k and writes it once: the new entry's count is 1 every time (BT.CPP's new
  // Entry starts at 0), so from the third tick on the watcher sees no update.
  Harness h(
      "<Sequence><Fallback><WasEntryUpdated name=\"w\" entry=\"k\"/><AlwaysSuccess/>"
      "</Fallback><UnsetBlackboard key=\"k\"/><Script code=\"k := 1\"/></Sequence>");
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.returned("w"), F);  // k does not exist yet
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.returned("w"), S);  // count 1, seen 0
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.returned("w"), F);  // count 1 again, seen 1
}

// BT.CPP's Blackboard::unset erases only from the SubTree's own storage; a remapped or
// autoremapped key's entry lives in the parent's, so the parent keeps it.
TickResult tick_subtree_unsetting(const std::string& subtree_ports, const std::string& key) {
  Tree tree = tree_from(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\"><Sequence>"
      "<Script code=\"k := 1\"/><SubTree ID=\"S\" " +
      subtree_ports +
      "/><ScriptCondition code=\"k == 1\"/></Sequence></BehaviorTree><BehaviorTree ID=\"S\">"
      "<Sequence><Script code=\"local := 1\"/><UnsetBlackboard key=\"" +
      key + "\"/></Sequence></BehaviorTree></root>");
  return tick_once(tree);
}

TEST(UnsetBlackboard, InsideASubTreeLeavesTheParentsEntryOfARemappedKey) {
  TickResult r = tick_subtree_unsetting("x=\"{k}\"", "x");
  EXPECT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.root, S);
}

TEST(UnsetBlackboard, InsideASubTreeLeavesTheParentsEntryOfAnAutoremappedKey) {
  TickResult r = tick_subtree_unsetting("_autoremap=\"true\"", "k");
  EXPECT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.root, S);
}

TEST(UnsetBlackboard, InsideASubTreeRemovesItsOwnEntry) {
  Tree tree = tree_from(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\">"
      "<SubTree ID=\"S\" x=\"{k}\"/></BehaviorTree><BehaviorTree ID=\"S\"><Sequence>"
      "<Script code=\"own := 1\"/><UnsetBlackboard key=\"own\"/>"
      "<ScriptCondition code=\"own == 1\"/></Sequence></BehaviorTree></root>");
  EXPECT_FALSE(tick_once(tree).ok());  // reading the removed entry throws
}

TEST(UnsetBlackboard, WithoutAKeyIsATickError) {
  Harness h("<UnsetBlackboard/>");
  TickInput in{nullptr, nullptr, &h.oracle};
  h.executor.tick(h.state, in, h.result);
  EXPECT_NE(h.result.error.find("missing input port [key]"), std::string::npos) << h.result.error;
}

TEST(UnsetBlackboard, SucceedsOnAMissingEntry) {
  Harness h("<UnsetBlackboard key=\"nothere\"/>");
  EXPECT_EQ(h.tick(), S);
}

std::string load_error(const std::string& body, BuildOptions options = {}) {
  auto doc = load_xml_text(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">\n" + body + "</BehaviorTree></root>",
      "entry.xml");
  EXPECT_TRUE(doc.ok());
  auto tree = build_tree(*doc.value, options);
  for (const auto& d : tree.diagnostics) {
    if (d.severity == logic::Severity::Error) return logic::format(d);
  }
  return "";
}

TEST(SkipUnlessUpdated, RefusesAMissingEntryPortWhereItIsWritten) {
  const std::string e = load_error("<SkipUnlessUpdated><A/></SkipUnlessUpdated>");
  EXPECT_NE(e.find("entry.xml:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("Missing port 'entry'"), std::string::npos) << e;
}

TEST(WasEntryUpdated, RefusesToWatchAMissionVariable) {
  BuildOptions options;
  options.root_keys = {{"k", 0}};
  const std::string e = load_error("<WasEntryUpdated entry=\"k\"/>", options);
  EXPECT_NE(e.find("watches the mission variable 'k'"), std::string::npos) << e;
}

}  // namespace
}  // namespace pdbt::bt::test

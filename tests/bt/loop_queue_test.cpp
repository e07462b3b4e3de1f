// BT.CPP 4.10's LoopInt, LoopDouble, LoopString and LoopBool: one element per child run into
// `value`, if_empty once the queue is exhausted, literal and blackboard queues, load errors.
#include "harness.hpp"
#include "pdbt/bt/lint.hpp"

namespace pdbt::bt::test {
namespace {

std::string loop(const std::string& kind, const std::string& queue, const std::string& test,
                 const std::string& extra = "") {
  return "<" + kind + " queue=\"" + queue + "\" value=\"{v}\"" + extra +
         "><Fallback><ScriptCondition name=\"hit\" code=\"" + test +
         "\"/><A name=\"a\"/></Fallback></" + kind + ">";
}

// Ticks once without requiring the tick to succeed; returns its error.
std::string tick_error(Harness& h) {
  TickInput in{nullptr, nullptr, &h.oracle};
  h.executor.tick(h.state, in, h.result);
  return h.result.error;
}

TEST(LoopInt, PopsOneElementPerChildRunIntoValue) {
  Harness h(loop("LoopInt", "1;2;3", "v == 2"));
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("a"), 1);  // v = 1
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("a"), 0);  // v = 2
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("a"), 1);  // v = 3
  EXPECT_EQ(h.tick(), S);      // empty: if_empty defaults to SUCCESS
  EXPECT_EQ(h.ticks("hit"), 0);
}

TEST(LoopInt, ReturnsIfEmptyOnceTheQueueIsExhausted) {
  Harness h(loop("LoopInt", "7", "v == 7", " if_empty=\"FAILURE\""));
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.tick(), F);
  EXPECT_EQ(h.tick(), F);  // not refilled: the node was not ticked from IDLE
}

TEST(LoopInt, DoesNotPopWhileTheChildIsRunning) {
  Harness h(
      "<LoopInt queue=\"1;2\" value=\"{v}\"><Sequence><A name=\"a\"/><ScriptCondition "
      "name=\"one\" code=\"v == 1\"/></Sequence></LoopInt>");
  h.set("a", R);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.tick(), R);
  h.set("a", S);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.returned("one"), S);  // still the first element
  EXPECT_EQ(h.tick(), F);           // the second: the child fails, so does the loop
}

TEST(LoopInt, RefillsTheQueueWhenTickedFromIdle) {
  Harness h(
      "<Sequence><LoopInt queue=\"5\" value=\"{v}\"><A name=\"a\"/></LoopInt><A "
      "name=\"b\"/></Sequence>");
  h.set("b", F);
  EXPECT_EQ(h.tick(), R);  // pops 5
  EXPECT_EQ(h.tick(), F);  // empty: SUCCESS, then b fails and the Sequence resets the loop
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("a"), 1);  // 5 again
}

TEST(LoopDouble, WritesRealElements) {
  Harness h(loop("LoopDouble", "0.5;2.5", "v == 2.5"));
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("a"), 1);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("a"), 0);
}

TEST(LoopString, WritesStringElements) {
  Harness h(loop("LoopString", "x;y", "v == 'y'"));
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("a"), 1);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("a"), 0);
}

TEST(LoopBool, WritesBooleansAsOneAndZero) {
  Harness h(loop("LoopBool", "True;0", "v"));
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("a"), 0);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("a"), 1);
}

TEST(LoopInt, ReadsAStringQueueFromTheBlackboardOncePerRun) {
  Harness h(
      "<Sequence><Script code=\"q := '4;5'\"/><LoopInt queue=\"{q}\" value=\"{v}\">"
      "<Fallback><ScriptCondition name=\"hit\" code=\"v == 5\"/><A name=\"a\"/>"
      "</Fallback></LoopInt></Sequence>");
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("a"), 1);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("a"), 0);
  EXPECT_EQ(h.tick(), S);
}

TEST(LoopInt, ThrowsOnAnEmptyBlackboardQueue) {
  // SetBlackboard parses its literal with the converter of the entry's declared type; a Loop's
  // queue port declares none, so BT.CPP leaves the entry empty and the loop throws.
  Harness h(
      "<Sequence><SetBlackboard output_key=\"q\" value=\"7;8\"/><LoopInt queue=\"{q}\" "
      "value=\"{v}\"><A/></LoopInt></Sequence>");
  EXPECT_NE(tick_error(h).find("Any::cast failed because it is empty"), std::string::npos);
}

TEST(LoopInt, ThrowsOnABlackboardQueueThatIsNotAString) {
  Harness h(
      "<Sequence><Script code=\"q := 3\"/><LoopInt queue=\"{q}\" value=\"{v}\"><A/>"
      "</LoopInt></Sequence>");
  EXPECT_NE(tick_error(h).find("port 'queue' must contain"), std::string::npos);
}

TEST(LoopInt, ThrowsOnABlackboardElementThatIsNotAnInteger) {
  Harness h(
      "<Sequence><Script code=\"q := '1;x'\"/><LoopInt queue=\"{q}\" value=\"{v}\"><A/>"
      "</LoopInt></Sequence>");
  EXPECT_NE(tick_error(h).find("Can't convert string [x] to integer"), std::string::npos);
}

TEST(LoopInt, LintCountsItsValuePortAsAWriter) {
  Document doc;
  Harness h(loop("LoopInt", "1;2", "v == 2"));
  for (const auto& f : lint_tree(doc, h.tree, {}))
    ADD_FAILURE() << f.rule << ": " << f.diagnostic.message;  // {v} is written and read
}

std::string load_error(const std::string& body, BuildOptions options = {}) {
  auto doc = load_xml_text(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">\n" + body + "</BehaviorTree></root>",
      "loop.xml");
  EXPECT_TRUE(doc.ok());
  auto tree = build_tree(*doc.value, options);
  for (const auto& d : tree.diagnostics) {
    if (d.severity == logic::Severity::Error) return logic::format(d);
  }
  return "";
}

TEST(LoopInt, RefusesALiteralQueueWithABadElementWhereItIsWritten) {
  const std::string e = load_error("<LoopInt queue=\"1;x\"><A/></LoopInt>");
  EXPECT_NE(e.find("loop.xml:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("Can't convert string [x] to integer"), std::string::npos) << e;
  EXPECT_NE(load_error("<LoopInt queue=\"3000000000\"><A/></LoopInt>").find("out of bound"),
            std::string::npos);
  EXPECT_NE(load_error("<LoopBool queue=\"yes\"><A/></LoopBool>").find("invalid bool"),
            std::string::npos);
  EXPECT_NE(load_error("<LoopInt value=\"{v}\"><A/></LoopInt>").find("needs the port queue"),
            std::string::npos);
}

TEST(LoopDouble, RefusesToWriteAMissionVariable) {
  BuildOptions options;
  options.root_keys = {{"v", 0}};
  const std::string e =
      load_error("<LoopDouble queue=\"0.5\" value=\"{v}\"><A/></LoopDouble>", options);
  EXPECT_NE(e.find("mission variable 'v'"), std::string::npos) << e;
}

}  // namespace
}  // namespace pdbt::bt::test

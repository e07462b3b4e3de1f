// Duration ports (Delay delay_msec, Timeout msec, Sleep msec) read a number of milliseconds in
// [0, 1e9]; anything else, "nan" included (it compares false with both bounds), is a located
// port error, never a tick count converted from a NaN.
#include <gtest/gtest.h>

#include <string>

#include "pdbt/bt/diagnostic_codes.hpp"
#include "pdbt/bt/tree.hpp"
#include "pdbt/bt/xml.hpp"

namespace pdbt::bt {
namespace {

logic::Result<Tree> build(const std::string& body) {
  auto doc = load_xml_text(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">\n" + body + "</BehaviorTree></root>",
      "t.xml");
  EXPECT_TRUE(doc.ok());
  if (!doc.ok()) return {};
  return build_tree(*doc.value);
}

void expect_port_error(const std::string& body, const std::string& port) {
  auto tree = build(body);
  EXPECT_FALSE(tree.ok()) << body;
  ASSERT_FALSE(tree.diagnostics.empty()) << body;
  const auto& d = tree.diagnostics.front();
  EXPECT_EQ(d.code, std::string(codes::kTreePort)) << body;
  EXPECT_EQ(d.location.line, 2) << body;
  EXPECT_NE(d.message.find("port " + port + " must be a duration"), std::string::npos) << d.message;
}

TEST(DurationPort, NotANumberIsALocatedPortError) {
  expect_port_error("<Delay delay_msec=\"nan\"><AlwaysSuccess/></Delay>", "delay_msec");
  expect_port_error("<Timeout msec=\"NAN\"><AlwaysSuccess/></Timeout>", "msec");
  expect_port_error("<Sleep msec=\"-nan\"/>", "msec");
}

TEST(DurationPort, InfinityIsALocatedPortError) {
  expect_port_error("<Delay delay_msec=\"inf\"><AlwaysSuccess/></Delay>", "delay_msec");
}

TEST(DurationPort, TrailingTextIsALocatedPortError) {
  expect_port_error("<Delay delay_msec=\"5 apples\"><AlwaysSuccess/></Delay>", "delay_msec");
  expect_port_error("<Sleep msec=\"100ms\"/>", "msec");
}

TEST(DurationPort, AFiniteDurationIsRoundedUpToTicks) {
  auto tree = build("<Delay delay_msec=\"250\"><AlwaysSuccess/></Delay>");
  ASSERT_TRUE(tree.ok());
  EXPECT_EQ(tree.value->nodes[0].params[0], 3);  // 250 ms at the default 100 ms period
}

}  // namespace
}  // namespace pdbt::bt

// Integer ports (Repeat num_cycles, RetryUntilSuccessful num_attempts, ...) hold a 32-bit value:
// one outside [-2^31, 2^31 - 1] is a located port error, never silently truncated.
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

TEST(IntegerPort, AValueBeyond32BitsIsALocatedPortError) {
  for (const char* cycles : {"4294967297", "2147483648", "-2147483649", "99999999999999999999"}) {
    auto tree =
        build(std::string("<Repeat num_cycles=\"") + cycles + "\"><AlwaysSuccess/></Repeat>");
    EXPECT_FALSE(tree.ok()) << cycles;
    ASSERT_FALSE(tree.diagnostics.empty()) << cycles;
    const auto& d = tree.diagnostics.front();
    EXPECT_EQ(d.code, std::string(codes::kTreePort)) << cycles;
    EXPECT_EQ(d.location.line, 2) << cycles;
    EXPECT_NE(d.message.find("port num_cycles must be an integer in [-2147483648, 2147483647]"),
              std::string::npos)
        << d.message;
  }
}

TEST(IntegerPort, TheLargest32BitValueIsKept) {
  auto tree = build("<Repeat num_cycles=\"2147483647\"><AlwaysSuccess/></Repeat>");
  ASSERT_TRUE(tree.ok());
  EXPECT_EQ(tree.value->nodes[0].params[0], 2147483647);
}

}  // namespace
}  // namespace pdbt::bt

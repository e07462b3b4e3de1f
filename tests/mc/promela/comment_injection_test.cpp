// Names from the mission reach the Promela model only inside comments; none can close the
// comment and put code of its own into the model.
#include <gtest/gtest.h>

#include "mc_fixture.hpp"
#include "pdbt/mc/promela.hpp"

namespace pdbt::mc::test {
namespace {

TEST(PromelaExport, ANodeNameCannotCloseItsCommentAndInjectCode) {
  TestMission m("atoms { a }\nactions { move }\npolicy P1: a -> F move;\n",
                "<Sequence name=\"s */ int evil_node; /*\"><X name=\"L0\"/></Sequence>",
                {{"L0", LeafSpec{"move", bt::kAnyOutcome, "", true, {}}}}, {{"a", Dynamics::Free}},
                {always("p */ int evil_property; /*", "!(a & executing(move))")});
  ASSERT_TRUE(m.ok);
  auto pml = to_promela(m.model->spec(), "title */ int evil_title; /*\n#include </etc/passwd>");
  ASSERT_TRUE(pml.ok());
  const std::string& text = pml.value->text;
  EXPECT_NE(text.find("evil_node"), std::string::npos) << "the name is kept, escaped";
  for (const char* evil : {"*/ int evil_node", "*/ int evil_property", "*/ int evil_title",
                           "\n#include </etc/passwd>"}) {
    EXPECT_EQ(text.find(evil), std::string::npos) << evil << " in\n" << text;
  }
}

}  // namespace
}  // namespace pdbt::mc::test

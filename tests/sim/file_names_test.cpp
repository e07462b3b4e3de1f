// File names made from floor names (sim --svg-out): never a path, never hidden, never equal.
#include <gtest/gtest.h>

#include "pdbt/logic/file_name.hpp"

namespace {

using pdbt::logic::file_names_for;

TEST(FloorFileNames, APathInANameStaysInsideTheFolder) {
  auto names = file_names_for({"../../x", "/etc/passwd", "a\nb"}, ".svg");
  EXPECT_EQ(names, (std::vector<std::string>{"_.._.._x.svg", "_etc_passwd.svg", "a_b.svg"}));
}

TEST(FloorFileNames, KeepsPlainNamesAndNeverStartsWithADot) {
  auto names = file_names_for({"ground", "Upper-2_b.v1", ".hidden", ""}, ".svg");
  EXPECT_EQ(names,
            (std::vector<std::string>{"ground.svg", "Upper-2_b.v1.svg", "_.hidden.svg", "_.svg"}));
}

TEST(FloorFileNames, NamesThatSanitiseAlikeStayDistinct) {
  auto names = file_names_for({"a/b", "a_b", "a?b", "a_b-2"}, ".svg");
  EXPECT_EQ(names, (std::vector<std::string>{"a_b.svg", "a_b-2.svg", "a_b-3.svg", "a_b-2-2.svg"}));
}

}  // namespace

// The one meaning of the environment dynamics (pdbt/bt/dynamics.hpp), value by value.
#include <gtest/gtest.h>

#include "pdbt/bt/dynamics.hpp"

namespace pdbt::bt {
namespace {

using D = Dynamics;

TEST(Dynamics, FreeAndOperatorAllowEveryValueOnEveryTick) {
  for (D d : {D::Free, D::Operator}) {
    for (bool first : {true, false}) {
      for (bool previous : {false, true}) EXPECT_FALSE(forced_value(d, first, previous));
    }
    EXPECT_FALSE(keeps_value(d));
  }
}

TEST(Dynamics, StickyStaysTrueOnceTrue) {
  EXPECT_FALSE(forced_value(D::Sticky, true, true));
  EXPECT_FALSE(forced_value(D::Sticky, false, false));
  EXPECT_EQ(forced_value(D::Sticky, false, true), true);
  EXPECT_TRUE(keeps_value(D::Sticky));
}

TEST(Dynamics, FixedIsChosenOnTheFirstTickAndKept) {
  EXPECT_FALSE(forced_value(D::Fixed, true, false));
  EXPECT_EQ(forced_value(D::Fixed, false, false), false);
  EXPECT_EQ(forced_value(D::Fixed, false, true), true);
  EXPECT_TRUE(keeps_value(D::Fixed));
}

TEST(Dynamics, NeverStartsFalseAndKeepsWhatEffectsMakeIt) {
  EXPECT_EQ(forced_value(D::Never, true, true), false);
  EXPECT_EQ(forced_value(D::Never, false, false), false);
  EXPECT_EQ(forced_value(D::Never, false, true), true);
  EXPECT_TRUE(keeps_value(D::Never));
}

TEST(Dynamics, AllowsIsTheForcedValueOrAnyValue) {
  for (D d : {D::Free, D::Sticky, D::Fixed, D::Operator, D::Never}) {
    for (bool first : {true, false}) {
      for (bool previous : {false, true}) {
        auto forced = forced_value(d, first, previous);
        for (bool next : {false, true})
          EXPECT_EQ(allows(d, first, previous, next), !forced || *forced == next);
      }
    }
  }
}

}  // namespace
}  // namespace pdbt::bt

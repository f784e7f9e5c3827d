#include "topocover/core/heading.h"

#include <gtest/gtest.h>

namespace topocover {
namespace {

TEST(Heading, ParsePrintRoundTrip) {
  for (Heading h : {Heading::kNorth, Heading::kEast, Heading::kSouth, Heading::kWest}) {
    EXPECT_EQ(HeadingFromString(ToString(h)), h);
  }
  EXPECT_EQ(HeadingFromString("e"), Heading::kEast);
  EXPECT_FALSE(HeadingFromString("NE").has_value());
  EXPECT_FALSE(HeadingFromString("").has_value());
  EXPECT_FALSE(HeadingFromString("X").has_value());
}

TEST(Heading, TurnsAndSteps) {
  EXPECT_EQ(TurnedLeft(Heading::kNorth), Heading::kWest);
  EXPECT_EQ(TurnedRight(Heading::kNorth), Heading::kEast);
  EXPECT_EQ(Reversed(Heading::kEast), Heading::kWest);
  EXPECT_EQ(HeadingStep(Heading::kNorth), (CellIndex{0, 1}));
  EXPECT_EQ(HeadingStep(Heading::kWest), (CellIndex{-1, 0}));
  EXPECT_DOUBLE_EQ(HeadingAngle(Heading::kNorth), std::numbers::pi / 2);
}

TEST(Geometry, WrapAngleIsHalfOpen) {
  EXPECT_DOUBLE_EQ(WrapAngle(std::numbers::pi), std::numbers::pi);
  EXPECT_DOUBLE_EQ(WrapAngle(-std::numbers::pi), std::numbers::pi);
  EXPECT_NEAR(WrapAngle(3 * std::numbers::pi / 2), -std::numbers::pi / 2, 1e-12);
}

}  // namespace
}  // namespace topocover

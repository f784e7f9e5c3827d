#include "topocover/khepera/khepera_model.h"

#include <gtest/gtest.h>

#include <numbers>

namespace topocover::khepera {
namespace {

// A 600 x 600 mm box.
KheperaWorld Box() { return BoxWorld(600, 600); }

void Ticks(KheperaModel& m, int ticks) {
  for (int k = 0; k < ticks; ++k) m.Tick();
}

TEST(KheperaModel, SpeedCommandDrivesStraightAndCountsPulses) {
  KheperaModel m(Box(), {300, 100, std::numbers::pi / 2});
  EXPECT_EQ(m.Handle("D,5,5\r"), "d\r\n");
  Ticks(m, 100);  // 1 s at 5 pulses / 10 ms = 500 pulses = 40 mm
  EXPECT_NEAR(m.pose().y, 140, 1e-6);
  EXPECT_NEAR(m.pose().x, 300, 1e-6);
  EXPECT_EQ(m.Handle("H\r"), "h,500,500\r\n");
  EXPECT_EQ(m.Handle("E\r"), "e,5,5\r\n");
}

TEST(KheperaModel, PositionCommandTurnsHalfARoundWithTheTrapezoid) {
  KheperaModel m(Box(), {300, 300, 0});
  // 180 degrees in place: each wheel pi * 52.7 / 2 mm = 1034.6 pulses.
  EXPECT_EQ(m.Handle("C,-1035,1035\r"), "c\r\n");
  EXPECT_EQ(m.Handle("K\r").substr(0, 4), "k,0,");  // not on target yet
  Ticks(m, 2000);
  EXPECT_EQ(m.Handle("H\r"), "h,-1035,1035\r\n");
  EXPECT_EQ(m.Handle("K\r").substr(0, 4), "k,1,");
  EXPECT_NEAR(std::abs(m.pose().theta), std::numbers::pi, 0.01);
}

TEST(KheperaModel, AWallStopsTheBodyWhileTheWheelsSlip) {
  KheperaModel m(Box(), {300, 540, std::numbers::pi / 2});
  m.Handle("D,10,10\r");
  Ticks(m, 200);  // would be 160 mm, but the wall is 60 mm away
  EXPECT_TRUE(m.in_contact());
  EXPECT_LE(m.pose().y, 600 - 27.5 + 1e-6);
  EXPECT_EQ(m.counters()[0], 2000);  // the encoders counted on
}

TEST(KheperaModel, InfraRedSeesTheWallAhead) {
  KheperaModel near_wall(Box(), {300, 560, std::numbers::pi / 2});
  KheperaModel far(Box(), {300, 300, std::numbers::pi / 2});
  const auto a = near_wall.ReadSensors();
  const auto b = far.ReadSensors();
  // Sensors 2 and 3 look ahead: 600 - 560 - 24.5 = 15.5 mm from the wall.
  EXPECT_GT(a[2], 500);
  EXPECT_GT(a[3], 500);
  EXPECT_LT(b[2], 120);
  EXPECT_LT(a[6], 120);  // the back sensors see nothing near
  EXPECT_EQ(KheperaModel::Response(20), 450);
  EXPECT_EQ(KheperaModel::Response(5), 1023);
}

TEST(KheperaModel, BadCommandsGetAnErrorLine) {
  KheperaModel m(Box(), {300, 300, 0});
  EXPECT_EQ(m.Handle("X\r"), "z,Protocol error\r\n");
  EXPECT_EQ(m.Handle("D,1\r"), "z,Protocol error\r\n");
  EXPECT_EQ(m.Handle("D,200,0\r"), "z,Protocol error\r\n");
  EXPECT_EQ(m.Handle("garbage"), "z,Protocol error\r\n");
  EXPECT_EQ(m.Handle("B\r"), "b,5.02,5.01\r\n");
}

TEST(KheperaModel, CountersAreThirtyTwoBit) {
  KheperaModel m(Box(), {300, 300, 0});
  m.Handle("G,2147483640,-2147483640\r");
  m.Handle("D,0,0\r");
  EXPECT_EQ(m.Handle("H\r"), "h,2147483640,-2147483640\r\n");
}

}  // namespace
}  // namespace topocover::khepera

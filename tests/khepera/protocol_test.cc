#include "topocover/khepera/protocol.h"

#include <gtest/gtest.h>

namespace topocover::khepera {
namespace {

TEST(KheperaProtocol, FormatsEveryCommand) {
  EXPECT_EQ(FormatVersion(), "B\r");
  EXPECT_EQ(*FormatSetPosition(1035, -1035), "C,1035,-1035\r");
  EXPECT_EQ(*FormatSetSpeed(5, -5), "D,5,-5\r");
  EXPECT_EQ(FormatReadSpeed(), "E\r");
  EXPECT_EQ(FormatSetCounters(0, 0), "G,0,0\r");
  EXPECT_EQ(FormatReadPosition(), "H\r");
  EXPECT_EQ(*FormatSetProfile(20, 64, 20, 64), "J,20,64,20,64\r");
  EXPECT_EQ(FormatReadStatus(), "K\r");
  EXPECT_EQ(*FormatLed(1, 2), "L,1,2\r");
  EXPECT_EQ(FormatReadSensors(), "N\r");
}

TEST(KheperaProtocol, RefusesOutOfRangeArguments) {
  EXPECT_FALSE(FormatSetSpeed(128, 0).ok());
  EXPECT_FALSE(FormatSetSpeed(0, -128).ok());
  EXPECT_TRUE(FormatSetSpeed(127, -127).ok());
  EXPECT_FALSE(FormatSetPosition(kMaxPositionTarget + 1, 0).ok());
  EXPECT_TRUE(FormatSetPosition(kMaxPositionTarget, -kMaxPositionTarget).ok());
  EXPECT_FALSE(FormatLed(2, 1).ok());
  EXPECT_FALSE(FormatLed(0, 3).ok());
  EXPECT_FALSE(FormatSetProfile(20, 256, 20, 64).ok());
}

TEST(KheperaProtocol, ParsesEveryReply) {
  EXPECT_TRUE(ParseAck("c\r\n", 'C').ok());
  EXPECT_TRUE(ParseAck("d\n", 'D').ok());
  EXPECT_TRUE(ParseAck("g\r", 'G').ok());
  const auto speed = ParseSpeed("e,5,-7\r\n");
  ASSERT_TRUE(speed.ok());
  EXPECT_EQ(speed->left, 5);
  EXPECT_EQ(speed->right, -7);
  const auto pos = ParsePosition("h,-2147483648,2147483647\r\n");
  ASSERT_TRUE(pos.ok());
  EXPECT_EQ(pos->left, -2147483648LL);
  const auto n = ParseSensors("n,0,1,2,3,1023,1000,450,275\r\n");
  ASSERT_TRUE(n.ok());
  EXPECT_EQ((*n)[4], 1023);
  EXPECT_EQ((*n)[7], 275);
  const auto k = ParseStatus("k,0,0,1,0,0,1\r\n");
  ASSERT_TRUE(k.ok());
  EXPECT_EQ((*k)[2], 1);
  const auto b = ParseVersion("b,5.02,5.01\r\n");
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(b->bios, "5.02");
  EXPECT_EQ(b->protocol, "5.01");
}

TEST(KheperaProtocol, MalformedRepliesAreErrorsNotCrashes) {
  EXPECT_FALSE(ParseAck("", 'C').ok());
  EXPECT_FALSE(ParseAck("d\r\n", 'C').ok());                // another command's reply
  EXPECT_FALSE(ParseSpeed("e,5\r\n").ok());                 // too few
  EXPECT_FALSE(ParseSpeed("e,5,6,7\r\n").ok());             // too many
  EXPECT_FALSE(ParseSpeed("e,5,x\r\n").ok());               // not a number
  EXPECT_FALSE(ParseSpeed("e5,6\r\n").ok());                // no comma
  EXPECT_FALSE(ParsePosition("h,1,99999999999\r\n").ok());  // beyond 32 bits
  EXPECT_FALSE(ParseSensors("n,0,1,2,3,4,5,6\r\n").ok());
  EXPECT_FALSE(ParseSensors("n,0,1,2,3,4,5,6,1024\r\n").ok());
  EXPECT_FALSE(ParseSensors("n,0,1,2,3,4,5,6,-1\r\n").ok());
  EXPECT_FALSE(ParseSensors("z,garbage\x01\xff").ok());
  EXPECT_FALSE(ParseVersion("b,5.02\r\n").ok());
  const auto e = ParseSpeed("e,5,x\r\n");
  EXPECT_NE(e.error().message.find("e,5,x"), std::string::npos);  // names the reply
}

TEST(KheperaProtocol, ParsesCommandsForTheEmulator) {
  const auto c = ParseCommand("C,1035,-1035\r\n");
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->letter, 'C');
  EXPECT_EQ(c->args, (std::vector<std::int64_t>{1035, -1035}));
  EXPECT_TRUE(ParseCommand("N\r").ok());
  EXPECT_TRUE(ParseCommand("N\n").ok());
  EXPECT_FALSE(ParseCommand("n\r").ok());
  EXPECT_FALSE(ParseCommand("D,1,a\r").ok());
  EXPECT_FALSE(ParseCommand("").ok());
}

}  // namespace
}  // namespace topocover::khepera

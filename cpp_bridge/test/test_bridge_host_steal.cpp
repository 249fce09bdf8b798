// gtest: the steal-time reading of the live node (src/bridge/host_steal.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "host_steal.hpp"

using safe_teleop_bridge::parseStealMs;
using safe_teleop_bridge::readStealMs;
using safe_teleop_bridge::StealWindow;

namespace {

TEST(BridgeHostSteal, ParsesTheAggregateLine) {
  const std::string stat =
      "cpu  1942099 2500534 548401 1686204 6343 0 23458 20543 0 0\n"
      "cpu0 771615 1246278 266890 1056040 1290 0 10804 10242 0 0\n"
      "intr 1 2 3\n";
  EXPECT_DOUBLE_EQ(parseStealMs(stat, 10.0), 205430.0);
  EXPECT_DOUBLE_EQ(parseStealMs(stat, 1.0), 20543.0);
}

TEST(BridgeHostSteal, MissingColumnOrLineIsNaN) {
  EXPECT_TRUE(std::isnan(parseStealMs("cpu  1 2 3 4 5 6 7\n", 10.0)));  // no steal column
  EXPECT_TRUE(std::isnan(parseStealMs("cpu0 1 2 3 4 5 6 7 8\n", 10.0)));  // no aggregate line
  EXPECT_TRUE(std::isnan(parseStealMs("", 10.0)));
  EXPECT_TRUE(std::isnan(parseStealMs("cpu  a b c d e f g h\n", 10.0)));
}

TEST(BridgeHostSteal, WindowDifference) {
  StealWindow w(5.0);
  EXPECT_TRUE(std::isnan(w.stealMs()));
  w.add(0.0, 100.0);
  EXPECT_TRUE(std::isnan(w.stealMs()));
  w.add(1.0, 130.0);
  EXPECT_DOUBLE_EQ(w.stealMs(), 30.0);
  w.add(5.0, 150.0);
  EXPECT_DOUBLE_EQ(w.stealMs(), 50.0);  // the base at t = 0 is the window's start
  w.add(6.0, 150.0);
  EXPECT_DOUBLE_EQ(w.stealMs(), 20.0);  // base t = 1 (130): the 30 ms before it left the window
  w.add(20.0, 150.0);
  EXPECT_DOUBLE_EQ(w.stealMs(), 0.0);   // only the newest samples count
  w.add(21.0, std::nan(""));            // ignored
  EXPECT_DOUBLE_EQ(w.stealMs(), 0.0);
}

TEST(BridgeHostSteal, ReadsThisMachine) {
  const double a = readStealMs();
  if (std::isnan(a)) GTEST_SKIP() << "no /proc/stat steal column here";
  EXPECT_GE(a, 0.0);
  EXPECT_GE(readStealMs(), a);  // a counter: never decreases
}

}  // namespace

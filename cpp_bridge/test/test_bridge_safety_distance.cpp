// gtest: the live node's per-object safety distance lookup (src/bridge/safety_distance.hpp).
// The grounding names the k-th candidate of an ambiguous phrase "<phrase>#<k>" (k >= 2; the
// answer and the first candidate are "<phrase>"): every candidate of an object is that object,
// so it gets that object's own d_s (e.g. the table's smaller one), not the default.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "safety_distance.hpp"

using safe_teleop_bridge::isPartOf;
using safe_teleop_bridge::ownSafetyDistance;

namespace {

const std::map<std::string, double> kOwn{{"support_surface", 0.01}, {"thermos", 0.02}};

TEST(BridgeSafetyDistance, ExactIdGetsItsOwn) {
  EXPECT_DOUBLE_EQ(ownSafetyDistance(kOwn, "support_surface"), 0.01);
  EXPECT_DOUBLE_EQ(ownSafetyDistance(kOwn, "thermos"), 0.02);
}

TEST(BridgeSafetyDistance, UnknownIdGetsTheDefault) {
  EXPECT_TRUE(std::isnan(ownSafetyDistance(kOwn, "mug")));
  EXPECT_TRUE(std::isnan(ownSafetyDistance(kOwn, "mug#2")));
  EXPECT_TRUE(std::isnan(ownSafetyDistance(kOwn, "")));
}

TEST(BridgeSafetyDistance, CandidateGetsTheObjectsOwn) {
  EXPECT_DOUBLE_EQ(ownSafetyDistance(kOwn, "thermos#1"), 0.02);
  EXPECT_DOUBLE_EQ(ownSafetyDistance(kOwn, "thermos#2"), 0.02);
  EXPECT_DOUBLE_EQ(ownSafetyDistance(kOwn, "thermos#17"), 0.02);
  EXPECT_DOUBLE_EQ(ownSafetyDistance(kOwn, "support_surface#3"), 0.01);
}

TEST(BridgeSafetyDistance, OnlyANumberedSuffixIsACandidate) {
  // not "<name>#<digits>": its own id, nothing else
  EXPECT_TRUE(std::isnan(ownSafetyDistance(kOwn, "thermos#")));
  EXPECT_TRUE(std::isnan(ownSafetyDistance(kOwn, "thermos#a")));
  EXPECT_TRUE(std::isnan(ownSafetyDistance(kOwn, "thermos#2b")));
  EXPECT_TRUE(std::isnan(ownSafetyDistance(kOwn, "thermos2")));
  EXPECT_TRUE(std::isnan(ownSafetyDistance(kOwn, "#2")));
  EXPECT_TRUE(std::isnan(ownSafetyDistance(kOwn, "big_thermos#2")));
}

TEST(BridgeSafetyDistance, AnExactEntryWinsOverTheObjects) {
  const std::map<std::string, double> own{{"thermos", 0.02}, {"thermos#2", 0.04}};
  EXPECT_DOUBLE_EQ(ownSafetyDistance(own, "thermos#2"), 0.04);
  EXPECT_DOUBLE_EQ(ownSafetyDistance(own, "thermos#3"), 0.02);
}

// Replacing or removing "thermos" drops its parts' markers, not those of its candidate
// "thermos#2" (held as "thermos#2#0", ...).
TEST(BridgeObjectParts, PartsOfAnObjectOnly) {
  EXPECT_TRUE(isPartOf("thermos#0", "thermos"));
  EXPECT_TRUE(isPartOf("thermos#12", "thermos"));
  EXPECT_TRUE(isPartOf("thermos#2#0", "thermos#2"));
  EXPECT_FALSE(isPartOf("thermos#2#0", "thermos"));
  EXPECT_FALSE(isPartOf("thermos#", "thermos"));
  EXPECT_FALSE(isPartOf("thermos", "thermos"));
  EXPECT_FALSE(isPartOf("thermos2#0", "thermos"));
  EXPECT_FALSE(isPartOf("big_thermos#0", "thermos"));
}

}  // namespace

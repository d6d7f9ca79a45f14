// The search of mounts on the base's deck (robot_import/mount_search.h): its candidates in their
// documented order and bounds, and its choice among the layouts a stand-in for PlaceTask returns.
#include "robot_import/mount_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "config/problems.h"
#include "scenario/load.h"

namespace mmbench {
namespace {

const Mount kDeck = {0.0, 0.0, 0.35};

// the deck first (towards the wall in 0.1 m steps up to 0.2 m), then each riser of 0.1 to 0.3 m
// with the same offsets from 0: 11 mounts, none repeated, none the first
TEST(DeckMounts, OnTheDeckTowardsTheWallThenOnRisers) {
  const std::vector<Mount> expected = {
      {0, 0.1, 0.35}, {0, 0.2, 0.35}, {0, 0, 0.45}, {0, 0.1, 0.45}, {0, 0.2, 0.45}, {0, 0, 0.55},
      {0, 0.1, 0.55}, {0, 0.2, 0.55}, {0, 0, 0.65}, {0, 0.1, 0.65}, {0, 0.2, 0.65}};
  const std::vector<Mount> mounts = DeckMounts(kDeck);
  ASSERT_EQ(mounts.size(), expected.size());
  for (size_t i = 0; i < mounts.size(); ++i) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(mounts[i][k], expected[i][k], 1e-12) << i << " " << k;
  }
}

class MountArmTest : public ::testing::Test {
 protected:
  // MountArm from the deck with `at` for PlaceTask (its failures: the higher the mount, the more
  // poses reached), recording the mounts asked
  MountedLayout Search(bool search,
                       const std::function<std::optional<TaskLayout>(const Mount&)>& at) {
    return MountArm(kDeck, search, task_, "arm.urdf", [&](const Mount& m, LayoutFailure& failure) {
      asked_.push_back(m);
      std::optional<TaskLayout> l = at(m);
      // the higher, the farther it got
      if (!l) {
        failure = {static_cast<int>(std::lround(m[2] * 100)), 0.1, "reached at " + MountText(m),
                   "it reaches less"};
      }
      return l;
    });
  }
  static TaskLayout Layout(double clearance, double sigma) {
    TaskLayout l;
    l.clearance = clearance;
    l.min_singular = sigma;
    return l;
  }
  const Scenario task_ =
      LoadScenario(std::string(MMBENCH_SOURCE_DIR) + "/scenarios/paper/high_dynamic.yaml");
  std::vector<Mount> asked_;
};

TEST_F(MountArmTest, TheFirstMountKeptWhereTheTaskFits) {
  const MountedLayout r = Search(true, [](const Mount&) { return Layout(0.0, 0.01); });
  EXPECT_EQ(r.mount, kDeck);
  EXPECT_EQ(r.searched, 0);
  EXPECT_TRUE(r.why_moved.empty());
  EXPECT_EQ(asked_.size(), 1u);
}

// the first searched mount clear of the wall and away from a singularity is taken at once
TEST_F(MountArmTest, TheFirstGoodMountOfTheSearchIsTaken) {
  const MountedLayout r = Search(true, [](const Mount& m) -> std::optional<TaskLayout> {
    if (m[2] < 0.5) return std::nullopt;
    return m[1] > 0.05 ? Layout(0.05, 0.08) : Layout(0.05, 0.03);  // (0, 0, 0.55): singular
  });
  EXPECT_NEAR(r.mount[1], 0.1, 1e-12);
  EXPECT_NEAR(r.mount[2], 0.55, 1e-12);
  EXPECT_EQ(r.searched, 7);
  EXPECT_EQ(r.tried, 7);  // none after it
  EXPECT_EQ(asked_.size(), 8u);  // the first, then six to (0, 0.1, 0.55)
  EXPECT_NE(r.why_moved.find("at the world's mount (0, 0, 0.35) it reaches less"),
            std::string::npos)
      << r.why_moved;
}

// without a good one, the best by PlaceTask's measure (clear first, then sigma), its scene
// written again last
TEST_F(MountArmTest, WithoutAGoodMountTheBestIsTakenAndWrittenLast) {
  const MountedLayout r = Search(true, [](const Mount& m) -> std::optional<TaskLayout> {
    if (m[2] < 0.4) return std::nullopt;
    if (m[2] < 0.5) return Layout(0.0, 0.2);                 // in the wall
    if (m[2] < 0.6) return Layout(0.03, 0.01 + 0.1 * m[1]);  // clear, nearly singular
    return Layout(0.03, 0.005);
  });
  EXPECT_NEAR(r.mount[1], 0.2, 1e-12);
  EXPECT_NEAR(r.mount[2], 0.55, 1e-12);
  EXPECT_EQ(r.searched, 8);
  EXPECT_EQ(r.tried, 11);
  ASSERT_EQ(asked_.size(), 13u);  // the first, the 11 searched, the best again
  EXPECT_EQ(asked_.back(), r.mount);
}

TEST_F(MountArmTest, NoMountReachesTheTaskAndTheRefusalNamesTheBestFound) {
  try {
    Search(true, [](const Mount&) -> std::optional<TaskLayout> { return std::nullopt; });
    FAIL() << "not refused";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("arm.urdf"), std::string::npos) << what;
    EXPECT_NE(what.find("nor from any of the 11 mounts searched on the base's deck (up to 0.2 m "
                        "towards the wall, on risers up to 0.3 m)"),
              std::string::npos)
        << what;
    // the highest got farthest in the stand-in: the first of them named
    EXPECT_NE(what.find("Best found, at the mount (0, 0, 0.65) with the task moved 0.1 m: "
                        "reached at (0, 0, 0.65)"),
              std::string::npos)
        << what;
  }
  EXPECT_EQ(asked_.size(), 12u);
}

TEST_F(MountArmTest, AGivenMountIsNotSearched) {
  try {
    Search(false, [](const Mount&) -> std::optional<TaskLayout> { return std::nullopt; });
    FAIL() << "not refused";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("not searched"), std::string::npos) << what;
    EXPECT_NE(what.find("try another --base-mount"), std::string::npos) << what;
  }
  EXPECT_EQ(asked_.size(), 1u);
}

}  // namespace
}  // namespace mmbench

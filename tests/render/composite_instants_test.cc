// The composite's default instants, against spans worked by hand: round, evenly spaced, inside
// the span, and far enough apart to be told apart.
#include <gtest/gtest.h>

#include <vector>

#include "render/composite.h"
#include "render/nice_axis.h"

namespace mmbench {
namespace {

void ExpectInstants(double from, double to, int count, const std::vector<double>& expected) {
  const std::vector<double> got = CompositeInstants(from, to, count);
  ASSERT_EQ(got.size(), expected.size()) << from << " to " << to;
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i], expected[i], 1e-9) << from << " to " << to << ", instant " << i;
  }
}

TEST(CompositeInstantsTest, RoundAndEvenlySpacedOverAnySpan) {
  // the last two seconds of a 30 s run: evenly 28, 28.6663, 29.3327, 29.999 before
  ExpectInstants(28.0, 29.999, 4, {28.0, 28.6, 29.2, 29.8});
  // whole runs of 30 s and 65 s (the paper's), their last state a step before the end
  ExpectInstants(0.0, 29.999, 4, {0.0, 9.0, 18.0, 27.0});
  ExpectInstants(0.0, 64.999, 4, {0.0, 20.0, 40.0, 60.0});
  // a span that starts off the step: the first rounded up, the spacing cut by one step to fit
  ExpectInstants(0.13, 1.2, 3, {0.2, 0.7, 1.2});
  ExpectInstants(0.13, 1.17, 3, {0.2, 0.6, 1.0});
  ExpectInstants(3.0, 4.0, 5, {3.0, 3.25, 3.5, 3.75, 4.0});
  ExpectInstants(0.0, 0.01, 2, {0.0, 0.01});
}

TEST(CompositeInstantsTest, OneInstantIsTheEnd) {
  ExpectInstants(2.0, 7.5, 1, {7.5});
  ExpectInstants(7.5, 7.5, 4, {7.5});  // an empty span
}

TEST(CompositeInstantsTest, InstantsStayInsideTheSpanAndApart) {
  // inside the span, the spacing at least three quarters of the even one (the round step is at
  // most a quarter of it)
  for (const double span : {0.37, 1.0, 2.0, 7.3, 29.999, 64.999, 123.4}) {
    for (int count = 2; count <= 8; ++count) {
      const std::vector<double> t = CompositeInstants(10.0, 10.0 + span, count);
      ASSERT_EQ(t.size(), static_cast<size_t>(count));
      const double even = span / (count - 1);
      EXPECT_GE(t.front(), 10.0 - 1e-9);
      EXPECT_LE(t.back(), 10.0 + span + 1e-9);
      for (int i = 1; i < count; ++i) {
        EXPECT_NEAR(t[i] - t[i - 1], t[1] - t[0], 1e-9);
        EXPECT_GE(t[i] - t[i - 1], 0.75 * even);
      }
    }
  }
}

TEST(NiceStepTest, TheSmallestRoundStepAtLeastTheGiven) {
  EXPECT_DOUBLE_EQ(NiceStep(0.06663), 0.1);
  EXPECT_DOUBLE_EQ(NiceStep(0.1), 0.1);
  EXPECT_DOUBLE_EQ(NiceStep(0.13), 0.2);
  EXPECT_DOUBLE_EQ(NiceStep(2.1666), 5.0);
  EXPECT_DOUBLE_EQ(NiceStep(7.0), 10.0);
  EXPECT_DOUBLE_EQ(NiceStep(20.0), 20.0);
}

}  // namespace
}  // namespace mmbench

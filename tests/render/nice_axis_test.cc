// Round ticks for the viewer's force plot, against ranges worked by hand.
#include "render/nice_axis.h"

#include <gtest/gtest.h>

namespace mmbench {
namespace {

void ExpectAxis(const NiceAxis& a, double lo, double hi, double step, int intervals,
                const char* format) {
  EXPECT_DOUBLE_EQ(a.lo, lo);
  EXPECT_DOUBLE_EQ(a.hi, hi);
  EXPECT_DOUBLE_EQ(a.step, step);
  EXPECT_EQ(a.intervals, intervals);
  EXPECT_EQ(a.format, format);
}

TEST(NiceAxisTest, ForcesReadAsRoundNumbers) {
  // the forces that gave ticks -0.042, 4.5, 9.1 with MuJoCo's own ranges
  ExpectAxis(MakeNiceAxis(-0.042, 18.2, 5), -5.0, 20.0, 5.0, 5, "%.0f");
  ExpectAxis(MakeNiceAxis(0.0, 10.0, 5), 0.0, 10.0, 2.0, 5, "%.0f");
  ExpectAxis(MakeNiceAxis(0.0, 0.37, 5), 0.0, 0.4, 0.1, 4, "%.1f");
  ExpectAxis(MakeNiceAxis(0.0, 88.0, 5), 0.0, 100.0, 20.0, 5, "%.0f");
  ExpectAxis(MakeNiceAxis(0.0, 0.0, 5), 0.0, 1.0, 0.2, 5, "%.1f");  // nothing yet
}

TEST(NiceAxisTest, TheTimeWindowStepsByTwoSeconds) {
  ExpectAxis(MakeNiceAxis(0.0, 10.0, 6), 0.0, 10.0, 2.0, 5, "%.0f");
  ExpectAxis(MakeNiceAxis(13.37, 23.37, 6), 12.0, 24.0, 2.0, 6, "%.0f");
  ExpectAxis(MakeNiceAxis(20.0, 30.0, 6), 20.0, 30.0, 2.0, 5, "%.0f");
}

}  // namespace
}  // namespace mmbench

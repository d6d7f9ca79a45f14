// The discrete filters against independent computations: the Tustin coefficients of
// docs/paper_facts.md#filters, the continuous frequency response at Tustin's warped frequency,
// gain and phase measured by running Step() on sinusoids, and the analytic step responses that a
// zero-order hold reproduces exactly at the sample instants.
#include "controllers/filters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <limits>
#include <new>
#include <ostream>
#include <string>
#include <vector>

#include "support/allocation_counter.h"

namespace mmbench {
namespace {

using Complex = std::complex<double>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

constexpr double kPeriod = 0.008;  // 125 Hz
constexpr Discretization kMethods[] = {Discretization::kTustin, Discretization::kZeroOrderHold};

// w / (s + w)
ContinuousTf LowPass(double w) { return {{w}, {1.0, w}}; }

// the unit-DC 2nd-order Butterworth low-pass at 6 rad/s (docs/paper_facts.md#filters)
ContinuousTf Butterworth() { return {{36.0}, {1.0, 8.485, 36.0}}; }

// G_f1 as the paper prints it
ContinuousTf PrintedGf1() { return {{108.0, 0.0}, {1.0, 8.485, 36.0}}; }

// (s + 2) / (s + 1): a direct feedthrough
ContinuousTf LeadLag() { return {{1.0, 2.0}, {1.0, 1.0}}; }

// 6 / ((s + 1)(s + 2)(s + 3)): third order, unit DC gain
ContinuousTf ThirdOrder() { return {{6.0}, {1.0, 6.0, 11.0, 6.0}}; }

// a polynomial with coefficients in descending powers of x
Complex Descending(const std::vector<double>& p, Complex x) {
  Complex r = 0.0;
  for (double c : p) r = r * x + c;
  return r;
}

// a polynomial with coefficients in ascending powers of x
Complex Ascending(const std::vector<double>& p, Complex x) {
  Complex r = 0.0;
  for (auto c = p.rbegin(); c != p.rend(); ++c) r = r * x + *c;
  return r;
}

// G(j w)
Complex ContinuousResponse(const ContinuousTf& tf, double w) {
  const Complex s(0.0, w);
  return Descending(tf.num, s) / Descending(tf.den, s);
}

// H(e^(j w T)) from the coefficients
Complex DiscreteResponse(const DiscreteFilter& filter, double w) {
  const Complex z_inv = std::exp(Complex(0.0, -w * kPeriod));
  return Ascending(filter.b(), z_inv) / Ascending(filter.a(), z_inv);
}

// Tustin's frequency warping: H(e^(j w T)) = G(j w_a)
double Warped(double w) { return 2.0 / kPeriod * std::tan(w * kPeriod / 2.0); }

// H measured by Step(): drive sin(w k T) until the transient has died out (40 s), then fit
// y(k) = Re(H) sin(w k T) + Im(H) cos(w k T) by least squares over the next 40 s
Complex MeasuredResponse(DiscreteFilter filter, double w) {
  const int settle = 5000, fit = 5000;
  double ss = 0.0, sc = 0.0, cc = 0.0, ys = 0.0, yc = 0.0;
  for (int k = 0; k < settle + fit; ++k) {
    const double s = std::sin(w * k * kPeriod), c = std::cos(w * k * kPeriod);
    const double y = filter.Step(s);
    if (k < settle) continue;
    ss += s * s;
    sc += s * c;
    cc += c * c;
    ys += y * s;
    yc += y * c;
  }
  const double det = ss * cc - sc * sc;
  return {(ys * cc - yc * sc) / det, (yc * ss - ys * sc) / det};
}

// how far DcGain() may be from the exact value, relative: sum(a) is small for slow poles, and
// the rounding of the coefficients is amplified by 1 / sum(a)
double DcTolerance(const DiscreteFilter& filter) {
  double sum = 0.0;
  for (double c : filter.a()) sum += c;
  return 1e-14 / std::abs(sum);
}

// the unit step response of Butterworth(): 1 - e^(-sigma t) (cos(wd t) + sigma/wd sin(wd t))
double ButterworthStep(double t) {
  const double sigma = 8.485 / 2.0, wd = std::sqrt(36.0 - sigma * sigma);
  return 1.0 - std::exp(-sigma * t) * (std::cos(wd * t) + sigma / wd * std::sin(wd * t));
}

TEST(ParseDiscretizationTest, AcceptsTheTwoNamesAndListsThemOtherwise) {
  EXPECT_EQ(ParseDiscretization("tustin"), Discretization::kTustin);
  EXPECT_EQ(ParseDiscretization("zoh"), Discretization::kZeroOrderHold);
  try {
    ParseDiscretization("bilinear");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'bilinear'"), std::string::npos) << what;
    EXPECT_NE(what.find("tustin, zoh"), std::string::npos) << what;
  }
}

TEST(DiscreteFilterTest, TustinCoefficientsMatchFactsSection3) {
  // 108 s / (s^2 + 8.485 s + 36), to the printed 5 digits
  const DiscreteFilter gf1 = DiscreteFilter::FromContinuous(PrintedGf1(), kPeriod);
  ASSERT_EQ(gf1.b().size(), 3u);
  ASSERT_EQ(gf1.a().size(), 3u);
  const double b[] = {0.41759, 0.0, -0.41759}, a[] = {1.0, -1.93216, 0.93438};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(gf1.b()[i], b[i], 5e-6) << "b" << i;
    EXPECT_NEAR(gf1.a()[i], a[i], 5e-6) << "a" << i;
  }

  // w / (s + w): w = 6 is exact in binary, w = 3 to the printed 6 digits
  const DiscreteFilter w6 = DiscreteFilter::FromContinuous(LowPass(6.0), kPeriod);
  EXPECT_NEAR(w6.b()[0], 0.0234375, 1e-15);
  EXPECT_NEAR(w6.b()[1], 0.0234375, 1e-15);
  EXPECT_NEAR(w6.a()[1], -0.953125, 1e-15);
  const DiscreteFilter w3 = DiscreteFilter::FromContinuous(LowPass(3.0), kPeriod);
  EXPECT_NEAR(w3.b()[0], 0.0118577, 5e-8);
  EXPECT_NEAR(w3.b()[1], 0.0118577, 5e-8);
  EXPECT_NEAR(w3.a()[1], -0.976285, 5e-7);
  for (const DiscreteFilter* f : {&gf1, &w6, &w3}) EXPECT_EQ(f->a()[0], 1.0);
}

TEST(DiscreteFilterTest, TustinResponseIsTheContinuousOneAtTheWarpedFrequency) {
  for (const ContinuousTf& tf :
       {LowPass(3.0), Butterworth(), TimesS(Butterworth()), ThirdOrder()}) {
    const DiscreteFilter filter = DiscreteFilter::FromContinuous(tf, kPeriod);
    for (double w : {0.1, 1.0, 6.0, 20.0, 100.0, 300.0}) {
      const Complex expected = ContinuousResponse(tf, Warped(w));
      EXPECT_LT(std::abs(DiscreteResponse(filter, w) - expected),
                1e-9 * std::max(1.0, std::abs(expected)))
          << "w = " << w << " rad/s, den order " << tf.den.size() - 1;
    }
  }
}

TEST(DiscreteFilterTest, StepOnASinusoidHasTheGainAndPhaseOfTheContinuousFilter) {
  for (const ContinuousTf& tf : {LowPass(3.0), Butterworth(), TimesS(Butterworth())}) {
    const DiscreteFilter filter = DiscreteFilter::FromContinuous(tf, kPeriod);
    for (double w : {1.0, 6.0, 20.0, 100.0}) {
      const Complex measured = MeasuredResponse(filter, w);
      const Complex expected = ContinuousResponse(tf, Warped(w));
      EXPECT_LT(std::abs(measured - expected), 1e-9 * std::max(1e-3, std::abs(expected)))
          << "w = " << w << " rad/s: gain " << std::abs(measured) << " vs " << std::abs(expected)
          << ", phase " << std::arg(measured) << " vs " << std::arg(expected);
    }
  }
}

TEST(DiscreteFilterTest, ZeroOrderHoldStepResponseIsExactAtTheSamples) {
  struct Case {
    ContinuousTf tf;
    double (*step)(double t);  // the analytic unit step response
  };
  const Case cases[] = {
      {LowPass(6.0), [](double t) { return 1.0 - std::exp(-6.0 * t); }},
      {LowPass(3.0), [](double t) { return 1.0 - std::exp(-3.0 * t); }},
      {Butterworth(), ButterworthStep},
      {LeadLag(), [](double t) { return 2.0 - std::exp(-t); }},
      {ThirdOrder(),
       [](double t) {
         return 1.0 - 3.0 * std::exp(-t) + 3.0 * std::exp(-2.0 * t) - std::exp(-3.0 * t);
       }},
  };
  for (const Case& c : cases) {
    DiscreteFilter filter =
        DiscreteFilter::FromContinuous(c.tf, kPeriod, Discretization::kZeroOrderHold);
    for (int k = 0; k < 500; ++k) {
      ASSERT_NEAR(filter.Step(1.0), c.step(k * kPeriod), 1e-9)
          << "k = " << k << ", den order " << c.tf.den.size() - 1;
    }
  }
}

TEST(DiscreteFilterTest, TustinStepResponseApproachesTheContinuousOne) {
  // Tustin's step response leads the continuous one by about half a period, so it differs by
  // at most about (T / 2) max |y'|: w T / 2 = 0.024 for w / (s + w) at w = 6, T max|y'| / 2 =
  // 0.011 for the Butterworth low-pass; it settles on the exact DC gain
  struct Case {
    ContinuousTf tf;
    double (*step)(double t);
    double tolerance;
  };
  const Case cases[] = {
      {LowPass(6.0), [](double t) { return 1.0 - std::exp(-6.0 * t); }, 0.025},
      {Butterworth(), ButterworthStep, 0.012},
  };
  for (const Case& c : cases) {
    DiscreteFilter filter = DiscreteFilter::FromContinuous(c.tf, kPeriod);
    EXPECT_NEAR(filter.DcGain(), 1.0, DcTolerance(filter));
    double largest = 0.0;
    for (int k = 0; k < 1250; ++k) {
      largest = std::max(largest, std::abs(filter.Step(1.0) - c.step(k * kPeriod)));
    }
    EXPECT_LT(largest, c.tolerance);
    EXPECT_GT(largest, 1e-4);  // Tustin is not exact at the samples: this checks the check
    EXPECT_NEAR(filter.Step(1.0), 1.0, 1e-12);  // 10 s on
  }
}

TEST(DiscreteFilterTest, ResetGivesTheSteadyStateOfAConstantInput) {
  for (const ContinuousTf& tf : {LowPass(3.0), Butterworth(), PrintedGf1(), LeadLag(), ThirdOrder(),
                                 ContinuousTf{{3.0}, {2.0}}}) {
    for (Discretization method : kMethods) {
      DiscreteFilter filter = DiscreteFilter::FromContinuous(tf, kPeriod, method);
      const double dc = tf.num.back() / tf.den.back();
      EXPECT_NEAR(filter.DcGain(), dc, DcTolerance(filter) * std::max(1.0, std::abs(dc)));
      filter.Reset(2.5);
      for (int k = 0; k < 5; ++k) EXPECT_NEAR(filter.Step(2.5), filter.DcGain() * 2.5, 1e-12);
      filter.Reset();
      for (int k = 0; k < 5; ++k) EXPECT_EQ(filter.Step(0.0), 0.0);
    }
  }
}

TEST(DiscreteFilterTest, StaticGainAndLeadingZerosOfTheNumerator) {
  for (Discretization method : kMethods) {
    DiscreteFilter gain = DiscreteFilter::FromContinuous({{3.0}, {2.0}}, kPeriod, method);
    EXPECT_EQ(gain.b(), std::vector<double>{1.5});
    EXPECT_EQ(gain.a(), std::vector<double>{1.0});
    EXPECT_EQ(gain.Step(2.0), 3.0);

    const DiscreteFilter padded =
        DiscreteFilter::FromContinuous({{0.0, 0.0, 6.0}, {1.0, 6.0}}, kPeriod, method);
    const DiscreteFilter plain = DiscreteFilter::FromContinuous(LowPass(6.0), kPeriod, method);
    EXPECT_EQ(padded.b(), plain.b());
    EXPECT_EQ(padded.a(), plain.a());
  }
}

TEST(DiscreteFilterTest, DefaultIsTheZeroFilter) {
  DiscreteFilter filter;
  EXPECT_EQ(filter.b(), std::vector<double>{0.0});
  EXPECT_EQ(filter.a(), std::vector<double>{1.0});
  EXPECT_EQ(filter.Step(1.0), 0.0);
  EXPECT_EQ(filter.DcGain(), 0.0);
}

TEST(TimesSTest, DerivativeOfTheButterworthLowPass) {
  const ContinuousTf s_g = TimesS(Butterworth());
  EXPECT_EQ(s_g.num, (std::vector<double>{36.0, 0.0}));
  EXPECT_EQ(s_g.den, Butterworth().den);

  // the printed G_f1 is 3 s times the low-pass, so its DC gain is 0 (docs/paper_facts.md#filters)
  for (Discretization method : kMethods) {
    const DiscreteFilter derivative = DiscreteFilter::FromContinuous(s_g, kPeriod, method);
    const DiscreteFilter gf1 = DiscreteFilter::FromContinuous(PrintedGf1(), kPeriod, method);
    EXPECT_NEAR(derivative.DcGain(), 0.0, DcTolerance(derivative));
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_NEAR(gf1.b()[i], 3.0 * derivative.b()[i], 1e-14) << "b" << i;
      EXPECT_NEAR(gf1.a()[i], derivative.a()[i], 1e-14) << "a" << i;
    }
  }
  EXPECT_EQ(TimesS({{0.0}, {1.0, 1.0}}).num, std::vector<double>{0.0});
}

TEST(FrequencyScaledTest, MovesEveryPoleAndZeroByTheScale) {
  // w/(s + w) scaled by 2 is 2w/(s + 2w), up to a common factor
  const ContinuousTf doubled = FrequencyScaled(LowPass(6.0), 2.0);
  EXPECT_DOUBLE_EQ(doubled.num[0] / doubled.den[0], 12.0);
  EXPECT_DOUBLE_EQ(doubled.den[1] / doubled.den[0], 12.0);
  // in general G_scaled(j scale w) = G(j w), for any order, and the DC gain is kept
  for (const ContinuousTf& tf : {Butterworth(), TimesS(Butterworth()), ThirdOrder(), LeadLag()}) {
    for (double scale : {0.25, 3.0}) {
      const ContinuousTf scaled = FrequencyScaled(tf, scale);
      for (double w : {0.0, 0.5, 6.0, 40.0}) {
        const Complex expected = ContinuousResponse(tf, w);
        EXPECT_LT(std::abs(ContinuousResponse(scaled, scale * w) - expected),
                  1e-12 * std::max(1.0, std::abs(expected)))
            << "scale " << scale << ", w " << w;
      }
    }
  }
  EXPECT_THROW(FrequencyScaled(LowPass(6.0), 0.0), std::invalid_argument);
}

TEST(TimesSTest, RejectsAnImproperResult) {
  try {
    TimesS(LeadLag());
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("improper"), std::string::npos) << e.what();
  }
}

// a malformed filter and the words its message must contain
struct BadFilter {
  std::string name;
  ContinuousTf tf;
  double period;
  std::vector<std::string> words;
};

// gtest prints a case by its name
void PrintTo(const BadFilter& bad, std::ostream* os) { *os << bad.name; }

class FromContinuousErrorTest : public ::testing::TestWithParam<BadFilter> {};

TEST_P(FromContinuousErrorTest, ThrowsAndNamesTheProblem) {
  const BadFilter& bad = GetParam();
  for (Discretization method : kMethods) {
    try {
      DiscreteFilter::FromContinuous(bad.tf, bad.period, method);
      ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
      for (const std::string& word : bad.words) {
        EXPECT_NE(std::string(e.what()).find(word), std::string::npos)
            << "'" << word << "' not in: " << e.what();
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryProblem, FromContinuousErrorTest,
    ::testing::Values(
        BadFilter{"Unstable", {{1.0}, {1.0, -1.0}}, kPeriod, {"not stable", "pole 1 + 0i"}},
        BadFilter{"Integrator", {{1.0}, {1.0, 0.0}}, kPeriod, {"not stable", "pole 0 + 0i"}},
        BadFilter{"Oscillator", {{1.0}, {1.0, 0.0, 4.0}}, kPeriod, {"not stable", "2i"}},
        BadFilter{"UnstableComplex", {{5.0}, {1.0, -2.0, 5.0}}, kPeriod, {"not stable", "pole 1 "}},
        BadFilter{"Improper",
                  {{1.0, 0.0, 0.0}, {1.0, 1.0}},
                  kPeriod,
                  {"improper", "degree 2 > degree 1"}},
        BadFilter{"ZeroLeadingCoefficient",
                  {{1.0}, {0.0, 1.0, 1.0}},
                  kPeriod,
                  {"leading coefficient is 0"}},
        BadFilter{"EmptyDen", {{1.0}, {}}, kPeriod, {"den is empty"}},
        BadFilter{"EmptyNum", {{}, {1.0, 1.0}}, kPeriod, {"num is empty"}},
        BadFilter{"NotFinite",
                  {{std::numeric_limits<double>::quiet_NaN()}, {1.0, 1.0}},
                  kPeriod,
                  {"num", "not finite"}},
        BadFilter{"ZeroPeriod", LowPass(6.0), 0.0, {"period", "> 0", "got 0"}},
        BadFilter{"NegativePeriod", LowPass(6.0), -0.008, {"period", "got -0.008"}}),
    [](const ::testing::TestParamInfo<BadFilter>& info) { return info.param.name; });

TEST(FilterBank6Test, FiltersEachAxisIndependently) {
  std::array<ContinuousTf, 6> tfs;
  for (int i = 0; i < 6; ++i) tfs[i] = LowPass(1.0 + i);
  for (Discretization method : kMethods) {
    FilterBank6 bank(tfs, kPeriod, method);
    std::array<DiscreteFilter, 6> alone;
    for (int i = 0; i < 6; ++i) {
      alone[i] = DiscreteFilter::FromContinuous(tfs[i], kPeriod, method);
      EXPECT_EQ(bank.axis(i).a(), alone[i].a()) << "axis " << i;
    }

    // each axis sees only its own input, through its own filter
    for (int k = 0; k < 200; ++k) {
      Vector6 u;
      for (int i = 0; i < 6; ++i) u(i) = std::sin(0.05 * k * (i + 1)) + i;
      const Vector6 y = bank.Step(u);
      for (int i = 0; i < 6; ++i) ASSERT_EQ(y(i), alone[i].Step(u(i))) << "axis " << i;
    }

    // after Reset() an input on axis 2 alone leaves the others at 0 (two steps: the first
    // output of a zero-order hold is 0)
    bank.Reset();
    bank.Step(Vector6::Unit(2));
    const Vector6 y = bank.Step(Vector6::Unit(2));
    for (int i = 0; i < 6; ++i) {
      if (i == 2) {
        EXPECT_GT(y(i), 0.0);
      } else {
        EXPECT_EQ(y(i), 0.0) << "axis " << i;
      }
    }
  }
  EXPECT_THROW(FilterBank6().axis(6), std::out_of_range);
}

TEST(FilterBank6Test, ErrorNamesTheAxis) {
  std::array<ContinuousTf, 6> tfs;
  for (int i = 0; i < 6; ++i) tfs[i] = LowPass(6.0);
  tfs[3] = {{1.0}, {1.0, -1.0}};
  try {
    FilterBank6(tfs, kPeriod, Discretization::kTustin);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("axis 3: ", 0), 0u) << what;
    EXPECT_NE(what.find("not stable"), std::string::npos) << what;
  }
}

TEST(RealTimeTest, StepAndResetDoNotAllocate) {
  DiscreteFilter filter = DiscreteFilter::FromContinuous(ThirdOrder(), kPeriod);
  std::array<ContinuousTf, 6> tfs;
  for (int i = 0; i < 6; ++i) tfs[i] = Butterworth();
  FilterBank6 bank(tfs, kPeriod, Discretization::kZeroOrderHold);
  Vector6 u = Vector6::Ones(), y = Vector6::Zero();
  double sum = 0.0;

  const long before = testing::HeapAllocations();
  for (int k = 0; k < 100; ++k) {
    sum += filter.Step(1.0);
    y += bank.Step(u);
  }
  filter.Reset(1.0);
  bank.Reset();
  const long during = testing::HeapAllocations() - before;

  EXPECT_EQ(during, 0);
  EXPECT_GT(sum + y.sum(), 0.0);  // the loop was not optimized away
}

}  // namespace
}  // namespace mmbench

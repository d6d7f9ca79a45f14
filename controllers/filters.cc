#include "controllers/filters.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>
#include <utility>

namespace mmbench {
namespace {

// poles this close to the imaginary axis, relative to max(1, |p|), count as on it
constexpr double kAxisTolerance = 1e-12;

// "[c0, c1, ...]", for error messages
std::string Format(const std::vector<double>& p) {
  std::ostringstream os;
  os << '[';
  for (std::size_t i = 0; i < p.size(); ++i) os << (i > 0 ? ", " : "") << p[i];
  os << ']';
  return os.str();
}

// "re + im i", for error messages
std::string Format(std::complex<double> z) {
  std::ostringstream os;
  os << z.real() + 0.0 << (z.imag() < 0.0 ? " - " : " + ") << std::abs(z.imag()) << "i";
  return os.str();
}

// the index of the first nonzero coefficient (the last index when all are zero)
std::size_t FirstNonzero(const std::vector<double>& p) {
  std::size_t i = 0;
  while (i + 1 < p.size() && p[i] == 0.0) ++i;
  return i;
}

// rejects empty or non-finite coefficient lists, a zero-led den and an improper tf
void CheckShape(const ContinuousTf& tf) {
  if (tf.den.empty()) throw std::invalid_argument("den is empty");
  if (tf.num.empty()) throw std::invalid_argument("num is empty");
  for (const auto* p : {&tf.num, &tf.den}) {
    if (!std::all_of(p->begin(), p->end(), [](double c) { return std::isfinite(c); })) {
      throw std::invalid_argument(std::string(p == &tf.num ? "num " : "den ") + Format(*p) +
                                  " has a coefficient that is not finite");
    }
  }
  if (tf.den[0] == 0.0) {
    throw std::invalid_argument("den's leading coefficient is 0 (den = " + Format(tf.den) +
                                "); drop the leading zeros");
  }
  const std::size_t num_degree = tf.num.size() - 1 - FirstNonzero(tf.num);
  const std::size_t den_degree = tf.den.size() - 1;
  if (num_degree > den_degree) {
    throw std::invalid_argument("improper transfer function: num " + Format(tf.num) +
                                " has degree " + std::to_string(num_degree) + " > degree " +
                                std::to_string(den_degree) + " of den " + Format(tf.den));
  }
}

// tf scaled so that den is monic, with num's leading zeros dropped and zeros put back in front
// up to den's length (num[0] is then the direct feedthrough)
ContinuousTf Monic(const ContinuousTf& tf) {
  const double lead = tf.den[0];
  ContinuousTf out;
  out.den.reserve(tf.den.size());
  for (double c : tf.den) out.den.push_back(c / lead);
  const std::size_t first = FirstNonzero(tf.num);
  out.num.assign(tf.den.size() - (tf.num.size() - first), 0.0);
  for (std::size_t i = first; i < tf.num.size(); ++i) out.num.push_back(tf.num[i] / lead);
  return out;
}

// the A of the controllable canonical form of a monic den: top row -den[1..n], ones below
Eigen::MatrixXd Companion(const std::vector<double>& den) {
  const int n = static_cast<int>(den.size()) - 1;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j) A(0, j) = -den[j + 1];
  for (int i = 1; i < n; ++i) A(i, i - 1) = 1.0;
  return A;
}

// the poles of a monic den; throws unless all lie in the open left half-plane (`given` is den
// as the caller wrote it, for the message)
Eigen::VectorXcd StablePoles(const std::vector<double>& den, const std::vector<double>& given) {
  if (den.size() == 1) return Eigen::VectorXcd();
  const Eigen::VectorXcd poles =
      Eigen::EigenSolver<Eigen::MatrixXd>(Companion(den), false).eigenvalues();
  // the rightmost pole decides; a stable den also has all coefficients > 0, an exact test that
  // catches the rounded roots of a polynomial with a root on the axis
  Eigen::Index worst = 0;
  for (Eigen::Index i = 1; i < poles.size(); ++i) {
    if (poles(i).real() > poles(worst).real()) worst = i;
  }
  const std::complex<double> p = poles(worst);
  const bool all_positive = std::all_of(den.begin(), den.end(), [](double c) { return c > 0.0; });
  if (!all_positive || p.real() >= -kAxisTolerance * std::max(1.0, std::abs(p))) {
    throw std::invalid_argument("not stable: pole " + Format(p) +
                                " has real part >= 0 (den = " + Format(given) + ")");
  }
  return poles;
}

// the product of two polynomials, coefficients in the same order
std::vector<double> Multiply(const std::vector<double>& p, const std::vector<double>& q) {
  std::vector<double> r(p.size() + q.size() - 1, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = 0; j < q.size(); ++j) r[i + j] += p[i] * q[j];
  }
  return r;
}

// Tustin: with c = 2/T, multiply num and den by (1 + z^-1)^n and substitute
// s^(n-k) -> c^(n-k) (1 - z^-1)^(n-k) (1 + z^-1)^k
std::pair<std::vector<double>, std::vector<double>> Tustin(const ContinuousTf& tf, double period) {
  const std::size_t n = tf.den.size() - 1;
  const double c = 2.0 / period;
  std::vector<double> b(n + 1, 0.0), a(n + 1, 0.0);
  for (std::size_t k = 0; k <= n; ++k) {
    // the basis polynomial of s^(n-k), in ascending powers of z^-1
    std::vector<double> basis{std::pow(c, static_cast<double>(n - k))};
    for (std::size_t i = 0; i < n - k; ++i) basis = Multiply(basis, {1.0, -1.0});
    for (std::size_t i = 0; i < k; ++i) basis = Multiply(basis, {1.0, 1.0});
    for (std::size_t i = 0; i <= n; ++i) {
      b[i] += tf.num[k] * basis[i];
      a[i] += tf.den[k] * basis[i];
    }
  }
  // normalize a[0] = 1 (a[0] = den(2/T) > 0 for a stable den)
  const double a0 = a[0];
  for (std::size_t i = 0; i <= n; ++i) {
    b[i] /= a0;
    a[i] /= a0;
  }
  return {b, a};
}

// exact zero-order hold of the controllable canonical form x' = A x + B u, y = C x + D u:
// Phi = exp(A T) and Gamma = int_0^T exp(A t) dt B from one exponential of [A B; 0 0] T;
// a(z^-1) = prod (1 - exp(p T) z^-1) over the poles p; b = a * h truncated to degree n, with
// the Markov parameters h0 = D, hk = C Phi^(k-1) Gamma (exact by Cayley-Hamilton)
std::pair<std::vector<double>, std::vector<double>> ZeroOrderHold(const ContinuousTf& tf,
                                                                  const Eigen::VectorXcd& poles,
                                                                  double period) {
  const int n = static_cast<int>(tf.den.size()) - 1;
  if (n == 0) return {{tf.num[0]}, {1.0}};

  // state space: D = num[0], C = the strictly proper remainder num - D den
  const double D = tf.num[0];
  Eigen::RowVectorXd C(n);
  for (int j = 0; j < n; ++j) C(j) = tf.num[j + 1] - D * tf.den[j + 1];
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 1, n + 1);
  M.topLeftCorner(n, n) = Companion(tf.den) * period;
  M(0, n) = period;  // B = e_0
  const Eigen::MatrixXd E = M.exp();
  const Eigen::MatrixXd Phi = E.topLeftCorner(n, n);

  // Markov parameters
  std::vector<double> h(n + 1);
  h[0] = D;
  Eigen::VectorXd v = E.topRightCorner(n, 1);
  for (int k = 1; k <= n; ++k) {
    h[k] = C.dot(v);
    v = Phi * v;
  }

  // denominator from the discrete poles, numerator from a * h
  std::vector<std::complex<double>> az{1.0};
  for (Eigen::Index i = 0; i < poles.size(); ++i) {
    const std::complex<double> zp = std::exp(poles(i) * period);
    az.push_back(0.0);
    for (std::size_t j = az.size() - 1; j > 0; --j) az[j] -= zp * az[j - 1];
  }
  std::vector<double> a(n + 1), b(n + 1, 0.0);
  for (int i = 0; i <= n; ++i) a[i] = az[i].real();
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= j; ++i) b[j] += a[i] * h[j - i];
  }
  return {b, a};
}

}  // namespace

Discretization ParseDiscretization(const std::string& name) {
  if (name == "tustin") return Discretization::kTustin;
  if (name == "zoh") return Discretization::kZeroOrderHold;
  throw std::invalid_argument("unknown discretization '" + name + "'; allowed: tustin, zoh");
}

DiscreteFilter::DiscreteFilter(std::vector<double> b, std::vector<double> a)
    : b_(std::move(b)), a_(std::move(a)), state_(a_.size() - 1, 0.0) {}

DiscreteFilter DiscreteFilter::FromContinuous(const ContinuousTf& tf, double period,
                                              Discretization method) {
  // validate
  CheckShape(tf);
  if (!(period > 0.0) || !std::isfinite(period)) {
    std::ostringstream os;
    os << "period must be finite and > 0 s, got " << period;
    throw std::invalid_argument(os.str());
  }
  const ContinuousTf monic = Monic(tf);
  const Eigen::VectorXcd poles = StablePoles(monic.den, tf.den);

  // discretize
  auto [b, a] = method == Discretization::kTustin ? Tustin(monic, period)
                                                  : ZeroOrderHold(monic, poles, period);
  return DiscreteFilter(std::move(b), std::move(a));
}

double DiscreteFilter::Step(double u) noexcept {
  const std::size_t n = state_.size();
  const double y = b_[0] * u + (n > 0 ? state_[0] : 0.0);
  // shift the transposed delay line
  for (std::size_t i = 0; i + 1 < n; ++i) {
    state_[i] = state_[i + 1] + b_[i + 1] * u - a_[i + 1] * y;
  }
  if (n > 0) state_[n - 1] = b_[n] * u - a_[n] * y;
  return y;
}

void DiscreteFilter::Reset(double u) noexcept {
  // the fixed point of Step() for the constant input u and output DcGain() u, from the back
  const double y = DcGain() * u;
  double next = 0.0;
  for (std::size_t i = state_.size(); i-- > 0;) {
    state_[i] = next + b_[i + 1] * u - a_[i + 1] * y;
    next = state_[i];
  }
}

double DiscreteFilter::DcGain() const {
  double num = 0.0, den = 0.0;
  for (double c : b_) num += c;
  for (double c : a_) den += c;
  return num / den;
}

ContinuousTf TimesS(const ContinuousTf& tf) {
  CheckShape(tf);
  // drop num's leading zeros, then shift it up one power of s
  ContinuousTf out;
  out.num.assign(tf.num.begin() + static_cast<std::ptrdiff_t>(FirstNonzero(tf.num)), tf.num.end());
  const bool zero = out.num.size() == 1 && out.num[0] == 0.0;
  if (!zero) out.num.push_back(0.0);
  out.den = tf.den;
  if (out.num.size() > tf.den.size()) {
    throw std::invalid_argument("s * G(s) is improper: num " + Format(out.num) + " has degree " +
                                std::to_string(out.num.size() - 1) + " > degree " +
                                std::to_string(tf.den.size() - 1) + " of den " + Format(tf.den));
  }
  return out;
}

ContinuousTf FrequencyScaled(const ContinuousTf& tf, double scale) {
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    throw std::invalid_argument("frequency scale must be > 0 and finite, got " +
                                std::to_string(scale));
  }
  ContinuousTf out = tf;
  for (std::vector<double>* coefficients : {&out.num, &out.den}) {
    double divisor = 1.0;  // scale^(n - k), from the constant term up
    for (std::size_t k = coefficients->size(); k-- > 0;) {
      (*coefficients)[k] /= divisor;
      divisor *= scale;
    }
  }
  return out;
}

FilterBank6::FilterBank6(const std::array<ContinuousTf, 6>& tfs, double period,
                         Discretization method) {
  for (std::size_t i = 0; i < 6; ++i) {
    try {
      filters_[i] = DiscreteFilter::FromContinuous(tfs[i], period, method);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("axis " + std::to_string(i) + ": " + e.what());
    }
  }
}

Eigen::Matrix<double, 6, 1> FilterBank6::Step(const Eigen::Matrix<double, 6, 1>& u) noexcept {
  Eigen::Matrix<double, 6, 1> y;
  for (int i = 0; i < 6; ++i) y(i) = filters_[static_cast<std::size_t>(i)].Step(u(i));
  return y;
}

void FilterBank6::Reset() noexcept {
  for (DiscreteFilter& filter : filters_) filter.Reset();
}

}  // namespace mmbench

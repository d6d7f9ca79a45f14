#include "robot_import/fitted_gains.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "controllers/joint_pd_params.h"
#include "model/nominal_model.h"
#include "robot_import/pose_solver.h"

namespace mmbench {
namespace {

// 4 significant digits: a design value, not a measurement
double Rounded(double x) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g", x);
  return std::strtod(text, nullptr);
}

// the nominal terms of the URDF's chain from `root_link` at rest at q
NominalTerms TermsAt(const std::string& nominal_urdf, const std::string& root_link,
                     const std::vector<double>& q0, double armature) {
  NominalModelOptions options;
  options.root_link = root_link;
  options.armature.assign(q0.size(), armature);
  const NominalModel model = NominalModel::FromUrdfFile(nominal_urdf, options);
  NominalDynamics dynamics(model);
  NominalTerms terms;
  terms.Resize(model.dof());
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(q0.data(), q0.size());
  dynamics.Compute(q, Eigen::VectorXd::Zero(q.size()), terms);
  return terms;
}

}  // namespace

void HoldGains(const std::string& nominal_urdf, const std::string& root_link,
               const std::vector<double>& q0, double armature, std::vector<double>& kp,
               std::vector<double>& kd) {
  const NominalTerms terms = TermsAt(nominal_urdf, root_link, q0, armature);
  const double wn = kHoldNaturalFrequency, zeta = kHoldDampingRatio;
  const Eigen::VectorXd masses = JointMasses(terms.M);
  for (int i = 0; i < masses.size(); ++i) {
    const double m = masses(i);
    kp.push_back(Rounded(std::clamp(m * wn * wn, 0.0, kMaxJointPdKp)));
    kd.push_back(Rounded(std::clamp(2.0 * zeta * wn * m, 0.0, kMaxJointPdKd)));
  }
}

std::array<double, 6> TaskInertia(const std::string& nominal_urdf, const std::string& root_link,
                                  const std::vector<double>& q, double armature) {
  const NominalTerms terms = TermsAt(nominal_urdf, root_link, q, armature);
  const Eigen::MatrixXd lambda_inv = terms.J * terms.M.llt().solve(terms.J.transpose());
  const Eigen::MatrixXd lambda = lambda_inv.inverse();
  std::array<double, 6> diagonal;
  for (int i = 0; i < 6; ++i) diagonal[i] = lambda(i, i);
  return diagonal;
}

TaskGains FitTaskGains(const std::array<double, 6>& K_ref, const std::array<double, 6>& lambda_ref,
                       const std::array<double, 6>& lambda) {
  TaskGains g;
  g.lambda = lambda;
  g.lambda_ref = lambda_ref;
  for (int i = 0; i < 6; ++i) {
    const double K = std::clamp(K_ref[i] * lambda[i] / lambda_ref[i], 0.0, 1e6);
    g.K_d[i] = Rounded(K);  // the scenario's ranges
    g.D_d[i] = Rounded(std::clamp(2.0 * kTaskDampingRatio * std::sqrt(K * lambda[i]), 0.0, 1e5));
  }
  return g;
}

}  // namespace mmbench

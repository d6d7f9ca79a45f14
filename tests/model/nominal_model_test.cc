// The nominal KDL model against MuJoCo: fed the plant's exact parameters (a URDF twin of the
// MJCF), its M, C qd + G and J equal mj_fullM, mj_rne and mj_jacSite; with parameter set B its
// kinematics still equal the plant's; C is the Christoffel Coriolis matrix and Jdot is dJ/dt.
#include "model/nominal_model.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstdint>
#include <cstring>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jntarrayvel.hpp>
#include <random>
#include <string>
#include <vector>

#include "model/kdl_at_pose.h"
#include "model/urdf_chain.h"
#include "scene/scene.h"
#include "sim/plant_io.h"
#include "support/plant_terms.h"
#include "support/twin.h"

namespace mmbench {
namespace {

constexpr int kN = 6;  // the UR5e

class NominalModelTest : public ::testing::Test {
 protected:
  NominalModelTest()
      : scenario_(testing::DefaultScenario()),
        scene_(scenario_),
        data_(mj_makeData(scene_.model())),
        twin_(testing::TwinModel(scene_)),
        set_b_(NominalModel::FromUrdfFile(scenario_.robot.nominal_urdf, {})) {}
  ~NominalModelTest() override { mj_deleteData(data_); }

  void RandomState(Eigen::VectorXd& q, Eigen::VectorXd& qd) {
    testing::RandomArmState(scene_, data_, rng_, q, qd);
  }
  Eigen::MatrixXd MujocoJacobianInA() { return testing::ToolJacobianInA(scene_, data_); }

  std::mt19937_64 rng_{20261214};
  Scenario scenario_;
  Scene scene_;
  mjData* data_;
  NominalModel twin_;
  NominalModel set_b_;
};

TEST_F(NominalModelTest, TwinMatchesMujocoMassBiasAndJacobian) {
  const mjModel* m = scene_.model();
  const SceneIndex& x = scene_.index();
  NominalDynamics dynamics(twin_);
  NominalTerms terms;
  terms.Resize(kN);
  std::vector<mjtNum> bias(m->nv);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q, qd;
    RandomState(q, qd);
    dynamics.Compute(q, qd, terms);

    EXPECT_LT((terms.M - testing::ArmMassMatrix(scene_, data_)).cwiseAbs().maxCoeff(), 1e-8)
        << "trial " << trial;
    mj_rne(m, data_, 0, bias.data());
    const Eigen::VectorXd kdl_bias = terms.C * qd + terms.G;
    for (int i = 0; i < kN; ++i) {
      EXPECT_NEAR(kdl_bias(i), bias[x.arm_dof[i]], 1e-8) << "bias " << i << " trial " << trial;
    }
    const Eigen::MatrixXd J = MujocoJacobianInA();
    EXPECT_LT((terms.J - J).cwiseAbs().maxCoeff(), 1e-8) << "trial " << trial;
  }
}

TEST_F(NominalModelTest, ParameterSetBSharesThePlantKinematicsButNotItsInertia) {
  NominalDynamics dynamics(set_b_);
  NominalTerms terms;
  terms.Resize(kN);
  const int site = scene_.index().site_tool;
  double inertia_gap = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q, qd;
    RandomState(q, qd);
    dynamics.Compute(q, qd, terms);
    const Eigen::Isometry3d X_IA = TrueBaseState(scene_, data_).X_IB * scene_.X_BA();
    const Eigen::Isometry3d X_IT = X_IA * terms.X_AT;
    const Eigen::Isometry3d X_site = SitePose(data_, site);
    EXPECT_LT((X_IT.translation() - X_site.translation()).norm(), 1e-9) << "trial " << trial;
    EXPECT_LT((X_IT.linear() - X_site.linear()).cwiseAbs().maxCoeff(), 1e-9) << "trial " << trial;
    EXPECT_LT((terms.J - MujocoJacobianInA()).cwiseAbs().maxCoeff(), 1e-9) << "trial " << trial;

    inertia_gap = std::max(inertia_gap,
                           std::abs(terms.M(0, 0) - testing::ArmMassMatrix(scene_, data_)(0, 0)));
  }
  // the intended model error: set B is not set A
  EXPECT_GT(inertia_gap, 0.05);
}

TEST_F(NominalModelTest, CoriolisMatrixIsChristoffelAndJdotIsTheDerivative) {
  NominalDynamics dynamics(set_b_);
  NominalTerms at, plus, minus;
  for (NominalTerms* t : {&at, &plus, &minus}) t->Resize(kN);
  const double h = 1e-6;
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q, qd;
    RandomState(q, qd);
    dynamics.Compute(q, qd, at);
    dynamics.Compute(q + h * qd, qd, plus);
    dynamics.Compute(q - h * qd, qd, minus);
    const Eigen::MatrixXd M_dot = (plus.M - minus.M) / (2 * h);
    const Eigen::MatrixXd J_dot = (plus.J - minus.J) / (2 * h);
    // passivity: M_dot - 2 C is skew-symmetric
    const Eigen::MatrixXd N = M_dot - 2.0 * at.C;
    EXPECT_LT((N + N.transpose()).cwiseAbs().maxCoeff(), 1e-6) << "trial " << trial;
    EXPECT_LT((at.Jdot - J_dot).cwiseAbs().maxCoeff(), 1e-6) << "trial " << trial;
    // C is linear in qd
    Eigen::VectorXd qd2 = 2.0 * qd;
    NominalTerms doubled;
    doubled.Resize(kN);
    dynamics.Compute(q, qd2, doubled);
    EXPECT_LT((doubled.C - 2.0 * at.C).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST_F(NominalModelTest, MismatchKnobsChangeTheModel) {
  NominalModelOptions heavy;
  heavy.payload_mass = 1.0;
  heavy.mass_scale = 1.5;
  const NominalModel scaled = NominalModel::FromUrdfFile(scenario_.robot.nominal_urdf, heavy);
  NominalDynamics a(set_b_), b(scaled);
  NominalTerms ta, tb;
  ta.Resize(kN);
  tb.Resize(kN);
  Eigen::VectorXd q, qd;
  RandomState(q, qd);
  a.Compute(q, qd, ta);
  b.Compute(q, qd, tb);
  // gravity grows by the scale plus the payload's own weight torque J_v^T m g
  const Eigen::Vector3d payload_weight(0.0, 0.0, -9.81);
  const Eigen::VectorXd expected = 1.5 * ta.G - ta.J.topRows<3>().transpose() * payload_weight;
  EXPECT_LT((tb.G - expected).cwiseAbs().maxCoeff(), 1e-9);
}

bool SameBits(double a, double b) {
  std::uint64_t x, y;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}

void ExpectSameBits(const Eigen::MatrixXd& got, const Eigen::MatrixXd& expected,
                    const std::string& what) {
  ASSERT_EQ(got.rows(), expected.rows()) << what;
  ASSERT_EQ(got.cols(), expected.cols()) << what;
  for (int r = 0; r < got.rows(); ++r) {
    for (int c = 0; c < got.cols(); ++c) {
      EXPECT_TRUE(SameBits(got(r, c), expected(r, c)))
          << what << " (" << r << ", " << c << "): " << got(r, c) << " against KDL's "
          << expected(r, c);
    }
  }
}

// KdlAtPose against KDL's own solvers at many poses and velocities, to the bit: the gravity
// torques, the Jacobian, the tip's pose, the Jacobian's derivative, and the Coriolis matrix
// polarised from JntToCoriolis
void ExpectKdlBits(const KDL::Chain& chain, std::mt19937_64& rng) {
  const unsigned int n = chain.getNrOfJoints();
  const KDL::Vector gravity(0.3, -0.2, -9.81);
  KDL::ChainDynParam dyn(chain, gravity);
  KDL::ChainJntToJacSolver jac(chain);
  KDL::ChainJntToJacDotSolver jac_dot(chain);
  jac_dot.setHybridRepresentation();
  KDL::ChainFkSolverPos_recursive fk(chain);
  KdlAtPose at_pose(chain, gravity);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  KDL::JntArray q(n), qd(n), kdl_tau(n), h_plus(n), h_minus(n);
  KDL::JntArrayVel q_qd(n);
  KDL::Jacobian kdl_J(n), kdl_J_dot(n);
  KDL::Frame kdl_tip, tip;
  Eigen::VectorXd G(n);
  Eigen::MatrixXd J(6, n), J_dot(6, n), C(n, n), kdl_C(n, n);
  for (int trial = 0; trial < 20; ++trial) {
    const std::string at = "trial " + std::to_string(trial);
    for (unsigned int i = 0; i < n; ++i) q(i) = u(rng);
    at_pose.SetPose(q);
    at_pose.Gravity(G);
    dyn.JntToGravity(q, kdl_tau);
    ExpectSameBits(G, kdl_tau.data, "gravity, " + at);
    at_pose.Jacobian(J, tip);
    jac.JntToJac(q, kdl_J);
    ExpectSameBits(J, kdl_J.data, "Jacobian, " + at);
    fk.JntToCart(q, kdl_tip);
    for (int r = 0; r < 3; ++r) {
      EXPECT_TRUE(SameBits(tip.p(r), kdl_tip.p(r))) << "tip position, " << at;
      for (int c = 0; c < 3; ++c) EXPECT_TRUE(SameBits(tip.M(r, c), kdl_tip.M(r, c))) << at;
    }
    for (int probe = 0; probe < 5; ++probe) {
      const std::string with = at + ", velocity " + std::to_string(probe);
      for (unsigned int i = 0; i < n; ++i) qd(i) = probe == 0 ? 0.0 : u(rng);
      KdlAtPose::JacobianDot(J, qd.data, J_dot);
      q_qd.q = q;
      q_qd.qdot = qd;
      jac_dot.JntToJacDot(q_qd, kdl_J_dot);
      ExpectSameBits(J_dot, kdl_J_dot.data, "Jacobian's derivative, " + with);
      at_pose.CoriolisMatrix(qd.data, C);
      for (unsigned int j = 0; j < n; ++j) {
        KDL::JntArray rate = qd;
        rate(j) += 1.0;
        dyn.JntToCoriolis(q, rate, h_plus);
        rate(j) -= 2.0;
        dyn.JntToCoriolis(q, rate, h_minus);
        kdl_C.col(j) = 0.25 * (h_plus.data - h_minus.data);
      }
      ExpectSameBits(C, kdl_C, "Coriolis matrix, " + with);
    }
  }
}

// on the UR5e's nominal chain, and on one with every kind of KDL joint, fixed segments first and
// between them, an offset and a scale
TEST_F(NominalModelTest, KdlAtPoseGivesKdlsOwnTermsToTheBit) {
  ExpectKdlBits(set_b_.chain(), rng_);

  const KDL::RigidBodyInertia link(1.3, KDL::Vector(0.02, -0.01, 0.1),
                                   KDL::RotationalInertia(0.02, 0.03, 0.01, 0.001, -0.002, 0.003));
  const KDL::Frame tip(KDL::Rotation::RPY(0.3, -0.2, 0.5), KDL::Vector(0.1, 0.05, 0.3));
  const KDL::Vector axis = KDL::Vector(0.3, -0.5, 0.8) / KDL::Vector(0.3, -0.5, 0.8).Norm();
  KDL::Chain chain;
  chain.addSegment(KDL::Segment("mount", KDL::Joint(KDL::Joint::Fixed), tip));
  const std::vector<KDL::Joint> joints = {
      KDL::Joint(KDL::Vector(0.01, 0.02, 0.0), axis, KDL::Joint::RotAxis, 1.0, 0.0, 0.01),
      KDL::Joint(KDL::Joint::RotX),
      KDL::Joint(KDL::Joint::RotY, 2.0, 0.4),
      KDL::Joint(KDL::Joint::RotZ),
      KDL::Joint(KDL::Vector(0.0, 0.1, 0.0), axis, KDL::Joint::TransAxis),
      KDL::Joint(KDL::Joint::TransX),
      KDL::Joint(KDL::Joint::TransY),
      KDL::Joint(KDL::Joint::TransZ)};
  for (const KDL::Joint& joint : joints) {
    chain.addSegment(KDL::Segment(joint, tip, link));
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed), tip.Inverse(), 0.5 * link));
  }
  ExpectKdlBits(chain, rng_);
}

TEST(UrdfChainTest, ErrorsNameTheFileAndTheLink) {
  const std::string urdf =
      "<robot name='r'><link name='a'/><link name='b'/>"
      "<joint name='j' type='floating'><parent link='a'/><child link='b'/></joint></robot>";
  try {
    ChainFromUrdf(urdf, "r.urdf", "a", "b");
    FAIL() << "a floating joint must be rejected";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("r.urdf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("joint 'j'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ChainFromUrdf(urdf, "r.urdf", "a", "missing"), std::exception);
  EXPECT_THROW(ChainFromUrdf("<robot", "broken.urdf", "a", "b"), std::exception);
  EXPECT_THROW(ChainFromUrdfFile("/nonexistent/robot.urdf", "a", "b"), std::exception);
}

}  // namespace
}  // namespace mmbench

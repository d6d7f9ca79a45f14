// The task-space controllers on arms of more than six joints (docs/controllers.md#arms-of-more-
// than-six-joints): the null-space term of C1-C4, admittance, parallel_fp and osc_hybrid
// exerts nothing at the tool (its torque gives the tool no acceleration: J Mq^-1 dtau = 0),
// for 7 joints (fixed sizes) and 8 (dynamic), and the 7-joint updates allocate nothing.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <initializer_list>
#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <memory>
#include <random>
#include <string>

#include "controllers/admittance.h"
#include "controllers/osc_hybrid.h"
#include "controllers/parallel_force_position.h"
#include "controllers/task_impedance.h"
#include "model/nominal_model.h"
#include "support/allocation_counter.h"

namespace mmbench {
namespace {

// the panda's joint frames (franka_description) and, for n = 8, one more joint about x at the
// flange; rounded masses of 1-5 kg with a diagonal inertia; the tip "tool_center" 0.2 m beyond
KDL::Chain RedundantChain(int n) {
  const double h = M_PI / 2;
  const KDL::Frame origins[] = {
      KDL::Frame(KDL::Vector(0, 0, 0.333)),
      KDL::Frame(KDL::Rotation::RPY(-h, 0, 0)),
      KDL::Frame(KDL::Rotation::RPY(h, 0, 0), KDL::Vector(0, -0.316, 0)),
      KDL::Frame(KDL::Rotation::RPY(h, 0, 0), KDL::Vector(0.0825, 0, 0)),
      KDL::Frame(KDL::Rotation::RPY(-h, 0, 0), KDL::Vector(-0.0825, 0.384, 0)),
      KDL::Frame(KDL::Rotation::RPY(h, 0, 0)),
      KDL::Frame(KDL::Rotation::RPY(h, 0, 0), KDL::Vector(0.088, 0, 0)),
      KDL::Frame(KDL::Rotation::RPY(0, h, 0), KDL::Vector(0, 0, 0.107)),
  };
  KDL::Chain chain;
  chain.addSegment(KDL::Segment("link0", KDL::Joint(KDL::Joint::None), origins[0]));
  for (int i = 0; i < n; ++i) {
    const double mass = 1.0 + 0.5 * (7 - i % 8);
    const KDL::RigidBodyInertia inertia(mass, KDL::Vector(0.01, 0.02, 0.03),
                                        KDL::RotationalInertia(0.02, 0.025, 0.015));
    const KDL::Frame next = i + 1 < n ? origins[i + 1] : KDL::Frame(KDL::Vector(0, 0, 0.2));
    chain.addSegment(KDL::Segment("link" + std::to_string(i + 1),
                                  KDL::Joint("joint" + std::to_string(i + 1), KDL::Joint::RotZ),
                                  next, inertia));
  }
  chain.addSegment(KDL::Segment("tool_center", KDL::Joint(KDL::Joint::None)));
  return chain;
}

struct Arm {
  explicit Arm(int n) : model(RedundantChain(n), NominalModelOptions{}) {
    context.model = &model;
    context.torque_limit = Eigen::VectorXd::Constant(n, 1e6);  // no clipping
    context.q_initial = Eigen::VectorXd::LinSpaced(n, 0.3, -0.4);
    context.q_initial(3) = -1.8;  // the panda's elbow, within its limits
  }
  NominalModel model;
  ControllerContext context;
};

// a state near the start, moving, pressing on the wall, and the reference in motion/force mode
void RandomState(const Arm& arm, std::mt19937_64& rng, MeasuredState& state,
                 TaskReference& reference) {
  std::normal_distribution<double> noise(0.0, 0.1);
  const int n = arm.model.dof();
  state.Resize(n);
  for (int i = 0; i < n; ++i) {
    state.q(i) = arm.context.q_initial(i) + noise(rng);
    state.qd(i) = noise(rng);
  }
  for (int i = 0; i < 6; ++i) {
    state.base.V_IB(i) = noise(rng);
    state.F_S(i) = 10.0 * noise(rng);
  }
  reference.p << 0.4, 0.1, 0.5;
  reference.K_f(1) = 5.0;
  reference.f(1) = 5.0;
}

JointPdConfig Gains(int n, double kp, double kd) {
  JointPdConfig c;
  c.kp.assign(n, kp);
  c.kd.assign(n, kd);
  return c;
}

class RedundantTest : public ::testing::TestWithParam<int> {};

TEST_P(RedundantTest, TheNullSpaceTermGivesTheToolNoAcceleration) {
  const int n = GetParam();
  const Arm arm(n);
  std::mt19937_64 rng(5);
  for (const auto& [name, variant] :
       {std::pair{"C4", TaskControllerVariant{false, false, false}},
        std::pair{"C1", TaskControllerVariant{true, true, true}},
        std::pair{"C1_full", TaskControllerVariant{true, true, true, true}}}) {
    for (int trial = 0; trial < 5; ++trial) {
      MeasuredState state;
      TaskReference reference;
      RandomState(arm, rng, state, reference);
      Eigen::VectorXd tau[2];
      const JointPdConfig gains[2] = {Gains(n, 0.0, 0.0), Gains(n, 300.0, 20.0)};
      for (int k = 0; k < 2; ++k) {
        TaskImpedanceController c(TaskControlConfig{}, variant, gains[k]);
        c.Configure(arm.context);
        c.Reset(state);
        tau[k].setZero(n);
        c.Update(state, reference, tau[k]);
      }
      const Eigen::VectorXd dtau = tau[1] - tau[0];
      NominalDynamics dynamics(arm.model);
      NominalTerms terms;
      terms.Resize(n);
      dynamics.Compute(state.q, state.qd, terms);
      const Eigen::VectorXd qdd = terms.M.ldlt().solve(dtau);  // what dtau accelerates
      ASSERT_GT(qdd.norm(), 1e-3) << name << ": the PD changed nothing";
      EXPECT_LT((terms.J * qdd).norm(), 1e-9 * qdd.norm()) << name << ", trial " << trial;
    }
  }
}

// admittance and parallel_fp hold the posture q_0 as C1-C4 do: moving q_0 changes their torque
// by a term that gives the tool no acceleration (admittance's inner loop uses the joint PD's
// gains too, so the posture's target is what varies)
std::unique_ptr<Controller> Contender(const std::string& id, int n) {
  if (id == "admittance")
    return std::make_unique<AdmittanceController>(AdmittanceConfig{}, Gains(n, 300.0, 20.0));
  return std::make_unique<ParallelForcePositionController>(ParallelFpConfig{},
                                                           Gains(n, 300.0, 20.0));
}

TEST_P(RedundantTest, TheContendersPostureGivesTheToolNoAcceleration) {
  const int n = GetParam();
  std::mt19937_64 rng(7);
  for (const char* id : {"admittance", "parallel_fp"}) {
    for (int trial = 0; trial < 5; ++trial) {
      Arm arm(n);
      MeasuredState state;
      TaskReference reference;
      RandomState(arm, rng, state, reference);
      Eigen::VectorXd tau[2];
      for (int k = 0; k < 2; ++k) {
        if (k == 1) arm.context.q_initial.array() += 0.2;
        const std::unique_ptr<Controller> c = Contender(id, n);
        c->Configure(arm.context);
        c->Reset(state);
        tau[k].setZero(n);
        c->Update(state, reference, tau[k]);
      }
      const Eigen::VectorXd dtau = tau[1] - tau[0];
      NominalDynamics dynamics(arm.model);
      NominalTerms terms;
      terms.Resize(n);
      dynamics.Compute(state.q, state.qd, terms);
      const Eigen::VectorXd qdd = terms.M.ldlt().solve(dtau);
      ASSERT_GT(qdd.norm(), 1e-3) << id << ": the posture changed nothing";
      EXPECT_LT((terms.J * qdd).norm(), 1e-9 * qdd.norm()) << id << ", trial " << trial;
    }
  }
}

// osc_hybrid's posture control acts in the null space of the task, and its Lambda is the
// inverse of J Mq^-1 J^T
TEST_P(RedundantTest, OscHybridsNullSpaceTermGivesTheToolNoAcceleration) {
  const int n = GetParam();
  const Arm arm(n);
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    MeasuredState state;
    TaskReference reference;
    RandomState(arm, rng, state, reference);
    Eigen::VectorXd tau[2];
    Matrix6 Lambda;
    for (int k = 0; k < 2; ++k) {
      OscHybridConfig config;
      config.nullspace_stiffness = k == 0 ? 0.0 : 30.0;
      OscHybridController c(config);
      c.Configure(arm.context);
      c.Reset(state);
      tau[k].setZero(n);
      c.Update(state, reference, tau[k]);
      Lambda = n == 7 ? c.terms<7>().Lambda : c.terms<Eigen::Dynamic>().Lambda;
    }
    const Eigen::VectorXd dtau = tau[1] - tau[0];
    NominalDynamics dynamics(arm.model);
    NominalTerms terms;
    terms.Resize(n);
    dynamics.Compute(state.q, state.qd, terms);
    const Eigen::MatrixXd& M = terms.M;
    const Eigen::VectorXd qdd = M.ldlt().solve(dtau);
    ASSERT_GT(qdd.norm(), 1e-3) << "the posture control changed nothing";
    EXPECT_LT((terms.J * qdd).norm(), 1e-9 * qdd.norm()) << "trial " << trial;
    // Lambda in {I}: the rotation to {A} leaves J Mq^-1 J^T's inverse a rotation of it
    const Eigen::Matrix3d R_IA = (state.base.X_IB * arm.context.X_BA).linear();
    Matrix6 B = Matrix6::Zero();
    B.topLeftCorner<3, 3>() = B.bottomRightCorner<3, 3>() = R_IA;
    const Matrix6 A = B * terms.J * M.ldlt().solve(terms.J.transpose()) * B.transpose();
    EXPECT_LT((Lambda * A - Matrix6::Identity()).norm(), 1e-9) << "trial " << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(Joints, RedundantTest, ::testing::Values(7, 8),
                         [](const auto& info) { return std::to_string(info.param) + "Joints"; });

TEST(RedundantUpdateTest, SevenJointsAllocateNothing) {
  const Arm arm(7);
  TaskImpedanceController c1_full(TaskControlConfig{}, {true, true, true, true},
                                  Gains(7, 300.0, 20.0));
  OscHybridController osc(OscHybridConfig{});
  const std::unique_ptr<Controller> admittance = Contender("admittance", 7);
  const std::unique_ptr<Controller> parallel_fp = Contender("parallel_fp", 7);
  for (Controller* c :
       std::initializer_list<Controller*>{&c1_full, &osc, admittance.get(), parallel_fp.get()}) {
    c->Configure(arm.context);
    std::mt19937_64 rng(6);
    MeasuredState state;
    TaskReference reference;
    RandomState(arm, rng, state, reference);
    c->Reset(state);
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(7);
    const long before = testing::HeapAllocations();
    for (int k = 0; k < 100; ++k) c->Update(state, reference, tau);
    EXPECT_EQ(testing::HeapAllocations() - before, 0);
    EXPECT_TRUE(tau.allFinite());
    EXPECT_GT(tau.norm(), 0.0);
  }
}

}  // namespace
}  // namespace mmbench

// C1-C4's, admittance's and parallel_fp's every intermediate term at one measured state (the
// base translating and yawing, the arm moving, the flange sensor loaded), against the same terms
// formed here from MuJoCo alone: the arm block of mj_fullM, mj_rne (C by polarisation of the
// velocity product), the tool site's Jacobian and velocity, J_dot by central differences along
// the motion, the reference as the moving mount sees it by differences too, and the filters'
// first output from rest, G(2/T) for Tustin. The controllers get the plant's exact parameters (a
// URDF twin), so the two must agree to rounding.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <functional>
#include <map>
#include <vector>

#include "controllers/admittance.h"
#include "controllers/parallel_force_position.h"
#include "controllers/task_impedance.h"
#include "scene/scene.h"
#include "sim/episode.h"
#include "sim/plant_io.h"
#include "support/plant_terms.h"
#include "support/twin.h"

namespace mmbench {
namespace {

using testing::ArmBias;
using testing::BlockDiagonal;
using testing::Derivative;
using testing::ExpectClose;
using testing::Log;
using testing::PlantState;
using testing::Put;
using testing::SiteTwist;
using testing::WorldJacobian;

constexpr int kN = 6;  // the UR5e

const std::vector<std::pair<const char*, TaskControllerVariant>> kVariants = {
    {"C1", {true, true, true}},
    {"C2", {true, true, false}},
    {"C3", {true, false, false}},
    {"C4", {false, false, false}},
    {"C1_full", {true, true, true, true}}};

// G(s) at a real s, coefficients in descending powers
double Evaluate(const std::vector<double>& c, double s) {
  double v = 0.0;
  for (double a : c) v = v * s + a;
  return v;
}

// each axis' filter G(s / scale) at s0, times s0 when `times_s`: the first output from rest of
// its Tustin discretisation per unit input
Vector6 FirstOutput(const std::array<TransferFunctionConfig, 6>& g, double scale, double period,
                    bool times_s) {
  const double s0 = 2.0 / period;
  Vector6 out;
  for (int i = 0; i < 6; ++i) {
    out(i) = Evaluate(g[i].num, s0 / scale) / Evaluate(g[i].den, s0 / scale) * (times_s ? s0 : 1.0);
  }
  return out;
}

// The reference as the moving mount {A} sees it, by differences along the base's motion at the
// state's constant rates and the reference's own, p + V t + A t^2 / 2 turning as
// Exp(w t + alpha t^2 / 2) R: its position, its twist and acceleration, in {A}.
struct MountReference {
  Eigen::Vector3d p;
  Vector6 V, A;
};

MountReference InMount(const Scene& scene, const PlantState& x, const TaskReference& ref) {
  mjData* d = mj_makeData(scene.model());
  const auto at = [&](double t) {
    PlantState moved = x;
    moved.base += t * x.base_rate;
    Put(scene, moved, d);
    const Eigen::Isometry3d X_IA = BodyPose(d, scene.index().body_arm_base);
    const Eigen::Vector3d p = ref.p + t * ref.V.head<3>() + 0.5 * t * t * ref.A.head<3>();
    const Eigen::Vector3d turn = t * ref.V.tail<3>() + 0.5 * t * t * ref.A.tail<3>();
    const Eigen::Matrix3d R =
        turn.norm() > 0.0
            ? Eigen::AngleAxisd(turn.norm(), turn.normalized()).toRotationMatrix() * ref.R
            : ref.R;
    return std::pair{Eigen::Vector3d(X_IA.linear().transpose() * (p - X_IA.translation())),
                     Eigen::Matrix3d(X_IA.linear().transpose() * R)};
  };
  const auto angular_velocity = [&](double t) {  // of the orientation in {A}, in {A}
    const double dt = 1e-5;
    return Eigen::Vector3d(Log(at(t + dt).second * at(t - dt).second.transpose()) / (2.0 * dt));
  };
  const double h = 1e-4;
  MountReference m;
  m.p = at(0.0).first;
  m.V.head<3>() = (at(h).first - at(-h).first) / (2.0 * h);
  m.A.head<3>() = (at(h).first - 2.0 * m.p + at(-h).first) / (h * h);
  m.V.tail<3>() = angular_velocity(0.0);
  m.A.tail<3>() = (angular_velocity(h) - angular_velocity(-h)) / (2.0 * h);
  mj_deleteData(d);
  return m;
}

// The base's motion as MuJoCo has it, for C1_full reading the base IMU: the yaw rate and the
// linear acceleration of the base's origin in {I}.
struct BaseTruth {
  double yaw_rate = 0.0;
  Eigen::Vector2d a_I = Eigen::Vector2d::Zero();
};

// the joint torques `tau` clipped to the arm actuators' control ranges
Vector6 Clipped(const Scene& scene, const Vector6& tau) {
  Vector6 out;
  for (int k = 0; k < kN; ++k) {
    const mjtNum* range = scene.model()->actuator_ctrlrange + 2 * scene.index().arm_actuator[k];
    out(k) = std::clamp(tau(k), range[0], range[1]);
  }
  return out;
}

// The terms C1-C4 should form, from MuJoCo, in the order of the controller's equations; with
// `imu`, C1_full's base yaw rate and acceleration are those, not the odometry's.
TaskTerms Expected(const Scene& scene, const Scenario& s, TaskControllerVariant v,
                   const PlantState& x, const MeasuredState& measured, const TaskReference& ref,
                   Vector6* tau, Vector6* s_hat_next, const BaseTruth* imu = nullptr) {
  const mjModel* m = scene.model();
  mjData* d = mj_makeData(m);
  Put(scene, x, d);
  const SceneIndex& i = scene.index();
  const Eigen::Isometry3d X_IA = BodyPose(d, i.body_arm_base), X_IT = SitePose(d, i.site_tool);
  const Eigen::Matrix3d R_IA = X_IA.linear();
  const auto in_A = [&](const mjData* at) {
    return Matrix6(BlockDiagonal(BodyPose(at, i.body_arm_base).linear().transpose()) *
                   WorldJacobian(scene, at));
  };
  const auto in_I = [&](const mjData* at) { return WorldJacobian(scene, at); };

  TaskTerms t;
  const Eigen::Matrix3d R_FI = v.coupling_model ? Eigen::Matrix3d(Eigen::Matrix3d::Identity())
                                                : Eigen::Matrix3d(R_IA.transpose());
  const Matrix6 B = BlockDiagonal(R_FI);
  const Eigen::Vector3d origin = v.coupling_model ? Eigen::Vector3d(Eigen::Vector3d::Zero())
                                                  : Eigen::Vector3d(X_IA.translation());
  t.J = v.coupling_model ? in_I(d) : in_A(d);
  t.J_dot =
      Derivative(scene, x, v.coupling_model ? std::function<Matrix6(const mjData*)>(in_I) : in_A);
  t.x_dot = v.coupling_model ? SiteTwist(scene, d) : Vector6(t.J * x.qd);

  // M, C by polarisation of the Christoffel form c(a) = C(q, a) a: C(q, qd) y = (c(qd + y) -
  // c(qd - y)) / 4, and G
  const Matrix6 M = testing::ArmMassMatrix(scene, d);
  const Vector6 G = ArmBias(scene, x, Vector6::Zero());
  Matrix6 C;
  for (int k = 0; k < kN; ++k) {
    const Vector6 y = Vector6::Unit(k);
    C.col(k) = (ArmBias(scene, x, x.qd + y) - ArmBias(scene, x, x.qd - y)) / 4.0;
  }
  const Matrix6 J_inv = t.J.inverse();
  t.M0 = J_inv.transpose() * M * J_inv;
  t.C0 = J_inv.transpose() * (C - M * J_inv * t.J_dot) * J_inv;
  t.G0 = J_inv.transpose() * G;

  // errors in F
  const Eigen::Vector3d p_FT = R_FI * (X_IT.translation() - origin);
  const Eigen::Matrix3d R_FT = R_FI * X_IT.linear();
  Eigen::Vector3d p_d = ref.p;  // the reference in F
  Vector6 V_d = ref.V, A_d = ref.A;
  if (!v.coupling_model) {
    const MountReference mount = InMount(scene, x, ref);
    p_d = mount.p;
    V_d = mount.V;
    A_d = mount.A;
  }
  t.e.head<3>() = p_FT - p_d;
  t.e.tail<3>() = Log(R_FT * (R_FI * ref.R).transpose());
  t.e_dot = t.x_dot - V_d;

  // the sensor's wrench moved from the flange site to the tool point, less the tool's weight
  const Eigen::Vector3d r_TS =
      R_FI * (SitePose(d, i.site_flange).translation() - X_IT.translation());
  const Eigen::Vector3d f_S = R_FT * measured.F_S.head<3>();
  const Eigen::Vector3d gravity(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
  t.f_e.head<3>() = -(f_S + scene.ToolMass() * (R_FI * gravity));
  t.f_e.tail<3>() = -(R_FT * measured.F_S.tail<3>() + r_TS.cross(f_S));

  const Matrix6 K_f = B * ref.K_f.asDiagonal() * B.transpose();
  const TaskControlConfig& c = TaskControlOf(s.controller_sections);
  const Vector6 K_d = Eigen::Map<const Vector6>(c.K_d.data());
  const Vector6 D_d = Eigen::Map<const Vector6>(c.D_d.data());
  t.u =
      t.M0 * A_d - (D_d.cwiseProduct(t.e_dot) + K_d.cwiseProduct(t.e) - K_f * (t.f_e + B * ref.f));
  t.f_ff = t.C0 * V_d + t.G0 - t.f_e;
  if (v.net_coupling) {
    // the base's twist and acceleration as the filters' first outputs of the odometry twist
    // (its yaw rate MuJoCo's with the IMU); with the IMU the yaw rate itself unfiltered and the
    // linear acceleration MuJoCo's
    Vector6 V = measured.base.V_IB;
    if (imu) V(5) = imu->yaw_rate;
    const double T = s.control.period;
    Vector6 V_est = FirstOutput(c.G_f1, c.G_f1_bandwidth_scale, T, false).cwiseProduct(V);
    Vector6 A_est = FirstOutput(c.G_f1, c.G_f1_bandwidth_scale, T, true).cwiseProduct(V);
    if (imu) {
      V_est(5) = imu->yaw_rate;
      A_est.head<2>() = imu->a_I;
    }
    // MuJoCo's arm-base inertia and velocity products with the base at that twist
    PlantState moving = x, still = x;
    moving.base_rate << V_est(0), V_est(1), V_est(5);
    still.base_rate.setZero();
    std::vector<mjtNum> full(m->nv * m->nv), h_moving(m->nv), h_still(m->nv);
    Put(scene, moving, d);
    mj_fullM(m, full.data(), d->qM);
    mj_rne(m, d, 0, h_moving.data());
    Put(scene, still, d);
    mj_rne(m, d, 0, h_still.data());
    Vector6 tau_c;
    for (int k = 0; k < kN; ++k) {
      const int r = i.arm_dof[k];
      tau_c(k) = h_moving[r] - h_still[r] + full[r * m->nv + i.base_dof[0]] * A_est(0) +
                 full[r * m->nv + i.base_dof[1]] * A_est(1) +
                 full[r * m->nv + i.base_dof[2]] * A_est(5);
    }
    // the base's share of the tool's twist at that base motion, and its rate
    Put(scene, x, d);
    const Eigen::Vector3d P = X_IT.translation() - TrueBaseState(scene, d).X_IB.translation();
    const Eigen::Vector3d w = V_est.tail<3>(), alpha = A_est.tail<3>();
    Vector6 v_b, v_b_dot;
    v_b << V_est.head<3>() + w.cross(P), w;
    v_b_dot << A_est.head<3>() + alpha.cross(P) +
                   w.cross(Eigen::Vector3d(SiteTwist(scene, d).head<3>() - V_est.head<3>())),
        alpha;
    t.mu_c_hat = t.M0 * v_b_dot + t.C0 * v_b - J_inv.transpose() * tau_c;
    t.f_ff -= t.mu_c_hat;
  } else if (v.extended_ude) {
    // eta_dot + d: the tool's twist with the arm still, only the base moving
    PlantState base_only = x;
    base_only.qd.setZero();
    Put(scene, base_only, d);
    const Vector6 base_twist = SiteTwist(scene, d);
    const Vector6 b_s = FirstOutput(c.G_f1, c.G_f1_bandwidth_scale, s.control.period, true),
                  b = FirstOutput(c.G_f1, c.G_f1_bandwidth_scale, s.control.period, false);
    // the filters on the products (the paper's form), or on the twist, times M0 and C0
    t.mu_c_hat = c.ude_filter_input == "velocity"
                     ? Vector6(c.G_f1_factor * t.M0 * b_s.cwiseProduct(base_twist) +
                               t.C0 * b.cwiseProduct(base_twist))
                     : Vector6(c.G_f1_factor * b_s.cwiseProduct(t.M0 * base_twist) +
                               b.cwiseProduct(t.C0 * base_twist));
    t.f_ff -= t.mu_c_hat;
  }
  t.f = t.f_ff + t.u;  // the UDE estimate applied at the first update is zero

  *tau = Clipped(scene, t.J.transpose() * t.f);
  t.f_fb = J_inv.transpose() * *tau - t.f_ff;
  *s_hat_next = Vector6::Zero();
  if (v.ude) {
    const Vector6 b_s = FirstOutput(c.G_f2, c.G_f2_bandwidth_scale, s.control.period, true);
    *s_hat_next =
        (c.ude_filter_input == "velocity" ? Vector6(t.M0 * b_s.cwiseProduct(t.x_dot))
                                          : Vector6(b_s.cwiseProduct(t.M0 * t.x_dot))) -
        FirstOutput(c.G_f2, c.G_f2_bandwidth_scale, s.control.period, false).cwiseProduct(t.f_fb);
  }
  mj_deleteData(d);
  return t;
}

class TaskTermsTest : public ::testing::Test {
 protected:
  TaskTermsTest() : s_(testing::DefaultScenario()), scene_(s_), twin_(testing::TwinModel(scene_)) {
    // the base drives diagonally and yaws; the arm near its start pose, every joint moving
    x_.base << 0.4, -0.3, 0.5;
    x_.base_rate << 0.3, -0.2, 0.6;
    x_.q = Eigen::Map<const Vector6>(s_.robot.initial_q.data());
    x_.q += Vector6(0.1, -0.15, 0.2, -0.1, 0.15, -0.2);
    x_.qd << 0.4, -0.3, 0.5, -0.6, 0.7, -0.8;
    mjData* d = mj_makeData(scene_.model());
    Put(scene_, x_, d);
    measured_ = testing::Measured(scene_, x_, d);
    measured_.F_S << 3.0, -12.0, 5.0, 0.4, -0.3, 0.2;
    // the reference a little off the tool's pose, moving, a force and gains on three axes
    const Eigen::Isometry3d X_IT = SitePose(d, scene_.index().site_tool);
    ref_.p = X_IT.translation() + Eigen::Vector3d(0.01, -0.02, 0.015);
    ref_.R = X_IT.linear() * Eigen::AngleAxisd(0.05, Eigen::Vector3d(1, 2, 3).normalized());
    ref_.V << 0.05, -0.04, 0.03, 0.1, -0.2, 0.15;
    ref_.A << 0.2, 0.1, -0.3, 0.5, 0.4, -0.6;
    ref_.f << 0.0, 15.0, 2.0, 0.0, 0.0, 0.5;
    ref_.K_f << 0.3, 0.5, 0.0, 0.0, 0.0, 0.1;
    mj_deleteData(d);
  }

  // every term of one controller's first update against the one formed from MuJoCo
  void Check(const char* id, TaskControllerVariant v, const TaskReference& ref,
             bool expect_clipped) {
    Check(id, v, ref, expect_clipped, x_, measured_, nullptr);
  }
  // the same at the state `x` as odometry and encoders measure it; with `imu`, C1_full reads the
  // base IMU, whose reading `measured` holds
  void Check(const char* id, TaskControllerVariant v, const TaskReference& ref, bool expect_clipped,
             const PlantState& x, const MeasuredState& measured, const BaseTruth* imu) {
    SCOPED_TRACE(id);
    TaskControlConfig config = TaskControlOf(s_.controller_sections);
    if (imu) config.base_acceleration = "imu";
    TaskImpedanceController controller(config, v);
    controller.Configure(MakeControllerContext(scene_, twin_, s_));
    controller.Reset(measured);
    Eigen::VectorXd tau(kN);
    controller.Update(measured, ref, tau);
    Vector6 tau_expected, s_hat_expected;
    const TaskTerms e =
        Expected(scene_, s_, v, x, measured, ref, &tau_expected, &s_hat_expected, imu);
    const TaskTerms& a = controller.terms();
    ASSERT_GT(Eigen::JacobiSVD<Matrix6>(a.J).singularValues()(5),
              TaskControlOf(s_.controller_sections).dls_threshold)
        << "the state must be away from the damped least squares";
    const double tight = 1e-9, diff = 1e-6;  // exact terms; terms with differences
    ExpectClose(a.J, e.J, tight, "J");
    ExpectClose(a.J_dot, e.J_dot, diff, "J_dot");
    ExpectClose(a.M0, e.M0, tight, "M0");
    ExpectClose(a.C0, e.C0, diff, "C0");
    ExpectClose(a.G0, e.G0, tight, "G0");
    ExpectClose(a.x_dot, e.x_dot, tight, "x_dot");
    ExpectClose(a.e, e.e, tight, "e");
    ExpectClose(a.e_dot, e.e_dot, diff, "e_dot");
    ExpectClose(a.f_e, e.f_e, tight, "f_e");
    ExpectClose(a.u, e.u, diff, "u");
    ExpectClose(a.mu_c_hat, e.mu_c_hat, diff, "mu_c_hat");
    ExpectClose(a.f_ff, e.f_ff, diff, "f_ff");
    EXPECT_EQ(a.s_hat, Vector6::Zero());
    ExpectClose(a.f, e.f, diff, "f");
    ExpectClose(Vector6(tau), tau_expected, diff, "tau");
    ExpectClose(a.f_fb, e.f_fb, diff, "f_fb");
    ExpectClose(controller.uncertainty_estimate(), s_hat_expected, diff, "s_hat after the update");
    // the case is what it says: the torques at their limits or not, and for C1 a coupling far
    // above the tolerance (the filters' first output from rest is small: 0.14 M0 v + 6e-4 C0 v)
    const Eigen::VectorXd limit = scene_.TorqueLimits();
    EXPECT_EQ((tau.cwiseAbs().array() >= limit.array() - 1e-12).any(), expect_clipped);
    if (v.extended_ude) {
      EXPECT_GT(a.mu_c_hat.norm(), 1e3 * diff * a.f_ff.norm());
    }
  }

  Scenario s_;
  Scene scene_;
  NominalModel twin_;
  PlantState x_;
  MeasuredState measured_;
  TaskReference ref_;
};

TEST_F(TaskTermsTest, EveryTermEqualsTheOneFormedFromMujoco) {
  for (const auto& [id, variant] : kVariants) {
    Check(id, variant, ref_, false);
  }
}

// ude_filter_input velocity: the filters take x_dot and eta_dot + d, M0 and C0 multiply their
// outputs; at this state (the filters' axes differ: 6 and 3 rad/s, M0 full) the estimates differ
// from the products' form
TEST_F(TaskTermsTest, TheUdeFiltersTheVelocitiesWhenAsked) {
  std::map<std::string, Vector6> estimate;
  for (const char* form : {"product", "velocity"}) {
    TaskControlOf(s_.controller_sections).ude_filter_input = form;
    for (const auto& [id, variant] : kVariants) {
      if (variant.ude) Check(id, variant, ref_, false);
    }
    TaskImpedanceController c1(TaskControlOf(s_.controller_sections), kVariants[0].second);
    c1.Configure(MakeControllerContext(scene_, twin_, s_));
    c1.Reset(measured_);
    Eigen::VectorXd tau(kN);
    c1.Update(measured_, ref_, tau);
    estimate[form] = c1.uncertainty_estimate();
  }
  EXPECT_GT((estimate["velocity"] - estimate["product"]).norm(), 1e-3 * estimate["product"].norm());
}

TEST_F(TaskTermsTest, TheUdeSeesTheWrenchThatTheLimitedTorquesApply) {
  TaskReference hard = ref_;
  hard.f(1) = 3000.0;  // far past what the joints can give
  for (const auto& [id, variant] : kVariants) {
    Check(id, variant, hard, true);
  }
}

// C1_full with the base IMU, the base yawed by 0.5 rad and accelerating (its velocity actuators
// driven off its velocity): the accelerometer's reading, in the mount's axes, is MuJoCo's body
// acceleration of the mount less gravity (mj_rnePostConstraint's cacc); the controller's base
// acceleration in {I} is MuJoCo's of the base's origin, its yaw rate the gyro's (the odometry's
// is off by 0.05 rad/s here, as a noisy one would be), every term as MuJoCo forms it.
TEST_F(TaskTermsTest, C1FullReadsTheBaseImuInTheRightFrames) {
  const mjModel* m = scene_.model();
  const SceneIndex& i = scene_.index();
  mjData* d = mj_makeData(m);
  Put(scene_, x_, d);
  const double push[3] = {0.05, -0.08, 0.1};
  for (int k = 0; k < 3; ++k) d->ctrl[i.base_actuator[k]] = x_.base_rate(k) + push[k];
  mj_forward(m, d);
  PlantIo io(scene_, testing::DefaultScenario().sensors, 5);
  MeasuredState read;
  read.Resize(kN);
  io.Measure(d, read);
  MeasuredState measured = measured_;
  measured.imu_accel = read.imu_accel;
  measured.imu_gyro = read.imu_gyro;
  measured.base.V_IB(5) += 0.05;

  // MuJoCo's accelerations: [angular; linear], less gravity (cacc carries -g), at the body's
  // origin, in {I} or in the body's own frame
  mj_rnePostConstraint(m, d);
  const auto acceleration = [&](const char* body, int local) {
    mjtNum a[6];
    mj_objectAcceleration(m, d, mjOBJ_BODY, mj_name2id(m, mjOBJ_BODY, body), a, local);
    return Eigen::Vector3d(a[3], a[4], a[5]);
  };
  const Eigen::Vector3d g(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
  BaseTruth truth;
  truth.a_I = (acceleration("mir_base", 0) + g).head<2>();
  mjtNum twist[6];
  mj_objectVelocity(m, d, mjOBJ_BODY, mj_name2id(m, mjOBJ_BODY, "mir_base"), twist, 0);
  truth.yaw_rate = twist[2];
  ASSERT_GT(truth.a_I.norm(), 1.0);  // the case is what it says: the base accelerating
  EXPECT_NEAR(truth.yaw_rate, x_.base_rate(2), 1e-12);
  EXPECT_LT((measured.imu_accel - acceleration("arm_base", 1)).norm(), 1e-9)
      << measured.imu_accel.transpose() << " against " << acceleration("arm_base", 1).transpose();
  EXPECT_LT((measured.imu_gyro - Eigen::Vector3d(0.0, 0.0, truth.yaw_rate)).norm(), 1e-12);
  mj_deleteData(d);

  // the controller's other terms are those of the state the odometry measures
  PlantState odometry = x_;
  odometry.base_rate(2) += 0.05;
  Check("C1_full", kVariants.back().second, ref_, false, odometry, measured, &truth);
}

// parallel_fp's every term against MuJoCo's: C4's terms at its stiffness and damping, with its
// proportional force gain on the force-controlled axes, plus the force integral after one
// period, T e_f, e_f = f_d + f_e in {I}, through K_I
TEST_F(TaskTermsTest, ParallelFpIsC4AtItsGainsPlusTheForceIntegral) {
  const ParallelFpConfig c = s_.controller_sections.Get<ParallelFpConfig>(kParallelFpSection);
  Scenario s = s_;
  TaskControlConfig& as_c4 = TaskControlOf(s.controller_sections);
  as_c4.K_d = c.K_P;
  as_c4.D_d = c.D;
  TaskReference ref = ref_;
  for (int i = 0; i < 6; ++i) ref.K_f(i) = ref_.K_f(i) != 0.0 ? c.K_F : 0.0;
  Vector6 tau_expected, unused;
  const TaskTerms e =
      Expected(scene_, s, kVariants[3].second, x_, measured_, ref, &tau_expected, &unused);
  ParallelForcePositionController controller(c);
  controller.Configure(MakeControllerContext(scene_, twin_, s_));
  controller.Reset(measured_);
  Eigen::VectorXd tau(kN);
  controller.Update(measured_, ref_, tau);
  const ParallelFpTerms& a = controller.terms();

  mjData* d = mj_makeData(scene_.model());
  Put(scene_, x_, d);
  const Matrix6 B_IA = BlockDiagonal(BodyPose(d, scene_.index().body_arm_base).linear());
  mj_deleteData(d);
  Vector6 e_f = ref_.f + B_IA * e.f_e;
  for (int i = 0; i < 6; ++i) e_f(i) = ref_.K_f(i) != 0.0 ? e_f(i) : 0.0;
  const Vector6 z = s_.control.period * e_f;
  const Vector6 f = e.f + B_IA.transpose() * (c.K_I * z);
  const Vector6 tau_f = Clipped(scene_, e.J.transpose() * f);
  const double tight = 1e-9, diff = 1e-6;
  ExpectClose(a.M0, e.M0, tight, "M0");
  ExpectClose(a.C0, e.C0, diff, "C0");
  ExpectClose(a.G0, e.G0, tight, "G0");
  ExpectClose(a.e, e.e, tight, "e");
  ExpectClose(a.e_dot, e.e_dot, diff, "e_dot");
  ExpectClose(a.f_e, e.f_e, tight, "f_e");
  ExpectClose(a.e_f, e_f, tight, "e_f");
  ExpectClose(a.z, z, tight, "z");
  ExpectClose(a.f, f, diff, "f");
  ExpectClose(Vector6(tau), tau_f, diff, "tau");
  EXPECT_GT((f - e.f).norm(), 1e3 * diff * f.norm());  // the integral is there
}

// the admittance's every term against MuJoCo's: its first step from rest (the filter's
// a f_e, the mass's F / M), the compliant reference as the moving mount sees it (differences
// of the displaced reference along the base's motion), and the inner loop's torque from
// mj_fullM, mj_rne (the arm on a still base), the site Jacobian in {A} and its rate
TEST_F(TaskTermsTest, AdmittanceTermsEqualThoseFormedFromMujoco) {
  const AdmittanceConfig c = s_.controller_sections.Get<AdmittanceConfig>(kAdmittanceSection);
  const JointPdConfig& pd = JointPdOf(s_.controller_sections);
  AdmittanceController controller(c, pd);
  controller.Configure(MakeControllerContext(scene_, twin_, s_));
  controller.Reset(measured_);
  Eigen::VectorXd tau(kN);
  controller.Update(measured_, ref_, tau);
  const AdmittanceTermsOf<6>& a = controller.terms();

  Vector6 tau_c4, unused;
  const TaskTerms c4 =
      Expected(scene_, s_, kVariants[3].second, x_, measured_, ref_, &tau_c4, &unused);
  const mjModel* m = scene_.model();
  const SceneIndex& i = scene_.index();
  mjData* d = mj_makeData(m);
  Put(scene_, x_, d);
  const Eigen::Isometry3d X_IA = BodyPose(d, i.body_arm_base), X_IT = SitePose(d, i.site_tool);
  const Eigen::Matrix3d R_AI = X_IA.linear().transpose();
  const Vector6 f_e = BlockDiagonal(X_IA.linear()) * c4.f_e;  // in {I}
  const Vector6 w = c.ft_filter_coefficient * f_e;
  Vector6 F, xdd;
  for (int k = 0; k < 6; ++k) {
    F(k) = ref_.K_f(k) != 0.0 ? w(k) + ref_.f(k) : c.selected_axes[k] * w(k);
    xdd(k) = F(k) / c.mass[k];
  }
  const double T = s_.control.period;
  const Vector6 xd = T * xdd, x = T * xd;
  TaskReference compliant = ref_;
  compliant.p += x.head<3>();
  compliant.R = Eigen::AngleAxisd(x.tail<3>().norm(), x.tail<3>().normalized()) * ref_.R;
  compliant.V += xd;
  compliant.A += xdd;
  const MountReference mount = InMount(scene_, x_, compliant);
  Vector6 e;
  e.head<3>() = R_AI * (X_IT.translation() - X_IA.translation()) - mount.p;
  e.tail<3>() = Log(R_AI * X_IT.linear() * (R_AI * compliant.R).transpose());
  const Matrix6 J_inv = c4.J.inverse();
  const Vector6 qdd_c = J_inv * (mount.A - c4.J_dot * x_.qd);
  const Vector6 kp = Eigen::Map<const Vector6>(pd.kp.data());
  const Vector6 kd = Eigen::Map<const Vector6>(pd.kd.data());
  const Vector6 theta = testing::ArmMassMatrix(scene_, d) * qdd_c + ArmBias(scene_, x_, x_.qd) -
                        kp.cwiseProduct(J_inv * e) -
                        kd.cwiseProduct(J_inv * (c4.J * x_.qd - mount.V));
  const Vector6 tau_expected = Clipped(scene_, theta);
  mj_deleteData(d);
  const double tight = 1e-9, diff = 1e-6;
  ExpectClose(a.f_e, f_e, tight, "f_e");
  ExpectClose(a.w, w, tight, "w");
  ExpectClose(a.F, F, tight, "F");
  ExpectClose(a.xdd, xdd, tight, "xdd");
  ExpectClose(a.xd, xd, tight, "xd");
  ExpectClose(a.x, x, tight, "x");
  ExpectClose(a.xd_c, mount.V, diff, "xd_c");
  ExpectClose(a.xdd_c, mount.A, diff, "xdd_c");
  ExpectClose(a.e, e, diff, "e");
  ExpectClose(Vector6(a.qdd_c), qdd_c, diff, "qdd_c");
  ExpectClose(Vector6(a.theta), theta, diff, "theta");
  ExpectClose(Vector6(tau), tau_expected, diff, "tau");
}

TEST_F(TaskTermsTest, TheYawingBaseShowsInTheWorldFrameJacobianRate) {
  // the state exercises B_dot J_A: J_hat's rate differs from diag(R, R) J_A's rate alone
  mjData* d = mj_makeData(scene_.model());
  Put(scene_, x_, d);
  const Matrix6 B = BlockDiagonal(BodyPose(d, scene_.index().body_arm_base).linear());
  const Matrix6 J_I_dot =
      Derivative(scene_, x_, [&](const mjData* at) { return WorldJacobian(scene_, at); });
  const Matrix6 J_A_dot = Derivative(scene_, x_, [&](const mjData* at) {
    return Matrix6(BlockDiagonal(BodyPose(at, scene_.index().body_arm_base).linear().transpose()) *
                   WorldJacobian(scene_, at));
  });
  EXPECT_GT((J_I_dot - B * J_A_dot).norm(), 0.1 * J_I_dot.norm());
  mj_deleteData(d);
}

}  // namespace
}  // namespace mmbench

// src/studies/coupling_validation.h: with the plant's exact parameters and accelerations the
// predicted mount wrench is the measured one; with set B and odometry the errors are reported;
// what the study says C1 feeds forward is what C1 feeds forward when it acts.
#include "studies/coupling_validation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "config/problems.h"
#include "controllers/registry.h"
#include "controllers/task_impedance.h"
#include "model/urdf_chain.h"
#include "scenario/load.h"
#include "sim/run_scenario.h"
#include "support/cli.h"
#include "support/twin.h"

namespace mmbench {
namespace {

const std::string kScenario =
    std::string(MMBENCH_SOURCE_DIR) + "/scenarios/paper/coupling_validation.yaml";

// a short run: 3 s at rest (1 s to settle, then the 2 s of the static part), 12 s of motion
const std::vector<std::string> kShort = {"duration=15", "base.motion.start_time=3"};

// The twin of the plant's arm (tests/support/twin.h) with the mount body (arm_base) put in
// front: the twin's chain starts after it, the mount sensor carries it.
KDL::Chain TwinWithMount(const Scene& scene) {
  const mjModel* m = scene.model();
  const int b = scene.index().body_arm_base;
  const mjtNum* ipos = m->body_ipos + 3 * b;
  const mjtNum* iquat = m->body_iquat + 4 * b;
  const mjtNum* inertia = m->body_inertia + 3 * b;
  const KDL::Frame X_AC(KDL::Rotation::Quaternion(iquat[1], iquat[2], iquat[3], iquat[0]),
                        KDL::Vector(ipos[0], ipos[1], ipos[2]));
  const KDL::RigidBodyInertia I_C(
      m->body_mass[b], KDL::Vector::Zero(),
      KDL::RotationalInertia(inertia[0], inertia[1], inertia[2], 0.0, 0.0, 0.0));
  KDL::Chain chain;
  chain.addSegment(
      KDL::Segment("mount", KDL::Joint(KDL::Joint::None), KDL::Frame::Identity(), X_AC * I_C));
  chain.addChain(ChainFromUrdf(testing::TwinUrdf(scene), "twin", "base_link", "tool_center"));
  return chain;
}

TEST(CouplingValidationTest, ExactModelAndAccelerationPredictTheMountForce) {
  const Scenario s = LoadScenario(kScenario, kShort);
  const Scene scene(s);
  const NominalModel twin(TwinWithMount(scene), testing::TwinOptions(scene));
  const CouplingStudy study = RunCouplingStudy(scene, twin, s);
  ASSERT_TRUE(study.result.status.ok()) << study.result.status.reason;

  // after the start (a 2 m/s^2 step that rings the PD-held arm), the base still shakes the arm,
  // and the rigid prediction from the exact acceleration matches within 1 % RMS
  const CouplingErrors e = ComputeCouplingErrors(study.samples, s.base.motion.start_time + 1.0);
  ASSERT_GT(e.samples, 1000);
  for (int i = 0; i < 2; ++i) {
    EXPECT_GT(e.rms_measured(i), 0.3) << "axis " << i;
    EXPECT_LT(e.exact.rmse(i), 0.01 * e.rms_measured(i)) << "axis " << i;
    // the filtered prediction lags and carries the odometry noise: only finite here
    EXPECT_TRUE(std::isfinite(study.errors.predicted.rmse(i))) << "axis " << i;
  }
}

// C1 acting, keeping what it feeds forward at every update
class FeedforwardRecorder : public Controller {
 public:
  explicit FeedforwardRecorder(const Scenario& s) : c1_(MakeController("C1", s)) {}
  void Configure(const ControllerContext& context) override { c1_->Configure(context); }
  void Reset(const MeasuredState& state) override { c1_->Reset(state); }
  void Update(const MeasuredState& state, const TaskReference& reference,
              Eigen::VectorXd& tau) noexcept override {
    c1_->Update(state, reference, tau);
    fed.push_back(dynamic_cast<const TaskImpedanceController&>(*c1_).coupling_estimate());
  }
  std::vector<Vector6> fed;

 private:
  std::unique_ptr<Controller> c1_;
};

TEST(CouplingValidationTest, TheStudysC1FeedsForwardWhatTheActingC1Does) {
  // the observer's C1 runs on its own measurements: the same noise in the same order
  Scenario s = LoadScenario(kScenario, {"duration=6", "base.motion.start_time=3"});
  const Scene scene(s);
  const NominalModel nominal = MakeNominalModel(s);
  FeedforwardRecorder c1(s);
  CouplingObserver observer(scene, nominal, s);
  ASSERT_TRUE(RunEpisode(scene, nominal, s, c1, nullptr, &observer).status.ok());
  const std::vector<CouplingSample> samples = observer.Samples();
  ASSERT_EQ(samples.size(), c1.fed.size());
  int moving = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    ASSERT_EQ(samples[i].paper_mu_c, c1.fed[i]) << "tick " << i;
    moving += samples[i].paper_mu_c.norm() > 0.1;
  }
  EXPECT_GT(moving, 100);
}

TEST(CouplingValidationTest, WithTheExactModelTheNetPredictionBeatsThePapersMuC) {
  // the twin's net coupling errs only by G_f1's estimate of the base's motion; the paper's mu_c
  // misses the arm's own reaction as well
  const Scenario s = LoadScenario(kScenario, kShort);
  const Scene scene(s);
  const NominalModel twin = testing::TwinModel(scene);
  const CouplingStudy study = RunCouplingStudy(scene, twin, s);
  ASSERT_TRUE(study.result.status.ok()) << study.result.status.reason;
  const CouplingErrors e = ComputeCouplingErrors(study.samples, s.base.motion.start_time + 1.0);
  for (int i = 0; i < 2; ++i) {
    EXPECT_GT(e.rms_net_true(i), 0.01) << "axis " << i;
    EXPECT_LT(e.net_predicted.rmse(i), 0.5 * e.paper_mu_c.rmse(i)) << "axis " << i;
  }
}

TEST(CouplingValidationTest, WithTheImuC1FullFollowsTheStartOfTheBase) {
  // the accelerometer has no filter lag: the net prediction's error from the base's start on
  // is a fraction of the one through s G_f1 of the odometry
  const auto errors = [](const char* source) {
    std::vector<std::string> overrides = kShort;
    overrides.push_back(std::string("task_control.base_acceleration=") + source);
    const Scenario s = LoadScenario(kScenario, overrides);
    const Scene scene(s);
    const CouplingStudy study = RunCouplingStudy(scene, testing::TwinModel(scene), s);
    EXPECT_TRUE(study.result.status.ok()) << study.result.status.reason;
    return study.errors;
  };
  const CouplingErrors odometry = errors("odometry"), imu = errors("imu");
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(imu.net_predicted.rmse(i), 0.3 * odometry.net_predicted.rmse(i)) << "axis " << i;
    EXPECT_EQ(imu.paper_mu_c.rmse(i), odometry.paper_mu_c.rmse(i)) << "C1 has no IMU";
  }
}

TEST(CouplingValidationTest, ThePhaseFitRecoversKnownShares) {
  // y = 2 a + 3 v + 0.5 on a sinusoid: a and v in quadrature, so each share is separable
  std::vector<double> y, a, v;
  for (int k = 0; k < 400; ++k) {
    const double t = 0.01 * k;
    a.push_back(-std::sin(3.0 * t));
    v.push_back(std::cos(3.0 * t) / 3.0);
    y.push_back(2.0 * a.back() + 3.0 * v.back() + 0.5);
  }
  const PhaseFit f = FitPhase(y, a, v);
  EXPECT_NEAR(f.m, 2.0, 1e-9);
  EXPECT_NEAR(f.b, 3.0, 1e-9);
  EXPECT_NEAR(f.c, 0.5, 1e-9);
  EXPECT_NEAR(f.r2, 1.0, 1e-12);
  EXPECT_EQ(FitPhase(std::vector<double>(400, 1.0), a, v).r2, 0.0);
}

TEST(CouplingValidationTest, TheCommandWritesItsOutputs) {
  const testing::TempDir dir("coupling_cli", false);
  std::string args = "coupling " + kScenario + " --out " + dir.path().string();
  for (const std::string& o : kShort) args += " --set " + o;
  const testing::Outcome r = testing::RunMmbench(args);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"coupling.csv", "coupling.json", "coupling.md", "scenario.resolved.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.path() / f)) << f;
  }
  std::ifstream in(dir.path() / "coupling.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* kind : {"predicted_sGf1", "exact_acceleration"}) {
    for (const char* m : {"rmse", "mae"}) {
      for (const char* a : {"fx", "fy"}) {
        EXPECT_TRUE(std::isfinite(j[kind][m][a].get<double>())) << kind << ' ' << m << ' ' << a;
        EXPECT_TRUE(std::isfinite(j["task_space"]["net_predicted_C1_full"][m][a].get<double>()));
        EXPECT_TRUE(std::isfinite(j["task_space"]["paper_mu_c_C1"][m][a].get<double>()));
        EXPECT_TRUE(
            std::isfinite(j["task_space"]["paper_surplus_fit"][a]["b_N_s_per_m"].get<double>()));
      }
    }
  }
}

TEST(CouplingValidationTest, ABaseStartingAtOnceOrARunTooShortIsNamed) {
  const auto problems = [](const std::vector<std::string>& overrides) -> std::string {
    try {
      CheckCouplingTimes(LoadScenario(kScenario, overrides), "c.yaml", 1.0);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(problems({}), "");
  EXPECT_EQ(problems({"duration=0.5", "base.motion.start_time=0"}),
            "c.yaml: base.motion.start_time: the coupling validation needs the base at rest "
            "for 2 s first, so a start_time of at least that, got 0\n"
            "c.yaml: duration: the coupling validation needs 1 s of motion after "
            "base.motion.start_time (0 s), so a duration of at least 1 s, got 0.5\n");
  EXPECT_NE(problems({"duration=10.5"}).find("duration: "), std::string::npos);
}

}  // namespace
}  // namespace mmbench

// The measurement noise (src/sim/plant_io.h, scenario section sensors): every odometry, F/T
// and IMU channel carries zero-mean white Gaussian noise of its own stated standard deviation,
// independent of the other channels; encoders are exact; the same seed repeats it, another seed
// changes it; the IMU's noise leaves the others' as they are; the IMU reads the base's motion.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "sim/plant_io.h"
#include "support/twin.h"

namespace mmbench {
namespace {

// each channel's sigma different, so that a channel given another's noise is caught
const std::vector<std::string> kNoise = {
    "sensors.ft_force_noise=0.7",        "sensors.ft_torque_noise=0.05",
    "sensors.odom_position_noise=0.004", "sensors.odom_yaw_noise=0.003",
    "sensors.odom_linear_noise=0.02",    "sensors.odom_angular_noise=0.01",
    "sensors.imu_accel_noise=0.03",      "sensors.imu_gyro_noise=0.002"};

constexpr int kChannels = 18;  // x, y, yaw, v_x, v_y, yaw rate, F_S (6), accelerometer, gyro

// the noise of one measurement: what it read less the truth
std::array<double, kChannels> Noise(const Scene& scene, const mjData* d, const MeasuredState& s) {
  const SceneIndex& x = scene.index();
  const Eigen::Matrix3d R = s.base.X_IB.linear();
  std::array<double, kChannels> n{};
  n[0] = s.base.X_IB.translation().x() - d->qpos[x.base_qpos[0]];
  n[1] = s.base.X_IB.translation().y() - d->qpos[x.base_qpos[1]];
  n[2] = std::atan2(R(1, 0), R(0, 0)) - d->qpos[x.base_qpos[2]];
  n[3] = s.base.V_IB(0) - d->qvel[x.base_dof[0]];
  n[4] = s.base.V_IB(1) - d->qvel[x.base_dof[1]];
  n[5] = s.base.V_IB(5) - d->qvel[x.base_dof[2]];
  for (int k = 0; k < 3; ++k) {
    n[6 + k] = s.F_S(k) - d->sensordata[x.flange_force + k];
    n[9 + k] = s.F_S(3 + k) - d->sensordata[x.flange_torque + k];
    n[12 + k] = s.imu_accel(k) - d->sensordata[x.base_accel + k];
    n[15 + k] = s.imu_gyro(k) - d->sensordata[x.base_gyro + k];
  }
  return n;
}

class SensorNoiseTest : public ::testing::Test {
 protected:
  SensorNoiseTest()
      : scenario_(testing::DefaultScenario(kNoise)),
        scene_(scenario_),
        data_(testing::StartState(scene_.model(), scene_, scenario_)) {
    // a base away from the origin, turned and moving, and an arm in motion
    mjData* d = data_.get();
    const SceneIndex& x = scene_.index();
    const double base_q[3] = {0.4, -0.2, 0.3}, base_v[3] = {0.1, -0.05, 0.2};
    for (int i = 0; i < 3; ++i) {
      d->qpos[x.base_qpos[i]] = base_q[i];
      d->qvel[x.base_dof[i]] = base_v[i];
    }
    for (int i = 0; i < 6; ++i) d->qvel[x.arm_dof[i]] = 0.1 * (i + 1);
    mj_forward(scene_.model(), d);
  }

  std::vector<std::array<double, kChannels>> Sample(std::uint64_t seed, int n) {
    return Sample(scenario_.sensors, seed, n);
  }
  std::vector<std::array<double, kChannels>> Sample(const SensorConfig& sensors, std::uint64_t seed,
                                                    int n) {
    PlantIo io(scene_, sensors, seed);
    MeasuredState s;
    s.Resize(6);
    std::vector<std::array<double, kChannels>> out;
    const SceneIndex& x = scene_.index();
    for (int k = 0; k < n; ++k) {
      io.Measure(data_.get(), s);
      out.push_back(Noise(scene_, data_.get(), s));
      for (int i = 0; i < 6; ++i) {  // the encoders are exact
        EXPECT_EQ(s.q(i), data_->qpos[x.arm_qpos[i]]);
        EXPECT_EQ(s.qd(i), data_->qvel[x.arm_dof[i]]);
      }
      EXPECT_EQ(s.base.V_IB.segment<3>(2).norm(), 0.0);  // planar base: no v_z, roll or pitch rate
    }
    return out;
  }

  Scenario scenario_;
  Scene scene_;
  testing::DataPtr data_;
};

TEST_F(SensorNoiseTest, EachChannelHasItsStatedSigmaAndIsWhiteAndIndependent) {
  const SensorConfig& c = scenario_.sensors;
  const double sigma[kChannels] = {
      c.odom_position_noise, c.odom_position_noise, c.odom_yaw_noise,  c.odom_linear_noise,
      c.odom_linear_noise,   c.odom_angular_noise,  c.ft_force_noise,  c.ft_force_noise,
      c.ft_force_noise,      c.ft_torque_noise,     c.ft_torque_noise, c.ft_torque_noise,
      c.imu_accel_noise,     c.imu_accel_noise,     c.imu_accel_noise, c.imu_gyro_noise,
      c.imu_gyro_noise,      c.imu_gyro_noise};
  const int n = 20000;
  const std::vector<std::array<double, kChannels>> noise = Sample(5, n);
  // standard errors of n independent Gaussian samples: the mean sigma/sqrt(n), the standard
  // deviation sigma/sqrt(2n), a correlation 1/sqrt(n); each is checked to 5 of them
  const double z = 5.0;
  for (int ch = 0; ch < kChannels; ++ch) {
    double mean = 0.0, var = 0.0;
    for (const auto& s : noise) mean += s[ch] / n;
    for (const auto& s : noise) var += (s[ch] - mean) * (s[ch] - mean) / (n - 1);
    const double sd = std::sqrt(var);
    EXPECT_NEAR(mean, 0.0, z * sigma[ch] / std::sqrt(n)) << "channel " << ch;
    EXPECT_NEAR(sd, sigma[ch], z * sigma[ch] / std::sqrt(2.0 * n)) << "channel " << ch;
    // Gaussian: the kurtosis is 3, with a standard error of sqrt(24/n)
    double m4 = 0.0;
    for (const auto& s : noise) m4 += std::pow(s[ch] - mean, 4) / n;
    EXPECT_NEAR(m4 / (var * var), 3.0, z * std::sqrt(24.0 / n)) << "channel " << ch;
    // white: no correlation from one sample to the next few
    for (int lag = 1; lag <= 3; ++lag) {
      double r = 0.0;
      for (int k = lag; k < n; ++k) r += (noise[k][ch] - mean) * (noise[k - lag][ch] - mean);
      EXPECT_NEAR(r / ((n - lag) * var), 0.0, z / std::sqrt(n))
          << "channel " << ch << " lag " << lag;
    }
    // independent of the next channel (the same draw used twice would correlate fully)
    const int other = (ch + 1) % kChannels;
    double r = 0.0, var_other = 0.0;
    for (const auto& s : noise) {
      r += (s[ch] - mean) * s[other];
      var_other += s[other] * s[other];
    }
    EXPECT_NEAR(r / std::sqrt(var * (n - 1) * var_other), 0.0, z / std::sqrt(n))
        << "channels " << ch << ", " << other;
  }
}

TEST_F(SensorNoiseTest, TheSameSeedRepeatsAnotherChangesIt) {
  const auto a = Sample(9, 50), again = Sample(9, 50), other = Sample(10, 50);
  int differ = 0;
  for (int k = 0; k < 50; ++k) {
    EXPECT_EQ(a[k], again[k]) << k;
    for (int ch = 0; ch < kChannels; ++ch) differ += a[k][ch] != other[k][ch];
  }
  EXPECT_EQ(differ, 50 * kChannels);
}

TEST_F(SensorNoiseTest, TheImusNoiseLeavesTheOtherChannelsAsTheyAre) {
  // with every other channel noisy, and with an odd number of them (the paper's scenarios: no
  // odometry position noise), so that no draw of one stream can stand in for the other's
  SensorConfig odd = scenario_.sensors;
  odd.odom_position_noise = 0.0;
  odd.odom_yaw_noise = 0.0;
  for (const SensorConfig& with_imu : {scenario_.sensors, odd}) {
    SensorConfig without_imu = with_imu;
    without_imu.imu_accel_noise = without_imu.imu_gyro_noise = 0.0;
    const auto with = Sample(with_imu, 9, 50), without = Sample(without_imu, 9, 50);
    for (int k = 0; k < 50; ++k) {
      for (int ch = 0; ch < 12; ++ch) EXPECT_EQ(with[k][ch], without[k][ch]) << k << ' ' << ch;
      for (int ch = 12; ch < kChannels; ++ch) EXPECT_EQ(without[k][ch], 0.0) << k << ' ' << ch;
    }
  }
}

TEST_F(SensorNoiseTest, TheImuReadsTheBasesAccelerationLessGravityAndItsRate) {
  // the base driven hard while turning: its origin accelerates at its slides' qacc
  const Scenario quiet = testing::DefaultScenario();
  mjData* d = data_.get();
  const SceneIndex& x = scene_.index();
  for (int i = 0; i < 3; ++i) d->ctrl[x.base_actuator[i]] = 0.5 * (i + 1);
  mj_forward(scene_.model(), d);
  PlantIo io(scene_, quiet.sensors, 5);
  MeasuredState m;
  m.Resize(6);
  io.Measure(d, m);
  const Eigen::Vector3d a(d->qacc[x.base_dof[0]], d->qacc[x.base_dof[1]], 0.0);
  ASSERT_GT(a.norm(), 1.0);
  const Eigen::Matrix3d R_IB = TrueBaseState(scene_, d).X_IB.linear();
  const Eigen::Vector3d specific_force = R_IB.transpose() * (a + Eigen::Vector3d(0.0, 0.0, 9.81));
  EXPECT_LT((m.imu_accel - specific_force).norm(), 1e-9) << m.imu_accel.transpose();
  EXPECT_LT((m.imu_gyro - Eigen::Vector3d(0.0, 0.0, d->qvel[x.base_dof[2]])).norm(), 1e-12);
}

TEST(SensorNoiseOffTest, WithoutNoiseTheMeasurementIsTheTruth) {
  const Scenario s = testing::DefaultScenario();
  const Scene scene(s);
  testing::DataPtr d = testing::StartState(scene.model(), scene, s);
  PlantIo io(scene, s.sensors, 5);
  MeasuredState m;
  m.Resize(6);
  io.Measure(d.get(), m);
  for (double n : Noise(scene, d.get(), m)) EXPECT_EQ(n, 0.0);
}

}  // namespace
}  // namespace mmbench

// The inertias that mmbench import-urdf lumps: a hand fixed on the tool link at a turned origin,
// two fingers on prismatic joints at others, a camera with mass fixed on the hand, and a pedestal
// fixed to the root, each with its inertial frame turned and a full tensor. Each lumped body's
// mass, centre of mass and tensor against KDL's sum of the links' RigidBodyInertia moved by
// their joints; and the imported arm's joint-space inertia against MuJoCo's own of the URDF
// loaded as it is (MuJoCo fuses the fixed links itself and moves the fingers as joints, held at
// the positions the import lumps them at), mj_fullM at the same joint positions.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <kdl/frames.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <memory>
#include <random>
#include <regex>
#include <set>

#include "robot_import/test_robot.h"
#include "support/cli.h"

namespace mmbench {
namespace {

namespace fs = std::filesystem;

using testing::ModelPtr;
constexpr auto Load = testing::LoadModel;

// below the small arm's link2 (the tool link) and its root, every origin and inertial frame
// turned about an axis of its own
const char* const kLumps = R"(
  <link name="pedestal">
    <inertial>
      <origin xyz="0.02 -0.03 0.05" rpy="0.3 -0.2 0.9"/>
      <mass value="2.0"/>
      <inertia ixx="0.03" ixy="0.004" ixz="-0.002" iyy="0.05" iyz="0.003" izz="0.04"/>
    </inertial>
  </link>
  <joint name="pedestal_joint" type="fixed">
    <parent link="base"/><child link="pedestal"/>
    <origin xyz="0.1 0.05 -0.1" rpy="-0.5 0.4 0.8"/>
  </joint>
  <link name="hand">
    <inertial>
      <origin xyz="0.01 0.02 0.04" rpy="0.7 0.1 -0.4"/>
      <mass value="0.8"/>
      <inertia ixx="0.002" ixy="0.0003" ixz="0.0001" iyy="0.003" iyz="-0.0002" izz="0.0025"/>
    </inertial>
  </link>
  <joint name="hand_joint" type="fixed">
    <parent link="link2"/><child link="hand"/>
    <origin xyz="0.12 0.03 -0.02" rpy="0.4 -0.7 1.1"/>
  </joint>
  <link name="finger">
    <inertial>
      <origin xyz="0 0.01 0.03" rpy="-0.6 0.3 0.2"/>
      <mass value="0.3"/>
      <inertia ixx="0.0004" ixy="0.00005" ixz="0" iyy="0.0006" iyz="0.00004" izz="0.0005"/>
    </inertial>
  </link>
  <joint name="finger_joint" type="prismatic">
    <parent link="hand"/><child link="finger"/>
    <origin xyz="0.02 -0.01 0.06" rpy="1.2 0.5 -0.3"/>
    <axis xyz="0.6 0.8 0"/>
    <limit lower="0.01" upper="0.04" effort="20" velocity="0.2"/>
  </joint>
  <link name="finger2">
    <inertial>
      <origin xyz="0.01 0 0.02" rpy="0.4 0 -0.8"/>
      <mass value="0.25"/>
      <inertia ixx="0.0003" ixy="0" ixz="0.00003" iyy="0.0005" iyz="0" izz="0.0004"/>
    </inertial>
  </link>
  <joint name="finger2_joint" type="prismatic">
    <parent link="hand"/><child link="finger2"/>
    <origin xyz="-0.02 0.01 0.06" rpy="-0.9 0.2 0.4"/>
    <axis xyz="0 0.6 -0.8"/>
    <limit lower="0.02" upper="0.05" effort="20" velocity="0.2"/>
  </joint>
  <link name="camera">
    <inertial>
      <origin xyz="0.005 0 0.01" rpy="0.2 0.9 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0.00002" ixz="0.00001" iyy="0.00015" iyz="0" izz="0.00012"/>
    </inertial>
  </link>
  <joint name="camera_joint" type="fixed">
    <parent link="hand"/><child link="camera"/>
    <origin xyz="-0.03 0.04 0.02" rpy="-1.0 0.2 0.6"/>
  </joint>
)";

// the fingers' default positions: 0 held into their limits
constexpr double kFinger = 0.01, kFinger2 = 0.02;

KDL::Frame ToKdl(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  return KDL::Frame(KDL::Rotation::Quaternion(x, y, z, w),
                    KDL::Vector(p.position.x, p.position.y, p.position.z));
}

class ImportInertiaTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir("import_inertia");
    urdf_ = new std::string(testing::TestArmUrdf(kLumps));
    const fs::path file = testing::WriteTestRobot(dir_->path(), *urdf_);
    const testing::Outcome r = testing::RunMmbench(
        "import-urdf " + file.string() + " --out " + Out().string() + " --tool-link link2" +
        " --package-path test_description=" + (dir_->path() / "robot").string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("lumped onto the tool link link2"), std::string::npos) << r.output;
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete urdf_;
  }
  static fs::path Out() { return dir_->path() / "imported"; }

  // the link's <inertial> as KDL's rigid-body inertia in the link frame
  static KDL::RigidBodyInertia Inertia(const urdf::ModelInterface& model, const std::string& link) {
    const urdf::Inertial& in = *model.getLink(link)->inertial;
    return ToKdl(in.origin) * KDL::RigidBodyInertia(in.mass, KDL::Vector::Zero(),
                                                    KDL::RotationalInertia(in.ixx, in.iyy, in.izz,
                                                                           in.ixy, in.ixz, in.iyz));
  }
  static KDL::Frame Origin(const urdf::ModelInterface& model, const std::string& joint) {
    return ToKdl(model.getJoint(joint)->parent_to_joint_origin_transform);
  }

  // body `name` of `m` against KDL's `expected`, in the body's frame
  static void ExpectBody(const mjModel* m, const char* name, KDL::RigidBodyInertia expected) {
    SCOPED_TRACE(name);
    const int b = mj_name2id(m, mjOBJ_BODY, name);
    ASSERT_GE(b, 0);
    EXPECT_NEAR(m->body_mass[b], expected.getMass(), 1e-12);
    const Eigen::Quaterniond iq(m->body_iquat[4 * b], m->body_iquat[4 * b + 1],
                                m->body_iquat[4 * b + 2], m->body_iquat[4 * b + 3]);
    const Eigen::Matrix3d I =
        iq * Eigen::Vector3d(m->body_inertia + 3 * b).asDiagonal() * iq.inverse();
    const KDL::RotationalInertia I_kdl =
        expected.RefPoint(expected.getCOG()).getRotationalInertia();
    // to 1e-6 of the tensor's scale: MuJoCo diagonalises it iteratively
    double tol = 0.0;
    for (double x : I_kdl.data) tol = std::max(tol, 1e-6 * std::abs(x));
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(m->body_ipos[3 * b + i], expected.getCOG()(i), 1e-12);
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(I(i, j), I_kdl.data[3 * i + j], tol) << i << j;
    }
  }

  static testing::TempDir* dir_;
  static std::string* urdf_;
};
testing::TempDir* ImportInertiaTest::dir_ = nullptr;
std::string* ImportInertiaTest::urdf_ = nullptr;

TEST_F(ImportInertiaTest, LumpedBodiesAreKdlsSumOfTheTurnedLinks) {
  const urdf::ModelInterfaceSharedPtr u = urdf::parseURDF(*urdf_);
  ASSERT_TRUE(u);
  const ModelPtr m = Load(Out() / "scene.xml");
  ASSERT_TRUE(m);
  const KDL::Frame hand = Origin(*u, "hand_joint");
  const KDL::Frame finger =
      hand * Origin(*u, "finger_joint") * KDL::Frame(kFinger * KDL::Vector(0.6, 0.8, 0.0));
  const KDL::Frame finger2 =
      hand * Origin(*u, "finger2_joint") * KDL::Frame(kFinger2 * KDL::Vector(0.0, 0.6, -0.8));
  ExpectBody(m.get(), "link2",
             Inertia(*u, "link2") + hand * Inertia(*u, "hand") + finger * Inertia(*u, "finger") +
                 finger2 * Inertia(*u, "finger2") +
                 hand * Origin(*u, "camera_joint") * Inertia(*u, "camera"));
  // the root (massless here) and the pedestal fixed to it: the mount arm_base
  ExpectBody(m.get(), "arm_base", Origin(*u, "pedestal_joint") * Inertia(*u, "pedestal"));
}

TEST_F(ImportInertiaTest, TheArmsInertiaIsMujocosOwnOfTheUrdfAsItIs) {
  // MuJoCo reads the URDF without its visuals (MuJoCo has no COLLADA reader)
  const std::string plain =
      std::regex_replace(*urdf_, std::regex("<visual>[\\s\\S]*?</visual>"), "");
  testing::WriteFile(dir_->path() / "plain/arm.urdf", plain);
  const ModelPtr urdf = Load(dir_->path() / "plain/arm.urdf");
  const ModelPtr imported = Load(Out() / "scene.xml");
  ASSERT_TRUE(urdf && imported);
  // mmbench's own bodies on the arm (its wiping tool) are not the URDF's: left out
  const urdf::ModelInterfaceSharedPtr u = urdf::parseURDF(*urdf_);
  const int arm_base = mj_name2id(imported.get(), mjOBJ_BODY, "arm_base");
  int left_out = 0;
  for (int b = arm_base + 1; b < imported->nbody; ++b) {
    bool below = false;
    for (int p = b; p > 0; p = imported->body_parentid[p]) below = below || p == arm_base;
    const char* name = mj_id2name(imported.get(), mjOBJ_BODY, b);
    if (below && (!name || !u->getLink(name))) {
      imported->body_mass[b] = 0.0;
      for (int k = 0; k < 3; ++k) imported->body_inertia[3 * b + k] = 0.0;
      ++left_out;
    }
  }
  ASSERT_LE(left_out, 1);
  mjData* du = mj_makeData(urdf.get());
  mjData* di = mj_makeData(imported.get());
  const auto dof = [](const mjModel* model, const char* joint) {
    return model->jnt_dofadr[mj_name2id(model, mjOBJ_JOINT, joint)];
  };
  const auto qpos = [](const mjModel* model, mjData* d, const char* joint) -> mjtNum& {
    return d->qpos[model->jnt_qposadr[mj_name2id(model, mjOBJ_JOINT, joint)]];
  };
  ASSERT_GE(mj_name2id(urdf.get(), mjOBJ_JOINT, "finger_joint"), 0);
  EXPECT_LT(mj_name2id(imported.get(), mjOBJ_JOINT, "finger_joint"), 0);
  std::mt19937_64 rng(33);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), slide(-0.2, 0.2);
  const char* joints[] = {"j1", "j2"};
  for (int trial = 0; trial < 5; ++trial) {
    const double q[] = {angle(rng), slide(rng)};
    for (int k = 0; k < 2; ++k) {
      qpos(urdf.get(), du, joints[k]) = q[k];
      qpos(imported.get(), di, joints[k]) = q[k];
    }
    qpos(urdf.get(), du, "finger_joint") = kFinger;
    qpos(urdf.get(), du, "finger2_joint") = kFinger2;
    mj_forward(urdf.get(), du);
    mj_forward(imported.get(), di);
    std::vector<mjtNum> Mu(urdf->nv * urdf->nv), Mi(imported->nv * imported->nv);
    mj_fullM(urdf.get(), Mu.data(), du->qM);
    mj_fullM(imported.get(), Mi.data(), di->qM);
    for (int r = 0; r < 2; ++r) {
      for (int c = 0; c < 2; ++c) {
        const int ru = dof(urdf.get(), joints[r]), cu = dof(urdf.get(), joints[c]);
        const int ri = dof(imported.get(), joints[r]), ci = dof(imported.get(), joints[c]);
        const double armature = r == c ? imported->dof_armature[ri] - urdf->dof_armature[ru] : 0.0;
        EXPECT_NEAR(Mi[ri * imported->nv + ci] - armature, Mu[ru * urdf->nv + cu], 1e-9)
            << "M(" << joints[r] << ", " << joints[c] << ") trial " << trial;
      }
    }
  }
  mj_deleteData(du);
  mj_deleteData(di);
}

// a link whose principal moments break the triangle inequality (0.001 + 0.001 < 0.004, as CAD
// exports sometimes give, and MuJoCo refuses) gets the smaller two raised by half the deficit
// each (plus 1e-6 of the largest), in the plant and in the nominal model
TEST(ImportInertiaRaised, AnUnphysicalInertiaIsMadePhysicalInBothModels) {
  const testing::TempDir dir("import_unphysical");
  std::string urdf = testing::TestArmUrdf();
  const std::string from =
      "ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.002\" iyz=\"0\" izz=\"0.002\"";
  urdf.replace(urdf.find(from), from.size(),
               "ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.001\" iyz=\"0\" izz=\"0.004\"");
  const fs::path file = testing::WriteTestRobot(dir.path(), urdf);
  const fs::path out = dir.path() / "imported";
  const testing::Outcome r =
      testing::RunMmbench("import-urdf " + file.string() + " --out " + out.string() +
                          " --package-path test_description=" + (dir.path() / "robot").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("inertia of link link2 made physical"), std::string::npos) << r.output;
  const double small = 0.001 + 0.001 + 1e-6 * 0.004;
  const std::unique_ptr<mjModel, decltype(&mj_deleteModel)> m(
      mj_loadXML((out / "scene.xml").c_str(), nullptr, nullptr, 0), mj_deleteModel);
  ASSERT_TRUE(m);
  const int b = mj_name2id(m.get(), mjOBJ_BODY, "link2");
  std::vector<double> moments(m->body_inertia + 3 * b, m->body_inertia + 3 * b + 3);
  std::sort(moments.begin(), moments.end());
  EXPECT_NEAR(moments[0], small, 1e-12);
  EXPECT_NEAR(moments[1], small, 1e-12);
  EXPECT_NEAR(moments[2], 0.004, 1e-12);
  const urdf::ModelInterfaceSharedPtr nominal =
      urdf::parseURDF(testing::ReadFile(out / "robot.urdf"));
  ASSERT_TRUE(nominal);
  const urdf::Inertial& in = *nominal->getLink("link2")->inertial;
  EXPECT_NEAR(in.ixx, small, 1e-12);
  EXPECT_NEAR(in.iyy, small, 1e-12);
  EXPECT_NEAR(in.izz, 0.004, 1e-12);
  EXPECT_NEAR(in.ixy, 0.0, 1e-12);
}

}  // namespace
}  // namespace mmbench

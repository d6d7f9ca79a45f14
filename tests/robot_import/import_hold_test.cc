// mmbench import-urdf on descriptions as they are published: rooted at ROS's "world", with a
// two-finger hand (moving and mimic finger joints) below the tool link, scaled meshes, file://
// paths and joint <dynamics>. Each imports, its lumped hand weighs what KDL's sum of the links
// says, and its generated scenario holds still under the joint hold, also pushed by a torque
// without joint friction. A mimic joint in the arm is refused; a link "world" renamed.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <kdl/frames.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <map>
#include <random>
#include <sstream>

#include "model/nominal_model.h"
#include "robot_import/import.h"
#include "robot_import/test_robot.h"
#include "scenario/load.h"
#include "scene/scene.h"
#include "support/cli.h"
#include "support/plant_terms.h"

namespace mmbench {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

// imports `urdf` (written into dir) with `options`; returns the output folder
fs::path Import(const testing::TempDir& dir, const std::string& urdf, const std::string& options,
                std::string* output = nullptr) {
  const fs::path file = testing::WriteTestRobot(dir.path(), urdf);
  const fs::path out = dir.path() / "imported";
  const testing::Outcome r = testing::RunMmbench(
      "import-urdf " + file.string() + " --out " + out.string() +
      " --package-path test_description=" + (dir.path() / "robot").string() + options);
  EXPECT_EQ(r.code, 0) << r.output;
  if (output) *output = r.output;
  return out;
}

// runs the hold scenario of `imported` for 2 s with `sets`; returns the largest |qd| over its last
// second (rad/s), -1 when the run failed
double HeldSpeed(const fs::path& imported, const std::string& sets = "") {
  const fs::path run = imported.parent_path() / "run";
  const testing::Outcome r =
      testing::RunMmbench("run " + (imported / "hold.yaml").string() + " --out " + run.string() +
                          " --set duration=2" + sets);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(ReadFile(run / "metrics.json").find("\"state\": \"ok\""), std::string::npos);
  std::istringstream csv(ReadFile(run / "timeseries.csv"));
  std::string line, cell;
  std::getline(csv, line);
  std::vector<std::string> header;
  for (std::istringstream h(line); std::getline(h, cell, ',');) header.push_back(cell);
  double fastest = -1.0;
  while (std::getline(csv, line)) {
    std::istringstream row(line);
    double t = 0.0;
    for (size_t k = 0; k < header.size() && std::getline(row, cell, ','); ++k) {
      if (header[k] == "t") t = std::stod(cell);
      if (t >= 1.0 && header[k].rfind("qd", 0) == 0) {
        fastest = std::max(fastest, std::abs(std::stod(cell)));
      }
    }
  }
  fs::remove_all(run);
  return fastest;
}

// no friction or damping of the joints, a torque on every joint to push the arm off initial_q:
// the hold alone stops it (its slowest motion left, the base rocking on its wheels' gains)
const std::string kPushed =
    " --set robot.joint_friction=0 --set robot.joint_damping=0"
    " --set 'robot.joint_torque_disturbance=[2, 2, 1, 0.2, 0.1, 0.01]'";
constexpr double kPushedSpeed = 0.02;  // rad/s, over the run's last second

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};

// The nominal model of an import (robot.urdf from its root "world", `armature` per joint) against
// the plant of its scenario.yaml at random states: the mass matrix, and the tool's Jacobian when
// `jacobian`.
void ExpectNominalModelIsThePlant(const fs::path& imported, const std::vector<double>& armature,
                                  bool jacobian, unsigned seed) {
  const Scenario s = LoadScenario(imported / "scenario.yaml");
  const Scene scene(s);
  NominalModelOptions options;
  options.root_link = "world";
  options.armature = armature;
  const NominalModel nominal = NominalModel::FromUrdfFile(imported / "robot.urdf", options);
  NominalDynamics dynamics(nominal);
  NominalTerms terms;
  terms.Resize(6);
  mjData* d = mj_makeData(scene.model());
  std::mt19937_64 rng(seed);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q, qd;
    testing::RandomArmState(scene, d, rng, q, qd);
    dynamics.Compute(q, qd, terms);
    EXPECT_LT((terms.M - testing::ArmMassMatrix(scene, d)).cwiseAbs().maxCoeff(), 1e-8);
    if (jacobian) {
      EXPECT_LT((terms.J - testing::ToolJacobianInA(scene, d)).cwiseAbs().maxCoeff(), 1e-8);
    }
  }
  mj_deleteData(d);
}

TEST(ImportHoldTest, UrdfOfTheUr5eHoldsStill) {
  testing::TempDir dir("import_hold_ur5e");
  const std::string urdf = ReadFile(fs::path(MMBENCH_SOURCE_DIR) / "models/ur5e_nominal.urdf");
  const fs::path out = Import(dir, urdf, " --tool-link tool0");
  EXPECT_LT(HeldSpeed(out), 1e-6);
  EXPECT_LT(HeldSpeed(out, kPushed), kPushedSpeed);
}

TEST(ImportHoldTest, WorldRootWithJointDynamicsImportsAndHoldsStill) {
  testing::TempDir dir("import_hold_world");
  const std::string urdf =
      Replace(testing::Ur5eUrdfWithVisuals(testing::kWorldRoot), "<child link=\"wrist_1_link\"/>",
              "<child link=\"wrist_1_link\"/><dynamics damping=\"0.5\" "
              "friction=\"1\"/>");
  // the shoulder's mesh by a file:// path (the package:// and relative ones stay)
  const std::string tetra = "file://" + (dir.path() / "robot/meshes/tetra.stl").string();
  std::string output;
  const fs::path out = Import(dir, Replace(urdf, "\"meshes/tetra.stl\"", "\"" + tetra + "\""),
                              " --armature 0.01", &output);
  EXPECT_NE(output.find("armature 0.01"), std::string::npos) << output;
  EXPECT_NE(output.find("robot.joint_damping 0.5"), std::string::npos) << output;

  // "world" is MuJoCo's world body only; the root and base_link are the mount arm_base
  const std::unique_ptr<mjModel, ModelDeleter> m(
      mj_loadXML((out / "scene.xml").c_str(), nullptr, nullptr, 0));
  ASSERT_TRUE(m);
  EXPECT_EQ(mj_name2id(m.get(), mjOBJ_BODY, "world"), 0);
  EXPECT_LT(mj_name2id(m.get(), mjOBJ_BODY, "base_link"), 0);
  const int wrist_1 = m->jnt_dofadr[mj_name2id(m.get(), mjOBJ_JOINT, "wrist_1_joint")];
  EXPECT_EQ(m->dof_damping[wrist_1], 0.5);
  EXPECT_EQ(m->dof_frictionloss[wrist_1], 1.0);
  EXPECT_EQ(m->dof_armature[wrist_1], 0.01);
  for (const char* mesh :
       {"shoulder_link_visual0_0", "forearm_link_visual0_0", "tool0_visual0_0"}) {
    EXPECT_GE(mj_name2id(m.get(), mjOBJ_MESH, mesh), 0) << mesh;
  }
  const std::string scenario = ReadFile(out / "scenario.yaml");
  EXPECT_NE(scenario.find("nominal_root_link: world"), std::string::npos) << scenario;
  EXPECT_NE(scenario.find("joint_damping: 0.5"), std::string::npos) << scenario;
  EXPECT_NE(scenario.find("joint_friction: 1"), std::string::npos) << scenario;

  // the nominal model (root "world", armature from the scenario) is the plant's
  ExpectNominalModelIsThePlant(out, std::vector<double>(6, 0.01), true, 5);

  EXPECT_LT(HeldSpeed(out), 1e-6);
  EXPECT_LT(HeldSpeed(out, kPushed), kPushedSpeed);
}

class HandImport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir("import_hand");
    urdf_ = new std::string(testing::WithoutToolCenter(
        testing::Ur5eUrdfWithVisuals(std::string(testing::kWorldRoot) + testing::kTwoFingerHand)));
    out_ = new fs::path(Import(*dir_, *urdf_, " --tool-link hand", &output_));
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete urdf_;
    delete out_;
  }
  static testing::TempDir* dir_;
  static std::string* urdf_;
  static fs::path* out_;
  static std::string output_;
};
testing::TempDir* HandImport::dir_ = nullptr;
std::string* HandImport::urdf_ = nullptr;
fs::path* HandImport::out_ = nullptr;
std::string HandImport::output_;

TEST_F(HandImport, SaysWhatItLumped) {
  EXPECT_NE(output_.find("lumped onto the tool link hand"), std::string::npos) << output_;
  for (const char* link : {"left_finger", "right_finger", "hand_camera", "(0.1 kg)"}) {
    EXPECT_NE(output_.find(link), std::string::npos) << link << " in " << output_;
  }
}

// KDL's sum of the links' rigid-body inertias, fingers at 0.01 m and 0.015 m (the limit and the
// mimic's offset), against the MuJoCo body and the nominal URDF's hand link
TEST_F(HandImport, HandCarriesTheFingersInertiaAtTheirDefaultPositions) {
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(*urdf_);
  ASSERT_TRUE(urdf);
  const auto inertia = [&](const std::string& link) {  // in the link frame
    const urdf::Inertial& in = *urdf->getLink(link)->inertial;
    const urdf::Pose& o = in.origin;
    double x, y, z, w;
    o.rotation.getQuaternion(x, y, z, w);
    const KDL::Frame F_LI(KDL::Rotation::Quaternion(x, y, z, w),
                          KDL::Vector(o.position.x, o.position.y, o.position.z));
    return F_LI * KDL::RigidBodyInertia(
                      in.mass, KDL::Vector::Zero(),
                      KDL::RotationalInertia(in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz));
  };
  const KDL::Frame left(KDL::Vector(0, 0.01, 0.0584)), right(KDL::Vector(0, -0.015, 0.0584));
  KDL::RigidBodyInertia hand =
      inertia("hand") + left * inertia("left_finger") + right * inertia("right_finger");
  EXPECT_NEAR(hand.getMass(), 0.7, 1e-12);
  const KDL::RotationalInertia I_kdl = hand.RefPoint(hand.getCOG()).getRotationalInertia();

  const std::unique_ptr<mjModel, ModelDeleter> m(
      mj_loadXML((*out_ / "scene.xml").c_str(), nullptr, nullptr, 0));
  ASSERT_TRUE(m);
  const int b = mj_name2id(m.get(), mjOBJ_BODY, "hand");
  ASSERT_GE(b, 0);
  for (const char* lumped : {"left_finger", "right_finger", "hand_camera"}) {
    EXPECT_LT(mj_name2id(m.get(), mjOBJ_BODY, lumped), 0) << lumped;
    EXPECT_LT(mj_name2id(m.get(), mjOBJ_JOINT, (std::string(lumped) + "_joint").c_str()), 0);
  }
  EXPECT_NEAR(m->body_mass[b], 0.7, 1e-12);
  const Eigen::Quaterniond iq(m->body_iquat[4 * b], m->body_iquat[4 * b + 1],
                              m->body_iquat[4 * b + 2], m->body_iquat[4 * b + 3]);
  const Eigen::Matrix3d I_mujoco =
      iq * Eigen::Vector3d(m->body_inertia + 3 * b).asDiagonal() * iq.inverse();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(m->body_ipos[3 * b + i], hand.getCOG()(i), 1e-12);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(I_mujoco(i, j), I_kdl.data[3 * i + j], 1e-9);
  }

  // the nominal model's hand link the same, so its mass matrix is the plant's
  ExpectNominalModelIsThePlant(*out_, std::vector<double>(6, kDefaultArmature), false, 3);
}

TEST_F(HandImport, ScaledMeshesOfTheHandAreOnIt) {
  const std::unique_ptr<mjModel, ModelDeleter> m(
      mj_loadXML((*out_ / "scene.xml").c_str(), nullptr, nullptr, 0));
  ASSERT_TRUE(m);
  // bounding boxes in the hand's frame: the cube (10 x 20 x 30 cm) scaled by 0.5 at its origin;
  // the tetrahedron (0.1 m) scaled by 0.2 x 0.2 x 0.4 on the left finger, at 0.01 m
  struct Expected {
    const char* mesh;
    Eigen::Vector3d lo, hi;
  };
  const Expected meshes[] = {{"hand_visual0_0", {0, 0, 0}, {0.05, 0.1, 0.15}},
                             {"hand_visual0_1", {0, 0, 0}, {0.05, 0.1, 0.15}},
                             {"left_finger_visual0_0", {0, 0.01, 0.0584}, {0.02, 0.03, 0.0984}}};
  const int hand = mj_name2id(m.get(), mjOBJ_BODY, "hand");
  for (const Expected& e : meshes) {
    const int mesh = mj_name2id(m.get(), mjOBJ_MESH, e.mesh);
    ASSERT_GE(mesh, 0) << e.mesh;
    int geom = -1;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_dataid[g] == mesh && m->geom_type[g] == mjGEOM_MESH) geom = g;
    }
    ASSERT_GE(geom, 0) << e.mesh;
    EXPECT_EQ(m->geom_bodyid[geom], hand) << e.mesh;
    const auto [lo, hi] = testing::MeshBoxInBody(m.get(), geom, mesh);
    EXPECT_LT((lo - e.lo).cwiseAbs().maxCoeff(), 1e-6) << e.mesh << ": " << lo.transpose();
    EXPECT_LT((hi - e.hi).cwiseAbs().maxCoeff(), 1e-6) << e.mesh << ": " << hi.transpose();
  }
  // the fingers' collision boxes meet the wall as every link's do (contype 1)
  int boxes = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    boxes += m->geom_bodyid[g] == hand && m->geom_type[g] == mjGEOM_BOX && m->geom_contype[g] == 1;
  }
  EXPECT_EQ(boxes, 2);
}

// the fingers' boxes (0.04 m long, centred on the finger frames 0.0584 m out along the hand's z)
// reach 0.0784 m: mmbench's tool body sits there on the hand, and the nominal tool_center 0.03 m
// beyond it
TEST_F(HandImport, TheToolIsHeldPastTheFingers) {
  constexpr double kReach = 0.0584 + 0.02;
  const std::unique_ptr<mjModel, ModelDeleter> m(
      mj_loadXML((*out_ / "scene.xml").c_str(), nullptr, nullptr, 0));
  ASSERT_TRUE(m);
  const int tool = mj_name2id(m.get(), mjOBJ_BODY, "tool");
  ASSERT_GE(tool, 0);
  EXPECT_EQ(m->body_parentid[tool], mj_name2id(m.get(), mjOBJ_BODY, "hand"));
  EXPECT_NEAR(m->body_pos[3 * tool], 0.0, 1e-12);
  EXPECT_NEAR(m->body_pos[3 * tool + 1], 0.0, 1e-12);
  EXPECT_NEAR(m->body_pos[3 * tool + 2], kReach, 1e-9);
  const urdf::ModelInterfaceSharedPtr nominal = urdf::parseURDF(ReadFile(*out_ / "robot.urdf"));
  ASSERT_TRUE(nominal);
  const urdf::Vector3& p =
      nominal->getJoint("hand-tool_center")->parent_to_joint_origin_transform.position;
  EXPECT_NEAR(p.x, 0.0, 1e-9);
  EXPECT_NEAR(p.y, 0.0, 1e-9);
  EXPECT_NEAR(p.z, kReach + 0.03, 1e-9);
  EXPECT_NE(output_.find("mmbench's tool held 0.0784 m"), std::string::npos) << output_;
}

TEST_F(HandImport, HoldsStill) {
  EXPECT_LT(HeldSpeed(*out_), 1e-6);
  EXPECT_LT(HeldSpeed(*out_, kPushed), kPushedSpeed);
}

TEST(ImportHoldTest, MimicJointInTheArmIsRefused) {
  testing::TempDir dir("import_mimic_arm");
  const fs::path file = testing::WriteTestRobot(
      dir.path(), Replace(testing::Ur5eUrdfWithVisuals(), "<child link=\"wrist_3_link\"/>",
                          "<child link=\"wrist_3_link\"/><mimic joint=\"wrist_2_joint\"/>"));
  const testing::Outcome r = testing::RunMmbench(
      "import-urdf " + file.string() + " --out " + (dir.path() / "out").string() +
      " --package-path test_description=" + (dir.path() / "robot").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("joint 'wrist_3_joint' mimics joint 'wrist_2_joint'"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

// without --tool-link, the link at which the fingers branch off is the tool link
TEST(ImportHoldTest, AHandIsFoundWithoutToolLink) {
  testing::TempDir dir("import_hand_no_tool");
  std::string output;
  const fs::path out =
      Import(dir, testing::WithoutToolCenter(testing::Ur5eUrdfWithVisuals(testing::kTwoFingerHand)),
             "", &output);
  EXPECT_NE(output.find("hand: 2 finger joints (left_finger_joint, right_finger_joint)"),
            std::string::npos)
      << output;
  EXPECT_NE(output.find("its link hand the tool link"), std::string::npos) << output;
  EXPECT_NE(output.find("lumped onto the tool link hand"), std::string::npos) << output;
  const std::unique_ptr<mjModel, ModelDeleter> m(
      mj_loadXML((out / "scene.xml").c_str(), nullptr, nullptr, 0));
  ASSERT_TRUE(m);
  EXPECT_EQ(m->body_parentid[mj_name2id(m.get(), mjOBJ_BODY, "tool")],
            mj_name2id(m.get(), mjOBJ_BODY, "hand"));
  for (const char* finger : {"left_finger_joint", "right_finger_joint"}) {  // lumped
    EXPECT_LT(mj_name2id(m.get(), mjOBJ_JOINT, finger), 0) << finger;
  }
}

// The same two-finger hand with its link's frame turned by pi about x, so that its z points back
// into the arm and its fingers sit on its -z (as Kinova's Jaco hand is described): mmbench's tool
// is held past the fingers on that side, pointing away from the arm, where the upright hand holds
// it, in the plant and in the nominal model
TEST(ImportHoldTest, AHandAlongItsLinksMinusZHoldsTheToolWhereTheUprightHandDoes) {
  const std::string upright = testing::WithoutToolCenter(
      testing::Ur5eUrdfWithVisuals(std::string(testing::kWorldRoot) + testing::kTwoFingerHand));
  std::string flipped =
      Replace(upright, "<origin xyz=\"0 0 0.01\" rpy=\"0 0 0.7853981633974483\"/>",
              "<origin xyz=\"0 0 0.01\" rpy=\"3.141592653589793 0 0.7853981633974483\"/>");
  // the fingers' frames where they were: turned back by pi about x in the hand's new frame
  for (int finger = 0; finger < 2; ++finger) {
    flipped = Replace(flipped, "<origin xyz=\"0 0 0.0584\"/>",
                      "<origin xyz=\"0 0 -0.0584\" rpy=\"3.141592653589793 0 0\"/>");
  }
  std::map<std::string, Eigen::Isometry3d> tool;  // the tool body's pose at zero joint angles
  for (const auto& [name, urdf] : {std::pair{"upright", upright}, {"flipped", flipped}}) {
    testing::TempDir dir(std::string("import_hand_") + name);
    std::string output;
    const fs::path out = Import(dir, urdf, "", &output);
    EXPECT_NE(output.find("its link hand the tool link"), std::string::npos) << output;
    EXPECT_NE(output.find("mmbench's tool held 0.0784 m"), std::string::npos) << output;
    const std::unique_ptr<mjModel, ModelDeleter> m(
        mj_loadXML((out / "scene.xml").c_str(), nullptr, nullptr, 0));
    ASSERT_TRUE(m);
    mjData* d = mj_makeData(m.get());
    mj_forward(m.get(), d);
    const int b = mj_name2id(m.get(), mjOBJ_BODY, "tool");
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(d->xpos + 3 * b);
    X.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * b);
    tool[name] = X;
    mj_deleteData(d);
    ExpectNominalModelIsThePlant(out, std::vector<double>(6, kDefaultArmature), true, 7);
  }
  EXPECT_LT((tool["flipped"].translation() - tool["upright"].translation()).norm(), 1e-9);
  EXPECT_LT((tool["flipped"].linear() - tool["upright"].linear()).cwiseAbs().maxCoeff(), 1e-9);
}

// fingers of long travel (0.5 m: an axis, not a finger) are no hand: the two chains are refused
TEST(ImportHoldTest, BranchesThatAreNoFingersSayWhatToDo) {
  testing::TempDir dir("import_no_fingers");
  const fs::path file = testing::WriteTestRobot(
      dir.path(),
      Replace(testing::WithoutToolCenter(testing::Ur5eUrdfWithVisuals(testing::kTwoFingerHand)),
              "lower=\"0.01\" upper=\"0.04\"", "lower=\"0.01\" upper=\"0.5\""));
  const testing::Outcome r = testing::RunMmbench(
      "import-urdf " + file.string() + " --out " + (dir.path() / "out").string() +
      " --package-path test_description=" + (dir.path() / "robot").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("link 'hand' branches"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--tool-link"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

// an expanded description that keeps a commented-out macro call (xArm's) and xacro's namespace
// declaration (ROS's generated UR10) is URDF
TEST(ImportHoldTest, ACommentedOutXacroCallIsNoXacro) {
  testing::TempDir dir("import_xacro_comment");
  Import(dir,
         Replace(Replace(testing::TestArmUrdf(), "<link name=\"sensor\"/>",
                         "<link name=\"sensor\"/><!-- <xacro:plugin namespace=\"${ns}\"/> -->"),
                 "<robot name=\"test_arm\">",
                 "<robot name=\"test_arm\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">"),
         "");
}

// limits of 0 are reported with what was taken in their place, not taken as the arm's silently
TEST(ImportHoldTest, LimitsOfZeroAreReported) {
  testing::TempDir dir("import_zero_limits");
  std::string output;
  Import(dir,
         Replace(testing::TestArmUrdf(), "effort=\"100\" velocity=\"1\"",
                 "effort=\"0\" velocity=\"0\""),
         "", &output);
  EXPECT_NE(output.find("no effort limit (missing or 0) on joint(s) j2: torque limit 1000 N m"),
            std::string::npos)
      << output;
  EXPECT_NE(output.find("no velocity limit (missing or 0) on joint(s) j2: 3.14"), std::string::npos)
      << output;
  EXPECT_EQ(output.find("joint(s) j1"), std::string::npos) << output;
}

// a link "world" below the root (here the fixed sensor frame of the small arm) is renamed
TEST(ImportHoldTest, LinkNamedWorldBelowTheRootIsRenamed) {
  testing::TempDir dir("import_world_link");
  std::string urdf = testing::TestArmUrdf();
  for (size_t at; (at = urdf.find("\"sensor\"")) != std::string::npos;) {
    urdf.replace(at, 8, "\"world\"");
  }
  const fs::path out = Import(dir, urdf, "");
  const std::unique_ptr<mjModel, ModelDeleter> m(
      mj_loadXML((out / "scene.xml").c_str(), nullptr, nullptr, 0));
  ASSERT_TRUE(m);
  const int renamed = mj_name2id(m.get(), mjOBJ_BODY, "world_link");
  ASSERT_GT(renamed, 0);
  EXPECT_EQ(m->body_parentid[renamed], mj_name2id(m.get(), mjOBJ_BODY, "link1"));
}

}  // namespace
}  // namespace mmbench

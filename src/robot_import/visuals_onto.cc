#include "robot_import/visuals_onto.h"

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <memory>
#include <random>

#include "config/problems.h"
#include "model/kdl_eigen.h"
#include "model/urdf_chain.h"
#include "record/output_dir.h"
#include "robot_import/link_geoms.h"
#include "robot_import/mjcf_writer.h"
#include "robot_import/rigid_body.h"
#include "robot_import/urdf_tree.h"
#include "robot_import/xml_util.h"
#include "sim/plant_io.h"

namespace mmbench {
namespace {

namespace fs = std::filesystem;
using Pose = Eigen::Isometry3d;

// how closely the link frames must follow the bodies (m; rotation matrix entries)
constexpr double kTolerance = 1e-9;
constexpr int kTrials = 5;  // random joint positions checked

struct MujocoDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// a URDF link that has a body in the scene
struct LinkOnBody {
  const urdf::Link* link;
  int body;
  bool own;                        // the body of the link's name (for the root: or arm_base)
  KDL::Chain chain;                // from the URDF's root link
  std::vector<int> qpos;           // the scene's qpos address of each moving joint of `chain`
  Pose offset = Pose::Identity();  // the link frame in the body frame at the scene's qpos0
};

class TreeMatcher {
 public:
  TreeMatcher(const urdf::ModelInterface& urdf, const std::string& urdf_file, const mjModel* m)
      : urdf_(urdf), file_(urdf_file), m_(m) {}

  // the links with a body, a parent before its children
  std::vector<LinkOnBody> Match() {
    const urdf::Link& root = *urdf_.getRoot();
    // not MuJoCo's world body, which a ROS description's root link "world" would name
    int body = mj_name2id(m_, mjOBJ_BODY, root.name.c_str());
    if (body <= 0) body = mj_name2id(m_, mjOBJ_BODY, "arm_base");
    if (body >= 0) Add(root, body, true);
    return std::move(links_);
  }

 private:
  void Fail(const urdf::Link& link, const std::string& message) const {
    throw InputError({file_, 0, 0}, "", "link '" + link.name + "': " + message);
  }

  // `link` and those below it; `parent_body` holds the link's parent link
  void Visit(const urdf::Link& link, int parent_body) {
    const urdf::Joint& joint = *link.parent_joint;
    const int own = mj_name2id(m_, mjOBJ_BODY, link.name.c_str());
    if (joint.type == urdf::Joint::FIXED) {
      Add(link, own >= 0 ? own : parent_body, own >= 0);
      return;
    }
    if (own < 0) return;  // moved by a joint the scene lacks: it and its subtree stay off
    const int j = mj_name2id(m_, mjOBJ_JOINT, joint.name.c_str());
    const int type = joint.type == urdf::Joint::PRISMATIC ? mjJNT_SLIDE : mjJNT_HINGE;
    if (j < 0 || m_->jnt_bodyid[j] != own || m_->jnt_type[j] != type) {
      Fail(link, "its joint '" + joint.name + "' is not a " +
                     (type == mjJNT_SLIDE ? "slide" : "hinge") + " of the scene's body '" +
                     link.name + "'");
    }
    Add(link, own, true);
  }

  void Add(const urdf::Link& link, int body, bool own) {
    LinkOnBody l{&link, body, own, ChainFromUrdfFile(file_, urdf_.getRoot()->name, link.name), {}};
    for (const KDL::Segment& s : l.chain.segments) {
      if (s.getJoint().getType() == KDL::Joint::None) continue;
      l.qpos.push_back(
          m_->jnt_qposadr[mj_name2id(m_, mjOBJ_JOINT, s.getJoint().getName().c_str())]);
    }
    links_.push_back(std::move(l));
    for (const urdf::LinkSharedPtr& child : link.child_links) Visit(*child, body);
  }

  const urdf::ModelInterface& urdf_;
  const std::string& file_;
  const mjModel* m_;
  std::vector<LinkOnBody> links_;
};

// the link frame in its body's frame, the joints of both models at d->qpos
Pose LinkInBody(const mjData* d, int root_body, const LinkOnBody& l) {
  KDL::JntArray q(l.qpos.size());
  for (size_t i = 0; i < l.qpos.size(); ++i) q(i) = d->qpos[l.qpos[i]];
  KDL::Frame X_RL;
  KDL::ChainFkSolverPos_recursive(l.chain).JntToCart(q, X_RL);
  return BodyPose(d, l.body).inverse() * BodyPose(d, root_body) * ToEigen(X_RL);
}

// Sets the offsets of `links` at the scene's qpos0 and checks that the URDF's link frames keep
// them at random joint positions, and that the joint axes agree
void CheckKinematics(const mjModel* m, mjData* d, std::vector<LinkOnBody>& links,
                     const std::string& urdf_file) {
  const auto fail = [&](const LinkOnBody& l, const std::string& message) {
    throw InputError({urdf_file, 0, 0}, "", "link '" + l.link->name + "': " + message);
  };
  const int root_body = links.front().body;
  mj_kinematics(m, d);
  for (LinkOnBody& l : links) {
    l.offset = LinkInBody(d, root_body, l);
    const urdf::Joint* joint = l.link->parent_joint.get();
    if (!l.own || !joint || joint->type == urdf::Joint::FIXED) continue;
    const Eigen::Vector3d axis = BodyPose(d, l.body).linear() * l.offset.linear() *
                                 Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
    const Eigen::Vector3d scene_axis(d->xaxis +
                                     3 * mj_name2id(m, mjOBJ_JOINT, joint->name.c_str()));
    if ((axis - scene_axis).cwiseAbs().maxCoeff() > kTolerance) {
      fail(l, "the axis of joint '" + joint->name + "' is " +
                  Numbers({axis.x(), axis.y(), axis.z()}) +
                  " in the world at the scene's qpos0, the scene's " +
                  Numbers({scene_axis.x(), scene_axis.y(), scene_axis.z()}));
    }
  }
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> angle(-mjPI, mjPI), slide(-0.5, 0.5);
  for (int trial = 0; trial < kTrials; ++trial) {
    for (int j = 0; j < m->njnt; ++j) {
      if (m->jnt_type[j] == mjJNT_HINGE) d->qpos[m->jnt_qposadr[j]] = angle(rng);
      if (m->jnt_type[j] == mjJNT_SLIDE) d->qpos[m->jnt_qposadr[j]] = slide(rng);
    }
    mj_kinematics(m, d);
    for (const LinkOnBody& l : links) {
      if (!l.own) continue;  // fixed to a link that is checked
      const double error =
          (LinkInBody(d, root_body, l).matrix() - l.offset.matrix()).cwiseAbs().maxCoeff();
      if (error > kTolerance) {
        fail(l, "its frame does not move with the scene's body '" +
                    std::string(mj_id2name(m, mjOBJ_BODY, l.body)) +
                    "': at random joint positions it leaves its offset at qpos0 by up to " +
                    Numbers({error}) + " (the models differ in a joint origin or axis)");
      }
    }
  }
}

}  // namespace

VisualsSummary ImportVisualsOnto(const VisualsOptions& o) {
  const urdf::ModelInterfaceSharedPtr urdf = ParseUrdfFile(o.urdf);
  char error[1024] = "";
  const std::unique_ptr<mjModel, MujocoDeleter> m(
      mj_loadXML(o.scene.c_str(), nullptr, error, sizeof(error)));
  if (!m) throw InputError({o.scene, 0, 0}, "", std::string("MuJoCo cannot load it: ") + error);
  const std::unique_ptr<mjData, MujocoDeleter> d(mj_makeData(m.get()));

  std::vector<LinkOnBody> links = TreeMatcher(*urdf, o.urdf, m.get()).Match();
  if (links.empty()) {
    throw InputError({o.urdf, 0, 0}, "",
                     "the scene " + o.scene + " has no body named after the root link '" +
                         urdf->getRoot()->name + "', nor mmbench's mount body 'arm_base'");
  }
  CheckKinematics(m.get(), d.get(), links, o.urdf);
  std::map<std::string, const LinkOnBody*> on_body;
  for (const LinkOnBody& l : links) on_body[l.link->name] = &l;
  const std::vector<PendingGeom> pending = CollectGeoms(*urdf, o.urdf, o.packages, {}, false);
  for (const PendingGeom& p : pending) {
    if (!on_body.count(p.link)) {
      throw InputError({o.urdf, 0, 0}, "",
                       "link '" + p.link + "' has a <visual> but no body in " + o.scene +
                           ": none of its name, and it is not fixed to a link that has one");
    }
  }

  OutputDir out(o.out, {"import-urdf", o.force});
  const fs::path staging = fs::path(out.File("scene.xml")).parent_path();
  fs::create_directories(staging / "meshes");
  VisualsSummary summary;
  summary.robot = urdf->getName();
  ArmGeometry dressed;  // by body, in the bodies' frames
  for (auto& [link, geoms] : ConvertGeoms(pending, (staging / "meshes").string(),
                                          summary.mesh_files, o.simplify_visuals)) {
    const LinkOnBody& l = *on_body.at(link);
    for (ImportedGeom& g : geoms.visual) {
      g.origin = ToUrdf(l.offset * FromUrdf(g.origin));
      dressed[mj_id2name(m.get(), mjOBJ_BODY, l.body)].visual.push_back(g);
      ++summary.geoms;
    }
  }
  tinyxml2::XMLDocument scene;
  LoadXml(scene, o.scene);
  RebaseAssetFiles(scene, o.scene);
  AddVisuals(scene, o.scene, dressed);
  AddHeaderComment(scene, "\n  Written by mmbench import-urdf --visuals-onto from " + o.urdf +
                              ": " + o.scene + "\n  with the visuals of " + summary.robot +
                              " on its bodies, geoms of class arm_visual (group 2, no contact,\n"
                              "  no mass). The comments below are the scene's own.\n");
  SaveXml(scene, out.File("scene.xml"));

  const std::unique_ptr<mjModel, MujocoDeleter> check(
      mj_loadXML(out.File("scene.xml").c_str(), nullptr, error, sizeof(error)));
  if (!check) {
    throw InputError({o.urdf, 0, 0}, "",
                     std::string("the scene with the visuals does not load in MuJoCo: ") + error);
  }
  out.Commit();
  return summary;
}

}  // namespace mmbench

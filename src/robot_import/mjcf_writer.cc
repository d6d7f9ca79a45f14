#include "robot_import/mjcf_writer.h"

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <set>

#include "config/problems.h"
#include "robot_import/rigid_body.h"
#include "robot_import/xml_util.h"

namespace mmbench {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

// the section `tag` of <mujoco>, created when the world has none
XMLElement* Section(XMLDocument& doc, const char* tag) {
  XMLElement* mujoco = doc.FirstChildElement("mujoco");
  XMLElement* e = mujoco->FirstChildElement(tag);
  return e ? e : Child(doc, mujoco, tag);
}

void SetPose(XMLElement* e, const urdf::Pose& pose) {
  const urdf::Vector3& p = pose.position;
  const urdf::Rotation& r = pose.rotation;
  e->SetAttribute("pos", Numbers({p.x, p.y, p.z}).c_str());
  e->SetAttribute("quat", Numbers({r.w, r.x, r.y, r.z}).c_str());
}

std::string MeshName(const std::string& file) { return std::filesystem::path(file).stem(); }

void AddInertial(XMLDocument& doc, XMLElement* body, const RigidInertia& in) {
  if (!(in.mass > 0.0)) return;
  const Eigen::Matrix3d& I = in.inertia;
  XMLElement* e = Child(doc, body, "inertial");
  e->SetAttribute("pos", Numbers({in.com.x(), in.com.y(), in.com.z()}).c_str());
  e->SetAttribute("mass", in.mass);
  e->SetAttribute("fullinertia",
                  Numbers({I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)}).c_str());
}

// a hinge or slide; the URDF's <dynamics> as damping and frictionloss (the scenario's
// robot.joint_damping and robot.joint_friction replace them in mmbench run)
void AddJoint(XMLDocument& doc, XMLElement* body, const urdf::Joint& j, double armature) {
  XMLElement* e = Child(doc, body, "joint");
  e->SetAttribute("name", j.name.c_str());
  e->SetAttribute("type", j.type == urdf::Joint::PRISMATIC ? "slide" : "hinge");
  e->SetAttribute("axis", Numbers({j.axis.x, j.axis.y, j.axis.z}).c_str());
  if (j.type != urdf::Joint::CONTINUOUS && j.limits && j.limits->lower < j.limits->upper) {
    e->SetAttribute("range", Numbers({j.limits->lower, j.limits->upper}).c_str());
  }
  if (armature > 0.0) e->SetAttribute("armature", armature);
  if (j.dynamics && j.dynamics->damping > 0.0) e->SetAttribute("damping", j.dynamics->damping);
  if (j.dynamics && j.dynamics->friction > 0.0) {
    e->SetAttribute("frictionloss", j.dynamics->friction);
  }
}

void AddGeom(XMLDocument& doc, XMLElement* body, const ImportedGeom& g, const char* cls) {
  static const char* const kTypes[] = {"box", "cylinder", "sphere", "mesh"};
  XMLElement* e = Child(doc, body, "geom");
  e->SetAttribute("class", cls);
  e->SetAttribute("type", kTypes[static_cast<int>(g.type)]);
  if (g.type == ImportedGeom::Type::kMesh) {
    e->SetAttribute("mesh", MeshName(g.mesh_file).c_str());
  } else {
    const int n = g.type == ImportedGeom::Type::kBox        ? 3
                  : g.type == ImportedGeom::Type::kCylinder ? 2
                                                            : 1;
    e->SetAttribute("size", Numbers({g.size.begin(), g.size.begin() + n}).c_str());
  }
  SetPose(e, g.origin);
  if (g.rgba) e->SetAttribute("rgba", Numbers({g.rgba->begin(), g.rgba->end()}).c_str());
}

constexpr const char* kVisualClass = "arm_visual";

// a default class of geoms without mass (the bodies' inertials give it)
void AddGeomClass(XMLDocument& doc, const char* cls, int contype, int group) {
  XMLElement* d = Child(doc, Section(doc, "default"), "default");
  d->SetAttribute("class", cls);
  XMLElement* g = Child(doc, d, "geom");
  g->SetAttribute("contype", contype);
  g->SetAttribute("conaffinity", 0);
  g->SetAttribute("group", group);
  g->SetAttribute("mass", 0);
}

void AddMeshAssets(XMLDocument& doc, const ArmGeometry& geometry) {
  XMLElement* assets = Section(doc, "asset");
  for (const auto& [link, geoms] : geometry) {
    for (const auto* list : {&geoms.visual, &geoms.collision}) {
      for (const ImportedGeom& g : *list) {
        if (g.type != ImportedGeom::Type::kMesh) continue;
        XMLElement* mesh = Child(doc, assets, "mesh");
        mesh->SetAttribute("name", MeshName(g.mesh_file).c_str());
        mesh->SetAttribute("file", g.mesh_file.c_str());
      }
    }
  }
}

class ArmWriter {
 public:
  ArmWriter(XMLDocument& doc, const ArmTree& arm, const ArmGeometry& geometry,
            const XMLElement* tool, double armature)
      : doc_(doc), arm_(arm), geometry_(geometry), tool_(tool), armature_(armature) {}

  // the root and the links fixed to it as the mount body, the rest of the arm below it
  void AddMount(XMLElement* mount) {
    AddContent(arm_.root, mount);
    for (const auto& [name, folded] : arm_.folded) {
      if (folded.onto != arm_.root) continue;
      for (const urdf::LinkSharedPtr& child : arm_.model->getLink(name)->child_links) {
        if (arm_.Kept(*child) && !arm_.folded.count(child->name)) {
          AddLink(*child, mount, folded.pose);
        }
      }
    }
  }

 private:
  // the body of `link` in `parent`, the body of a link at `X_PL` from the parent body's frame
  void AddLink(const urdf::Link& link, XMLElement* parent, const Eigen::Isometry3d& X_PL) {
    XMLElement* body = Child(doc_, parent, "body");
    body->SetAttribute("name", arm_.BodyName(link.name).c_str());
    const urdf::Joint& joint = *link.parent_joint;
    SetPose(body, X_PL.matrix() == Eigen::Matrix4d::Identity()
                      ? joint.parent_to_joint_origin_transform
                      : ToUrdf(X_PL * FromUrdf(joint.parent_to_joint_origin_transform)));
    AddContent(link.name, body);
    if (joint.type != urdf::Joint::FIXED) AddJoint(doc_, body, joint, armature_);
    for (const urdf::LinkSharedPtr& child : link.child_links) {
      if (arm_.Kept(*child)) AddLink(*child, body, Eigen::Isometry3d::Identity());
    }
  }

  // the inertial of `link`'s body (with what is folded onto it), its geoms, mmbench's tool
  void AddContent(const std::string& link, XMLElement* body) {
    AddInertial(doc_, body, BodyInertia(arm_, link));
    if (const auto it = geometry_.find(link); it != geometry_.end()) {
      for (const ImportedGeom& g : it->second.visual) AddGeom(doc_, body, g, kVisualClass);
      for (const ImportedGeom& g : it->second.collision) AddGeom(doc_, body, g, "arm_collision");
    }
    if (link == arm_.tool) {
      XMLElement* tool = tool_->DeepClone(&doc_)->ToElement();
      const Eigen::Isometry3d X_LT = ToolInToolLink(arm_);
      const Eigen::Quaterniond q(X_LT.linear());
      tool->SetAttribute(
          "pos", Numbers({X_LT.translation().x(), X_LT.translation().y(), X_LT.translation().z()})
                     .c_str());
      tool->SetAttribute("quat", Numbers({q.w(), q.x(), q.y(), q.z()}).c_str());
      body->InsertEndChild(tool);
    }
  }

  XMLDocument& doc_;
  const ArmTree& arm_;
  const ArmGeometry& geometry_;
  const XMLElement* tool_;
  double armature_;
};

XMLElement* FindArm(XMLDocument& world, const std::string& world_file) {
  XMLElement* worldbody = world.FirstChildElement("mujoco")
                              ? world.FirstChildElement("mujoco")->FirstChildElement("worldbody")
                              : nullptr;
  XMLElement* arm = worldbody ? FindNamed(worldbody, "body", "arm_base") : nullptr;
  if (!arm) throw InputError({world_file, 0, 0}, "", "the world has no body named 'arm_base'");
  return arm;
}

XMLElement* FindTool(XMLDocument& world, const std::string& world_file) {
  XMLElement* tool = FindNamed(FindArm(world, world_file), "body", "tool");
  if (!tool) throw InputError({world_file, 0, 0}, "", "the arm has no body named 'tool'");
  return tool;
}

// the names of the elements `tag` below `e`
void CollectNames(const XMLElement* e, const char* tag, std::set<std::string>& names) {
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::string(c->Name()) == tag && c->Attribute("name")) names.insert(c->Attribute("name"));
    CollectNames(c, tag, names);
  }
}

void DeleteDefaultClass(XMLElement* e, const std::string& cls) {
  for (XMLElement* c = e->FirstChildElement("default"); c;) {
    XMLElement* next = c->NextSiblingElement("default");
    if (c->Attribute("class", cls.c_str())) {
      e->DeleteChild(c);
    } else {
      DeleteDefaultClass(c, cls);
    }
    c = next;
  }
}

XMLElement* MujocoRoot(XMLDocument& world, const std::string& world_file) {
  XMLElement* mujoco = world.FirstChildElement("mujoco");
  if (!mujoco) throw InputError({world_file, 0, 0}, "", "not an MJCF model (no <mujoco>)");
  return mujoco;
}

// the geoms of class `cls` at or below `e` deleted
void DeleteGeomsOfClass(XMLElement* e, const char* cls) {
  for (XMLElement* c = e->FirstChildElement(); c;) {
    XMLElement* next = c->NextSiblingElement();
    if (std::string(c->Name()) == "geom" && c->Attribute("class", cls)) {
      e->DeleteChild(c);
    } else {
      DeleteGeomsOfClass(c, cls);
    }
    c = next;
  }
}

// the meshes that geoms at or below `e`, outside `skip`, name
void MeshesNamed(const XMLElement* e, const XMLElement* skip, std::set<std::string>& names) {
  if (e == skip) return;
  if (std::string(e->Name()) == "geom" && e->Attribute("mesh")) names.insert(e->Attribute("mesh"));
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    MeshesNamed(c, skip, names);
  }
}

// the mesh assets that no geom outside `skip` names deleted (an unnamed mesh is named after its
// file, as MuJoCo names it), so that a robot's meshes go with it
void DeleteUnusedMeshes(XMLElement* mujoco, const XMLElement* skip) {
  std::set<std::string> used;
  MeshesNamed(mujoco, skip, used);
  for (XMLElement* asset = mujoco->FirstChildElement("asset"); asset;
       asset = asset->NextSiblingElement("asset")) {
    for (XMLElement* mesh = asset->FirstChildElement("mesh"); mesh;) {
      XMLElement* next = mesh->NextSiblingElement("mesh");
      const char* name = mesh->Attribute("name");
      const char* file = mesh->Attribute("file");
      if (!used.count(name ? std::string(name) : file ? MeshName(file) : "")) {
        asset->DeleteChild(mesh);
      }
      mesh = next;
    }
  }
}

// the file attributes of `e` and below made absolute: `dirs` maps a tag to its folder
void RebaseFiles(XMLElement* e, const std::map<std::string, std::filesystem::path>& dirs) {
  if (const auto it = dirs.find(e->Name()); it != dirs.end()) {
    for (const char* attribute :
         {"file", "fileright", "fileleft", "fileup", "filedown", "filefront", "fileback"}) {
      if (const char* file = e->Attribute(attribute)) {
        const std::filesystem::path path = std::filesystem::absolute(it->second / file);
        e->SetAttribute(attribute, path.lexically_normal().c_str());
      }
    }
  }
  for (XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) RebaseFiles(c, dirs);
}

}  // namespace

ToolSpec ReadTool(XMLDocument& world, const std::string& world_file) {
  XMLElement* tool = FindTool(world, world_file);
  const XMLElement* inertial = tool->FirstChildElement("inertial");
  const XMLElement* centre = FindNamed(tool, "site", "tool_center");
  if (!inertial || !centre) {
    throw InputError({world_file, 0, 0}, "",
                     "the tool body needs an <inertial> and the site 'tool_center'");
  }
  ToolSpec t;
  t.mass = inertial->DoubleAttribute("mass");
  t.com = Vec3Attribute(inertial, "pos");
  t.diag_inertia = Vec3Attribute(inertial, "diaginertia");
  t.centre = Vec3Attribute(centre, "pos");
  return t;
}

Eigen::Isometry3d ToolInToolLink(const ArmTree& arm) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(Eigen::Vector3d(0.0, 0.0, arm.tool_side * arm.tool_offset));
  if (arm.tool_side < 0) X.rotate(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  X.rotate(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));
  return X;
}

std::array<double, 3> WorldMount(XMLDocument& world, const std::string& world_file) {
  return Vec3Attribute(FindArm(world, world_file), "pos");
}

void ReplaceArm(XMLDocument& world, const std::string& world_file, const ArmTree& arm,
                const ArmGeometry& geometry, const std::optional<std::array<double, 3>>& base_mount,
                double armature) {
  XMLElement* old_arm = FindArm(world, world_file);
  const XMLElement* tool = FindTool(world, world_file);

  // the old arm's classes and the meshes only it used go with it (the new ones may reuse a name);
  // visuals never collide; collisions meet the wall through its law (sim/wall_contact.h), which
  // takes every geom of the arm with a contype: contact pairs naming the old arm's geoms go too
  std::set<std::string> old_geoms;
  CollectNames(old_arm, "geom", old_geoms);
  XMLElement* mujoco = MujocoRoot(world, world_file);
  if (XMLElement* contact = mujoco->FirstChildElement("contact")) {
    for (XMLElement* pair = contact->FirstChildElement("pair"); pair;) {
      XMLElement* next = pair->NextSiblingElement("pair");
      const auto of_old_arm = [&](const char* side) {
        return pair->Attribute(side) && old_geoms.count(pair->Attribute(side));
      };
      if (of_old_arm("geom1") || of_old_arm("geom2")) contact->DeleteChild(pair);
      pair = next;
    }
    if (contact->NoChildren()) mujoco->DeleteChild(contact);
  }
  if (const char* cls = old_arm->Attribute("childclass")) {
    DeleteDefaultClass(Section(world, "default"), cls);
  }
  DeleteDefaultClass(Section(world, "default"), kVisualClass);
  DeleteUnusedMeshes(mujoco, old_arm);
  AddGeomClass(world, kVisualClass, 0, 2);
  AddGeomClass(world, "arm_collision", 1, 3);
  AddMeshAssets(world, geometry);

  // the motors of the old arm's joints go with it; one per moving joint of the new arm
  std::set<std::string> old_joints;
  CollectNames(old_arm, "joint", old_joints);
  XMLElement* actuators = Section(world, "actuator");
  for (XMLElement* a = actuators->FirstChildElement(); a;) {
    XMLElement* next = a->NextSiblingElement();
    if (a->Attribute("joint") && old_joints.count(a->Attribute("joint"))) actuators->DeleteChild(a);
    a = next;
  }
  for (const urdf::JointConstSharedPtr& j : arm.moving_joints) {
    XMLElement* motor = Child(world, actuators, "motor");
    motor->SetAttribute("name", (j->name + "_motor").c_str());
    motor->SetAttribute("joint", j->name.c_str());
    motor->SetAttribute("ctrlrange", Numbers({-EffortLimit(*j), EffortLimit(*j)}).c_str());
  }

  XMLElement* arm_base = world.NewElement("body");
  arm_base->SetAttribute("name", "arm_base");
  const std::array<double, 3> deck = Vec3Attribute(old_arm, "pos");
  const std::array<double, 3> mount = base_mount ? *base_mount : deck;
  arm_base->SetAttribute("pos", Numbers({mount.begin(), mount.end()}).c_str());
  if (const double riser = mount[2] - deck[2]; riser > 1e-9) {
    XMLElement* column = world.NewElement("geom");
    column->SetAttribute("name", "arm_riser");
    column->SetAttribute("type", "cylinder");
    column->SetAttribute("size", Numbers({kRiserRadius, 0.5 * riser}).c_str());
    column->SetAttribute("pos", Numbers({mount[0], mount[1], deck[2] + 0.5 * riser}).c_str());
    column->SetAttribute("rgba", "0.55 0.56 0.58 1");
    old_arm->Parent()->InsertEndChild(column);
  }
  if (const char* quat = old_arm->Attribute("quat")) arm_base->SetAttribute("quat", quat);
  Child(world, arm_base, "site")->SetAttribute("name", "arm_mount");
  arm_base->LastChildElement("site")->SetAttribute("size", 0.01);
  ArmWriter(world, arm, geometry, tool, armature).AddMount(arm_base);
  old_arm->Parent()->InsertAfterChild(old_arm, arm_base);
  old_arm->Parent()->DeleteChild(old_arm);
}

void AddVisuals(XMLDocument& world, const std::string& world_file, const ArmGeometry& geometry) {
  XMLElement* mujoco = MujocoRoot(world, world_file);
  XMLElement* worldbody = mujoco->FirstChildElement("worldbody");
  if (!worldbody) throw InputError({world_file, 0, 0}, "", "the model has no <worldbody>");
  // a scene dressed before: its visuals and the meshes only they used are replaced
  DeleteGeomsOfClass(worldbody, kVisualClass);
  DeleteUnusedMeshes(mujoco, nullptr);
  if (XMLElement* defaults = mujoco->FirstChildElement("default")) {
    DeleteDefaultClass(defaults, kVisualClass);
  }
  AddGeomClass(world, kVisualClass, 0, 2);
  AddMeshAssets(world, geometry);
  for (const auto& [name, geoms] : geometry) {
    XMLElement* body = FindNamed(worldbody, "body", name);
    if (!body) throw InputError({world_file, 0, 0}, "", "has no body named '" + name + "'");
    for (const ImportedGeom& g : geoms.visual) AddGeom(world, body, g, kVisualClass);
  }
}

void RebaseAssetFiles(XMLDocument& world, const std::string& world_file) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(world_file).parent_path();
  fs::path meshdir, texturedir;
  XMLElement* mujoco = MujocoRoot(world, world_file);
  for (XMLElement* c = mujoco->FirstChildElement("compiler"); c;
       c = c->NextSiblingElement("compiler")) {
    if (const char* d = c->Attribute("meshdir")) meshdir = d;
    if (const char* d = c->Attribute("texturedir")) texturedir = d;
    c->DeleteAttribute("meshdir");
    c->DeleteAttribute("texturedir");
  }
  RebaseFiles(mujoco, {{"mesh", dir / meshdir},
                       {"skin", dir / meshdir},
                       {"hfield", dir / meshdir},
                       {"texture", dir / texturedir},
                       {"include", dir}});
}

}  // namespace mmbench

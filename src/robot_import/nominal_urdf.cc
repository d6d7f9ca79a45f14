#include "robot_import/nominal_urdf.h"

#include <Eigen/Geometry>

#include "robot_import/xml_util.h"

namespace mmbench {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

void SetOrigin(XMLElement* e, const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  e->SetAttribute("xyz", Numbers({xyz.x(), xyz.y(), xyz.z()}).c_str());
  e->SetAttribute("rpy", Numbers({rpy.x(), rpy.y(), rpy.z()}).c_str());
}

// replaces the <inertial> of `link` by `in`, given in the link frame
void SetInertial(XMLDocument& doc, XMLElement* link, const RigidInertia& in) {
  if (XMLElement* old = link->FirstChildElement("inertial")) link->DeleteChild(old);
  XMLElement* inertial = doc.NewElement("inertial");
  link->InsertFirstChild(inertial);
  SetOrigin(Child(doc, inertial, "origin"), in.com, Eigen::Vector3d::Zero());
  Child(doc, inertial, "mass")->SetAttribute("value", in.mass);
  XMLElement* inertia = Child(doc, inertial, "inertia");
  const Eigen::Matrix3d& I = in.inertia;
  for (const auto& [name, value] : {std::pair{"ixx", I(0, 0)},
                                    {"iyy", I(1, 1)},
                                    {"izz", I(2, 2)},
                                    {"ixy", I(0, 1)},
                                    {"ixz", I(0, 2)},
                                    {"iyz", I(1, 2)}}) {
    inertia->SetAttribute(name, value);
  }
}

}  // namespace

void WriteNominalUrdf(const ArmTree& arm, const ToolSpec& tool, const std::string& path) {
  XMLDocument doc;
  LoadXml(doc, arm.source);
  XMLElement* robot = doc.FirstChildElement("robot");
  for (XMLElement* e = robot->FirstChildElement(); e;) {
    XMLElement* next = e->NextSiblingElement();
    const std::string tag = e->Name();
    const XMLElement* child = e->FirstChildElement("child");
    if ((tag == "link" && arm.dropped_links.count(e->Attribute("name"))) ||
        (tag == "joint" && child && arm.dropped_links.count(child->Attribute("link")))) {
      robot->DeleteChild(e);
    } else if (tag == "link") {
      const urdf::LinkConstSharedPtr link = arm.model->getLink(e->Attribute("name"));
      if (!arm.lumped.empty() && e->Attribute("name", arm.tool.c_str())) {
        SetInertial(doc, e, BodyInertia(arm, arm.tool));
      } else if (link) {
        double raised = 0.0;
        const RigidInertia inertia = LinkInertia(*link, &raised);
        if (raised > 0.0) SetInertial(doc, e, inertia);  // made physical, as in the plant
      }
      for (XMLElement* g = e->FirstChildElement(); g;) {
        XMLElement* g_next = g->NextSiblingElement();
        const XMLElement* geometry = g->FirstChildElement("geometry");
        if (geometry && geometry->FirstChildElement("mesh")) e->DeleteChild(g);
        g = g_next;
      }
    }
    e = next;
  }

  // the tool: its frame as in the scene, tool_center at the site of that name
  const Eigen::Isometry3d X_LT = ToolInToolLink(arm);
  const Eigen::Vector3d centre(tool.centre.data());
  XMLElement* link = Child(doc, robot, "link");
  link->SetAttribute("name", "tool_center");
  XMLElement* inertial = Child(doc, link, "inertial");
  Child(doc, inertial, "mass")->SetAttribute("value", tool.mass);
  SetOrigin(Child(doc, inertial, "origin"), Eigen::Vector3d(tool.com.data()) - centre,
            Eigen::Vector3d::Zero());
  XMLElement* inertia = Child(doc, inertial, "inertia");
  for (const auto& [name, value] : {std::pair{"ixx", tool.diag_inertia[0]},
                                    {"iyy", tool.diag_inertia[1]},
                                    {"izz", tool.diag_inertia[2]},
                                    {"ixy", 0.0},
                                    {"ixz", 0.0},
                                    {"iyz", 0.0}}) {
    inertia->SetAttribute(name, value);
  }
  XMLElement* joint = Child(doc, robot, "joint");
  joint->SetAttribute("name", (arm.tool + "-tool_center").c_str());
  joint->SetAttribute("type", "fixed");
  Child(doc, joint, "parent")->SetAttribute("link", arm.tool.c_str());
  Child(doc, joint, "child")->SetAttribute("link", "tool_center");
  SetOrigin(Child(doc, joint, "origin"), X_LT * centre,
            X_LT.linear().eulerAngles(2, 1, 0).reverse());

  SetHeaderComment(doc,
                   "\n  The nominal model of " + arm.model->getName() +
                       ", written by mmbench import-urdf from " + arm.source +
                       ":\n  its mesh geometry and the links below " + arm.tool +
                       " left out (their mass lumped onto it, but for a\n  tool_center's), "
                       "mmbench's wiping tool added as link tool_center (mass at the\n  sphere's "
                       "centre, as in the scene).\n");
  SaveXml(doc, path);
}

}  // namespace mmbench

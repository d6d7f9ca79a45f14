#include "robot_import/urdf_values.h"

#include <tinyxml2.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>
#include <vector>

#include "config/problems.h"

namespace mmbench {
namespace {

std::string Text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// the refusals of one URDF, all of them at once
class Refusals {
 public:
  explicit Refusals(const std::string& path) : path_(path) {}

  // `what` (e.g. "link 'forearm': collision box size") unless `ok`
  void Unless(bool ok, const std::string& what, double value, const std::string& rule) {
    if (!ok) problems_.Add({path_, 0, 0}, "", what + " is " + Text(value) + "; " + rule);
  }
  void Positive(double value, const std::string& what) {
    Unless(std::isfinite(value) && value > 0.0, what, value, "it must be finite and positive");
  }
  void Shape(const urdf::Geometry* shape, const std::string& what) {
    if (!shape) return;
    switch (shape->type) {
      case urdf::Geometry::BOX: {
        const urdf::Vector3& d = static_cast<const urdf::Box&>(*shape).dim;
        for (const double v : {d.x, d.y, d.z}) Positive(v, what + " box size");
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(*shape);
        Positive(c.radius, what + " cylinder radius");
        Positive(c.length, what + " cylinder length");
        break;
      }
      case urdf::Geometry::SPHERE:
        Positive(static_cast<const urdf::Sphere&>(*shape).radius, what + " sphere radius");
        break;
      case urdf::Geometry::MESH: {
        const urdf::Vector3& s = static_cast<const urdf::Mesh&>(*shape).scale;
        for (const double v : {s.x, s.y, s.z}) {
          Unless(std::isfinite(v) && v != 0.0, what + " mesh scale", v,
                 "it must be finite and not 0");
        }
        break;
      }
    }
  }
  void Throw() const {
    if (!problems_.empty()) throw InputError(problems_);
  }

 private:
  std::string path_;
  Problems problems_;
};

}  // namespace

void CheckUrdfValues(const urdf::ModelInterface& model, const std::string& path) {
  Refusals r(path);
  for (const auto& [name, link] : model.links_) {
    const std::string of = "link '" + name + "': ";
    if (const urdf::InertialSharedPtr& in = link->inertial) {
      r.Unless(std::isfinite(in->mass) && in->mass >= 0.0 && in->mass <= kMaxLinkMass, of + "mass",
               in->mass, "it must be a finite number from 0 to " + Text(kMaxLinkMass) + " kg");
    }
    for (const urdf::VisualSharedPtr& v : link->visual_array) {
      r.Shape(v->geometry.get(), of + "visual");
    }
    for (const urdf::CollisionSharedPtr& c : link->collision_array) {
      r.Shape(c->geometry.get(), of + "collision");
    }
  }
  for (const auto& [name, joint] : model.joints_) {
    const std::string of = "joint '" + name + "': ";
    if (const urdf::JointLimitsSharedPtr& l = joint->limits) {
      if (joint->type != urdf::Joint::CONTINUOUS) {
        r.Unless(!(l->lower > l->upper), of + "limit lower", l->lower,
                 "it is above the limit upper, " + Text(l->upper));
      }
      r.Unless(std::isfinite(l->effort) && l->effort >= 0.0, of + "limit effort", l->effort,
               "it must be finite and not negative (0: no limit given)");
      r.Unless(std::isfinite(l->velocity) && l->velocity >= 0.0, of + "limit velocity", l->velocity,
               "it must be finite and not negative");
    }
  }
  r.Throw();
}

void CheckUrdfNumbers(const std::string& text, const std::string& path) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) return;  // ParseUrdf says why
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) return;
  // the attributes that hold numbers, by element
  static const std::map<std::string, std::vector<const char*>> kNumbers = {
      {"origin", {"xyz", "rpy"}},
      {"mass", {"value"}},
      {"inertia", {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}},
      {"box", {"size"}},
      {"cylinder", {"radius", "length"}},
      {"sphere", {"radius"}},
      {"mesh", {"scale"}},
      {"axis", {"xyz"}},
      {"limit", {"lower", "upper", "effort", "velocity"}},
      {"dynamics", {"damping", "friction"}},
      {"mimic", {"multiplier", "offset"}}};
  Problems problems;
  const std::function<void(const tinyxml2::XMLElement&, const std::string&)> check =
      [&](const tinyxml2::XMLElement& e, const std::string& owner) {
        const auto numbers = kNumbers.find(e.Name());
        for (const char* name :
             numbers == kNumbers.end() ? std::vector<const char*>{} : numbers->second) {
          const char* value = e.Attribute(name);
          if (!value) continue;
          std::istringstream words(value);
          for (std::string word; words >> word;) {
            char* end = nullptr;
            const double x = std::strtod(word.c_str(), &end);
            if (*end != '\0' || !std::isfinite(x)) {
              problems.Add({path, e.GetLineNum(), 0}, "",
                           owner + ": <" + e.Name() + "> " + name + " is '" + value +
                               "'; every number of it must be finite");
              break;
            }
          }
        }
        for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement())
          check(*c, owner);
      };
  for (const tinyxml2::XMLElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string kind = e->Name();
    if (kind != "link" && kind != "joint") continue;
    check(*e, kind + " '" + (e->Attribute("name") ? e->Attribute("name") : "") + "'");
  }
  if (!problems.empty()) throw InputError(problems);
}

void CheckNotXacro(const std::string& text, const std::string& path) {
  // a macro element outside comments: an expanded file may keep a commented-out macro call, and
  // xacro's output keeps the namespace declaration (ROS's generated UR10)
  std::string bare;
  for (size_t at = 0; at < text.size();) {
    const size_t open = text.find("<!--", at);
    bare.append(text, at, open == std::string::npos ? std::string::npos : open - at);
    if (open == std::string::npos) break;
    const size_t close = text.find("-->", open + 4);
    at = close == std::string::npos ? text.size() : close + 3;
  }
  if (bare.find("<xacro:") != std::string::npos) {
    throw InputError({path, 0, 0}, "",
                     "is xacro, not URDF: expand it first (xacro " + path + " > robot.urdf)");
  }
}

}  // namespace mmbench

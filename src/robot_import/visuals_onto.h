// mmbench import-urdf --visuals-onto SCENE: the visual geometry of a URDF put onto the bodies of
// a scene that already has the same robot (models/scene.xml's UR5e and UR's own description),
// placed by comparing the two models' forward kinematics. Nothing physical changes: the visuals
// are geoms without contact or mass. Writes DIR/scene.xml and DIR/meshes/ only.
#pragma once

#include <string>

#include "robot_import/mesh_convert.h"

namespace mmbench {

struct VisualsOptions {
  std::string urdf;
  std::string scene;  // the MJCF scene to dress
  std::string out;
  PackagePaths packages;
  bool force = false;             // --force: replace an existing output of mmbench
  double simplify_visuals = 1.0;  // the fraction of their triangles the meshes keep
};

struct VisualsSummary {
  std::string robot;   // the URDF's robot name
  int geoms = 0;       // visual geoms added
  int mesh_files = 0;  // STL files written
};

// Writes the output directory, which appears only once complete. A URDF link's visuals go onto
// the scene's body of its name, or, for a link fixed to another, onto that link's body; the
// URDF's root link is the frame of its body (other than MuJoCo's world) or of mmbench's mount body
// arm_base. Throws
// InputError naming the URDF and the link when the two kinematic trees do not agree (joint
// names, types, axes, and the link frames' poses at random joint positions up to a fixed offset
// per link) or a link with visuals has no body.
VisualsSummary ImportVisualsOnto(const VisualsOptions& options);

}  // namespace mmbench

// The geometry of a URDF's links as the importer writes it: read first (mesh files located, so
// that a missing one fails before anything is written), then converted into MJCF geoms with
// their meshes as binary STL files.
#pragma once

#include <urdf_model/model.h>

#include <array>
#include <set>
#include <string>
#include <vector>

#include "robot_import/mesh_convert.h"
#include "robot_import/mjcf_writer.h"

namespace mmbench {

// a geom of the URDF before its mesh, if any, is converted
struct PendingGeom {
  std::string link;
  bool visual = true;
  std::string source;  // the mesh file; "" for a primitive
  std::array<double, 3> scale{1.0, 1.0, 1.0};
  ImportedGeom geom;  // in the link's frame
};

// The visuals (and, with `collisions`, the collisions) of the links of `model` (read from
// `urdf_file`) except those in `skipped_links`. Throws InputError naming the URDF and the link
// when a mesh file cannot be found.
std::vector<PendingGeom> CollectGeoms(const urdf::ModelInterface& model,
                                      const std::string& urdf_file, const PackagePaths& packages,
                                      const std::set<std::string>& skipped_links, bool collisions);

// The geoms of `pending` by link, their meshes converted into `dir` (one STL per submesh, named
// <link>_visual<i>_<k>.stl or <link>_collision<i>_<k>.stl, referred to as meshes/<name>, where
// <link> is the link's name made safe, SafeName, and unique: "-2", "-3" ... after a repeat);
// adds the number of files written to `files`. The visual meshes keep about `visual_keep` of
// their triangles (ConvertMesh), the collision meshes all of theirs.
ArmGeometry ConvertGeoms(const std::vector<PendingGeom>& pending, const std::string& dir,
                         int& files, double visual_keep);

}  // namespace mmbench

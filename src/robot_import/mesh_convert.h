// Mesh files of a URDF turned into what MuJoCo 2.2 reads: every format assimp imports (COLLADA,
// STL, OBJ, ...) in, one binary STL per submesh out (MuJoCo keeps an STL's distinct vertices).
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mmbench {

// ROS package name -> its directory (--package-path NAME=DIR)
using PackagePaths = std::map<std::string, std::string>;

// The file a URDF mesh `uri` names: package://NAME/PATH through `packages`, file:// and absolute
// paths as they are, relative paths from `urdf_dir`. Throws InputError naming `urdf` and `link`
// when the package is unknown or the file is missing.
std::string ResolveMeshFile(const std::string& uri, const std::string& urdf,
                            const std::string& urdf_dir, const std::string& link,
                            const PackagePaths& packages);

struct MeshPart {
  std::string file;                           // the STL written
  std::optional<std::array<double, 4>> rgba;  // the submesh material's diffuse colour, if any
};

// Converts `source`, its vertices scaled by `scale` (COLLADA units applied, up axis as written),
// into `dir`/`stem`_K.stl, one per triangle submesh. With `keep` under 1, each submesh keeps
// about that fraction of its triangles (meshoptimizer's edge collapse, its border with the other
// submeshes kept, stopping short where the shape would move by over kSimplifyError of its size).
// Throws InputError naming `source` when assimp cannot read it or it holds no triangles.
std::vector<MeshPart> ConvertMesh(const std::string& source, const std::array<double, 3>& scale,
                                  const std::string& dir, const std::string& stem,
                                  double keep = 1.0);

// the largest deformation simplifying allows, relative to a submesh's extent
inline constexpr float kSimplifyError = 0.002f;

}  // namespace mmbench

// import-urdf --simplify-visuals: a visual mesh keeps about the fraction of its triangles asked,
// its shape within the simplifier's error bound and its vertices the source's; a collision mesh
// is never simplified.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <tuple>
#include <vector>

#include "robot_import/link_geoms.h"
#include "robot_import/mesh_convert.h"
#include "support/cli.h"

namespace mmbench {
namespace {

namespace fs = std::filesystem;

constexpr int kGrid = 20;  // squares along each edge of a cube face

// An ASCII STL of the unit cube with each face a kGrid x kGrid grid of squares (2 triangles each):
// STL repeats a vertex for every triangle, so nothing is shared until positions are welded.
void WriteGridCube(const fs::path& file) {
  std::ofstream out(file);
  out << "solid cube\n";
  const auto corner = [](int axis, int side, double u, double v) {
    Eigen::Vector3d p;
    p(axis) = side;
    p((axis + 1) % 3) = u;
    p((axis + 2) % 3) = v;
    return p;
  };
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      for (int i = 0; i < kGrid; ++i) {
        for (int j = 0; j < kGrid; ++j) {
          const double u0 = double(i) / kGrid, u1 = double(i + 1) / kGrid;
          const double v0 = double(j) / kGrid, v1 = double(j + 1) / kGrid;
          const Eigen::Vector3d a = corner(axis, side, u0, v0), b = corner(axis, side, u1, v0),
                                c = corner(axis, side, u1, v1), d = corner(axis, side, u0, v1);
          for (const auto& [p, q, r] : {std::tuple{a, b, c}, std::tuple{a, c, d}}) {
            // outward: counter-clockwise seen from outside
            const bool flip = (side == 1) != ((q - p).cross(r - p)(axis) > 0.0);
            out << " facet normal 0 0 0\n  outer loop\n";
            for (const Eigen::Vector3d& x : flip ? std::vector{p, r, q} : std::vector{p, q, r}) {
              out << "   vertex " << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
            }
            out << "  endloop\n endfacet\n";
          }
        }
      }
    }
  }
  out << "endsolid cube\n";
}

// the triangles of a binary STL, each as its three corners
std::vector<std::array<Eigen::Vector3f, 3>> ReadBinaryStl(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char header[80];
  std::uint32_t count = 0;
  in.read(header, sizeof(header));
  in.read(reinterpret_cast<char*>(&count), sizeof(count));
  std::vector<std::array<Eigen::Vector3f, 3>> triangles(count);
  for (auto& t : triangles) {
    float values[12];
    std::uint16_t attribute = 0;
    in.read(reinterpret_cast<char*>(values), sizeof(values));
    in.read(reinterpret_cast<char*>(&attribute), sizeof(attribute));
    for (int k = 0; k < 3; ++k)
      t[k] = Eigen::Vector3f(values[3 + 3 * k], values[4 + 3 * k], values[5 + 3 * k]);
  }
  EXPECT_TRUE(in) << file;
  return triangles;
}

std::set<std::array<float, 3>> Corners(const std::vector<std::array<Eigen::Vector3f, 3>>& tris) {
  std::set<std::array<float, 3>> corners;
  for (const auto& t : tris) {
    for (const Eigen::Vector3f& p : t) corners.insert({p.x(), p.y(), p.z()});
  }
  return corners;
}

TEST(MeshSimplify, AVisualMeshKeepsAboutTheFractionAskedAndItsShape) {
  const testing::TempDir dir("mesh_simplify");
  const fs::path source = dir.path() / "cube.stl";
  WriteGridCube(source);
  const size_t total = 6 * kGrid * kGrid * 2;

  const std::vector<MeshPart> whole = ConvertMesh(source.string(), {1, 1, 1}, dir.path(), "whole");
  ASSERT_EQ(whole.size(), 1u);
  const auto original = ReadBinaryStl(whole[0].file);
  ASSERT_EQ(original.size(), total);

  const std::vector<MeshPart> cut = ConvertMesh(source.string(), {1, 1, 1}, dir.path(), "cut", 0.1);
  ASSERT_EQ(cut.size(), 1u);
  const auto simplified = ReadBinaryStl(cut[0].file);
  // flat faces collapse without error: the simplifier reaches its target
  EXPECT_LE(simplified.size(), total / 10);
  EXPECT_GE(simplified.size(), 12u);  // a closed cube still
  // its corners are the source's, and they still span the cube
  const std::set<std::array<float, 3>> source_corners = Corners(original);
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = -lo;
  for (const auto& corner : Corners(simplified)) {
    EXPECT_TRUE(source_corners.count(corner)) << corner[0] << ' ' << corner[1] << ' ' << corner[2];
    const Eigen::Vector3f p(corner[0], corner[1], corner[2]);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  EXPECT_EQ(lo, Eigen::Vector3f::Zero());
  EXPECT_EQ(hi, Eigen::Vector3f::Ones());
  // every simplified triangle lies on a face of the cube: no point moved off the surface
  for (const auto& t : simplified) {
    bool on_a_face = false;
    for (int axis = 0; axis < 3; ++axis) {
      for (const float side : {0.0f, 1.0f}) {
        on_a_face |= t[0](axis) == side && t[1](axis) == side && t[2](axis) == side;
      }
    }
    EXPECT_TRUE(on_a_face) << t[0].transpose() << " / " << t[1].transpose() << " / "
                           << t[2].transpose();
  }
}

TEST(MeshSimplify, ACollisionMeshIsNeverSimplified) {
  const testing::TempDir dir("mesh_simplify_collision");
  const fs::path source = dir.path() / "cube.stl";
  WriteGridCube(source);
  PendingGeom visual{"link", true, source.string(), {1, 1, 1}, {}};
  PendingGeom collision{"link", false, source.string(), {1, 1, 1}, {}};
  int files = 0;
  fs::create_directories(dir.path() / "meshes");
  const ArmGeometry geometry =
      ConvertGeoms({visual, collision}, (dir.path() / "meshes").string(), files, 0.1);
  EXPECT_EQ(files, 2);
  EXPECT_LE(ReadBinaryStl(dir.path() / "meshes" / "link_visual0_0.stl").size(),
            6u * kGrid * kGrid * 2 / 10);
  EXPECT_EQ(ReadBinaryStl(dir.path() / "meshes" / "link_collision0_0.stl").size(),
            6u * kGrid * kGrid * 2);
  EXPECT_EQ(geometry.at("link").collision.size(), 1u);
}

}  // namespace
}  // namespace mmbench

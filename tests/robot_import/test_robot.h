// Test support of the URDF import: a small ROS-style description written by the test, with a
// COLLADA cube (in centimetres) and an STL tetrahedron.
#pragma once

#include <filesystem>
#include <string>

namespace mmbench::testing {

// The COLLADA cube: 8 vertices, 12 triangles, 10 x 20 x 30 cm from its origin; two submeshes
// of 6 triangles and all 8 vertices each, red (bottom, top, front) and blue.
extern const char* const kCubeDae;
// The ASCII STL tetrahedron: 4 vertices, corners at the origin and 0.1 m along each axis.
extern const char* const kTetraStl;

// A three-link arm (base, link1 on revolute j1, link2 on prismatic j2) with a fixed sensor
// frame on link1. link1 shows the cube (package://test_description/meshes/cube.dae, at x 0.1) and
// collides as a box; link2 shows the tetrahedron (meshes/tetra.stl relative to the URDF, scaled
// 2 x 1 x 1, at z 0.05, blue). `extra` goes inside <robot>.
std::string TestArmUrdf(const std::string& extra = "");

// models/ur5e_nominal.urdf with visuals: a cylinder on base_link_inertia; the tetrahedron
// (meshes/tetra.stl, scaled 1 x 2 x 1) on shoulder_link and on tool0; the cube
// (package://test_description/meshes/cube.dae) on forearm_link; each at a turned origin.
// `extra` goes inside <robot>.
std::string Ur5eUrdfWithVisuals(const std::string& extra = "");

// Writes `urdf` as dir/robot/arm.urdf and the meshes beside it (the package test_description is
// dir/robot); returns the URDF's path.
std::filesystem::path WriteTestRobot(const std::filesystem::path& dir, const std::string& urdf);

}  // namespace mmbench::testing

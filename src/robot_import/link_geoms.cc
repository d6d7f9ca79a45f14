#include "robot_import/link_geoms.h"

#include <filesystem>
#include <map>
#include <utility>

#include "config/safe_name.h"

namespace mmbench {

namespace fs = std::filesystem;

std::vector<PendingGeom> CollectGeoms(const urdf::ModelInterface& model,
                                      const std::string& urdf_file, const PackagePaths& packages,
                                      const std::set<std::string>& skipped_links, bool collisions) {
  const std::string urdf_dir = fs::path(urdf_file).parent_path().string();
  std::vector<PendingGeom> out;
  const auto add = [&](const urdf::Link& link, bool visual, const urdf::GeometrySharedPtr& shape,
                       const urdf::Pose& origin, const urdf::MaterialSharedPtr& material) {
    PendingGeom p;
    p.link = link.name;
    p.visual = visual;
    p.geom.origin = origin;
    if (material) {
      const urdf::Color& c = material->color;
      p.geom.rgba = std::array<double, 4>{c.r, c.g, c.b, c.a};
    }
    switch (shape->type) {
      case urdf::Geometry::BOX: {
        const urdf::Vector3& d = static_cast<const urdf::Box&>(*shape).dim;
        p.geom.type = ImportedGeom::Type::kBox;
        p.geom.size = {d.x / 2, d.y / 2, d.z / 2};
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(*shape);
        p.geom.type = ImportedGeom::Type::kCylinder;
        p.geom.size = {c.radius, c.length / 2, 0.0};
        break;
      }
      case urdf::Geometry::SPHERE:
        p.geom.type = ImportedGeom::Type::kSphere;
        p.geom.size = {static_cast<const urdf::Sphere&>(*shape).radius, 0.0, 0.0};
        break;
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(*shape);
        p.geom.type = ImportedGeom::Type::kMesh;
        p.source = ResolveMeshFile(m.filename, urdf_file, urdf_dir, link.name, packages);
        p.scale = {m.scale.x, m.scale.y, m.scale.z};
        break;
      }
    }
    out.push_back(p);
  };
  for (const auto& [name, link] : model.links_) {
    if (skipped_links.count(name)) continue;
    for (const urdf::VisualSharedPtr& v : link->visual_array) {
      if (v->geometry) add(*link, true, v->geometry, v->origin, v->material);
    }
    if (!collisions) continue;
    for (const urdf::CollisionSharedPtr& c : link->collision_array) {
      if (c->geometry) add(*link, false, c->geometry, c->origin, nullptr);
    }
  }
  return out;
}

ArmGeometry ConvertGeoms(const std::vector<PendingGeom>& pending, const std::string& dir,
                         int& files, double visual_keep) {
  ArmGeometry geometry;
  std::map<std::string, std::string> link_stem;  // a link's name made safe and unique
  std::set<std::string> stems;
  std::map<std::pair<std::string, bool>, int> per_link;  // meshes so far of (link, visual)
  for (const PendingGeom& p : pending) {
    LinkGeoms& link = geometry[p.link];
    std::vector<ImportedGeom>& list = p.visual ? link.visual : link.collision;
    if (p.source.empty()) {
      list.push_back(p.geom);
      continue;
    }
    if (!link_stem.count(p.link)) {
      std::string stem = SafeName(p.link);
      for (int k = 2; !stems.insert(stem).second; ++k) {
        stem = SafeName(p.link) + "-" + std::to_string(k);
      }
      link_stem[p.link] = stem;
    }
    const std::string stem = link_stem[p.link] + (p.visual ? "_visual" : "_collision") +
                             std::to_string(per_link[{p.link, p.visual}]++);
    for (const MeshPart& part :
         ConvertMesh(p.source, p.scale, dir, stem, p.visual ? visual_keep : 1.0)) {
      ImportedGeom g = p.geom;
      g.mesh_file = "meshes/" + fs::path(part.file).filename().string();
      if (part.rgba) g.rgba = part.rgba;
      if (!p.visual) g.rgba.reset();
      list.push_back(g);
      ++files;
    }
  }
  return geometry;
}

}  // namespace mmbench

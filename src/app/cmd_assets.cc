// `kittwin assets`: writes the meshes of a part set (outline files or users' meshes) and the
// kitting box generated for it. Meshes are written in millimetres (as printers expect), plus a
// top-view SVG of the box. Bad input: InputError -> exit 2.
#include <cstdio>
#include <fstream>
#include <sstream>

#include "app/command.h"
#include "common/error.h"
#include "common/file_io.h"
#include "geometry/mesh_builders.h"
#include "mesh_io/mesh_io.h"
#include "geometry/polygon_ops.h"
#include "scene/kitting_box.h"
#include "scene/parts.h"

namespace kittwin::app {
namespace {

std::string SafeName(const std::string& name) {
  std::string s;
  for (char c : name) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '-') ? c : '_';
  return s.empty() ? "part" : s;
}

bool IsMeshFile(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e == ".stl" || e == ".obj" || e == ".ply" || e == ".off" || e == ".3ds" || e == ".dae";
}

// Top view of the box: plate, pockets (with the part outline inside), in millimetres.
std::string BoxSvg(const scene::BoxSpec& box, const std::vector<scene::PartSpec>& parts) {
  const double w = box.size_m.x() * 1000, h = box.size_m.y() * 1000;
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << 3 * w << "' height='" << 3 * h
    << "' viewBox='" << -w / 2 << " " << -h / 2 << " " << w << " " << h << "'>\n";
  s << "<g transform='scale(1,-1)'>\n";
  s << "<rect x='" << -w / 2 << "' y='" << -h / 2 << "' width='" << w << "' height='" << h
    << "' fill='#d9c7a0' stroke='black' stroke-width='0.3'/>\n";
  auto path = [&](const geometry::Ring& r, const Pose& X) {
    std::ostringstream p;
    for (size_t i = 0; i < r.size(); ++i) {
      const Eigen::Vector3d q = X * Eigen::Vector3d(r[i].x(), r[i].y(), 0);
      p << (i ? " L " : "M ") << q.x() * 1000 << " " << q.y() * 1000;
    }
    return p.str() + " Z ";
  };
  for (const scene::Pocket& k : box.pockets) {
    std::string d = path(k.outline.outer, k.X_BH);
    for (const auto& hole : k.outline.holes) d += path(hole, k.X_BH);
    s << "<path d='" << d << "' fill='#555' fill-rule='evenodd' stroke='none'/>\n";
    const Pose X_BP = k.X_BH * k.X_HP;
    std::string pd = path(parts[k.part].footprint.outer, X_BP);
    for (const auto& hole : parts[k.part].footprint.holes) pd += path(hole, X_BP);
    s << "<path d='" << pd << "' fill='none' stroke='#f33' stroke-width='0.3'/>\n";
  }
  for (const auto& piece : box.pieces) {
    if (piece.z_min > 0)
      s << "<path d='" << path(piece.outline, Pose::Identity())
        << "' fill='none' stroke='#06c' stroke-width='0.15'/>\n";
  }
  s << "</g></svg>\n";
  return s.str();
}

RunFn SetupAssets(CLI::App& app) {
  struct Options {
    std::vector<std::string> parts;
    std::string out;
    std::string box_out;
    std::string mesh_unit = "mm";
    double clearance_mm = 4.5, depth_fraction = 0.55, wall_mm = 12.0, floor_mm = 8.0;
    double mesh_mass_g = 0.0;
  };
  auto o = std::make_shared<Options>();
  app.add_option("--parts", o->parts,
                 "Part-set YAML file(s) (assets/parts/paper_set.yaml format) or mesh files "
                 "(STL/OBJ/PLY: the footprint is taken from the mesh)")
      ->required();
  app.add_option("--out", o->out, "Directory for the part meshes (STL, millimetres)")->required();
  app.add_option("--box-out", o->box_out, "Box mesh file (default OUT/kitting_box.stl)");
  app.add_option("--clearance-mm", o->clearance_mm, "Total gap between a part and its pocket")
      ->check(CLI::Range(0.0, 50.0));
  app.add_option("--depth-fraction", o->depth_fraction, "Pocket depth / part height")
      ->check(CLI::Range(0.05, 0.95));
  app.add_option("--wall-mm", o->wall_mm, "Minimum wall between pockets")
      ->check(CLI::Range(2.0, 100.0));
  app.add_option("--floor-mm", o->floor_mm, "Floor under the deepest pocket")
      ->check(CLI::Range(2.0, 100.0));
  app.add_option("--mesh-unit", o->mesh_unit, "Unit of mesh files given to --parts")
      ->check(CLI::IsMember({"mm", "m"}));
  app.add_option("--mesh-mass-g", o->mesh_mass_g,
                 "Mass of each mesh part (default: volume x 1.24 g/cm^3 PLA x 0.5 fill)");
  return [o]() {
    std::vector<scene::PartSpec> parts;
    for (const std::string& f : o->parts) {
      const std::filesystem::path p(f);
      if (IsMeshFile(p)) {
        const geometry::TriangleMesh mesh =
            geometry::LoadMesh(p, o->mesh_unit == "mm" ? 0.001 : 1.0);
        double mass_kg = o->mesh_mass_g / 1000.0;
        if (mass_kg <= 0) mass_kg = std::abs(geometry::SignedVolume(mesh)) * 1240.0 * 0.5;
        parts.push_back(
            scene::MakePartFromMesh(p.stem().string(), mesh, mass_kg, 0.45, false, p.string()));
        parts.back().source = p;
      } else {
        for (auto& part : scene::LoadPartSet(p)) parts.push_back(std::move(part));
      }
    }
    scene::BoxOptions bo;
    bo.clearance_m = o->clearance_mm / 1000.0;
    bo.depth_fraction = o->depth_fraction;
    bo.wall_m = o->wall_mm / 1000.0;
    bo.floor_m = o->floor_mm / 1000.0;
    const scene::BoxSpec box = scene::MakeKittingBox(parts, bo);
    const std::filesystem::path out(o->out);
    EnsureDirectory(out);
    for (const scene::PartSpec& part : parts) {
      const std::filesystem::path file = out / (SafeName(part.name) + ".stl");
      geometry::SaveMesh(part.mesh, file, 1000.0);
      const auto axes = geometry::ComputePrincipalAxes(part.footprint);
      std::printf(
          "%-12s %6.1f x %5.1f mm (minor width %5.1f), area %7.0f mm^2, height %4.1f mm, "
          "%5.1f g, %2zu convex pieces -> %s\n",
          part.name.c_str(), axes.major_width_m * 1000, axes.minor_width_m * 1000,
          axes.minor_width_m * 1000, geometry::Area(part.footprint) * 1e6, part.height_m * 1000,
          part.mass_kg * 1000, part.pieces.size(), file.string().c_str());
    }
    const std::filesystem::path box_file =
        o->box_out.empty() ? out / "kitting_box.stl" : std::filesystem::path(o->box_out);
    geometry::SaveMesh(box.mesh, box_file, 1000.0);
    std::filesystem::path svg = box_file;
    svg.replace_extension(".svg");
    WriteFileAtomic(svg, BoxSvg(box, parts));
    std::printf(
        "box %.1f x %.1f x %.1f mm, %zu pockets, %zu collision prisms -> %s (top view %s)\n",
        box.size_m.x() * 1000, box.size_m.y() * 1000, box.size_m.z() * 1000, box.pockets.size(),
        box.pieces.size(), box_file.string().c_str(), svg.string().c_str());
    return 0;
  };
}

}  // namespace

KITTWIN_COMMAND(assets, "assets", "Write part meshes and the kitting box generated for a part set",
                SetupAssets);

}  // namespace kittwin::app

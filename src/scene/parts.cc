#include "scene/parts.h"

#include <cmath>
#include <sstream>

#include "common/error.h"
#include "geometry/mesh_builders.h"
#include "mesh_io/mesh_io.h"
#include "geometry/polygon_ops.h"
#include "scene/part_entry.h"
#include "scene/yaml_reader.h"

namespace kittwin::scene {
namespace {

using geometry::Polygon;

constexpr double kRoundTolerance_m = 0.0005;

std::vector<geometry::ConvexPrism> PrismsOf(const Polygon& footprint, double height_m) {
  std::vector<geometry::ConvexPrism> out;
  for (geometry::Ring& r : geometry::ConvexPieces(footprint))
    out.push_back({std::move(r), 0.0, height_m});
  return out;
}

void CheckSymmetry(const PartSpec& part, const std::string& context) {
  if (!part.rotationally_symmetric) return;
  const double err = RoundnessError(part.footprint);
  if (err > kRoundTolerance_m) {
    std::ostringstream ss;
    ss << context << ": rotationally_symmetric is true but the outline deviates " << err * 1000
       << " mm from a circle (at most " << kRoundTolerance_m * 1000 << " mm allowed)";
    throw InputError(ss.str());
  }
}

}  // namespace

double RoundnessError(const Polygon& footprint) {
  // Farthest vertex minus nearest boundary point, from the centroid, for every ring.
  const Eigen::Vector2d c = geometry::Centroid(footprint);
  auto spread = [&](const geometry::Ring& ring) {
    double hi = 0;
    for (const auto& p : ring) hi = std::max(hi, (p - c).norm());
    return hi - geometry::DistanceToBoundary(Polygon{ring, {}}, c);
  };
  double err = spread(footprint.outer);
  for (const auto& h : footprint.holes) err = std::max(err, spread(h));
  return err;
}

PartSpec MakePartFromOutline(const std::string& name, const Polygon& outline, double height_m,
                             double mass_kg, double friction, bool rotationally_symmetric,
                             const std::string& context) {
  const std::string problem = geometry::ValidatePolygon(outline);
  if (!problem.empty()) throw InputError(context + ": the outline is not usable: " + problem);
  if (!(height_m > 0)) throw InputError(context + ": the height must be positive");
  if (!(mass_kg > 0)) throw InputError(context + ": the mass must be positive");
  const Polygon normalized = geometry::Normalized(outline);
  const Eigen::Vector2d c = geometry::Centroid(normalized);
  PartSpec part;
  part.name = name;
  part.footprint = geometry::Transformed(normalized, geometry::Pose2(-c.x(), -c.y(), 0.0));
  part.height_m = height_m;
  part.mass_kg = mass_kg;
  part.friction = friction;
  part.rotationally_symmetric = rotationally_symmetric;
  part.mesh = geometry::Extrude(part.footprint, 0.0, height_m);
  part.pieces = PrismsOf(part.footprint, height_m);
  CheckSymmetry(part, context);
  return part;
}

PartSpec MakePartFromMesh(const std::string& name, const geometry::TriangleMesh& mesh,
                          double mass_kg, double friction, bool rotationally_symmetric,
                          const std::string& context) {
  if (!(mass_kg > 0)) throw InputError(context + ": the mass must be positive");
  Polygon footprint;
  try {
    footprint = geometry::FootprintOfMesh(mesh);
  } catch (const InputError& e) {
    throw InputError(context + ": " + e.what());
  }
  const Eigen::AlignedBox3d bounds = geometry::Bounds(mesh);
  const double height = bounds.max().z() - bounds.min().z();
  if (!(height > 1e-4)) throw InputError(context + ": the mesh is flat (no height)");
  const Eigen::Vector2d c = geometry::Centroid(footprint);
  PartSpec part;
  part.name = name;
  part.footprint = geometry::Transformed(footprint, geometry::Pose2(-c.x(), -c.y(), 0.0));
  part.height_m = height;
  part.mass_kg = mass_kg;
  part.friction = friction;
  part.rotationally_symmetric = rotationally_symmetric;
  part.mesh = mesh;
  geometry::Transform(part.mesh, PoseFromXyzRpy(-c.x(), -c.y(), -bounds.min().z(), 0, 0, 0));
  part.pieces = PrismsOf(part.footprint, height);
  CheckSymmetry(part, context);
  return part;
}

PartSpec ReadPartEntry(const YamlReader& e) {
  const std::string name = e.String("name");
  if (name.empty()) e.Fail("name", "is empty");
  e.StringOr("description", "");
  const std::string family = e.StringOr("family", "");
  const double mass_kg = e.Double("mass_g", 0.1, 20000.0) / 1000.0;
  const double friction = e.Double("friction", 0.05, 2.0);
  const bool symmetric = e.Bool("rotationally_symmetric");
  const std::string context = e.Where() + ": " + e.path() + " (" + name + ")";
  PartSpec part;
  if (e.Has("mesh")) {
    for (const char* k : {"outline_mm", "holes_mm", "height_mm"}) {
      if (e.Has(k)) e.Fail(k, "cannot be given together with 'mesh' (the mesh defines the shape)");
    }
    const std::filesystem::path file = e.ExistingFile("mesh");
    const std::string unit = e.Choice("mesh_unit", {"mm", "m"});
    const geometry::TriangleMesh mesh = geometry::LoadMesh(file, unit == "mm" ? 0.001 : 1.0);
    part = MakePartFromMesh(name, mesh, mass_kg, friction, symmetric, context);
    part.source = file;
    if (part.height_m < 0.003 || part.height_m > 0.3) {
      e.Fail("mesh", "is " + std::to_string(part.height_m * 1000) +
                         " mm high, outside [3, 300] mm (wrong mesh_unit?)");
    }
  } else {
    Polygon outline;
    for (const auto& p : e.Points("outline_mm", -500.0, 500.0)) outline.outer.push_back(p / 1000.0);
    if (e.Has("holes_mm")) {
      const YamlReader holes = e.Sequence("holes_mm");
      for (size_t i = 0; i < holes.size(); ++i) {
        geometry::Ring ring;
        for (const auto& p : holes.Element(i).AsPoints(-500.0, 500.0)) ring.push_back(p / 1000.0);
        outline.holes.push_back(std::move(ring));
      }
    }
    const double height_m = e.Double("height_mm", 3.0, 300.0) / 1000.0;
    const std::string problem = geometry::ValidatePolygon(outline);
    if (!problem.empty()) e.Fail("outline_mm", "is not a usable outline: " + problem);
    part = MakePartFromOutline(name, outline, height_m, mass_kg, friction, symmetric, context);
    part.source = e.file();
  }
  part.family = family;
  e.RejectUnknown();
  return part;
}

std::vector<PartSpec> ReadPartList(const YamlReader& list) {
  std::vector<PartSpec> parts;
  if (list.size() == 0) list.FailHere("is an empty list of parts");
  for (size_t i = 0; i < list.size(); ++i) {
    const YamlReader e = list.Element(i);
    if (!e.node().IsMap()) e.FailHere("is not a map of part keys");
    parts.push_back(ReadPartEntry(e));
    for (size_t j = 0; j + 1 < parts.size(); ++j) {
      if (parts[j].name == parts.back().name) e.Fail("name", "is used by another part too");
    }
  }
  return parts;
}

std::vector<PartSpec> LoadPartSet(const std::filesystem::path& path) {
  const YamlReader root = YamlReader::Open(path);
  root.StringOr("description", "");
  std::vector<PartSpec> parts = ReadPartList(root.Sequence("parts"));
  root.RejectUnknown();
  return parts;
}

}  // namespace kittwin::scene

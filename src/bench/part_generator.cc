#include "bench/part_generator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "bench/part_families.h"
#include "common/error.h"
#include "common/rng.h"
#include "geometry/polygon_ops.h"
#include "mesh_io/mesh_io.h"
#include "robot/gripper_geometry.h"
#include "robot/urdf_loader.h"
#include "scene/parts.h"
#include "task/strategy_params.h"

namespace kittwin::bench {
namespace {

constexpr int kDrawsPerPart = 50;
constexpr double kPlaDensity_g_mm3 = 1.24e-3;
constexpr double kFill = 0.5;
constexpr double kFriction = 0.45;
constexpr double kKeptAreaFraction = 0.90;  // of the outline opened by the smallest feature

std::string Mm(double v_m) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f mm", v_m * 1000);
  return b;
}

// The outline rounded to 0.01 mm (what the file holds), outer ring counter-clockwise.
geometry::Polygon Rounded(const geometry::Polygon& mm) {
  auto round = [](geometry::Ring r) {
    for (auto& p : r) p = Eigen::Vector2d(std::round(p.x() * 100) / 100, std::round(p.y() * 100) / 100);
    return r;
  };
  geometry::Polygon out = geometry::Normalized(mm);
  out.outer = round(out.outer);
  for (auto& h : out.holes) h = round(h);
  return out;
}

double MassG(const geometry::Polygon& mm, double height_mm) {
  return std::round(geometry::Area(mm) * height_mm * kPlaDensity_g_mm3 * kFill * 10) / 10;
}

geometry::Polygon Scaled(const geometry::Polygon& p, double s) {
  geometry::Polygon out = p;
  for (auto& q : out.outer) q *= s;
  for (auto& h : out.holes)
    for (auto& q : h) q *= s;
  return out;
}

// A drawn shape made into the part the file will load: rounded outline, height, PLA mass.
// Empty optional-like: returns false (with a reason) when the outline is not a valid polygon.
bool MakeGenerated(const DrawnShape& shape, const std::string& name, const std::string& family,
                   GeneratedPart* out, std::string* why) {
  const geometry::Polygon mm = Rounded(shape.outline_mm);
  const std::string problem = geometry::ValidatePolygon(mm);
  if (!problem.empty()) {
    *why = "the outline is not usable: " + problem;
    return false;
  }
  const double height_mm = std::round(shape.height_mm * 2) / 2;
  out->outline_mm = mm;
  out->description = shape.description;
  out->spec = scene::MakePartFromOutline(name, Scaled(mm, 0.001), height_mm / 1000,
                                         MassG(mm, height_mm) / 1000, kFriction, false,
                                         "generated part " + name);
  out->spec.family = family;
  return true;
}

std::string PartName(const std::string& family, int index) {
  char b[16];
  std::snprintf(b, sizeof b, "_%02d", index + 1);
  return family + b;
}

// Draws one group of parts (one, or a near-duplicate pair) of `family` starting at part index
// `first`, until every part of the group passes; refusals are appended to `set`.
void DrawGroup(const std::string& family, int first, int room, const PartLimits& limits,
               Rng& rng, GeneratedSet& set) {
  for (int draw = 0; draw < kDrawsPerPart; ++draw) {
    const std::vector<DrawnShape> shapes = DrawFamily(family, limits, rng);
    std::vector<GeneratedPart> group;
    std::string why;
    for (size_t k = 0; k < shapes.size() && static_cast<int>(k) < room && why.empty(); ++k) {
      const std::string name = PartName(family, first + static_cast<int>(k));
      GeneratedPart part;
      if (!MakeGenerated(shapes[k], name, family, &part, &why)) {
        why = name + ": " + why;
        break;
      }
      why = CheckRanges(part.spec, limits);
      if (why.empty()) why = CheckPart(part.spec, limits);
      if (!why.empty()) {
        set.refusals.push_back({name, family, why + " (" + part.description + ")"});
        break;
      }
      group.push_back(std::move(part));
    }
    if (why.empty()) {
      for (GeneratedPart& p : group) set.parts.push_back(std::move(p));
      return;
    }
  }
  throw RuntimeFailure("parts generate: family " + family + ": " + std::to_string(kDrawsPerPart) +
                       " draws in a row refused (the last: " + set.refusals.back().reason + ")");
}

// Features narrower than f: each hole across its principal axis; the outline eroded by f/2 must
// stay one piece with every hole; opened by a disc of diameter f it keeps kKeptAreaFraction of
// its area (teeth), closed by it it grows by at most 1 - kKeptAreaFraction (gaps, notches).
std::string FeatureProblem(const geometry::Polygon& fp, double f) {
  for (const geometry::Ring& h : fp.holes) {
    geometry::Polygon hole{geometry::Ring(h.rbegin(), h.rend()), {}};
    const double w = geometry::ComputePrincipalAxes(hole).minor_width_m;
    if (w < f) return "a hole " + Mm(w) + " across, under the smallest resolved feature " + Mm(f);
  }
  const std::vector<geometry::Polygon> eroded = geometry::OffsetAll(fp, -f / 2, 1e-5);
  if (eroded.size() != 1 || eroded[0].holes.size() != fp.holes.size())
    return "a web or neck narrower than the smallest resolved feature " + Mm(f) +
           " (eroded by half of it the outline falls into " + std::to_string(eroded.size()) +
           " pieces)";
  const geometry::Polygon opened = geometry::Offset(eroded[0], f / 2, 1e-5);
  const double kept = geometry::Area(opened) / geometry::Area(fp);
  const geometry::Polygon closed = geometry::Offset(geometry::Offset(fp, f / 2, 1e-5), -f / 2, 1e-5);
  const double gained = geometry::Area(closed) / geometry::Area(fp) - 1;
  if (gained > 1 - kKeptAreaFraction) {
    char b[160];
    std::snprintf(b, sizeof b,
                  "gaps or notches under the smallest resolved feature %.1f mm (closed by it the "
                  "outline grows by %.0f %%, over %.0f %%)",
                  f * 1000, gained * 100, (1 - kKeptAreaFraction) * 100);
    return b;
  }
  if (kept < kKeptAreaFraction) {
    char b[160];
    std::snprintf(b, sizeof b,
                  "teeth or notches under the smallest resolved feature %.1f mm (opened by it the "
                  "outline keeps %.0f %% of its area, under %.0f %%)",
                  f * 1000, kept * 100, kKeptAreaFraction * 100);
    return b;
  }
  return "";
}

}  // namespace

const std::vector<std::string>& PartFamilies() { return FamilyNames(); }

double PartLimits::MinFeature_m(double height_m) const {
  return min_feature_px * (close_look_height_m - height_m) / focal_px;
}

PartLimits LimitsFromScene(const scene::Scene& s, const std::string& strategy) {
  PartLimits l;
  const task::StrategyParams p = task::StrategyParams::FromParamSet(strategy, s.strategy);
  l.close_look_height_m = p.look.close_look_height_m;
  l.focal_px = std::min(s.camera.K.fx, s.camera.K.fy);
  const robot::RobotModel gripper = robot::LoadUrdf(s.gripper_urdf);
  const double open = p.hand.open_position;
  const double reach =
      robot::FingerEnvelopeOf(gripper, open, open, robot::GripperMode::kBasic).reach_m;
  l.hand_opening_m = robot::FingerOpeningOf(gripper, open, robot::GripperMode::kBasic,
                                            reach - l.max_height_m, reach);
  l.box.clearance_m = s.box.clearance_m;
  l.box.depth_fraction = s.box.depth_fraction;
  l.box.wall_m = s.box.wall_m;
  l.box.floor_m = s.box.floor_m;
  return l;
}

std::string CheckRanges(const scene::PartSpec& part, const PartLimits& l) {
  const double across = geometry::Bounds(part.footprint).sizes().maxCoeff();
  if (across < l.min_across_m - 1e-6 || across > l.max_across_m + 1e-6)
    return Mm(across) + " across, outside the generator's " + Mm(l.min_across_m) + " .. " +
           Mm(l.max_across_m);
  if (part.height_m < l.min_height_m - 1e-6 || part.height_m > l.max_height_m + 1e-6)
    return Mm(part.height_m) + " high, outside the generator's " + Mm(l.min_height_m) + " .. " +
           Mm(l.max_height_m);
  return "";
}

std::string CheckPart(const scene::PartSpec& part, const PartLimits& l) {
  const double width = geometry::ComputePrincipalAxes(part.footprint).minor_width_m;
  if (width + l.hand_margin_m > l.hand_opening_m)
    return "ungraspable: " + Mm(width) + " across its principal axis, and the open hand takes " +
           Mm(l.hand_opening_m - l.hand_margin_m) + " (an opening of " + Mm(l.hand_opening_m) +
           " less " + Mm(l.hand_margin_m) + " of finger travel)";
  const double f = l.MinFeature_m(part.height_m);
  if (const std::string why = FeatureProblem(part.footprint, f); !why.empty())
    return "unresolved at the close look (" + Mm(l.close_look_height_m) + " over the table, " +
           std::to_string(static_cast<int>(l.min_feature_px)) + " pixels): " + why;
  try {
    const scene::BoxSpec box = scene::MakeKittingBox({part}, l.box);
    if (box.pockets.at(0).outline.holes.size() != part.footprint.holes.size())
      return "no pocket: a hole is too small to leave a pin in the pocket";
  } catch (const InputError& e) {
    return std::string("no pocket: ") + e.what();
  }
  return "";
}

GeneratedSet GeneratePartSet(const PartGenRequest& r, const PartLimits& limits) {
  const std::vector<std::string>& names = PartFamilies();
  const bool mixed = r.family == "mixed";
  if (!mixed && std::find(names.begin(), names.end(), r.family) == names.end()) {
    std::string known;
    for (const std::string& n : names) known += n + ", ";
    throw InputError("option --family: value '" + r.family + "' is not a family (one of " + known +
                     "mixed)");
  }
  if (r.count < 1 || r.count > kMaxGeneratedParts)
    throw InputError("option --count: value '" + std::to_string(r.count) + "' is outside [1, " +
                     std::to_string(kMaxGeneratedParts) + "]");
  GeneratedSet set;
  set.request = r;
  for (int group = 0; static_cast<int>(set.parts.size()) < r.count; ++group) {
    const std::string& family = mixed ? names[group % names.size()] : r.family;
    Rng rng = Rng::ForIteration(r.seed, static_cast<uint64_t>(group)).Derive("part");
    const int first = static_cast<int>(set.parts.size());
    DrawGroup(family, first, r.count - first, limits, rng, set);
  }
  return set;
}

std::vector<PartRefusal> CheckPartSet(const std::vector<scene::PartSpec>& parts,
                                      const PartLimits& limits) {
  std::vector<PartRefusal> out;
  for (const scene::PartSpec& p : parts) {
    const std::string why = CheckPart(p, limits);
    if (!why.empty()) out.push_back({p.name, p.family, why});
  }
  try {
    scene::MakeKittingBox(parts, limits.box);
  } catch (const InputError& e) {
    out.push_back({"(the set)", "", std::string("no box for the set: ") + e.what()});
  }
  return out;
}

namespace {

std::string Points(const geometry::Ring& r) {
  std::string out = "[";
  char b[48];
  for (size_t i = 0; i < r.size(); ++i) {
    std::snprintf(b, sizeof b, "%s[%.2f, %.2f]", i ? ", " : "", r[i].x() + 0.0, r[i].y() + 0.0);
    out += b;
  }
  return out + "]";
}

std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

void WriteEntry(std::ostream& os, const GeneratedPart& p) {
  char b[160];
  os << "  - name: " << Quoted(p.spec.name) << "\n";
  os << "    family: " << p.spec.family << "\n";
  os << "    description: " << Quoted(p.description) << "\n";
  std::snprintf(b, sizeof b, "    height_mm: %.1f\n    mass_g: %.1f   # area %.0f mm^2\n",
                p.spec.height_m * 1000, p.spec.mass_kg * 1000, geometry::Area(p.outline_mm));
  os << b << "    friction: 0.45\n    rotationally_symmetric: false\n";
  os << "    outline_mm: " << Points(p.outline_mm.outer) << "\n";
  if (p.outline_mm.holes.empty()) return;
  os << "    holes_mm:\n";
  for (const geometry::Ring& h : p.outline_mm.holes) os << "      - " << Points(h) << "\n";
}

}  // namespace

void WritePartSetFile(const GeneratedSet& set, const std::filesystem::path& path) {
  std::ostringstream os;
  os << "# GENERATED by kittwin parts generate --family " << set.request.family << " --count "
     << set.request.count << " --seed " << set.request.seed << "\n"
     << "# Outlines in millimetres (the loader moves each part's frame to its area centroid); holes\n"
     << "# are through holes. mass_g = area x height x 1.24 g/cm^3 (PLA) x 0.5 effective fill.\n"
     << "description: generated part set (family " << set.request.family << ", "
     << set.parts.size() << " parts, seed " << set.request.seed << ")\n"
     << "parts:\n";
  for (const GeneratedPart& p : set.parts) WriteEntry(os, p);
  if (!path.parent_path().empty()) std::filesystem::create_directories(path.parent_path());
  std::ofstream f(path, std::ios::binary);
  f << os.str();
  if (!f) throw RuntimeFailure("cannot write the part set " + path.string());
}

void WritePartMeshes(const GeneratedSet& set, const std::filesystem::path& dir) {
  for (const GeneratedPart& p : set.parts)
    geometry::SaveMesh(p.spec.mesh, dir / (p.spec.name + ".stl"), 1000.0);
}

}  // namespace kittwin::bench

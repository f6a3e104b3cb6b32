// Test helpers for the physics tests: the paper cell scene (scenes/paper_cell.yaml, URDFs not
// required), or, where that file is absent, a small scene of our own outlines; and layouts that
// put one part at a chosen pose with the box parked elsewhere.
#pragma once

#include <cmath>
#include <filesystem>
#include <string>

#include "common/pose.h"
#include "geometry/polygon.h"
#include "scene/kitting_box.h"
#include "scene/layout.h"
#include "scene/parts.h"
#include "scene/scene.h"

namespace kittwin::physics::testing {

inline geometry::Polygon Regular(int n, double r, double phase = 0.0) {
  geometry::Polygon p;
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2 * M_PI * i / n;
    p.outer.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return p;
}

// A scene of our own outlines (an L, a round part, a gear) on a table, for when the paper cell
// is not there.
inline scene::Scene OwnScene() {
  scene::Scene s;
  s.name = "physics_test";
  s.table.size_m = Eigen::Vector3d(2.0, 2.0, 0.05);
  s.table.X_WT = Pose::Identity();
  geometry::Polygon L;
  L.outer = {{0, 0}, {0.06, 0}, {0.06, 0.02}, {0.02, 0.02}, {0.02, 0.05}, {0, 0.05}};
  s.parts.push_back(scene::MakePartFromOutline("L", L, 0.03, 0.08, 0.5, false, "test L"));
  s.parts.push_back(
      scene::MakePartFromOutline("round", Regular(64, 0.04), 0.03, 0.15, 0.5, true, "test round"));
  geometry::Polygon gear;
  for (int i = 0; i < 48; ++i) {
    const double a = 2 * M_PI * i / 48;
    const double r = (i / 2) % 2 == 0 ? 0.03 : 0.024;
    gear.outer.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  s.parts.push_back(scene::MakePartFromOutline("gear", gear, 0.025, 0.06, 0.5, false, "test gear"));
  s.box = scene::MakeKittingBox(s.parts, scene::BoxOptions{});
  return s;
}

inline std::filesystem::path PaperCellPath() {
  return std::filesystem::path(KITTWIN_SOURCE_DIR) / "scenes" / "paper_cell.yaml";
}

// The paper cell if present (what the tests are meant for), else our own scene.
inline scene::Scene TestScene() {
  if (std::filesystem::exists(PaperCellPath())) {
    scene::LoadOptions lo;
    lo.require_urdfs = false;
    return scene::LoadScene(PaperCellPath(), lo);
  }
  return OwnScene();
}

// Every part far out on the table (they are usually left out by only_parts anyway), the box at
// `X_WB`.
inline scene::Layout ParkedLayout(const scene::Scene& s, const Pose& X_WB) {
  scene::Layout l;
  l.X_WB = X_WB;
  for (size_t i = 0; i < s.parts.size(); ++i)
    l.X_WP.push_back(PoseFromXyzRpy(-0.8 + 0.2 * i, -0.8, s.table_top_z(), 0, 0, 0));
  return l;
}

inline Pose BoxPose(const scene::Scene& s) {
  return PoseFromXyzRpy(0.55, 0.25, s.table_top_z(), 0, 0, 0.3);
}

}  // namespace kittwin::physics::testing

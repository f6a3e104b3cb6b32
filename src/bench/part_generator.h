// Generated part sets: families of prismatic parts drawn from a seed (the same request gives the
// same parts and the same file, byte for byte), each part checked against the cell it is for
// (CheckPart: the hand can close across it, the close look resolves its smallest feature, the box
// generator gives it a pocket); a draw that fails is refused with its reason and drawn again.
// Millimetres in files, metres in memory. Bad requests and unusable files throw InputError.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "scene/kitting_box.h"
#include "scene/scene.h"

namespace kittwin::bench {

/// The family names GeneratePartSet knows, in the order `mixed` draws them round-robin.
const std::vector<std::string>& PartFamilies();

/// What to generate: `family` one of PartFamilies() or "mixed"; 1 <= count <= kMaxGeneratedParts.
struct PartGenRequest {
  std::string family;
  int count = 0;
  uint64_t seed = 0;
};
inline constexpr int kMaxGeneratedParts = 200;

/// The rules a part must pass (CheckPart), from the cell: the hand's opening, the camera's focal
/// length and the close look's height, the box options; plus the generator's overall ranges.
struct PartLimits {
  double min_across_m = 0.025, max_across_m = 0.110;  // the footprint's longest bounds side
  double min_height_m = 0.015, max_height_m = 0.040;
  double hand_opening_m = 0.0;       // widest minor width (across the PCA axis) the hand takes
  double focal_px = 0.0;             // min(fx, fy) of the camera
  double close_look_height_m = 0.0;  // camera above the table top at a close look
  double min_feature_px = 4.0;       // the smallest feature spans at least this many pixels
  double hand_margin_m = 0.010;      // free finger travel the grasp keeps, both sides together
  scene::BoxOptions box;
  /// The smallest feature (m) the close look resolves over a part `height_m` high.
  double MinFeature_m(double height_m) const;
};

/// PartLimits of a loaded scene for `strategy` ("paper" or "improved"): the opening from the
/// scene's gripper URDF (robot::FingerOpeningOf at the strategy's open_position, basic mode, over
/// the open fingers' lowest max_height_m), camera and box options from the scene, the close
/// look's height as the strategy reads it (close_look_height_m). Throws InputError.
PartLimits LimitsFromScene(const scene::Scene& scene, const std::string& strategy = "improved");

/// Why a part is refused by the cell ("" when it passes): its width across its principal axis
/// plus hand_margin_m beyond the hand's opening; a feature (hole, web, tooth) under MinFeature_m;
/// no pocket from the box generator (MakeKittingBox fails, or a hole's pin vanishes).
std::string CheckPart(const scene::PartSpec& part, const PartLimits& limits);

/// Why a part is outside the generator's overall ranges (across, height), "" when inside.
std::string CheckRanges(const scene::PartSpec& part, const PartLimits& limits);

struct PartRefusal {
  std::string name;    // the part's name (generated: the name it would have had)
  std::string family;  // "" for a user's part without a family
  std::string reason;
};

/// One generated part: the spec (built from the millimetre outline the file holds, so what was
/// checked is what loads), its outline in mm as written, and a one-line description.
struct GeneratedPart {
  scene::PartSpec spec;  // spec.family is set
  geometry::Polygon outline_mm;
  std::string description;
};

struct GeneratedSet {
  PartGenRequest request;
  std::vector<GeneratedPart> parts;
  std::vector<PartRefusal> refusals;  // every refused draw, in order
};

/// Draws request.count parts that all pass CheckPart (a family draws again after a refusal, at
/// most 50 times a part, then throws RuntimeFailure). Throws InputError for an unknown family,
/// a count outside [1, kMaxGeneratedParts].
GeneratedSet GeneratePartSet(const PartGenRequest& request, const PartLimits& limits);

/// Writes the set in the part-set format (assets/parts/paper_set.yaml), with `family:` keys.
/// Creates the parent directory; RuntimeFailure if writing fails.
void WritePartSetFile(const GeneratedSet& set, const std::filesystem::path& path);

/// Writes each part's mesh as DIR/<name>.stl in millimetres.
void WritePartMeshes(const GeneratedSet& set, const std::filesystem::path& dir);

/// Every part of a loaded set that CheckPart refuses, and the set as a whole (one box for all:
/// MakeKittingBox must succeed).
std::vector<PartRefusal> CheckPartSet(const std::vector<scene::PartSpec>& parts,
                                      const PartLimits& limits);

}  // namespace kittwin::bench

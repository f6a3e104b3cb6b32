// Strict reading of YAML maps for the scene and part-set loaders: every read names its key, every
// required key must be there, every number is range checked, and RejectUnknown() refuses keys
// nobody read. Failures throw InputError "FILE:LINE: KEY.PATH: value 'V': what is wrong".
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/params.h"
#include "common/pose.h"

namespace kittwin::scene {

/// A number as the scene's messages print it (ostream's default, e.g. 0.002 or 1e-05).
std::string NumberText(double v);

class YamlReader {
 public:
  /// Parses `file` and returns a reader on its root map. InputError if it is missing, larger
  /// than kMaxFileBytes (refused before parsing), malformed, or has a key twice in one map
  /// (naming both lines).
  static YamlReader Open(const std::filesystem::path& file);
  static constexpr uintmax_t kMaxFileBytes = 4u << 20;

  YamlReader(YAML::Node node, std::string path, std::filesystem::path file);

  const std::filesystem::path& file() const { return *file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }
  /// "FILE:LINE" of this node.
  std::string Where() const;
  /// The key path of child `key` ("parts[2].height_mm").
  std::string KeyPath(const std::string& key) const;

  bool Has(const std::string& key) const;
  /// A required map child; InputError if missing or not a map.
  YamlReader Map(const std::string& key) const;
  /// A required sequence child; InputError if missing or not a sequence.
  YamlReader Sequence(const std::string& key) const;
  size_t size() const { return node_.size(); }
  /// Element i of a sequence reader (a map or a scalar).
  YamlReader Element(size_t i) const;

  double Double(const std::string& key, double lo, double hi) const;
  double DoubleOr(const std::string& key, double fallback, double lo, double hi) const;
  int Int(const std::string& key, int lo, int hi) const;
  uint64_t UInt64(const std::string& key) const;
  bool Bool(const std::string& key) const;
  bool BoolOr(const std::string& key, bool fallback) const;
  std::string String(const std::string& key) const;
  std::string StringOr(const std::string& key, const std::string& fallback) const;
  std::string Choice(const std::string& key, const std::vector<std::string>& allowed) const;
  /// A sequence of exactly n numbers, each in [lo, hi].
  std::vector<double> Doubles(const std::string& key, size_t n, double lo, double hi) const;
  /// A pose from a position key (3 numbers within +-reach_m) and a roll-pitch-yaw key (3 angles
  /// in degrees within +-360), as PoseFromXyzRpy.
  Pose XyzRpy(const std::string& xyz_key, const std::string& rpy_key, double reach_m) const;
  /// A sequence of [x, y] pairs, each coordinate in [lo, hi].
  std::vector<Eigen::Vector2d> Points(const std::string& key, double lo, double hi) const;
  /// This node itself as a list of [x, y] pairs (for lists of lists, via Element()).
  std::vector<Eigen::Vector2d> AsPoints(double lo, double hi) const;
  /// A file path resolved against the file's directory; InputError if it does not exist.
  std::filesystem::path ExistingFile(const std::string& key) const;
  /// A path resolved against the file's directory, not checked.
  std::filesystem::path PathValue(const std::string& key) const;

  /// Declares keys of this map that are read further on: a missing required key's hint never
  /// takes one of them for a misspelling of it.
  void Expect(const std::vector<std::string>& keys) const;
  /// Marks `key` as read without reading it (a section handled elsewhere).
  void Touch(const std::string& key) const;
  /// Throws InputError for the first key of this map that nothing read.
  void RejectUnknown() const;

  /// Throws InputError at child `key` with its value.
  [[noreturn]] void Fail(const std::string& key, const std::string& what) const;
  /// Throws InputError at this node.
  [[noreturn]] void FailHere(const std::string& what) const;

 private:
  YAML::Node Get(const std::string& key) const;  // required
  std::string ValueText(const YAML::Node& n) const;
  std::string WhereOf(const YAML::Node& n) const;
  std::vector<Eigen::Vector2d> PointsOfNode(const YAML::Node& seq, const std::string& key_path,
                                            double lo, double hi) const;
  double ParseDouble(const YAML::Node& n, const std::string& key_path, double lo, double hi) const;

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const std::filesystem::path> file_;
  std::shared_ptr<std::set<std::string>> read_;
  std::shared_ptr<std::set<std::string>> expected_;
};

/// Flattens a YAML map into dotted keys (nested maps "a.b", scalar sequences "0.1,0.2"), with
/// "line N" locations, into `out`. Sequences of maps are an InputError.
void FlattenInto(const YamlReader& section, ParamSet& out);

}  // namespace kittwin::scene

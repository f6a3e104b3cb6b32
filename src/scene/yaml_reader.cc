#include "scene/yaml_reader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "common/error.h"
#include "common/units.h"

namespace kittwin::scene {

std::string NumberText(double v) {
  std::ostringstream ss;
  ss << v;
  return ss.str();
}

namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string TypeName(const YAML::Node& n) {
  if (!n.IsDefined()) return "missing";
  if (n.IsNull()) return "empty";
  if (n.IsScalar()) return "a scalar";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "unknown";
}

// Throws InputError for the first key that appears twice in one map (yaml-cpp keeps the first).
void RejectDuplicateKeys(const YAML::Node& n, const std::filesystem::path& file) {
  if (n.IsSequence()) {
    for (const YAML::Node& e : n) RejectDuplicateKeys(e, file);
    return;
  }
  if (!n.IsMap()) return;
  std::map<std::string, int> line_of;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string key = it->first.Scalar();
    const int line = it->first.Mark().line + 1;
    const auto [where, fresh] = line_of.emplace(key, line);
    if (!fresh) {
      throw InputError(file.string() + ":" + std::to_string(line) + ": key '" + key +
                       "' is given twice (first at line " + std::to_string(where->second) +
                       "); give it once");
    }
    RejectDuplicateKeys(it->second, file);
  }
}

}  // namespace

YamlReader YamlReader::Open(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) {
    throw InputError(file.string() + ": file not found");
  }
  std::error_code ec;
  const uintmax_t bytes = std::filesystem::file_size(file, ec);
  if (!ec && bytes > kMaxFileBytes) {
    throw InputError(file.string() + ": the file has " + std::to_string(bytes) +
                     " bytes, more than a scene or part set needs (at most " +
                     std::to_string(kMaxFileBytes) + ")");
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::ParserException& e) {
    throw InputError(file.string() + ":" + std::to_string(e.mark.line + 1) +
                     ": malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(file.string() + ": cannot read YAML: " + e.what());
  }
  if (!root.IsMap()) {
    throw InputError(file.string() + ": the file must hold a YAML map of keys, not " +
                     TypeName(root));
  }
  RejectDuplicateKeys(root, file);
  return YamlReader(root, "", file);
}

YamlReader::YamlReader(YAML::Node node, std::string path, std::filesystem::path file)
    : node_(std::move(node)),
      path_(std::move(path)),
      file_(std::make_shared<const std::filesystem::path>(std::move(file))),
      read_(std::make_shared<std::set<std::string>>()),
      expected_(std::make_shared<std::set<std::string>>()) {}

void YamlReader::Expect(const std::vector<std::string>& keys) const {
  expected_->insert(keys.begin(), keys.end());
}

std::string YamlReader::WhereOf(const YAML::Node& n) const {
  std::string s = file_->string();
  if (n.IsDefined() && n.Mark().line >= 0) s += ":" + std::to_string(n.Mark().line + 1);
  return s;
}

std::string YamlReader::Where() const { return WhereOf(node_); }

std::string YamlReader::KeyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string YamlReader::ValueText(const YAML::Node& n) const {
  if (!n.IsDefined()) return "";
  if (n.IsScalar()) return n.Scalar();
  if (n.IsNull()) return "";
  YAML::Emitter out;
  out << YAML::Flow << n;
  std::string s = out.c_str();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

void YamlReader::Fail(const std::string& key, const std::string& what) const {
  const YAML::Node n = node_.IsMap() ? node_[key] : YAML::Node();
  const bool defined = n.IsDefined();
  std::string msg = WhereOf(defined ? n : node_) + ": " + KeyPath(key) + ": ";
  if (defined) msg += "value '" + ValueText(n) + "' ";
  throw InputError(msg + what);
}

void YamlReader::FailHere(const std::string& what) const {
  throw InputError(Where() + ": " + (path_.empty() ? std::string("(top level)") : path_) +
                   ": value '" + ValueText(node_) + "' " + what);
}

bool YamlReader::Has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined();
}

void YamlReader::Touch(const std::string& key) const { read_->insert(key); }

namespace {
size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> d(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t prev = d[0];
    d[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t cur = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
      prev = cur;
    }
  }
  return d[b.size()];
}
}  // namespace

YAML::Node YamlReader::Get(const std::string& key) const {
  read_->insert(key);
  const YAML::Node n = node_.IsMap() ? node_[key] : YAML::Node();
  if (!n.IsDefined()) {
    std::string hint;
    if (node_.IsMap()) {
      for (auto it = node_.begin(); it != node_.end(); ++it) {
        const std::string k = it->first.as<std::string>();
        if (!read_->count(k) && !expected_->count(k) && EditDistance(k, key) <= 2) {
          hint = " (found unknown key '" + k + "' at line " +
                 std::to_string(it->first.Mark().line + 1) + " with value '" +
                 ValueText(it->second) + "': misspelt?)";
          break;
        }
      }
    }
    throw InputError(Where() + ": " + (path_.empty() ? std::string("(top level)") : path_) +
                     ": required key '" + key + "' is missing" + hint);
  }
  return n;
}

YamlReader YamlReader::Map(const std::string& key) const {
  const YAML::Node n = Get(key);
  if (!n.IsMap()) Fail(key, "is " + TypeName(n) + ", expected a map of keys");
  return YamlReader(n, KeyPath(key), *file_);
}

YamlReader YamlReader::Sequence(const std::string& key) const {
  const YAML::Node n = Get(key);
  if (!n.IsSequence()) Fail(key, "is " + TypeName(n) + ", expected a list");
  return YamlReader(n, KeyPath(key), *file_);
}

YamlReader YamlReader::Element(size_t i) const {
  KITTWIN_DEMAND(node_.IsSequence() && i < node_.size());
  return YamlReader(node_[i], path_ + "[" + std::to_string(i) + "]", *file_);
}

double YamlReader::ParseDouble(const YAML::Node& n, const std::string& key_path, double lo,
                               double hi) const {
  auto fail = [&](const std::string& what) {
    throw InputError(WhereOf(n) + ": " + key_path + ": value '" + ValueText(n) + "' " + what);
  };
  if (!n.IsScalar()) fail("is " + TypeName(n) + ", expected a number");
  const std::string& text = n.Scalar();
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || errno != 0 || !std::isfinite(v)) fail("is not a number");
  if (v < lo || v > hi) fail("is outside [" + NumberText(lo) + ", " + NumberText(hi) + "]");
  return v;
}

double YamlReader::Double(const std::string& key, double lo, double hi) const {
  return ParseDouble(Get(key), KeyPath(key), lo, hi);
}

double YamlReader::DoubleOr(const std::string& key, double fallback, double lo, double hi) const {
  if (!Has(key)) {
    read_->insert(key);
    return fallback;
  }
  return Double(key, lo, hi);
}

int YamlReader::Int(const std::string& key, int lo, int hi) const {
  const YAML::Node n = Get(key);
  if (!n.IsScalar()) Fail(key, "is " + TypeName(n) + ", expected an integer");
  const char* begin = n.Scalar().c_str();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(begin, &end, 10);
  if (end == begin || *end != '\0' || errno != 0) Fail(key, "is not an integer");
  if (v < lo || v > hi)
    Fail(key, "is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<int>(v);
}

uint64_t YamlReader::UInt64(const std::string& key) const {
  const YAML::Node n = Get(key);
  if (!n.IsScalar()) Fail(key, "is " + TypeName(n) + ", expected a non-negative integer");
  const std::string& s = n.Scalar();
  if (s.empty() || s[0] == '-' || s[0] == '+') Fail(key, "is not a non-negative integer");
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  if (*end != '\0' || errno != 0) Fail(key, "is not a non-negative integer");
  return static_cast<uint64_t>(v);
}

bool YamlReader::Bool(const std::string& key) const {
  const YAML::Node n = Get(key);
  if (!n.IsScalar()) Fail(key, "is " + TypeName(n) + ", expected true or false");
  const std::string v = Lower(n.Scalar());
  if (v == "true" || v == "yes" || v == "on") return true;
  if (v == "false" || v == "no" || v == "off") return false;
  Fail(key, "is not a boolean (true or false)");
}

bool YamlReader::BoolOr(const std::string& key, bool fallback) const {
  if (!Has(key)) {
    read_->insert(key);
    return fallback;
  }
  return Bool(key);
}

std::string YamlReader::String(const std::string& key) const {
  const YAML::Node n = Get(key);
  if (!n.IsScalar()) Fail(key, "is " + TypeName(n) + ", expected text");
  return n.Scalar();
}

std::string YamlReader::StringOr(const std::string& key, const std::string& fallback) const {
  if (!Has(key)) {
    read_->insert(key);
    return fallback;
  }
  return String(key);
}

std::string YamlReader::Choice(const std::string& key,
                               const std::vector<std::string>& allowed) const {
  const std::string v = String(key);
  std::string list;
  for (const std::string& a : allowed) {
    if (a == v) return v;
    list += (list.empty() ? "" : ", ") + a;
  }
  Fail(key, "is not one of: " + list);
}

std::vector<double> YamlReader::Doubles(const std::string& key, size_t n, double lo,
                                        double hi) const {
  const YAML::Node seq = Get(key);
  if (!seq.IsSequence())
    Fail(key, "is " + TypeName(seq) + ", expected a list of " + std::to_string(n) + " numbers");
  if (seq.size() != n)
    Fail(key, "has " + std::to_string(seq.size()) + " entries, expected " + std::to_string(n));
  std::vector<double> out;
  for (size_t i = 0; i < n; ++i)
    out.push_back(ParseDouble(seq[i], KeyPath(key) + "[" + std::to_string(i) + "]", lo, hi));
  return out;
}

Pose YamlReader::XyzRpy(const std::string& xyz_key, const std::string& rpy_key,
                        double reach_m) const {
  const std::vector<double> xyz = Doubles(xyz_key, 3, -reach_m, reach_m);
  const std::vector<double> rpy = Doubles(rpy_key, 3, -360.0, 360.0);
  return PoseFromXyzRpy(xyz[0], xyz[1], xyz[2], rpy[0] * kDeg, rpy[1] * kDeg, rpy[2] * kDeg);
}

std::vector<Eigen::Vector2d> YamlReader::PointsOfNode(const YAML::Node& seq,
                                                      const std::string& key_path, double lo,
                                                      double hi) const {
  if (!seq.IsSequence()) {
    throw InputError(WhereOf(seq) + ": " + key_path + ": value '" + ValueText(seq) + "' is " +
                     TypeName(seq) + ", expected a list of [x, y] points");
  }
  std::vector<Eigen::Vector2d> out;
  for (size_t i = 0; i < seq.size(); ++i) {
    const std::string p = key_path + "[" + std::to_string(i) + "]";
    const YAML::Node pt = seq[i];
    if (!pt.IsSequence() || pt.size() != 2) {
      throw InputError(WhereOf(pt) + ": " + p + ": value '" + ValueText(pt) +
                       "' is not an [x, y] point");
    }
    out.emplace_back(ParseDouble(pt[0], p + "[0]", lo, hi), ParseDouble(pt[1], p + "[1]", lo, hi));
  }
  return out;
}

std::vector<Eigen::Vector2d> YamlReader::Points(const std::string& key, double lo,
                                                double hi) const {
  return PointsOfNode(Get(key), KeyPath(key), lo, hi);
}

std::vector<Eigen::Vector2d> YamlReader::AsPoints(double lo, double hi) const {
  return PointsOfNode(node_, path_, lo, hi);
}

std::filesystem::path YamlReader::PathValue(const std::string& key) const {
  const std::filesystem::path p = String(key);
  if (p.empty()) Fail(key, "is an empty path");
  if (p.is_absolute()) return p;
  return (file_->parent_path() / p).lexically_normal();
}

std::filesystem::path YamlReader::ExistingFile(const std::string& key) const {
  const std::filesystem::path p = PathValue(key);
  if (!std::filesystem::is_regular_file(p))
    Fail(key, "names a file that does not exist (" + p.string() + ")");
  return p;
}

void YamlReader::RejectUnknown() const {
  if (!node_.IsMap()) return;
  std::vector<std::string> known(read_->begin(), read_->end());
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    if (read_->count(key)) continue;
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    throw InputError(WhereOf(it->first) + ": " + KeyPath(key) + ": unknown key (value '" +
                     ValueText(it->second) + "'); known keys here: " + list);
  }
}

namespace {
void Flatten(const YAML::Node& node, const std::string& prefix, const YamlReader& r,
             ParamSet& out) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = prefix + it->first.as<std::string>();
    const YAML::Node v = it->second;
    const std::string where = "line " + std::to_string(v.Mark().line + 1);
    if (v.IsMap()) {
      Flatten(v, key + ".", r, out);
    } else if (v.IsScalar()) {
      out.Set(key, v.Scalar(), where);
    } else if (v.IsSequence()) {
      std::string joined;
      for (size_t i = 0; i < v.size(); ++i) {
        if (!v[i].IsScalar()) {
          throw InputError(r.file().string() + ":" + std::to_string(v.Mark().line + 1) + ": " +
                           r.KeyPath(key) + ": a list of lists or maps is not a parameter");
        }
        joined += (i ? "," : "") + v[i].Scalar();
      }
      out.Set(key, joined, where);
    } else {
      throw InputError(r.file().string() + ":" + std::to_string(v.Mark().line + 1) + ": " +
                       r.KeyPath(key) + ": empty value");
    }
  }
}
}  // namespace

void FlattenInto(const YamlReader& section, ParamSet& out) {
  Flatten(section.node(), "", section, out);
}

}  // namespace kittwin::scene

#include "common/params.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "common/error.h"

namespace kittwin {

void ParamSet::Set(const std::string& key, const std::string& value, const std::string& where) {
  values_[key] = value;
  where_[key] = {where};
}

std::string ParamSet::Locate(const std::string& key) const {
  std::string s = context_.empty() ? std::string("parameter") : context_;
  auto it = where_.find(key);
  if (it != where_.end() && !it->second.where.empty()) s += " (" + it->second.where + ")";
  return s + ": key '" + key + "'";
}

double ParamSet::Double(const std::string& key, double fallback, double lo, double hi) const {
  read_[key] = true;
  auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  const char* text = it->second.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || errno != 0 || !std::isfinite(v)) {
    throw InputError(Locate(key) + ": value '" + it->second + "' is not a number");
  }
  if (v < lo || v > hi) {
    std::ostringstream ss;
    ss << Locate(key) << ": value " << it->second << " is outside [" << lo << ", " << hi << "]";
    throw InputError(ss.str());
  }
  return v;
}

int ParamSet::Int(const std::string& key, int fallback, int lo, int hi) const {
  read_[key] = true;
  auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  const char* text = it->second.c_str();
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || errno != 0) {
    throw InputError(Locate(key) + ": value '" + it->second + "' is not an integer");
  }
  if (v < lo || v > hi) {
    std::ostringstream ss;
    ss << Locate(key) << ": value " << it->second << " is outside [" << lo << ", " << hi << "]";
    throw InputError(ss.str());
  }
  return static_cast<int>(v);
}

bool ParamSet::Bool(const std::string& key, bool fallback) const {
  read_[key] = true;
  auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  const std::string& v = it->second;
  if (v == "true" || v == "on" || v == "yes") return true;
  if (v == "false" || v == "off" || v == "no") return false;
  throw InputError(Locate(key) + ": value '" + v + "' is not a boolean (true/false)");
}

std::string ParamSet::Choice(const std::string& key, const std::string& fallback,
                             const std::vector<std::string>& allowed) const {
  read_[key] = true;
  auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  for (const auto& a : allowed)
    if (a == it->second) return a;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  throw InputError(Locate(key) + ": value '" + it->second + "' is not one of: " + list);
}

void ParamSet::RejectUnknown() const {
  std::string unknown;
  for (const auto& [k, v] : values_) {
    if (!read_.count(k)) unknown += (unknown.empty() ? "'" : ", '") + k + "'";
  }
  if (!unknown.empty()) {
    throw InputError((context_.empty() ? std::string("parameters") : context_) +
                     ": unknown key(s) " + unknown);
  }
}

}  // namespace kittwin

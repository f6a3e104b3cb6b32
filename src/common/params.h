// Named, declared parameters of a pipeline stage, loaded from a scene section (vision:, strategy:,
// planning:, ...) or set by a benchmark sweep. The scene keeps the raw key -> value strings with
// where they came from; each consumer declares what it reads (type, default, range) and then
// calls RejectUnknown(), so a misspelt key is an InputError naming file, key and value.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace kittwin {

class ParamSet {
 public:
  ParamSet() = default;
  /// `context` names the source in messages, e.g. "scenes/paper_cell.yaml: vision".
  explicit ParamSet(std::string context) : context_(std::move(context)) {}

  /// Sets `key` to the scalar text `value`; `where` (e.g. "line 12") is used in messages.
  void Set(const std::string& key, const std::string& value, const std::string& where = "");
  bool Has(const std::string& key) const { return values_.count(key) > 0; }

  /// Typed reads: the default when absent; InputError when not parseable or out of [lo, hi].
  double Double(const std::string& key, double fallback, double lo, double hi) const;
  int Int(const std::string& key, int fallback, int lo, int hi) const;
  bool Bool(const std::string& key, bool fallback) const;
  std::string Choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed) const;

  /// Throws InputError naming every key that no typed read asked for.
  void RejectUnknown() const;

  const std::string& context() const { return context_; }
  const std::map<std::string, std::string>& values() const { return values_; }

 private:
  struct Where {
    std::string where;
  };
  std::string Locate(const std::string& key) const;
  std::string context_;
  std::map<std::string, std::string> values_;
  std::map<std::string, Where> where_;
  mutable std::map<std::string, bool> read_;
};

}  // namespace kittwin

#include "bench/compare.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "common/error.h"
#include "common/file_io.h"

namespace kittwin::bench {
namespace {

using ojson = nlohmann::ordered_json;

ojson ReadSummary(const std::filesystem::path& dir) {
  const std::filesystem::path f = dir / "summary.json";
  if (!std::filesystem::exists(f)) {
    throw InputError(f.string() + ": no such file (is " + dir.string() + " a result directory?)");
  }
  try {
    ojson j = ojson::parse(ReadTextFile(f));
    (void)j.at("overall").at("wilson95").at(1).get<double>();
    (void)j.at("per_part").items();
    return j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(f.string() + ": not a kittwin summary: " + e.what());
  }
}

// "k/n = r % (lo-hi)" of a Rate object; "-" when absent.
std::string Cell(const ojson& rate) {
  if (!rate.is_object() || !rate.contains("attempts")) return "-";
  char buf[96];
  std::snprintf(buf, sizeof(buf), "%d/%d = %.1f %% (%.1f-%.1f)", rate["success"].get<int>(),
                rate["attempts"].get<int>(), 100 * rate["rate"].get<double>(),
                100 * rate["wilson95"][0].get<double>(), 100 * rate["wilson95"][1].get<double>());
  return buf;
}

std::string Overlap(const ojson& ra, const ojson& rb) {
  if (!ra.is_object() || !rb.is_object() || !ra.contains("wilson95") || !rb.contains("wilson95"))
    return "-";
  const bool overlap = ra["wilson95"][0].get<double>() <= rb["wilson95"][1].get<double>() &&
                       rb["wilson95"][0].get<double>() <= ra["wilson95"][1].get<double>();
  return overlap ? "overlap" : "differ";
}

const ojson& At(const ojson& j, const std::string& key) {
  static const ojson kNull;
  return j.contains(key) ? j[key] : kNull;
}

}  // namespace

std::string CompareRuns(const std::filesystem::path& a, const std::filesystem::path& b) {
  const ojson A = ReadSummary(a), B = ReadSummary(b);
  std::ostringstream s;
  s << "# " << a.string() << " vs " << b.string() << "\n\n"
    << "| | A | B | 95% intervals |\n|---|---|---|---|\n"
    << "| scene | " << A.value("scene_name", "") << " | " << B.value("scene_name", "") << " | |\n"
    << "| strategy | " << A.value("strategy", "") << " | " << B.value("strategy", "") << " | |\n"
    << "| iterations | " << A.value("iterations", 0) << " | " << B.value("iterations", 0)
    << " | |\n";
  for (const char* k : {"overall", "grasp_place", "overall_at_end"}) {
    s << "| " << k << " | " << Cell(At(A, k)) << " | " << Cell(At(B, k)) << " | "
      << Overlap(At(A, k), At(B, k)) << " |\n";
  }
  s << "| planner failures | " << A.value("planner_failures", 0) << " | "
    << B.value("planner_failures", 0) << " | |\n";
  std::set<std::string> causes;
  for (const ojson* j : {&A, &B})
    for (const auto& [k, v] : At(*j, "failures").items()) causes.insert(k);
  for (const auto& c : causes) {
    s << "| failures: " << c << " | " << At(At(A, "failures"), c).dump() << " | "
      << At(At(B, "failures"), c).dump() << " | |\n";
  }
  s << "\n## Per part (success, planner failures left out)\n\n"
    << "| part | A | B | 95% intervals |\n|---|---|---|---|\n";
  std::vector<std::string> parts;
  for (const ojson* j : {&A, &B})
    for (const auto& [k, v] : (*j)["per_part"].items())
      if (std::find(parts.begin(), parts.end(), k) == parts.end()) parts.push_back(k);
  for (const auto& p : parts) {
    const ojson& ra = At(At(At(A, "per_part"), p), "overall");
    const ojson& rb = At(At(At(B, "per_part"), p), "overall");
    s << "| " << p << " | " << Cell(ra) << " | " << Cell(rb) << " | " << Overlap(ra, rb) << " |\n";
  }
  s << "\nIntervals: Wilson 95 %; \"differ\" when they do not overlap.\n";
  return s.str();
}

}  // namespace kittwin::bench

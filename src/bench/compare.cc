#include "bench/compare.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "bench/paper_figures.h"
#include "bench/summary.h"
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

// k of n as a rate object (success, attempts, rate, wilson95), as summary.json writes them.
ojson RateObject(int k, int n) {
  const Interval w = Wilson(k, n);
  return {{"success", k}, {"attempts", n}, {"rate", n > 0 ? double(k) / n : 0.0},
          {"wilson95", {w.lo, w.hi}}};
}

std::string PaperCell(const PaperCount& c) { return Cell(RateObject(c.success, c.attempts)); }

// summary.json's rate `key`; matching ({correct, total}) given its interval here.
ojson Rate(const ojson& summary, const std::string& key) {
  if (!summary.contains(key)) return ojson();
  const ojson& r = summary[key];
  if (key == "matching") return RateObject(r.value("correct", 0), r.value("total", 0));
  return r;
}

bool PaperSet(const ojson& summary) {
  std::vector<std::string> names;
  for (const auto& [k, v] : summary["per_part"].items()) names.push_back(k);
  return IsPaperPartSet(names);
}

const ojson& At(const ojson& j, const std::string& key) {
  static const ojson kNull;
  return j.contains(key) ? j[key] : kNull;
}

}  // namespace

std::string CompareRuns(const std::filesystem::path& a, const std::filesystem::path& b) {
  const ojson A = ReadSummary(a), B = ReadSummary(b);
  // The real cell's column, where both runs are on the paper's parts.
  const bool paper = PaperSet(A) && PaperSet(B);
  auto real = [&](const std::string& cell) { return paper ? " " + cell + " |" : std::string(); };
  std::ostringstream s;
  s << "# " << a.string() << " vs " << b.string() << "\n\n"
    << "| | A | B | 95% intervals |" << real("real cell (paper)") << "\n|---|---|---|---|"
    << (paper ? "---|" : "") << "\n"
    << "| scene | " << A.value("scene_name", "") << " | " << B.value("scene_name", "") << " | |"
    << real("-") << "\n"
    << "| strategy | " << A.value("strategy", "") << " | " << B.value("strategy", "") << " | |"
    << real("-") << "\n"
    << "| iterations | " << A.value("iterations", 0) << " | " << B.value("iterations", 0)
    << " | |" << real("50") << "\n";
  const std::pair<const char*, std::string> rows[] = {
      {"matching", PaperCell(kPaperMatching)},
      {"overall", PaperCell(kPaperOverall)},
      {"grasp_place", PaperCell(kPaperGraspPlace)},
      {"overall_at_end", "-"}};
  for (const auto& [k, paper_cell] : rows) {
    const ojson ra = Rate(A, k), rb = Rate(B, k);
    s << "| " << k << " | " << Cell(ra) << " | " << Cell(rb) << " | " << Overlap(ra, rb) << " |"
      << real(paper_cell) << "\n";
  }
  s << "| planner failures | " << A.value("planner_failures", 0) << " | "
    << B.value("planner_failures", 0) << " | |"
    << real(std::to_string(kPaperPlannerFailures) + " of " +
            std::to_string(kPaperMatching.attempts))
    << "\n";
  std::set<std::string> causes;
  for (const ojson* j : {&A, &B})
    for (const auto& [k, v] : At(*j, "failures").items()) causes.insert(k);
  for (const auto& c : causes) {
    s << "| failures: " << c << " | " << At(At(A, "failures"), c).dump() << " | "
      << At(At(B, "failures"), c).dump() << " | |"
      << real(PaperFailures(c) >= 0 ? std::to_string(PaperFailures(c)) : "-") << "\n";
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

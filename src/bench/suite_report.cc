#include "bench/suite_report.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>

#include "bench/summary.h"
#include "bench/svg_plot.h"
#include "common/error.h"
#include "common/file_io.h"

namespace kittwin::bench {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

ojson SuiteInfo::ToJson() const {
  ojson j;
  j["scene"] = scene;
  j["family"] = family;
  j["count"] = count;
  j["sets"] = sets;
  j["set_seed"] = set_seed;
  j["iterations"] = iterations;
  j["strategy"] = strategy;
  j["overrides"] = overrides;
  return j;
}

SuiteInfo SuiteInfo::FromJson(const nlohmann::json& j, const std::string& where) {
  SuiteInfo s;
  try {
    s.scene = j.at("scene").get<std::string>();
    s.family = j.at("family").get<std::string>();
    s.count = j.at("count").get<int>();
    s.sets = j.at("sets").get<int>();
    s.set_seed = j.at("set_seed").get<uint64_t>();
    s.iterations = j.at("iterations").get<int>();
    s.strategy = j.at("strategy").get<std::string>();
    s.overrides = j.at("overrides").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where + ": not a suite description: " + e.what());
  }
  return s;
}

std::string SuiteInfo::Difference(const SuiteInfo& o) const {
  auto num = [](auto a, auto b) { return " (" + std::to_string(a) + " vs " + std::to_string(b) + ")"; };
  if (scene != o.scene) return "scene ('" + scene + "' vs '" + o.scene + "')";
  if (family != o.family) return "family ('" + family + "' vs '" + o.family + "')";
  if (count != o.count) return "count" + num(count, o.count);
  if (sets != o.sets) return "sets" + num(sets, o.sets);
  if (set_seed != o.set_seed) return "set_seed" + num(set_seed, o.set_seed);
  if (iterations != o.iterations) return "iterations" + num(iterations, o.iterations);
  if (strategy != o.strategy) return "strategy ('" + strategy + "' vs '" + o.strategy + "')";
  if (overrides != o.overrides) return "overrides (--set)";
  return "";
}

std::string SetDirName(uint64_t seed) { return "set-" + std::to_string(seed); }

namespace {

std::string Num(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

std::string Pct(double rate) { return Num(100.0 * rate, 1); }

// Placed of all attempts (planner failures and broken attempts are failures).
struct PlacedTally {
  int attempts = 0, placed = 0;
  void Add(const AttemptRecord& a) {
    ++attempts;
    placed += a.success() ? 1 : 0;
  }
  ojson ToJson() const { return RateJson(placed, attempts, "placed"); }
};

std::string FamilyOf(const PartFeatures& p) { return p.family.empty() ? "(none)" : p.family; }

// A binned feature: its key in suite.json, its title, every label in order, the bin of a part.
struct Binning {
  std::string key, title;
  std::vector<std::string> labels;
  std::function<std::string(const PartFeatures&)> bin;
};

Binning Edges(const std::string& key, const std::string& title, std::vector<double> edges,
              const std::string& unit, double scale, double PartFeatures::*field) {
  return {key, title, EdgeBinLabels(edges, unit),
          [=](const PartFeatures& p) { return EdgeBin(p.*field * scale, edges, unit); }};
}

std::string SymmetryBin(const PartFeatures& p) {
  if (p.symmetry_order == 0) return "continuous";
  return p.symmetry_order >= 5 ? ">= 5" : std::to_string(p.symmetry_order);
}

const std::vector<Binning>& Binnings() {
  static const std::vector<Binning> b = {
      Edges("size", "Size (largest extent)", {40, 60, 80, 100}, "mm", 1000, &PartFeatures::size_m),
      Edges("thinness", "Thinness (width across the principal axis)", {20, 30, 40, 60}, "mm",
            1000, &PartFeatures::thin_m),
      Edges("concavity", "Concavity (1 - area / convex hull area)", {0.05, 0.15, 0.30}, "", 1,
            &PartFeatures::concavity),
      {"symmetry", "Rotational symmetry order", {"1", "2", "3", "4", ">= 5", "continuous"},
       SymmetryBin},
      {"near_duplicate", "Near-duplicate pair in its set (area and Hu moments)", {"no", "yes"},
       [](const PartFeatures& p) { return std::string(p.near_duplicate ? "yes" : "no"); }},
      Edges("height", "Height", {20, 25, 30}, "mm", 1000, &PartFeatures::height_m),
  };
  return b;
}

ojson PartJson(const PartFeatures& p) {
  ojson j;
  j["name"] = p.name;
  j["family"] = p.family;
  j["size_m"] = p.size_m;
  j["thin_m"] = p.thin_m;
  j["concavity"] = p.concavity;
  j["symmetry_order"] = p.symmetry_order;
  j["near_duplicate"] = p.near_duplicate;
  j["height_m"] = p.height_m;
  return j;
}

// The set's pictures worth showing (relative to the suite directory): the first iteration's
// placed box and overview matches, else whatever the first iteration with pictures saved.
std::vector<std::string> SetPictures(const SuiteSet& s) {
  std::vector<std::string> out, all;
  for (const auto& r : s.log.iterations) {
    for (const auto& p : r.pictures) {
      const std::string rel = SetDirName(s.seed) + "/" + p;
      all.push_back(rel);
      const std::string name = fs::path(p).filename().string();
      if (name == "placed_box.png" || name == "overviews_matches.png") out.push_back(rel);
    }
    if (!all.empty()) break;
  }
  return out.empty() ? all : out;
}

ojson SetJson(const SuiteSet& s) {
  PlacedTally rate;
  for (const auto& a : s.log.attempts) rate.Add(a);
  ojson j;
  j["seed"] = s.seed;
  j["dir"] = SetDirName(s.seed);
  j["iterations"] = s.log.iterations.size();
  j["rate"] = rate.ToJson();
  j["parts"] = ojson::array();
  for (const auto& p : s.parts) j["parts"].push_back(PartJson(p));
  j["pictures"] = SetPictures(s);
  return j;
}

}  // namespace

std::vector<std::string> EdgeBinLabels(const std::vector<double>& edges, const std::string& unit) {
  const std::string u = unit.empty() ? "" : " " + unit;
  auto f = [](double v) { return Num(v, v == static_cast<int>(v) ? 0 : 2); };
  std::vector<std::string> out;
  if (edges.empty()) return {"all"};
  out.push_back("< " + f(edges.front()) + u);
  for (size_t i = 0; i + 1 < edges.size(); ++i) out.push_back(f(edges[i]) + "-" + f(edges[i + 1]) + u);
  out.push_back(">= " + f(edges.back()) + u);
  return out;
}

std::string EdgeBin(double value, const std::vector<double>& edges, const std::string& unit) {
  const std::vector<std::string> labels = EdgeBinLabels(edges, unit);
  size_t k = 0;
  while (k < edges.size() && value >= edges[k]) ++k;
  return labels[k];
}

namespace {

ojson Aggregate(const std::vector<SuiteSet>& sets) {
  Tally t;
  PlacedTally r;
  for (const auto& s : sets) {
    for (const auto& a : s.log.attempts) {
      t.Add(a);
      r.Add(a);
    }
  }
  ojson j = r.ToJson();
  j["matching"] = {{"correct", t.matching_correct},
                   {"total", t.matching_total},
                   {"rate", t.matching_total > 0
                                ? static_cast<double>(t.matching_correct) / t.matching_total
                                : 0.0}};
  j["planner_failures"] = t.planner_failures;
  return j;
}

const PartFeatures& PartOf(const SuiteSet& s, const AttemptRecord& a) {
  if (a.part < 0 || a.part >= static_cast<int>(s.parts.size())) {
    throw InputError(SetDirName(s.seed) + "/attempts.jsonl: part " + std::to_string(a.part) +
                     " is not one of the set's " + std::to_string(s.parts.size()) + " parts");
  }
  return s.parts[a.part];
}

// The rate and failure causes per family (families sorted by name).
ojson Families(const std::vector<SuiteSet>& sets) {
  std::map<std::string, PlacedTally> rates;
  std::map<std::string, std::map<FailureCause, int>> causes;
  std::map<std::string, int> parts;
  for (const auto& s : sets) {
    for (const auto& p : s.parts) ++parts[FamilyOf(p)];
    for (const auto& a : s.log.attempts) {
      const std::string f = FamilyOf(PartOf(s, a));
      rates[f].Add(a);
      if (!a.success()) ++causes[f][a.cause];
    }
  }
  ojson j = ojson::array();
  for (const auto& [family, n] : parts) {
    ojson e;
    e["family"] = family;
    e["parts"] = n;
    e.update(rates[family].ToJson());
    ojson c;
    for (FailureCause cause : AllFailureCauses()) c[ToString(cause)] = causes[family][cause];
    e["failures"] = c;
    j.push_back(e);
  }
  return j;
}

ojson Features(const std::vector<SuiteSet>& sets) {
  ojson j;
  for (const Binning& b : Binnings()) {
    std::map<std::string, PlacedTally> rates;
    std::map<std::string, int> parts;
    for (const auto& s : sets) {
      for (const auto& p : s.parts) ++parts[b.bin(p)];
      for (const auto& a : s.log.attempts) rates[b.bin(PartOf(s, a))].Add(a);
    }
    ojson bins = ojson::array();
    for (const std::string& label : b.labels) {
      ojson e;
      e["bin"] = label;
      e["parts"] = parts[label];
      e.update(rates[label].ToJson());
      bins.push_back(e);
    }
    j[b.key] = {{"title", b.title}, {"bins", bins}};
  }
  return j;
}

// Seeds of the (at most) three sets of lowest rate, ties by seed.
ojson WorstSets(const ojson& set_list) {
  std::vector<const ojson*> v;
  for (const auto& s : set_list) v.push_back(&s);
  std::stable_sort(v.begin(), v.end(), [](const ojson* a, const ojson* b) {
    return (*a)["rate"]["rate"].get<double>() < (*b)["rate"]["rate"].get<double>();
  });
  ojson j = ojson::array();
  for (size_t k = 0; k < v.size() && k < 3; ++k) j.push_back((*v[k])["seed"]);
  return j;
}

}  // namespace

ojson SuiteSummary(const SuiteInfo& info, std::vector<SuiteSet> sets) {
  std::sort(sets.begin(), sets.end(),
            [](const SuiteSet& a, const SuiteSet& b) { return a.seed < b.seed; });
  ojson j;
  j["suite"] = info.ToJson();
  j["sets_present"] = sets.size();
  j["overall"] = Aggregate(sets);
  j["families"] = Families(sets);
  j["features"] = Features(sets);
  j["sets"] = ojson::array();
  for (const auto& s : sets) j["sets"].push_back(SetJson(s));
  j["worst_sets"] = WorstSets(j["sets"]);
  return j;
}

namespace {

std::string RateCells(const ojson& r) {
  if (r["attempts"].get<int>() == 0) return "0 / 0 | - | -";
  return std::to_string(r["placed"].get<int>()) + " / " + std::to_string(r["attempts"].get<int>()) +
         " | " + Pct(r["rate"].get<double>()) + " | " + Pct(r["wilson95"][0].get<double>()) + "-" +
         Pct(r["wilson95"][1].get<double>());
}

void HeaderMd(std::ostringstream& md, const ojson& sm) {
  const ojson& s = sm["suite"];
  md << "# Suite of generated part sets: " << s["scene"].get<std::string>() << "\n\n"
     << sm["sets_present"].get<int>() << " of " << s["sets"].get<int>() << " sets (set seeds "
     << s["set_seed"].get<uint64_t>() << " to "
     << s["set_seed"].get<uint64_t>() + s["sets"].get<uint64_t>() - 1 << "), family `"
     << s["family"].get<std::string>() << "`, " << s["count"].get<int>() << " parts a set, "
     << s["iterations"].get<int>() << " iteration(s) a set, strategy `"
     << s["strategy"].get<std::string>() << "`.\n\n"
     << "Rates are placed parts of all attempts (planner failures and broken attempts count as "
        "failures), with their Wilson 95 % intervals.\n\n";
  const ojson& o = sm["overall"];
  md << "| | placed / attempts | rate (%) | Wilson 95 % |\n|---|---|---|---|\n"
     << "| overall | " << RateCells(o) << " |\n\n"
     << "Matching: " << o["matching"]["correct"].get<int>() << " / "
     << o["matching"]["total"].get<int>() << " correct (" << Pct(o["matching"]["rate"].get<double>())
     << " %); planner failures: " << o["planner_failures"].get<int>() << ".\n\n";
}

void FamiliesMd(std::ostringstream& md, const ojson& sm) {
  md << "## Per family\n\n![rate per family](plots/rate_by_family.svg)\n\n"
     << "| family | parts | placed / attempts | rate (%) | Wilson 95 % |\n|---|---|---|---|---|\n";
  for (const auto& f : sm["families"]) {
    md << "| " << f["family"].get<std::string>() << " | " << f["parts"].get<int>() << " | "
       << RateCells(f) << " |\n";
  }
  md << "\n## Failures by cause per family\n\n| family |";
  for (FailureCause c : AllFailureCauses()) md << " " << ToString(c) << " |";
  md << "\n|---|";
  for (size_t k = 0; k < AllFailureCauses().size(); ++k) md << "---|";
  md << "\n";
  for (const auto& f : sm["families"]) {
    md << "| " << f["family"].get<std::string>() << " |";
    for (FailureCause c : AllFailureCauses()) md << " " << f["failures"][ToString(c)].get<int>() << " |";
    md << "\n";
  }
  md << "\n";
}

void FeaturesMd(std::ostringstream& md, const ojson& sm) {
  md << "## Against part features\n\nEach part's attempts counted in the bin of its feature; "
        "empty bins are listed too.\n\n";
  for (const auto& [key, f] : sm["features"].items()) {
    md << "### " << f["title"].get<std::string>() << "\n\n"
       << "| bin | parts | placed / attempts | rate (%) | Wilson 95 % |\n|---|---|---|---|---|\n";
    for (const auto& b : f["bins"]) {
      md << "| " << b["bin"].get<std::string>() << " | " << b["parts"].get<int>() << " | "
         << RateCells(b) << " |\n";
    }
    md << "\n";
  }
}

void WorstMd(std::ostringstream& md, const ojson& sm) {
  md << "## Worst sets\n\n";
  for (const auto& seed : sm["worst_sets"]) {
    for (const auto& s : sm["sets"]) {
      if (s["seed"] != seed) continue;
      const std::string dir = s["dir"].get<std::string>();
      md << "### Set " << seed.get<uint64_t>() << ": " << RateCells(s["rate"]) << "\n\n"
         << "Parts: [sets/" << dir << ".yaml](sets/" << dir << ".yaml); run: [" << dir
         << "/report.md](" << dir << "/report.md).";
      for (const auto& p : s["parts"]) {
        md << (p == s["parts"].front() ? " " : ", ") << p["name"].get<std::string>() << " ("
           << (p["family"].get<std::string>().empty() ? "-" : p["family"].get<std::string>()) << ")";
      }
      md << "\n\n";
      for (const auto& pic : s["pictures"]) {
        md << "![" << pic.get<std::string>() << "](" << pic.get<std::string>() << ")\n";
      }
      md << "\n";
    }
  }
}

std::string FamilySvg(const ojson& sm) {
  std::vector<Bar> bars;
  for (const auto& f : sm["families"]) {
    bars.push_back({f["family"].get<std::string>(), 100.0 * f["rate"].get<double>(),
                    100.0 * f["wilson95"][0].get<double>(), 100.0 * f["wilson95"][1].get<double>()});
  }
  ChartStyle style;
  style.title = "Placed per family (Wilson 95 %)";
  style.y_label = "placed of attempts (%)";
  style.y_max = 100;
  return BarChartSvg(bars, style);
}

}  // namespace

std::string SuiteMarkdown(const ojson& summary) {
  std::ostringstream md;
  HeaderMd(md, summary);
  FamiliesMd(md, summary);
  FeaturesMd(md, summary);
  WorstMd(md, summary);
  return md.str();
}

void WriteSuiteReport(const fs::path& dir, const SuiteInfo& info, const std::vector<SuiteSet>& sets) {
  const ojson sm = SuiteSummary(info, sets);
  EnsureDirectory(dir / "plots");
  WriteFileAtomic(dir / "suite.json", sm.dump(2) + "\n");
  WriteFileAtomic(dir / "suite.md", SuiteMarkdown(sm));
  WriteFileAtomic(dir / "plots" / "rate_by_family.svg", FamilySvg(sm));
}

}  // namespace kittwin::bench

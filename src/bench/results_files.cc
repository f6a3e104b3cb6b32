#include "bench/results_files.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <regex>
#include <sstream>
#include <tuple>
#include <vector>

#include "bench/paper_figures.h"
#include "bench/svg_plot.h"
#include "common/file_io.h"

namespace kittwin::bench {

namespace {

using ojson = nlohmann::ordered_json;

std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

std::string Pct(double rate) { return Fixed(100.0 * rate, 2); }

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string Pair(const std::vector<double>& v, int k) {
  return v.size() == 2 ? Fixed(v[k], 6) : std::string();
}

// The paper's experiment (section 4, Tables 1-3): object No.k is the scene's part k-1 when the
// scene has the paper's seven parts.
// A failed attempt's note without what differs between attempts of the same kind: "planner at
// descend_object: collision at step 5/9 (44% of the line) [object_2 x gripper]" becomes
// ("planner at descend_object", "[object_k x gripper]").
std::pair<std::string, std::string> FailureKind(const std::string& note) {
  const std::string where = note.substr(0, note.find(':'));
  static const std::regex pair_re(R"(\[[^\]]* x [^\]]*\])");
  static const std::regex index_re(R"(_[0-9]+)");
  std::string pairs;
  for (auto it = std::sregex_iterator(note.begin(), note.end(), pair_re);
       it != std::sregex_iterator(); ++it) {
    const std::string p = std::regex_replace(it->str(), index_re, "_k");
    if (pairs.find(p) != std::string::npos) continue;
    if (!pairs.empty()) pairs += ' ';
    pairs += p;
  }
  return {where, pairs};
}

// What a planner's collision pair means, in the cell's words.
std::string PairMeaning(const std::string& pairs) {
  std::string out;
  auto add = [&](const char* key, const char* meaning) {
    if (pairs.find(key) == std::string::npos) return;
    if (!out.empty()) out += "; ";
    out += meaning;
  };
  add("[object_k x gripper]", "the hand meets a part on the table");
  add("[placed_k x gripper]", "the hand meets a part placed in the box");
  add("[box x gripper]", "the hand meets the box");
  add("held", "the held part meets the cell");  // on either side of the pair
  return out;
}

}  // namespace

std::string AttemptsCsv(const RunLog& log) {
  std::ostringstream s;
  s << "iteration,order,part,part_name,hole,match_correct,planner,replans,grasps,"
       "slip_measured_x_m,slip_measured_y_m,slip_true_x_m,slip_true_y_m,position_error_m,"
       "angle_error_rad,fully_inside,success,cause,sim_s,wall_s,physics_fault,peak_part_speed_m_s,"
       "peak_penetration_m,note\n";
  for (const auto& a : log.attempts) {
    s << a.iteration << ',' << a.order << ',' << a.part << ',' << CsvField(a.part_name) << ','
      << a.hole << ',' << (a.match_correct ? 1 : 0) << ',' << CsvField(a.planner) << ','
      << a.replans << ',' << a.grasps << ',' << Pair(a.slip_measured_m, 0) << ','
      << Pair(a.slip_measured_m, 1) << ',' << Pair(a.slip_true_m, 0) << ','
      << Pair(a.slip_true_m, 1) << ',' << Fixed(a.position_error_m, 6) << ','
      << Fixed(a.angle_error_rad, 6) << ',' << (a.fully_inside ? 1 : 0) << ','
      << (a.success() ? 1 : 0) << ',' << ToString(a.cause) << ',' << Fixed(a.sim_s, 3) << ','
      << Fixed(a.wall_s, 3) << ',' << (a.physics_fault ? 1 : 0) << ','
      << Fixed(a.peak_part_speed_m_s, 3) << ',' << Fixed(a.peak_penetration_m, 6) << ','
      << CsvField(a.note) << '\n';
  }
  return s.str();
}

std::string ReportMarkdown(const RunInfo& info, const RunLog& log, const ojson& sm) {
  std::ostringstream s;
  const bool paper_set = IsPaperPartSet(info.part_names);
  const auto& parts = info.part_names;
  const ojson& pp = sm["per_part"];
  s << "# kittwin benchmark: " << info.scene_name << "\n\n"
    << "Scene `" << info.scene << "`"
    << (info.part_set.empty() ? "" : ", parts `" + info.part_set + "`") << ", strategy `"
    << info.strategy << "`, seed " << info.seed
    << ", " << sm["iterations"].get<int>() << " of " << info.iterations << " iterations complete, "
    << sm["attempts"].get<int>() << " attempts";
  if (sm["broken_iterations"].get<int>() > 0) {
    s << " (" << sm["broken_iterations"].get<int>() << " iterations broken: see attempts.jsonl)";
  }
  s << ".\nThe paper's numbers are from Rofalis et al. 2016, section 4 (50 iterations, 350 "
       "attempts). Wall-clock figures are in timing.json.\n\n";

  // Table 1.
  const int correct = sm["matching"]["correct"], total = sm["matching"]["total"];
  s << "## Table 1: matching\n\n"
    << "| | twin | paper |\n|---|---|---|\n"
    << "| correct matches | " << correct << " | " << kPaperMatching.success << " |\n"
    << "| wrong matches | " << total - correct << " | "
    << kPaperMatching.attempts - kPaperMatching.success << " |\n"
    << "| total | " << total << " | " << kPaperMatching.attempts << " |\n"
    << "| rate (%) | " << Pct(sm["matching"]["rate"].get<double>()) << " | 95.43 |\n\n"
    << "Wrong matches by part:\n\n| part | twin | paper |\n|---|---|---|\n";
  for (size_t i = 0; i < parts.size(); ++i) {
    const ojson& p = pp[parts[i]];
    const int wrong = p["matching"]["total"].get<int>() - p["matching"]["correct"].get<int>();
    s << "| " << parts[i] << " | " << wrong << " | "
      << (paper_set ? std::to_string(kPaperParts[i].mismatches) : "-") << " |\n";
  }

  // Table 2.
  const ojson& ov = sm["overall"];
  const ojson& gp = sm["grasp_place"];
  s << "\n## Table 2: overall performance (planner failures left out)\n\n"
    << "| assessed modules | twin success / attempts | twin rate (%) | Wilson 95% (%) | paper "
       "success / attempts | paper rate (%) |\n|---|---|---|---|---|---|\n"
    << "| match, grasp, place | " << ov["success"].get<int>() << " / " << ov["attempts"].get<int>()
    << " | " << Pct(ov["rate"].get<double>()) << " | " << Pct(ov["wilson95"][0].get<double>())
    << "-" << Pct(ov["wilson95"][1].get<double>()) << " | " << kPaperOverall.success << " / "
    << kPaperOverall.attempts << " | 76.26 |\n"
    << "| grasp, place | " << gp["success"].get<int>() << " / " << gp["attempts"].get<int>()
    << " | " << Pct(gp["rate"].get<double>()) << " | " << Pct(gp["wilson95"][0].get<double>())
    << "-" << Pct(gp["wilson95"][1].get<double>()) << " | " << kPaperGraspPlace.success << " / "
    << kPaperGraspPlace.attempts << " | 80.92 |\n\n"
    << "Planner failures: twin " << sm["planner_failures"].get<int>() << " of "
    << sm["attempts"].get<int>() << ", paper " << kPaperPlannerFailures << " of "
    << kPaperMatching.attempts << ".\n\n";
  if (sm.contains("overall_at_end")) {
    const ojson& end = sm["overall_at_end"];
    s << "At the end of each iteration (the twin only; the paper scores each attempt as it ends): "
      << sm["disturbed"].get<int>() << " placed parts were knocked out of their pockets by later "
      << "attempts, so " << end["success"].get<int>() << " / " << end["attempts"].get<int>() << " ("
      << Pct(end["rate"].get<double>()) << " %) are in the box; " << sm["complete_kits"].get<int>()
      << " of " << sm["iterations"].get<int>() << " kits are complete.\n\n";
  }

  // Table 3.
  s << "## Table 3: misplacements by part\n\n"
    << "| part | position (twin) | position (paper) | angle (twin) | angle (paper) |\n"
       "|---|---|---|---|---|\n";
  int pos_total = 0, ang_total = 0;
  for (size_t i = 0; i < parts.size(); ++i) {
    const ojson& f = pp[parts[i]]["failures"];
    pos_total += f["position"].get<int>();
    ang_total += f["angle"].get<int>();
    s << "| " << parts[i] << " | " << f["position"].get<int>() << " | "
      << (paper_set ? std::to_string(kPaperParts[i].position) : "-") << " | "
      << f["angle"].get<int>() << " | " << (paper_set ? std::to_string(kPaperParts[i].angle) : "-")
      << " |\n";
  }
  s << "| total | " << pos_total << " | 41 | " << ang_total << " | 9 |\n\n";
  if (paper_set) s << "The paper's object No.k is the scene's k-th part.\n\n";

  // Failure causes.
  s << "## Failure causes\n\n| cause | attempts | of which physics faults |\n|---|---|---|\n";
  const ojson no_faults = {{"attempts", 0}, {"by_cause", ojson::object()}};
  const ojson& pf = sm.contains("physics_faults") ? sm["physics_faults"] : no_faults;
  const auto faults_of = [&pf](const std::string& cause) {
    return pf["by_cause"].contains(cause) ? pf["by_cause"][cause].get<int>() : 0;
  };
  for (auto it = sm["failures"].begin(); it != sm["failures"].end(); ++it) {
    s << "| " << it.key() << " | " << it.value().get<int>() << " | " << faults_of(it.key())
      << " |\n";
  }
  s << "\nThe scorer checks, in order: broken (the iteration threw), planner (no path), mismatch "
       "(wrong hole), grasp_lost (the part is not in the box), angle (the part would not fit the "
       "pocket at its final yaw even centred), position (it would, but a corner is out), "
       "other.\n\n"
    << "Physics faults: " << pf["attempts"].get<int>() << " of " << sm["attempts"].get<int>()
    << " attempts (" << faults_of("none") << " of them placed) had a part faster or sunk deeper "
       "than physics allows in some step (physics_fault_note in attempts.jsonl); their causes "
       "are the truth at the end, but not a simulation to trust.\n\n";

  // Where they happened: the failed attempts grouped by cause, the task's stage and what the
  // planner met (from each attempt's note).
  std::map<std::tuple<std::string, std::string, std::string>, int> kinds;
  for (const AttemptRecord& a : log.attempts) {
    if (a.cause == FailureCause::kNone) continue;
    const auto [where, pairs] = FailureKind(a.note);
    ++kinds[{ToString(a.cause), where, pairs}];
  }
  if (!kinds.empty()) {
    std::vector<std::pair<int, std::tuple<std::string, std::string, std::string>>> rows;
    for (const auto& [k, n] : kinds) rows.push_back({n, k});
    std::stable_sort(rows.begin(), rows.end(),
                     [](const auto& x, const auto& y) { return x.first > y.first; });
    s << "## Where the failures happened\n\n"
      << "| cause | the task's status at its stage | what the planner met | attempts |\n"
         "|---|---|---|---|\n";
    for (const auto& [n, k] : rows) {
      const auto& [cause, where, pairs] = k;
      const std::string meaning = PairMeaning(pairs);
      s << "| " << cause << " | " << where << " | "
        << (pairs.empty() ? std::string("-") : pairs) << (meaning.empty() ? "" : " (")
        << meaning << (meaning.empty() ? "" : ")") << " | "
        << n << " |\n";
    }
    s << "\n\"placed at done\" is an attempt the task itself counted as placed (its own checks "
         "passed); the scorer's truth says otherwise. Each attempt's whole note is in "
         "attempts.jsonl and attempts.csv.\n\n";
  }

  // Per part.
  s << "## Per part (planner failures left out)\n\n"
    << "| part | attempts | success | rate (%) | Wilson 95% (%) | mean position error (mm) | "
       "mean angle error (deg) |\n|---|---|---|---|---|---|---|\n";
  for (const auto& name : parts) {
    const ojson& p = pp[name];
    const ojson& o = p["overall"];
    s << "| " << name << " | " << o["attempts"].get<int>() << " | " << o["success"].get<int>()
      << " | " << Pct(o["rate"].get<double>()) << " | " << Pct(o["wilson95"][0].get<double>())
      << "-" << Pct(o["wilson95"][1].get<double>()) << " | "
      << Fixed(p["errors"]["position_error_mm"]["mean"].get<double>(), 2) << " | "
      << Fixed(p["errors"]["angle_error_deg"]["mean"].get<double>(), 2) << " |\n";
  }
  const ojson& er = sm["errors"];
  s << "\nTrue slip between the two grasps: mean "
    << Fixed(er["true_slip_mm"]["mean"].get<double>(), 2) << " mm, max "
    << Fixed(er["true_slip_mm"]["max"].get<double>(), 2)
    << " mm; error of the task's measurement of it: mean "
    << Fixed(er["slip_measurement_error_mm"]["mean"].get<double>(), 2) << " mm.\n\n";

  s << "## Plots\n\n"
    << "![success by part](plots/per_part_success.svg)\n\n"
    << "![failure causes](plots/failures.svg)\n\n"
    << "![position error](plots/position_error.svg)\n\n";

  s << "## Pictures\n\n";
  bool any = false;
  for (const auto& r : log.iterations) {
    for (const auto& pic : r.pictures) {
      s << "- iteration " << r.iteration << ": ![" << pic << "](" << pic << ")\n";
      any = true;
    }
  }
  if (!any) s << "No pictures were saved in this run.\n";
  return s.str();
}

ojson TimingJson(const RunLog& log, const TimingInfo& timing) {
  ojson j;
  double wall = 0, sim = 0, attempts_wall = 0;
  std::map<std::string, double> stages;
  for (const auto& r : log.iterations) {
    wall += r.wall_s;
    sim += r.sim_s;
    for (const auto& [k, v] : r.timing_s) stages[k] += v;
  }
  for (const auto& a : log.attempts) attempts_wall += a.wall_s;
  j["jobs"] = timing.jobs;
  if (timing.run_wall_s >= 0) j["run_wall_s"] = timing.run_wall_s;
  j["iterations"] = log.iterations.size();
  j["attempts"] = log.attempts.size();
  j["iterations_wall_s"] = wall;
  j["attempts_wall_s"] = attempts_wall;
  j["sim_s"] = sim;
  j["real_time_factor"] = wall > 0 ? sim / wall : 0.0;
  j["wall_s_per_attempt"] = log.attempts.empty() ? 0.0 : wall / log.attempts.size();
  if (timing.run_wall_s > 0 && !log.attempts.empty()) {
    j["run_wall_s_per_attempt"] = timing.run_wall_s / log.attempts.size();
  }
  ojson st = ojson::object();
  for (const auto& [k, v] : stages) {
    st[k] = {{"wall_s", v}, {"share", wall > 0 ? v / wall : 0.0}};
  }
  j["stages"] = st;
  return j;
}

void WriteResults(const std::filesystem::path& dir, const RunInfo& info, const RunLog& log,
                  const TimingInfo& timing) {
  EnsureDirectory(dir);
  const ojson sm = Summarize(info, log);
  WriteFileAtomic(dir / "summary.json", sm.dump(2) + "\n");
  WriteFileAtomic(dir / "attempts.csv", AttemptsCsv(log));
  WriteFileAtomic(dir / "timing.json", TimingJson(log, timing).dump(2) + "\n");

  EnsureDirectory(dir / "plots");
  std::vector<Bar> bars;
  for (const auto& name : info.part_names) {
    const ojson& o = sm["per_part"][name]["overall"];
    bars.push_back({name, 100.0 * o["rate"].get<double>(), 100.0 * o["wilson95"][0].get<double>(),
                    100.0 * o["wilson95"][1].get<double>()});
  }
  WriteFileAtomic(dir / "plots/per_part_success.svg",
                  BarChartSvg(bars, {"Success by part (Wilson 95%)", "success (%)", 100.0}));
  std::vector<Bar> causes;
  for (auto it = sm["failures"].begin(); it != sm["failures"].end(); ++it) {
    causes.push_back({it.key(), static_cast<double>(it.value().get<int>())});
  }
  WriteFileAtomic(dir / "plots/failures.svg", BarChartSvg(causes, {"Failure causes", "attempts"}));
  std::vector<double> pos_mm;
  for (const auto& a : log.attempts) {
    if (a.position_error_m >= 0 && a.cause != FailureCause::kPlanner &&
        a.cause != FailureCause::kGraspLost && a.cause != FailureCause::kBroken) {
      pos_mm.push_back(a.position_error_m * 1e3);
    }
  }
  WriteFileAtomic(dir / "plots/position_error.svg",
                  HistogramSvg(pos_mm, 0.0, 10.0, 20, {"Position error in the pocket", "attempts"},
                               "centroid distance from the pocket's (mm)", "mm"));
  WriteFileAtomic(dir / "report.md", ReportMarkdown(info, log, sm));
}

}  // namespace kittwin::bench

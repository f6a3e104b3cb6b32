// The real cell's published figures (Rofalis et al. 2016, section 4, Tables 1-3: 50 iterations x
// the seven parts No.1-No.7), the one place report.md and `kittwin compare` read them from. They
// apply only to a run on the paper's own part set (IsPaperPartSet).
#pragma once

#include <string>
#include <vector>

namespace kittwin::bench {

struct PaperCount {
  int success, attempts;
};
inline constexpr PaperCount kPaperMatching{334, 350};
inline constexpr PaperCount kPaperOverall{212, 278};     // planner failures left out
inline constexpr PaperCount kPaperGraspPlace{212, 262};  // correct matches only
inline constexpr int kPaperPlannerFailures = 72;          // of 350 (MoveIt did not converge)

/// Per part, in the order No.1 ... No.7: wrong matches (Table 1), angle and position failures
/// (Table 3).
struct PaperPart {
  int mismatches, angle, position;
};
inline constexpr PaperPart kPaperParts[7] = {{1, 0, 5}, {9, 0, 8}, {0, 0, 0}, {0, 2, 5},
                                             {5, 0, 4}, {0, 2, 6}, {1, 5, 13}};

/// The paper's failures of one cause ("mismatch", "planner", "angle", "position"), -1 when it
/// gives none.
inline int PaperFailures(const std::string& cause) {
  if (cause == "planner") return kPaperPlannerFailures;
  int PaperPart::*column = cause == "mismatch" ? &PaperPart::mismatches
                           : cause == "angle"  ? &PaperPart::angle
                           : cause == "position" ? &PaperPart::position
                                                 : nullptr;
  if (!column) return -1;
  int n = 0;
  for (const PaperPart& p : kPaperParts) n += p.*column;
  return n;
}

/// True when the names are the paper's parts, No.1 to No.7 in order.
inline bool IsPaperPartSet(const std::vector<std::string>& names) {
  if (names.size() != 7) return false;
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] != "No." + std::to_string(i + 1)) return false;
  return true;
}

}  // namespace kittwin::bench

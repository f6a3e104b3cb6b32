// Optimal one-to-one assignment (Hungarian method, O(n^2 m) with potentials) for a rectangular
// cost matrix. Entries >= kForbidden are never chosen: such rows stay unassigned.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace kittwin::vision {

inline constexpr double kForbidden = 1e9;

/// For each row of `cost`, the assigned column or -1. Minimises the total cost over all
/// assignments of min(rows, cols) pairs, then drops pairs whose cost is forbidden.
std::vector<int> SolveAssignment(const Eigen::MatrixXd& cost);

}  // namespace kittwin::vision

#pragma once
/// \file Assignment.hpp
/// Deterministic optimal one-to-one assignment (Hungarian algorithm).

#include <Eigen/Dense>
#include <vector>

namespace rotorsweep {

/// For a square weight matrix W (n x n), the permutation p (row i -> column p[i]) maximising
/// sum_i W(i, p[i]). O(n^3) Hungarian algorithm with potentials; the result depends only on W
/// (ties are broken by the lowest index, deterministically).
std::vector<int> max_weight_assignment(const Eigen::MatrixXd& W);

}  // namespace rotorsweep

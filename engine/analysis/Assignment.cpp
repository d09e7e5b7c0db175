#include "engine/analysis/Assignment.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace rotorsweep {

std::vector<int> max_weight_assignment(const Eigen::MatrixXd& W) {
  if (W.rows() != W.cols()) throw std::invalid_argument("max_weight_assignment: W not square");
  const int n = static_cast<int>(W.rows());
  if (n == 0) return {};
  if (!W.allFinite()) throw std::invalid_argument("max_weight_assignment: W not finite");
  const double inf = std::numeric_limits<double>::infinity();
  // Minimise cost = -W; 1-based arrays with a virtual column 0 (classic potentials form).
  std::vector<double> u(n + 1, 0.0), v(n + 1, 0.0), minv(n + 1);
  std::vector<int> p(n + 1, 0), way(n + 1, 0);
  std::vector<char> used(n + 1);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::fill(minv.begin(), minv.end(), inf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double cur = -W(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> row_to_col(n, -1);
  for (int j = 1; j <= n; ++j) row_to_col[p[j] - 1] = j - 1;
  return row_to_col;
}

}  // namespace rotorsweep

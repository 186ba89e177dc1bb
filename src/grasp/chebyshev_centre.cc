#include <cmath>
#include <limits>
#include <vector>

#include <ClpSimplex.hpp>

#include "grasp/internal_chebyshev_centre.h"

namespace graspsim::grasp::internal {

ChebyshevCentre CalcChebyshevCentre(const std::vector<HalfSpace3>& half_spaces, double bound) {
  // Variables z = (x, r), all free; rows (n, 1)·z ≤ −offset, and (±e_k, 1)·z ≤ bound so that
  // the ball also stays in the box (which keeps the problem bounded); maximise r. The box rows
  // come first: each row is one column entry per variable, stored column by column for Clp.
  const int rows = static_cast<int>(half_spaces.size()) + 6;
  auto coefficient = [&](int row, int column) {
    if (column == 3) return 1.0;
    if (row < 6) return row / 2 == column ? (row % 2 == 0 ? 1.0 : -1.0) : 0.0;
    return half_spaces[row - 6].normal[column];
  };
  std::vector<CoinBigIndex> start{0};
  std::vector<int> index;
  std::vector<double> value;
  for (int column = 0; column < 4; ++column) {
    for (int row = 0; row < rows; ++row)
      if (const double a = coefficient(row, column); a != 0) {
        index.push_back(row);
        value.push_back(a);
      }
    start.push_back(static_cast<CoinBigIndex>(index.size()));
  }
  std::vector<double> row_hi(rows, bound), row_lo(rows, -COIN_DBL_MAX);
  for (size_t i = 0; i < half_spaces.size(); ++i) row_hi[6 + i] = -half_spaces[i].offset;
  const std::vector<double> col_lo(4, -COIN_DBL_MAX), col_hi(4, COIN_DBL_MAX);
  const double cost[4] = {0, 0, 0, -1};

  ClpSimplex model;
  model.setLogLevel(0);
  model.loadProblem(4, rows, start.data(), index.data(), value.data(), col_lo.data(), col_hi.data(),
                    cost, row_lo.data(), row_hi.data());
  model.setPrimalTolerance(1e-10);
  model.setDualTolerance(1e-10);
  model.dual();
  if (model.status() != 0)  // bounded and always feasible (r free): solver trouble only
    return {Eigen::Vector3d::Zero(), -std::numeric_limits<double>::infinity()};
  const Eigen::Vector3d x(model.getColSolution()[0], model.getColSolution()[1],
                          model.getColSolution()[2]);
  // Report the depth the point really has, not the solver's r within its tolerance.
  double radius = bound - x.cwiseAbs().maxCoeff();
  for (const HalfSpace3& h : half_spaces) radius = std::min(radius, -h.offset - h.normal.dot(x));
  return {x, radius};
}

}  // namespace graspsim::grasp::internal

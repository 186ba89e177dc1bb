#include <array>
#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "grasp/internal_chebyshev_centre.h"

namespace graspsim::grasp::internal {
namespace {

// The rows of the dual are four, so a dense tableau of 4 rows by (constraints + 4) columns
// stays small however many facets the slice has; Bland's rule (smallest index enters and
// leaves) cannot cycle on the degenerate vertices a polytope's many facets produce.
constexpr int kRows = 4;
constexpr double kPivotTolerance = 1e-12;

class DualTableau {
 public:
  /// min costᵀy s.t. Gy = rhs (4 rows), y ≥ 0, with four artificial columns appended.
  DualTableau(const Eigen::MatrixXd& G, const Eigen::Vector4d& rhs)
      : columns_(static_cast<int>(G.cols())), table_(kRows, G.cols() + kRows + 1) {
    table_.setZero();
    for (int k = 0; k < kRows; ++k) {
      // Rows with a negative right-hand side are negated so that the artificials start feasible.
      const double sign = rhs[k] < 0 ? -1.0 : 1.0;
      table_.row(k).head(columns_) = sign * G.row(k);
      table_(k, columns_ + k) = 1;
      table_(k, table_.cols() - 1) = sign * rhs[k];
      basis_[k] = columns_ + k;
    }
  }

  /// Runs the simplex on `cost` (size columns + 4); columns at or past `allowed` never enter.
  void Minimise(const Eigen::VectorXd& cost, int allowed) {
    for (int iteration = 0; iteration < 100000; ++iteration) {
      int entering = -1;
      for (int j = 0; j < allowed && entering < 0; ++j) {
        double reduced = cost[j];
        for (int k = 0; k < kRows; ++k) reduced -= cost[basis_[k]] * table_(k, j);
        if (reduced < -kPivotTolerance) entering = j;
      }
      if (entering < 0) return;
      int leaving = -1;
      double best = std::numeric_limits<double>::infinity();
      for (int k = 0; k < kRows; ++k) {
        if (table_(k, entering) <= kPivotTolerance) continue;
        const double ratio = table_(k, table_.cols() - 1) / table_(k, entering);
        if (ratio < best - 1e-15 ||
            (ratio <= best + 1e-15 && leaving >= 0 && basis_[k] < basis_[leaving])) {
          best = ratio;
          leaving = k;
        }
      }
      if (leaving < 0) return;  // unbounded below: cannot happen for a bounded primal
      Pivot(leaving, entering);
    }
  }

  /// After phase 1: replaces artificials still basic (at level 0) by real columns.
  void DriveOutArtificials() {
    for (int k = 0; k < kRows; ++k) {
      if (basis_[k] < columns_) continue;
      for (int j = 0; j < columns_; ++j)
        if (std::abs(table_(k, j)) > 1e-9) {
          Pivot(k, j);
          break;
        }
    }
  }

  const std::array<int, kRows>& basis() const { return basis_; }

 private:
  void Pivot(int row, int column) {
    table_.row(row) /= table_(row, column);
    for (int k = 0; k < kRows; ++k)
      if (k != row && table_(k, column) != 0) table_.row(k) -= table_(k, column) * table_.row(row);
    basis_[row] = column;
  }

  int columns_;
  Eigen::MatrixXd table_;
  std::array<int, kRows> basis_{};
};

}  // namespace

ChebyshevCentre CalcChebyshevCentre(const std::vector<HalfSpace3>& half_spaces, double bound) {
  // Primal: max r over z = (x, r) with rows (n, 1)·z ≤ −offset, and (±e_k, 1)·z ≤ bound so that
  // the ball also stays in the box. Dual: min bᵀy s.t. Aᵀy = (0, 0, 0, 1), y ≥ 0.
  const int m = static_cast<int>(half_spaces.size()) + 6;
  Eigen::MatrixXd A(m, 4);
  Eigen::VectorXd b(m);
  for (int i = 0; i < static_cast<int>(half_spaces.size()); ++i) {
    A.row(i) << half_spaces[i].normal.transpose(), 1;
    b[i] = -half_spaces[i].offset;
  }
  for (int k = 0; k < 3; ++k)
    for (int s = 0; s < 2; ++s) {
      const int row = static_cast<int>(half_spaces.size()) + 2 * k + s;
      A.row(row).setZero();
      A(row, k) = s == 0 ? 1 : -1;
      A(row, 3) = 1;
      b[row] = bound;
    }
  DualTableau tableau(A.transpose(), Eigen::Vector4d(0, 0, 0, 1));
  Eigen::VectorXd cost = Eigen::VectorXd::Zero(m + kRows);
  cost.tail(kRows).setOnes();
  tableau.Minimise(cost, m);
  tableau.DriveOutArtificials();
  cost.setZero();
  cost.head(m) = b;
  tableau.Minimise(cost, m);

  // The optimal primal point makes the dual's basic constraints active: A_B z = b_B.
  Eigen::Matrix4d A_B;
  Eigen::Vector4d b_B;
  for (int k = 0; k < kRows; ++k) {
    const int row = tableau.basis()[k];
    if (row >= m) return {Eigen::Vector3d::Zero(), -std::numeric_limits<double>::infinity()};
    A_B.row(k) = A.row(row);
    b_B[k] = b[row];
  }
  const Eigen::Vector4d z = A_B.fullPivLu().solve(b_B);
  // Rounding in the tableau: report the depth the point really has.
  double radius = std::numeric_limits<double>::infinity();
  for (int i = 0; i < m; ++i) radius = std::min(radius, b[i] - A.row(i).head<3>().dot(z.head<3>()));
  return {z.head<3>(), radius};
}

}  // namespace graspsim::grasp::internal

#include "graspsim/grasp/manipulability.h"

#include <string>

#include <Eigen/SVD>

#include "graspsim/common/error.h"

namespace graspsim::grasp {
namespace {

int Rank(const Eigen::VectorXd& sigma, double relative_tolerance) {
  if (sigma.size() == 0 || sigma(0) <= 0) return 0;
  int rank = 0;
  for (int i = 0; i < sigma.size(); ++i) rank += sigma(i) > relative_tolerance * sigma(0);
  return rank;
}

}  // namespace

Manipulability CalcManipulability(const Eigen::MatrixXd& G, const Eigen::MatrixXd& J_h,
                                  double relative_tolerance) {
  if (G.rows() != 6 || G.cols() != J_h.rows())
    throw InputError("grasp map " + std::to_string(G.rows()) + "×" + std::to_string(G.cols()) +
                     " does not fit hand Jacobian " + std::to_string(J_h.rows()) + "×" +
                     std::to_string(J_h.cols()));
  Manipulability out;
  const int m = static_cast<int>(J_h.rows()), n = static_cast<int>(J_h.cols());
  out.singular_values = Eigen::VectorXd::Zero(6);
  if (m == 0 || n == 0) return out;

  // Range of Gᵀ in contact-velocity space, and (Gᵀ)⁺.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd_Gt(G.transpose(),
                                                 Eigen::ComputeFullU | Eigen::ComputeFullV);
  out.grasp_map_rank = Rank(svd_Gt.singularValues(), relative_tolerance);
  const Eigen::MatrixXd U_r = svd_Gt.matrixU().leftCols(out.grasp_map_rank);
  Eigen::MatrixXd Gt_pinv = Eigen::MatrixXd::Zero(6, m);
  for (int i = 0; i < out.grasp_map_rank; ++i)
    Gt_pinv += svd_Gt.matrixV().col(i) * U_r.col(i).transpose() / svd_Gt.singularValues()(i);

  const Eigen::JacobiSVD<Eigen::MatrixXd> svd_J(J_h);
  out.hand_jacobian_rank = Rank(svd_J.singularValues(), relative_tolerance);
  out.fully_actuated = out.hand_jacobian_rank == m;

  // Q = null((I − U_r U_rᵀ) J_h): DOF rates whose contact velocities a rigid object motion can
  // follow (joint motions that leave the contacts still are in it too and move nothing).
  const Eigen::MatrixXd off_range = (Eigen::MatrixXd::Identity(m, m) - U_r * U_r.transpose()) * J_h;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd_off(off_range, Eigen::ComputeFullV);
  // Absolute tolerance against J_h's scale: off_range may be exactly zero.
  const double scale = svd_J.singularValues().size() ? svd_J.singularValues()(0) : 0;
  int off_rank = 0;
  for (int i = 0; i < svd_off.singularValues().size(); ++i)
    off_rank += svd_off.singularValues()(i) > relative_tolerance * scale;
  out.compatible_dimension = n - off_rank;
  if (out.compatible_dimension == 0 || scale == 0 || out.grasp_map_rank == 0) return out;
  const Eigen::MatrixXd Q = svd_off.matrixV().rightCols(out.compatible_dimension);

  const Eigen::MatrixXd A = Gt_pinv * J_h * Q;  // 6 × dim Q
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd_A(A);
  const Eigen::VectorXd sigma = svd_A.singularValues();
  out.singular_values.head(sigma.size()) = sigma;
  // Rank against the largest the map could be (|J_h| · |(Gᵀ)⁺|), so that a map that is zero up
  // to rounding counts as zero.
  const double bound = scale / svd_Gt.singularValues()(out.grasp_map_rank - 1);
  for (int i = 0; i < sigma.size(); ++i)
    out.controllable_directions += sigma(i) > relative_tolerance * bound;
  if (out.grasp_map_rank == 6 && out.controllable_directions == 6)
    out.index = out.singular_values.prod();
  return out;
}

}  // namespace graspsim::grasp

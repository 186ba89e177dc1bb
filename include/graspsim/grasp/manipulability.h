// Grasp manipulability: how fast the hand can move the object it holds. The definition follows
// Bicchi & Prattichizzo, "Manipulability of cooperating robots with unactuated joints and
// closed-chain mechanisms", IEEE Trans. Robotics and Automation 16(4), 2000, and Yoshikawa,
// "Manipulability of robotic mechanisms", IJRR 4(2), 1985:
//
// with rigid (sticking) point contacts, DOF rates q̇ and the object twist ν = [v; ω] (velocity of
// the centre of mass, angular velocity; world frame) must satisfy J_h q̇ = Gᵀ ν. The compatible
// DOF rates form the subspace Q = {q̇ : J_h q̇ ∈ range Gᵀ}; on Q the object twist is
// ν = (Gᵀ)⁺ J_h q̇. The manipulability ellipsoid is the image of the unit ball of Q under that
// map, and the index is its volume measure: the product of the map's 6 singular values
// (Yoshikawa's sqrt(det(A Aᵀ))). For a fully actuated grasp (J_h of full row rank) this is
// 1 / sqrt(det(G (J_h J_hᵀ)⁻¹ Gᵀ)), the textbook form.
//
// The index is 0 when the hand cannot move the object in all 6 directions (underactuated or
// singular: fewer than 6 nonzero singular values) and when the contacts do not determine the
// object's motion (grasp map of rank < 6, e.g. two point contacts leave a spin about their line).
// Units mix m/s and rad/s like the twist and the DOF rates do; compare indices of one hand only.
#pragma once

#include <Eigen/Core>

namespace graspsim::grasp {

struct Manipulability {
  int grasp_map_rank = 0;           ///< rank of G (6 when the contacts fix the object)
  int hand_jacobian_rank = 0;       ///< rank of J_h; = 3k when fully actuated
  int compatible_dimension = 0;     ///< dim Q: DOF-rate directions that keep the contacts
  int controllable_directions = 0;  ///< object-twist directions the hand can produce
  Eigen::VectorXd singular_values;  ///< of the map Q → ν, descending (controllable ones nonzero)
  double index = 0;                 ///< product of the 6 singular values, 0 as above
  bool fully_actuated = false;      ///< J_h has full row rank: any contact velocities
};

/// The manipulability of a grasp from its grasp map G (6 × 3k) and hand Jacobian J_h (3k × n).
/// Ranks count singular values above `relative_tolerance` × the largest. Throws InputError for
/// mismatched sizes.
Manipulability CalcManipulability(const Eigen::MatrixXd& G, const Eigen::MatrixXd& J_h,
                                  double relative_tolerance = 1e-9);

}  // namespace graspsim::grasp

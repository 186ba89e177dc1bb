// The soft-finger torsional friction limit of reference §5.6 (Ciocarlie et al.): the local
// shape of both touching surfaces (a paraboloid fitted to each mesh near the contact), their
// relative radii (Johnson's formulas), the contact ellipse of a "mattress" of elastic material
// pressed by the normal force, and the torque that friction can give over that ellipse. All SI:
// metres, pascals, newtons.
#pragma once

#include <optional>

#include "graspsim/geometry/triangle_mesh.h"
#include "graspsim/math/rigid_transform.h"

namespace graspsim::grasp {

/// GraspIt!'s defaults (§5.6): in statics the ellipse is computed for a 5 N push, on a layer of
/// elastic material 3 mm thick; 1.5e6 Pa is the Young's modulus of its rubber fingertips
/// (`<youngs>` in the shipped models), used here when neither body gives one.
struct SoftFingerOptions {
  double normal_force = 5;        ///< N
  double layer_thickness = 3e-3;  ///< m
  double youngs_modulus = 1.5e6;  ///< Pa, when neither body has `<youngs>`
  /// Radius of the surface patch each paraboloid is fitted to; ≤ 0: NeighbourhoodRadius(E).
  double neighbourhood_radius = 0;  ///< m
  /// A relative radius used when both surfaces are flat in a direction (the formulas would give
  /// an infinite radius): GraspIt!'s 20 mm.
  double flat_radius = 20e-3;  ///< m
};

/// GraspIt!'s patch radius 0.4 · E^−0.333 m (3.5 mm for E = 1.5e6 Pa): softer material
/// deforms over a wider patch.
double NeighbourhoodRadius(double youngs_modulus);

/// Principal curvatures of a surface at a point, positive where it bulges towards the other body
/// (a convex body), 0 for a plane.
struct SurfaceCurvature {
  double k_max = 0;  ///< 1/m
  double k_min = 0;  ///< 1/m
  /// Unit tangent, world frame: the direction of k_max (k_min is along nhat × it).
  math::Vector3 direction_W = math::Vector3::UnitX();
  int points = 0;  ///< how many surface points the fit used
};

/// Fits z = c + g·(x, y) + ½ (x, y) H (x, y)ᵀ, in a frame with z along the normal into the body,
/// to the vertices within `radius` of p_W of the triangles facing the contact (outward normal
/// within 60° of −nhat), and returns the eigenvalues of H. When fewer than six such vertices
/// (or no well-posed fit) there, points spread over those triangles' surface are used instead
/// — a coarse mesh is flat between its vertices. The mesh is in its body frame B, at X_WB.
SurfaceCurvature FitSurfaceCurvature(const geometry::TriangleMesh& mesh_B,
                                     const math::RigidTransform& X_WB, const math::Vector3& p_W,
                                     const math::Vector3& nhat_W, double radius);

/// The relative radii R', R'' of two touching surfaces (Johnson, Contact Mechanics §4.1): the
/// gap between them is x²/(2R') + y²/(2R''). A direction in which the sum of curvatures is not
/// positive (both flat, or conforming) gets `flat_radius`.
struct RelativeRadii {
  double r1 = 0;  ///< m
  double r2 = 0;  ///< m
};
RelativeRadii CalcRelativeRadii(const SurfaceCurvature& a, const SurfaceCurvature& b,
                                double flat_radius);

/// The mattress model: a layer of thickness h and modulus E, springs in parallel, pressed by N.
/// Depth δ = sqrt(N h / (E π sqrt(R' R''))) (from N = E/h ∫ local depth over the ellipse),
/// semi-axes a = sqrt(2 δ R'), b = sqrt(2 δ R'').
struct MattressContact {
  double depth = 0;  ///< δ, m
  double a = 0;      ///< m
  double b = 0;      ///< m
};
MattressContact CalcMattressContact(const RelativeRadii& radii, double youngs_modulus,
                                    double normal_force, double layer_thickness);

/// The largest torsional friction torque per unit normal force, µ · 8 sqrt(ab) / 15 (m): the
/// torque of Coulomb friction over the ellipse under the mattress's paraboloidal pressure.
double CalcTorsionLimit(double mu, const MattressContact& contact);

/// One contact from the object's side (point p_object_W on the object, normal into it; the
/// matching point on the finger) against a finger's mesh, all of §5.6 in one call. E is the
/// larger of the two bodies' moduli (§5.6's max(E1, E2)), none → options.youngs_modulus; it also
/// sets the patch radius unless the options fix it. Throws InputError for a missing mesh or a
/// non-positive option.
struct SoftFingerSurface {
  const geometry::TriangleMesh* mesh = nullptr;  ///< body frame
  math::RigidTransform X_WB = math::RigidTransform::Identity();
  std::optional<double> youngs_modulus;  ///< Pa
};
double CalcSoftFingerTorsion(const math::Vector3& p_object_W, const math::Vector3& p_finger_W,
                             const math::Vector3& nhat_object_W, double mu,
                             const SoftFingerSurface& object, const SoftFingerSurface& finger,
                             const SoftFingerOptions& options);

}  // namespace graspsim::grasp

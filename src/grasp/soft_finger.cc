#include "graspsim/grasp/soft_finger.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include "graspsim/common/error.h"
#include "graspsim/grasp/contact_wrenches.h"

namespace graspsim::grasp {
namespace {

// A triangle takes part in the fit if it faces the contact within 60°: the far side of a thin
// part, or the other face at a sharp edge, is not the surface that touches.
constexpr double kFacingCosine = 0.5;
// A relative curvature below this (1/m, a radius of 1000 km) is flat: rounding in a plane's fit.
constexpr double kFlatCurvature = 1e-6;
// The disc of the fallback is sampled on a grid of this many points across.
constexpr int kSampleGrid = 11;

/// Fits the quadric to local points (x, y, z) scaled by `radius`; false if ill-posed.
bool FitQuadric(const std::vector<Eigen::Vector3d>& local, double radius, Eigen::Matrix2d* H) {
  if (local.size() < 6) return false;
  Eigen::MatrixXd design(local.size(), 6);
  Eigen::VectorXd heights(local.size());
  for (std::size_t i = 0; i < local.size(); ++i) {
    // In units of the patch radius the columns are all of order 1: a well-conditioned fit.
    const Eigen::Vector3d q = local[i] / radius;
    design.row(i) << 1, q.x(), q.y(), q.x() * q.x() / 2, q.x() * q.y(), q.y() * q.y() / 2;
    heights[i] = q.z();
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
  qr.setThreshold(1e-8);
  if (qr.rank() < 6) return false;
  const Eigen::VectorXd c = qr.solve(heights);
  *H << c[3], c[4], c[4], c[5];
  *H /= radius;
  return true;
}

/// A triangle of the mesh, world frame, with its unit outward normal.
struct FacingTriangle {
  math::Vector3 a, b, c, normal;
};

/// Where the line q + s n meets the nearest of the triangles within |s| ≤ limit: that s.
std::optional<double> NearestHeight(const std::vector<FacingTriangle>& triangles,
                                    const math::Vector3& q, const math::Vector3& n, double limit) {
  std::optional<double> nearest;
  for (const FacingTriangle& f : triangles) {
    const double along = f.normal.dot(n);
    if (std::abs(along) < 1e-12) continue;
    const double s = f.normal.dot(f.a - q) / along;
    if (std::abs(s) > limit || (nearest && std::abs(s) >= std::abs(*nearest))) continue;
    const math::Vector3 x = q + s * n;
    // Inside: on the inner side of each edge, seen along the triangle's normal.
    if ((f.b - f.a).cross(x - f.a).dot(f.normal) >= 0 &&
        (f.c - f.b).cross(x - f.b).dot(f.normal) >= 0 &&
        (f.a - f.c).cross(x - f.c).dot(f.normal) >= 0)
      nearest = s;
  }
  return nearest;
}

}  // namespace

double NeighbourhoodRadius(double youngs_modulus) {
  if (!(youngs_modulus > 0) || !std::isfinite(youngs_modulus))
    throw InputError("a Young's modulus must be positive and finite");
  return 0.4 * std::pow(youngs_modulus, -0.333);
}

SurfaceCurvature FitSurfaceCurvature(const geometry::TriangleMesh& mesh_B,
                                     const math::RigidTransform& X_WB, const math::Vector3& p_W,
                                     const math::Vector3& nhat_W, double radius) {
  if (!(radius > 0)) throw InputError("the surface patch radius must be positive");
  const math::Matrix3 R_WC = CalcContactAxes(nhat_W.normalized());
  const math::Vector3 t1 = R_WC.col(0), t2 = R_WC.col(1), n = R_WC.col(2);
  auto local_of = [&](const math::Vector3& q_W) {
    const math::Vector3 d = q_W - p_W;
    return Eigen::Vector3d(d.dot(t1), d.dot(t2), d.dot(n));
  };

  // Triangles facing the contact and reaching into the patch (by their bounding sphere).
  std::vector<FacingTriangle> facing;
  std::set<int> vertex_ids;
  for (const auto& tri : mesh_B.triangles) {
    const math::Vector3 a = X_WB * mesh_B.vertices[tri[0]];
    const math::Vector3 b = X_WB * mesh_B.vertices[tri[1]];
    const math::Vector3 c = X_WB * mesh_B.vertices[tri[2]];
    const math::Vector3 outward = (b - a).cross(c - a);
    if (!(outward.norm() > 0) || outward.normalized().dot(-n) <= kFacingCosine) continue;
    const math::Vector3 centre = (a + b + c) / 3;
    const double reach = std::max({(a - centre).norm(), (b - centre).norm(), (c - centre).norm()});
    if ((centre - p_W).norm() > radius + reach) continue;
    facing.push_back({a, b, c, outward.normalized()});
    for (int k = 0; k < 3; ++k)
      if ((X_WB * mesh_B.vertices[tri[k]] - p_W).norm() <= radius) vertex_ids.insert(tri[k]);
  }

  SurfaceCurvature curvature;
  std::vector<Eigen::Vector3d> local;
  for (int id : vertex_ids) local.push_back(local_of(X_WB * mesh_B.vertices[id]));
  Eigen::Matrix2d H;
  bool fitted = FitQuadric(local, radius, &H);
  if (!fitted) {
    // Few vertices near the contact: the mesh is flat between them, so sample its surface on a
    // grid over the patch, each grid line along n meeting the nearest facing triangle.
    local.clear();
    for (int i = 0; i < kSampleGrid; ++i)
      for (int j = 0; j < kSampleGrid; ++j) {
        const double x = radius * (2.0 * i / (kSampleGrid - 1) - 1);
        const double y = radius * (2.0 * j / (kSampleGrid - 1) - 1);
        if (x * x + y * y > radius * radius) continue;
        const math::Vector3 q = p_W + x * t1 + y * t2;
        if (const std::optional<double> height = NearestHeight(facing, q, n, radius))
          local.emplace_back(x, y, *height);
      }
    fitted = FitQuadric(local, radius, &H);
  }
  curvature.points = static_cast<int>(local.size());
  if (!fitted) return curvature;  // nothing to fit: treated as flat
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(H);
  curvature.k_min = eigen.eigenvalues()[0];
  curvature.k_max = eigen.eigenvalues()[1];
  const Eigen::Vector2d d = eigen.eigenvectors().col(1);
  curvature.direction_W = (d.x() * t1 + d.y() * t2).normalized();
  return curvature;
}

RelativeRadii CalcRelativeRadii(const SurfaceCurvature& a, const SurfaceCurvature& b,
                                double flat_radius) {
  if (!(flat_radius > 0)) throw InputError("the flat-contact radius must be positive");
  // Johnson: A + B = ½ Σ curvatures, B − A = ½ sqrt(da² + db² + 2 da db cos 2α), with α the
  // angle between the two surfaces' principal directions and d the curvature differences.
  const double sum = a.k_max + a.k_min + b.k_max + b.k_min;
  const double da = a.k_max - a.k_min, db = b.k_max - b.k_min;
  const double cos_alpha = std::clamp(a.direction_W.dot(b.direction_W), -1.0, 1.0);
  const double cos_2alpha = 2 * cos_alpha * cos_alpha - 1;
  const double spread = std::sqrt(std::max(0.0, da * da + db * db + 2 * da * db * cos_2alpha));
  const double A = (sum - spread) / 4, B = (sum + spread) / 4;
  auto radius_of = [&](double half_curvature) {
    return 2 * half_curvature > kFlatCurvature ? 1 / (2 * half_curvature) : flat_radius;
  };
  return {radius_of(A), radius_of(B)};
}

MattressContact CalcMattressContact(const RelativeRadii& radii, double youngs_modulus,
                                    double normal_force, double layer_thickness) {
  if (!(radii.r1 > 0) || !(radii.r2 > 0)) throw InputError("relative radii must be positive");
  if (!(youngs_modulus > 0)) throw InputError("a Young's modulus must be positive");
  if (!(normal_force > 0)) throw InputError("the soft-finger normal force must be positive");
  if (!(layer_thickness > 0)) throw InputError("the elastic layer thickness must be positive");
  MattressContact contact;
  contact.depth = std::sqrt(normal_force * layer_thickness /
                            (youngs_modulus * M_PI * std::sqrt(radii.r1 * radii.r2)));
  contact.a = std::sqrt(2 * contact.depth * radii.r1);
  contact.b = std::sqrt(2 * contact.depth * radii.r2);
  return contact;
}

double CalcTorsionLimit(double mu, const MattressContact& contact) {
  return mu * 8 * std::sqrt(contact.a * contact.b) / 15;
}

double CalcSoftFingerTorsion(const math::Vector3& p_object_W, const math::Vector3& p_finger_W,
                             const math::Vector3& nhat_object_W, double mu,
                             const SoftFingerSurface& object, const SoftFingerSurface& finger,
                             const SoftFingerOptions& options) {
  if (!object.mesh || !finger.mesh) throw InputError("a soft-finger contact needs both meshes");
  if (mu == 0) return 0;
  double E = options.youngs_modulus;
  if (object.youngs_modulus || finger.youngs_modulus)
    E = std::max(object.youngs_modulus.value_or(0), finger.youngs_modulus.value_or(0));
  const double radius =
      options.neighbourhood_radius > 0 ? options.neighbourhood_radius : NeighbourhoodRadius(E);
  const SurfaceCurvature on_object =
      FitSurfaceCurvature(*object.mesh, object.X_WB, p_object_W, nhat_object_W, radius);
  const SurfaceCurvature on_finger =
      FitSurfaceCurvature(*finger.mesh, finger.X_WB, p_finger_W, -nhat_object_W, radius);
  const RelativeRadii radii = CalcRelativeRadii(on_object, on_finger, options.flat_radius);
  return CalcTorsionLimit(
      mu, CalcMattressContact(radii, E, options.normal_force, options.layer_thickness));
}

}  // namespace graspsim::grasp

// Grasps whose quality follows from geometry worked out by hand, and a brute-force inradius,
// shared by the tests of the hull path and of the support search.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/LU>

#include "graspsim/grasp/contact_wrenches.h"

namespace graspsim::testing {

using grasp::GraspContact;
using grasp::GraspContacts;
using grasp::Wrench;
using math::Vector3;

/// A cube of half-size 1 centred at the origin, two frictionless contacts on each face placed
/// ±s off the face centre, cyclically: the face at σ e_i holds contacts at σ e_i ± s e_(i+1).
inline GraspContacts OffCentreCubeGrasp(double s) {
  GraspContacts grasp;
  grasp.max_radius = std::sqrt(3.0);  // the cube's corners
  for (int i = 0; i < 3; ++i)
    for (double sigma : {1.0, -1.0})
      for (double tau : {s, -s}) {
        GraspContact contact;
        contact.p_F = sigma * Vector3::Unit(i) + tau * Vector3::Unit((i + 1) % 3);
        contact.nhat_F = -sigma * Vector3::Unit(i);
        grasp.contacts.push_back(contact);
      }
  return grasp;
}

/// Three contacts 120° apart on the equator of the unit sphere, normals to the centre.
inline GraspContacts ThreeFingerSphereGrasp(double mu) {
  GraspContacts grasp;
  for (int j = 0; j < 3; ++j) {
    const double phi = 2 * M_PI * j / 3;
    GraspContact contact;
    contact.p_F = Vector3(std::cos(phi), std::sin(phi), 0);
    contact.nhat_F = -contact.p_F;
    contact.mu = mu;
    grasp.contacts.push_back(contact);
  }
  return grasp;
}

/// Six contacts at the face centres of a cube of half-size 1, normals to the centre, friction µ:
/// force closure for µ > 0.
inline GraspContacts CubeFaceCentreGrasp(double mu) {
  GraspContacts grasp;
  grasp.max_radius = std::sqrt(3.0);
  for (int i = 0; i < 3; ++i)
    for (double s : {1.0, -1.0}) {
      GraspContact contact;
      contact.p_F = s * math::Vector3::Unit(i);
      contact.nhat_F = -s * math::Vector3::Unit(i);
      contact.mu = mu;
      grasp.contacts.push_back(contact);
    }
  return grasp;
}

/// Twelve frictionless contacts around the unit circle in z = 0 with in-plane normals tilted by
/// 0.3 rad: forces in the plane and torques about z only, a 3-D wrench set.
inline GraspContacts CoplanarCircleGrasp() {
  GraspContacts grasp;
  for (int j = 0; j < 12; ++j) {
    const double phi = 2 * M_PI * j / 12;
    GraspContact contact;
    contact.p_F = math::Vector3(std::cos(phi), std::sin(phi), 0);
    contact.nhat_F = -math::Vector3(std::cos(phi + 0.3), std::sin(phi + 0.3), 0);
    grasp.contacts.push_back(contact);
  }
  return grasp;
}

/// Ten contacts at random points of the plane z = −1, every normal +z, friction µ: the forces
/// all have f_z = 1, so the origin is outside whatever µ.
inline GraspContacts ParallelNormalsGrasp(std::mt19937& random, double mu) {
  std::uniform_real_distribution<double> coordinate(-1, 1);
  GraspContacts grasp;
  for (int j = 0; j < 10; ++j) {
    GraspContact contact;
    contact.p_F = Vector3(coordinate(random), coordinate(random), -1);
    contact.nhat_F = Vector3::UnitZ();
    contact.mu = mu;
    grasp.contacts.push_back(contact);
  }
  return grasp;
}

/// The same frictional contact (on the unit sphere's pole, µ = 0.5) eight times.
inline GraspContacts RepeatedContactGrasp() {
  GraspContacts grasp;
  GraspContact contact;
  contact.p_F = Vector3(0, 0, 1);
  contact.nhat_F = -Vector3::UnitZ();
  contact.mu = 0.5;
  grasp.contacts.assign(8, contact);
  return grasp;
}

/// The inradius of the hull of `points` (which must hold the origin inside) without qhull: every
/// supporting hyperplane u·w = 1 through six affinely independent points, at distance 1/|u|.
inline double BruteForceInradius(const std::vector<Wrench>& points) {
  const int n = static_cast<int>(points.size());
  double nearest = INFINITY;
  std::vector<int> pick(6);
  for (int i = 0; i < 6; ++i) pick[i] = i;
  while (true) {
    Eigen::Matrix<double, 6, 6> A;
    for (int r = 0; r < 6; ++r) A.row(r) = points[pick[r]].transpose();
    Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(A);
    if (lu.rank() == 6) {
      const Wrench u = lu.solve(Wrench::Ones());
      bool supporting = true;
      for (const auto& p : points) supporting = supporting && u.dot(p) <= 1 + 1e-9;
      if (supporting) nearest = std::min(nearest, 1 / u.norm());
    }
    int i = 5;
    while (i >= 0 && pick[i] == n - 6 + i) --i;
    if (i < 0) break;
    ++pick[i];
    for (int j = i + 1; j < 6; ++j) pick[j] = pick[j - 1] + 1;
  }
  return nearest;
}

}  // namespace graspsim::testing

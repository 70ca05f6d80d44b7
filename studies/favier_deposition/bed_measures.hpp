#pragma once
// What the deposition study measures on a settled bed of elongated multi-element particles:
// the axes' orientation (a histogram of |cos| to the vertical, the order parameter P2 about
// the vertical and the nematic order S of the axes among themselves) and the solid fraction of
// the bed's core. Read from the element spheres, so the same for axisymmetric and general clumps
// and for either mass model.
#include <pebble/core/vec3.hpp>
#include <pebble/insert/regions.hpp>
#include <pebble/observe/solid_fraction.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace study {

struct orientation_order {
  std::array<int, 10> histogram{};  ///< |cos(axis, vertical)| in tenths, 0 (flat) to 1 (upright)
  double p2 = 0;  ///< mean (3 cos^2 - 1) / 2: 0 isotropic, -1/2 all flat, 1 all upright
  double s = 0;   ///< largest eigenvalue of Q = mean (3 a a^T - 1) / 2: 0 isotropic, 1 aligned
};

/// The long axis of every body: from its first element's centre to its last (the elements of
/// these particles lie on the axis in order, whatever the body's representation).
template <class Simulation>
std::vector<pebble::vec3> body_axes(const Simulation& sim) {
  const auto& b = sim.bodies();
  const auto& x = b.element_positions();
  std::vector<pebble::vec3> axes;
  for (std::uint32_t i = 0; i < b.size(); ++i)
    axes.push_back((x[b.first_element(i + 1) - 1] - x[b.first_element(i)]).normalized());
  return axes;
}

inline orientation_order order_of(const std::vector<pebble::vec3>& axes) {
  orientation_order o;
  pebble::mat3 q = pebble::mat3::Zero();
  const double n = static_cast<double>(axes.size());
  for (const pebble::vec3& a : axes) {
    const double c = std::abs(a.z());
    o.histogram[std::min(9, static_cast<int>(c * 10))] += 1;
    o.p2 += (1.5 * c * c - 0.5) / n;
    q += (1.5 * a * a.transpose() - 0.5 * pebble::mat3::Identity()) / n;
  }
  o.s = Eigen::SelfAdjointEigenSolver<pebble::mat3>(q).eigenvalues().maxCoeff();
  return o;
}

/// The core of a bed in the box [0, width]^2 of a floor at z = 0: clear of the side walls by
/// `margin`, from `bottom` above the floor to `below_top` under the 80th percentile of the body
/// centres' heights (under the surface layer, whose top is ragged). Empty (zero height) for a
/// bed too thin to have a core.
template <class Simulation>
pebble::insert::box_region bed_core(const Simulation& sim, double width, double margin,
                                    double bottom, double below_top) {
  std::vector<double> heights;
  for (const auto p : sim.particles()) heights.push_back(sim.position(p).z());
  std::sort(heights.begin(), heights.end());
  const double top = std::max(bottom, heights[heights.size() * 8 / 10] - below_top);
  return {{margin, margin, bottom}, {width - margin, width - margin, top}};
}

}  // namespace study

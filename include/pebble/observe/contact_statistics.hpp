#pragma once
// The distribution of normal contact forces, P(f / <f>), the statistic of force chains
// (Radjai et al. 1996; Mueth, Jaeger and Nagel 1998): over the touching contacts at the current
// state, the normal force over its mean, binned on [0, largest_ratio] (larger ratios in the last
// bin) and normalised as a probability density.
#include <pebble/core/error.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace pebble {

struct force_distribution {
  std::size_t contacts = 0;
  double mean = 0;              ///< mean normal force [N]
  double bin_width = 0;         ///< in units of the mean
  std::vector<double> density;  ///< P(f / <f>) per bin; sums to 1 / bin_width
};

template <class Simulation>
force_distribution normal_force_distribution(const Simulation& sim, std::size_t bins,
                                             double largest_ratio = 5) {
  if (bins == 0)
    throw invalid_parameter("normal_force_distribution: bins = 0; allowed range [1, inf)");
  detail::require_positive("normal_force_distribution: largest_ratio", largest_ratio);
  std::vector<double> forces;
  sim.for_each_contact([&](const auto& c) { forces.push_back(c.normal_force); });
  force_distribution out;
  out.contacts = forces.size();
  out.bin_width = largest_ratio / static_cast<double>(bins);
  out.density.assign(bins, 0);
  if (forces.empty()) return out;
  double sum = 0;
  for (const double f : forces) sum += f;
  out.mean = sum / static_cast<double>(forces.size());
  if (!(out.mean > 0)) return out;
  for (const double f : forces) {
    const double bin = std::floor(f / out.mean / out.bin_width);
    out.density[static_cast<std::size_t>(std::clamp(bin, 0.0, static_cast<double>(bins - 1)))] += 1;
  }
  for (double& d : out.density) d /= static_cast<double>(forces.size()) * out.bin_width;
  return out;
}

}  // namespace pebble

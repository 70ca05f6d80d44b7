#pragma once
// What the oedometer study reads from a loading history: per cycle, the height at which the
// stamp meets the bed (the bed's height h_i0 before the cycle, the paper's "actual material
// height"), the void ratio there, the peak pressure, the strain eps = (h_i0 - h) / h_i0 (the
// paper's eq. 7 written with heights), and the constrained (oedometric) tangent modulus as the
// least-squares slope of P against eps over the upper half of the loading branch (P at least
// half the cycle's peak) and of the unloading branch. The history is a list of samples; the
// analysis does not know how it was driven (displacement or servo).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace study {

struct stamp_sample {
  double time;      ///< [s]
  double height;    ///< of the stamp above the base [m]
  double pressure;  ///< on the stamp [Pa]
};

struct cycle_result {
  double contact_height = 0;      ///< h_i0: where the stamp meets the bed [m]
  double contact_void_ratio = 0;  ///< e_i0 = A h_i0 / V_grains - 1
  double peak_pressure = 0;       ///< [Pa]
  double peak_strain = 0;         ///< (h_i0 - lowest stamp height) / h_i0
  double loading_modulus = 0;     ///< dP/d eps on the loading branch's upper half [Pa]
  double unloading_modulus = 0;   ///< the same on the unloading branch [Pa]
};

/// The least-squares slope of y against x (0 for fewer than 3 points or no spread in x).
inline double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n < 3) return 0;
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < n; ++k) {
    mx += x[k] / static_cast<double>(n);
    my += y[k] / static_cast<double>(n);
  }
  double sxy = 0, sxx = 0;
  for (std::size_t k = 0; k < n; ++k) {
    sxy += (x[k] - mx) * (y[k] - my);
    sxx += (x[k] - mx) * (x[k] - mx);
  }
  return sxx > 0 ? sxy / sxx : 0;
}

/// The cycles of `samples` that start at `start` and last `period` each; `area` of the stamp
/// [m^2] and `grain_volume` [m^3] for the void ratio. The stamp meets the bed at the first
/// sample of a cycle whose pressure reaches `contact_share` of the cycle's peak.
inline std::vector<cycle_result> analyse_cycles(const std::vector<stamp_sample>& samples,
                                                double start, double period, int cycles,
                                                double area, double grain_volume,
                                                double contact_share = 0.02) {
  std::vector<cycle_result> out;
  for (int i = 0; i < cycles; ++i) {
    const double begin = start + i * period, end = begin + period;
    std::vector<stamp_sample> cycle;
    for (const auto& s : samples)
      if (s.time >= begin && s.time < end) cycle.push_back(s);
    cycle_result c;
    if (cycle.empty()) {
      out.push_back(c);
      continue;
    }
    std::size_t peak = 0;
    for (std::size_t k = 0; k < cycle.size(); ++k)
      if (cycle[k].pressure > cycle[peak].pressure) peak = k;
    c.peak_pressure = cycle[peak].pressure;
    std::size_t touch = 0;
    while (touch < peak && cycle[touch].pressure < contact_share * c.peak_pressure) ++touch;
    c.contact_height = cycle[touch].height;
    c.contact_void_ratio = area * c.contact_height / grain_volume - 1;
    double lowest = c.contact_height;
    for (const auto& s : cycle) lowest = std::min(lowest, s.height);
    c.peak_strain = (c.contact_height - lowest) / c.contact_height;
    // The branches' upper halves: before and after the peak, P >= P_peak / 2.
    std::vector<double> eps_up, p_up, eps_down, p_down;
    for (std::size_t k = touch; k < cycle.size(); ++k) {
      if (cycle[k].pressure < 0.5 * c.peak_pressure) continue;
      const double eps = (c.contact_height - cycle[k].height) / c.contact_height;
      (k <= peak ? eps_up : eps_down).push_back(eps);
      (k <= peak ? p_up : p_down).push_back(cycle[k].pressure);
    }
    c.loading_modulus = slope(eps_up, p_up);
    c.unloading_modulus = slope(eps_down, p_down);
    out.push_back(c);
  }
  return out;
}

}  // namespace study

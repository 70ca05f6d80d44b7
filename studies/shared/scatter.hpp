#pragma once
// The mean of a study's measurement over its random seeds, the scatter about it, the median.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace study {

struct mean_and_scatter {
  double mean = 0;
  double deviation = 0;  ///< sample standard deviation (n - 1); 0 for one value
  double median = 0;
  std::size_t n = 0;

  static mean_and_scatter of(const std::vector<double>& v) {
    mean_and_scatter m;
    m.n = v.size();
    if (m.n == 0) return m;
    for (const double x : v) m.mean += x / static_cast<double>(m.n);
    std::vector<double> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    m.median = 0.5 * (sorted[(m.n - 1) / 2] + sorted[m.n / 2]);
    if (m.n < 2) return m;
    double sum = 0;
    for (const double x : v) sum += (x - m.mean) * (x - m.mean);
    m.deviation = std::sqrt(sum / static_cast<double>(m.n - 1));
    return m;
  }
};

}  // namespace study

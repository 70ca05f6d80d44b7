// The oedometer study's cycle analysis (studies/oedometer/cycles.hpp) on a synthetic history
// with known answers: a bed that densifies by a set amount each cycle and answers the stamp
// with a set constrained modulus, loading and unloading on different slopes.
#include <doctest/doctest.h>

#include <cmath>
#include <cycles.hpp>
#include <numbers>
#include <support/approx.hpp>
#include <vector>

using pebble::test::relative;

TEST_CASE("cycle analysis: contact heights, void ratios, peaks and the two tangent moduli") {
  // Stamp seated at 5 mm, driven down by U(t) = U_max |sin(pi t / T)| for 3 cycles. In cycle i
  // the bed's height is h_i = 5 mm - i * 10 um (the bed settles by 10 um per cycle); the
  // stamp presses it while below h_i, with P = M_load eps while U rises and
  // P = P_peak - M_unload (eps_peak - eps) while it falls (P >= 0).
  const double seated = 5e-3, u_max = 0.15e-3, period = 0.1, m_load = 2e5, m_unload = 5e5;
  const double area = 7.85e-5, grains = 2.3e-7;
  std::vector<study::stamp_sample> samples;
  for (int i = 0; i < 3; ++i) {
    const double bed = seated - i * 10e-6;
    const double eps_peak = (bed - (seated - u_max)) / bed, p_peak = m_load * eps_peak;
    for (int k = 0; k < 2000; ++k) {
      const double t = 1.0 + (i + (k + 0.5) / 2000.0) * period;
      const double phase = (k + 0.5) / 2000.0;
      const double height = seated - u_max * std::sin(std::numbers::pi * phase);
      const double eps = std::max(0.0, (bed - height) / bed);
      const double p =
          phase <= 0.5 ? m_load * eps : std::max(0.0, p_peak - m_unload * (eps_peak - eps));
      samples.push_back({t, height, p});
    }
  }
  const auto cycles = study::analyse_cycles(samples, 1.0, period, 3, area, grains);
  REQUIRE(cycles.size() == 3);
  for (int i = 0; i < 3; ++i) {
    const double bed = seated - i * 10e-6;
    const auto& c = cycles[i];
    // The stamp "meets" the bed where P first reaches 2 % of the peak: for this bed at the
    // height h_c = bed (1 - 0.02 eps_peak), 3 um below the bed's top; found within a sample's
    // travel (at most u_max pi / 2000 = 0.24 um).
    const double eps_peak = (bed - (seated - u_max)) / bed;
    const double h_c = bed * (1 - 0.02 * eps_peak), lowest = seated - u_max;
    CHECK(std::abs(c.contact_height - h_c) < 0.25e-6);
    CHECK(c.contact_void_ratio == relative(area * c.contact_height / grains - 1, 1e-12));
    CHECK(c.peak_pressure == relative(m_load * eps_peak, 1e-4));
    CHECK(c.peak_strain == relative((h_c - lowest) / h_c, 2e-3));
    CHECK(c.loading_modulus == relative(m_load, 1e-2));
    CHECK(c.unloading_modulus == relative(m_unload, 1e-2));
  }
  CHECK(cycles[2].contact_void_ratio < cycles[0].contact_void_ratio);
}

TEST_CASE("cycle analysis: a cycle without samples is empty, a line's slope is exact") {
  const auto none = study::analyse_cycles({}, 0, 0.1, 2, 1, 1);
  REQUIRE(none.size() == 2);
  CHECK(none[0].peak_pressure == 0);
  CHECK(study::slope({1, 2, 3, 4}, {3, 5, 7, 9}) == doctest::Approx(2).epsilon(1e-14));
  CHECK(study::slope({1, 2}, {3, 5}) == 0);  // too few points
}

#pragma once
// Particle size distributions to draw diameters from, as a PSD is given in practice: uniform,
// truncated normal, truncated lognormal, or tabulated per class or cumulatively ("fraction finer
// than d"), each by number (the fractions count particles) or by mass (they weigh them, at one
// density: by volume). Drawing is by number, exactly: a mass basis is converted, not
// approximated by rejection where a closed form exists (within a class the mass is spread
// uniformly in d, so the number density is proportional to d^-3; a lognormal by mass is the
// lognormal by number with its median times exp(-3 sigma^2), Hatch and Choate 1929). Draws are
// reproducible from the random_stream's seed (insert/random_stream.hpp).
#include <pebble/core/error.hpp>
#include <pebble/insert/random_stream.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pebble::insert {

/// What a distribution's fractions count.
enum class size_basis { number, mass };

/// One class of a tabulated distribution: diameters in [low, high] [m] and its fraction.
struct size_class {
  double low = 0, high = 0;
  double fraction = 0;
};

class size_distribution {
 public:
  /// Every particle of one diameter [m] (a monodisperse fill; for clumps, the template's own
  /// size when the diameter is the template's).
  static size_distribution single(double diameter) {
    pebble::detail::require_positive("size_distribution::single: diameter", diameter);
    size_distribution d(law::classes, diameter, diameter, size_basis::number);
    d.table_.push_back({diameter, diameter, 1.0});
    return d;
  }

  /// Diameters uniform in [smallest, largest] [m] (by number: each diameter as likely; by mass:
  /// each diameter carrying as much mass).
  static size_distribution uniform(double smallest, double largest,
                                   size_basis basis = size_basis::number) {
    check_bounds("size_distribution::uniform", smallest, largest);
    return classes({{smallest, largest, 1.0}}, basis);
  }

  /// A normal distribution of diameters (mean, standard deviation [m]) cut to
  /// [smallest, largest], by number or by mass; refused when the cut keeps less than 1e-3 of it.
  static size_distribution normal(double mean, double deviation, double smallest, double largest,
                                  size_basis basis = size_basis::number) {
    const char* where = "size_distribution::normal";
    pebble::detail::require_positive(pebble::detail::concat(where, ": mean"), mean);
    pebble::detail::require_positive(pebble::detail::concat(where, ": deviation"), deviation);
    check_bounds(where, smallest, largest);
    size_distribution d(law::normal, smallest, largest, basis);
    d.centre_ = mean;
    d.spread_ = deviation;
    d.require_acceptance(where);
    return d;
  }

  /// A lognormal distribution of diameters: ln d normal about ln(median) with standard deviation
  /// `log_deviation`, cut to [smallest, largest]; the median is of the given basis (a mass
  /// median diameter for size_basis::mass).
  static size_distribution lognormal(double median, double log_deviation, double smallest,
                                     double largest, size_basis basis = size_basis::number) {
    const char* where = "size_distribution::lognormal";
    pebble::detail::require_positive(pebble::detail::concat(where, ": median"), median);
    pebble::detail::require_positive(pebble::detail::concat(where, ": log_deviation"),
                                     log_deviation);
    check_bounds(where, smallest, largest);
    // By number the median is exp(-3 sigma^2) times the mass median (Hatch-Choate).
    size_distribution d(law::lognormal, smallest, largest, size_basis::number);
    d.centre_ =
        std::log(median) - (basis == size_basis::mass ? 3 * log_deviation * log_deviation : 0);
    d.spread_ = log_deviation;
    d.require_acceptance(where);
    return d;
  }

  /// Tabulated classes, ascending and not overlapping, fractions summing to 1 (within 1e-6).
  static size_distribution classes(std::vector<size_class> table,
                                   size_basis basis = size_basis::number) {
    const char* where = "size_distribution::classes";
    if (table.empty())
      throw invalid_parameter(
          pebble::detail::concat(where, ": no classes; allowed range [1, inf)"));
    double total = 0;
    for (std::size_t k = 0; k < table.size(); ++k) {
      const std::string name = pebble::detail::concat(where, ": class ", k);
      check_bounds(name, table[k].low, table[k].high);
      pebble::detail::require_non_negative(pebble::detail::concat(name, " fraction"),
                                           table[k].fraction);
      if (k > 0 && table[k].low < table[k - 1].high)
        throw invalid_parameter(pebble::detail::concat(
            name, " starts at ", table[k].low, " m, below the end of the class before it (",
            table[k - 1].high, " m); classes must ascend without overlapping"));
      total += table[k].fraction;
    }
    pebble::detail::require_in_range(pebble::detail::concat(where, ": the sum of the fractions"),
                                     total, 1 - 1e-6, pebble::detail::bound::closed, 1 + 1e-6,
                                     pebble::detail::bound::closed);
    size_distribution d(law::classes, table.front().low, table.back().high, basis);
    // Each class's probability by number: its fraction, or for a mass basis its fraction times
    // the particles per unit mass in it (proportional to the mean of d^-3 over the class).
    double sum = 0;
    for (const size_class& c : table) {
      const double weight =
          basis == size_basis::number
              ? c.fraction
              : c.fraction * (std::pow(c.low, -2) - std::pow(c.high, -2)) / (2 * (c.high - c.low));
      sum += weight;
      d.table_.push_back({c.low, c.high, sum});
    }
    for (size_class& c : d.table_) c.fraction /= sum;  // cumulative probabilities by number
    return d;
  }

  /// A cumulative table: points (d, fraction finer than d), d ascending [m], the fractions rising
  /// from 0 at the first point to 1 at the last; between points the distribution is spread as
  /// within a class.
  static size_distribution cumulative(const std::vector<std::pair<double, double>>& finer,
                                      size_basis basis = size_basis::number) {
    const char* where = "size_distribution::cumulative";
    if (finer.size() < 2)
      throw invalid_parameter(
          pebble::detail::concat(where, ": ", finer.size(), " points; allowed range [2, inf)"));
    if (finer.front().second != 0 || std::abs(finer.back().second - 1) > 1e-6)
      throw invalid_parameter(
          pebble::detail::concat(where, ": the fractions run from ", finer.front().second, " to ",
                                 finer.back().second, "; they must run from 0 to 1"));
    std::vector<size_class> table;
    for (std::size_t k = 1; k < finer.size(); ++k) {
      if (finer[k].second < finer[k - 1].second)
        throw invalid_parameter(pebble::detail::concat(where, ": the fraction at point ", k, " (",
                                                       finer[k].second,
                                                       ") is below the one before it"));
      table.push_back({finer[k - 1].first, finer[k].first, finer[k].second - finer[k - 1].second});
    }
    return classes(std::move(table), basis);
  }

  /// A diameter [m].
  double draw(random_stream& random) const {
    switch (law_) {
      case law::classes: {
        const double u = random.uniform();
        const auto c =
            std::lower_bound(table_.begin(), table_.end() - 1, u,
                             [](const size_class& k, double p) { return k.fraction <= p; });
        return within(*c, random.uniform());
      }
      case law::normal:
      case law::lognormal:
        while (true) {
          const double z = centre_ + spread_ * random.normal();
          const double d = law_ == law::normal ? z : std::exp(z);
          if (d < smallest_ || d > largest_) continue;
          // By mass: keep a diameter with probability (smallest / d)^3, the ratio of the
          // number densities by number and by mass (bounded below by require_acceptance).
          if (basis_ == size_basis::mass && random.uniform() > std::pow(smallest_ / d, 3)) continue;
          return d;
        }
    }
    return smallest_;
  }

  double smallest() const noexcept { return smallest_; }
  double largest() const noexcept { return largest_; }

 private:
  enum class law { classes, normal, lognormal };

  size_distribution(law l, double smallest, double largest, size_basis basis)
      : law_(l), basis_(basis), smallest_(smallest), largest_(largest) {}

  static void check_bounds(std::string_view where, double smallest, double largest) {
    pebble::detail::require_positive(pebble::detail::concat(where, ": smallest"), smallest);
    pebble::detail::require_in_range(pebble::detail::concat(where, ": largest"), largest, smallest,
                                     pebble::detail::bound::open, pebble::detail::infinity,
                                     pebble::detail::bound::open);
  }

  /// A diameter within class c from the uniform u: uniform in d by number, proportional to d^-3
  /// (uniform in mass) by mass.
  double within(const size_class& c, double u) const noexcept {
    if (basis_ == size_basis::number) return c.low + u * (c.high - c.low);
    const double a = std::pow(c.low, -2), b = std::pow(c.high, -2);
    return 1 / std::sqrt(a - u * (a - b));
  }

  /// Refuses a cut normal or lognormal whose draws would be rejected too often: the chance that a
  /// draw is kept must be at least 1e-3 (the cut's share, times (smallest / largest)^3 by mass).
  void require_acceptance(std::string_view where) const {
    const auto cdf = [&](double d) {
      const double z = law_ == law::normal ? d : std::log(d);
      return 0.5 * std::erfc(-(z - centre_) / (spread_ * std::sqrt(2.0)));
    };
    double kept = cdf(largest_) - cdf(smallest_);
    if (basis_ == size_basis::mass) kept *= std::pow(smallest_ / largest_, 3);
    if (!(kept >= 1e-3))
      throw invalid_parameter(pebble::detail::concat(
          where, ": the cut to [", smallest_, ", ", largest_, "] m keeps ", kept,
          " of the draws; allowed range [0.001, 1] (widen the cut or move the distribution)"));
  }

  law law_;
  size_basis basis_;
  double smallest_, largest_;
  double centre_ = 0, spread_ = 0;  ///< normal: mean and deviation [m]; lognormal: of ln d
  std::vector<size_class> table_;   ///< classes, with cumulative number probabilities
};

}  // namespace pebble::insert

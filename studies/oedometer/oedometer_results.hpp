#pragma once
// One oedometer run's findings: a row in <run>/result.csv and its cycles in <run>/cycles.csv
// (read back when a resumed study meets a finished run), collected into <out>/results.csv and
// <out>/cycles.csv; the loose checks of the test suite; the multi-sphere to sphere ratios.
#include <cstdio>
#include <cycles.hpp>
#include <filesystem>
#include <grains.hpp>
#include <map>
#include <shared/csv_rows.hpp>
#include <shared/scatter.hpp>
#include <string>
#include <vector>

namespace study {

struct oedometer_result {
  std::string grains, control;
  int seed = 0;
  int particles = 0, elements = 0;
  double initial_void_ratio = 0;  ///< A H / V_grains - 1 (the paper's e0)
  double seated_void_ratio = 0;   ///< at the seated stamp
  double steps = 0, time_step = 0;
  double wall = 0;         ///< [s]
  double servo_error = 0;  ///< RMS force error over the peak force (servo runs)
  int escaped = 0;         ///< grains outside the cell at the end
  std::vector<cycle_result> cycles;

  double particle_steps_per_second() const { return particles * steps / wall; }

  static std::string header() {
    return "grains,control,seed,particles,elements,e0,e_seated,steps,time_step_s,wall_s,"
           "particle_steps_per_s,servo_error,escaped";
  }
  static std::string cycle_header() {
    return "grains,control,seed,cycle,contact_height_m,contact_void_ratio,peak_pressure_pa,"
           "peak_strain,loading_modulus_pa,unloading_modulus_pa";
  }
  std::string row() const {
    char text[512];
    std::snprintf(text, sizeof text, "%s,%s,%d,%d,%d,%.6g,%.6g,%.0f,%.6g,%.6g,%.6g,%.6g,%d",
                  grains.c_str(), control.c_str(), seed, particles, elements, initial_void_ratio,
                  seated_void_ratio, steps, time_step, wall, particle_steps_per_second(),
                  servo_error, escaped);
    return text;
  }
  std::vector<std::string> cycle_rows() const {
    std::vector<std::string> rows;
    for (std::size_t k = 0; k < cycles.size(); ++k) {
      const cycle_result& c = cycles[k];
      char text[512];
      std::snprintf(text, sizeof text, "%s,%s,%d,%zu,%.8g,%.6g,%.6g,%.6g,%.6g,%.6g", grains.c_str(),
                    control.c_str(), seed, k + 1, c.contact_height, c.contact_void_ratio,
                    c.peak_pressure, c.peak_strain, c.loading_modulus, c.unloading_modulus);
      rows.push_back(text);
    }
    return rows;
  }

  void write(const std::filesystem::path& directory) const {
    write_csv(directory / "cycles.csv", cycle_header(), cycle_rows());
    write_csv(directory / "result.csv", header(), {row()});  // last: it marks the run done
  }
  static bool written(const std::filesystem::path& directory) {
    return csv_rows(directory / "result.csv").size() == 1;
  }
  static oedometer_result read(const std::filesystem::path& directory) {
    const auto f = csv_rows(directory / "result.csv").at(0);
    oedometer_result r;
    r.grains = f.at(0);
    r.control = f.at(1);
    r.seed = std::stoi(f.at(2));
    r.particles = std::stoi(f.at(3));
    r.elements = std::stoi(f.at(4));
    r.initial_void_ratio = std::stod(f.at(5));
    r.seated_void_ratio = std::stod(f.at(6));
    r.steps = std::stod(f.at(7));
    r.time_step = std::stod(f.at(8));
    r.wall = std::stod(f.at(9));
    r.servo_error = std::stod(f.at(11));
    r.escaped = std::stoi(f.at(12));
    for (const auto& c : csv_rows(directory / "cycles.csv"))
      r.cycles.push_back({std::stod(c.at(4)), std::stod(c.at(5)), std::stod(c.at(6)),
                          std::stod(c.at(7)), std::stod(c.at(8)), std::stod(c.at(9))});
    return r;
  }
};

inline void write_results(const std::filesystem::path& out,
                          const std::vector<oedometer_result>& runs) {
  std::vector<std::string> rows, cycles;
  for (const auto& r : runs) {
    rows.push_back(r.row());
    for (auto& c : r.cycle_rows()) cycles.push_back(std::move(c));
  }
  write_csv(out / "results.csv", oedometer_result::header(), rows);
  write_csv(out / "cycles.csv", oedometer_result::cycle_header(), cycles);
}

/// The loose outcome the test suite accepts: no grain escaped, a void ratio of a poured sand
/// (0.4 to 1.2), every cycle loading the bed with a positive modulus, and the bed denser after
/// the cycles than before them.
inline bool plausible(const oedometer_result& r) {
  bool ok = r.escaped == 0 && r.initial_void_ratio > 0.4 && r.initial_void_ratio < 1.2 &&
            !r.cycles.empty();
  for (const auto& c : r.cycles) ok = ok && c.peak_pressure > 0 && c.loading_modulus > 0;
  if (ok && r.cycles.size() > 1)
    ok = r.cycles.back().contact_void_ratio < r.cycles.front().contact_void_ratio;
  if (!ok)
    std::fprintf(stderr, "check failed: %s %s seed %d: escaped %d, e0 %.3f, %zu cycles\n",
                 r.grains.c_str(), r.control.c_str(), r.seed, r.escaped, r.initial_void_ratio,
                 r.cycles.size());
  return ok;
}

/// Per control and cycle: the multi-sphere to sphere ratio of the mean loading and unloading
/// moduli over the seeds (the paper: about 1.9).
inline void print_ratios(const std::vector<oedometer_result>& runs) {
  std::map<std::string, std::map<std::string, std::vector<std::vector<double>>>> loading,
      unloading;  // control -> grains -> cycle -> moduli
  for (const auto& r : runs)
    for (std::size_t k = 0; k < r.cycles.size(); ++k) {
      auto& l = loading[r.control][r.grains];
      auto& u = unloading[r.control][r.grains];
      if (l.size() <= k) l.resize(k + 1), u.resize(k + 1);
      l[k].push_back(r.cycles[k].loading_modulus);
      u[k].push_back(r.cycles[k].unloading_modulus);
    }
  for (const auto& [control, by_grains] : loading) {
    if (!by_grains.count("spheres") || !by_grains.count("clumps")) continue;
    std::printf("  %s: multi-sphere / sphere modulus per cycle (loading, unloading):",
                control.c_str());
    const auto& s = by_grains.at("spheres");
    const auto& m = by_grains.at("clumps");
    const auto& su = unloading[control]["spheres"];
    const auto& mu = unloading[control]["clumps"];
    for (std::size_t k = 0; k < std::min(s.size(), m.size()); ++k)
      std::printf(" %.2f/%.2f", mean_and_scatter::of(m[k]).mean / mean_and_scatter::of(s[k]).mean,
                  mean_and_scatter::of(mu[k]).mean / mean_and_scatter::of(su[k]).mean);
    std::printf("\n");
  }
}

}  // namespace study

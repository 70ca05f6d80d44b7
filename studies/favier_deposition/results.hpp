#pragma once
// One deposition run's findings as a CSV row (<run>/result.csv, collected in results.csv), read
// back when a resumed study meets a finished run, and their means and scatter over seeds.
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <shared/csv_rows.hpp>
#include <shared/scatter.hpp>
#include <string>
#include <tuple>
#include <vector>

namespace study {

struct run_result {
  std::string set, bodies, mass;  ///< particle set, representation, mass model
  int seed = 0;
  int particles = 0, elements = 0;  ///< bodies, elements per body
  double simulated = 0;             ///< [s]
  int settled = 0;                  ///< came to rest before the time limit
  double steps = 0;
  double wall = 0;         ///< stepping time [s], summed over interruptions
  double packing = 0;      ///< solid fraction of the bed's core
  double core_height = 0;  ///< [m]
  double p2 = 0, s = 0;    ///< orientation order (bed_measures.hpp)
  std::array<int, 10> histogram{};

  double microseconds_per_particle_step() const { return 1e6 * wall / (steps * particles); }

  static std::string header() {
    std::string h =
        "set,bodies,mass,seed,particles,elements,simulated_s,settled,steps,wall_s,"
        "us_per_particle_step,packing,core_height_m,p2,s";
    for (int k = 0; k < 10; ++k) h.append(",cos").append(std::to_string(k));
    return h;
  }
  std::string row() const {
    char text[512];
    std::snprintf(text, sizeof text, "%s,%s,%s,%d,%d,%d,%.6g,%d,%.0f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g",
                  set.c_str(), bodies.c_str(), mass.c_str(), seed, particles, elements, simulated,
                  settled, steps, wall, microseconds_per_particle_step(), packing, core_height, p2,
                  s);
    std::string r = text;
    for (const int n : histogram) r.append(",").append(std::to_string(n));
    return r;
  }
  static run_result parse(const std::vector<std::string>& f) {
    run_result r;
    r.set = f.at(0);
    r.bodies = f.at(1);
    r.mass = f.at(2);
    r.seed = std::stoi(f.at(3));
    r.particles = std::stoi(f.at(4));
    r.elements = std::stoi(f.at(5));
    r.simulated = std::stod(f.at(6));
    r.settled = std::stoi(f.at(7));
    r.steps = std::stod(f.at(8));
    r.wall = std::stod(f.at(9));
    r.packing = std::stod(f.at(11));
    r.core_height = std::stod(f.at(12));
    r.p2 = std::stod(f.at(13));
    r.s = std::stod(f.at(14));
    for (int k = 0; k < 10; ++k) r.histogram[k] = std::stoi(f.at(15 + k));
    return r;
  }
};

/// Mean and sample standard deviation of `value` over the runs of each (set, bodies, mass).
template <class Value>
std::map<std::tuple<std::string, std::string, std::string>, mean_and_scatter> over_seeds(
    const std::vector<run_result>& runs, Value value) {
  std::map<std::tuple<std::string, std::string, std::string>, std::vector<double>> values;
  for (const auto& r : runs) values[{r.set, r.bodies, r.mass}].push_back(value(r));
  std::map<std::tuple<std::string, std::string, std::string>, mean_and_scatter> out;
  for (const auto& [key, v] : values) out[key] = mean_and_scatter::of(v);
  return out;
}

}  // namespace study

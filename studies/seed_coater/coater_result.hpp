#pragma once
// One coater run's findings: in each measurement cube (after and before the baffle) the seeds'
// radial and tangential velocities (mean, spread, the histogram's mode), how many seeds and
// contacts it holds, the drive torque, the clump's fidelity and the cost. A row in
// <run>/result.csv (read back when a resumed study meets a finished run), collected into
// <out>/results.csv; the histograms are in <run>/histograms.csv.
#include <shared/csv_record.hpp>
#include <string>

namespace study {

/// What one cube saw over the measuring window.
struct cell_findings {
  double particles = 0;                          ///< mean seeds in the cube per sample
  double coordination = 0;                       ///< mean contacts per seed in it (walls included)
  double mean_radial = 0, radial_deviation = 0;  ///< [m/s]; negative: towards the axis
  double mean_tangential = 0, tangential_deviation = 0;  ///< [m/s]; positive: with the base
  double mode_radial = 0, mode_tangential = 0;  ///< centres of the histograms' fullest bins [m/s]

  /// Contacts in the cube: each seed's contacts, a contact between two of its seeds once.
  double contacts() const { return 0.5 * particles * coordination; }
};

struct coater_result {
  std::string case_name;
  int elements = 1;             ///< per seed: 1 for spheres
  double rolling_friction = 0;  ///< seed-seed mu_r (EDEM's coefficient)
  int seed = 0;
  int particles = 0;
  double mass = 0;                            ///< of the seeds [kg]
  double measured_from = 0, measured_to = 0;  ///< the window [s]
  cell_findings after, before;
  double drive_torque = 0;  ///< mean over the window [N m]
  int escaped = 0;
  double volume_error = 0, surface_rms = 0;  ///< the clump's against the kernel's (0 for spheres)
  double steps = 0, time_step = 0;
  double wall = 0;  ///< stepping time, summed over interruptions [s]
  double us_per_particle_step = 0;

  template <class Visit>
  void fields(Visit&& v) {
    v("case", case_name), v("elements", elements), v("rolling_friction", rolling_friction);
    v("seed", seed), v("particles", particles), v("mass_kg", mass);
    v("measured_from_s", measured_from), v("measured_to_s", measured_to);
    const auto cell = [&](const char* prefix, cell_findings& c) {
      const std::string p = prefix;
      v(p + "_particles", c.particles), v(p + "_coordination", c.coordination);
      v(p + "_mean_radial_m_s", c.mean_radial), v(p + "_radial_deviation_m_s", c.radial_deviation);
      v(p + "_mean_tangential_m_s", c.mean_tangential);
      v(p + "_tangential_deviation_m_s", c.tangential_deviation);
      v(p + "_mode_radial_m_s", c.mode_radial), v(p + "_mode_tangential_m_s", c.mode_tangential);
    };
    cell("after", after), cell("before", before);
    v("drive_torque_Nm", drive_torque), v("escaped", escaped);
    v("volume_error", volume_error), v("surface_rms_m", surface_rms), v("steps", steps);
    v("time_step_s", time_step), v("wall_s", wall), v("us_per_particle_step", us_per_particle_step);
  }
};

}  // namespace study

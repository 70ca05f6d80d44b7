// Santos et al.'s angle of repose: glass spheres with RVD rolling friction against tri-sphere
// (and two-sphere) clumps in the flow box of Zhou et al. (2002) (flow_box.hpp). The particles
// settle on the middle plate (the first rest), the gates over the outlets open, they flow into
// the lower compartment and come to rest again (the second rest, told by their kinetic energy);
// then the angle of each pile is read from the front and the back face (their Eq. 6 averages
// the four), the heap left on the plate likewise, and the cost is timed (flow_box_run.hpp). The
// cases: Shapes 1 to 4 with the glass beads of Table 1, and the spheres recalibrated to each of
// Shapes 2 to 4 (Table 4). With --calibrate, the program does that recalibration itself
// (calibration.hpp; docs/studies/angle_of_repose.md).
//
//   study_angle_of_repose [--case NAME[,NAME...]|all] [--repetitions N] [--first-seed K]
//                         [--scale f] [--thickness m] [--plate-height m] [--flow-limit s]
//                         [--threads N] [--plain-rvd] [--check]
//                         [--out dir] [--checkpoint-minutes M] [--resume]
//   study_angle_of_repose --calibrate shape-K[,shape-J...] | --target-angle deg --target-error deg
//                         [--sliding mu[,mu...]] [--rolling-range low,high] [--evaluations N]
//                         [--calibration-repetitions R] [the options above]
// Cases: shape-1 ... shape-4, spheres-for-2 ... spheres-for-4, and the same after "edem-" with
// the rolling frictions read as EDEM's coefficients (flow_box_run.hpp). --scale multiplies the
// box's length and the particle numbers (the outlets and the heights stay); a --thickness other
// than the box's 40 mm scales the numbers too, so that the bed on the plate keeps its height.
// --plain-rvd runs RVD without its bound near rest (docs/physics/rolling.md).
// Writes <out>/<case>-seed<K>/ (energy.csv, box.pvd, result.csv) and <out>/results.csv; a
// calibration writes its runs to <out>/calibration/runs/ (shared by the targets) and its steps
// to <out>/calibration/<target>.csv. Each run has two phases, settle and flow, checkpointed as
// common/checkpointed_run.hpp says; --resume keeps the finished runs and continues the
// interrupted one.
#include <calibration.hpp>
#include <cmath>
#include <common/run_options.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <flow_box_run.hpp>
#include <map>
#include <shared/choices.hpp>
#include <shared/scatter.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

/// Per case: the angles' mean and scatter over the repetitions, the cost; for the recalibrated
/// spheres, the saving against their shape (the paper's 1 - t_spheres / t_shape).
void print_summary(const std::vector<study::repose_result>& runs) {
  std::map<std::string, std::vector<double>> pile, plate, wall;
  for (const auto& r : runs) {
    pile[r.case_name].push_back(r.pile_angle());
    plate[r.case_name].push_back(r.plate_angle());
    wall[r.case_name].push_back(r.wall);
  }
  for (const auto& c : study::paper_cases()) {
    if (!pile.count(c.name)) continue;
    const auto p = study::mean_and_scatter::of(pile[c.name]);
    const auto h = study::mean_and_scatter::of(plate[c.name]);
    const auto w = study::mean_and_scatter::of(wall[c.name]);
    std::printf(
        "  %-14s piles %5.1f +- %4.1f deg, plate heap %5.1f +- %4.1f deg, %zu runs, "
        "%.0f s wall each",
        c.name.c_str(), p.mean, p.deviation, h.mean, h.deviation, p.n, w.mean);
    const auto at = c.name.find("spheres-for-");  // after the reading's prefix, if any
    const std::string shape =
        c.name.substr(0, at == std::string::npos ? 0 : at) + "shape-" + c.name.back();
    if (at != std::string::npos && wall.count(shape))
      std::printf(", %.1f %% less than %s",
                  100 * (1 - w.mean / study::mean_and_scatter::of(wall[shape]).mean),
                  shape.c_str());
    std::printf("\n");
  }
}

void print_run(const study::repose_result& r) {
  std::printf(
      "  %-14s seed %d: %d particles, bed %.0f mm, piles %.1f %.1f %.1f %.1f -> %.1f deg, "
      "plate %.1f deg, %d left on it, rest at %.2f s + %.2f s, %.0f s wall, %.3g "
      "us/particle-step\n",
      r.case_name.c_str(), r.seed, r.particles, 1e3 * r.bed_height, r.pile_lf, r.pile_lb, r.pile_rf,
      r.pile_rb, r.pile_angle(), r.plate_angle(), r.retained, r.rest_time, r.flow_time, r.wall,
      r.us_per_particle_step);
  std::fflush(stdout);
}

/// The runs of `which` for `seeds` seeds from `first`, in <out>/<name>-seed<K>/.
std::vector<study::repose_result> run_seeds(const study::case_parameters& which, int first,
                                            int seeds, const study::box_plan& plan,
                                            examples::checkpointing c) {
  std::vector<study::repose_result> runs;
  const auto base = c.directory;
  for (int seed = first; seed < first + seeds; ++seed) {
    c.directory = base / (which.name + "-seed" + std::to_string(seed));
    runs.push_back(study::run_case(which, seed, plan, c));
    print_run(runs.back());
  }
  return runs;
}

/// The mean pile angle of `runs` and its standard error; the mean wall time.
study::noisy_value mean_angle(const std::vector<study::repose_result>& runs) {
  std::vector<double> angles;
  for (const auto& r : runs) angles.push_back(r.pile_angle());
  const auto m = study::mean_and_scatter::of(angles);
  return {m.mean, m.deviation / std::sqrt(static_cast<double>(m.n))};
}
double mean_wall(const std::vector<study::repose_result>& runs) {
  double sum = 0;
  for (const auto& r : runs) sum += r.wall / static_cast<double>(runs.size());
  return sum;
}

/// What a calibration is given and how it searches.
struct calibration_plan {
  std::vector<double> sliding{0.4, 0.6, 0.9};         ///< mu_s tried in turn
  double rolling_low = 0.05e-3, rolling_high = 2e-3;  ///< eta's bracket [m]
  std::size_t evaluations = 5;                        ///< per sliding friction
  int repetitions = 2;                                ///< seeds per evaluation
};

/// Calibrates Table 1's spheres to `target` (named `name`): the particle-particle rolling
/// friction by calibration.hpp's search at each sliding friction in turn, until one matches.
/// Returns the calibration's rows; prints the answer, and the cost against `target_wall`.
std::vector<std::string> calibrate_spheres(const std::string& name, study::noisy_value target,
                                           double target_wall, const calibration_plan& how,
                                           int first_seed, const study::box_plan& plan,
                                           examples::checkpointing c) {
  // The evaluations' runs are shared by every target (the bracket's ends are the same for all):
  // a later calibration in the same <out> reads them back with --resume. Two calibrations must
  // not run at once in one <out>.
  c.directory /= "calibration/runs";
  std::printf("calibrating spheres to %s: %.2f +- %.2f deg\n", name.c_str(), target.mean,
              target.error);
  std::vector<std::string> rows;
  for (const double mu : how.sliding) {
    std::map<double, std::vector<study::repose_result>> runs_at;
    const auto measure = [&](double eta) {
      study::case_parameters spheres = study::paper_cases().front();
      spheres.friction_pp = mu;
      spheres.rolling_pp = eta;
      char label[64];
      std::snprintf(label, sizeof label, "mu%.2f-eta%.4fmm", mu, 1e3 * eta);
      spheres.name = label;
      runs_at[eta] = run_seeds(spheres, first_seed, how.repetitions, plan, c);
      const auto m = mean_angle(runs_at[eta]);
      char row[256];
      std::snprintf(row, sizeof row, "%s,%.4f,%.6g,%.4f,%.4f,%d,%.1f", name.c_str(), mu, eta,
                    m.mean, m.error, how.repetitions, mean_wall(runs_at[eta]));
      rows.push_back(row);
      return m;
    };
    const auto found =
        study::calibrate(measure, how.rolling_low, how.rolling_high, target, how.evaluations);
    const auto& a = found.answer();
    std::printf("  mu_s %.2f: %s after %zu evaluations; best eta %.4f mm: %.2f +- %.2f deg\n", mu,
                found.matched     ? "matched"
                : found.bracketed ? "bracketed, not matched"
                                  : "not bracketed",
                found.steps.size(), 1e3 * a.parameter, a.measured.mean, a.measured.error);
    if (!found.matched) continue;
    const double wall = mean_wall(runs_at[a.parameter]);
    std::printf("  calibrated: mu_s,pp %.2f, eta_pp %.4f mm; %.0f s a run against %.0f s", mu,
                1e3 * a.parameter, wall, target_wall);
    if (target_wall > 0) std::printf(", %.1f %% less", 100 * (1 - wall / target_wall));
    std::printf("\n");
    return rows;
  }
  std::printf("  no sliding friction given matched; widen --sliding or --rolling-range\n");
  return rows;
}

std::vector<double> numbers(const std::string& list) {
  std::vector<double> v;
  std::stringstream s(list);
  for (std::string one; std::getline(s, one, ',');) v.push_back(std::atof(one.c_str()));
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  std::string case_choice = "all", calibrate_choice;
  int repetitions = 1, first_seed = 1;
  bool check = false;
  study::box_plan plan;
  calibration_plan how;
  study::noisy_value given_target{0, -1};
  const examples::run_options opt = examples::parse_run_options(
      argc, argv, {0, 0, "out/studies/angle_of_repose"},
      {{"--case", [&](const std::string& v) { case_choice = v; }},
       {"--repetitions", [&](const std::string& v) { repetitions = std::atoi(v.c_str()); }},
       {"--first-seed", [&](const std::string& v) { first_seed = std::atoi(v.c_str()); }},
       {"--scale", [&](const std::string& v) { plan.scale = std::atof(v.c_str()); }},
       {"--thickness", [&](const std::string& v) { plan.box.thickness = std::atof(v.c_str()); }},
       {"--plate-height",
        [&](const std::string& v) { plan.box.plate_height = std::atof(v.c_str()); }},
       {"--flow-limit", [&](const std::string& v) { plan.flow_limit = std::atof(v.c_str()); }},
       {"--threads",
        [&](const std::string& v) { plan.threads = static_cast<unsigned>(std::atoi(v.c_str())); }},
       {"--calibrate", [&](const std::string& v) { calibrate_choice = v; }},
       {"--target-angle", [&](const std::string& v) { given_target.mean = std::atof(v.c_str()); }},
       {"--target-error", [&](const std::string& v) { given_target.error = std::atof(v.c_str()); }},
       {"--sliding", [&](const std::string& v) { how.sliding = numbers(v); }},
       {"--rolling-range",
        [&](const std::string& v) {
          const auto r = numbers(v);
          how.rolling_low = r.size() == 2 ? r[0] : -1;
          how.rolling_high = r.size() == 2 ? r[1] : -1;
        }},
       {"--evaluations",
        [&](const std::string&
                v) { how.evaluations = static_cast<std::size_t>(std::atoi(v.c_str())); }},
       {"--calibration-repetitions",
        [&](const std::string& v) { how.repetitions = std::atoi(v.c_str()); }}},
      {{"--check", [&] { check = true; }}, {"--plain-rvd", [&] { plan.plain_rvd = true; }}});
  const double shortest = 2 * plan.box.outlet + 0.02;  // a plate of at least two diameters
  bool sliding_ok = !how.sliding.empty();
  for (const double mu : how.sliding) sliding_ok = sliding_ok && mu >= 0;
  if (!(plan.scale * plan.box.length >= shortest) || !(plan.box.thickness >= 0.015) ||
      !(plan.box.plate_height >= 0.05) || !(plan.flow_limit > 0) || repetitions < 1 ||
      plan.threads < 1 || !sliding_ok ||
      !(how.rolling_low >= 0 && how.rolling_high > how.rolling_low) || how.evaluations < 2 ||
      how.repetitions < 1) {
    std::fprintf(stderr,
                 "--scale must be in [%.3g, inf) (a plate of two diameters between the outlets), "
                 "--thickness in [0.015, inf) m, --plate-height in [0.05, inf) m, --flow-limit in "
                 "(0, inf) s, --repetitions, "
                 "--calibration-repetitions and --threads in [1, inf), --evaluations in [2, inf), "
                 "--sliding a list of values in [0, inf), --rolling-range two values low,high "
                 "with 0 <= low < high [m]\n",
                 shortest / plan.box.length);
    return 2;
  }
  std::filesystem::create_directories(opt.out);
  const auto checkpoints = opt.checkpoints();

  if (!calibrate_choice.empty() || given_target.error >= 0) {
    std::printf("pebble study: spheres calibrated to a heap's angle in the flow box\n");
    // Each target's steps in <out>/calibration/<target>.csv, so that calibrations run apart
    // (two processes) do not write one file.
    const auto write = [&](const std::string& name, const std::vector<std::string>& rows) {
      study::write_csv(opt.out / "calibration" / (name + ".csv"),
                       "target,sliding_friction,rolling_friction_m,angle_deg,error_deg,runs,wall_s",
                       rows);
    };
    if (given_target.error >= 0)
      write("given-angle",
            calibrate_spheres("given-angle", given_target, 0, how, first_seed, plan, checkpoints));
    if (!calibrate_choice.empty())
      for (const auto& name :
           study::choices("--calibrate", calibrate_choice, {"shape-2", "shape-3", "shape-4"})) {
        const auto& which = study::case_named(name);
        const auto target_runs = run_seeds(which, first_seed, repetitions, plan, checkpoints);
        write(name, calibrate_spheres(name, mean_angle(target_runs), mean_wall(target_runs), how,
                                      first_seed, plan, checkpoints));
      }
    std::printf("wrote %s/calibration/\n", opt.out.string().c_str());
    return 0;
  }

  std::printf("pebble study: angle of repose in the flow box, spheres against clumps\n");
  std::vector<std::string> names;
  for (const auto& c : study::paper_cases()) names.push_back(c.name);
  std::vector<study::repose_result> runs;
  bool plausible_all = true;
  for (const auto& name : study::choices("--case", case_choice, names)) {
    const auto& which = study::case_named(name);
    for (const auto& r : run_seeds(which, first_seed, repetitions, plan, checkpoints)) {
      plausible_all = study::plausible(r) && plausible_all;
      runs.push_back(r);
    }
  }
  study::write_records(opt.out / "results.csv", runs);
  print_summary(runs);
  // The paper's finding, loosely: every clump heap stands steeper than the Table 1 spheres'.
  std::map<std::string, std::vector<double>> by_case;
  for (const auto& r : runs) by_case[r.case_name].push_back(r.pile_angle());
  if (by_case.count("shape-1"))
    for (const auto& [name, angles] : by_case)
      if (name != "shape-1" && name.rfind("shape-", 0) == 0 &&
          !(study::mean_and_scatter::of(angles).mean >
            study::mean_and_scatter::of(by_case["shape-1"]).mean + 5)) {
        std::fprintf(stderr, "check failed: %s's piles are not 5 degrees steeper than shape-1's\n",
                     name.c_str());
        plausible_all = false;
      }
  std::printf("wrote %s/results.csv and <case>-seed<K>/\n", opt.out.string().c_str());
  return check && !plausible_all ? 1 : 0;
}

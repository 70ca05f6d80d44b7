// The rotary batch seed coater of the seed-coater paper: 4200 corn seeds on a base turning at
// 300 rpm under two baffles (coater_vessel.hpp), as spheres with rolling friction 0.01 to 0.3
// and as clumps of 5 to 20 spheres filling a corn kernel (coater_run.hpp). After the flow has
// developed, the seeds' radial and tangential velocities are sampled every 4 ms (the paper's
// video frame) in a 50 mm cube after the baffle and one before it: histograms of 11 bins, means,
// modes, seeds and contacts per cube; and the drive's torque and the cost.
//
//   study_seed_coater [--case NAME[,NAME...]|all] [--repetitions N] [--first-seed K]
//                     [--particles N] [--measure-from s] [--time s] [--baffle-bottom m]
//                     [--threads N] [--check]
//                     [--out dir] [--checkpoint-minutes M] [--resume]
// Cases: spheres-0.01, -0.05, -0.1, -0.2, -0.3 (the seed-seed rolling friction, EDEM's
// standard model), clumps-5, -10, -15, -20 (the elements per seed), and ct-spheres-0.01 ...
// ct-spheres-0.3 (the spheres with the constant torque against relative rolling). --time is the
// process time (the paper's is 25 s; the default 4 s), --measure-from the start of the measuring
// window (default 1 s; the bed's mean speed is steady from 0.3 s). --baffle-bottom is the baffles'
// height above the base (15 mm). Writes <out>/<case>-seed<K>/ (drive.csv, histograms.csv,
// vessel.pvd, result.csv) and <out>/results.csv. Each run has two phases, develop and measure,
// checkpointed as common/checkpointed_run.hpp says; --resume keeps the finished runs and continues
// the interrupted one. --check fails unless every run is plausible (coater_run.hpp).
#include <coater_run.hpp>
#include <common/run_options.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <shared/choices.hpp>
#include <shared/scatter.hpp>
#include <string>
#include <vector>

namespace {

void print_run(const study::coater_result& r) {
  std::printf(
      "  %-13s seed %d: %d seeds, %.3f kg; after the baffle v_r %.2f (mode %.1f) v_t %.2f "
      "(mode %.1f) m/s, %.1f seeds; before v_r %.2f v_t %.2f m/s, %.1f seeds; drive %.2f N m; "
      "%.0f s wall, %.3g us/particle-step\n",
      r.case_name.c_str(), r.seed, r.particles, r.mass, r.after.mean_radial, r.after.mode_radial,
      r.after.mean_tangential, r.after.mode_tangential, r.after.particles, r.before.mean_radial,
      r.before.mean_tangential, r.before.particles, r.drive_torque, r.wall, r.us_per_particle_step);
  std::fflush(stdout);
}

/// Per case: the means over the repetitions and their scatter, the cost against the spheres'.
void print_summary(const std::vector<study::coater_result>& runs) {
  std::map<std::string, std::vector<double>> radial, tangential, wall;
  for (const auto& r : runs) {
    radial[r.case_name].push_back(r.after.mean_radial);
    tangential[r.case_name].push_back(r.after.mean_tangential);
    wall[r.case_name].push_back(r.wall);
  }
  for (const auto& c : study::paper_cases()) {
    if (!radial.count(c.name)) continue;
    const auto vr = study::mean_and_scatter::of(radial[c.name]);
    const auto vt = study::mean_and_scatter::of(tangential[c.name]);
    const auto w = study::mean_and_scatter::of(wall[c.name]);
    std::printf(
        "  %-13s after the baffle v_r %.3f +- %.3f, v_t %.3f +- %.3f m/s; %zu runs, %.0f s "
        "wall each\n",
        c.name.c_str(), vr.mean, vr.deviation, vt.mean, vt.deviation, vr.n, w.mean);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string case_choice = "all";
  int repetitions = 1, first_seed = 1;
  bool check = false;
  study::coater_plan plan;
  const examples::run_options opt = examples::parse_run_options(
      argc, argv, {4200, plan.end, "out/studies/seed_coater"},
      {{"--case", [&](const std::string& v) { case_choice = v; }},
       {"--repetitions", [&](const std::string& v) { repetitions = std::atoi(v.c_str()); }},
       {"--first-seed", [&](const std::string& v) { first_seed = std::atoi(v.c_str()); }},
       {"--measure-from", [&](const std::string& v) { plan.measure_from = std::atof(v.c_str()); }},
       {"--baffle-bottom",
        [&](const std::string& v) { plan.vessel.baffle_bottom = std::atof(v.c_str()); }},
       {"--threads",
        [&](const std::string& v) { plan.threads = static_cast<unsigned>(std::atoi(v.c_str())); }}},
      {{"--check", [&] { check = true; }}});
  plan.end = opt.time;
  const auto& v = plan.vessel;
  if (opt.particles < 1 || !(plan.measure_from >= 0) || !(plan.end > plan.measure_from) ||
      repetitions < 1 || plan.threads < 1 || !(v.baffle_bottom >= 0) ||
      !(v.baffle_bottom < v.baffle_top)) {
    std::fprintf(stderr,
                 "--particles, --repetitions and --threads must be in [1, inf), --measure-from in "
                 "[0, inf) s, --time in (--measure-from, inf) s and --baffle-bottom in [0, %g) m; "
                 "given %d, %d, %u, %g s, %g s, %g m\n",
                 v.baffle_top, opt.particles, repetitions, plan.threads, plan.measure_from,
                 plan.end, v.baffle_bottom);
    return 2;
  }
  plan.particles = static_cast<std::size_t>(opt.particles);
  std::filesystem::create_directories(opt.out);

  std::printf(
      "pebble study: a rotary batch seed coater, spheres with rolling friction against "
      "clumps\n");
  std::vector<std::string> names;
  for (const auto& c : study::paper_cases()) names.push_back(c.name);
  const double rim_speed = pebble::wall::rpm(plan.vessel.base_rpm) * plan.vessel.radius;
  std::vector<study::coater_result> runs;
  bool plausible_all = true;
  for (const auto& name : study::choices("--case", case_choice, names)) {
    const auto& which = study::case_named(name);
    for (int seed = first_seed; seed < first_seed + repetitions; ++seed) {
      examples::checkpointing c = opt.checkpoints();
      c.directory = opt.out / (which.name + "-seed" + std::to_string(seed));
      runs.push_back(study::run_case(which, seed, plan, c));
      print_run(runs.back());
      plausible_all = study::plausible(runs.back(), rim_speed) && plausible_all;
    }
  }
  study::write_records(opt.out / "results.csv", runs);
  print_summary(runs);
  std::printf("wrote %s/results.csv and <case>-seed<K>/\n", opt.out.string().c_str());
  return check && !plausible_all ? 1 : 0;
}

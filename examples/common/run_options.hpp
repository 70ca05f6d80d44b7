#pragma once
// The command line of the examples that pour a number of particles for a time:
//   --particles N  --time seconds  --out directory  --checkpoint-minutes M  --resume
// (checkpoints: common/checkpointed_run.hpp). Anything else stops the program with exit code 2.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace examples {

struct run_options {
  int particles;
  double time;  ///< simulated [s]
  std::filesystem::path out;
  double checkpoint_minutes = 10;  ///< wall-clock time between checkpoints
  bool resume = false;             ///< continue from the newest checkpoint in `out`
};

/// The options given on the command line, the others as in `defaults`.
inline run_options parse_run_options(int argc, char** argv, run_options defaults) {
  run_options o = defaults;
  for (int i = 1; i < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--resume") {
      o.resume = true;
      --i;  // a flag: no value follows
      continue;
    }
    if (i + 1 == argc) {
      std::fprintf(stderr, "option %s needs a value\n", key.c_str());
      std::exit(2);
    }
    if (key == "--particles")
      o.particles = std::atoi(argv[i + 1]);
    else if (key == "--time")
      o.time = std::atof(argv[i + 1]);
    else if (key == "--out")
      o.out = argv[i + 1];
    else if (key == "--checkpoint-minutes")
      o.checkpoint_minutes = std::atof(argv[i + 1]);
    else {
      std::fprintf(stderr, "unknown option %s\n", key.c_str());
      std::exit(2);
    }
  }
  return o;
}

}  // namespace examples
